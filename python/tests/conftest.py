"""Shared helpers of the Python package's tests: the repository, the CLI built by the
Rust tests (target/release/sphfsi), and comparisons of run folders."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"


@pytest.fixture(scope="session")
def cli() -> Path:
    """The sphfsi program of this checkout (built when missing)."""
    exe = Path(os.environ.get("SPHFSI_BIN", ROOT / "target" / "release" / "sphfsi"))
    if not exe.is_file():
        subprocess.run(["cargo", "build", "--release", "--bin", "sphfsi"], cwd=ROOT, check=True)
    return exe


def files(dir: Path) -> dict:
    """Every file under ``dir`` (relative name -> bytes)."""
    return {str(p.relative_to(dir)): p.read_bytes() for p in sorted(dir.rglob("*")) if p.is_file()}


def assert_same_outputs(a: Path, b: Path, skip=lambda name: False) -> None:
    """The two run folders hold the same files with the same bytes, but for summary.json
    (its wall times) and what ``skip`` names."""
    keep = lambda f: f != "summary.json" and not skip(f)  # noqa: E731
    fa = {k: v for k, v in files(a).items() if keep(k)}
    fb = {k: v for k, v in files(b).items() if keep(k)}
    assert sorted(fa) == sorted(fb), f"files differ: {sorted(set(fa) ^ set(fb))}"
    for name in fa:
        assert fa[name] == fb[name], f"{name} differs between {a} and {b}"
