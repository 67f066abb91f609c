"""Shared helpers: the CLI binary ($FTARM_CLI, set by crates/ftarm-py/test.sh) and random arms."""

import json
import os
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs `ftarm ARGS… --json` and returns the parsed JSON."""
    binary = os.environ.get("FTARM_CLI")
    if not binary:
        pytest.skip("FTARM_CLI is not set (crates/ftarm-py/test.sh sets it to the ftarm binary)")
    assert os.path.exists(binary), f"FTARM_CLI={binary} does not exist"

    def run(*args):
        out = subprocess.run([binary, *args, "--json"], check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return run


def random_arm_json(rng, n, convention):
    """A random DH arm as robot JSON (degrees and metres), with a tool point."""
    joints = [
        {
            "alpha_deg": float(rng.uniform(-180, 180)),
            "a": float(rng.uniform(-1, 1)),
            "d": float(rng.uniform(-1, 1)),
            "theta_offset_deg": float(rng.uniform(-90, 90)),
        }
        for _ in range(n)
    ]
    return {
        "name": f"random {convention} n={n}",
        "convention": convention,
        "joints": joints,
        "tool": {"position": [float(x) for x in rng.uniform(-0.5, 0.5, 3)]},
    }


def deg_text(theta_deg):
    """Angles for --theta-deg, each printed so that it parses back to the same double."""
    return ",".join(repr(float(t)) for t in theta_deg)
