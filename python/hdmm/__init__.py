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

Bad input raises hdmm.ConfigError with the CLI's one-line message.
"""

import os as _os
import warnings as _warnings

from hdmm import _core
from hdmm._core import Config, ConfigError, Kinematics, Study

__version__ = _core.__version__
git_commit = _core.git_commit

__all__ = ["Config", "ConfigError", "ConfigView", "HdmmWarning", "Kinematics", "Study",
           "kinematics", "study"]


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

    def __init__(self, config, path):
        object.__setattr__(self, "_config", config)
        object.__setattr__(self, "_path", path)

    def _key(self, key):
        if isinstance(key, int) and not isinstance(key, bool):
            if key < 0:
                raise IndexError(f"{self._path}[{key}]: a sequence index is >= 0")
            return f"{self._path}[{key}]"
        return f"{self._path}.{key}" if self._path else str(key)

    def _read(self, path):
        value = self._config.get(path)
        return ConfigView(self._config, path) if isinstance(value, (dict, list)) else value

    def __getattr__(self, key):
        if key.startswith("__"):
            raise AttributeError(key)
        try:
            return self._read(self._key(key))
        except KeyError:
            raise AttributeError(f"{self._key(key)}: not in the config") from None

    def __setattr__(self, key, value):
        self._config.set(self._key(key), value)

    def __getitem__(self, key):
        return self._read(self._key(key))

    def __setitem__(self, key, value):
        self._config.set(self._key(key), value)

    def __len__(self):
        return len(self._config.get(self._path))

    def __dir__(self):
        value = self._config.get(self._path)
        return list(value) if isinstance(value, dict) else []

    def to_python(self):
        """The mapping or sequence as a dict or a list."""
        return self._config.get(self._path)

    def __repr__(self):
        return f"hdmm.ConfigView({self._path!r}: {self._config.get(self._path)!r})"


def _config_getattr(self, key):
    """cfg.<section>: a ConfigView of a top-level section (or its value)."""
    if key.startswith("_"):
        raise AttributeError(key)
    return ConfigView(self, "").__getattr__(key)


Config.__getattr__ = _config_getattr


def _config(config, emla=True):
    """A Config, or a path to a config file."""
    if isinstance(config, Config):
        return config
    if isinstance(config, (str, bytes, _os.PathLike)):
        return Config.from_file(config, emla=emla)
    raise TypeError(f"expected an hdmm.Config or a path to a config file, got {type(config)!r}")


def _warn(lines):
    for line in lines:
        _warnings.warn(line, HdmmWarning, stacklevel=3)


def study(config, threads=None):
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


def kinematics(config, payload_kg=None):
    """The motion along the config's trajectory and the actuator load forces at payload_kg
    (default: the machine's payload, kg), as `hdmm kinematics` computes them. Returns an
    hdmm.Kinematics: .arrays holds t_s, the TCP reference and achieved position, velocity and
    acceleration (m, m/s, m/s^2; rows x 3), and per actuator stroke_m, velocity_m_s,
    acceleration_m_s2 and force_N (rows x actuators, in the order of .actuators).
    """
    result = _core.kinematics(_config(config, emla=False), payload_kg=payload_kg)
    _warn(result.warnings)
    return result
