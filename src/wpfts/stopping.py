"""Stopping a long job on request at its next step boundary (SIGTERM, SIGINT), without losing its work.

A wear loop runs for up to an hour. Killed at once by SIGTERM (``scancel``, a stopped workflow) or Ctrl-C, it
would lose the step it is in and leave no word of where it was. Inside :func:`stop_requests` the first such
signal is only noted; the loop asks ``requested()`` at each step boundary, after its checkpoint is written,
and ends there with :class:`StopRequested`, its declared outputs not written (so that no workflow takes the
loop as finished). A second signal acts as it would without the context (SIGTERM ends the process, SIGINT
raises ``KeyboardInterrupt``): a user who insists stops at once, losing the step in progress only.
"""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager

#: the signals a stop request comes by: a workflow's or the cluster's stop (SIGTERM), Ctrl-C (SIGINT)
STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT)


class StopRequested(Exception):
    """A loop stopped on request at a step boundary; ``signum`` is the signal that asked for it."""

    def __init__(self, message: str, signum: int):
        super().__init__(message)
        self.signum = signum

    @property
    def exit_code(self) -> int:
        """The shell's code of a process ended by the signal (128 + its number)."""
        return 128 + int(self.signum)


@contextmanager
def stop_requests(signals=STOP_SIGNALS):
    """Within the context, the first of ``signals`` is noted, not acted on. Yields ``requested()``: the
    signal noted (its number), or None. Outside the main thread (where handlers cannot be set) nothing is
    installed and ``requested()`` is always None. The previous handlers are restored on leaving."""
    noted = []
    if threading.current_thread() is not threading.main_thread():
        yield lambda: None
        return
    previous = {s: signal.getsignal(s) for s in signals}

    def restore():
        for s, h in previous.items():
            signal.signal(s, h if h is not None else signal.SIG_DFL)

    def note(signum, frame):
        if noted:  # the second request: as without the context
            restore()
            signal.raise_signal(signum)
            return
        noted.append(signum)

    for s in signals:
        signal.signal(s, note)
    try:
        yield lambda: noted[0] if noted else None
    finally:
        restore()


def signal_name(signum: int) -> str:
    """``SIGTERM`` for 15, and so on."""
    try:
        return signal.Signals(signum).name
    except ValueError:
        return f"signal {signum}"
