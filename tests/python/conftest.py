"""Shared fixtures of the Python tests: run from the installed kicklab package (scripts/test.sh
installs it first), with the repository's CLI binary and test data for comparisons."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli() -> Path:
    """The kicklab CLI of the C++ build (KICKLAB_BINARY or build/tools/kicklab)."""
    path = Path(os.environ.get("KICKLAB_BINARY", ROOT / "build" / "tools" / "kicklab"))
    if not path.is_file():
        pytest.skip(f"no kicklab binary at {path} (build the CLI first)")
    return path


@pytest.fixture(scope="session")
def golden() -> Path:
    return ROOT / "tests" / "data" / "golden"
