"""ISO 2631-1 weighted comfort: the closed form against an independent quadrature in numpy
(the transfer function from sa.frequency_response, the weighting from the standard's
formulas), its gradient against finite differences, the comfort scale, and bad input."""

import math

import numpy as np
import pytest

import semiactive as sa


def wk(f: np.ndarray) -> np.ndarray:
    """|W_k(j 2 pi f)| from ISO 2631-1 Annex A, written out independently of the library."""
    s = 2j * np.pi * f
    w = lambda hz: 2.0 * np.pi * hz  # noqa: E731
    q = 1.0 / math.sqrt(2.0)
    hh = s**2 / (s**2 + w(0.4) / q * s + w(0.4) ** 2)
    hl = w(100.0) ** 2 / (s**2 + w(100.0) / q * s + w(100.0) ** 2)
    ht = (1 + s / w(12.5)) / (1 + s / (0.63 * w(12.5)) + (s / w(12.5)) ** 2)
    hs = (s**2 + w(2.37) / 0.91 * s + w(2.37) ** 2) / (s**2 + w(3.35) / 0.91 * s + w(3.35) ** 2)
    return np.abs(hh * hl * ht * hs)


def oracle(car, road, speed, c1, c2, f1=1e-4, f2=1e4):  # type: ignore[no-untyped-def]
    f = np.geomspace(f1, f2, 400_001)
    h = sa.frequency_response(car, c1, c2, "sprung_accel", f)
    pole = road.a * speed
    om = 2.0 * np.pi * f
    density = np.abs(h) ** 2 * wk(f) ** 2 * 2.0 * road.sigma**2 * pole / (om**2 + pole**2)
    # (1/2pi) int over both signs of w = 2 int_0^inf df; trapezoid in log f
    y = density * f * 2.0
    u = np.log(f)
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(u)))


@pytest.mark.parametrize("road_name, speed, c1, c2", [("asphalt", 20.0, 1500.0, 0.0), ("rough", 15.0, 300.0, 4000.0)])
def test_closed_form_agrees_with_numpy_quadrature(road_name: str, speed: float, c1: float, c2: float) -> None:
    car = sa.QuarterCar()
    road = getattr(sa.Road, road_name)()
    v = sa.weighted_accel_variance(car, road, speed, c1, c2)
    assert v == pytest.approx(oracle(car, road, speed, c1, c2), rel=1e-7)
    vb = sa.weighted_accel_variance(car, road, speed, c1, c2, band=(4.0, 8.0))
    assert vb == pytest.approx(oracle(car, road, speed, c1, c2, 4.0, 8.0), rel=1e-7)
    # weighting lowers the variance (|W_k| ~ 0.5 at the body mode)
    assert v < sa.variance(car, road, speed, c1, c2)
    assert sa.weighted_accel_variance(car, road, speed, c1, c2, weighting="Wd") > 0.0


def test_gradient_and_comfort_scale() -> None:
    car, road = sa.QuarterCar(), sa.Road.concrete()
    v, g1, g2 = sa.weighted_accel_variance_grad(car, road, 20.0, 1200.0, 2500.0)
    assert v == pytest.approx(sa.weighted_accel_variance(car, road, 20.0, 1200.0, 2500.0), rel=1e-12)
    h = 1.0
    fd1 = (sa.weighted_accel_variance(car, road, 20.0, 1200.0 + h, 2500.0)
           - sa.weighted_accel_variance(car, road, 20.0, 1200.0 - h, 2500.0)) / (2 * h)
    assert g1 == pytest.approx(fd1, rel=1e-6)
    fd2 = (sa.weighted_accel_variance(car, road, 20.0, 1200.0, 2500.0 + h)
           - sa.weighted_accel_variance(car, road, 20.0, 1200.0, 2500.0 - h)) / (2 * h)
    assert g2 == pytest.approx(fd2, rel=1e-6)
    assert sa.comfort_class(math.sqrt(v)) in {
        "not uncomfortable", "a little uncomfortable", "fairly uncomfortable"}
    assert sa.comfort_class(0.1) == "not uncomfortable"
    assert sa.comfort_class(3.0) == "extremely uncomfortable"


def test_bad_input_is_typed() -> None:
    car, road = sa.QuarterCar(), sa.Road.asphalt()
    with pytest.raises(sa.UnknownNameError, match="weighting"):
        sa.weighted_accel_variance(car, road, 20.0, 1000.0, 0.0, weighting="Wz")
    with pytest.raises(sa.ParameterError, match="speed"):
        sa.weighted_accel_variance(car, road, -1.0, 1000.0, 0.0)
    with pytest.raises(sa.DampingError):
        sa.weighted_accel_variance(car, road, 20.0, -1.0, 0.0)
    with pytest.raises(sa.BandError):
        sa.weighted_accel_variance(car, road, 20.0, 1000.0, 0.0, band=(8.0, 4.0))
    with pytest.raises(sa.ParameterError, match="a_w"):
        sa.comfort_class(float("nan"))
    assert issubclass(sa.UnknownNameError, ValueError)


def test_paper_report_lists_iso_comfort() -> None:
    from semiactive.cli.commands import comfort_lines

    s = sa.schedule(roads=["asphalt"])
    lines = comfort_lines(s)
    row = next(line for line in lines if line.startswith("asphalt"))
    values = [float(x) for x in row.split()[1:6]]
    car, road = sa.QuarterCar(), sa.Road.asphalt()
    c = s.cells[0][0]
    assert values[0] == pytest.approx(math.sqrt(sa.weighted_accel_variance(car, road, 20.0, c.c1, c.c2)), abs=5e-4)
    assert values[4] == pytest.approx(math.sqrt(sa.weighted_accel_variance(car, road, 20.0, 1500.0, 0.0)), abs=5e-4)
    assert row.endswith(sa.comfort_class(values[4]))
