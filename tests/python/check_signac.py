"""A sweep laid out as a signac workspace opens with signac itself: every run is a job whose id is its state
point's, with its parameters, and `granular collect` still reads the sweep.

Usage: python3 tests/python/check_signac.py BINARY OUT_DIR   (run from the repository's root)
"""
import json
import os
import subprocess
import sys

import signac

binary, out = sys.argv[1:3]
os.makedirs(out, exist_ok=True)
text = open("examples/sweep.toml").read()
text = text.replace('scene = "../scenes/paper.toml"', f'scene = "{os.path.abspath("scenes/paper.toml")}"\nlayout = "signac"')
text = text.replace("run.time=20000.0", "run.time=2000.0")
sweep = os.path.join(out, "sweep.toml")
with open(sweep, "w") as f:
    f.write(text)
project_dir = os.path.join(out, "signac_sweep")
subprocess.run([binary, "sweep", sweep, "--out", project_dir], check=True, stderr=subprocess.DEVNULL)
subprocess.run([binary, "collect", project_dir], check=True, stderr=subprocess.DEVNULL)

project = signac.get_project(project_dir)
project.check()  # every job's folder name is its state point's id
jobs = list(project)
assert len(jobs) == 8, f"{len(jobs)} jobs"
assert len(project.find_jobs({"scenario.epsilon": 0.2})) == 4
assert len(project.find_jobs({"scenario.base.type": "stochastic_base", "replica": 1})) == 2
for job in jobs:
    assert job.sp["master_seed"] == 2026 and job.sp["run"]["time"] == 2000.0, job.sp
    assert job.isfile("summary.json") and job.isfile("done.json"), job.path
collected = json.load(open(os.path.join(project_dir, "collected.json")))
assert sorted(r["run"] for r in collected) == list(range(8)), collected
print(f"signac opens the sweep: {len(jobs)} jobs, ids checked, found by their parameters; collect reads all 8")
