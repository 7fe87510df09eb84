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

__all__ = ["Config", "ConfigError", "HdmmWarning", "Kinematics", "Study", "kinematics", "study"]


class HdmmWarning(UserWarning):
    """A warning of a run, as the CLI prints it after 'warning: ' (e.g. a near-singular pose)."""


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
