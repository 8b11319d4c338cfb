"""Batch evaluation: numpy arrays of speed, c1, c2 broadcast together equal the loop over
scalars; shapes, dtypes and the release of the GIL."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

import semiactive as sa

CAR = sa.QuarterCar()
ROAD = sa.Road.concrete()


def loop(fn, speed, c1, c2, **kw):  # type: ignore[no-untyped-def]
    s, a, b = np.broadcast_arrays(np.asarray(speed, float), np.asarray(c1, float), np.asarray(c2, float))
    out = np.empty(s.shape)
    for idx in np.ndindex(s.shape):
        out[idx] = fn(CAR, ROAD, float(s[idx]), float(a[idx]), float(b[idx]), **kw)
    return out


@pytest.mark.parametrize("band", [None, (4.0, 8.0), (12.0, None)])
def test_variance_batch_equals_loop(band) -> None:  # type: ignore[no-untyped-def]
    speed = np.array([5.0, 20.0, 30.0])[:, None]
    c1 = np.linspace(0.0, 4000.0, 5)[None, :]
    c2 = 1500.0
    got = sa.variance(CAR, ROAD, speed, c1, c2, output="dynamic_load", band=band)
    assert isinstance(got, np.ndarray) and got.shape == (3, 5) and got.dtype == np.float64
    want = loop(sa.variance, speed, c1, c2, output="dynamic_load", band=band)
    np.testing.assert_array_equal(got, want)


def test_variances_batch_is_a_dict_of_arrays() -> None:
    c1 = np.array([[100.0, 200.0], [300.0, 400.0]])
    c2 = np.array([0.0, 4000.0])
    got = sa.variances(CAR, ROAD, 20.0, c1, c2, band=(0.0, 4.0))
    assert list(got) == list(sa.OUTPUTS)
    for name, arr in got.items():
        assert arr.shape == (2, 2)
        for idx in np.ndindex(2, 2):
            one = sa.variances(CAR, ROAD, 20.0, c1[idx], c2[idx[1]], band=(0.0, 4.0))[name]
            assert arr[idx] == one


def test_variance_grad_batch_is_a_tuple_of_arrays() -> None:
    c2 = np.linspace(100.0, 4000.0, 7)
    value, d1, d2 = sa.variance_grad(CAR, ROAD, 25.0, 1000.0, c2, output="sprung_accel", band=(4.0, 8.0))
    for arr in (value, d1, d2):
        assert isinstance(arr, np.ndarray) and arr.shape == (7,)
    for i, c in enumerate(c2):
        v, g1, g2 = sa.variance_grad(CAR, ROAD, 25.0, 1000.0, float(c), output="sprung_accel", band=(4.0, 8.0))
        assert (value[i], d1[i], d2[i]) == (v, g1, g2)


def test_scalars_give_floats_and_arrays_give_arrays() -> None:
    v = sa.variance(CAR, ROAD, 20.0, 1000.0, 1000.0)
    assert type(v) is float
    assert type(sa.variance(CAR, ROAD, np.float64(20.0), np.int64(1000), 1000)) is float
    # a 0-d array counts as a scalar (as in numpy's ufuncs)
    assert type(sa.variance(CAR, ROAD, np.array(20.0), 1000.0, 1000.0)) is float
    one = sa.variance(CAR, ROAD, [20.0], 1000.0, 1000.0)
    assert isinstance(one, np.ndarray) and one.shape == (1,) and one[0] == v
    g = sa.variance_grad(CAR, ROAD, 20.0, 1000.0, 1000.0)
    assert all(type(x) is float for x in g)
    d = sa.variances(CAR, ROAD, 20.0, 1000.0, 1000.0)
    assert all(type(x) is float for x in d.values())


def test_lists_ints_and_other_dtypes_are_accepted() -> None:
    a = sa.variance(CAR, ROAD, [10, 20], [1000, 2000], np.array([500, 600], dtype=np.int32))
    b = sa.variance(CAR, ROAD, np.array([10.0, 20.0], dtype=np.float32), [1000.0, 2000.0], [500.0, 600.0])
    np.testing.assert_array_equal(a, b)


def test_non_contiguous_and_empty_arrays() -> None:
    base = np.linspace(100.0, 4000.0, 20).reshape(4, 5)
    view = base.T[::2]  # strided, not C-contiguous
    got = sa.variance(CAR, ROAD, 20.0, view, 300.0)
    np.testing.assert_array_equal(got, loop(sa.variance, 20.0, view, 300.0))
    empty = sa.variance(CAR, ROAD, 20.0, np.zeros((0, 3)), 300.0)
    assert empty.shape == (0, 3)
    assert sa.variances(CAR, ROAD, 20.0, [], 1.0)["rattle_space"].shape == (0,)


def test_the_inputs_are_not_modified() -> None:
    c1 = np.array([1.0, 2.0, 3.0])
    before = c1.copy()
    sa.variance(CAR, ROAD, 20.0, c1, 1000.0)
    np.testing.assert_array_equal(c1, before)


def test_gil_is_released_during_a_batch() -> None:
    """While a large batch runs in a worker thread, the main thread keeps running. If the GIL
    were held during the computation, the main thread would stall for the whole of it: the
    longest gap between its ticks would span most of the call."""
    c2 = np.linspace(1.0, 4000.0, 400_000)
    window = {}

    def work() -> None:
        window["start"] = time.perf_counter()
        sa.variance(CAR, ROAD, 20.0, 1000.0, c2, band=(4.0, 8.0))
        window["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0)
    worker.join()
    start, end = window["start"], window["end"]
    duration = end - start
    assert duration > 0.05, "the batch was too quick to tell"
    inside = [start] + [t for t in ticks if start < t < end] + [end]
    longest_gap = max(b - a for a, b in zip(inside, inside[1:]))
    assert longest_gap < 0.5 * duration, (
        f"the main thread stalled for {longest_gap:.3f} s of a {duration:.3f} s call"
    )
