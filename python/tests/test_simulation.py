"""simulate: the linear law against the closed-form variances, the scheduled controller against
a passive damper, reproducibility and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

import semiactive as sa

CAR = sa.QuarterCar()


@pytest.mark.parametrize("c1, c2", [(1500.0, 0.0), (1000.0, 3000.0)])
def test_linear_law_matches_the_closed_form_variances(c1: float, c2: float) -> None:
    road = sa.Road.concrete()
    r = sa.simulate([(road, 20.0, 400.0)], law="linear", c1=c1, c2=c2, record_every=0, batch_duration=20.0, seed=3)
    want = sa.variances(CAR, road, 20.0, c1, c2)
    for name in sa.OUTPUTS:
        rel = r.rms[name] / math.sqrt(want[name]) - 1.0
        # four standard errors of the batch means, plus 1 % for the discretisation
        assert abs(rel) < 4.0 * r.rms_relative_error[name] + 0.01, (name, rel, r.rms_relative_error[name])
    assert r.t.size == 0 and r.law == "linear" and r.controller == {}


def test_traces_are_consistent() -> None:
    r = sa.simulate([("asphalt", 20.0, 3.0), ("rough", 10.0, 2.0)], law="linear", c1=1500.0, record_every=10, warm_up=1.0)
    n = r.t.size
    assert n == 1000 and r.t[-1] == pytest.approx(5.0 - 10 * 5e-4, abs=1e-9)  # step starts
    for arr in (r.road, r.force, r.speed, r.segment, *r.outputs.values()):
        assert arr.shape == (n,)
    assert set(np.unique(r.segment)) == {0, 1}
    assert np.all(r.speed[r.segment == 0] == 20.0) and np.all(r.speed[r.segment == 1] == 10.0)
    # the applied force is the linear law of the recorded velocities
    np.testing.assert_allclose(r.force, 1500.0 * r.outputs["rel_velocity"], rtol=1e-9, atol=1e-9)
    assert r.segment_starts() == [0.0, 3.0]
    assert [s[0] for s in r.segments] == ["asphalt", "rough"]


def test_reproducible_and_seeded() -> None:
    a = sa.simulate([("asphalt", 20.0, 2.0)], law="linear", seed=5, warm_up=0.5)
    b = sa.simulate([("asphalt", 20.0, 2.0)], law="linear", seed=5, warm_up=0.5)
    c = sa.simulate([("asphalt", 20.0, 2.0)], law="linear", seed=6, warm_up=0.5)
    np.testing.assert_array_equal(a.road, b.road)
    assert not np.array_equal(a.road, c.road)


CLOSED_LOOP_SEGMENTS = [("asphalt", 20.0, 40.0), ("concrete", 20.0, 40.0), ("rough", 15.0, 40.0)]


@pytest.fixture(scope="module")
def closed_loop():  # type: ignore[no-untyped-def]
    segments = CLOSED_LOOP_SEGMENTS
    sched = sa.schedule()
    ctrl = sa.simulate(segments, schedule=sched, seed=11)
    passive = sa.simulate(segments, law="linear", c1=1500.0, seed=11)
    return sched, ctrl, passive


def test_controller_recognises_the_road_class(closed_loop) -> None:  # type: ignore[no-untyped-def]
    _, ctrl, _ = closed_loop
    cls = ctrl.controller["road_class"]
    for i, start in enumerate(ctrl.segment_starts()):
        sel = (ctrl.segment == i) & (ctrl.t > start + 8.0)
        assert np.mean(cls[sel] == i) > 0.8, i


def test_controller_uses_the_schedule_and_beats_passive(closed_loop) -> None:  # type: ignore[no-untyped-def]
    sched, ctrl, passive = closed_loop
    c = ctrl.controller
    assert set(c) >= {"road_class", "band", "current", "duty", "c1", "c2", "flags"}
    # in a schedule cell the controller uses that cell's (c1, c2) (f32), except while it ramps
    # from the previous cell's (glitch-free changes): most of the time, and never outside the
    # range of the schedule's values
    hits = total = 0
    for r_i in range(3):
        for b_i in range(4):
            sel = (c["road_class"] == r_i) & (c["band"] == b_i)
            c1, c2 = sched.lookup(r_i, b_i)
            same = np.isclose(c["c1"][sel], np.float32(c1), rtol=1e-6) & np.isclose(c["c2"][sel], np.float32(c2), rtol=1e-6)
            hits += int(same.sum())
            total += int(sel.sum())
    assert hits > 0.6 * total, (hits, total)
    assert c["c1"].min() >= sched.c1.min() - 1e-3 and c["c1"].max() <= sched.c1.max() + 1e-3
    assert c["c2"].min() >= sched.c2.min() - 1e-3 and c["c2"].max() <= sched.c2.max() + 1e-3
    assert np.all((c["duty"] >= 0.0) & (c["duty"] <= 1.0))
    assert ctrl.rms["sprung_accel"] < passive.rms["sprung_accel"]
    # The product's figure: comfort against the most comfortable passive damper (c2 = 0, analytic,
    # weighted like the statistics: warm-up out of the first segment) whose RMS dynamic load is at
    # most the product's. The soft off-state damper trades some road holding for comfort, so a
    # stiffer passive damper may hold the road better; at equal road holding the product must
    # still be clearly more comfortable.
    car = sa.QuarterCar()
    c = np.geomspace(200.0, 6000.0, 400)
    acc, load = np.zeros_like(c), np.zeros_like(c)
    weights = [40.0 - 5.0, 40.0, 40.0]
    for (road, speed, _), w in zip(CLOSED_LOOP_SEGMENTS, weights):
        var = sa.variances(car, getattr(sa.Road, road)(), speed, c, 0.0)
        acc += w * var["sprung_accel"] / sum(weights)
        load += w * var["dynamic_load"] / sum(weights)
    acc, load = np.sqrt(acc), np.sqrt(load)
    same_holding = load <= ctrl.rms["dynamic_load"]
    assert same_holding.any()
    passive_accel = acc[same_holding].min()
    gain = 1.0 - ctrl.rms["sprung_accel"] / passive_accel
    assert gain > 0.05, (gain, ctrl.rms, passive_accel)
    # and the road holding stays within 70 % of the best passive damper's. The bound follows the
    # schedule: its top-band cells (c1 of 140-280 Ns/m, c2 4000), which the detector favours on
    # these broadband roads (band weights [1, 1, 1, 3]), hold the road 1.3-1.5x worse than the
    # best passive damper even as fixed cells with true band knowledge (docs/closed-loop.md,
    # rung (e)); measured here 1.58x (it was 1.4x with the weights [1, 1, 1, 2], at 2-5 points
    # less comfort at equal road holding).
    assert ctrl.rms["dynamic_load"] < 1.7 * load.min(), (ctrl.rms["dynamic_load"], load.min())


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        ({"dt": 0.0}, sa.ParameterError, "dt"),
        ({"segments": []}, sa.ShapeError, "no segment"),
        ({"segments": [("asphalt", -1.0, 1.0)]}, sa.ParameterError, "speed"),
        ({"segments": [("asphalt", 20.0, 0.0)]}, sa.ParameterError, "duration"),
        ({"segments": [("gravel", 20.0, 1.0)]}, sa.UnknownNameError, "gravel"),
        ({"segments": [("asphalt", 20.0)]}, ValueError, "segments\\[0\\]"),
        ({"segments": [{"road": "asphalt", "speed": 20.0, "duration": 1.0, "hump": 1}]}, ValueError, "hump"),
        ({"segments": [{"road": "asphalt", "speed": 20.0, "duration": 1.0, "harmonic_amplitude": 0.01}]}, ValueError, "both"),
        ({"law": "skyhook"}, sa.SettingsError, "law"),
        ({"law": "linear", "c1": -1.0}, sa.DampingError, "c1"),
        ({"sample_rate_hz": 300.0}, sa.SettingsError, "whole multiple"),
        ({"noise_std": -1.0}, sa.ParameterError, "noise_std"),
        ({"rms_prediction": "exact"}, sa.SettingsError, "rms_prediction"),
        ({"warm_up": -1.0}, sa.ParameterError, "warm_up"),
        ({"sample_rate_hz": 1e300}, sa.SettingsError, "sample_rate_hz"),
        ({"sample_rate_hz": 1e-300}, sa.SettingsError, "sample_rate_hz"),
        ({"law": "linear", "dt": 1e-300}, sa.SettingsError, "integration steps"),
        ({"law": "linear", "segments": [("asphalt", 20.0, 1e300)]}, sa.SettingsError, "integration steps"),
        ({"law": "linear", "record_every": 1, "segments": [("asphalt", 20.0, 2e4)]}, sa.SettingsError,
         "recorded samples"),
    ],
)
def test_bad_input(kwargs, error, match: str) -> None:  # type: ignore[no-untyped-def]
    args = {"segments": [("asphalt", 20.0, 1.0)], **kwargs}
    if args.get("law", "controller") == "controller":
        args.setdefault("schedule", sa.schedule(seed_grid=3, starts=1))
    with pytest.raises(error, match=match):
        sa.simulate(**args)


def test_controller_needs_a_3_by_4_schedule() -> None:
    small = sa.schedule(roads=["asphalt", "rough"])
    with pytest.raises(sa.ShapeError, match="3 x 4"):
        sa.simulate([("asphalt", 20.0, 1.0)], schedule=small)


def test_harmonic_feature_shows_in_the_road() -> None:
    plain = sa.simulate([("asphalt", 20.0, 4.0)], law="linear", seed=2, record_every=1, warm_up=1.0)
    bumpy = sa.simulate([{"road": "asphalt", "speed": 20.0, "duration": 4.0, "harmonic_amplitude": 0.01,
                          "harmonic_wavelength": 4.0}], law="linear", seed=2, record_every=1, warm_up=1.0)
    diff = bumpy.road - plain.road
    s = 20.0 * bumpy.t
    np.testing.assert_allclose(diff, 0.01 * np.sin(2 * np.pi * s / 4.0), atol=1e-9)
