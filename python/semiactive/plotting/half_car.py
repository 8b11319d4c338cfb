"""The half car's frequency responses at the seat and at each axle."""

from __future__ import annotations

from typing import Any, Optional, Sequence, Tuple

import numpy as np

from semiactive.plotting._mpl import new_figure


def half_car_response_figure(
    car: Any,
    speed: float,
    front: Tuple[float, float],
    rear: Tuple[float, float],
    freqs_hz: Optional[Sequence[float]] = None,
    title: str = "",
) -> Any:
    """|H(j 2 pi f)| of the half car to the road under the front wheel (the rear wheel's delayed
    by the wheelbase over ``speed``): the seat's and each axle's body acceleration, each axle's
    suspension travel and dynamic tyre load, for the dampers ``front`` and ``rear`` = (c1, c2)
    [Ns/m]. ``freqs_hz``: default 0.1-50 Hz, log-spaced. Returns a Figure."""
    from semiactive import half_car_frequency_response

    f = np.geomspace(0.1, 50.0, 600) if freqs_hz is None else np.asarray(freqs_hz, dtype=float)
    h = half_car_frequency_response(car, float(speed), front, rear, [float(x) for x in f])
    panels = [
        (("seat_accel", "front_body_accel", "rear_body_accel"), "acceleration [(m/s^2)/m]"),
        (("front_rattle", "rear_rattle"), "suspension travel [m/m]"),
        (("front_dynamic_load", "rear_dynamic_load"), "dynamic tyre load [1/m]"),
    ]
    fig, axes = new_figure(len(panels), 1, sharex=True, figsize=(10, 8))
    for ax, (names, label) in zip(axes, panels):
        for name in names:
            ax.loglog(f, np.abs(h[name]), label=name.replace("_", " "))
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("frequency [Hz]")
    fig.suptitle(title or f"half car at {speed:g} m/s: front (c1, c2) = {front}, rear = {rear}")
    return fig
