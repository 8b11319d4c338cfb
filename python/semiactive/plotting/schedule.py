"""Heat maps of a damping schedule: one value per road (rows) and band (columns)."""

from __future__ import annotations

from typing import Any, Optional, Sequence, Tuple

import numpy as np

from semiactive.plotting._mpl import new_figure


def band_label(band: Tuple[float, Optional[float]]) -> str:
    """``"4-8 Hz"``, or ``"12+ Hz"`` for an open band."""
    f1, f2 = band
    return f"{f1:g}+ Hz" if f2 is None else f"{f1:g}-{f2:g} Hz"


def schedule_heatmap(
    values: Any,
    roads: Sequence[str],
    bands: Sequence[Tuple[float, Optional[float]]],
    title: str = "",
    colorbar_label: str = "",
    fmt: str = "{:.0f}",
    mask: Optional[Any] = None,
) -> Any:
    """A heat map of ``values[i, j]`` for road ``roads[i]`` and band ``bands[j]``, each cell
    annotated with ``fmt``; cells where ``mask`` is True (e.g. infeasible ones) are hatched.

    Args:
        values: 2-D array, shape ``(len(roads), len(bands))`` (e.g. the optimal c1 [Ns/m]).
        roads: row labels.
        bands: ``(f1_hz, f2_hz)`` column bands, ``f2_hz`` None for infinity.
        title, colorbar_label: texts.
        fmt: format of the cell annotations.
        mask: optional boolean array of the same shape marking cells to hatch.

    Returns:
        The matplotlib Figure.
    """
    v = np.asarray(values, dtype=float)
    if v.shape != (len(roads), len(bands)):
        raise ValueError(
            f"values: expected shape ({len(roads)}, {len(bands)}) for the roads and bands, "
            f"got {v.shape}"
        )
    m = None if mask is None else np.asarray(mask, dtype=bool)
    if m is not None and m.shape != v.shape:
        raise ValueError(f"mask: expected shape {v.shape}, got {m.shape}")
    fig, ax = new_figure(figsize=(1.6 * len(bands) + 2.5, 0.7 * len(roads) + 1.8),
                         layout="constrained")
    image = ax.imshow(v, cmap="viridis", aspect="auto")
    ax.set_xticks(range(len(bands)), [band_label(b) for b in bands])
    ax.set_yticks(range(len(roads)), list(roads))
    finite = v[np.isfinite(v)]
    mid = float(np.mean([finite.min(), finite.max()])) if finite.size else 0.0
    for i in range(v.shape[0]):
        for j in range(v.shape[1]):
            text = fmt.format(v[i, j]) if np.isfinite(v[i, j]) else "-"
            colour = "black" if np.isfinite(v[i, j]) and v[i, j] > mid else "white"
            ax.text(j, i, text, ha="center", va="center", color=colour, fontsize="small")
            if m is not None and m[i, j]:
                ax.add_patch(_hatch(j, i))
    fig.colorbar(image, ax=ax, label=colorbar_label)
    if title:
        ax.set_title(title)
    return fig


def _hatch(x: float, y: float) -> Any:
    from matplotlib.patches import Rectangle

    return Rectangle((x - 0.5, y - 0.5), 1.0, 1.0, fill=False, hatch="//", edgecolor="red")
