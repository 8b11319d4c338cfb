"""The W_k-weighted body acceleration a_w^2: semiactive's closed form against scipy's adaptive
quadrature of the same integral, side by side in one run (values and time per call).

Run: python benches/comfort_py/weighted_accel_vs_scipy.py   (in the environment of
scripts/python-env.sh; needs scipy)
"""

import math
import time

import numpy as np
from scipy import integrate

import semiactive as sa


def wk(f: float) -> float:
    """|W_k(j 2 pi f)|, ISO 2631-1 Annex A, written out here independently of the library."""
    s = 2j * math.pi * f
    w = lambda hz: 2.0 * math.pi * hz  # noqa: E731
    q = 1.0 / math.sqrt(2.0)
    hh = s**2 / (s**2 + w(0.4) / q * s + w(0.4) ** 2)
    hl = w(100.0) ** 2 / (s**2 + w(100.0) / q * s + w(100.0) ** 2)
    ht = (1 + s / w(12.5)) / (1 + s / (0.63 * w(12.5)) + (s / w(12.5)) ** 2)
    hs = (s**2 + w(2.37) / 0.91 * s + w(2.37) ** 2) / (s**2 + w(3.35) / 0.91 * s + w(3.35) ** 2)
    return abs(hh * hl * ht * hs)


def scipy_value(car, road, speed, c1, c2):  # type: ignore[no-untyped-def]
    ms, mu, k, kt = car.ms, car.mu, car.k, car.kt
    pole = road.a * speed

    def density(f: float) -> float:
        s = 2j * math.pi * f
        big_k = kt / (ms * mu)
        den = s**4 + (c1 / mu + (c1 + c2) / ms) * s**3 + ((k + kt) / mu + k / ms) * s**2 \
            + big_k * (c1 + c2) * s + big_k * k
        h = (big_k * c1 * s**3 + big_k * k * s**2) / den
        om = 2.0 * math.pi * f
        return abs(h) ** 2 * wk(f) ** 2 * 2.0 * road.sigma**2 * pole / (om**2 + pole**2) * 2.0

    # split at the weighting's corners and the car's modes; relative tolerance 1e-10
    edges = [0.0, 0.4, 1.0, 2.37, 3.35, 12.5, 20.0, 100.0, 1e3, np.inf]
    total = 0.0
    for a, b in zip(edges[:-1], edges[1:]):
        v, _ = integrate.quad(density, a, b, epsabs=0.0, epsrel=1e-10, limit=400)
        total += v
    return total


def timed(fn, repeat):  # type: ignore[no-untyped-def]
    t = time.perf_counter()
    for _ in range(repeat):
        value = fn()
    return value, (time.perf_counter() - t) / repeat


def main() -> None:
    car = sa.QuarterCar()
    for name, speed, c1, c2 in [("asphalt", 20.0, 1500.0, 0.0), ("concrete", 20.0, 300.0, 4000.0),
                                ("rough", 15.0, 4000.0, 1000.0)]:
        road = getattr(sa.Road, name)()
        ours, t_ours = timed(lambda: sa.weighted_accel_variance(car, road, speed, c1, c2), 20000)
        ref, t_ref = timed(lambda: scipy_value(car, road, speed, c1, c2), 20)
        print(f"{name:8} ({c1:.0f}, {c2:.0f}): a_w^2 {ours:.12e} vs scipy {ref:.12e} "
              f"(rel {abs(ours - ref) / ref:.1e}); {t_ours * 1e6:.2f} us vs {t_ref * 1e3:.2f} ms: "
              f"{t_ref / t_ours:.0f}x; a_w {math.sqrt(ours):.3f} m/s^2, {sa.comfort_class(math.sqrt(ours))}")


if __name__ == "__main__":
    main()
