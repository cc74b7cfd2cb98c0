"""Progress of a sweep: a rich bar with ETA on a terminal; otherwise (CI logs, files) one line on stderr at
every ~10 % of the points once the sweep has run for QUIET_SECONDS, so a long sweep is never silent and a
short one adds nothing to stderr (whose last line is the error, if any)."""

from __future__ import annotations

import sys
import time


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}" if seconds >= 3600 else \
        f"{seconds // 60}:{seconds % 60:02d}"


class SweepProgress:
    """``with SweepProgress(...) as advance: advance(points, chunks)``; silent when not ``enabled``."""

    STEPS = 10  # lines in a non-terminal log: one per tenth of the points
    QUIET_SECONDS = 20.0  # no lines before: a short sweep's log stays as it was

    def __init__(self, enabled: bool, points: int, chunks: int, label: str, stream=None, terminal: bool | None = None,
                 quiet_seconds: float = QUIET_SECONDS):
        self.enabled, self.points, self.chunks, self.label = enabled, points, chunks, label
        self.stream = stream or sys.stderr
        self.terminal = self.stream.isatty() if terminal is None else terminal
        self.done_points = self.done_chunks = 0
        self.next_line = 1  # the next tenth to report
        self.started = time.perf_counter()
        self.quiet_seconds = quiet_seconds

    def __enter__(self):
        if not self.enabled:
            return lambda points, chunks=0: None
        if self.terminal:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

            self.bar = Progress("[bold]{task.description}", BarColumn(), MofNCompleteColumn(),
                                TextColumn("points, {task.fields[chunks]} chunks"), TimeRemainingColumn(),
                                transient=True, console=Console(file=self.stream))
            self.bar.start()
            self.task = self.bar.add_task(self.label, total=self.points, chunks=f"0/{self.chunks}")
        return self.advance

    def advance(self, points: int, chunks: int = 0) -> None:
        self.done_points += points
        self.done_chunks += chunks
        if self.terminal:
            self.bar.update(self.task, advance=points, chunks=f"{self.done_chunks}/{self.chunks}")
            return
        if not self.points:
            return
        tenth = self.done_points * self.STEPS // self.points
        if tenth >= self.next_line and self.done_points and time.perf_counter() - self.started >= self.quiet_seconds:
            self.next_line = tenth + 1
            self._line()

    def _line(self) -> None:
        elapsed = time.perf_counter() - self.started
        share = self.done_points / self.points
        eta = "" if share >= 1 or share == 0 else f", ETA {_clock(elapsed * (1 - share) / share)}"
        print(f"{self.label}: {self.done_points}/{self.points} points ({share:.0%}), {self.done_chunks}/"
              f"{self.chunks} chunks, {_clock(elapsed)} elapsed{eta}", file=self.stream, flush=True)

    def __exit__(self, *exc):
        if self.enabled and self.terminal:
            self.bar.stop()
        return False
