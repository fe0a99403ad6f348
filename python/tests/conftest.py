"""Shared fixtures: the CLI (for the answers the Python module must equal) and
the databases the suites read. Paths come from ctest's environment
(python/tests/python_tests.cmake)."""
import json
import os
import pathlib
import subprocess

import pytest

FSG = os.environ["FSG_BINARY"]
SOURCE = pathlib.Path(os.environ["FSG_SOURCE_DIR"])
SHARED = pathlib.Path(os.environ.get("FSG_SHARED_DIR", SOURCE.parent / "shared"))
SEQUENCE = SOURCE / "examples" / "kitchen-sequence"
# Every child process a test starts is bounded: a hang fails the test, never the whole run.
CHILD_TIMEOUT_SECONDS = 300
KITCHEN_GRAPH = SOURCE / "examples" / "kitchen-graph.json"
SCENEFUN3D = SHARED / "data" / "scenefun3d-graphs"


def cli(*args, check=True):
    """Runs the fsg CLI; returns the CompletedProcess (text)."""
    p = subprocess.run([FSG, *map(str, args)], capture_output=True, text=True, stdin=subprocess.DEVNULL,
                       timeout=CHILD_TIMEOUT_SECONDS)
    if check and p.returncode != 0:
        raise AssertionError(f"fsg {' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr}")
    return p


def cli_error(command, *args):
    """The message the CLI prints for a failing command, without its 'fsg COMMAND: ' prefix."""
    p = cli(command, *args, check=False)
    assert p.returncode != 0, f"fsg {command} unexpectedly succeeded"
    prefix = f"fsg {command}: "
    assert p.stderr.startswith(prefix), p.stderr
    return p.stderr[len(prefix):].rstrip("\n")


def cli_json(db, query, scene=None, limit=None, tentative=False):
    args = ["query", db, query, "--json"] + (["--tentative"] if tentative else [])
    if scene is not None:
        args += ["--scene", scene]
    if limit is not None:
        args += ["--limit", limit]
    return json.loads(cli(*args).stdout)


def scenefun3d_files():
    return sorted(p for p in SCENEFUN3D.glob("*.json") if p.stem.isdigit())


@pytest.fixture(scope="session")
def kitchen_graph_db(tmp_path_factory):
    """The bundled hand-made kitchen graph (examples/kitchen-graph.json)."""
    db = tmp_path_factory.mktemp("kitchen") / "kitchen.fsg"
    cli("import", db, KITCHEN_GRAPH)
    return db


@pytest.fixture(scope="session")
def cli_ingested_db(tmp_path_factory):
    """The bundled sequence ingested by `fsg ingest` (what Python ingest must equal)."""
    db = tmp_path_factory.mktemp("cli-ingest") / "seq.fsg"
    cli("ingest", db, SEQUENCE)
    return db


@pytest.fixture(scope="session")
def scenefun3d_db(tmp_path_factory):
    """The 20 real SceneFun3D graphs of ../shared (skipped, visibly, when absent)."""
    files = scenefun3d_files()
    if not files:
        pytest.skip(f"no SceneFun3D graphs in {SCENEFUN3D} (../shared/data is not beside the checkout)")
    db = tmp_path_factory.mktemp("scenefun3d") / "sf.fsg"
    cli("import", db, *files)
    return db
