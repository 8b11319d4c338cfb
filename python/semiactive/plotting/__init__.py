"""Figures (matplotlib, the optional extra ``semiactive[plot]``).

matplotlib is imported only when a figure is made, so the package works without it; a missing
matplotlib raises ImportError with the install hint. Each function returns a
``matplotlib.figure.Figure`` built without pyplot (no GUI backend needed); save it with
``fig.savefig(path)``.

- :func:`frequency_response_figure`: |H(j 2 pi f)| of an output for several ``(c1, c2)``, with
  the paper's band edges (the paper's Figure 3; Figures 5 and 6 with schedule settings).
- :func:`schedule_response_figure`: the same with one ``(c1, c2)`` per band (Figures 5, 6).
- :func:`schedule_heatmap`: a value per road and band (e.g. the optimal ``c1`` of a schedule).
- :func:`pareto_front_figure`, :func:`pareto_mask`: a trade-off between two objectives.
- :func:`simulation_traces_figure`: time histories stacked on a shared time axis.
- :func:`loss_chain_figure`: the loss chain's comfort gains, per run and drive.
- :func:`half_car_response_figure`: the half car's responses at the seat and at each axle;
- :func:`full_car_response_figure`: the full car's at the seat and at each corner, bounce and roll.
"""

from semiactive.plotting.frequency_response import (
    frequency_response_figure,
    schedule_response_figure,
)
from semiactive.plotting.full_car import full_car_response_figure
from semiactive.plotting.half_car import half_car_response_figure
from semiactive.plotting.loss_chain import loss_chain_figure
from semiactive.plotting.pareto import pareto_front_figure, pareto_mask
from semiactive.plotting.schedule import schedule_heatmap
from semiactive.plotting.simulation import simulation_traces_figure

__all__ = [
    "frequency_response_figure",
    "full_car_response_figure",
    "half_car_response_figure",
    "loss_chain_figure",
    "pareto_front_figure",
    "pareto_mask",
    "schedule_heatmap",
    "schedule_response_figure",
    "simulation_traces_figure",
]
