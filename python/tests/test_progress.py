"""The progress display: live line on a terminal, one summary line otherwise."""

from __future__ import annotations

import io

import pytest

from semiactive.progress import Progress, track


class Clock:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def test_line_shows_count_percentage_and_eta() -> None:
    clock = Clock()
    p = Progress(4, "schedule", stream=io.StringIO(), live=False, clock=clock)
    clock.t += 2.0
    p.advance()
    assert p.line() == "schedule  1/4   25%  elapsed 2.0 s  eta 6.0 s"
    p.advance(3)
    assert p.line() == "schedule  4/4  100%  elapsed 2.0 s"
    p.advance(5)
    assert p.done == 4


def test_live_redraws_on_a_terminal() -> None:
    out = io.StringIO()
    clock = Clock()
    with Progress(3, "run", stream=out, live=True, clock=clock) as p:
        for _ in range(3):
            clock.t += 1.0
            p.advance()
    text = out.getvalue()
    assert text.count("\r") == 4  # three updates and the final line
    assert text.endswith("run  3/3  100%  elapsed 3.0 s\x1b[K\n")


def test_not_live_prints_one_summary_line() -> None:
    out = io.StringIO()
    for _ in track(range(5), "sweep", stream=out, live=False):
        pass
    lines = out.getvalue().splitlines()
    assert len(lines) == 1 and lines[0].startswith("sweep  5/5  100%")


def test_quick_jobs_stay_quiet_below_min_duration() -> None:
    out = io.StringIO()
    list(track([1, 2], "quick", stream=out, live=False, min_duration=60.0))
    assert out.getvalue() == ""


def test_disabled_and_default_stream_detection() -> None:
    out = io.StringIO()
    with Progress(2, "x", stream=out, enabled=False) as p:
        p.advance(2)
    assert out.getvalue() == ""
    assert Progress(1, stream=io.StringIO()).live is False  # StringIO is not a terminal


def test_bad_total() -> None:
    with pytest.raises(ValueError, match="total"):
        Progress(-1)
    with pytest.raises(ValueError, match="total"):
        Progress(2.5)  # type: ignore[arg-type]
