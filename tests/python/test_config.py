"""hdmm.Config: the three ways of making one give the same study, values read back as the
file writes them, copies are independent; hdmm.kinematics against `hdmm kinematics`."""

import copy

import numpy as np
import pytest

import hdmm
from conftest import REFERENCE, python_study, read_csv, run_cli
from test_study import CSV_RTOL

LEAD = "emla.actuators.lift.screw.lead_m"


def without_provenance(summary):
    return {k: v for k, v in summary.items() if k not in ("config", "inputs")}


def test_from_yaml_is_the_study_of_the_file(reference_cli):
    cfg = hdmm.Config.from_yaml(REFERENCE.read_text(encoding="utf-8"), name=str(REFERENCE))
    result, _ = python_study(cfg)
    # The same text under the same name: the checksum in the summary is the file's too.
    assert result.summary == reference_cli.summary


def test_from_dict_of_the_file_is_the_same_study(reference_cli):
    d = hdmm.Config.from_file(str(REFERENCE)).to_dict()
    assert d["emla"]["actuators"]["lift"]["screw"]["lead_m"] == 0.01
    assert d["trajectory"]["type"] == "spiral"
    cfg = hdmm.Config.from_dict(d, name="xs031 as a dict")
    result, _ = python_study(cfg)
    assert result.summary["config"] == "xs031 as a dict"
    assert without_provenance(result.summary) == without_provenance(reference_cli.summary)


def test_from_dict_errors_name_the_key_and_a_line_of_its_text():
    d = hdmm.Config.from_file(str(REFERENCE)).to_dict()
    d["emla"]["actuators"]["lift"]["screw"]["lead_m"] = -1.0
    with pytest.raises(hdmm.ConfigError) as caught:
        hdmm.Config.from_dict(d)
    e = caught.value
    assert (e.file, e.key, e.value, e.expected) == ("<dict>", LEAD, "'-1.0'", "a number > 0 m")
    # The line is one of the text the dict is held as, and holds the value.
    d["emla"]["actuators"]["lift"]["screw"]["lead_m"] = 0.01
    text = hdmm.Config.from_dict(d).yaml
    assert text.splitlines()[e.line - 1].strip().startswith('"lead_m": ')


def test_get_reads_values_as_the_file_writes_them():
    cfg = hdmm.Config.from_file(str(REFERENCE))
    assert cfg.get(LEAD) == 0.01
    assert cfg[LEAD] == 0.01
    assert cfg.get("study.payload_grid_kg") == {"from": 0, "to": 200, "step": 10}
    assert cfg.get("study.series_payloads_kg") == [0, 50, 100, 150, 200]
    assert cfg.get("study.regeneration") == "battery"
    assert cfg.get("study.paper_step_kg") == 2e-24
    with pytest.raises(KeyError):
        cfg.get("study.no_such_key")


def test_set_through_indexing_and_copies_are_independent():
    cfg = hdmm.Config.from_file(str(REFERENCE))
    other = cfg.copy()
    deep = copy.deepcopy(cfg)
    cfg[LEAD] = np.float64(0.012)  # numpy numbers are numbers
    assert cfg[LEAD] == 0.012
    assert other[LEAD] == 0.01 and deep[LEAD] == 0.01
    cfg.set("study.payload_grid_kg", {"from": 0, "to": 200, "step": np.int64(50)})
    assert cfg.get("study.payload_grid_kg") == {"from": 0, "to": 200, "step": 50}
    assert [k for k, _ in cfg.changes] == [LEAD, "study.payload_grid_kg"]
    assert repr(cfg) == f"hdmm.Config({str(REFERENCE)!r}, 2 changes)"


def test_set_a_rate():
    cfg = hdmm.Config.from_file(str(REFERENCE))
    cfg.set("study.output_rate_hz", 50)
    assert cfg.get("study.output_rate_hz") == 50
    with pytest.raises(hdmm.ConfigError) as caught:
        cfg.set("study.output_rate_hz", 0)
    assert caught.value.key == "study.output_rate_hz"
    assert caught.value.expected == "a number > 0 Hz"
    assert cfg.get("study.output_rate_hz") == 50


def test_kinematics_equal_the_cli_csv_within_its_precision(tmp_path):
    out = tmp_path / "motion"
    done = run_cli(["kinematics", REFERENCE, "--out", out, "--payload-kg", 200], tmp_path)
    assert done.returncode == 0, done.stderr
    header, rows = read_csv(out / "kinematics.csv")
    table = np.array([[float(c) for c in row] for row in rows])
    column = {name: table[:, i] for i, name in enumerate(header)}

    k = hdmm.kinematics(hdmm.Config.from_file(str(REFERENCE)), payload_kg=200)
    a = k.arrays
    assert k.actuators == ["lift", "tilt", "telescope"]
    assert a["t_s"].shape == (len(rows),)
    # t_s is printed with 6 decimals, everything else with 10 significant digits.
    np.testing.assert_allclose(a["t_s"], column["t_s"], rtol=0, atol=5e-7 * (1 + 1e-6))

    def same(got, name):
        np.testing.assert_allclose(got, column[name], rtol=CSV_RTOL, atol=0, err_msg=name)

    for key, prefix, unit in [("tcp_ref_m", "tcp_ref_", "m"), ("tcp_ref_v_m_s", "tcp_ref_v", "m_s"),
                              ("tcp_ref_a_m_s2", "tcp_ref_a", "m_s2"), ("tcp_m", "tcp_", "m"),
                              ("tcp_v_m_s", "tcp_v", "m_s"), ("tcp_a_m_s2", "tcp_a", "m_s2")]:
        assert a[key].shape == (len(rows), 3)
        for i, axis in enumerate("xyz"):
            same(a[key][:, i], f"{prefix}{axis}_{unit}")
    same(a["jacobian_condition"], "jacobian_condition")
    for j, name in enumerate(k.actuators):
        for key, suffix in [("stroke_m", "stroke_m"), ("velocity_m_s", "velocity_m_s"),
                            ("acceleration_m_s2", "acceleration_m_s2"), ("force_N", "force_N")]:
            assert a[key].shape == (len(rows), 3)
            same(a[key][:, j], f"{name}_{suffix}")
    # Views of the samples, not copies.
    assert not a["stroke_m"].flags.owndata and not a["stroke_m"].flags.writeable


def test_key_paths_through_sequences():
    cfg = hdmm.Config.from_file(str(REFERENCE))
    assert cfg.get("machine.bodies[0].name") == "base"
    mass = "machine.bodies[0].inertials[0].mass_kg"
    assert cfg.get(mass) == 307.29601379
    with pytest.raises(hdmm.ConfigError) as caught:
        cfg.set(mass, -1)
    assert caught.value.key == mass
    assert caught.value.expected == "a number > 0 kg"
    with pytest.raises(hdmm.ConfigError) as caught:
        cfg.set("machine.bodies[99].name", "x")
    assert caught.value.key == "machine.bodies"
    assert caught.value.expected == "a sequence of more than 99 (the key path goes on with [99])"
    with pytest.raises(KeyError):
        cfg.get("machine.bodies[99]")


def test_values_as_attributes():
    cfg = hdmm.Config.from_file(str(REFERENCE))
    screw = cfg.emla.actuators.lift.screw
    assert isinstance(screw, hdmm.ConfigView)
    assert screw.lead_m == cfg.get(LEAD) == 0.01
    screw.lead_m = 0.012
    assert cfg.get(LEAD) == 0.012 and cfg.changes == [(LEAD, 0.012)]
    with pytest.raises(hdmm.ConfigError) as caught:
        cfg.emla.actuators.lift.screw.lead_m = -1
    assert caught.value.key == LEAD
    assert cfg.emla.actuators.lift.screw.lead_m == 0.012
    assert cfg.machine.bodies[0].name == cfg.get("machine.bodies[0].name") == "base"
    assert cfg.study["payload_grid_kg"].to_python() == {"from": 0, "to": 200, "step": 10}
    assert len(cfg.machine.bodies) == len(cfg.get("machine.bodies"))
    with pytest.raises(AttributeError):
        cfg.emla.actuators.lift.screw.leed_m
    with pytest.raises(AttributeError):
        cfg.no_such_section


def waypoints_config():
    """The reference config with its trajectory replaced by waypoints.csv (relative)."""
    text = REFERENCE.read_text(encoding="utf-8")
    start, end = text.index("trajectory:\n  type: spiral"), text.index("\nik:\n")
    return text[:start] + "trajectory:\n  type: csv_waypoints\n  file: waypoints.csv\n" + text[end:]


def test_relative_files_of_a_yaml_text_are_found_in_base_dir(tmp_path, monkeypatch):
    data = tmp_path / "data"
    data.mkdir()
    # Two waypoints in the crane's plane z = -0.0092303 m (its TCP offset), 1 s apart.
    (data / "waypoints.csv").write_text("t_s,x_m,y_m,z_m\n0,2.75,0.75,-0.0092303\n"
                                        "1,3,0.8,-0.0092303\n", encoding="utf-8")
    (data / "crane.yaml").write_text(waypoints_config(), encoding="utf-8")
    from_text = hdmm.kinematics(hdmm.Config.from_yaml(waypoints_config(), base_dir=data,
                                                      emla=False))
    # The file's own route: relative to the folder of the config file.
    from_file = hdmm.kinematics(hdmm.Config.from_file(data / "crane.yaml", emla=False))
    assert from_text.arrays["t_s"][-1] == 1.0
    for key in ("t_s", "stroke_m", "force_N"):
        np.testing.assert_array_equal(from_text.arrays[key], from_file.arrays[key])
    # Without base_dir: the current folder when the config is made.
    monkeypatch.chdir(tmp_path)
    with pytest.raises(hdmm.ConfigError) as caught:
        hdmm.Config.from_yaml(waypoints_config(), emla=False)
    assert caught.value.key == "trajectory.file"
    assert caught.value.expected == f"an existing CSV file (looked for '{tmp_path}/waypoints.csv')"
