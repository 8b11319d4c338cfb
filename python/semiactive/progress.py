"""A small progress display for long runs (schedules, sweeps, simulations).

On a terminal it redraws one line, ``label  7/12  58%  elapsed 3.1 s  eta 2.2 s``; elsewhere
(pipes, CI logs) it stays silent until it finishes and then prints one summary line, so logs are
not flooded. Output goes to ``sys.stderr`` unless told otherwise.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import Callable, Iterable, Iterator, Optional, TextIO, Type, TypeVar

T = TypeVar("T")


class Progress:
    """Counts finished steps of a job of ``total`` steps and shows how far it is.

    Use as a context manager, calling :meth:`advance` after each step::

        with Progress(len(cells), "schedule") as p:
            for cell in cells:
                solve(cell)
                p.advance()

    Args:
        total: number of steps (>= 0).
        label: what is being done, shown first on the line.
        stream: where to write (default ``sys.stderr``).
        live: redraw a line as steps finish (default: when ``stream`` is a terminal).
        enabled: False suppresses all output (``--quiet``).
        clock: the time source in seconds (for tests; default ``time.monotonic``).
        min_duration: when not live, the summary line is printed only if the job took at least
            this long [s] (default 0: always), so quick jobs stay quiet in logs.
    """

    def __init__(
        self,
        total: int,
        label: str = "",
        stream: Optional[TextIO] = None,
        live: Optional[bool] = None,
        enabled: bool = True,
        clock: Callable[[], float] = time.monotonic,
        min_duration: float = 0.0,
    ) -> None:
        if isinstance(total, bool) or not isinstance(total, int) or total < 0:
            raise ValueError(f"total must be an integer >= 0, got {total!r}")
        self.total = total
        self.label = label
        self.stream: TextIO = stream if stream is not None else sys.stderr
        self.live = _is_tty(self.stream) if live is None else live
        self.enabled = enabled
        self.done = 0
        self._clock = clock
        self._start = clock()
        self._last_draw = -1.0
        self._finished = False
        self.min_duration = min_duration

    def advance(self, steps: int = 1) -> None:
        """Records ``steps`` more finished steps and redraws the line (at most 10 times a second)."""
        self.done = min(self.total, self.done + steps)
        if self.enabled and self.live:
            now = self._clock()
            if now - self._last_draw >= 0.1 or self.done == self.total:
                self._last_draw = now
                self.stream.write("\r" + self.line(now) + "\x1b[K")
                self.stream.flush()

    def line(self, now: Optional[float] = None) -> str:
        """The status line: label, count, percentage, elapsed time and estimated time left."""
        now = self._clock() if now is None else now
        elapsed = max(0.0, now - self._start)
        pct = 100.0 * self.done / self.total if self.total else 100.0
        parts = [self.label, f"{self.done}/{self.total}", f"{pct:3.0f}%", f"elapsed {elapsed:.1f} s"]
        if 0 < self.done < self.total:
            eta = elapsed * (self.total - self.done) / self.done
            parts.append(f"eta {eta:.1f} s")
        return "  ".join(p for p in parts if p)

    def finish(self) -> None:
        """Ends the display: a newline after the live line, or the one summary line."""
        if self._finished:
            return
        self._finished = True
        if not self.enabled:
            return
        if self.live:
            self.stream.write("\r" + self.line() + "\x1b[K\n")
        elif self._clock() - self._start >= self.min_duration:
            self.stream.write(self.line() + "\n")
        self.stream.flush()

    def __enter__(self) -> "Progress":
        return self

    def __exit__(
        self,
        exc_type: Optional[Type[BaseException]],
        exc: Optional[BaseException],
        tb: Optional[TracebackType],
    ) -> None:
        self.finish()


def track(
    items: Iterable[T],
    label: str = "",
    total: Optional[int] = None,
    **kwargs: object,
) -> Iterator[T]:
    """Yields ``items`` while showing progress (``total`` defaults to ``len(items)``); the
    keyword arguments are those of :class:`Progress`."""
    if total is None:
        total = len(items)  # type: ignore[arg-type]
    with Progress(total, label, **kwargs) as p:  # type: ignore[arg-type]
        for item in items:
            yield item
            p.advance()


def _is_tty(stream: TextIO) -> bool:
    isatty = getattr(stream, "isatty", None)
    try:
        return bool(isatty()) if isatty is not None else False
    except (ValueError, OSError):
        return False
