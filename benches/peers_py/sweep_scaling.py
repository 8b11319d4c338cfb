"""Scaling of semiactive.sweep with cores: the in-process rayon path on 1 and 2 threads, the
same sweep over a ProcessPoolExecutor and a Dask LocalCluster (2 workers each), and the
machine's own two-thread ceiling measured in the same rounds.

The workload: `--cars` vehicles (sprung mass spread over 350-550 kg) at 20 m/s, each a whole
paper schedule (3 roads x 4 bands), so 12 band optimisations per design point. The ceiling is
a compute kernel that does not involve semiactive (numpy's sin over an L2-sized array, which
releases the GIL): the same amount of work once on one thread and split over two threads; on a
machine shared with other work, two threads of anything cannot beat that ratio. Rounds are
interleaved (timing.py) and the CPU time of the in-process runs is recorded as well.

Run from the repository root:

    .venv/bin/python benches/peers_py/sweep_scaling.py            # ~1 minute
    .venv/bin/python benches/peers_py/sweep_scaling.py --cars 96 --rounds 15
"""

from __future__ import annotations

import argparse
import os
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Callable, Dict, List, Optional

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import semiactive as sa  # noqa: E402
from timing import compare, fmt_time  # noqa: E402


def ceiling_kernel(repeats: int) -> Callable[[int], None]:
    """A function running `repeats` sweeps of np.sin over 32k doubles on each of `n` threads,
    the work split evenly (n = 1: all on the calling thread)."""
    x = np.random.default_rng(1).random(32_768)

    def work(count: int) -> None:
        y = np.empty_like(x)
        for _ in range(count):
            np.sin(x, out=y)

    def run(n: int) -> None:
        if n == 1:
            work(repeats)
            return
        ts = [threading.Thread(target=work, args=(repeats // n,)) for _ in range(n)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    return run


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cars", type=int, default=48, help="design points (48)")
    ap.add_argument("--rounds", type=int, default=9, help="interleaved timing rounds (9)")
    ap.add_argument("--no-dask", action="store_true", help="leave out the Dask LocalCluster")
    args = ap.parse_args(argv)
    cars = [sa.QuarterCar(ms=m) for m in np.linspace(350.0, 550.0, args.cars)]
    print(f"load average at start: {os.getloadavg()}")
    one = sa.sweep(cars, 20.0, threads=1)
    cands: Dict[str, Callable[[], object]] = {
        "rayon, 1 thread": lambda: sa.sweep(cars, 20.0, threads=1),
        "rayon, 2 threads": lambda: sa.sweep(cars, 20.0, threads=2),
    }
    kernel = ceiling_kernel(300)
    cands["ceiling, 1 thread"] = lambda: kernel(1)
    cands["ceiling, 2 threads"] = lambda: kernel(2)
    pool = ProcessPoolExecutor(2)
    cands["ProcessPoolExecutor(2), 8 chunks"] = lambda: sa.sweep(cars, 20.0, executor=pool, chunk_size=max(1, args.cars // 8))
    cluster = client = None
    if not args.no_dask:
        try:
            import distributed
        except ImportError:
            print("dask[distributed] not installed: Dask row left out")
        else:
            cluster = distributed.LocalCluster(
                n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40
            )
            client = distributed.Client(cluster)
            dask_ex = client.get_executor()
            cands["Dask LocalCluster (2 workers), 8 chunks"] = lambda: sa.sweep(
                cars, 20.0, executor=dask_ex, chunk_size=max(1, args.cars // 8)
            )
    # every path gives the same schedules
    for name, fn in cands.items():
        if not name.startswith("ceiling"):
            assert fn().schedules == one.schedules, name  # type: ignore[attr-defined]
    t = compare(cands, rounds=args.rounds, target=0.2)
    cpu: Dict[str, float] = {}  # CPU seconds of the process per wall second, over 5 runs
    for name in ("rayon, 1 thread", "rayon, 2 threads"):
        c0, w0 = time.process_time(), time.perf_counter()
        for _ in range(5):
            cands[name]()
        cpu[name] = (time.process_time() - c0) / (time.perf_counter() - w0)
    print(f"load average at end: {os.getloadavg()}\n")
    cells = args.cars * 12
    base = t["rayon, 1 thread"].median
    print(f"{args.cars} design points x 12 cells = {cells} band optimisations; median of {args.rounds} rounds\n")
    print("| path | median [q25, q75] | per cell | speed-up vs 1 thread |")
    print("|---|---|---|---|")
    for name, v in t.items():
        if name.startswith("ceiling"):
            continue
        print(f"| {name} | {fmt_time(v.median)} [{fmt_time(v.q25)}, {fmt_time(v.q75)}] | "
              f"{fmt_time(v.median / cells)} | {base / v.median:.2f}x |")
    ceiling = t["ceiling, 1 thread"].median / t["ceiling, 2 threads"].median
    speedup = base / t["rayon, 2 threads"].median
    print(f"\nrayon 2 threads vs 1: {speedup:.2f}x; the machine's two-thread ceiling in the same rounds: "
          f"{ceiling:.2f}x (kernel {fmt_time(t['ceiling, 1 thread'].median)} on 1 thread, "
          f"{fmt_time(t['ceiling, 2 threads'].median)} on 2); {speedup / ceiling:.0%} of the ceiling.")
    print(f"CPU time / wall time over 5 runs: 1 thread {cpu['rayon, 1 thread']:.2f}, 2 threads {cpu['rayon, 2 threads']:.2f}.")
    pool.shutdown()
    if client is not None:
        client.close()
        cluster.close()  # type: ignore[union-attr]
    return 0


if __name__ == "__main__":
    sys.exit(main())
