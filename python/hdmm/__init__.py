"""hdmm: what each electromechanical linear actuator (EMLA) and the battery of an electrified
heavy-duty crane must deliver, from Python.

A thin layer over the C++ library of the `hdmm` CLI: the same config loader, the same study,
the same numbers. SI units throughout; every key and column names its unit.

    import hdmm
    cfg = hdmm.Config.from_file("configs/xs031.yaml")
    cfg.set("emla.actuators.lift.screw.lead_m", 0.012)   # validated at once
    result = hdmm.study(cfg)                             # the GIL is released meanwhile
    result.summary["sizing"]["battery"][-1]["capacity_Wh"]
    result.timeseries(200)["lift_power_W"]               # numpy, no copy
    sel = hdmm.select(cfg, "catalogues/sample")          # hdmm select's search
    sel.front[0]["energy_J"], sel.front[0]["parts"]["lift"]["motor"]

Bad input raises hdmm.ConfigError with the CLI's one-line message.
"""

import os as _os
import warnings as _warnings
from typing import Any, Iterable, Literal, Optional, Union, overload

from hdmm import _core
from hdmm._core import Config, ConfigError, Emla, Kinematics, Selection, Study

# A Config, or the path of a config file.
_ConfigLike = Union[Config, str, bytes, _os.PathLike[str], _os.PathLike[bytes]]
_Path = Union[str, bytes, _os.PathLike[str], _os.PathLike[bytes]]
# One actuator's catalogue ids: (motor, gearhead, screw), or a dict of exactly those keys.
_Parts = Union[tuple[str, str, str], list[str], dict[str, str]]
_Search = Optional[Literal["exhaustive", "nsga2"]]

__version__ = _core.__version__
git_commit = _core.git_commit

__all__ = ["Config", "ConfigError", "ConfigView", "Emla", "HdmmWarning", "Kinematics",
           "Selection", "SelectionProblem", "Study", "emla", "evaluate_candidates", "kinematics",
           "select", "study"]


class HdmmWarning(UserWarning):
    """A warning of a run, as the CLI prints it after 'warning: ' (e.g. a near-singular pose)."""


class ConfigView:
    """A mapping or a sequence of a Config, read and changed by attribute or index, each value
    by its key path: cfg.emla.actuators.lift.screw.lead_m reads "emla.actuators.lift.screw.
    lead_m", cfg.emla.actuators.lift.screw.lead_m = 0.012 is cfg.set of it (validated at
    once), cfg.machine.bodies[0].name reads "machine.bodies[0].name". A mapping or sequence
    reads as another view; the view reads the config when used, so it sees later changes.
    """

    __slots__ = ("_config", "_path")

    def __init__(self, config: Config, path: str) -> None:
        object.__setattr__(self, "_config", config)
        object.__setattr__(self, "_path", path)

    def _key(self, key: Union[str, int]) -> str:
        if isinstance(key, int) and not isinstance(key, bool):
            if key < 0:
                raise IndexError(f"{self._path}[{key}]: a sequence index is >= 0")
            return f"{self._path}[{key}]"
        return f"{self._path}.{key}" if self._path else str(key)

    def _read(self, path: str) -> Any:
        value = self._config.get(path)
        return ConfigView(self._config, path) if isinstance(value, (dict, list)) else value

    def __getattr__(self, key: str) -> Any:
        if key.startswith("__"):
            raise AttributeError(key)
        try:
            return self._read(self._key(key))
        except KeyError:
            raise AttributeError(f"{self._key(key)}: not in the config") from None

    def __setattr__(self, key: str, value: Any) -> None:
        self._config.set(self._key(key), value)

    def __getitem__(self, key: Union[str, int]) -> Any:
        return self._read(self._key(key))

    def __setitem__(self, key: Union[str, int], value: Any) -> None:
        self._config.set(self._key(key), value)

    def __len__(self) -> int:
        return len(self._config.get(self._path))

    def __dir__(self) -> list[str]:
        value = self._config.get(self._path)
        return list(value) if isinstance(value, dict) else []

    def to_python(self) -> Union[dict[str, Any], list[Any]]:
        """The mapping or sequence as a dict or a list."""
        return self._config.get(self._path)

    def __repr__(self) -> str:
        return f"hdmm.ConfigView({self._path!r}: {self._config.get(self._path)!r})"


def _config_getattr(self: Config, key: str) -> Any:
    """cfg.<section>: a ConfigView of a top-level section (or its value)."""
    if key.startswith("_"):
        raise AttributeError(key)
    return ConfigView(self, "").__getattr__(key)


Config.__getattr__ = _config_getattr


def _config(config: _ConfigLike, emla: bool = True) -> Config:
    """A Config, or a path to a config file."""
    if isinstance(config, Config):
        return config
    if isinstance(config, (str, bytes, _os.PathLike)):
        return Config.from_file(config, emla=emla)
    raise TypeError(f"expected an hdmm.Config or a path to a config file, got {type(config)!r}")


def _warn(lines: Iterable[str]) -> None:
    for line in lines:
        _warnings.warn(line, HdmmWarning, stacklevel=3)


def study(config: _ConfigLike, threads: Optional[int] = None) -> Study:
    """Runs the study of `hdmm run` on a Config (or a config file): the motion, the payload
    sweep with the exact payload derivatives, the actuator and the battery sizing. No files are
    written. threads: for the sweep (default: one per core); the results do not depend on it.

    Returns an hdmm.Study: .summary is the CLI's summary.json as a dict (the same numbers, bit
    for bit), .timeseries(payload_kg) the CLI's timeseries CSV as numpy arrays. Its warnings
    are issued as HdmmWarning. Raises ConfigError as the CLI does, also for a motion the
    machine cannot follow.
    """
    result = _core.study(_config(config), threads=threads)
    _warn(result.warnings)
    return result


def kinematics(config: _ConfigLike, payload_kg: Optional[float] = None) -> Kinematics:
    """The motion along the config's trajectory and the actuator load forces at payload_kg
    (default: the machine's payload, kg), as `hdmm kinematics` computes them. Returns an
    hdmm.Kinematics: .arrays holds t_s (s), the TCP reference and achieved position, velocity
    and acceleration (m, m/s, m/s^2; rows x 3), jacobian_condition (dimensionless), and per
    actuator stroke_m (m), velocity_m_s (m/s), acceleration_m_s2 (m/s^2) and force_N (N; rows
    x actuators, in the order of .actuators).
    """
    result = _core.kinematics(_config(config, emla=False), payload_kg=payload_kg)
    _warn(result.warnings)
    return result


def emla(config: _ConfigLike, payload_kg: Optional[float] = None,
         regeneration_to_battery: bool = True) -> Emla:
    """Every actuator's EMLA along the config's motion at payload_kg (default: the machine's
    payload, kg), as `hdmm emla` computes it; regeneration_to_battery=False sends regenerated
    power to a brake resistor (the CLI's --no-regeneration). Returns an hdmm.Emla: .series maps
    each actuator's name to the columns of the CLI's emla_<actuator>.csv (units in the names:
    t_s, force_N, speed_m_s, ..., current_A, voltage_V, battery_power_W, every loss in W,
    field_weakening as bool, envelope as str) as read-only numpy arrays.
    """
    result = _core.emla(_config(config), payload_kg=payload_kg,
                        regeneration_to_battery=regeneration_to_battery)
    _warn(result.warnings)
    return result


class SelectionProblem:
    """The selection problem of `hdmm select` for a Config (or a config file) with a selection
    section and a catalogue folder (motors.yaml, gearheads.yaml, screws.yaml), set up once: the
    study's motion, the checks at the largest payload of the study's grid (.payload_kg, kg).
    Setting it up is the expensive part; select() and evaluate() reuse it.

    It pickles as its inputs (the Config, as its text and changes, and the catalogue folder as
    an absolute path) and is set up again when unpickled, e.g. on another process.
    Raises ConfigError with the CLI's one-line message for a bad config or catalogue.
    """

    def __init__(self, config: _ConfigLike, catalogue_folder: _Path) -> None:
        config = _config(config).copy()
        self._config = config
        self._catalogue = _os.fspath(catalogue_folder)
        self._core = _core.SelectionProblem(config, self._catalogue)
        _warn(self._core.warnings)

    @property
    def actuators(self) -> list[str]:
        """The actuators' names, in the machine's order."""
        return self._core.actuators

    @property
    def payload_kg(self) -> float:
        """The payload the checks are made at, kg."""
        return self._core.payload_kg

    def select(self, search: _Search = None) -> Selection:
        """Searches the catalogue as `hdmm select` does; search: "exhaustive", "nsga2" or None
        (the config's). Returns an hdmm.Selection. Ctrl-C stops the search."""
        return self._core.select(search=search)

    @overload
    def evaluate(self, candidates: dict[str, _Parts]) -> dict[str, Any]: ...

    @overload
    def evaluate(self, candidates: Iterable[dict[str, _Parts]]) -> list[dict[str, Any]]: ...

    def evaluate(self, candidates: Union[dict[str, _Parts], Iterable[dict[str, _Parts]]]
                 ) -> Union[dict[str, Any], list[dict[str, Any]]]:
        """Evaluates part choices: a candidate is a dict from every actuator's name to its
        parts' catalogue ids, (motor, gearhead, screw) or {"motor": ..., "gearhead": ...,
        "screw": ...} (a design's "parts"). Given one candidate, returns one dict; given a
        sequence, a list. Each dict: feasible, energy_J (per cycle at the battery, J),
        peak_dc_power_W (W), shift_energy_J (J; 0 unless shift_energy_J is an objective),
        mass_kg (kg), price_EUR (EUR), binding (the check of the highest utilisation, "lift:
        thermal"), binding_utilisation_percent (%), parts, and per actuator (actuators) its
        energy_J per cycle (J), mass_kg (kg), price_EUR (EUR), pass and
        checks_utilisation_percent (by check key, %). An
        unknown actuator or part id raises ValueError naming the actuator, the field and the
        id."""
        if isinstance(candidates, dict):
            return self._core.evaluate([candidates])[0]
        return self._core.evaluate(candidates)

    @overload
    def check(self, candidates: dict[str, _Parts]) -> None: ...

    @overload
    def check(self, candidates: Iterable[dict[str, _Parts]]) -> None: ...

    def check(self, candidates: Union[dict[str, _Parts], Iterable[dict[str, _Parts]]]) -> None:
        """Checks part choices as evaluate() does (every actuator named once, every id in the
        catalogue), evaluating none: raises ValueError for the first bad one."""
        self._core.check([candidates] if isinstance(candidates, dict) else candidates)

    def __reduce__(self) -> tuple[type, tuple[Config, str]]:
        # The Config pickles as its text and changes; the problem is set up again from them.
        return (SelectionProblem, (self._config, _os.path.abspath(self._catalogue)))

    def __repr__(self) -> str:
        return f"hdmm.SelectionProblem({self._config.name!r}, {self._catalogue!r})"


def select(config: _ConfigLike, catalogue_folder: _Path, *, search: _Search = None) -> Selection:
    """`hdmm select` on a Config (or a config file) and a catalogue folder, no files written:
    every actuator's motor, gearhead and screw for the study's duty at its largest payload.
    search: "exhaustive", "nsga2" or None (the config's selection.search). The GIL is released
    during the search; Ctrl-C stops it.

    Returns an hdmm.Selection: .summary is the CLI's selection.json as a dict (bit for bit, but
    search_s, the search's wall time in s), .designs the kept feasible designs best first
    (dicts: rank, on_front, config, feasible, energy_J per cycle in J, mass_kg in kg,
    price_EUR in EUR, peak_dc_power_W in W, shift_energy_J in J, binding,
    binding_utilisation_percent in %, parts by
    actuator, actuators' checks), .front those on the Pareto front, .closest the least
    infeasible candidate when none is feasible (else None), .exact, .search_notes, .feasible.
    Raises ConfigError with the CLI's one-line message for a bad config or catalogue.
    """
    return SelectionProblem(config, catalogue_folder).select(search=search)


@overload
def evaluate_candidates(config: _ConfigLike, catalogue_folder: _Path,
                        candidates: dict[str, _Parts]) -> dict[str, Any]: ...


@overload
def evaluate_candidates(config: _ConfigLike, catalogue_folder: _Path,
                        candidates: Iterable[dict[str, _Parts]]) -> list[dict[str, Any]]: ...


def evaluate_candidates(config: _ConfigLike, catalogue_folder: _Path,
                        candidates: Union[dict[str, _Parts], Iterable[dict[str, _Parts]]]
                        ) -> Union[dict[str, Any], list[dict[str, Any]]]:
    """Evaluates part choices on the selection problem of `hdmm select` (set up once for all of
    them): see SelectionProblem.evaluate. For many calls on one config, make a
    SelectionProblem once and call its evaluate()."""
    return SelectionProblem(config, catalogue_folder).evaluate(candidates)
