"""Shared paths for the Python tests: the repository, its puzzles, the benchmark scenes and the
`subgoal` binary the CLI comparisons run."""

import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def benchmarks():
    """The benchmark folder (`$SUBGOAL_BENCHMARKS` or ../shared/benchmarks), or None; with
    SUBGOAL_REQUIRE_BENCHMARKS=1 its absence fails the test."""
    d = os.environ.get("SUBGOAL_BENCHMARKS")
    path = pathlib.Path(d) if d else ROOT.parent / "shared" / "benchmarks"
    if (path / "puzzles").is_dir():
        return path
    if os.environ.get("SUBGOAL_REQUIRE_BENCHMARKS") == "1":
        pytest.fail(f"the benchmark scenes are missing: {path}")
    return None


def cli():
    """The `subgoal` binary: `$SUBGOAL_BIN`, else the one in the cargo target folder."""
    if os.environ.get("SUBGOAL_BIN"):
        return os.environ["SUBGOAL_BIN"]
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    for profile in ("debug", "release"):
        b = target / profile / "subgoal"
        if b.exists():
            return str(b)
    found = shutil.which("subgoal")
    if found:
        return found
    pytest.fail("no subgoal binary: build it with cargo, or set SUBGOAL_BIN")
