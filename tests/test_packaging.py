"""The package metadata builds with current setuptools without deprecated forms."""

from __future__ import annotations

import pathlib

import pytest

tomllib = pytest.importorskip("tomllib")  # Python >= 3.11

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_license_is_an_spdx_expression_with_its_file() -> None:
    """``license = { text = ... }`` is deprecated (setuptools stops building it on 2027-02-18):
    the license is an SPDX string, its text a file that exists, and the build backend new enough
    to read both (setuptools >= 77)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert project["project"]["license"] == "MIT"
    files = project["project"]["license-files"]
    assert files and all((ROOT / name).is_file() for name in files)
    assert "MIT License" in (ROOT / files[0]).read_text(encoding="utf-8")
    assert "setuptools>=77" in project["build-system"]["requires"]
