"""The full car's band-limited variances: semiactive's (adaptive Gauss-Kronrod on shared
nodes, ``full_car_variances(band=...)``) against scipy's adaptive quadrature of the same
integrals, side by side in one run (values and time per call).

The scipy side is an independent implementation written here: the seven-degree-of-freedom
equations (heave, pitch, roll, four wheels) in the frequency domain with numpy, the left and
right wheel paths independent, each rear wheel on its front wheel's path delayed by the
wheelbase over the speed, one ``scipy.integrate.quad`` per output (relative tolerance 1e-10).

Run: python benches/full_car_py/band_vs_scipy.py   (in the environment of
scripts/python-env.sh; needs scipy)
"""

import math
import time

import numpy as np
from scipy import integrate

import semiactive as sa

G = 9.81


def model(car: sa.FullCar, dampers):  # type: ignore[no-untyped-def]
    """M, C, K (7 x 7), the tyre input matrix and the output rows, from the car's parameters."""
    p = car.to_dict()
    xs = [p["a"], p["a"], -p["b"], -p["b"]]
    ys = [p["track_front"] / 2, -p["track_front"] / 2, p["track_rear"] / 2, -p["track_rear"] / 2]
    k = [p["k_front"]] * 2 + [p["k_rear"]] * 2
    kt = [p["kt_front"]] * 2 + [p["kt_rear"]] * 2
    mu = [p["mu_front"]] * 2 + [p["mu_rear"]] * 2
    m = np.diag([p["ms"], p["iy"], p["ix"], *mu])
    kk = np.zeros((7, 7))
    c_rel = np.zeros((7, 7))
    c_sky = np.zeros((7, 7))
    for i in range(4):
        # the body point over corner i and the wheel: d = [1, x, y] on the body, -1 on wheel i
        d = np.zeros(7)
        d[:3] = [1.0, xs[i], ys[i]]
        d[3 + i] = -1.0
        body = np.zeros(7)
        body[:3] = [1.0, xs[i], ys[i]]
        lever = np.zeros(7)
        lever[:3] = [1.0, xs[i], ys[i]]
        lever[3 + i] = -1.0  # the force acts -F on the body (levers), +F on the wheel
        kk += k[i] * np.outer(lever, d)
        c_rel += dampers[i][0] * np.outer(lever, d)
        c_sky += dampers[i][1] * np.outer(lever, body)
        kk[3 + i, 3 + i] += kt[i]
    b = np.zeros((7, 4))
    for i in range(4):
        b[3 + i, i] = kt[i]
    l = p["a"] + p["b"]
    static = [G * (0.5 * p["ms"] * (p["b"] if i < 2 else p["a"]) / l + mu[i]) for i in range(4)]
    return m, c_rel + c_sky, kk, b, xs, ys, kt, static, p


def densities(car, road, speed, dampers):  # type: ignore[no-untyped-def]
    """A function w -> the 20 outputs' one-sided spectral densities [unit^2 / (rad/s)]."""
    m, c, k, b, xs, ys, kt, static, p = model(car, dampers)
    tau = (p["a"] + p["b"]) / speed
    alpha = road.a * speed

    def at(w: float) -> np.ndarray:
        h = np.linalg.solve(-w * w * m + 1j * w * c + k, b.astype(complex))  # q per wheel road
        rows = []
        acc = -w * w * h
        rows.append(acc[0])
        rows.append(acc[1])
        rows.append(acc[2])
        rows.append(acc[0] + p["seat_x"] * acc[1] + p["seat_y"] * acc[2])
        for i in range(4):
            rows.append(h[0] + xs[i] * h[1] + ys[i] * h[2] - h[3 + i])
        for i in range(4):
            road_i = np.zeros(4, complex)
            road_i[i] = 1.0
            rows.append(kt[i] * (road_i - h[3 + i]) / static[i])
        for i in range(4):
            rows.append(1j * w * (h[0] + xs[i] * h[1] + ys[i] * h[2] - h[3 + i]))
        for i in range(4):
            rows.append(1j * w * (h[0] + xs[i] * h[1] + ys[i] * h[2]))
        r = np.array(rows)  # (20, 4): response to each wheel's road
        delay = np.exp(-1j * w * tau)
        left = r[:, 0] + r[:, 2] * delay
        right = r[:, 1] + r[:, 3] * delay
        spectrum = 2.0 * road.sigma**2 * alpha / (math.pi * (alpha**2 + w * w))
        return (np.abs(left) ** 2 + np.abs(right) ** 2) * spectrum

    return at


def flat(v: dict) -> list:  # type: ignore[type-arg]
    out = [v["heave_accel"], v["pitch_accel"], v["roll_accel"], v["seat_accel"]]
    for key in ("rattle", "dynamic_load", "rel_velocity", "body_velocity"):
        out += list(v[key])
    return out


def main() -> None:
    car = sa.FullCar.paper_corners()
    print("| road, band, dampers | outputs | worst relative difference | ours per call | scipy per call (20 quads) | speed-up |")
    print("|---|---|---|---|---|---|")
    cases = [
        ("asphalt 20 m/s", sa.Road.asphalt(), 20.0, (4.0, 8.0), [(800.0, 2500.0)] * 2 + [(1100.0, 1200.0)] * 2),
        ("rough 15 m/s", sa.Road.rough(), 15.0, (0.0, 4.0), [(1500.0, 0.0)] * 4),
        ("concrete 20 m/s", sa.Road.concrete(), 20.0, (8.0, 12.0), [(300.0, 7538.0)] * 2 + [(700.0, 7538.0)] * 2),
    ]
    for name, road, speed, band, dampers in cases:
        ours = flat(sa.full_car_variances(car, road, speed, tuple(dampers), band=band))
        n = 50
        t0 = time.perf_counter()
        for _ in range(n):
            sa.full_car_variances(car, road, speed, tuple(dampers), band=band)
        t_ours = (time.perf_counter() - t0) / n
        dens = densities(car, road, speed, dampers)
        w1, w2 = 2 * math.pi * band[0], 2 * math.pi * band[1]
        t0 = time.perf_counter()
        theirs = [
            integrate.quad(lambda w, i=i: dens(w)[i], w1, w2, epsrel=1e-10, epsabs=0.0, limit=500)[0]
            for i in range(20)
        ]
        t_scipy = time.perf_counter() - t0
        worst = max(abs(a - b) / abs(b) for a, b in zip(ours, theirs) if b != 0.0)
        print(
            f"| {name}, {band[0]:g}-{band[1]:g} Hz, {dampers[0]} / {dampers[2]} | 20 | {worst:.1e} "
            f"| {1e6 * t_ours:.0f} us | {1e3 * t_scipy:.1f} ms | {t_scipy / t_ours:.0f}x |"
        )


if __name__ == "__main__":
    main()
