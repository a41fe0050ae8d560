"""Fixtures for the cross-tool tests: the packaged FMUs and the schuler binary.

`tests/run` exports the FMUs to target/fmu and builds target/release/schuler before pytest runs;
SCHULER_FMU_DIR and SCHULER_BIN point elsewhere when needed.
"""

import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _path(env, default):
    p = pathlib.Path(os.environ.get(env, default))
    return p if p.is_absolute() else ROOT / p


@pytest.fixture(scope="session")
def fmu_dir():
    d = _path("SCHULER_FMU_DIR", "target/fmu")
    assert (d / "decay.fmu").is_file(), f"run `schuler export --test-fmus --out {d}` first"
    return d


@pytest.fixture(scope="session")
def schuler_bin():
    exe = _path("SCHULER_BIN", "target/release/schuler")
    assert exe.is_file(), f"build {exe} first (cargo build --release --workspace)"
    return exe


@pytest.fixture(scope="session")
def schuler(schuler_bin):
    exe = schuler_bin

    def run(*args, cwd=None):
        return subprocess.run(
            [str(exe), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=600
        )

    return run


@pytest.fixture(scope="session")
def fmpy_validates():
    """Asserts that fmpy finds no problem with an FMU, through its API and its command line."""
    from fmpy.validation import validate_fmu

    def check(path):
        assert validate_fmu(str(path)) == []
        p = subprocess.run(
            [sys.executable, "-m", "fmpy", "validate", str(path)],
            capture_output=True, text=True, timeout=120,
        )
        assert p.returncode == 0, p.stdout + p.stderr
        assert "No problems found" in p.stdout

    return check


# What may differ between two folders of the same batch (docs/batches.md, Determinism): the wall time and
# the rate, in summary.json and in the report's table; and the files that are not results.
_TIMING_KEYS = ('"wall_time_s":', '"runs_per_second":')
_TIMING_ROWS = ("<tr><th>wall time</th>", "<tr><th>runs per second</th>")
_NOT_RESULTS = (".schuler.lock", "journal.bin")


@pytest.fixture(scope="session")
def assert_same_batch():
    """Asserts that two output folders of `schuler batch` / `schuler merge` hold the same
    results: the same files, each byte for byte but for the lines of the wall time and the rate
    in summary.json and report.html."""

    def results(d):
        return sorted(str(p.relative_to(d)) for p in d.rglob("*")
                      if p.is_file() and p.name not in _NOT_RESULTS)

    def timing(name, line):
        line = line.strip()
        return (name == "summary.json" and line.startswith(_TIMING_KEYS)) or (
            name == "report.html" and line.startswith(_TIMING_ROWS))

    def check(a, b):
        a, b = pathlib.Path(a), pathlib.Path(b)
        names = results(a)
        assert names == results(b)
        assert {"stats.csv", "runs.csv", "summary.json", "report.html"} <= set(names), names
        assert any(n.endswith(".svg") for n in names), names
        for name in names:
            x, y = (a / name).read_bytes(), (b / name).read_bytes()
            if name in ("summary.json", "report.html"):
                lx, ly = x.decode().split("\n"), y.decode().split("\n")
                assert sum(timing(name, l) for l in lx) == 2, name
                x = [l for l in lx if not timing(name, l)]
                y = [l for l in ly if not timing(name, l)]
            assert x == y, f"{name} differs between {a} and {b}"

    return check
