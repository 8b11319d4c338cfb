"""The loss chain from Python: the rungs and baselines, their consistency, the damper and sensor
options, errors naming the bad field, and the ``losses`` command."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import semiactive as sa
from semiactive.cli import main

RUNGS = ["a_active_lqr", "b_linear", "c_ideal_semi_active", "d_damper", "e_estimators", "f_product"]
BASELINES = ["f_product_weighted", "passive_best", "skyhook_on_off", "groundhook", "hybrid", "sh_add", "lqr_clipped"]


@functools.lru_cache(maxsize=1)
def paper_schedule() -> Any:
    return sa.schedule()


@pytest.fixture(scope="module")
def chain() -> sa.LossChainResult:
    return sa.loss_chain([("concrete", 20.0, 60.0)], schedule=paper_schedule(), seed=3)


def test_every_rung_and_baseline_is_run_in_order(chain: sa.LossChainResult) -> None:
    assert [r.name for r in chain.runs] == RUNGS + BASELINES
    for r in chain.runs:
        assert np.isfinite([r.accel_rms, r.load_rms, r.rattle_rms, r.comfort_gain]).all(), r
        assert r.label and r.label != r.name


def test_gains_are_measured_against_the_passive_damper_of_equal_road_holding(chain: sa.LossChainResult) -> None:
    curve = chain.passive_curve
    c, acc, load = (np.asarray(curve[k]) for k in ("c", "accel_rms", "load_rms"))
    assert np.all(np.diff(c) > 0)
    for r in chain.runs:
        assert r.comfort_gain == pytest.approx(1.0 - r.accel_rms / r.passive_accel_rms, rel=1e-12)
        if r.passive_beyond:
            assert r.load_rms < load.min() and r.passive_load_rms == pytest.approx(load.min())
        else:
            # no passive point on the curve holding the road as well is more comfortable
            assert r.passive_load_rms <= r.load_rms * (1 + 1e-12)
            assert np.all(acc[load <= r.load_rms] >= r.passive_accel_rms * (1 - 1e-9))


def test_the_chain_orders_as_the_physics_says(chain: sa.LossChainResult) -> None:
    g = {r.name: r.comfort_gain for r in chain.runs}
    # an active actuator with full state beats any semi-active damper; the ideal semi-active
    # damper beats the real one with its lag and current range
    assert g["a_active_lqr"] > g["c_ideal_semi_active"] > g["d_damper"]
    assert g["c_ideal_semi_active"] > 0.1
    # the product keeps a real part of the ideal gain on this road
    assert g["f_product"] > 0.05, g
    assert chain.product_share_of_ideal == pytest.approx(g["f_product"] / g["c_ideal_semi_active"])
    assert sum(chain.product_road_share) == pytest.approx(1.0)
    assert chain.product_road_share[1] > 0.8, "concrete is recognised"
    # the estimators' runs report the body-velocity error, the others do not
    for r in chain.runs:
        has = r.name in ("e_estimators", "f_product", "f_product_weighted") or r.name in BASELINES[2:]
        assert (r.body_velocity_error is not None) == has, r.name


def test_reproducible_and_options_matter(chain: sa.LossChainResult) -> None:
    short = [("asphalt", 20.0, 30.0)]
    a = sa.loss_chain(short, schedule=paper_schedule(), baselines=False, seed=5)
    b = sa.loss_chain(short, schedule=paper_schedule(), baselines=False, seed=5)
    assert a == b
    assert [r.name for r in a.runs] == RUNGS + ["f_product_weighted"]
    paper = sa.loss_chain(short, schedule=paper_schedule(), baselines=False, seed=5, sensors="paper")
    # without the accelerometer the body velocity is estimated worse
    e = lambda res: res.get("e_estimators").body_velocity_error  # noqa: E731
    assert e(paper) > 1.5 * e(a)
    stiff = sa.Damper.viscous(1500.0, 1600.0, 0.0)
    narrow = sa.loss_chain(short, schedule=paper_schedule(), baselines=False, seed=5, damper=stiff)
    assert narrow.damper_range == pytest.approx((1500.0, 1600.0), rel=1e-9)
    # a damper that can barely vary keeps almost nothing of the ideal gain
    assert narrow.get("d_damper").comfort_gain < 0.5 * a.get("d_damper").comfort_gain
    with pytest.raises(KeyError, match="no run 'x'"):
        a.get("x")
    assert "(f) + detection" in a.table() and len(a.to_rows()) == len(a.runs)


def test_dampers_from_tables_and_their_errors() -> None:
    d = sa.Damper.mr_default()
    lo, hi = d.dissipative_range
    assert lo < 500.0 < 5000.0 < hi and d.response_time_s == 0.015
    assert sa.Damper.mr_hard_off_state().dissipative_range[0] > 800.0
    csv = "velocity, 0, 1, 2\n0, 0, 0, 0\n0.5, 100, 1000, 2000\n1.5, 300, 1500, 3000\n"
    t = sa.Damper.from_csv(csv, 0.01)
    assert t.force(1.5, 2.0) == pytest.approx(3000.0, abs=1.0)
    v = sa.Damper.from_table([0.0, 0.5, 1.5], [0.0, 1.0, 2.0],
                             np.array([[0, 0, 0], [100, 1000, 2000], [300, 1500, 3000]], dtype=float), 0.01)
    assert v.force(0.5, 1.0) == pytest.approx(t.force(0.5, 1.0))
    with pytest.raises(sa.DamperTableError, match="row 3") as e:
        sa.Damper.from_csv("velocity, 0, 1\n0, 0, 0\n0.5, 100, 50\n")
    assert "column" in str(e.value)
    with pytest.raises(sa.DamperTableError, match="row"):
        sa.Damper.from_csv("velocity, 0, 1\n0, 0, 0\n0.5, 100\n")  # ragged
    with pytest.raises(sa.DamperTableError, match="shape"):
        sa.Damper.from_table([0.0, 1.0], [0.0, 1.0], np.zeros((3, 2)))
    with pytest.raises(sa.ParameterError, match="c_max"):
        sa.Damper.viscous(100.0, 50.0)
    with pytest.raises(sa.ParameterError, match="response_time_s"):
        sa.Damper.viscous(100.0, 500.0, float("nan"))
    assert isinstance(sa.DamperTableError("x"), ValueError)


@pytest.mark.parametrize(
    "kwargs, error, field",
    [
        ({"sensors": "lidar"}, ValueError, "sensors"),
        ({"sensors": {"noise": 1.0}}, ValueError, "noise"),
        ({"sensors": {"rel_displacement_noise_m": float("nan")}}, sa.ParameterError, "rel_displacement_noise_m"),
        ({"sensors": {"body_accelerometer": {"bias": 1e3}}}, sa.ParameterError, "bias"),
        ({"segments": [("asphalt", 20.0, 4000.0)]}, sa.SettingsError, "segments"),
        ({"segments": [("asphalt", 20.0, 10.0)], "warm_up": 20.0}, sa.SettingsError, "warm_up"),
        ({"segments": [("gravel", 20.0, 10.0)]}, sa.UnknownNameError, "gravel"),
        ({"segments": [("asphalt", -1.0, 10.0)]}, sa.SemiactiveError, "speed"),
        ({"seed": -1}, ValueError, "seed"),
    ],
)
def test_bad_input_names_the_field(kwargs: Any, error: type, field: str) -> None:
    args = {"segments": [("asphalt", 20.0, 10.0)], "schedule": paper_schedule(), "baselines": False, **kwargs}
    with pytest.raises(error, match=field):
        sa.loss_chain(**args)


def test_losses_command_writes_table_csv_and_figure(tmp_path: Path, capsys: Any) -> None:
    out = tmp_path / "losses"
    assert main(["losses", "--out", str(out), "--seconds", "20", "--no-baselines", "--quiet"]) == 0
    text = (out / "losses.md").read_text()
    for drive in ("asphalt, 20 m/s", "concrete, 20 m/s", "rough, 15 m/s", "mixed"):
        assert f"## {drive}" in text
    assert "| (f) + detection: the product |" in text
    rows = (out / "losses.csv").read_text().splitlines()
    assert rows[0].startswith("drive,name,accel_rms") and len(rows) == 1 + 4 * 7
    assert (out / "losses.png").stat().st_size > 10_000
    # the schedule is the damper's (bounded by its hardest slope) unless --c-max sets the bound
    assert "(the damper's hardest slope)" in text and "c1, c2 <= 7538 Ns/m" in text
    own = tmp_path / "own"
    assert main(["losses", "--out", str(own), "--seconds", "10", "--no-baselines", "--quiet", "--c-max", "4000"]) == 0
    own_text = (own / "losses.md").read_text()
    assert "c1, c2 <= 4000 Ns/m (c_max of the settings), largest c2 4000 Ns/m" in own_text
    capsys.readouterr()
    assert main(["losses", "--out", str(out), "--seconds", "1e9", "--quiet"]) == 1
    assert "--seconds" in capsys.readouterr().err
    bad = tmp_path / "bad.csv"
    bad.write_text("velocity, 0, 1\n0, 0, 0\n0.5, 100, 50\n")
    assert main(["losses", "--out", str(out), "--damper-csv", str(bad), "--quiet"]) == 1
    assert "bad.csv" in capsys.readouterr().err


def test_simulate_runs_the_baselines_as_the_loss_chain_does() -> None:
    drive = [("rough", 15.0, 30.0)]
    chain = sa.loss_chain(drive, schedule=paper_schedule(), seed=4)
    for law, name in [("sh_add", "sh_add"), ("skyhook_on_off", "skyhook_on_off"), ("groundhook", "groundhook"),
                      ("hybrid", "hybrid"), ("controller", "f_product")]:
        run = sa.simulate(drive, schedule=paper_schedule(), law=law, damper=sa.Damper.mr_default(),
                          sensors="default", seed=4)
        want = chain.get(name)
        assert run.law == law
        assert run.rms["sprung_accel"] == pytest.approx(want.accel_rms, rel=1e-12), law
        assert run.rms["dynamic_load"] == pytest.approx(want.load_rms, rel=1e-12), law
        assert run.body_velocity_error == pytest.approx(want.body_velocity_error, rel=1e-12), law
        assert "body_velocity_estimate" in run.controller
        if law != "controller":
            cmd = run.controller["command"]
            lo, hi = sa.Damper.mr_default().command_range
            assert cmd.min() >= lo - 1e-12 and cmd.max() <= hi + 1e-12
    # the clipped LQR: tuned to the best passive damper's road holding here (the loss chain tunes
    # it to the product's), so it differs from the chain's row but is a working law
    lqr = sa.simulate(drive, schedule=paper_schedule(), law="lqr", seed=4)
    assert np.isfinite(lqr.rms["sprung_accel"]) and lqr.rms["sprung_accel"] < chain.get("passive_best").accel_rms
    # the linear law through the damper: a clipped (c1, c2)
    semi = sa.simulate(drive, law="semi_active", c1=1000.0, c2=3000.0, seed=4, sensors="paper")
    ideal = sa.simulate(drive, law="linear", c1=1000.0, c2=3000.0, seed=4)
    assert semi.rms["sprung_accel"] > ideal.rms["sprung_accel"]  # the damper cannot push
    with pytest.raises(sa.SettingsError, match="law must be one of"):
        sa.simulate(drive, law="magic")
    with pytest.raises(sa.SettingsError, match="linear law"):
        sa.simulate(drive, law="linear", damper=sa.Damper.mr_default())
    with pytest.raises(sa.ParameterError, match="noise_std"):
        sa.simulate(drive, law="sh_add", sensors={"body_accelerometer": {"noise_std": -1.0}})
