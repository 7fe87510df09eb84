"""Shared fixtures of the Python package's tests: the CLI of the same build (build/app/hdmm,
or $HDMM_BUILD_DIR/app/hdmm) as the independent route, and the reference study run both ways
once per session."""

import csv
import json
import os
import pathlib
import subprocess
import warnings

import pytest

import hdmm

REPO = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("HDMM_BUILD_DIR", REPO / "build"))
CLI = BUILD / "app" / "hdmm"
REFERENCE = REPO / "configs" / "xs031.yaml"
CLI_TIMEOUT_S = 300  # a bound on each CLI run, so that a hung run fails its test


def short_reference_text():
    """The reference config on the short duty of the CLI's selection tests
    (tests/app/test_select_command.cpp): one turn of the spiral at 500 Hz, payloads 0 and
    200 kg, without its selection section."""
    text = REFERENCE.read_text(encoding="utf-8")
    text = text[:text.index("\nselection:") + 1]
    for old, new in [("payload_grid_kg: {from: 0, to: 200, step: 10}",
                      "payload_grid_kg: {from: 0, to: 200, step: 200}"),
                     ("series_payloads_kg: [0, 50, 100, 150, 200]", "series_payloads_kg: [200]"),
                     ("turns: 4", "turns: 1"),
                     ("duration_s: 25.132741228718345", "duration_s: 6.283185307179586"),
                     ("sample_rate_hz: 1000", "sample_rate_hz: 500")]:
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


def run_cli(args, cwd):
    """Runs `hdmm ARGS` in cwd; returns the completed process (stdout, stderr as text)."""
    assert CLI.is_file(), f"the CLI is not built: {CLI}"
    return subprocess.run([str(CLI), *map(str, args)], cwd=cwd, capture_output=True,
                          encoding="utf-8", timeout=CLI_TIMEOUT_S, check=False)


def cli_error(args, cwd):
    """The message of the one error line the CLI prints ("error: <message>") for bad input."""
    done = run_cli(args, cwd)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), done.stderr
    return lines[0][len("error: "):]


class CliStudy:
    """What `hdmm run CONFIG --no-figures` wrote: summary.json's text, the results folder and
    the warning lines it printed (without "warning: ")."""

    def __init__(self, config, out_dir):
        self.folder = pathlib.Path(out_dir) / "results"
        done = run_cli(["run", config, "--out", self.folder, "--no-figures"], cwd=out_dir)
        assert done.returncode == 0, done.stderr
        self.summary_text = (self.folder / "summary.json").read_text(encoding="utf-8")
        self.summary = json.loads(self.summary_text)
        self.warnings = [line[len("warning: "):] for line in done.stderr.splitlines()
                         if line.startswith("warning: ")]


def python_study(config, **kwargs):
    """hdmm.study(config), with the warnings it issued: (result, their texts)."""
    with warnings.catch_warnings(record=True) as issued:
        warnings.simplefilter("always")
        result = hdmm.study(config, **kwargs)
    assert all(issubclass(w.category, hdmm.HdmmWarning) for w in issued)
    return result, [str(w.message) for w in issued]


def read_csv(path):
    """A CSV file as its header and its rows of cells (text)."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.fixture(scope="session")
def reference_cli(tmp_path_factory):
    """The reference study by the CLI."""
    return CliStudy(str(REFERENCE), tmp_path_factory.mktemp("cli"))


@pytest.fixture(scope="session")
def reference_study():
    """The reference study by the Python package, from the same file as the CLI's: (result,
    the warnings it issued)."""
    return python_study(hdmm.Config.from_file(str(REFERENCE)))
