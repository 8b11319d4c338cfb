"""The quarter-car variances in numpy and scipy, written the way a user of scipy would write
them without this project (shared/spec/model.md, sections 2-4). Nothing here calls semiactive.

- full band: the Lyapunov equation A P + P A^T + B B^T = 0 of the state-space form
  (``scipy.linalg.solve_continuous_lyapunov``), sigma_l^2 = C_l P C_l^T;
- one band [w1, w2) (w2 may be infinite): the closed form of
  (1/pi) int_{w1}^{w2} |N(jw)|^2 / |Q(jw)|^2 2 sigma^2 a v dw, Q(s) = den(s) (s + a v), by partial
  fractions over the roots p_k of Q (eigenvalues of its companion matrix):

      N(s)N(-s) / (Q(s)Q(-s)) = sum_k r_k (1/(s - p_k) - 1/(s + p_k)),
      r_k = N(p_k) N(-p_k) / (Q'(p_k) Q(-p_k)),
      int dw / (jw - p) = -j ln(jw - p),   int dw / (jw + p) = -j ln(-jw - p)

  (both logarithms stay in the right half-plane, off the principal branch cut, because
  Re p_k < 0; at w = inf the bracket tends to j pi);
- ``scipy.integrate.quad`` of the same integrand, the other thing a user would reach for.

Units: SI, angular frequencies in rad/s here (bands are given in Hz and converted).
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
class Plant:
    """Vehicle (ms, mu [kg], k, kt [N/m]), road (a [1/m], sigma [m]) and speed v [m/s]."""

    ms: float
    mu: float
    k: float
    kt: float
    a: float
    sigma: float
    speed: float

    @property
    def av(self) -> float:
        """The road's corner a v [rad/s]."""
        return self.a * self.speed


def polynomials(p: Plant, c1: float, c2: float) -> Tuple[np.ndarray, Dict[str, np.ndarray]]:
    """(den, {output: num}) as numpy.polyval coefficients (highest power first), section 2."""
    ms, mu, k, kt = p.ms, p.mu, p.k, p.kt
    K = kt / (ms * mu)
    b3 = c1 / mu + (c1 + c2) / ms
    den = np.array([1.0, b3, (k + kt) / mu + k / ms, K * (c1 + c2), K * k])
    tyre = np.array([-1.0, -b3, -k * (ms + mu) / (ms * mu), 0.0, 0.0])
    num = {
        "sprung_accel": np.array([K * c1, K * k, 0.0, 0.0]),
        "rel_velocity": np.array([-kt / mu, -K * c2, 0.0, 0.0]),
        "sprung_velocity": np.array([K * c1, K * k, 0.0]),
        "rattle_space": np.array([-kt / mu, -K * c2, 0.0]),
        "tyre_deflection": tyre,
        "dynamic_load": -(kt / ((ms + mu) * G)) * tyre,
    }
    return den, num


def lyapunov_variances(p: Plant, c1: float, c2: float) -> Dict[str, float]:
    """Full-band variances of the six outputs from one Lyapunov solve (section 4)."""
    ms, mu, k, kt = p.ms, p.mu, p.k, p.kt
    av = p.av
    A = np.array(
        [
            [0.0, 1.0, 0.0, 0.0, 0.0],
            [-k / ms, -(c1 + c2) / ms, k / ms, c1 / ms, 0.0],
            [0.0, 0.0, 0.0, 1.0, 0.0],
            [k / mu, (c1 + c2) / mu, -(k + kt) / mu, -c1 / mu, kt / mu],
            [0.0, 0.0, 0.0, 0.0, -av],
        ]
    )
    BBt = np.zeros((5, 5))
    BBt[4, 4] = 2.0 * av * p.sigma**2
    P = scipy.linalg.solve_continuous_lyapunov(A, -BBt)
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


def band_variance(
    p: Plant, c1: float, c2: float, output: str, f1_hz: float, f2_hz: Optional[float]
) -> float:
    """(1/pi) int_{2 pi f1}^{2 pi f2} |H(jw)|^2 S(w) dw in closed form (partial fractions over
    the roots of Q); f2_hz None for infinity."""
    den, num = polynomials(p, c1, c2)
    n = num[output]
    q = np.convolve(den, [1.0, p.av])  # monic, degree 5
    deg = len(q) - 1
    # the roots of Q: eigenvalues of its companion matrix (what numpy.roots does, without its
    # input checks); polynomials evaluated at +-p_k through one Vandermonde matrix (numpy's
    # polyval / polymul / polyder cost 30 us a call each here)
    companion = np.diag(np.ones(deg - 1), -1)
    companion[0, :] = -q[1:]
    poles = np.linalg.eigvals(companion)
    powers = np.arange(deg, -1, -1)
    V = poles[:, None] ** powers[None, :]
    Vm = V * (-1.0) ** powers[None, :]
    k = len(n)
    dq = q[:-1] * powers[:-1]
    r = (V[:, -k:] @ n) * (Vm[:, -k:] @ n) / ((V[:, 1:] @ dq) * (Vm @ q))

    def bracket(w: float) -> np.ndarray:
        if math.isinf(w):
            return np.full(poles.shape, 1j * math.pi)
        return np.log(1j * w - poles) - np.log(-1j * w - poles)

    w1 = 2.0 * math.pi * f1_hz
    w2 = math.inf if f2_hz is None else 2.0 * math.pi * f2_hz
    integral = np.sum(r * (-1j) * (bracket(w2) - bracket(w1))).real
    return float(2.0 * p.sigma**2 * p.av * integral / math.pi)


def quad_band_variance(
    p: Plant, c1: float, c2: float, output: str, f1_hz: float, f2_hz: Optional[float],
    epsrel: float = 1e-10,
) -> float:
    """The same band variance by ``scipy.integrate.quad`` of |H(jw)|^2 S(w), with the body and
    wheel-hop frequencies as break points."""
    den, num = polynomials(p, c1, c2)
    n = num[output]
    av = p.av

    def integrand(w: float) -> float:
        s = 1j * w
        h = np.polyval(n, s) / np.polyval(den, s)
        return float((h * h.conjugate()).real * 2.0 * p.sigma**2 * av / (w * w + av * av))

    w1 = 2.0 * math.pi * f1_hz
    w2 = math.inf if f2_hz is None else 2.0 * math.pi * f2_hz
    k_eq = p.k * p.kt / (p.k + p.kt)
    peaks = [math.sqrt(k_eq / p.ms), math.sqrt((p.k + p.kt) / p.mu)]
    if math.isinf(w2):
        top = max(w1, 4.0 * peaks[1])
        inside = [x for x in peaks if w1 < x < top]
        finite = scipy.integrate.quad(integrand, w1, top, points=inside or None, limit=200,
                                      epsabs=0.0, epsrel=epsrel)[0] if top > w1 else 0.0
        tail = scipy.integrate.quad(integrand, top, math.inf, limit=200, epsabs=0.0,
                                    epsrel=epsrel)[0]
        return (finite + tail) / math.pi
    inside = [x for x in peaks if w1 < x < w2]
    val = scipy.integrate.quad(integrand, w1, w2, points=inside or None, limit=200, epsabs=0.0,
                               epsrel=epsrel)[0]
    return val / math.pi
