"""Type information for the compiled module `granular._native` (python/src/lib.rs); `mypy --strict` and
`python -m mypy.stubtest granular._native` check it in CI against the built module."""

import os
import pathlib
from typing import Any, Literal, final, overload

import numpy as np
import numpy.typing as npt

# pyo3's `PyModule::add` and `add_function` append every name to the module's `__all__` (in this order).
__all__ = [
    "Scene",
    "Simulation",
    "ConfigError",
    "StalledError",
    "AuditError",
    "run",
    "resume",
    "read_summary",
    "read_samples_columns",
    "read_trajectory",
    "compare_bases_rows",
    "compare_rough_rows",
    "sweep_rows",
    "phase_diagram_rows",
    "__version__",
]

__version__: str

_Path = str | os.PathLike[str]
_Overrides = dict[str, Any] | None

class ConfigError(ValueError):
    """A scene or option the library refuses: the message names the key, the value and what is allowed (also
    set as attributes when the library gave them)."""

    key: str
    value: str
    allowed: str

class StalledError(RuntimeError):
    """The simulation stalled (an inelastic collapse) or produced a non-finite value."""

class AuditError(RuntimeError):
    """A run's geometric audit or check failed."""

@final
class Scene:
    """A validated scene: what a TOML scene file holds, resolved (a `[scenario]` expanded)."""

    @staticmethod
    def from_file(path: _Path, set: _Overrides = None) -> Scene: ...
    @staticmethod
    def from_toml(text: str, set: _Overrides = None, name: str = "<string>") -> Scene: ...
    @staticmethod
    def from_dict(table: dict[str, Any], set: _Overrides = None, name: str = "<dict>") -> Scene: ...
    def to_toml(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def disc_count(self) -> int: ...
    @property
    def dimensions(self) -> int: ...
    @property
    def path(self) -> pathlib.Path: ...
    def build(self) -> Simulation: ...

@final
class Simulation:
    """A built simulation: run it, look at it, save it."""

    def run(self, until: float | None = None, events: int | None = None) -> Literal["time", "events", "exhausted"]: ...
    @property
    def time(self) -> float: ...
    @property
    def dimensions(self) -> int: ...
    @property
    def counters(self) -> dict[str, Any]: ...
    @property
    def positions(self) -> npt.NDArray[np.float64]: ...
    @property
    def velocities(self) -> npt.NDArray[np.float64]: ...
    @property
    def angular_velocities(self) -> npt.NDArray[np.float64]: ...
    @property
    def is_rough(self) -> bool: ...
    @property
    def moments_of_inertia(self) -> npt.NDArray[np.float64]: ...
    @property
    def radii(self) -> npt.NDArray[np.float64]: ...
    @property
    def masses(self) -> npt.NDArray[np.float64]: ...
    @property
    def scene(self) -> Scene: ...
    def kinetic_energy(self) -> float: ...
    def potential_energy(self) -> float: ...
    def audit(self) -> dict[str, Any]: ...
    def snapshot(self, path: _Path) -> None: ...
    def checkpoint(self, path: _Path) -> None: ...
    @staticmethod
    def resume(path: _Path) -> Simulation: ...
    def __len__(self) -> int: ...

@overload
def run(
    scene: Scene,
    out: _Path,
    checkpoint_every: float | None = None,
    stop_at: None = None,
    audit_every: int | None = None,
) -> dict[str, Any]: ...
@overload
def run(
    scene: Scene,
    out: _Path,
    checkpoint_every: float | None = None,
    *,
    stop_at: float,
    audit_every: int | None = None,
) -> dict[str, Any] | None: ...
def resume(dir: _Path) -> dict[str, Any]: ...
def read_summary(dir: _Path) -> dict[str, Any]: ...
def read_samples_columns(dir: _Path) -> list[tuple[str, npt.NDArray[Any]]]: ...
def read_trajectory(path: _Path) -> list[dict[str, Any]]: ...
def compare_bases_rows(
    scene: _Path,
    out: _Path,
    bases: list[str] | None = None,
    replicas: int = 4,
    set: _Overrides = None,
) -> list[dict[str, Any]]: ...
def sweep_rows(sweep: _Path, out: _Path | None = None, threads: int = 0) -> list[dict[str, Any]]: ...
def phase_diagram_rows(
    out: _Path,
    quick: bool = False,
    reading: str = "amplitude",
    epsilon: list[float] | None = None,
    n_sigma: list[float] | None = None,
) -> list[dict[str, Any]]: ...
def compare_rough_rows(
    scene: _Path,
    out: _Path,
    tangential_restitution: list[float] | None = None,
    wall_tangential_restitution: float | None = None,
    replicas: int = 4,
    set: _Overrides = None,
) -> list[dict[str, Any]]: ...
