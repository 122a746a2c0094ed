"""Shared fixtures: the paper's helix, and the `magswim` command line to
compare with (MAGSWIM_BIN, else target/debug/magswim of this checkout)."""

import json
import os
import pathlib
import subprocess

import pytest

import magswim

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _cli_path():
    given = os.environ.get("MAGSWIM_BIN")
    if given:
        return pathlib.Path(given)
    for profile in ("debug", "release"):
        p = ROOT / "target" / profile / "magswim"
        if p.exists():
            return p
    return None


@pytest.fixture(scope="session")
def helix():
    return magswim.Swimmer.load("paper-helix")


@pytest.fixture(scope="session")
def cli():
    """Runs `magswim ARGS --format json` and returns the parsed output. Without
    the binary the comparison is skipped, unless MAGSWIM_REQUIRE_CLI is set
    (as in .ci/run), where it fails."""
    path = _cli_path()
    if path is None or not path.exists():
        if os.environ.get("MAGSWIM_REQUIRE_CLI"):
            pytest.fail(f"the magswim binary is required (MAGSWIM_REQUIRE_CLI) but {path} does not exist")
        pytest.skip("no magswim binary: run `cargo build` or set MAGSWIM_BIN")

    def run(*args):
        out = subprocess.run([str(path), "--quiet", *args, "--format", "json"], capture_output=True, text=True, check=True)
        return json.loads(out.stdout)

    return run
