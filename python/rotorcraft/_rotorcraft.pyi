"""Type stubs of the Rust extension module (re-exported by ``rotorcraft``)."""

from collections.abc import Callable, Sequence
from os import PathLike
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

OUTPUTS: list[str]
"""The names of every output, in FMU order (SI units)."""

Blades = Literal["real"] | int
FlapCoordinates = Literal["auto", "paper"] | int
Method = Literal["classical", "finite-horizon"]
Preset = Literal["level", "climb", "turn", "sideslip", "pull-up"]

class RotorcraftError(ValueError):
    """Bad input or a model failure: the one-line message the CLI prints."""

class Aircraft:
    """An aircraft configuration: ``Aircraft.builtin("bo105")`` or ``Aircraft.from_file(path)``."""

    @staticmethod
    def builtin(name: str) -> Aircraft:
        """A built-in aircraft (case-insensitive name, see ``builtins()``)."""
    @staticmethod
    def from_file(path: str | PathLike[str]) -> Aircraft:
        """An aircraft from a TOML file."""
    @staticmethod
    def builtins() -> list[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str:
        """The built-in name or the path it was loaded from."""
    @property
    def description(self) -> str: ...
    @property
    def max_speed_kt(self) -> float:
        """The largest true airspeed a trim accepts, kt."""
    @property
    def has_nacelles(self) -> bool: ...
    @property
    def mass(self) -> dict[str, float]:
        """mass (kg), ixx, iyy, izz, ixz (kg m^2)."""
    @property
    def rotors(self) -> list[dict[str, Any]]:
        """Main rotors: name, blades, radius (m), omega (rad/s), chord, twist, ..."""
    @property
    def tail_rotor(self) -> dict[str, Any] | None: ...

class Trim:
    """A converged trim; ``to_dict()`` is the object ``rotorcraft trim --json`` prints."""

    aircraft: str
    n_v: int
    speed_kt: float
    converged: bool
    method: Literal["virtual", "periodic"]
    iterations: int
    residual: float
    wall_time_s: float
    periodicity_error: float | None
    controls_deg: dict[str, float]
    controls_rad: dict[str, float]
    attitude_deg: dict[str, float]
    flapping_deg: dict[str, float]
    power_kw: float
    engine_power_kw: float
    state: npt.NDArray[np.float64]
    state_names: list[str]
    outputs: dict[str, float]
    def to_dict(self) -> dict[str, Any]: ...

class Linear:
    """dx/dt = A dx + B du, dy = C dx + D du about a trim."""

    A: npt.NDArray[np.float64]
    B: npt.NDArray[np.float64]
    C: npt.NDArray[np.float64]
    D: npt.NDArray[np.float64]
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    x_op: npt.NDArray[np.float64]
    y_op: npt.NDArray[np.float64]
    u_op: npt.NDArray[np.float64]
    eigenvalues: npt.NDArray[np.complex128]
    modes: list[dict[str, Any]]
    method: Method
    reduced: bool
    trim: Trim | None
    def to_dict(self) -> dict[str, Any]:
        """The object ``rotorcraft linearize --json`` prints."""
    def to_statespace(self) -> Any:
        """A ``control.StateSpace`` (needs python-control)."""

class Sweep:
    """The grid's trims and linear models as arrays (the CLI's ``--database``)."""

    arrays: dict[str, npt.NDArray[Any]]
    trims: list[dict[str, Any]]
    grid_shape: tuple[int, int, int, int, int]
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
    def __len__(self) -> int: ...
    def keys(self) -> list[str]: ...
    def to_xarray(self) -> Any:
        """An ``xarray.Dataset`` over (mass, altitude, gamma, turn_rate, speed)."""

class Simulation:
    """t (n+1), y (n+1 x outputs), x (n+1 x states), u (n x 4 controls, rad)."""

    t: npt.NDArray[np.float64]
    y: npt.NDArray[np.float64]
    x: npt.NDArray[np.float64]
    u: npt.NDArray[np.float64]
    outputs: list[str]
    states: list[str]

def trim(
    aircraft: Aircraft | str,
    speed_kt: float,
    altitude_m: float = 0.0,
    *,
    blades: Blades = "real",
    nacelle_deg: float | None = None,
    preset: Preset | None = None,
    gamma_deg: float = 0.0,
    turn_rate_deg_s: float = 0.0,
    sideslip_deg: float = 0.0,
    pitch_rate_deg_s: float = 0.0,
    flap_coordinates: FlapCoordinates = "auto",
) -> Trim:
    """Trim at one flight condition (``rotorcraft trim``)."""

def linearize(
    aircraft: Aircraft | str,
    speed_kt: float | None = None,
    altitude_m: float = 0.0,
    *,
    blades: Blades = "real",
    nacelle_deg: float | None = None,
    preset: Preset | None = None,
    gamma_deg: float = 0.0,
    turn_rate_deg_s: float = 0.0,
    sideslip_deg: float = 0.0,
    pitch_rate_deg_s: float = 0.0,
    flap_coordinates: FlapCoordinates = "auto",
    method: Method = "classical",
    reduce: Literal["rigid-body"] | None = None,
    at: Trim | None = None,
) -> Linear:
    """Trim, then linearize (``rotorcraft linearize``); ``at=trim`` skips the trim."""

def sweep(
    aircraft: Aircraft | str,
    speeds_kt: Sequence[float],
    altitudes_m: Sequence[float] = (0.0,),
    gammas_deg: Sequence[float] = (0.0,),
    turn_rates_deg_s: Sequence[float] = (0.0,),
    masses_kg: Sequence[float] | None = None,
    *,
    blades: Blades = "real",
    nacelle_deg: float | None = None,
    flap_coordinates: FlapCoordinates = "auto",
    linearize: bool = False,
    method: Method = "classical",
    threads: int = 0,
    progress: bool = True,
) -> Sweep:
    """Trim (and linearize) over a grid on all cores (``rotorcraft sweep``)."""

def simulate(
    aircraft: Aircraft | str,
    trim: Trim,
    duration: float,
    dt: float,
    inputs: npt.ArrayLike | Callable[[float], Sequence[float]] | None = None,
    outputs: Sequence[str] | None = None,
    *,
    step_size_internal: float = 0.0,
) -> Simulation:
    """Fly the nonlinear model from a trim in steps of dt on the Rust side."""

def _panic(message: str) -> None: ...
