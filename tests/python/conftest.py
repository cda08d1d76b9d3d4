"""Fixtures of the Python module's tests: the source tree, the ltlc executable (the CLI
artifacts are the reference the module must reproduce) and the paper's spec."""

import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("LTLC_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SPECS = SOURCE_DIR / "specs"
PAPER = SPECS / "loizou2004.ltlc"


def ltlc_binary() -> str:
    path = os.environ.get("LTLC_BINARY")
    if not path:
        pytest.fail("LTLC_BINARY is not set (run the tests through ctest)")
    return path


def run_cli(*args, cwd=None, check_rc=None):
    """Runs `ltlc args...`; returns the CompletedProcess (text)."""
    done = subprocess.run([ltlc_binary(), *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=300)
    if check_rc is not None:
        assert done.returncode == check_rc, done.stderr
    return done


@pytest.fixture(scope="session")
def paper_spec():
    import ltlc
    return ltlc.load_spec(PAPER)


@pytest.fixture(scope="session")
def paper_cli(tmp_path_factory):
    """`ltlc run` of the paper's spec: its directory of artifacts."""
    out = tmp_path_factory.mktemp("paper_cli")
    run_cli("run", PAPER, "-o", out, "-q", check_rc=0)
    return out
