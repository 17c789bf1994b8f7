"""Shared helpers of the Python tests: the repository's test data and the `fcgrasp` binary
(whose JSON documents and messages the package must reproduce).

The binary is $FCGRASP_BIN, else the newest of target/{release,debug}/fcgrasp under
$CARGO_TARGET_DIR or the repository's target/ (``scripts/test`` builds it with
``cargo test --workspace``)."""

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
DATA = REPO / "crates" / "fcgrasp-cli" / "tests" / "data"
GEOMVIEW = Path("/usr/share/geomview/geom")


def _binary() -> Path:
    if os.environ.get("FCGRASP_BIN"):
        return Path(os.environ["FCGRASP_BIN"])
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    found = [p for p in (target / "release" / "fcgrasp", target / "debug" / "fcgrasp") if p.exists()]
    if not found:
        raise RuntimeError(
            f"no fcgrasp binary under {target}: run `cargo build -p fcgrasp-cli` or set FCGRASP_BIN"
        )
    return max(found, key=lambda p: p.stat().st_mtime)


BIN = _binary()


def run_cli(*args: str, stdin: bytes = b"") -> subprocess.CompletedProcess:
    return subprocess.run([str(BIN), *map(str, args)], input=stdin, capture_output=True)


def cli_json(path, *args) -> dict:
    """`fcgrasp plan PATH --format json ARGS…`, parsed."""
    out = run_cli("plan", path, "--format", "json", *args)
    assert out.returncode == 0, out.stderr.decode()
    return json.loads(out.stdout)


def cli_error(*args) -> str:
    """The error message of `fcgrasp ARGS…`: after `fcgrasp: error: `, or for a value that
    clap's parser rejects (`error: invalid value 'V' for '--flag <X>': MESSAGE`), MESSAGE."""
    out = run_cli(*args)
    assert out.returncode in (1, 2), (out.returncode, out.stdout)
    lines = out.stderr.decode().strip().splitlines()
    if lines[0].startswith("error: invalid value "):
        return lines[0].split("': ", 1)[1]
    line = lines[-1]
    assert line.startswith("fcgrasp: error: "), line
    return line[len("fcgrasp: error: "):]


def untimed(doc: dict) -> dict:
    """A plan document without its timing."""
    doc = json.loads(json.dumps(doc))
    del doc["stats"]["elapsed_ms"]
    return doc


def data_files():
    return sorted(DATA.iterdir())


def geomview_files():
    """The OFF files of Debian's geomview (CI installs it); missing is a failure, not a skip."""
    assert GEOMVIEW.is_dir(), "/usr/share/geomview is missing: apt-get install geomview (.ci/run installs it)"
    return sorted(GEOMVIEW.glob("*.off"))


@pytest.fixture
def tmp(tmp_path: Path) -> Path:
    return tmp_path
