"""Pareto fronts of two objectives to minimise (e.g. comfort against road holding)."""

from __future__ import annotations

from typing import Any, Optional, Sequence, Tuple

import numpy as np
from numpy.typing import NDArray

from semiactive.plotting._mpl import new_figure


def pareto_mask(x: Any, y: Any) -> NDArray[np.bool_]:
    """True for the points ``(x[i], y[i])`` that no other point dominates when both objectives
    are minimised (another point is as good in both and better in one). NaNs are never on the
    front."""
    xa = np.asarray(x, dtype=float).ravel()
    ya = np.asarray(y, dtype=float).ravel()
    if xa.shape != ya.shape:
        raise ValueError(f"x and y must have the same size, got {xa.size} and {ya.size}")
    ok = np.isfinite(xa) & np.isfinite(ya)
    front = np.zeros(xa.shape, dtype=bool)
    idx = np.flatnonzero(ok)
    # sort by x, then y; a point is on the front if its y is below every y seen before it
    order = idx[np.lexsort((ya[idx], xa[idx]))]
    best = np.inf
    last: Optional[Tuple[float, float]] = None
    for i in order:
        point = (xa[i], ya[i])
        if ya[i] < best:
            front[i] = True
            best = ya[i]
            last = point
        elif last is not None and point == last:
            front[i] = True  # duplicates of a front point are not dominated
    return front


def pareto_front_figure(
    x: Any,
    y: Any,
    labels: Tuple[str, str] = ("objective 1", "objective 2"),
    point_labels: Optional[Sequence[str]] = None,
    title: str = "",
) -> Any:
    """All points ``(x, y)`` in grey and the Pareto front (both minimised) as a line.

    Args:
        x, y: the two objectives of each candidate (same size).
        labels: axis labels (with units).
        point_labels: optional text per point, drawn beside the front points.
        title: figure title.

    Returns:
        The matplotlib Figure.
    """
    xa = np.asarray(x, dtype=float).ravel()
    ya = np.asarray(y, dtype=float).ravel()
    front = pareto_mask(xa, ya)
    fig, ax = new_figure(figsize=(6.0, 4.5), layout="constrained")
    ax.scatter(xa[~front], ya[~front], s=10, color="0.7", label="dominated")
    order = np.argsort(xa[front])
    ax.plot(xa[front][order], ya[front][order], "o-", color="C0", label="Pareto front")
    if point_labels is not None:
        for i in np.flatnonzero(front):
            ax.annotate(point_labels[int(i)], (xa[i], ya[i]), fontsize="x-small",
                        xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    if title:
        ax.set_title(title)
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize="small")
    return fig
