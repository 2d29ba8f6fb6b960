"""Whether PyBullet's GUI can open here, asked before connecting.

On Linux, ``pybullet.connect(pybullet.GUI)`` without a reachable X server prints "cannot connect
to X server" and ends the whole process, so nothing can be caught. The GUI is X11-only there
(a Wayland session serves it through XWayland, which sets ``DISPLAY``), so a display is reachable
exactly when libX11's ``XOpenDisplay`` succeeds.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys

from stewart_gym.validation import DisplayError

HEADLESS_HINT = "render with render_mode='rgb_array' (or the CLI's --video FILE) to get images without one"


def display_problem() -> str | None:
    """Why the GUI cannot open here, or None when it can (or when this platform needs no X)."""
    if not sys.platform.startswith("linux"):
        return None  # macOS and Windows open their own windows
    display = os.environ.get("DISPLAY")
    if not display:
        return "DISPLAY is not set" + (
            " (a Wayland session without XWayland)" if os.environ.get("WAYLAND_DISPLAY") else ""
        )
    name = ctypes.util.find_library("X11")
    if name is None:
        return None  # cannot probe; PyBullet's own check decides
    try:
        xlib = ctypes.CDLL(name)
    except OSError:
        return None
    xlib.XOpenDisplay.restype = ctypes.c_void_p
    xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
    handle = xlib.XOpenDisplay(display.encode())
    if not handle:
        return f"no X server answers at DISPLAY={display!r}"
    xlib.XCloseDisplay(handle)
    return None


def require_display() -> None:
    """:class:`~stewart_gym.validation.DisplayError` unless the PyBullet GUI can open here."""
    problem = display_problem()
    if problem is not None:
        raise DisplayError(f"render_mode='human' needs a display, and {problem}; {HEADLESS_HINT}")
