"""Shared fixtures: the repository, its tables and the `aero-host` binary
that every comparison runs (the route a command-line user takes)."""

import json
import os
import subprocess
from pathlib import Path

import pytest

import stab_toolkit as st

REPO = Path(__file__).resolve().parents[2]
HORUS_TABLE = REPO / "tables" / "horus-2b-thesis.stab"
SYNTHETIC_TABLE = REPO / "tables" / "synthetic-linear.stab"
# The linear fixture with clean node [1, 1, 1] (Mach 1.2, alpha 5 deg, beta 0)
# marked invalid (tests/tests/firmware_qemu.rs writes and checks it).
INVALID_NODE_TABLE = REPO / "tables" / "synthetic-linear-invalid-node.stab"


def _aero_host() -> Path:
    configured = os.environ.get("AERO_HOST")
    if configured:
        path = Path(configured)
    else:
        target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
        path = target / "release" / "aero-host"
    if not path.is_file():
        raise RuntimeError(
            f"aero-host binary not found at {path}: build it with "
            "`cargo build --release -p aero-host` or set AERO_HOST"
        )
    return path


class Cli:
    """Runs `aero-host` and returns (exit status, stdout, stderr)."""

    def __init__(self, binary: Path):
        self.binary = binary

    def run(self, *args: str) -> "subprocess.CompletedProcess[str]":
        return subprocess.run(
            [str(self.binary), *args], capture_output=True, text=True, cwd=REPO, timeout=300
        )

    def json(self, *args: str):
        done = self.run(*args)
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)

    def error(self, *args: str, status: int = 2) -> str:
        """The message after `error: ` of a command that must fail."""
        done = self.run(*args)
        assert done.returncode == status, (done.returncode, done.stdout, done.stderr)
        assert done.stderr.startswith("error: "), done.stderr
        return done.stderr[len("error: "):].removesuffix("\n")


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_aero_host())


@pytest.fixture(scope="session")
def horus() -> st.Table:
    return st.Table.load(HORUS_TABLE)


def point_toml(
    *,
    mach: float,
    altitude: float,
    alpha_deg: float,
    gamma_deg: float = 0.0,
    sigma_deg: float = 0.0,
    beta_deg: float = 0.0,
    controls: str = "",
    center_of_mass: str = "",
) -> str:
    """A point file for the HORUS-2B vehicle (horus-2b.md mass data)."""
    return f"""[vehicle]
mass = 26029.2
s_ref = 110.0
b_ref = 13.0
c_ref = 23.0
ixx = 119180.0
iyy = 769210.0
izz = 805450.0
{center_of_mass}
[condition]
mach = {mach!r}
altitude = {altitude!r}
alpha_deg = {alpha_deg!r}
gamma_deg = {gamma_deg!r}
sigma_deg = {sigma_deg!r}
beta_deg = {beta_deg!r}

[controls]
{controls}
"""
