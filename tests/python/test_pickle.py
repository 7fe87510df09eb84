"""Pickling: a Config round-trips to an equal config (every value, the same study bit for bit);
a Study and a Kinematics round-trip to plain data with the same API and the same values, bit
for bit, the original objects being the independent route."""

import pickle

import numpy as np
import pytest

import hdmm
from conftest import REFERENCE

LEAD = "emla.actuators.lift.screw.lead_m"
PROTOCOLS = [pickle.DEFAULT_PROTOCOL, 5]
# The reference config's finite-difference warnings are compared in test_study.py.
pytestmark = pytest.mark.filterwarnings("ignore::hdmm.HdmmWarning")


def key_paths(value, path=""):
    """Every key path of a config's dict (mappings and sequences, down to the scalars)."""
    yield path
    if isinstance(value, dict):
        for k, v in value.items():
            yield from key_paths(v, f"{path}.{k}" if path else k)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from key_paths(v, f"{path}[{i}]")


def round_trip(obj, protocol):
    if protocol >= 5:  # with out-of-band buffers, as Dask sends numpy arrays
        buffers = []
        data = pickle.dumps(obj, protocol=protocol, buffer_callback=buffers.append)
        return pickle.loads(data, buffers=buffers)
    return pickle.loads(pickle.dumps(obj, protocol=protocol))


def same_columns(a, b):
    assert list(a) == list(b)
    for name in a:
        if a[name] is None:
            assert b[name] is None, name
            continue
        assert a[name].dtype == b[name].dtype, name
        assert a[name].shape == b[name].shape, name
        # Bit for bit: NaN where NaN, and the same bytes everywhere (NaN payloads included).
        assert np.array_equal(a[name], b[name], equal_nan=True), name
        assert np.ascontiguousarray(a[name]).tobytes() == np.ascontiguousarray(b[name]).tobytes()
        assert not b[name].flags.writeable, name


def same_study(a, b):
    assert b.summary_json == a.summary_json
    assert b.summary == a.summary
    assert b.warnings == a.warnings
    assert b.actuators == a.actuators
    assert b.feasible == a.feasible
    assert np.array_equal(b.payloads_kg, a.payloads_kg)
    assert not b.payloads_kg.flags.writeable
    assert b.series_payloads_kg == a.series_payloads_kg
    for m in a.series_payloads_kg:
        same_columns(a.timeseries(m), b.timeseries(m))


@pytest.fixture(scope="module")
def changed_config():
    cfg = hdmm.Config.from_file(str(REFERENCE))
    cfg.set(LEAD, 0.012)
    cfg.set("study.series_payloads_kg", [0, 50])  # on both grids: the file's and the next
    cfg.set("study.payload_grid_kg", {"from": 0, "to": 100, "step": 25})
    cfg.set("emla.actuators.tilt.screw.lead_m", 0.008)
    return cfg


@pytest.fixture(scope="module")
def changed_study(changed_config):
    return hdmm.study(changed_config)


@pytest.mark.parametrize("protocol", PROTOCOLS)
def test_config_round_trip_is_an_equal_config(changed_config, protocol):
    cfg = changed_config
    back = round_trip(cfg, protocol)
    assert isinstance(back, hdmm.Config)
    assert (back.yaml, back.name, back.base_dir, back.sections) == (
        cfg.yaml, cfg.name, cfg.base_dir, cfg.sections)
    assert back.changes == cfg.changes
    assert len(back.changes) == 4
    assert back.to_dict() == cfg.to_dict()
    if protocol == 5:  # every key path read one by one too (once: a few ms each)
        paths = list(key_paths(cfg.to_dict()))
        assert len(paths) > 100  # every value of the reference config, not a few
        for path in paths:
            assert back.get(path) == cfg.get(path), path
    assert back.get(LEAD) == 0.012
    # Independent of the original: a change to one leaves the other.
    back.set(LEAD, 0.02)
    assert cfg.get(LEAD) == 0.012


def test_config_from_yaml_keeps_name_base_dir_and_sections(tmp_path):
    text = REFERENCE.read_text(encoding="utf-8")
    cfg = hdmm.Config.from_yaml(text, name="xs031 text", base_dir=tmp_path, emla=False)
    cfg.set("trajectory.turns", 2)
    back = round_trip(cfg, 5)
    assert (back.name, back.base_dir, back.sections) == (
        "xs031 text", str(tmp_path), {"trajectory": True, "emla": False})
    assert back.changes == [("trajectory.turns", 2)]


def test_changes_of_every_kind_round_trip():
    # A string, a float's shortest text, an int, a mapping and a sequence: each change comes
    # back as it was put (its kind and its text), so that the config loads the same.
    cfg = hdmm.Config.from_file(str(REFERENCE))
    cfg.set("study.regeneration", "battery")
    cfg.set(LEAD, 0.1 + 0.2)  # 0.30000000000000004
    cfg.set("study.output_rate_hz", 50)
    cfg.set("study.series_payloads_kg", [0, 100])
    cfg.set("study.payload_grid_kg", {"from": 0, "to": 100, "step": 50})
    back = round_trip(cfg, 5)
    assert back.changes == cfg.changes
    assert [type(v) for _, v in back.changes] == [str, float, int, list, dict]
    assert back.get(LEAD) == 0.1 + 0.2
    assert back.get("study.output_rate_hz") == 50


def test_pickled_config_gives_the_same_study(changed_config, changed_study):
    back = round_trip(changed_config, 5)
    same_study(changed_study, hdmm.study(back))
    # Not an empty comparison: the changed grid and the kept series are there.
    assert list(changed_study.payloads_kg) == [0.0, 25.0, 50.0, 75.0, 100.0]
    assert changed_study.series_payloads_kg == [0.0, 50.0]


@pytest.mark.parametrize("protocol", PROTOCOLS)
def test_study_round_trip_has_the_same_values(changed_study, protocol):
    back = round_trip(changed_study, protocol)
    assert isinstance(back, hdmm.Study)
    same_study(changed_study, back)
    # The C++ time of the run it came from (not of the unpickling).
    assert back.compute_s == changed_study.compute_s > 0
    # Some efficiencies are undefined (NaN): equal_nan above compared them.
    assert np.isnan(back.timeseries(0)["lift_efficiency_dc"]).any()
    # An unpickled study pickles again to the same data.
    same_study(changed_study, round_trip(back, protocol))
    with pytest.raises(KeyError, match="no time series kept"):
        back.timeseries(25)


def test_study_pickles_to_plain_data(changed_study):
    state = changed_study.__getstate__()
    assert set(state) == {"summary_json", "warnings", "actuators", "payloads_kg", "series",
                          "feasible", "compute_s"}
    assert isinstance(state["summary_json"], str)
    assert [m for m, _ in state["series"]] == [0.0, 50.0]
    # Plain data only: it unpickles without the C++ result types (only numpy needed).
    assert b"Study" not in pickle.dumps(state, protocol=5)


@pytest.mark.parametrize("protocol", PROTOCOLS)
def test_kinematics_round_trip_has_the_same_values(changed_config, protocol):
    k = hdmm.kinematics(changed_config, payload_kg=40.0)
    back = round_trip(k, protocol)
    assert isinstance(back, hdmm.Kinematics)
    same_columns(k.arrays, back.arrays)
    assert back.arrays["force_N"].shape == (len(k.arrays["t_s"]), 3)
    for attr in ("actuators", "payload_kg", "max_tracking_error_m", "max_condition", "warnings"):
        assert getattr(back, attr) == getattr(k, attr), attr
    assert back.payload_kg == 40.0
