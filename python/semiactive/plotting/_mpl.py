"""Lazy access to matplotlib, with a clear message when the ``plot`` extra is missing."""

from __future__ import annotations

from typing import Any, Tuple


def new_figure(
    nrows: int = 1, ncols: int = 1, sharex: bool = False, **kwargs: Any
) -> Tuple[Any, Any]:
    """A new ``Figure(**kwargs)`` (no pyplot, no GUI backend) and its axes from
    ``Figure.subplots(nrows, ncols, sharex=sharex)`` (one Axes, or an array of them)."""
    try:
        from matplotlib.figure import Figure
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "semiactive's plots need matplotlib: pip install 'semiactive[plot]'"
        ) from e
    fig = Figure(**kwargs)
    axes = fig.subplots(nrows, ncols, sharex=sharex, squeeze=True)
    return fig, axes
