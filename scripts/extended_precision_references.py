"""Extended-precision reference values for the quarter car's variances (mpmath, 60 digits).

Reproduces the figures of docs/benchmarks.md section 1 on the extreme cars:
- the six cars of crates/quartercar/tests/extreme_cars: their six full-band variances (the
  references of tests/full_band_extreme.rs), by Åström's table on the exact rational
  coefficients from the same binary inputs, and how far the same computation moves when the
  coefficients are first rounded to f64 as the f64 closed form forms them;
- the open band [0.0106 Hz, inf) of the lightly damped car of tests/band_fuzz.rs
  (open_band_of_a_lightly_damped_car_matches_extended_precision): full band less mpmath's
  quadrature of [0, f1).

Run: python scripts/extended_precision_references.py   (needs mpmath: pip install mpmath)
"""

import mpmath as mp

mp.mp.dps = 60
GRAVITY = 9.81
OUTPUTS = ["sprung_accel", "rel_velocity", "sprung_velocity", "rattle_space", "tyre_deflection",
           "dynamic_load"]

# ms, mu, k, kt, c1, c2, a, sigma, speed (as in tests/extreme_cars/mod.rs)
CASES = [
    (142.470880733754, 63555.56378084106, 5672297.178108451, 4082.4845815800577, 90853.3341397236,
     0.7815571553664354, 1.9203917954991232, 0.002091573667734644, 0.46402351672505077),
    (11.185115197274511, 2044.4071914735428, 6080.95094677803, 6.297991883037153, 1346.7111534183612,
     0.0, 0.01690665260337663, 0.013510270244379329, 1.2702571174720059),
    (1.350755054502452, 48362.83205823799, 8959023.967601927, 40875882.50974433, 382696.0355755727,
     8.390139329335112, 2.541260868957278, 0.6461005814461195, 2.06866883367125),
    (8.926960561748437, 3266.8608272375695, 773658.9829895558, 3.662861087244552, 2084.21673641786,
     0.021664084198972106, 0.012436229647294897, 0.00016820071919450803, 0.6287479225602013),
    (1.8653860132884077, 62081.74697214122, 691252.5796651662, 3294930.1990968655, 3.675420973286432,
     0.01841721044460284, 0.014412684344837428, 0.2837919951097065, 0.38143614061240805),
    (4.025780724727132, 6737.0818822445735, 148714.90004592837, 5.101669480164005, 4776.110868200656,
     0.002870459266680195, 0.30296339371707376, 2.4903265079571644e-05, 0.799516051325928),
]
OPEN_BAND_CASE = (34.34316174123026, 27615.689540390613, 3287891.130901539, 4004565.120775759,
                  1.6123215797147654, 0.0, 0.0012839256920009364, 1.3165297131398408e-5,
                  0.2745133099006684)
OPEN_BAND_F1 = 0.010615070251420255


def astrom(p, q):
    """(1/2pi) int |P(jw)|^2 / |Q(jw)|^2 dw, ascending coefficients (Åström's table)."""
    n = len(q) - 1
    a = [q[n - i] for i in range(n + 1)]
    b = [mp.mpf(0)] * n
    for i, c in enumerate(p):
        b[n - 1 - i] = c
    total = mp.mpf(0)
    for _ in range(n):
        alpha, beta = a[0] / a[1], b[0] / a[1]
        total += beta ** 2 / (2 * alpha)
        odd = [a[i] if i % 2 == 1 else mp.mpf(0) for i in range(len(a))]
        shifted = [odd[i + 1] if i + 1 < len(a) else mp.mpf(0) for i in range(len(a))]
        a = [a[i] - alpha * shifted[i] for i in range(len(a))][1:]
        b = [b[i] - beta * shifted[i] for i in range(len(b))][1:]
    return total


def polynomials(case, exact):
    """(numerators of the six outputs, Q, road intensity 2 sigma^2 a v); `exact`: every
    coefficient from the parameters in 60 digits, else rounded to f64 as the f64 code forms it."""
    lift = mp.mpf if exact else float
    ms, mu, k, kt, c1, c2, a, sigma, speed = map(lift, case)
    big_k = kt / (ms * mu)
    b3 = c1 / mu + (c1 + c2) / ms
    den = [big_k * k, (c1 + c2) * big_k, (k + kt) / mu + k / ms, b3, lift(1.0)]
    tyre = [0.0, 0.0, -k * (ms + mu) / (ms * mu), -b3, lift(-1.0)]
    dl = -kt / ((ms + mu) * GRAVITY)
    nums = [[0.0, 0.0, big_k * k, c1 * big_k, 0.0], [0.0, 0.0, -c2 * big_k, -kt / mu, 0.0],
            [0.0, big_k * k, c1 * big_k, 0.0, 0.0], [0.0, -c2 * big_k, -kt / mu, 0.0, 0.0],
            tyre, [t * dl for t in tyre]]
    av = a * speed
    q = [den[0] * av] + [den[i] * av + den[i - 1] for i in range(1, 5)] + [den[4]]
    intensity = 2 * sigma * sigma * av
    to_mp = lambda xs: [mp.mpf(x) for x in xs]  # noqa: E731
    return [to_mp(n) for n in nums], to_mp(q), mp.mpf(intensity), mp.mpf(av)


def full_band(case, exact=True):
    nums, q, intensity, _ = polynomials(case, exact)
    return [astrom([c * mp.sqrt(intensity) for c in num], q) for num in nums]


def open_band(case, output, f1):
    nums, q, intensity, av = polynomials(case, True)
    num = nums[output]

    def density(w):
        s = mp.mpc(0, w)
        p = sum(c * s ** i for i, c in enumerate(num))
        qq = sum(c * s ** i for i, c in enumerate(q))
        return abs(p) ** 2 / abs(qq) ** 2 * intensity

    w1 = 2 * mp.pi * mp.mpf(f1)
    low = mp.quad(density, [0, av, w1]) / mp.pi
    return full_band(case)[output] - low


def main():
    print("full-band variances of the extreme cars (Output::ALL order), 20 digits:")
    worst = 0.0
    for case in CASES:
        exact = full_band(case)
        rounded = full_band(case, exact=False)
        print("  [" + ", ".join(mp.nstr(v, 20) for v in exact) + "]")
        worst = max(worst, max(float(abs(r - e) / e) for r, e in zip(rounded, exact)))
    print(f"worst move of a value from f64-rounded coefficients alone: {worst:.1e}")
    v = open_band(OPEN_BAND_CASE, OUTPUTS.index("sprung_velocity"), OPEN_BAND_F1)
    print(f"open band [{OPEN_BAND_F1} Hz, inf) of the lightly damped car, sprung_velocity: "
          f"{mp.nstr(v, 20)}")


if __name__ == "__main__":
    main()
