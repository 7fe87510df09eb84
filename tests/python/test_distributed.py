"""hdmm.distributed.map_studies on a LocalCluster of 2 worker processes on loopback: the
results are those of hdmm.study here, bit for bit (the independent route), also when a worker
is killed in the middle of a study; errors come back as hdmm.ConfigError."""

import os
import signal
import threading
import time

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

import hdmm  # noqa: E402
import hdmm.distributed  # noqa: E402
from conftest import REFERENCE  # noqa: E402
from test_pickle import same_study  # noqa: E402

LEAD = "emla.actuators.lift.screw.lead_m"
WAIT_S = 60  # a bound on every wait on the cluster, so that a hung cluster fails the test
LEADS = [0.008, 0.010, 0.012]

pytestmark = [pytest.mark.filterwarnings("ignore::hdmm.HdmmWarning"),
              # Debian's tornado 6.2 under distributed 2022.12, not ours.
              pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")]


def short_config(grid_step_kg=50, turns=1):
    """The reference machine on a shortened spiral (turns of the reference's 2 pi s each) and
    payload grid 0 to 200 kg: a study of a fraction of a second."""
    cfg = hdmm.Config.from_file(str(REFERENCE))
    cfg.set("trajectory.turns", turns)
    cfg.set("trajectory.duration_s", turns * 2 * np.pi)
    cfg.set("study.series_payloads_kg", [0, 200])
    cfg.set("study.payload_grid_kg", {"from": 0, "to": 200, "step": grid_step_kg})
    return cfg


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       host="127.0.0.1", dashboard_address=None,
                                       timeout=WAIT_S)
    c = distributed.Client(cluster, timeout=WAIT_S)
    c.wait_for_workers(2, timeout=WAIT_S)
    yield c
    c.close(timeout=WAIT_S)
    cluster.close(timeout=WAIT_S)


def test_variations_equal_the_local_studies(client):
    base = short_config()
    variations = [{LEAD: x} for x in LEADS]
    got = hdmm.distributed.map_studies(client, variations, base=base, timeout=WAIT_S)
    assert len(got) == len(LEADS)
    for x, result in zip(LEADS, got):
        local = base.copy()
        local.set(LEAD, x)
        same_study(hdmm.study(local), result)
    # In the input order, and not all the same study: the lift's energy differs with the lead.
    energy = [r.summary["sweep"][-1]["actuators"]["lift"]["value"]["energy_J"] for r in got]
    assert len(set(energy)) == len(LEADS)


def test_configs_in_chunks_and_summaries_only(client):
    configs = []
    for x in LEADS + [0.009]:
        c = short_config()
        c.set(LEAD, x)
        configs.append(c)
    configs.append(configs[0])  # the same study twice: one pure key, two results
    got = hdmm.distributed.map_studies(client, configs, chunk=2, keep="summary",
                                       threads_per_study=2, timeout=WAIT_S)
    assert len(got) == len(configs)
    for c, result in zip(configs, got):
        local = hdmm.study(c, threads=1)
        assert result.summary_json == local.summary_json
        assert result.warnings == local.warnings
        assert np.array_equal(result.payloads_kg, local.payloads_kg)
        assert result.series_payloads_kg == []  # keep="summary"
    assert got[0].summary_json == got[-1].summary_json


def test_bad_variation_raises_before_anything_is_submitted():
    class NoCluster:
        def map(self, *args, **kwargs):
            raise AssertionError("submitted")

        gather = map

    variations = [{LEAD: 0.01}, {LEAD: 0.012}, {LEAD: -0.01}]
    with pytest.raises(hdmm.ConfigError) as caught:
        hdmm.distributed.map_studies(NoCluster(), variations, base=short_config())
    # The loader's message, as for Config.set here.
    assert (caught.value.key, caught.value.value) == (LEAD, "'-0.01'")
    with pytest.raises(TypeError, match=r"configs_or_variations\[1\]"):
        hdmm.distributed.map_studies(NoCluster(), [short_config(), {LEAD: 0.01}])


def test_worker_config_error_comes_back_as_config_error(client):
    # Valid to the loader, but the motion leaves the workspace: the study's error, on a worker.
    bad = short_config()
    bad.set("trajectory.radius_end_m", 5.0)
    with pytest.raises(hdmm.ConfigError) as local:
        hdmm.study(bad)
    with pytest.raises(hdmm.ConfigError) as remote:
        hdmm.distributed.map_studies(client, [short_config(), bad], timeout=WAIT_S)
    e, f = remote.value, local.value
    assert str(e) == str(f)
    assert (e.file, e.line, e.column, e.key, e.value, e.expected) == (
        f.file, f.line, f.column, f.key, f.value, f.expected)
    assert e.key == "trajectory"


def executing(dask_worker):
    """On a worker: its process id and the keys of the tasks it is running."""
    return os.getpid(), [str(ts.key) for ts in dask_worker.state.executing]


def test_killed_worker_task_is_retried_with_the_same_results(client):
    # Two studies of about a second each (101 payloads), so that a kill lands mid-study.
    configs = []
    for x in LEADS[:2]:
        c = short_config(grid_step_kg=2, turns=2)
        c.set(LEAD, x)
        configs.append(c)
    killed = {}

    def kill_a_running_study():
        deadline = time.monotonic() + WAIT_S
        while time.monotonic() < deadline and not killed:
            for pid, keys in client.run(executing).values():
                studies = [k for k in keys if k.startswith("hdmm-study-")]
                if studies:
                    os.kill(pid, signal.SIGKILL)
                    killed.update(pid=pid, key=studies[0])
                    return
            time.sleep(0.01)

    killer = threading.Thread(target=kill_a_running_study)
    killer.start()
    try:
        got = hdmm.distributed.map_studies(client, configs, timeout=WAIT_S)
    finally:
        killer.join(WAIT_S)
    assert killed, "no study was seen running"
    for c, result in zip(configs, got):
        same_study(hdmm.study(c), result)
    # The scheduler sent the killed task to a worker twice; the nanny replaced the worker.
    story = client.run_on_scheduler(
        lambda dask_scheduler, key=killed["key"]: dask_scheduler.story(key))
    assert sum(1 for s in story if s[0] == killed["key"] and s[2] == "processing") >= 2
    client.wait_for_workers(2, timeout=WAIT_S)
    pids = [pid for pid, _ in client.run(executing).values()]
    assert killed["pid"] not in pids and len(pids) == 2
