"""Time histories of a simulation, stacked on a shared time axis."""

from __future__ import annotations

from typing import Any, Mapping, Optional, Sequence

import numpy as np

from semiactive.plotting._mpl import new_figure


def simulation_traces_figure(
    t: Any,
    traces: Mapping[str, Any],
    units: Optional[Mapping[str, str]] = None,
    events: Sequence[float] = (),
    title: str = "",
) -> Any:
    """One subplot per entry of ``traces`` (name -> values over ``t`` [s]); ``events`` are
    times [s] marked by vertical lines on every subplot (e.g. a change of road class).

    Args:
        t: times [s], 1-D.
        traces: name -> array of the same length as ``t`` (or 2-D ``(len(t), n)`` for several
            lines, e.g. commanded and delivered force).
        units: optional name -> unit for the y labels.
        events: times [s] to mark.
        title: figure title.

    Returns:
        The matplotlib Figure.
    """
    ta = np.asarray(t, dtype=float)
    if ta.ndim != 1:
        raise ValueError(f"t must be 1-D, got shape {ta.shape}")
    if not traces:
        raise ValueError("traces must name at least one signal")
    for name, values in traces.items():
        if np.asarray(values).shape[:1] != ta.shape:
            raise ValueError(
                f"traces[{name!r}]: expected {ta.size} samples, got shape {np.shape(values)}"
            )
    n = len(traces)
    fig, axes = new_figure(n, 1, figsize=(8.0, 1.8 * n + 0.8), layout="constrained",
                           sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (name, values) in zip(axes, traces.items()):
        ax.plot(ta, np.asarray(values, dtype=float), linewidth=0.8)
        unit = (units or {}).get(name)
        ax.set_ylabel(f"{name} [{unit}]" if unit else name)
        for e in events:
            ax.axvline(e, color="0.5", linewidth=0.8, linestyle="--")
        ax.grid(True, linewidth=0.3)
    axes[-1].set_xlabel("time t [s]")
    if title:
        fig.suptitle(title)
    return fig
