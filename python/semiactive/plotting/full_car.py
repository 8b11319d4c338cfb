"""The full car's frequency responses at the seat and at each corner."""

from __future__ import annotations

from typing import Any, Optional, Sequence, Tuple

import numpy as np

from semiactive.plotting._mpl import new_figure

Dampers = Tuple[Tuple[float, float], Tuple[float, float], Tuple[float, float], Tuple[float, float]]


def full_car_response_figure(
    car: Any,
    speed: float,
    dampers: Dampers,
    freqs_hz: Optional[Sequence[float]] = None,
    title: str = "",
) -> Any:
    """|H(j 2 pi f)| of the full car at the seat (acceleration) and at each corner (dynamic tyre
    load, suspension travel) for two road inputs: the same profile under the left and right
    wheels ("bounce": heave and pitch) and opposite profiles ("roll": left up, right down), each
    rear wheel on its front wheel's path delayed by the wheelbase over ``speed``; the corner
    dampers ``dampers`` = four (c1, c2) [Ns/m] (front-left, front-right, rear-left, rear-right).
    ``freqs_hz``: default 0.1-50 Hz, log-spaced. Returns a Figure."""
    from semiactive import full_car_frequency_response

    f = np.geomspace(0.1, 50.0, 600) if freqs_hz is None else np.asarray(freqs_hz, dtype=float)
    h = full_car_frequency_response(car, dampers, [float(x) for x in f])
    p = car.to_dict()
    tau = (p["a"] + p["b"]) / float(speed)
    delay = np.exp(-2j * np.pi * f * tau)
    inputs = {
        "bounce": np.stack([np.ones_like(delay), np.ones_like(delay), delay, delay], axis=1),
        "roll": np.stack([np.ones_like(delay), -np.ones_like(delay), delay, -delay], axis=1),
    }
    corners = ("fl", "fr", "rl", "rr")
    panels = [
        ([("seat_accel", "seat")], "seat acceleration [(m/s^2)/m]"),
        ([(f"dynamic_load_{c}", c.upper()) for c in corners], "dynamic tyre load [1/m]"),
        ([(f"rattle_{c}", c.upper()) for c in corners], "suspension travel [m/m]"),
    ]
    fig, axes = new_figure(len(panels), 2, sharex=True, figsize=(12, 9))
    for col, (mode, u) in enumerate(inputs.items()):
        for row, (names, label) in enumerate(panels):
            ax = axes[row][col]
            for name, short in names:
                ax.loglog(f, np.abs(np.sum(h[name] * u, axis=1)) + 1e-300, label=short)
            ax.set_ylabel(label)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=8)
            if row == 0:
                ax.set_title(f"{mode} input")
        axes[-1][col].set_xlabel("frequency [Hz]")
    fig.suptitle(title or f"full car at {speed:g} m/s: corner dampers {dampers}")
    return fig
