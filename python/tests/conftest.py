"""Shared helpers of the Python tests: the CLI beside the module (GAITSWEEP_CLI, set by ctest)."""

import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GAITSWEEP_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("GAITSWEEP_CLI does not name the gaitsweep executable (run these through ctest)")

    def call(*args, check=True):
        p = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"gaitsweep {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
        return p

    return call


def read_json(path):
    with open(path) as f:
        return json.load(f)
