"""The Python module against the library's own command line and against exact identities (issue 17)."""

import os
import pathlib
import signal
import threading
import subprocess
import time
from typing import Any, Callable, Iterator, Union

import numpy as np
import pandas  # type: ignore[import-untyped,unused-ignore]
import numpy.typing as npt
import pytest

import granular

Cli = Callable[..., "subprocess.CompletedProcess[str]"]
EXAMPLES = ["equilibrium.toml", "vibrated_bed.toml", "cooling.toml", "thermal_walls.toml", "hopper.toml"]


def read_xyz(path: Union[str, pathlib.Path], dims: int = 2) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Positions and velocities of an extended-XYZ snapshot (`dims` = 3: spheres), parsed exactly (the file holds
    17 significant digits, so every double comes back bit for bit)."""
    lines = pathlib.Path(path).read_text().splitlines()
    n = int(lines[0])
    rows = [line.split() for line in lines[2 : 2 + n]]
    pos = np.array([[float(x) for x in r[1 : 1 + dims]] for r in rows])
    vel = np.array([[float(x) for x in r[4 : 4 + dims]] for r in rows])
    return pos, vel


# --- scenes ---------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", EXAMPLES + ["../scenes/paper.toml"])
def test_scene_round_trips_through_toml(root: pathlib.Path, name: str) -> None:
    scene = granular.Scene.from_file(root / "examples" / name)
    again = granular.Scene.from_toml(scene.to_toml())
    # What a [scenario] derived is a header of comments; the scene itself comes back unchanged.
    body = "\n".join(line for line in scene.to_toml().splitlines() if not line.startswith("#"))
    assert again.to_toml().strip() == body.strip()
    assert again.seed == scene.seed and again.disc_count == scene.disc_count
    # The same scene builds the same discs.
    a, b = scene.build(), again.build()
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.velocities, b.velocities)


def test_scenario_constructor_is_the_scene_file(root: pathlib.Path) -> None:
    """scenarios.vibrated_box(...) is the scene that scenes/paper.toml's [scenario] table gives."""
    from_file = granular.Scene.from_file(root / "scenes" / "paper.toml")
    built = granular.scenarios.vibrated_box(
        n_sigma=1.0,
        epsilon=0.75,
        wall_velocity="amplitude",
        nu0=0.077,
        frequency_ratio=0.01,
        width=624.0,
        base={"type": "vibrating_base"},
        seed=1,
        run={"time": 20000.0, "equilibrate": 2000.0, "sample_every": 2.0, "snapshot_every": 5000.0},
    )
    assert built.to_toml() == from_file.to_toml()
    assert built.disc_count == 624


def test_overrides_take_python_values(root: pathlib.Path) -> None:
    scene = granular.Scene.from_file(
        root / "examples" / "vibrated_bed.toml",
        set={
            "run.time": 20,
            "boundary.0.type": "stochastic_base",
            "particles.0.count": np.int64(30),
            "seed": 9,
            "domain.size": np.array([40.0, 80.0]),
        },
    )
    assert scene.disc_count == 30 and scene.seed == 9
    assert "size = [40.0, 80.0]" in scene.to_toml()
    assert 'type = "stochastic_base"' in scene.to_toml()


# --- errors ----------------------------------------------------------------------------------------------------

BAD = [
    # (override on examples/equilibrium.toml, the key the message must name)
    ({"particles.0.radius": -1.0}, "particles[0].radius"),
    ({"collision.type": "no_such_rule"}, "no_such_rule"),
    ({"run.sample_every": 0.0}, "run.sample_every"),
]


@pytest.mark.parametrize("overrides,key", BAD)
def test_bad_scene_raises_config_error_with_the_cli_message(root: pathlib.Path, cli: Cli, overrides: dict[str, Any], key: str) -> None:
    path = root / "examples" / "equilibrium.toml"
    with pytest.raises(granular.ConfigError) as caught:
        granular.Scene.from_file(path, set=overrides)
    assert isinstance(caught.value, ValueError)
    message = str(caught.value)
    assert key in message
    args = [a for k, v in overrides.items() for a in ("--set", f"{k}={v}")]
    done = cli("config", "show", path, *args, check=False)
    assert done.returncode == 2, done.stderr
    assert message in done.stderr, f"python: {message}\ncli: {done.stderr}"


def test_bad_scenario_key_and_bad_run_argument(root: pathlib.Path) -> None:
    with pytest.raises(granular.ConfigError, match="wall_velocity"):
        granular.scenarios.vibrated_box(wall_velocity="loud")
    sim = granular.Scene.from_file(root / "examples" / "equilibrium.toml").build()
    with pytest.raises(granular.ConfigError, match="until"):
        sim.run(until=float("nan"))
    with pytest.raises(granular.ConfigError):
        sim.run()
    with pytest.raises(granular.ConfigError, match="snapshot path"):
        sim.snapshot("frame.png")


def test_collapse_raises_stalled_error() -> None:
    """Homogeneous cooling at e = 0.3 without a guard collapses (scenes/stress/collapse_unguarded.toml)."""
    scene = granular.scenarios.cooling(
        count=400, area_fraction=0.4, restitution=0.3, seed=5, run={"events": 20_000_000}
    )
    sim = scene.build()
    with pytest.raises(granular.StalledError, match="inelastic collapse"):
        sim.run(events=20_000_000)


# --- the same trajectories as the command line ---------------------------------------------------------------


@pytest.mark.parametrize("name", ["equilibrium.toml", "vibrated_bed.toml"])
def test_positions_equal_the_cli_snapshots_bit_for_bit(root: pathlib.Path, cli: Cli, tmp_path: pathlib.Path, name: str) -> None:
    """Ballistic (periodic gas) and gravity (vibrated bed) flight: the same seed gives the same doubles."""
    path = root / "examples" / name
    every, end = 10.0, 30.0
    sets = {"run.time": end, "run.snapshot_every": every}
    cli("run", path, "--out", tmp_path / "cli", *[a for k, v in sets.items() for a in ("--set", f"{k}={v}")])
    sim = granular.Scene.from_file(path, set=sets).build()
    for k in range(4):
        if k > 0:
            assert sim.run(until=k * every) == "time"
        snap = tmp_path / "cli" / "snapshots" / f"snap_{k:06d}.xyz"
        pos, vel = read_xyz(snap)
        assert np.array_equal(sim.positions, pos), f"positions differ at t = {k * every}"
        assert np.array_equal(sim.velocities, vel), f"velocities differ at t = {k * every}"
        # The snapshot Python writes is the command line's, byte for byte.
        mine = tmp_path / f"mine_{k}.xyz"
        sim.snapshot(mine)
        assert mine.read_text() == snap.read_text()


def test_read_trajectory_gives_the_snapshots_in_single_precision(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    """A run's GSD trajectory read back as numpy arrays: every frame the XYZ snapshot of the same number, in the
    scene's coordinates, to single precision of the coordinates stored (relative to the box centre, L/2 ≈ 20)."""
    sets = {"run.time": 30.0, "run.snapshot_every": 10.0, "run.snapshot_format": ["xyz", "gsd"]}
    granular.run(granular.Scene.from_file(root / "examples" / "equilibrium.toml", set=sets), out=tmp_path)
    frames = granular.read_trajectory(tmp_path)
    assert len(frames) == 4
    for k, frame in enumerate(frames):
        pos, vel = read_xyz(tmp_path / "snapshots" / f"snap_{k:06d}.xyz")
        assert frame["time"] == 10.0 * k
        assert frame["positions"].shape == (1024, 2)
        assert np.max(np.abs(frame["positions"] - pos)) < 1e-6 * 20.1
        assert np.max(np.abs(frame["velocities"] - vel) / np.maximum(1.0, np.abs(vel))) < 1e-6
        assert np.all(frame["radii"] == 0.5) and np.all(frame["masses"] == 1.0)
    assert granular.read_trajectory(tmp_path / "snapshots" / "trajectory.gsd")[3]["time"] == 30.0
    with pytest.raises(granular.ConfigError, match="GSD"):
        granular.read_trajectory(tmp_path / "samples.csv")


def test_run_is_the_cli_run(root: pathlib.Path, cli: Cli, tmp_path: pathlib.Path) -> None:
    path = root / "examples" / "vibrated_bed.toml"
    sets = {"run.time": 300.0}
    cli("run", path, "--out", tmp_path / "cli", "--set", "run.time=300.0")
    summary = granular.run(granular.Scene.from_file(path, set=sets), out=tmp_path / "py")
    theirs = granular.read_summary(tmp_path / "cli")
    for key in ["events", "sim_time", "kinetic_energy", "temperature", "temperature_stderr", "energy_balance"]:
        assert summary[key] == theirs[key], key
    assert (tmp_path / "py" / "samples.csv").read_text() == (tmp_path / "cli" / "samples.csv").read_text()
    assert (tmp_path / "py" / "config.toml").read_text() == (tmp_path / "cli" / "config.toml").read_text()
    samples = granular.read_samples(tmp_path / "py")
    assert list(samples.columns)[:2] == ["time", "temperature"]
    assert len(samples) == 301 and samples["time"].iloc[-1] == 300.0  # every 1.0 from 0
    # The summary's temperature is the mean over the samples from run.equilibrate (200) on.
    kept = samples["temperature"][samples["time"] >= 200.0]
    assert np.isclose(kept.mean(), summary["temperature"], rtol=1e-12)


def test_stop_at_and_resume_give_the_uninterrupted_run(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    scene = granular.Scene.from_file(root / "examples" / "vibrated_bed.toml", set={"run.time": 300.0})
    assert granular.run(scene, out=tmp_path / "cut", stop_at=120.0, checkpoint_every=50.0) is None
    assert granular.Simulation.resume(tmp_path / "cut").time == 120.0
    finished = granular.resume(tmp_path / "cut")
    whole = granular.run(scene, out=tmp_path / "whole")
    assert finished["events"] == whole["events"] and finished["energy_balance"] == whole["energy_balance"]
    with pytest.raises(granular.ConfigError, match="--stop-at"):
        granular.run(scene, out=tmp_path / "bad", stop_at=-1.0)


def test_read_samples_without_pandas(root: pathlib.Path, tmp_path: pathlib.Path, monkeypatch: pytest.MonkeyPatch) -> None:
    granular.run(granular.Scene.from_file(root / "examples" / "equilibrium.toml", set={"run.time": 5}), out=tmp_path)
    import builtins

    real_import = builtins.__import__

    def no_pandas(name: str, *args: Any, **kwargs: Any) -> Any:
        if name == "pandas":
            raise ImportError("no pandas here")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_pandas)
    columns = granular.read_samples(tmp_path)
    assert isinstance(columns, dict) and list(columns)[0] == "time"
    assert columns["pair_collisions"].dtype == np.uint64 and len(columns["time"]) == 11  # every 0.5 from 0


# --- physics driven from Python ------------------------------------------------------------------------------


def test_elastic_energy_is_conserved(root: pathlib.Path) -> None:
    """An elastic periodic gas keeps its kinetic energy to roundoff over 10^6 events, and the energy the module
    reports is ½ Σ m v² of the velocities it hands out."""
    sim = granular.Scene.from_file(root / "examples" / "equilibrium.toml").build()
    e0 = sim.kinetic_energy()
    assert sim.run(events=1_000_000) == "events"
    assert sim.counters["events"] == 1_000_000 and sim.counters["pair"] > 500_000
    e1 = sim.kinetic_energy()
    assert abs(e1 - e0) / e0 < 1e-10
    v = sim.velocities
    assert np.isclose(0.5 * np.sum(sim.masses[:, None] * v * v), e1, rtol=1e-12, atol=0)
    audit = sim.audit()
    assert audit["finite"] and audit["max_overlap"] < 1e-9


def test_rough_discs_spin_and_their_energy_counts_rotation(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    """The rough cooling example: the spins Python hands out are the snapshot's `omega` column, and the kinetic
    energy the module reports is ½ Σ m v² + ½ Σ I ω² with I = q m R², q = ½."""
    sim = granular.Scene.from_file(root / "examples" / "rough_cooling.toml").build()
    assert sim.is_rough and sim.angular_velocities.shape == (256,)
    assert sim.run(until=10.0) == "time"
    v, w = sim.velocities, sim.angular_velocities
    inertia = sim.moments_of_inertia
    assert np.allclose(inertia, 0.5 * sim.masses * sim.radii**2, rtol=1e-15, atol=0)
    energy = 0.5 * np.sum(sim.masses[:, None] * v * v) + 0.5 * np.sum(inertia * w * w)
    assert np.isclose(sim.kinetic_energy(), energy, rtol=1e-12, atol=0)
    sim.snapshot(tmp_path / "rough.xyz")
    lines = (tmp_path / "rough.xyz").read_text().splitlines()
    assert "omega:R:1" in lines[1]
    assert np.array_equal(np.array([float(row.split()[-1]) for row in lines[2:]]), w)
    smooth = granular.Scene.from_file(root / "examples" / "cooling.toml").build()
    assert not smooth.is_rough and not smooth.angular_velocities.any()


def test_checkpoint_and_resume_continue_bit_for_bit(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    scene = granular.Scene.from_file(root / "examples" / "vibrated_bed.toml")
    straight = scene.build()
    straight.run(until=40.0)
    halves = scene.build()
    halves.run(until=20.0)
    halves.checkpoint(tmp_path / "sim.bin")
    resumed = granular.Simulation.resume(tmp_path / "sim.bin")
    assert resumed.time == 20.0 and resumed.scene.to_toml() == scene.to_toml()
    resumed.run(until=40.0)
    assert np.array_equal(resumed.positions, straight.positions)
    assert np.array_equal(resumed.velocities, straight.velocities)
    assert resumed.counters == straight.counters


def test_gr_from_freud_matches_the_pair_distribution_observer(tmp_path: pathlib.Path, root: pathlib.Path) -> None:
    """g(r) of an equilibrium gas (φ = 0.5): freud on the run's snapshots against the project's observer sampled
    at the same instants, bin by bin within three of the observer's standard errors."""
    freud = pytest.importorskip("freud")
    every = 2.0
    scene = granular.Scene.from_file(
        root / "examples" / "equilibrium.toml",
        set={
            "run.time": 202.0,
            "run.equilibrate": 2.0,
            "run.sample_every": every,
            "run.snapshot_every": every,
            "run.observables": [{"type": "pair_distribution", "bin": 0.05, "r_max": 5.0}],
        },
    )
    granular.run(scene, out=tmp_path)
    ours = np.genfromtxt(tmp_path / "pair_distribution.csv", delimiter=",", names=True)
    length = 40.1065
    box = freud.box.Box.square(length)
    rdf = freud.density.RDF(bins=100, r_max=5.0, normalization_mode="finite_size")
    frames = sorted((tmp_path / "snapshots").glob("snap_*.xyz"))[1:]  # from t = 2: the observer's samples
    assert len(frames) == 101
    for f in frames:
        pos, _ = read_xyz(f)
        points = np.zeros((len(pos), 3))
        points[:, :2] = pos - length / 2
        rdf.compute(system=(box, points), reset=False)
    assert np.allclose(rdf.bin_centers, ours["r"])
    contact = ours["r"] > 1.0
    diff = np.abs(rdf.rdf[contact] - ours["g"][contact])
    assert np.all(diff <= 3 * ours["stderr"][contact]), np.max(diff / ours["stderr"][contact])
    # On the very same frames the two counts agree up to freud's single precision (a few pairs on bin edges);
    # 101 samples make a last block of one, which once weighed as much as a full block of 20 in the observer's
    # mean and put it up to 0.9 standard errors (1 %) off freud.
    assert np.allclose(rdf.rdf[contact], ours["g"][contact], rtol=1e-3, atol=0), np.max(diff)
    # Inside the core there are no pairs at all, in either.
    assert np.all(rdf.rdf[ours["r"] < 0.95] == 0) and np.all(ours["g"][ours["r"] < 0.95] == 0)
    # Hard discs at φ = 0.5 have g(σ⁺) ≈ 3.1 (Henderson; Kolafa–Rottner); the bin [1, 1.05) averages over its fall.
    assert 2.5 < ours["g"][20] < 3.3


# --- threads and signals -------------------------------------------------------------------------------------


def _work(root: pathlib.Path) -> granular.Simulation:
    sim = granular.Scene.from_file(root / "examples" / "equilibrium.toml").build()
    sim.run(events=1_500_000)
    return sim


def test_two_threads_run_in_parallel(root: pathlib.Path) -> None:
    """The GIL is released while the engine runs: two simulations in two threads take less wall time than one
    after the other (best of three, to ride out a noisy machine)."""
    if (os.cpu_count() or 1) < 2:
        pytest.skip("one core")
    ratios: list[float] = []
    for _ in range(3):
        t0 = time.perf_counter()
        _work(root)
        _work(root)
        serial = time.perf_counter() - t0
        threads = [threading.Thread(target=_work, args=(root,)) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        ratios.append((time.perf_counter() - t0) / serial)
    assert min(ratios) < 0.8, ratios


def _interrupt_soon(delay: float) -> threading.Timer:
    timer = threading.Timer(delay, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.fixture
def ctrl_c() -> Iterator[None]:
    """Python's own Ctrl-C handler, as a terminal or a notebook kernel has it: a process started in the background
    (as CI may start this suite) inherits SIGINT ignored, and Python then installs no handler."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def test_ctrl_c_stops_run_and_leaves_the_simulation_usable(root: pathlib.Path, ctrl_c: None) -> None:
    scene = granular.Scene.from_file(root / "examples" / "equilibrium.toml")
    straight = scene.build()
    straight.run(events=3_000_000)
    sim = scene.build()
    timer = _interrupt_soon(0.2)  # 3e6 events take about 2 s
    with pytest.raises(KeyboardInterrupt):
        sim.run(events=3_000_000)
    timer.join()
    done = sim.counters["events"]
    assert 0 < done < 3_000_000
    sim.run(events=3_000_000 - done)
    assert np.array_equal(sim.positions, straight.positions) and sim.counters == straight.counters


def test_ctrl_c_stops_a_driver_run_with_a_checkpoint(root: pathlib.Path, tmp_path: pathlib.Path, ctrl_c: None) -> None:
    scene = granular.Scene.from_file(root / "examples" / "equilibrium.toml", set={"run.time": 600.0})
    timer = _interrupt_soon(0.2)  # the run takes about 2 s
    with pytest.raises(KeyboardInterrupt):
        granular.run(scene, out=tmp_path / "cut")
    timer.join()
    assert (tmp_path / "cut" / "checkpoint.bin").exists() and (tmp_path / "cut" / "samples.csv").exists()
    finished = granular.resume(tmp_path / "cut")
    whole = granular.run(scene, out=tmp_path / "whole")
    assert finished["events"] == whole["events"] and finished["kinetic_energy"] == whole["kinetic_energy"]
    assert (tmp_path / "cut" / "samples.csv").read_text() == (tmp_path / "whole" / "samples.csv").read_text()


# --- studies -------------------------------------------------------------------------------------------------


def test_compare_bases_is_the_command_line_comparison(root: pathlib.Path, cli: Cli, tmp_path: pathlib.Path) -> None:
    """granular.compare_bases calls the library's comparison: the same runs as `granular compare-bases`, so its
    rows' temperatures and injected energies are the command line's compare.md, base by base, to its digits."""
    scene = root / "examples" / "vibrated_bed.toml"
    bases = ["vibrating_base", "thermal_base"]
    table = granular.compare_bases(scene, tmp_path / "py", bases=bases, replicas=2)
    cli("compare-bases", scene, "--bases", ",".join(bases), "--replicas", "2", "--out", tmp_path / "cli")
    md = (tmp_path / "cli" / "compare.md").read_text()
    assert list(table.index) == bases
    for base in bases:
        line = next(row for row in md.splitlines() if row.startswith(f"| {base} |"))
        for key in ["temperature", "injected_per_hit"]:
            cell = f"{table.loc[base, key]:.4f} ± {table.loc[base, key + '_stderr']:.4f}"
            assert cell in line, f"{base} {key}: {cell} not in {line}"
    with pytest.raises(granular.ConfigError, match="no_such_base"):
        granular.compare_bases(scene, tmp_path / "bad", bases=["no_such_base"], replicas=1)


def test_compare_rough_is_the_command_line_comparison(root: pathlib.Path, cli: Cli, tmp_path: pathlib.Path) -> None:
    """granular.compare_rough calls the library's comparison: its rows are compare-rough's compare_rough.md, and a
    rough run's samples read back with their rotational temperature."""
    scene = root / "scenes" / "paper.toml"
    sets = {"scenario.width": 40, "run.time": 1000, "run.equilibrate": 10}
    table = granular.compare_rough(scene, tmp_path / "py", tangential_restitution=[0.5], replicas=2, set=sets)
    args = [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    cli("compare-rough", scene, "--tangential-restitution", "0.5", "--replicas", "2", "--out", tmp_path / "cli", *args)
    md = (tmp_path / "cli" / "compare_rough.md").read_text()
    assert list(table.index) == ["smooth", "rough β = 0.5"]
    for variant in table.index:
        line = next(row for row in md.splitlines() if row.startswith(f"| {variant} |"))
        cell = f"{table.loc[variant, 'temperature']:.4f} ± {table.loc[variant, 'temperature_stderr']:.4f}"
        assert cell in line and line.endswith(f"| {table.loc[variant, 'verdict']} |"), f"{variant}: {cell} in {line}"
    assert np.isnan(table.loc["smooth", "rotation_ratio"]) and table.loc["rough β = 0.5", "rotation_ratio"] > 0.0
    samples = granular.read_samples(tmp_path / "py" / "beta_0.5" / "replica_0")
    assert list(samples.columns)[-1] == "rotational_temperature" and samples["rotational_temperature"].iloc[-1] > 0
    smooth = granular.read_samples(tmp_path / "py" / "smooth" / "replica_0")
    assert "rotational_temperature" not in smooth.columns


def test_sweep_is_the_command_line_sweep_and_collect(root: pathlib.Path, cli: Cli, tmp_path: pathlib.Path) -> None:
    """granular.sweep runs the library's sweep and returns its collected table: the same runs, seeds and
    temperatures, bit for bit, as `granular sweep` followed by `granular collect` (collected.csv)."""
    table = granular.sweep(root / "examples" / "sweep.toml", out=tmp_path / "py", threads=2)
    cli("sweep", root / "examples" / "sweep.toml", "--out", tmp_path / "cli")
    cli("collect", tmp_path / "cli")
    csv = pandas.read_csv(tmp_path / "cli" / "collected.csv").set_index("run")
    assert list(table.index) == list(csv.index) == list(range(8))
    assert list(table["seed"]) == list(csv["seed"])
    assert (table["temperature"] == csv["temperature"]).all(), (table["temperature"], csv["temperature"])
    assert (table["events"] == csv["events"]).all()
    # A second call finds every run done and only collects.
    again = granular.sweep(root / "examples" / "sweep.toml", out=tmp_path / "py")
    assert (again["wall_seconds"] == table["wall_seconds"]).all()


def test_phase_diagram_is_the_command_lines_table(cli: Cli, tmp_path: pathlib.Path) -> None:
    """granular.phase_diagram calls the library's phase diagram: its rows are phase_diagram.csv's, and the
    command line on the same folder finds the runs done and writes the same table."""
    table = granular.phase_diagram(tmp_path, quick=True, epsilon=[0.1, 1.0], n_sigma=[1.0])
    assert list(table.index) == [(0.1, 1.0), (1.0, 1.0)]
    assert set(table["phase"]) <= {"separated", "convecting", "uniform"}
    done = cli("phase-diagram", "--quick", "--epsilon", "0.1,1", "--n-sigma", "1", "--out", tmp_path)
    assert "4 runs, 4 already done" in done.stdout, done.stdout
    csv = pandas.read_csv(tmp_path / "amplitude" / "phase_diagram.csv").set_index(["epsilon", "n_sigma"])
    for column in ["separated_fraction", "order_parameter", "regions", "replicas"]:
        assert (table[column] == csv[column]).all(), column
    assert list(table["phase"]) == list(csv["phase"])
    with pytest.raises(granular.ConfigError, match="--reading"):
        granular.phase_diagram(tmp_path, quick=True, reading="peak")


# --- spheres ---------------------------------------------------------------------------------------------------


def test_spheres_are_n_by_3_arrays_equal_to_the_cli_snapshots(root: pathlib.Path, cli: Cli, tmp_path: pathlib.Path) -> None:
    """A scene with a three-component domain.size builds spheres: (N, 3) positions and velocities, bit for bit
    the command line's snapshots, and the snapshot Python writes is the command line's, byte for byte."""
    path = root / "examples" / "hard_spheres.toml"
    sets = {"run.time": 4.0, "run.snapshot_every": 2.0, "run.equilibrate": 0.0}
    cli("run", path, "--out", tmp_path / "cli", *[a for k, v in sets.items() for a in ("--set", f"{k}={v}")])
    scene = granular.Scene.from_file(path, set=sets)
    assert scene.dimensions == 3 and scene.disc_count == 4000 and "spheres" in repr(scene)
    sim = scene.build()
    assert sim.dimensions == 3 and sim.positions.shape == (4000, 3) and sim.velocities.shape == (4000, 3)
    for k in range(3):
        if k > 0:
            assert sim.run(until=2.0 * k) == "time"
        snap = tmp_path / "cli" / "snapshots" / f"snap_{k:06d}.xyz"
        pos, vel = read_xyz(snap, dims=3)
        assert np.array_equal(sim.positions, pos) and np.array_equal(sim.velocities, vel), f"t = {2.0 * k}"
        sim.snapshot(tmp_path / f"mine_{k}.xyz")
        assert (tmp_path / f"mine_{k}.xyz").read_text() == snap.read_text()
    # Elastic spheres keep their energy: ½ Σ m v² from the arrays is the library's, and 3N/2 T with T = 1.
    energy = 0.5 * np.sum(sim.masses[:, None] * sim.velocities**2)
    assert np.isclose(energy, sim.kinetic_energy(), rtol=1e-12) and np.isclose(energy, 1.5 * 4000, rtol=1e-9)


def test_spheres_checkpoint_resume_run_and_trajectory(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    """Spheres through every path a run takes from Python: checkpoint and resume bit for bit, a driver run stopped
    and resumed to the uninterrupted one, and its GSD trajectory read back as (N, 3) arrays."""
    scene = granular.Scene.from_file(root / "examples" / "hard_spheres.toml", set={"run.time": 2.0})
    straight = scene.build()
    straight.run(until=2.0)
    halves = scene.build()
    halves.run(until=1.0)
    halves.checkpoint(tmp_path / "sim.bin")
    resumed = granular.Simulation.resume(tmp_path / "sim.bin")
    assert resumed.dimensions == 3 and resumed.time == 1.0 and resumed.scene.to_toml() == scene.to_toml()
    resumed.run(until=2.0)
    assert np.array_equal(resumed.positions, straight.positions) and resumed.counters == straight.counters
    sets = {"run.time": 4.0, "run.equilibrate": 0.0, "run.snapshot_every": 2.0, "run.snapshot_format": ["xyz", "gsd"]}
    scene = granular.Scene.from_file(root / "examples" / "hard_spheres.toml", set=sets)
    assert granular.run(scene, out=tmp_path / "cut", stop_at=2.0, checkpoint_every=1.0) is None
    finished = granular.resume(tmp_path / "cut")
    whole = granular.run(scene, out=tmp_path / "whole")
    assert finished["events"] == whole["events"] and finished["compressibility"] == whole["compressibility"]
    frames = granular.read_trajectory(tmp_path / "whole")
    assert len(frames) == 3 and frames[2]["time"] == 4.0
    pos, vel = read_xyz(tmp_path / "whole" / "snapshots" / "snap_000002.xyz", dims=3)
    assert frames[2]["positions"].shape == (4000, 3)
    assert np.max(np.abs(frames[2]["positions"] - pos)) < 1e-6 * 8.4
    assert np.max(np.abs(frames[2]["velocities"] - vel) / np.maximum(1.0, np.abs(vel))) < 1e-6


def test_rough_spheres_spin_about_three_axes(tmp_path: pathlib.Path) -> None:
    """Rough spheres' angular velocities are (N, 3) vectors, and the energy the library reports counts rotation:
    ½ Σ m v² + ½ Σ I ω² from the arrays (elastic, perfectly rough: conserved)."""
    text = (
        "[domain]\nsize = [8.0, 8.0, 8.0]\nperiodic = [\"x\", \"y\", \"z\"]\n"
        "[[particles]]\ncount = 100\nrotational_temperature = 1.0\n"
        "[collision]\ntype = \"rough\"\nrestitution = 1.0\ntangential_restitution = 1.0\n"
        "[run]\ntime = 2.0\nsnapshot_every = 2.0\nsnapshot_format = [\"gsd\"]\n"
    )
    sim = granular.Scene.from_toml(text).build()
    assert sim.is_rough and sim.angular_velocities.shape == (100, 3) and np.any(sim.angular_velocities != 0)
    def total(s: granular.Simulation) -> float:
        return float(
            0.5 * np.sum(s.masses[:, None] * s.velocities**2)
            + 0.5 * np.sum(s.moments_of_inertia[:, None] * s.angular_velocities**2)
        )
    before = total(sim)
    sim.run(until=5.0)
    assert sim.counters["pair"] > 100 and np.isclose(total(sim), before, rtol=1e-12)
    assert np.isclose(total(sim), sim.kinetic_energy(), rtol=1e-12)
    granular.run(granular.Scene.from_toml(text), out=tmp_path)
    spins = granular.read_trajectory(tmp_path)[0]["angular_velocities"]
    assert spins.shape == (100, 3) and np.any(spins != 0)
