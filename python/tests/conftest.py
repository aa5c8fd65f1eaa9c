"""Shared fixtures: the source tree (its maps) and the homotopath CLI, as ctest passes them
(HOMOTOPATH_SOURCE_DIR, HOMOTOPATH_CLI), else found from this file's place."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("HOMOTOPATH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
MAPS = SOURCE_DIR / "maps"
JSON_MAPS = sorted(MAPS.glob("*.json"))
GRID_QUERIES = json.loads((MAPS / "grids" / "queries.json").read_text())


def cli_path():
    given = os.environ.get("HOMOTOPATH_CLI")
    if given:
        return pathlib.Path(given)
    return SOURCE_DIR / "build" / "bin" / "homotopath"


@pytest.fixture(scope="session")
def cli():
    path = cli_path()
    if not path.exists():
        if os.environ.get("HOMOTOPATH_CLI"):
            pytest.fail(f"HOMOTOPATH_CLI={path} does not exist: build the target homotopath_cli")
        pytest.skip(f"no homotopath CLI at {path} (build homotopath_cli or set HOMOTOPATH_CLI)")
    return path


def run_cli(cli, *arguments):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    done = subprocess.run([str(cli), *map(str, arguments)], capture_output=True, text=True, timeout=120)
    return done.returncode, done.stdout, done.stderr
