"""examples/payload_study.ipynb runs top to bottom with nbclient (Debian's python3 kernel, the
package on its PYTHONPATH), and the numbers it prints are those of hdmm.study of the same
configs run here (the independent route)."""

import json

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

import hdmm  # noqa: E402
from conftest import REFERENCE, REPO  # noqa: E402

NOTEBOOK = REPO / "examples" / "payload_study.ipynb"
LEAD = "emla.actuators.lift.screw.lead_m"
CELL_TIMEOUT_S = 180  # a bound on each cell (the cluster's start and its studies included)

pytestmark = pytest.mark.filterwarnings("ignore::hdmm.HdmmWarning")


def test_notebook_is_stored_without_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert code
    assert all(c.outputs == [] and c.execution_count is None for c in code)


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # Runs in examples/ as a user's Jupyter would; the kernel inherits this environment
    # (PYTHONPATH: the package of this build).
    client = nbclient.NotebookClient(nb, timeout=CELL_TIMEOUT_S, kernel_name="python3",
                                     resources={"metadata": {"path": str(NOTEBOOK.parent)}})
    client.execute()
    return nb


def outputs(nb, kind):
    return [o for c in nb.cells if c.cell_type == "code" for o in c.outputs
            if o.output_type == kind]


def test_notebook_numbers_are_those_of_hdmm_study(executed):
    lines = [line for o in outputs(executed, "stream") for line in o.text.splitlines()
             if line.startswith("RESULT ")]
    assert len(lines) == 1
    got = json.loads(lines[0][len("RESULT "):])
    assert got["config"] == str(REFERENCE)
    assert got["leads_m"] == [0.008, 0.010, 0.012]
    assert got["cluster_identical"] is True
    base = hdmm.Config.from_file(str(REFERENCE))
    energy_at_max, feasible = {}, []
    for lead in got["leads_m"]:
        cfg = base.copy()
        cfg.set(LEAD, lead)
        result = hdmm.study(cfg)
        battery = result.summary["sizing"]["battery"]
        # Printed with json (the shortest text of each double): equal bit for bit.
        assert got["payloads_kg"] == [p["payload_kg"] for p in battery]
        assert got["cycle_energy_J"][str(lead)] == [p["cycle_energy_J"] for p in battery]
        assert got["feasible"][str(lead)] == result.feasible
        energy_at_max[lead] = battery[-1]["cycle_energy_J"]
        if result.feasible:
            feasible.append(lead)
    assert len(got["payloads_kg"]) == 21
    # The verdict: the cheapest at the largest payload among the leads that pass every limit.
    assert got["cheapest_lead_m"] == min(feasible, key=energy_at_max.get)
    verdicts = [o.data["text/markdown"] for o in outputs(executed, "display_data")
                if "text/markdown" in o.data]
    assert len(verdicts) == 1
    assert f"the {got['cheapest_lead_m'] * 1e3:.0f} mm lead is the cheapest" in verdicts[0]
    assert f"{energy_at_max[got['cheapest_lead_m']] / 1e3:.2f} kJ" in verdicts[0]


def test_notebook_plots_a_figure(executed):
    images = [o for o in outputs(executed, "display_data") if "image/png" in o.data]
    assert len(images) == 1
    assert outputs(executed, "error") == []
