"""Shared fixtures: the CLI beside the module (GNOMON_CLI, set by CTest) and the source tree."""
import os
import subprocess

import pytest

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GNOMON_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("GNOMON_CLI is not set to the gnomon executable")

    def run(*args, check=True):
        p = subprocess.run([path, *args], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"gnomon {' '.join(args)} exited {p.returncode}: {p.stderr}")
        return p

    return run


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR
