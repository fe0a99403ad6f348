"""Database.look: the same planning library as `fsg look` (planning/look.h),
so the same answer as the CLI's --json, key for key."""
import json

import pytest

import fsg
from conftest import cli


def plain(answer):
    """Tuples to lists, as JSON has them."""
    return json.loads(json.dumps(answer))


@pytest.mark.parametrize("query", ["handle <- drawer", "knob <- drawer[top] <- cabinet", "handle"])
def test_look_equals_the_cli(cli_ingested_db, query):
    db = fsg.open(str(cli_ingested_db), readonly=True)
    for extra, kwargs in (([], {}), (["--random", "3"], {"random": 3}), (["--decided", "0.99"], {"decided": 0.99}),
                          (["--camera", "320x240"], {"camera": "320x240"}),
                          (["--camera", "320x240@262.5", "--random", "3"], {"camera": "320x240@262.5", "random": 3})):
        want = json.loads(cli("look", cli_ingested_db, query, "--json", *extra).stdout)
        got = plain(db.look(query, **kwargs))
        assert got == want, (query, extra)


def test_look_names_undecided_targets_and_a_pose(cli_ingested_db):
    db = fsg.open(str(cli_ingested_db), readonly=True)
    a = db.look("handle", decided=1.0)  # nothing stored is at p = 1: every row is undecided
    assert a["decided"] is False
    assert a["undecided_rows"] == a["rows"] > 0
    assert a["targets"] and all(set(t) == {"id", "label", "why"} for t in a["targets"])
    if a["view"] is not None:
        assert a["view"]["frame"] == "scene"
        assert len(a["view"]["position"]) == 3 and len(a["view"]["look_at"]) == 3


def test_look_gives_the_pose_as_tuples(cli_ingested_db):
    """The view's position and look-at point are (x, y, z) tuples, the CLI's lists' numbers."""
    db = fsg.open(str(cli_ingested_db), readonly=True)
    want = json.loads(cli("look", cli_ingested_db, "knob", "--json").stdout)
    got = db.look("knob")
    assert want["view"] is not None and got["view"] is not None
    for key in ("position", "look_at"):
        assert type(got["view"][key]) is tuple and list(got["view"][key]) == want["view"][key], key
    assert type(got["view"]["in_view"]) is list and type(got["targets"]) is list


def test_look_refusals(cli_ingested_db):
    db = fsg.open(str(cli_ingested_db), readonly=True)
    with pytest.raises(fsg.InputError, match=r"\^"):
        db.look("handle <-")
    with pytest.raises(fsg.InputError, match=r"decided must be in \(0, 1\]"):
        db.look("handle", decided=0)
    with pytest.raises(fsg.InputError, match=r"^look: camera: width 0 is not a whole number in \[1, 65536\] pixels \(in '0x240'\)$"):
        db.look("handle", camera="0x240")
    with pytest.raises(fsg.InputError, match=r"^look: camera: expected WxH or WxH@FOCAL"):
        db.look("handle", camera="320")
