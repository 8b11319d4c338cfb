"""Frequency-response magnitude plots (the paper's Figures 3, 5 and 6)."""

from __future__ import annotations

from typing import Any, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from semiactive._native import PAPER_BANDS, QuarterCar, frequency_response, output_unit
from semiactive.plotting._mpl import new_figure

#: Damping settings [Ns/m] shown by default: c1 held while c2 grows, at two levels of c1, so the
#: figure shows the trends the paper describes for its Figure 3.
DEFAULT_DAMPINGS: Tuple[Tuple[float, float], ...] = (
    (1000.0, 0.0),
    (1000.0, 2000.0),
    (1000.0, 4000.0),
    (3000.0, 0.0),
    (3000.0, 4000.0),
)


def frequency_response_figure(
    car: Optional[QuarterCar] = None,
    dampings: Sequence[Tuple[float, float]] = DEFAULT_DAMPINGS,
    output: str = "sprung_accel",
    freqs_hz: Optional[Any] = None,
    labels: Optional[Sequence[str]] = None,
    bands: Sequence[Tuple[float, Optional[float]]] = PAPER_BANDS,
    title: Optional[str] = None,
) -> Any:
    """|H(j 2 pi f)| of ``output`` per metre of road displacement against f [Hz], one curve per
    ``(c1, c2)`` [Ns/m] of ``dampings``, on log-log axes with the edges of ``bands`` marked.

    Args:
        car: the vehicle (paper Table 1 if None).
        dampings: ``(c1, c2)`` pairs [Ns/m].
        output: output name (see ``semiactive.OUTPUTS``).
        freqs_hz: frequencies [Hz] (default 400 points from 0.1 to 100 Hz, log-spaced).
        labels: one legend label per damping (default ``"c1 = ..., c2 = ..."``).
        bands: bands whose edges are drawn as vertical lines (the paper's four by default).
        title: figure title (default names the output).

    Returns:
        The matplotlib Figure.
    """
    car = QuarterCar() if car is None else car
    f = np.logspace(-1, 2, 400) if freqs_hz is None else np.asarray(freqs_hz, dtype=float)
    if labels is not None and len(labels) != len(dampings):
        raise ValueError(f"labels: expected {len(dampings)} labels, got {len(labels)}")
    fig, ax = new_figure(figsize=(7.0, 4.5), layout="constrained")
    for i, (c1, c2) in enumerate(dampings):
        h = frequency_response(car, float(c1), float(c2), output, f)
        label = labels[i] if labels is not None else f"c1 = {c1:g}, c2 = {c2:g} Ns/m"
        ax.loglog(f[f > 0], np.abs(h[f > 0]), label=label)
    edges = sorted({e for b in bands for e in b if e is not None and e > 0})
    for e in edges:
        ax.axvline(e, color="0.6", linewidth=0.8, linestyle=":")
    unit = output_unit(output)
    per = "1/m" if unit == "-" else f"({unit})/m"
    ax.set_xlabel("excitation frequency f [Hz]")
    ax.set_ylabel(f"|H| [{per}]")
    ax.set_title(title if title is not None else f"frequency response: {output} / road")
    ax.grid(True, which="both", linewidth=0.3)
    ax.legend(fontsize="small")
    return fig


Setting = Union[Tuple[float, float], Sequence[Tuple[float, float]]]


def schedule_response_figure(
    car: Optional[QuarterCar],
    curves: Mapping[str, Setting],
    bands: Sequence[Tuple[float, Optional[float]]] = PAPER_BANDS,
    output: str = "sprung_accel",
    freqs_hz: Optional[Any] = None,
    title: Optional[str] = None,
) -> Any:
    """|H(j 2 pi f)| of ``output`` for several damping settings, where a setting is one
    ``(c1, c2)`` [Ns/m] for all frequencies or one ``(c1, c2)`` per band of ``bands`` (each band
    drawn with its own coefficients, as the scheduled controller would): the paper's Figures 5
    (sprung_accel) and 6 (dynamic_load) with passive, static-optimal and dynamic-optimal curves.

    Returns:
        The matplotlib Figure.
    """
    car = QuarterCar() if car is None else car
    f = np.logspace(-1, 2, 600) if freqs_hz is None else np.asarray(freqs_hz, dtype=float)
    fig, ax = new_figure(figsize=(7.0, 4.5), layout="constrained")
    styles = ["-", "--", ":", "-."]
    for i, (label, setting) in enumerate(curves.items()):
        per_band = _per_band(setting, len(bands))
        h = np.full(f.shape, np.nan)
        for (lo, hi), (c1, c2) in zip(bands, per_band):
            sel = (f >= lo) & (f < (np.inf if hi is None else hi))
            if sel.any():
                h[sel] = np.abs(frequency_response(car, float(c1), float(c2), output, f[sel]))
        ax.loglog(f[f > 0], h[f > 0], styles[i % len(styles)], label=label)
    for e in sorted({e for b in bands for e in b if e is not None and e > 0}):
        ax.axvline(e, color="0.6", linewidth=0.8, linestyle=":")
    unit = output_unit(output)
    per = "1/m" if unit == "-" else f"({unit})/m"
    ax.set_xlabel("excitation frequency f [Hz]")
    ax.set_ylabel(f"|H| [{per}]")
    ax.set_title(title if title is not None else f"{output} / road: scheduled damping")
    ax.grid(True, which="both", linewidth=0.3)
    ax.legend(fontsize="small")
    return fig


def _per_band(setting: Setting, n: int) -> Sequence[Tuple[float, float]]:
    items: Sequence[Any] = setting
    if isinstance(items[0], (int, float, np.floating, np.integer)):
        return [(float(items[0]), float(items[1]))] * n
    pairs = [(float(a), float(b)) for a, b in items]
    if len(pairs) != n:
        raise ValueError(f"expected one (c1, c2) per band ({n}), got {len(pairs)}")
    return pairs
