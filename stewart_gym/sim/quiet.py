"""PyBullet, imported without its banner, and a guard that keeps its C-level chatter off stdout.

PyBullet prints its build time to stderr on import and its argv to stdout on connect; both would
mix into the CLI's tables and one-line errors.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator
from typing import TextIO


def _flush_c_stdout() -> None:
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):
        pass


@contextlib.contextmanager
def quiet_stdout(stream: TextIO | None = None) -> Iterator[None]:
    """Silence a C-level stream (stdout by default) for the duration of the block."""
    stream = sys.stdout if stream is None else stream
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):  # no real stdout (captured, redirected)
        yield
        return
    stream.flush()
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), fd)
        yield
    finally:
        _flush_c_stdout()
        os.dup2(saved, fd)
        os.close(saved)


with quiet_stdout(sys.stderr):
    import pybullet  # noqa: E402
    from pybullet_utils import bullet_client  # noqa: E402

__all__ = ["bullet_client", "pybullet", "quiet_stdout"]
