"""granular: event-driven granular dynamics (inelastic hard discs, gravity, vibrating and thermal bases).

The Rust library, driven from Python::

    import granular
    scene = granular.scenarios.vibrated_box(n_sigma=1, epsilon=0.75, width=104, run={"time": 500})
    sim = scene.build()
    sim.run(until=100.0)
    sim.positions, sim.velocities, sim.radii     # numpy copies, (N, 2), (N, 2), (N,)
    summary = granular.run(scene, out="out/box")  # exactly `granular run`, summary.json as a dict
    samples = granular.read_samples("out/box")    # a pandas DataFrame (a dict of arrays without pandas)

Errors: a bad scene raises ConfigError (a ValueError) with the command line's message; a collapse raises
StalledError; Ctrl-C stops a run cleanly (KeyboardInterrupt), the simulation or the run folder left usable.
"""

import os
from typing import Any, Optional, Union

from . import scenarios
from ._native import (
    AuditError,
    ConfigError,
    Scene,
    Simulation,
    StalledError,
    __version__,
    read_summary,
    read_trajectory,
    resume,
    run,
)
from ._native import compare_bases_rows as _compare_bases_rows
from ._native import compare_rough_rows as _compare_rough_rows
from ._native import phase_diagram_rows as _phase_diagram_rows
from ._native import read_samples_columns as _read_samples_columns
from ._native import sweep_rows as _sweep_rows

__all__ = [
    "AuditError",
    "ConfigError",
    "Scene",
    "Simulation",
    "StalledError",
    "compare_bases",
    "compare_rough",
    "phase_diagram",
    "read_samples",
    "read_summary",
    "read_trajectory",
    "resume",
    "run",
    "scenarios",
    "sweep",
]


def _frame(rows: list[dict[str, Any]], index: Any) -> Any:
    """A pandas DataFrame of ``rows`` indexed by ``index`` when pandas is installed, otherwise the list itself."""
    try:
        import pandas  # type: ignore[import-untyped,unused-ignore]
    except ImportError:
        return rows
    return pandas.DataFrame(rows).set_index(index)


def read_samples(dir: Union[str, "os.PathLike[str]"]) -> Any:
    """A run folder's samples.csv (one row per sample: time, temperature, energies, a2, collisions, virial, ...).

    A pandas DataFrame when pandas is installed, otherwise a dict of numpy arrays in the file's column order.
    """
    columns = dict(_read_samples_columns(dir))
    try:
        import pandas  # type: ignore[import-untyped,unused-ignore]
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


def compare_bases(
    scene: Union[str, "os.PathLike[str]"],
    out: Union[str, "os.PathLike[str]"],
    bases: Optional[list[str]] = None,
    replicas: int = 4,
    set: Optional[dict[str, Any]] = None,
) -> Any:
    """``granular compare-bases``: the scene's bed on each base model at the equivalent drive, ``replicas`` runs
    each, in ``out`` (compare.md beside the runs). One row per base: ``temperature``, ``order``,
    ``injected_per_hit``, ``events_per_second``, ``wall_seconds`` (means over replicas) and each with
    ``_stderr``. A pandas DataFrame indexed by base when pandas is installed, otherwise a list of dicts.
    """
    rows = []
    for r in _compare_bases_rows(scene, out, bases, replicas, set):
        row: dict[str, Any] = {"base": r["base"]}
        for key in ["temperature", "order", "injected_per_hit", "events_per_second", "wall_seconds"]:
            value = r[key] or {}
            row[key] = value.get("mean", float("nan"))
            row[f"{key}_stderr"] = value.get("stderr", float("nan"))
        rows.append(row)
    return _frame(rows, "base")


def compare_rough(
    scene: Union[str, "os.PathLike[str]"],
    out: Union[str, "os.PathLike[str]"],
    tangential_restitution: Optional[list[float]] = None,
    wall_tangential_restitution: Optional[float] = None,
    replicas: int = 4,
    set: Optional[dict[str, Any]] = None,
) -> Any:
    """``granular compare-rough``: a vibrated box with smooth discs and with rough ones at each tangential
    restitution (default 0 and 0.5), paired replicas, the reproduction's separation criterion, in ``out``
    (compare_rough.md beside the runs). One row per variant: ``temperature``, ``rotation_ratio``, ``order``,
    ``separated_fraction`` (means over replicas, each with ``_stderr``), ``separating``, ``replicas``, ``verdict``.
    A pandas DataFrame indexed by variant when pandas is installed, otherwise a list of dicts.
    """
    rows = []
    for r in _compare_rough_rows(scene, out, tangential_restitution, wall_tangential_restitution, replicas, set):
        row: dict[str, Any] = {"variant": r["variant"], "tangential_restitution": r["tangential_restitution"]}
        for key in ["temperature", "rotation_ratio", "order", "separated_fraction"]:
            value = r[key] or {}
            row[key] = value.get("mean", float("nan"))
            row[f"{key}_stderr"] = value.get("stderr", float("nan"))
        row.update(separating=r["separating"], replicas=r["replicas"], verdict=r["verdict"])
        rows.append(row)
    return _frame(rows, "variant")


def sweep(
    sweep: Union[str, "os.PathLike[str]"],
    out: Optional[Union[str, "os.PathLike[str]"]] = None,
    threads: int = 0,
) -> Any:
    """``granular sweep SWEEP --out OUT`` then ``granular collect OUT``: every run of the sweep file (finished runs
    skipped, checkpointed ones continued; ``threads`` = 0 uses every core) into ``out`` (default out/<sweep stem>),
    and the collected table: one row per completed run with ``point``, ``replica``, ``seed``, ``overrides``,
    ``wall_seconds``, ``temperature`` (+ ``_stderr``, ``_tau_int``), ``order_parameter`` (+ ``_stderr``),
    ``compressibility`` (+ ``_stderr``), ``events``, ``sim_time`` (as collected.csv). A pandas DataFrame indexed by
    run when pandas is installed, otherwise a list of dicts.
    """
    return _frame(_sweep_rows(sweep, out, threads), "run")


def phase_diagram(
    out: Union[str, "os.PathLike[str]"],
    quick: bool = False,
    reading: str = "amplitude",
    epsilon: Optional[list[float]] = None,
    n_sigma: Optional[list[float]] = None,
) -> Any:
    """``granular phase-diagram``: the paper's bed (W = 624) over ε × Nσ (``epsilon``, ``n_sigma`` replace the
    grid's axes; ``quick`` the 3 × 3 subgrid with short runs), 2 replicas per point, in ``out`` (the report, maps and
    phase_diagram.csv under ``out/<reading>``). One row per point, phase_diagram.csv's columns: ``restitution``,
    ``replicas``, ``separated_fraction``, ``regions``, ``order_parameter``, ``rolls`` (each with ``_stderr``),
    ``circulation_chi2``, ``net_flux_chi2``, ``phase``. A pandas DataFrame indexed by (epsilon, n_sigma) when pandas
    is installed, otherwise a list of dicts.
    """
    return _frame(_phase_diagram_rows(out, quick, reading, epsilon, n_sigma), ["epsilon", "n_sigma"])
