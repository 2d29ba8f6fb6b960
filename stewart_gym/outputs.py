"""The CLI's output files: checked before any work starts, written after the table is printed.

A run of many minutes must not end in a traceback because ``--json DIR/x.json`` names a folder
that does not exist: :func:`check_outputs` refuses such paths (and formats no plotting or video
library can write) up front. :func:`write_outputs` writes each file once the results are on
stdout; a write that still fails (a full disk) is reported in one line, after the other files
have been written.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path

from stewart_gym.validation import ConfigurationError

#: video suffixes besides GIF, written through imageio-ffmpeg
FFMPEG_SUFFIXES = (".mp4", ".mov", ".avi", ".mkv", ".webm")


def check_output(option: str, path: str) -> None:
    """:class:`ConfigurationError` naming ``option`` unless a file can be written at ``path``: its
    folder exists and is writable, and ``path`` is not a folder or a read-only file."""
    if not path:
        raise ConfigurationError(f"{option} needs a file name")
    target = Path(path)
    folder = target.parent
    if target.is_dir():
        raise ConfigurationError(f"{option} {path!r} is a folder, not a file")
    if not folder.is_dir():
        raise ConfigurationError(f"{option} {path!r}: the folder {str(folder)!r} does not exist")
    if not os.access(folder, os.W_OK) or (target.exists() and not os.access(target, os.W_OK)):
        raise ConfigurationError(f"{option} {path!r} is not writable")


def check_plot(option: str, path: str) -> None:
    """:func:`check_output`, then matplotlib must be installed and know the file's format."""
    check_output(option, path)
    try:
        from matplotlib.backend_bases import FigureCanvasBase
    except ImportError as error:
        raise ConfigurationError(f"{option} needs matplotlib: pip install 'stewart-gym[plot]'") from error
    formats = FigureCanvasBase.get_supported_filetypes()
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in formats:
        raise ConfigurationError(
            f"{option} {path!r}: name a format matplotlib writes ({', '.join(sorted(formats))})"
        )


def check_video(option: str, path: str) -> None:
    """:func:`check_output`, then imageio must be installed (and imageio-ffmpeg, unless GIF)."""
    check_output(option, path)
    try:
        import imageio  # noqa: F401
    except ImportError as error:
        raise ConfigurationError(f"{option} needs imageio: pip install 'stewart-gym[plot]'") from error
    suffix = Path(path).suffix.lower()
    if suffix == ".gif":
        return
    if suffix not in FFMPEG_SUFFIXES:
        raise ConfigurationError(f"{option} {path!r}: name a .gif or {'/'.join(FFMPEG_SUFFIXES)} file")
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError as error:
        raise ConfigurationError(
            f"{option} {path!r}: {suffix} needs imageio-ffmpeg; or name a .gif"
        ) from error


def check_out_folder(option: str, path: str) -> None:
    """:class:`ConfigurationError` naming ``option`` unless ``path`` can become a folder: it is
    not a file, and its nearest existing ancestor is a writable folder (the writer creates it)."""
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise ConfigurationError(f"{option} {path!r} is a file, not a folder")
    existing = next(p for p in (folder, *folder.parents) if p.exists())
    if not existing.is_dir() or not os.access(existing, os.W_OK):
        raise ConfigurationError(f"{option} {path!r}: {str(existing)!r} is not a writable folder")


def check_outputs(outputs: Sequence[tuple[str, str | None, Callable[[str, str], None]]]) -> None:
    """Each ``(option, path or None, check)``: the given paths checked, and no two the same."""
    seen: dict[str, str] = {}
    for option, path, check in outputs:
        if path is None:
            continue
        check(option, path)
        key = os.path.realpath(path)
        if key in seen:
            raise ConfigurationError(f"{seen[key]} and {option} name the same file {path!r}")
        seen[key] = option


def write_outputs(
    writes: Sequence[tuple[str, str | None, Callable[[str], None]]], report: Callable[[str], None]
) -> None:
    """Each ``(option, path or None, write)``: ``write(path)``, then ``report`` a line. A write that
    fails with an ``OSError`` does not stop the others; the failures are then raised as one
    :class:`ConfigurationError`."""
    failures: list[str] = []
    for option, path, write in writes:
        if path is None:
            continue
        try:
            write(path)
        except OSError as error:
            failures.append(f"{option} {path!r} could not be written ({error.strerror or error})")
            continue
        report(f"{option.lstrip('-')} written to {path}")
    if failures:
        raise ConfigurationError("; ".join(failures) + " (the results are printed above)")
