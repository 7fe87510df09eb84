"""Benchmarks of the Python package (issue 14), beside the C++ ones of hdmm_bench:

  overhead  the Python overhead of a 201-payload study (configs/xs031.yaml with the payload grid
            0 to 200 kg by 1 kg) over its C++ call: the wall time of hdmm.study against the
            time the binding spent in C++ with the GIL released (Study.compute_s), median of
            the repetitions;
  threads   two studies in two Python threads against the same two one after the other, on
            one thread each: the wall-time speed-up, median of the repetitions. Run once with
            glibc's default heap and once with freed memory kept in the heap (GLIBC_TUNABLES,
            as bench/warm_heap.cpp does for hdmm_bench): see docs/performance.md.

Run: /usr/bin/python3 bench/python_bench.py [overhead|threads] [--repetitions N]
(scripts/build.sh first; `import hdmm` then works, or set PYTHONPATH=build/python).
"""

import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import threading
import time
import warnings

REPO = pathlib.Path(__file__).resolve().parents[1]
WARM_HEAP = "glibc.malloc.mmap_threshold=1073741824:glibc.malloc.trim_threshold=4294967295"
CHILD_TIMEOUT_S = 600


def config_201():
    import hdmm
    cfg = hdmm.Config.from_file(REPO / "configs" / "xs031.yaml")
    cfg.set("study.payload_grid_kg", {"from": 0, "to": 200, "step": 1})
    return cfg


def study(cfg, threads):
    import hdmm
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", hdmm.HdmmWarning)  # the paper's 2e-24 kg step
        return hdmm.study(cfg, threads=threads)


def overhead(repetitions):
    cfg = config_201()
    study(cfg, 1)  # warm-up: first-touch of the heap, imports
    ratios, walls, inside = [], [], []
    for _ in range(repetitions):
        start = time.perf_counter()
        result = study(cfg, 1)
        wall = time.perf_counter() - start
        walls.append(wall)
        inside.append(result.compute_s)
        ratios.append(wall / result.compute_s - 1)
    print(f"overhead: 201-payload study, {repetitions} repetitions: hdmm.study "
          f"{statistics.median(walls) * 1e3:.1f} ms, of which C++ "
          f"{statistics.median(inside) * 1e3:.1f} ms; Python overhead "
          f"{statistics.median(ratios) * 100:.2f} % (median; max "
          f"{max(ratios) * 100:.2f} %)")


def threads_child(repetitions):
    cfg = config_201()
    study(cfg, 1)
    speedups = []
    for _ in range(repetitions):
        start = time.perf_counter()
        study(cfg, 1)
        study(cfg, 1)
        serial = time.perf_counter() - start
        workers = [threading.Thread(target=study, args=(cfg, 1)) for _ in range(2)]
        start = time.perf_counter()
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        parallel = time.perf_counter() - start
        speedups.append(serial / parallel)
    print(f"{statistics.median(speedups):.3f} {min(speedups):.3f} {max(speedups):.3f}")


def threads(repetitions):
    for name, tunables in (("default heap", None), ("warm heap", WARM_HEAP)):
        env = dict(os.environ)
        env.pop("GLIBC_TUNABLES", None)
        if tunables:
            env["GLIBC_TUNABLES"] = tunables
        done = subprocess.run([sys.executable, __file__, "threads-child", "--repetitions",
                               str(repetitions)], env=env, capture_output=True, text=True,
                              timeout=CHILD_TIMEOUT_S, check=True)
        median, low, high = (float(x) for x in done.stdout.split())
        print(f"threads ({name}): two 201-payload studies in two Python threads, "
              f"{repetitions} repetitions: speed-up {median:.2f}x (median; {low:.2f} to "
              f"{high:.2f}) on {os.cpu_count()} cores")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("which", nargs="?", default="all",
                        choices=["all", "overhead", "threads", "threads-child"])
    parser.add_argument("--repetitions", type=int, default=7)
    args = parser.parse_args()
    if args.repetitions < 1 or args.repetitions > 1000:
        parser.error(f"--repetitions: got {args.repetitions}, expected 1 to 1000")
    if args.which == "threads-child":
        threads_child(args.repetitions)
        return
    if args.which in ("all", "overhead"):
        overhead(args.repetitions)
    if args.which in ("all", "threads"):
        threads(args.repetitions)


if __name__ == "__main__":
    main()
