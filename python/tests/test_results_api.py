"""Daily-use conveniences (issue 24, item 11): slices of a Result, a repr for
every class, to_dict() on rows, results and nodes (equal to the CLI's JSON),
docstrings that name the frame rows are in, and notes that name the Python
argument rather than a CLI flag."""
import gc
import json
import sys

import numpy as np
import pytest

import fsg
from conftest import SEQUENCE, SOURCE, cli, cli_json

sys.path.insert(0, str(SOURCE / "examples" / "python"))
import online_ingest  # noqa: E402  (its frames() reads the bundled sequence)

INTRINSICS = dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5)
CHAIN = "handle <<- *"


@pytest.fixture(scope="module")
def db(cli_ingested_db):
    with fsg.open(str(cli_ingested_db)) as handle:
        yield handle


# ---- slices ------------------------------------------------------------------------------------

def test_slices_and_negative_indices_are_lists_of_rows(db):
    result = db.query(CHAIN)
    ids = [row.id for row in result.rows]
    n = len(ids)
    assert n > 5
    assert [r.id for r in result[0:1]] == ids[0:1]
    assert [r.id for r in result[1:4]] == ids[1:4]
    assert [r.id for r in result[-2:]] == ids[-2:]
    assert [r.id for r in result[::-1]] == ids[::-1]
    assert [r.id for r in result[::2]] == ids[::2]
    assert [r.id for r in result[1:-1:3]] == ids[1:-1:3]
    assert result[4:2] == [] and result[n:] == []
    assert isinstance(result[0:2], list) and all(isinstance(r, fsg.Row) for r in result[0:2])
    assert result[-1].id == ids[-1] and result[-n].id == ids[0]
    assert result[np.int64(2)].id == ids[2]  # any integer-like index, as a list takes
    for bad in (n, -n - 1):
        with pytest.raises(IndexError, match="row index out of range"):
            result[bad]
    with pytest.raises(TypeError, match="^Result indices must be integers or slices, not str$"):
        result["0"]
    with pytest.raises(TypeError, match="not float"):
        result[1.0]


def test_path_steps_carry_the_label_score_of_the_json(db):
    # Each step's label score and whether it came from votes, as `fsg query --json` has them.
    query = "handle <- door"
    rows = db.query(query)
    expected = [[(s["label_score"], s["label_from_votes"]) for s in r["path"]] for r in cli_json(db.path, query)["rows"]]
    assert [[(s.label_score, s.label_from_votes) for s in r.path] for r in rows] == expected
    assert expected and all(len(p) == 2 for p in expected)


def test_sliced_rows_keep_their_result_alive(db):
    rows = db.query(CHAIN)[0:3]
    expected = [(r["id"], r["label"]) for r in cli_json(db.path, CHAIN)["rows"][0:3]]
    gc.collect()
    assert [(r.id, r.label) for r in rows] == expected
    assert rows[0].centroid.shape == (3,)


# ---- reprs -------------------------------------------------------------------------------------

def instances(db, tmp_path):
    """One instance of every public class of the module (not the exceptions)."""
    graph = db.graph()
    node = next(n for n in graph.nodes if n.candidates and n.history and n.observations)
    result = db.query(CHAIN)
    row = result[0]
    step = next(s for s in row.path if s.edge)
    live = fsg.open(str(tmp_path / "live.fsg"), readonly=False, create=True)
    session = fsg.IngestSession(live, INTRINSICS, scene="live", source=str(SEQUENCE))
    return {
        "Scene": db.scenes()[0], "Edge": graph.edges[0], "Candidate": node.candidates[0],
        "CandidateSnapshot": node.history[0], "Observation": node.observations[0], "Node": node,
        "Graph": graph, "NodeIterator": db.nodes(), "NodeFrame": row.approach, "Database": db,
        "Intrinsics": fsg.Intrinsics(**INTRINSICS), "IngestSession": session, "StepEdge": step.edge,
        "PathStep": step, "Row": row, "Result": result,
        "LabelSuggestion": db.query("handel").suggestions[0],
        # The bundled sequence's graph has a child with a runner-up parent within the margin.
        "Alternative": next(a for r in db.query("* <- *") for a in r.alternatives),
    }


def test_every_class_has_a_repr(db, tmp_path):
    objects = instances(db, tmp_path)
    classes = {name for name in dir(fsg) if isinstance(getattr(fsg, name), type)
               and not issubclass(getattr(fsg, name), BaseException)}
    assert classes == set(objects), "a new class needs an instance here (and a __repr__)"
    for name, obj in objects.items():
        assert type(obj).__name__ == name
        text = repr(obj)
        assert text.startswith(f"<fsg.{name}") and " object at 0x" not in text, text


def test_repr_texts(db, tmp_path):
    node = next(n for n in db.nodes() if n.candidates)
    c = node.candidates[0]
    parent = "no parent" if c.parent_id is None else f"#{c.parent_id}"
    assert repr(c) == (f"<fsg.Candidate #{c.child_id} <- {parent} p={c.probability:.3f} L={c.log_odds:.2f} "
                       f"seen {c.observations}>")
    h = node.history[-1]
    parent = "no parent" if h.parent_id is None else f"#{h.parent_id}"
    assert repr(h) == f"<fsg.CandidateSnapshot #{h.child_id} <- {parent} at frame {h.frame} p={h.probability:.3f}>"
    nulls = [c for n in db.graph().nodes for c in n.candidates if c.parent_id is None]
    assert nulls and repr(nulls[0]).startswith(f"<fsg.Candidate #{nulls[0].child_id} <- no parent p=")
    o = node.observations[0]
    assert repr(o) == f"<fsg.Observation #{o.node_id} in frame {o.frame} score={o.score:.3f}>"
    f = db.query(CHAIN)[0].approach

    def v(a):
        return "(" + ", ".join(f"{x:.2f}" for x in a) + ")"
    assert repr(f) == f"<fsg.NodeFrame front={v(f.front)} right={v(f.right)} up={v(f.up)} from '{f.source}'>"
    nodes = db.nodes()
    total = len(nodes)
    next(nodes)
    assert repr(nodes) == f"<fsg.NodeIterator: {total - 1} of {total} nodes left>"
    assert repr(fsg.Intrinsics(**INTRINSICS)) == "<fsg.Intrinsics 256x192 fx=210 fy=210 cx=127.5 cy=95.5>"


def test_ingest_session_repr_follows_the_session(tmp_path):
    path = tmp_path / "r.fsg"
    db = fsg.open(str(path), readonly=False, create=True)
    s = fsg.IngestSession(db, INTRINSICS, scene="kitchen", source=str(SEQUENCE))
    assert repr(s) == f"<fsg.IngestSession 'kitchen' in '{path}': 0 frames fed>"
    frames = list(online_ingest.frames(SEQUENCE))
    for frame in frames[:3]:
        s.feed(**frame)
    s.commit()
    assert repr(s) == f"<fsg.IngestSession 'kitchen' in '{path}': 3 frames fed>"
    del s
    again = fsg.IngestSession(db, INTRINSICS, scene="kitchen", source=str(SEQUENCE), resume=True)
    again.feed(**frames[3])
    assert repr(again) == f"<fsg.IngestSession 'kitchen' in '{path}': 1 frames fed, resumed after frame 2>"
    again.finish()
    assert repr(again) == f"<fsg.IngestSession 'kitchen' in '{path}': 1 frames fed, resumed after frame 2, finished>"


# ---- to_dict -----------------------------------------------------------------------------------

@pytest.mark.parametrize("query", [CHAIN, "handle <- drawer[top] <- cabinet", "count drawer", "explain handle <- drawer"])
def test_result_and_row_dicts_are_the_cli_json(db, query):
    expected = cli_json(db.path, query)
    result = db.query(query)
    assert result.to_dict() == expected  # every key and value, numbers exact
    assert [row.to_dict() for row in result] == expected["rows"]
    json.dumps(result.to_dict())  # plain values only


def test_node_dict_is_its_row(db, cli_ingested_db):
    exported = json.loads(cli("export", cli_ingested_db).stdout)
    scene = exported["scenes"][0] if "scenes" in exported else exported
    by_id = {n["id"]: n for n in scene["nodes"]}
    keys = {"id", "scene_id", "external_id", "label", "role", "score", "centroid", "box_min", "box_max",
            "point_count", "observation_count", "first_frame", "last_frame", "status", "existence", "tentative"}
    checked = 0
    for node in db.nodes():
        d = node.to_dict()
        assert set(d) == keys
        for key in keys:
            value = getattr(node, key)
            assert d[key] == (value.tolist() if isinstance(value, np.ndarray) else value), key
        assert isinstance(d["centroid"], list) and len(d["centroid"]) == 3
        json.dumps(d)
        # An independent path to the same data: the export's node record.
        e = by_id[d["id"]]
        assert (d["label"], d["role"], d["point_count"]) == (e["label"], e["role"], e["point_count"])
        checked += 1
    assert checked == len(by_id) > 20


# ---- texts that name Python, not the CLI -------------------------------------------------------

def test_row_docstrings_name_the_scene_frame():
    for attr in ("centroid", "box_min", "box_max"):
        doc = getattr(fsg.Row, attr).__doc__
        assert "result's frame" in doc and "world metres" not in doc, doc
    assert "scene frame" in fsg.Row.centroid.__doc__
    assert "scene frame" in fsg.Node.points.__doc__ and "world" not in fsg.Node.points.__doc__


def test_an_empty_answers_note_names_the_tentative_argument(db, cli_ingested_db):
    # The default ingest leaves tentative nodes; an empty answer among them says how to ask for them.
    tentative = [n for n in db.nodes() if n.tentative]
    assert tentative
    label = tentative[0].label
    query = f'="{label}"[9 from left]'
    note = db.query(query).note
    assert note is not None and "tentative nodes were left out" in note, note
    assert "ask for them with tentative=True or a filter" in note and "--tentative" not in note
    assert "ask for them with --tentative or a filter" in cli_json(cli_ingested_db, query)["note"]


# ---- probability, near-misses, min_p (issue 21) ------------------------------------------------

def test_near_misses_and_min_p_match_the_cli(kitchen_graph_db):
    with fsg.open(str(kitchen_graph_db)) as k:
        query = "handle <-[p >= 0.9] drawer"  # every handle edge of the kitchen is 0.85
        r = k.query(query)
        assert len(r) == 0
        assert [m.id for m in r.near_misses] == [3, 5, 7]
        assert r.near_misses[0].reason == "1 edge below p >= 0.9: handle #3 <-0.85 drawer #2"
        assert r.to_dict()["near_misses"] == cli_json(kitchen_graph_db, query)["near_misses"]
        # min_p moves the default rule's posterior cut; the kitchen's edges are all confirmed, and
        # a confirmed edge passes whatever the cut.
        assert len(k.query("handle <- drawer", min_p=0.95)) == len(k.query("handle <- drawer")) == 6
        row = k.query("handle <- drawer")[0]
        assert row.probability == pytest.approx(row.confidence)  # an imported graph: no P(exists)
        assert row.reason is None and row.alternatives == []
        with pytest.raises(fsg.InputError, match="min_p must be in"):
            k.query("handle", min_p=2.0)
