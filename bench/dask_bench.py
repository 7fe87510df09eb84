"""The measured costs behind docs/scaling.md: what one unit of work costs here, what Dask adds
per task and per byte of result, and the throughput of hdmm.distributed.map_studies and
map_candidates on a LocalCluster of 2 worker processes against the same work done here.

Run: /usr/bin/python3 bench/dask_bench.py [--studies N] (scripts/build.sh first).
"""

import argparse
import pathlib
import pickle
import random
import statistics
import time
import warnings

import distributed
import numpy as np
import yaml

import hdmm
import hdmm.distributed

REPO = pathlib.Path(__file__).resolve().parents[1]


def _noop(i):
    return i


def _array(i, n):
    return np.full(n, float(i))


def timed(fn, repetitions=3):
    """The median wall time of fn(), s."""
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def per_unit():
    warnings.simplefilter("ignore", hdmm.HdmmWarning)
    cfg = hdmm.Config.from_file(REPO / "configs" / "xs031.yaml")
    hdmm.study(cfg, threads=1)
    full = hdmm.study(cfg, threads=1)
    print(f"unit: reference study (21 payloads, 5 kept series), 1 thread: "
          f"{timed(lambda: hdmm.study(cfg, threads=1)) * 1e3:.0f} ms; pickled "
          f"{len(pickle.dumps(full, protocol=5)) / 1e6:.2f} MB, summary only "
          f"{len(full.summary_json) / 1e6:.3f} MB")
    print(f"unit: its motion and loads (hdmm.kinematics): "
          f"{timed(lambda: hdmm.kinematics(cfg)) * 1e3:.0f} ms")
    big = cfg.copy()
    big.set("study.payload_grid_kg", {"from": 0, "to": 200, "step": 1})
    big.set("study.series_payloads_kg", [200])
    result = hdmm.study(big, threads=1)
    print(f"unit: 201-payload study (1 kept series), 1 thread: "
          f"{timed(lambda: hdmm.study(big, threads=1)) * 1e3:.0f} ms; summary "
          f"{len(result.summary_json) / 1e6:.2f} MB")
    return cfg


def dask_costs(client):
    client.gather(client.map(_noop, range(200), pure=False))
    for n in (1000, 4000):
        wall = timed(lambda: client.gather(client.map(_noop, range(n), pure=False)), 1)
        print(f"dask: {n} no-op tasks on 2 workers: {wall:.2f} s, {wall / n * 1e3:.2f} ms per "
              "task")
    for megabytes in (1, 16):
        n = megabytes * 131072
        wall = timed(lambda: client.gather(client.map(_array, range(20), n=n, pure=False)), 1)
        print(f"dask: 20 results of {megabytes} MB gathered: {wall:.2f} s, "
              f"{wall / 20 / megabytes * 1e3:.1f} ms per MB")


def throughput(client, cfg, studies):
    leads = [{"emla.actuators.lift.screw.lead_m": 0.008 + 0.004 * i / max(1, studies - 1)}
             for i in range(studies)]
    configs = []
    for change in leads:
        c = cfg.copy()
        for key, value in change.items():
            c.set(key, value)
        configs.append(c)
    start = time.perf_counter()
    local = [hdmm.study(c, threads=1) for c in configs]
    serial = time.perf_counter() - start
    for keep in ("summary", "all"):
        start = time.perf_counter()
        remote = hdmm.distributed.map_studies(client, leads, base=cfg, keep=keep, timeout=900)
        wall = time.perf_counter() - start
        same = all(r.summary_json == l.summary_json for r, l in zip(remote, local))
        print(f"map_studies: {studies} reference studies, keep={keep!r}, 2 workers: {wall:.2f} s "
              f"against {serial:.2f} s one after the other here ({serial / wall:.2f}x); "
              f"summaries identical: {same}")


def candidates_throughput(client, cfg, count):
    catalogue = REPO / "catalogues" / "sample"
    ids = {kind: [e["id"] for e in yaml.safe_load(
        (catalogue / f"{kind}s.yaml").read_text(encoding="utf-8"))[f"{kind}s"]]
        for kind in ("motor", "gearhead", "screw")}
    start = time.perf_counter()
    problem = hdmm.SelectionProblem(cfg, catalogue)
    setup = time.perf_counter() - start
    rng = random.Random(20261218)
    candidates = [{a: tuple(rng.choice(ids[k]) for k in ("motor", "gearhead", "screw"))
                   for a in problem.actuators} for _ in range(count)]
    start = time.perf_counter()
    local = problem.evaluate(candidates)
    serial = time.perf_counter() - start
    print(f"unit: reference selection problem set up in {setup * 1e3:.0f} ms; a candidate "
          f"evaluated {serial / count * 1e3:.2f} ms (SelectionProblem.evaluate, {count} random "
          f"ones); its evaluation pickled {len(pickle.dumps(local[0])) / 1e3:.1f} kB")
    # The workers set the problem up on their first task (and keep it): timed apart.
    start = time.perf_counter()
    hdmm.distributed.map_candidates(client, problem, candidates[:2], chunk=1, timeout=900)
    print(f"map_candidates: the first call, 2 candidates on 2 workers (each sets the problem "
          f"up): {time.perf_counter() - start:.2f} s")
    for chunk in (64, 256):
        start = time.perf_counter()
        remote = hdmm.distributed.map_candidates(client, problem, candidates, chunk=chunk,
                                                 timeout=900)
        wall = time.perf_counter() - start
        same = [pickle.dumps(r) for r in remote] == [pickle.dumps(x) for x in local]
        print(f"map_candidates: {count} candidates, chunk {chunk}, 2 workers (set up): "
              f"{wall:.2f} s against {serial:.2f} s here ({serial / wall:.2f}x); identical: "
              f"{same}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--studies", type=int, default=16)
    parser.add_argument("--candidates", type=int, default=2000)
    args = parser.parse_args()
    if not 1 <= args.studies <= 10000:
        parser.error(f"--studies: got {args.studies}, expected 1 to 10000")
    if not 1 <= args.candidates <= 10**6:
        parser.error(f"--candidates: got {args.candidates}, expected 1 to 1000000")
    cfg = per_unit()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster, timeout=60) as client:
        dask_costs(client)
        throughput(client, cfg, args.studies)
        candidates_throughput(client, cfg, args.candidates)


if __name__ == "__main__":
    main()
