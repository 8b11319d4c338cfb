"""Median wall-clock time per call, the candidates interleaved round by round so that a change
of machine load hits them all alike.

Each round runs every candidate `number` times in a row (the number calibrated once so that a
round of that candidate lasts at least `target` seconds, at least one call) with the garbage
collector off, as timeit does; the result per candidate is the median over the rounds of the
time per call, with the spread (the 25th and 75th percentiles).
"""

from __future__ import annotations

import gc
import time
from dataclasses import dataclass
from typing import Callable, Dict, List

import numpy as np


@dataclass
class Timing:
    """Seconds per call: median, 25th and 75th percentile over the rounds; calls per round."""

    median: float
    q25: float
    q75: float
    number: int
    rounds: int


def _run(fn: Callable[[], object], number: int) -> float:
    enabled = gc.isenabled()
    gc.disable()
    try:
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        return (time.perf_counter() - t0) / number
    finally:
        if enabled:
            gc.enable()


def calibrate(fn: Callable[[], object], target: float) -> int:
    """Calls per round so that a round lasts at least `target` seconds (after one warm-up)."""
    fn()
    one = _run(fn, 1)
    return max(1, int(np.ceil(target / max(one, 1e-9))))


def compare(candidates: Dict[str, Callable[[], object]], rounds: int = 11, target: float = 0.1) -> Dict[str, Timing]:
    """Times every candidate over `rounds` interleaved rounds."""
    numbers = {name: calibrate(fn, target) for name, fn in candidates.items()}
    samples: Dict[str, List[float]] = {name: [] for name in candidates}
    for _ in range(rounds):
        for name, fn in candidates.items():
            samples[name].append(_run(fn, numbers[name]))
    out = {}
    for name, s in samples.items():
        q25, med, q75 = np.percentile(s, [25, 50, 75])
        out[name] = Timing(float(med), float(q25), float(q75), numbers[name], rounds)
    return out


def fmt_time(seconds: float) -> str:
    """A time with a unit that keeps 3 significant digits readable."""
    if seconds < 1e-6:
        return f"{seconds * 1e9:.0f} ns"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.3g} us"
    if seconds < 1.0:
        return f"{seconds * 1e3:.3g} ms"
    return f"{seconds:.3g} s"
