#!/usr/bin/env python3
"""Coarsening or a fixed number of regions: the dense regions per sample of long runs, in four windows of equal
length after equilibration, each with its standard error from ten block means (blocks of 1/10 of a window, far
longer than the interface's correlation time of 10²–10³ time units).

    docs/separation/coarsening.py EQUILIBRATE RUN_DIR... > coarsening.csv

Reads each run's series.csv (columns time, dense_regions, region_width). Writes one row per run and window:
run, window, t_start, t_end, regions, regions_stderr, width, width_stderr.
"""
import csv
import math
import sys

WINDOWS = 4
BLOCKS = 10


def mean_and_error(values):
    """Mean of the block means and its standard error (NaN samples left out)."""
    blocks = []
    size = max(1, len(values) // BLOCKS)
    for k in range(BLOCKS):
        part = [v for v in values[k * size:(k + 1) * size] if not math.isnan(v)]
        if part:
            blocks.append(sum(part) / len(part))
    if len(blocks) < 2:
        return float("nan"), float("nan")
    m = sum(blocks) / len(blocks)
    var = sum((b - m) ** 2 for b in blocks) / (len(blocks) - 1)
    return m, math.sqrt(var / len(blocks))


def main():
    equilibrate = float(sys.argv[1])
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["run", "window", "t_start", "t_end", "regions", "regions_stderr", "width", "width_stderr"])
    for run in sys.argv[2:]:
        with open(f"{run}/series.csv") as f:
            rows = [r for r in csv.DictReader(f) if float(r["time"]) >= equilibrate]
        span = (len(rows) // WINDOWS) * WINDOWS
        size = span // WINDOWS
        name = run.rstrip("/").split("/")[-1]
        for w in range(WINDOWS):
            part = rows[w * size:(w + 1) * size]
            regions = mean_and_error([float(r["dense_regions"]) for r in part])
            width = mean_and_error([float(r["region_width"] or "nan") for r in part])
            out.writerow([name, w + 1, part[0]["time"], part[-1]["time"], f"{regions[0]:.4f}", f"{regions[1]:.4f}",
                          f"{width[0]:.2f}", f"{width[1]:.2f}"])


if __name__ == "__main__":
    main()
