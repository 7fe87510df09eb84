"""hdmm.emla against `hdmm emla` of the same build on the short reference duty (one turn of the
spiral at 500 Hz): every column of every actuator's emla_<actuator>.csv."""

import math

import numpy as np
import pytest

import hdmm
from conftest import read_csv, run_cli, short_reference_text

# The CLI prints t_s with "%.6f" (within half a unit of its 6th decimal: 5e-7 s absolute) and
# every other number with "%.10g" (within half a unit of its 10th significant digit: 5e-10
# relative, plus the last bit of the parse of the decimal text); an empty cell is a value that
# is not finite.
T_ATOL_S = 5e-7 * (1 + 1e-6)
CSV_RTOL = 5e-10 * (1 + 1e-6)


@pytest.fixture(scope="session")
def emla_config(tmp_path_factory):
    folder = tmp_path_factory.mktemp("emla")
    config = folder / "short.yaml"
    config.write_text(short_reference_text(), encoding="utf-8")
    return config


def cli_emla(config, out, *flags):
    """The CSVs `hdmm emla CONFIG --out OUT FLAGS` wrote: {actuator: (header, rows)}."""
    done = run_cli(["emla", config, "--out", out, *flags], cwd=config.parent)
    assert done.returncode == 0, done.stderr
    return {p.stem[len("emla_"):]: read_csv(p) for p in sorted(out.glob("emla_*.csv"))}


@pytest.fixture(scope="session")
def cli_at_150(emla_config):
    return cli_emla(emla_config, emla_config.parent / "at150", "--payload-kg", "150")


@pytest.fixture(scope="session")
def cli_no_regeneration(emla_config):
    return cli_emla(emla_config, emla_config.parent / "noregen", "--no-regeneration")


def assert_matches_csv(result, csvs):
    assert sorted(result.series) == sorted(csvs) == sorted(["lift", "tilt", "telescope"])
    for name, (header, rows) in csvs.items():
        columns = result.series[name]
        assert list(columns) == header, name
        assert len(rows) == 3142  # 6.283 s at 500 Hz
        for i, column in enumerate(header):
            cells = [row[i] for row in rows]
            got = columns[column]
            assert got.shape == (len(rows),), column
            assert not got.flags.writeable, column
            if column == "field_weakening":
                assert got.dtype == np.bool_
                assert [("1" if v else "0") for v in got] == cells, column
            elif column == "envelope":
                assert list(got) == cells, column
            elif column == "t_s":
                assert np.allclose(got, [float(c) for c in cells], rtol=0, atol=T_ATOL_S)
            else:
                want = np.array([float(c) if c else math.nan for c in cells])
                defined = np.isfinite(want)
                assert np.array_equal(np.isfinite(got), defined), (name, column)
                error = np.abs(got[defined] - want[defined])
                assert np.all(error <= CSV_RTOL * np.abs(want[defined])), (name, column)


def test_series_equal_the_cli_csv_within_its_precision(emla_config, cli_at_150):
    result = hdmm.emla(str(emla_config), payload_kg=150)
    assert result.payload_kg == 150
    assert_matches_csv(result, cli_at_150)


def test_without_regeneration_at_the_machine_payload_as_the_cli(emla_config,
                                                                cli_no_regeneration):
    config = hdmm.Config.from_file(str(emla_config))
    result = hdmm.emla(config, regeneration_to_battery=False)
    assert result.payload_kg == config.get("machine.payload.mass_kg") == 0
    assert_matches_csv(result, cli_no_regeneration)
    # Not the same as with regeneration: power is burnt in the brake resistor somewhere.
    assert max(result.series["lift"]["brake_power_W"]) > 0
    regenerating = hdmm.emla(config)
    assert max(regenerating.series["lift"]["brake_power_W"]) == 0


@pytest.mark.parametrize("payload", [-1.0, math.nan, math.inf])
def test_a_bad_payload_is_refused(emla_config, payload):
    with pytest.raises(ValueError, match="^payload_kg: got .*, expected a mass >= 0 kg$"):
        hdmm.emla(str(emla_config), payload_kg=payload)
