"""An independent transcription of the model (shared/spec/model.md, sections 2-4) in numpy and
scipy, used as the reference for the native module. Nothing here calls semiactive.

- transfer functions H_l = num_l / den from the table of section 2;
- the road spectrum S(w) = 2 sigma^2 a v / (w^2 + (a v)^2) of section 3;
- full-band variances from the Lyapunov equation A P + P A^T + B B^T = 0 of section 4
  (scipy.linalg.solve_continuous_lyapunov), sigma_l^2 = C_l P C_l^T;
- band-limited variances (1/pi) int_{2 pi f1}^{2 pi f2} |H_l(jw)|^2 S(w) dw by
  scipy.integrate.quad, with breakpoints at the resonances and at the road's corner.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, Optional, Tuple

import numpy as np
import scipy.integrate
import scipy.linalg

G = 9.81
OUTPUTS = (
    "sprung_accel",
    "rel_velocity",
    "sprung_velocity",
    "rattle_space",
    "tyre_deflection",
    "dynamic_load",
)


@dataclass(frozen=True)
class Case:
    """One evaluation point: vehicle, road, speed and damping (SI, Ns/m)."""

    ms: float
    mu: float
    k: float
    kt: float
    a: float
    sigma: float
    speed: float
    c1: float
    c2: float


def polynomials(c: Case) -> Tuple[np.ndarray, Dict[str, np.ndarray]]:
    """(den, {output: num}) as numpy.polyval coefficient arrays (highest power first)."""
    ms, mu, k, kt, c1, c2 = c.ms, c.mu, c.k, c.kt, c.c1, c.c2
    K = kt / (ms * mu)
    b3 = c1 / mu + (c1 + c2) / ms
    den = np.array([1.0, b3, (k + kt) / mu + k / ms, K * (c1 + c2), K * k])
    tyre = np.array([-1.0, -b3, -k * (ms + mu) / (ms * mu), 0.0, 0.0])
    num = {
        "sprung_accel": np.array([0.0, K * c1, K * k, 0.0, 0.0]),
        "rel_velocity": np.array([0.0, -kt / mu, -K * c2, 0.0, 0.0]),
        "sprung_velocity": np.array([0.0, 0.0, K * c1, K * k, 0.0]),
        "rattle_space": np.array([0.0, 0.0, -kt / mu, -K * c2, 0.0]),
        "tyre_deflection": tyre,
        "dynamic_load": -(kt / ((ms + mu) * G)) * tyre,
    }
    return den, num


def transfer(c: Case, output: str, s: np.ndarray) -> np.ndarray:
    """H_output(s) at complex s."""
    den, num = polynomials(c)
    return np.polyval(num[output], s) / np.polyval(den, s)


def road_psd(c: Case, w: np.ndarray) -> np.ndarray:
    """Two-sided road PSD S(w) [m^2 s/rad] at w [rad/s]."""
    av = c.a * c.speed
    return 2.0 * c.sigma**2 * av / (w**2 + av**2)


def lyapunov_variances(c: Case) -> Dict[str, float]:
    """Full-band variances of the six outputs from the state-space form of section 4."""
    ms, mu, k, kt, c1, c2 = c.ms, c.mu, c.k, c.kt, c.c1, c.c2
    av = c.a * c.speed
    A = np.array(
        [
            [0.0, 1.0, 0.0, 0.0, 0.0],
            [-k / ms, -(c1 + c2) / ms, k / ms, c1 / ms, 0.0],
            [0.0, 0.0, 0.0, 1.0, 0.0],
            [k / mu, (c1 + c2) / mu, -(k + kt) / mu, -c1 / mu, kt / mu],
            [0.0, 0.0, 0.0, 0.0, -av],
        ]
    )
    B = np.array([[0.0], [0.0], [0.0], [0.0], [math.sqrt(2.0 * av) * c.sigma]])
    P = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    C5 = np.array([0.0, 0.0, 1.0, 0.0, -1.0])
    rows = {
        "sprung_accel": A[1],
        "rel_velocity": np.array([0.0, 1.0, 0.0, -1.0, 0.0]),
        "sprung_velocity": np.array([0.0, 1.0, 0.0, 0.0, 0.0]),
        "rattle_space": np.array([1.0, 0.0, -1.0, 0.0, 0.0]),
        "tyre_deflection": C5,
        "dynamic_load": -kt / ((ms + mu) * G) * C5,
    }
    return {name: float(r @ P @ r) for name, r in rows.items()}


def breakpoints(c: Case) -> list:
    """Angular frequencies [rad/s] where the integrand has its peaks: the undamped body and
    wheel-hop frequencies and the road's corner a v."""
    k_eq = c.k * c.kt / (c.k + c.kt)
    return sorted([math.sqrt(k_eq / c.ms), math.sqrt((c.k + c.kt) / c.mu), c.a * c.speed])


def band_variance(
    c: Case, output: str, f1_hz: float, f2_hz: Optional[float], rel: float = 1e-11
) -> float:
    """(1/pi) int_{2 pi f1}^{2 pi f2} |H(jw)|^2 S(w) dw by adaptive quadrature (f2 None = inf)."""
    w1 = 2.0 * math.pi * f1_hz
    w2 = math.inf if f2_hz is None else 2.0 * math.pi * f2_hz

    def integrand(w: float) -> float:
        h = transfer(c, output, np.array(1j * w))
        return float(abs(h) ** 2 * road_psd(c, np.array(w)))

    bps = breakpoints(c)
    # finite part up to well past the wheel hop; the rest (a decaying tail) separately
    top = max(20.0 * bps[-1], w1 * 2.0 + 1.0)
    finite_end = min(w2, top)
    total = 0.0
    if finite_end > w1:
        inside = [p for p in bps if w1 < p < finite_end]
        # also split finely around the peaks so that quad sees them
        extra = [p * f for p in inside for f in (0.8, 1.25) if w1 < p * f < finite_end]
        points = sorted(set(inside + extra))
        val, _ = scipy.integrate.quad(
            integrand, w1, finite_end, points=points or None, limit=1000,
            epsabs=0.0, epsrel=rel,
        )
        total += val
    if w2 > finite_end:
        val, _ = scipy.integrate.quad(
            integrand, finite_end, w2, limit=1000, epsabs=0.0, epsrel=rel
        )
        total += val
    return total / math.pi
