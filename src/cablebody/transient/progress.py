"""The progress bar of a transient run (tqdm, on stderr), for both engines."""

from __future__ import annotations

import sys

__all__ = ["Progress"]


class Progress:
    """A tqdm bar over simulated time, fed by :meth:`update` (from a step loop) or by a
    right-hand side wrapped with :meth:`wrap`; cheap when hidden.

    ``setting``: ``False`` (none), ``True`` (always, from the start) or ``"auto"`` (on an
    interactive terminal, once a run has lasted two seconds).
    """

    def __init__(self, setting, end_time: float):
        self.bar = None
        if setting is False:
            return
        from tqdm.auto import tqdm

        self.bar = tqdm(
            total=end_time,
            unit="s",
            desc="transient",
            delay=2.0 if setting == "auto" else 0.0,
            disable=None if setting == "auto" else False,
            file=sys.stderr,
            bar_format="{desc}: {percentage:3.0f}%|{bar}| t = {n:.0f}/{total:.0f} s "
            "[{elapsed}<{remaining}]",
        )
        self.shown = 0.0
        self.step = end_time / 200

    @property
    def shown_anywhere(self) -> bool:
        return self.bar is not None and not self.bar.disable

    def update(self, t: float) -> None:
        """The simulated time has reached ``t`` (s)."""
        if self.shown_anywhere and t > self.shown + self.step:
            self.bar.update(t - self.shown)
            self.shown = t

    def wrap(self, fun):
        """``fun(t, y)`` that also updates the bar (for scipy's integrators)."""
        if not self.shown_anywhere:
            return fun

        def fun_with_progress(t, y):
            self.update(t)
            return fun(t, y)

        return fun_with_progress

    def finish(self):
        """Show the bar full (the right-hand side is not called at exactly the end time)."""
        if self.shown_anywhere:
            self.bar.update(self.bar.total - self.bar.n)

    def close(self):
        if self.bar is not None:
            self.bar.close()
