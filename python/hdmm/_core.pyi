"""The C++ core of hdmm: configs validated by the CLI's loader, studies, motions and selections.

Hand-written types of the pybind11 module (python/src/*_binding.cpp); tests/python/test_stubs.py
checks them against the module. SI units throughout, each named in its key or column.
"""

from collections.abc import Iterable
from os import PathLike
from typing import Any, Literal, Optional, TypeAlias, Union

import numpy
from numpy.typing import NDArray

_Path: TypeAlias = Union[str, bytes, PathLike[str], PathLike[bytes]]
# A pickled Config change: (kind, scalar text, items, entries), lossless.
_ChangeState: TypeAlias = tuple[int, str, list[Any], list[tuple[str, Any]]]
# A pickled Config: (yaml, name, base_dir, trajectory, emla, changes).
_ConfigState: TypeAlias = tuple[str, str, str, bool, bool, list[tuple[str, _ChangeState]]]
# One actuator's catalogue ids: (motor, gearhead, screw), or a dict of exactly those keys.
_Parts: TypeAlias = Union[tuple[str, str, str], list[str], dict[str, str]]

__version__: str
"""The version of hdmm (the CLI's --version)."""

def git_commit() -> str:
    """The git commit hdmm was built from (or 'unknown')."""

class ConfigError(ValueError):
    """Bad input in a config, with the CLI's one-line message and its parts (None where absent)."""

    message: Optional[str]
    """The one-line message, as str(error) (None only on an error not raised by hdmm)."""
    file: Optional[str]
    """The file of the bad input."""
    line: Optional[int]
    """Its line, 1-based."""
    column: Optional[int]
    """Its column, 1-based."""
    key: Optional[str]
    """The key path of the bad value, e.g. 'emla.actuators.lift.screw.lead_m'."""
    value: Optional[str]
    """The value found, as the message shows it (in the key's SI unit)."""
    expected: Optional[str]
    """What was expected, as the message says it (in the key's SI unit)."""

class Config:
    """A study config validated by the CLI's loader; SI values, units in the keys (lead_m: m)."""

    @staticmethod
    def from_file(path: _Path, *, trajectory: bool = True, emla: bool = True) -> Config:
        """A config file (YAML, SI units); relative file names in it are relative to its folder."""
    @staticmethod
    def from_yaml(
        text: str,
        *,
        base_dir: Optional[_Path] = None,
        name: str = "<yaml>",
        trajectory: bool = True,
        emla: bool = True,
    ) -> Config:
        """A config given as YAML text (SI units); relative file names against base_dir."""
    @staticmethod
    def from_dict(
        d: dict[str, Any],
        *,
        base_dir: Optional[_Path] = None,
        name: str = "<dict>",
        trajectory: bool = True,
        emla: bool = True,
    ) -> Config:
        """A config given as a dict as a YAML file would give it (SI units, named in the keys)."""
    def get(self, key_path: str) -> Any:
        """The value at key_path, in the SI unit its key names; KeyError if not written."""
    def set(self, key_path: str, value: Any) -> None:
        """Puts value (in the SI unit its key names) at key_path, validated at once."""
    def __getitem__(self, key_path: str, /) -> Any:
        """cfg[key_path]: get(key_path), in the SI unit its key names."""
    def __setitem__(self, key_path: str, value: Any, /) -> None:
        """cfg[key_path] = value: set(key_path, value), in the SI unit its key names."""
    def __getattr__(self, key: str) -> Any:
        """cfg.<section>: a ConfigView of a top-level section (added by the hdmm package)."""
    def to_dict(self) -> dict[str, Any]:
        """The whole config, with every change, as a dict (SI units, named in the keys)."""
    def copy(self) -> Config:
        """An independent copy."""
    def __copy__(self) -> Config:
        """copy.copy(cfg): an independent copy."""
    def __deepcopy__(self, memo: Any, /) -> Config:
        """copy.deepcopy(cfg): an independent copy."""
    @property
    def name(self) -> str:
        """The file it was read from, or the name given."""
    @property
    def base_dir(self) -> str:
        """Where relative file names are resolved ('': the folder of the file)."""
    @property
    def yaml(self) -> str:
        """The text it was made from (the changes are in .changes)."""
    @property
    def sections(self) -> dict[str, bool]:
        """The sections validated besides the machine: {'trajectory': bool, 'emla': bool}."""
    @property
    def changes(self) -> list[tuple[str, Any]]:
        """The changes made by set(), in order: (key_path, value in its key's SI unit)."""
    def __getstate__(self) -> _ConfigState:
        """The pickled state: (yaml, name, base_dir, trajectory, emla, changes)."""
    def __setstate__(self, state: _ConfigState, /) -> None:
        """Loads the text of a pickled state and replays its changes."""
    def __repr__(self) -> str:
        """hdmm.Config(name, n changes)."""

class Study:
    """The results of hdmm.study: summary.json of `hdmm run` and its time series (SI units)."""

    @property
    def summary(self) -> dict[str, Any]:
        """The CLI's summary.json as a dict, bit for bit: units in the keys, None if undefined."""
    @property
    def summary_json(self) -> str:
        """The text of summary.json, as `hdmm run` writes it (units in the keys)."""
    @property
    def warnings(self) -> list[str]:
        """One line per warning, as the CLI prints them after 'warning: '."""
    @property
    def actuators(self) -> list[str]:
        """The actuators' names, in the machine's order (the timeseries columns' prefixes)."""
    @property
    def payloads_kg(self) -> NDArray[numpy.float64]:
        """The payload grid of the sweep, kg (read-only)."""
    @property
    def series_payloads_kg(self) -> list[float]:
        """The payloads whose time series were kept, kg."""
    def timeseries(
        self, payload_kg: float
    ) -> dict[str, Optional[NDArray[Union[numpy.float64, numpy.bool_]]]]:
        """timeseries_<m>kg.csv at payload_kg (kg) as read-only arrays, units in the columns."""
    @property
    def feasible(self) -> bool:
        """Every actuator passes every limit at the largest payload of the grid."""
    @property
    def compute_s(self) -> float:
        """The wall time of the study in C++ (config loading to summary), s."""
    def __getstate__(self) -> dict[str, Any]:
        """The pickled state: plain data (summary_json, warnings, arrays in SI units)."""
    def __setstate__(self, state: dict[str, Any], /) -> None:
        """A Study from a pickled state, with the same API and values."""

class Kinematics:
    """The results of hdmm.kinematics: the motion and the actuator load forces (SI units)."""

    @property
    def arrays(self) -> dict[str, NDArray[numpy.float64]]:
        """The motion as read-only arrays: t_s (s), tcp_* (m, m/s, m/s^2), force_N (N), ..."""
    @property
    def actuators(self) -> list[str]:
        """The actuators' names, in the order of the columns of the per-actuator arrays."""
    @property
    def payload_kg(self) -> float:
        """The payload of force_N, kg."""
    @property
    def max_tracking_error_m(self) -> float:
        """The largest distance between the TCP's reference and achieved positions, m."""
    @property
    def max_condition(self) -> float:
        """The largest condition number of the task Jacobian along the motion (dimensionless)."""
    @property
    def warnings(self) -> list[str]:
        """One line per warning, as the CLI prints them after 'warning: '."""
    def __getstate__(self) -> dict[str, Any]:
        """The pickled state: plain data (arrays in SI units, actuators, payload_kg in kg, ...)."""
    def __setstate__(self, state: dict[str, Any], /) -> None:
        """A Kinematics from a pickled state, with the same API and values."""

class Emla:
    """The results of hdmm.emla: every actuator's emla_<actuator>.csv columns (SI units)."""

    @property
    def series(
        self,
    ) -> dict[str, dict[str, NDArray[Union[numpy.float64, numpy.bool_, numpy.str_]]]]:
        """Per actuator, the columns of emla_<actuator>.csv (units in the names) as arrays."""
    @property
    def actuators(self) -> list[str]:
        """The actuators' names, in the machine's order (the keys of .series)."""
    @property
    def payload_kg(self) -> float:
        """The payload, kg."""
    @property
    def warnings(self) -> list[str]:
        """The motion's warnings, one line each, as the CLI prints them after 'warning: '."""

class Selection:
    """The results of hdmm.select: selection.json of `hdmm select` and its designs (SI units)."""

    @property
    def summary(self) -> dict[str, Any]:
        """The CLI's selection.json as a dict, bit for bit but search_s (wall time, s)."""
    @property
    def selection_json(self) -> str:
        """The text of selection.json, as `hdmm select` writes it (units in the keys)."""
    @property
    def designs(self) -> list[dict[str, Any]]:
        """The kept feasible designs, best first (energy_J in J, mass_kg in kg, price_EUR, ...)."""
    @property
    def front(self) -> list[dict[str, Any]]:
        """The designs on the Pareto front (dicts as .designs', units in the keys)."""
    @property
    def closest(self) -> Optional[dict[str, Any]]:
        """When no design is feasible: the one of the lowest binding utilisation (%); else None."""
    @property
    def exact(self) -> bool:
        """The front and .closest are exact for the whole catalogue (an exhaustive search)."""
    @property
    def search_notes(self) -> list[str]:
        """Why the search is not exact, one line each."""
    @property
    def feasible(self) -> bool:
        """At least one design passes every check."""

class SelectionProblem:
    """The selection problem of `hdmm select` (study, selection section, catalogue, motion)."""

    def __init__(self, config: Config, catalogue_folder: _Path) -> None:
        """Sets up the problem of a Config and a catalogue folder (SI units in both)."""
    def select(self, *, search: Optional[Literal["exhaustive", "nsga2"]] = None) -> Selection:
        """Searches the catalogue as `hdmm select` does (None: the config's selection.search)."""
    def evaluate(self, candidates: Iterable[dict[str, _Parts]]) -> list[dict[str, Any]]:
        """Evaluates part choices: dicts with energy_J (J/cycle), mass_kg (kg), price_EUR, ..."""
    def check(self, candidates: Iterable[dict[str, _Parts]]) -> None:
        """Raises ValueError for the first candidate evaluate would refuse; evaluates none."""
    @property
    def actuators(self) -> list[str]:
        """The actuators' names, in the machine's order."""
    @property
    def payload_kg(self) -> float:
        """The payload the checks are made at, kg."""
    @property
    def warnings(self) -> list[str]:
        """The motion's warnings, one line each, as the CLI prints them after 'warning: '."""

def study(config: Config, *, threads: Optional[int] = None) -> Study:
    """The study of `hdmm run` (motion, payload sweep in kg, sizing in SI units), no files."""

def kinematics(config: Config, *, payload_kg: Optional[float] = None) -> Kinematics:
    """The motion and the actuator load forces (N) at payload_kg (kg; default the machine's)."""

def emla(
    config: Config, *, payload_kg: Optional[float] = None, regeneration_to_battery: bool = True
) -> Emla:
    """Every actuator's EMLA along the motion at payload_kg (kg; default the machine's)."""
