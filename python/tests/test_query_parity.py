"""db.query rows equal `fsg query --json` rows, key by key.

The comparison walks the CLI's JSON: every key it has must exist on the
Python object (attribute of the same name) with an equal value, so a field
added to the JSON without Python support fails here."""
import numpy as np
import pytest

import fsg
from conftest import cli_json


def assert_same(expected, actual, where):
    if isinstance(expected, dict):
        assert actual is not None, f"{where}: Python gives None, `fsg query --json` gives {expected!r}"
        for key, value in expected.items():
            assert hasattr(actual, key), f"{where}: the Python {type(actual).__name__} has no '{key}', which `fsg query --json` has"
            assert_same(value, getattr(actual, key), f"{where}.{key}")
    elif isinstance(expected, list):
        if isinstance(actual, np.ndarray):
            assert actual.dtype == np.float64, f"{where}: dtype {actual.dtype}"
            actual = actual.tolist()
        actual = list(actual)
        assert len(actual) == len(expected), f"{where}: {len(actual)} items in Python, {len(expected)} in the CLI"
        for i, (e, a) in enumerate(zip(expected, actual)):
            assert_same(e, a, f"{where}[{i}]")
    elif expected is None:
        assert actual is None, f"{where}: {actual!r}, expected None"
    elif isinstance(expected, bool):
        assert actual is expected, f"{where}: {actual!r}, expected {expected!r}"
    elif isinstance(expected, (int, float)):
        assert isinstance(actual, (int, float)) and not isinstance(actual, bool), f"{where}: {actual!r} is not a number"
        assert actual == expected, f"{where}: {actual!r} != {expected!r}"  # exact: JSON doubles round-trip
    else:
        assert actual == expected, f"{where}: {actual!r} != {expected!r}"


def assert_parity(db_path, query, scene=None, limit=None, tentative=False):
    expected = cli_json(db_path, query, scene=scene, limit=limit, tentative=tentative)
    with fsg.open(str(db_path)) as db:
        result = db.query(query, scene=scene, limit=limit, tentative=tentative)
    assert_same(expected, result, f"{query!r}")
    if "text" not in expected:
        assert result.text is None
    return expected


KITCHEN_QUERIES = [
    'handle <- drawer[2 from top][leftmost] <- ="cabinet" near kettle',
    'switch <- "ceiling light"',
    'knob[3 from left] <- "control panel" <- oven',
    "count handle <<- =\"cabinet\"",
    'explain handle[top right] <<- ="cabinet"',
    "path #cab-1-h12",
    "show #cab-1-h12",
    "*",
    "handle <<- *",
    "cabinet -> drawer[top] -> handle",
    "knob[top]",
    "unicorn",
    "handel <- drawr",                     # suggestions
    "knob <- * order by left",             # order by (view dependent rows)
    "knob <- \"control panel\" in all scenes",  # rows name their scene; Result.scene is None
]


@pytest.mark.parametrize("query", KITCHEN_QUERIES)
def test_bundled_kitchen_graph(kitchen_graph_db, query):
    expected = assert_parity(kitchen_graph_db, query)
    if query == "*":
        assert len(expected["rows"]) > 30


def test_limit_keeps_the_count(kitchen_graph_db):
    expected = assert_parity(kitchen_graph_db, "handle <<- *", limit=3)
    assert len(expected["rows"]) == 3 and expected["count"] > 3


def test_ingested_rows_carry_existence_and_tentative_as_asked(cli_ingested_db):
    # An ingest stores existence beliefs; tentative nodes answer only when asked.
    default = assert_parity(cli_ingested_db, "*")
    everything = assert_parity(cli_ingested_db, "*", tentative=True)
    assert all(isinstance(r["existence"], float) and not r["tentative"] for r in default["rows"])
    tentative = [r for r in everything["rows"] if r["tentative"]]
    assert tentative and len(everything["rows"]) == len(default["rows"]) + len(tentative)


def test_the_rule_exercises_every_row_key(kitchen_graph_db):
    # The rows compared above carry edges on their paths, a view-dependent
    # flag and external ids, so no JSON key goes untested.
    expected = cli_json(kitchen_graph_db, "knob[top]")
    assert any(r["view_dependent"] for r in expected["rows"])
    expected = cli_json(kitchen_graph_db, 'switch <- "ceiling light"')
    steps = expected["rows"][0]["path"]
    assert "edge" in steps[0] and steps[0]["edge"]["kind"] == "remote" and "edge" not in steps[-1]


INGESTED_QUERIES = ["*", "handle <- drawer <- cabinet", "knob <<- *", "count *", "handle[top] <- *"]


@pytest.mark.parametrize("query", INGESTED_QUERIES)
def test_bundled_sequence_ingested(cli_ingested_db, query):
    assert_parity(cli_ingested_db, query)


SCENEFUN3D_QUERIES = ["*", "knob[top left] <- *", "* <-[remote] *"]


@pytest.mark.parametrize("query", SCENEFUN3D_QUERIES)
def test_scenefun3d_graphs(scenefun3d_db, query):
    with fsg.open(str(scenefun3d_db)) as db:
        scenes = [s.name for s in db.scenes()]
    assert len(scenes) == 20
    rows = 0
    for scene in scenes:
        rows += len(assert_parity(scenefun3d_db, query, scene=scene)["rows"])
    if query == "*":
        assert rows == 317  # every node of the 20 graphs
    else:
        assert rows > 0
