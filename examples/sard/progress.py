"""One progress display for a whole run: the step budget as its total, kept across chunks and resumes.

:func:`sard.train.train` makes its own :class:`Progress` unless it is given one; a caller that trains one run in
several calls (the demo's chunks, :mod:`sard.demo`) makes one bar for the run's budget and passes it to every call,
so the bar goes on from where the last call stopped instead of starting again.

Examples
--------
>>> bar = Progress(total=100, initial=40, enabled=False)
>>> bar.update(10, {"iteration": 1, "total_steps": 50, "steps_per_second": 9.0, "mean_return": 0.5, "point": "H_4"})
>>> bar.done
50
"""

from __future__ import annotations

from typing import Any

from symdesign.validation import check_flag, check_int

__all__ = ["Progress"]


class Progress:
    """A tqdm bar if tqdm is installed, else a plain line per iteration; nothing when disabled.

    Parameters
    ----------
    total : int
        The run's step budget.
    initial : int
        The steps already done (a resumed run's).
    enabled : bool
        Whether to show anything.

    Examples
    --------
    >>> Progress(total=10, initial=0, enabled=False).total
    10
    """

    def __init__(self, total: int, initial: int, enabled: bool) -> None:
        self.total = check_int(total, "total", low=1)
        self.done = check_int(initial, "initial", low=0)
        self.enabled = check_flag(enabled, "enabled")
        self.bar = None
        if self.enabled:
            try:
                from tqdm import tqdm
            except ImportError:
                return
            self.bar = tqdm(total=total, initial=initial, unit="step", dynamic_ncols=True)

    def update(self, steps: int, record: dict[str, Any]) -> None:
        """Advance by ``steps`` (an iteration's) and show its metrics ``record``."""
        self.done += steps
        text = (f"it {record['iteration']} | {record['steps_per_second']:.0f} steps/s | "
                f"return {record['mean_return']:.2f} | symmetry {record['point']}")
        if self.bar is not None:
            self.bar.update(steps)
            self.bar.set_postfix_str(text)
        elif self.enabled:
            print(f"{record['total_steps']} / {self.total} steps | {text}", flush=True)

    def close(self) -> None:
        """Close the bar (at the end of the run, not of a chunk)."""
        if self.bar is not None:
            self.bar.close()
