"""Errors raise one exception type per kind, with the CLI's messages."""
import json
import os
import shutil
import signal
import sqlite3
import sys
import threading
import time

import numpy as np
import pytest

import fsg
from conftest import SEQUENCE, SOURCE, cli, cli_error

sys.path.insert(0, str(SOURCE / "examples" / "python"))
import online_ingest  # noqa: E402  (its frames() reads the bundled sequence)

INTRINSICS = dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5)
# A statement that runs for seconds within the default ceilings: 6 s on a
# chain of this many nodes on the 2-core CI machine (6,000 reach the 512 MiB ceiling).
SLOW_CHAIN = 3000
SLOW_QUERY = "count * <<- *"


# ---- query errors: the caret text ------------------------------------------------------------

@pytest.mark.parametrize("query", [
    "handle <- drawer nera kettle",
    "handle <- drawer[2 from top] <-",
    "knob{p >= }",
    'handle <- drawer\n  <- "cabinet" nearr kettle',
])
def test_query_error_has_the_cli_caret_text(kitchen_graph_db, query):
    expected = cli_error("query", kitchen_graph_db, query)
    with fsg.open(str(kitchen_graph_db)) as db, pytest.raises(fsg.QueryError) as info:
        db.query(query)
    e = info.value
    assert str(e) == expected
    assert isinstance(e, fsg.Error)
    assert expected.startswith(f"line {e.line}, column {e.column}: {e.message}")
    lines = str(e).split("\n")
    assert len(lines) == 3 and set(lines[2].strip()) == {"^"}  # the query line, then the caret under the token
    assert lines[2].index("^") == e.column - 1 + 2  # two spaces of indent, 1-based columns


def test_query_error_hint(kitchen_graph_db):
    with fsg.open(str(kitchen_graph_db)) as db, pytest.raises(fsg.QueryError) as info:
        db.query("handle <- drawer nera kettle")
    assert info.value.hint == "did you mean 'near'?"
    assert (info.value.line, info.value.column) == (1, 18)


def test_ambiguous_scene_is_a_query_error_without_position(tmp_path):
    db_path = tmp_path / "two.fsg"
    cli("import", db_path, SEQUENCE.parent / "kitchen-graph.json")
    cli("import", db_path, SEQUENCE / "gt.json")
    expected = cli_error("query", db_path, "*")
    with fsg.open(str(db_path)) as db, pytest.raises(fsg.QueryError) as info:
        db.query("*")
    # The CLI's message is the library's plus the CLI's own way out ("or --scene NAME").
    assert expected.startswith(str(info.value)) and info.value.line is None and info.value.column is None


# ---- database errors ------------------------------------------------------------------------

def missing(path, kitchen):
    pass


def not_sqlite(path, kitchen):
    path.write_text("hello, not a database\n")


def newer_schema(path, kitchen):
    shutil.copy(kitchen, path)
    con = sqlite3.connect(path)
    con.execute("PRAGMA user_version = 999")
    con.commit()
    con.close()


def truncated(path, kitchen):
    data = kitchen.read_bytes()
    path.write_bytes(data[: len(data) // 2])


@pytest.mark.parametrize("make,kind", [(missing, "not_found"), (not_sqlite, "not_fsg"), (newer_schema, "too_new"),
                                       (truncated, "corrupt")])
def test_unusable_database_has_the_cli_message(tmp_path, kitchen_graph_db, make, kind):
    path = tmp_path / "db.fsg"
    make(path, kitchen_graph_db)
    expected = cli_error("query", path, "*")
    with pytest.raises(fsg.DatabaseError) as info:
        fsg.open(str(path))
    # The CLI's message is the library's plus the commands that make a database.
    assert expected.startswith(str(info.value)) and info.value.kind == kind


def test_read_only_file_system_is_kind_read_only(tmp_path):
    """Creating a database on a read-only file system: kind read_only, saying so (issue 20)."""
    import os
    import subprocess
    if subprocess.run(["unshare", "-rm", "true"], capture_output=True, timeout=30).returncode != 0:
        pytest.skip("no unshare -rm (mount namespaces) here")
    ro = tmp_path / "ro"
    ro.mkdir()
    child = ("import fsg\ntry:\n    fsg.open(%r, readonly=False, create=True)\nexcept fsg.DatabaseError as e:\n"
             "    print(e.kind, e)\n" % str(ro / "new.fsg"))
    r = subprocess.run(["unshare", "-rm", "sh", "-c", f"mount -t tmpfs -o ro none '{ro}' && exec '{sys.executable}' -c \"$0\"",
                        child], capture_output=True, text=True, timeout=60, env=os.environ)
    assert r.stdout == f"read_only cannot create database '{ro / 'new.fsg'}': its folder '{ro}' is on a read-only file system\n", r.stderr


def test_missing_node_and_scene(kitchen_graph_db):
    with fsg.open(str(kitchen_graph_db)) as db:
        with pytest.raises(fsg.DatabaseError) as info:
            db.node(999999)
        assert info.value.kind == "not_found"
        with pytest.raises(fsg.DatabaseError) as info:
            db.graph("no such scene")
        assert info.value.kind == "not_found" and "no such scene" in str(info.value)
        with pytest.raises(fsg.InputError):
            db.graph(scene=1.5)


def test_closed_database(kitchen_graph_db):
    db = fsg.open(str(kitchen_graph_db))
    db.close()
    with pytest.raises(fsg.DatabaseError, match="is closed"):
        db.query("*")


def test_read_only_handle_refuses_ingest(tmp_path):
    path = tmp_path / "ro.fsg"
    fsg.open(str(path), readonly=False, create=True).close()
    with pytest.raises(fsg.DatabaseError) as info:
        fsg.IngestSession(fsg.open(str(path)), INTRINSICS, scene="s")
    assert info.value.kind == "read_only" and "readonly=False" in str(info.value)


# ---- input errors: the sequence readers' messages -------------------------------------------

def first_frame():
    return next(online_ingest.frames(SEQUENCE))


def session(tmp_path, name="s"):
    db = fsg.open(str(tmp_path / "in.fsg"), readonly=False, create=True)
    return fsg.IngestSession(db, INTRINSICS, scene=name, source=str(SEQUENCE))


def score_too_high(d):
    d["detections"][1]["score"] = 1.5


def box_outside(d):
    d["detections"][0]["box"] = [1.0, 1.0, 300.0, 20.0]


def duplicate_id(d):
    d["detections"][1]["id"] = d["detections"][0]["id"]


def unknown_role(d):
    d["detections"][0]["role"] = "button"


def mask_outside_box(d):
    d["detections"][2]["box"] = [0.0, 0.0, 5.0, 5.0]


def edge_to_unknown_detection(d):
    d["edge_scores"][0]["parent"] = "nobody"


def edge_score_of_one(d):
    d["edge_scores"][0]["score"] = 1.0


@pytest.mark.parametrize("corrupt", [score_too_high, box_outside, duplicate_id, unknown_role, mask_outside_box,
                                     edge_to_unknown_detection, edge_score_of_one])
def test_bad_detection_has_the_readers_message(tmp_path, corrupt):
    # The same corruption in a copy of the sequence, as `fsg validate` reports it ...
    seq = tmp_path / "seq"
    shutil.copytree(SEQUENCE, seq)
    det_file = seq / "detections" / "000000.json"
    doc = json.loads(det_file.read_text())
    corrupt(doc)
    det_file.write_text(json.dumps(doc))
    report = cli("validate", seq, check=False)
    assert report.returncode == 1
    line = next(l for l in report.stdout.splitlines() + report.stderr.splitlines() if "frame 000000: " in l)
    file_message = line.split("frame 000000: ", 1)[1]
    # ... and from Python: "IngestSession.feed: frame 000000: " then the same field and problem.
    frame = first_frame()
    frame["detections"], frame["edge_scores"] = doc["detections"], doc["edge_scores"]
    with pytest.raises(fsg.InputError) as info:
        session(tmp_path).feed(**frame)
    assert str(info.value) == "IngestSession.feed: frame 000000: " + file_message
    assert isinstance(info.value, ValueError)


def test_non_rigid_pose(tmp_path):
    frame = first_frame()
    frame["pose"] = np.diag([2.0, 1.0, 1.0, 1.0])
    with pytest.raises(fsg.InputError, match=r"^IngestSession.feed: frame 000000: pose: is not rigid"):
        session(tmp_path).feed(**frame)


@pytest.mark.parametrize("field,value,message", [
    ("rgb", np.zeros((192, 256, 3), np.float32), "rgb: dtype float32, expected uint8"),
    ("rgb", np.zeros((100, 256, 3), np.uint8), "rgb: shape (100, 256, 3), expected H x W x 3 uint8 RGB with H x W = 192 x 256"),
    ("depth", np.zeros((192, 256), np.int32), "depth: dtype int32, expected uint16 (raw units) or float32 (metres)"),
    ("depth", [[0]], "depth: expected a numpy array, got list"),
    ("pose", np.eye(3), "pose: expected a 4 x 4 camera-to-world matrix, got shape (3, 3)"),
])
def test_bad_arrays(tmp_path, field, value, message):
    frame = first_frame()
    frame[field] = value
    with pytest.raises(fsg.InputError) as info:
        session(tmp_path).feed(**frame)
    assert str(info.value).startswith("IngestSession.feed: frame 000000: " + message), str(info.value)


def test_bad_boolean_mask(tmp_path):
    frame = first_frame()
    frame["detections"][0]["mask"] = np.ones((10, 10), bool)
    with pytest.raises(fsg.InputError, match=r"^IngestSession.feed: frame 000000: detections\[0\].mask: boolean mask of shape \(10, 10\)"):
        session(tmp_path).feed(**frame)
    frame["detections"][0]["mask"] = np.ones((192, 256), np.uint8)
    with pytest.raises(fsg.InputError, match=r"detections\[0\].mask: array of dtype uint8, expected bool"):
        session(tmp_path, "s2").feed(**frame)


@pytest.mark.parametrize("detections,message", [
    ("not a list", "detections: expected a list of dicts, got str"),
    ([object()], "detections[0]: expected a dict, got object"),
    ([{1: "x"}], "detections[0]: keys must be strings"),
    ([{"label": "x", "score": float("nan"), "box": [1, 1, 3, 3], "mask": {"size": [192, 256], "counts": [5]}}],
     "detections[0].score: is not finite"),
    ([{"id": 10**30, "label": "x"}], "detections[0].id: integer 1000000000000000000000000000000 is out of range"),
    ([{"label": "x", "score": 0.5, "box": [1, 1, 3, 3], "mask": {"png": "m.png"}}],
     "detections[0].mask: PNG masks are for files; pass a boolean array or COCO RLE"),
])
def test_bad_python_detections(tmp_path, detections, message):
    frame = first_frame()
    frame["detections"] = detections
    with pytest.raises(fsg.InputError) as info:
        session(tmp_path).feed(**frame)
    assert str(info.value) == "IngestSession.feed: frame 000000: " + message


def test_frames_out_of_order(tmp_path):
    s = session(tmp_path)
    frame = first_frame()
    frame["index"] = 5
    s.feed(**frame)
    frame["index"], frame["frame_id"] = 3, "000003"
    with pytest.raises(fsg.InputError, match=r"^IngestSession: frame 3 comes after frame 5"):
        s.feed(**frame)


def test_existing_scene_names_the_python_arguments(tmp_path):
    """The CLI's refusal names its flags; the same refusal in Python names the
    keyword arguments (issue 24: "choose another --scene" means nothing there)."""
    path = tmp_path / "twice.fsg"
    cli("ingest", path, SEQUENCE)
    assert cli_error("ingest", path, SEQUENCE) == (
        "scene 'kitchen-s3' already exists (choose another --scene, or --resume an interrupted ingest)")
    db = fsg.open(str(path), readonly=False)
    with pytest.raises(fsg.InputError) as info:
        fsg.IngestSession(db, INTRINSICS, scene="kitchen-s3", source=str(SEQUENCE))
    assert str(info.value) == ("IngestSession: scene 'kitchen-s3' already exists (choose another scene=..., "
                               "or pass resume=True to continue an interrupted ingest)")
    with pytest.raises(fsg.InputError) as info:
        fsg.IngestSession(db, INTRINSICS, scene="nope", source=str(SEQUENCE), resume=True)
    assert str(info.value) == "IngestSession(resume=True): cannot resume scene 'nope': it does not exist"
    with pytest.raises(fsg.InputError) as info:
        fsg.IngestSession(db, INTRINSICS, scene="kitchen-s3", source=str(SEQUENCE), resume=True)
    assert str(info.value) == "IngestSession(resume=True): cannot resume scene 'kitchen-s3': its ingest already finished"
    assert "cannot resume scene 'kitchen-s3': its ingest already finished" in cli_error(
        "ingest", path, SEQUENCE, "--resume")


def test_bad_config_and_ablation(tmp_path):
    db = fsg.open(str(tmp_path / "c.fsg"), readonly=False, create=True)
    with pytest.raises(fsg.InputError, match="association.sigmaa"):
        fsg.IngestSession(db, INTRINSICS, scene="s", config={"association": {"sigmaa": 1.0}})
    with pytest.raises(fsg.InputError, match="unknown ablation 'fast'"):
        fsg.IngestSession(db, INTRINSICS, scene="s", ablation="fast")
    with pytest.raises(fsg.InputError, match='intrinsics: missing "cx"'):
        fsg.IngestSession(db, {k: v for k, v in INTRINSICS.items() if k != "cx"}, scene="s")
    with pytest.raises(fsg.InputError, match="cannot read interactability map"):
        fsg.IngestSession(db, INTRINSICS, scene="s", interactability=str(tmp_path / "none.json"))


def test_image_files(tmp_path):
    with pytest.raises(fsg.InputError) as info:
        fsg.read_depth(str(SEQUENCE / "rgb" / "000000.png"))
    assert "expected 16-bit" in str(info.value) and "000000.png" in str(info.value)
    with pytest.raises(fsg.InputError, match=r"missing.png\" is missing$"):
        fsg.read_rgb(str(tmp_path / "missing.png"))


# ---- issue 20: what the CLI refuses, Python refuses ----------------------------------------

def test_ingest_session_refuses_what_the_cli_refuses(tmp_path):
    db = fsg.open(str(tmp_path / "b.fsg"), readonly=False, create=True)
    with pytest.raises(fsg.InputError) as info:  # `fsg ingest --batch 0` is refused too
        fsg.IngestSession(db, INTRINSICS, scene="s", batch_frames=0)
    assert str(info.value) == "batch_frames: must be at least 1"
    s = fsg.IngestSession(db, INTRINSICS, scene="s", source=str(SEQUENCE))
    frames = online_ingest.frames(SEQUENCE)
    s.feed(**next(frames))
    again = next(frames)
    again["frame_id"] = "000000"  # a manifest with a frame id twice fails validate and ingest
    with pytest.raises(fsg.InputError) as info:
        s.feed(**again)
    assert str(info.value) == "IngestSession.feed: frame 000000: frame_id: duplicate frame id (also frame index 0)"
    again["frame_id"] = "000001"
    s.feed(**again)  # the refused frame was not fed: the next one is fine
    db.close()
    with pytest.raises(fsg.DatabaseError) as info:
        fsg.IngestSession(db, INTRINSICS, scene="t")
    assert info.value.kind == "io" and str(info.value) == f"database '{tmp_path / 'b.fsg'}' is closed"


@pytest.mark.parametrize("intrinsics,message", [
    (dict(INTRINSICS, cx=1e9), "intrinsics: cx: 1e+09 is outside [0, 256] pixels (the principal point must lie in the image)"),
    (dict(INTRINSICS, fy=0.5), "intrinsics: fy: 0.5 is outside [1, 1e+07] pixels"),
    (fsg.Intrinsics(256, 192, 210.0, 210.0, 127.5, 500.0),
     "intrinsics: cy: 500 is outside [0, 192] pixels (the principal point must lie in the image)"),
])
def test_intrinsics_outside_the_readers_ranges(tmp_path, intrinsics, message):
    db = fsg.open(str(tmp_path / "k.fsg"), readonly=False, create=True)
    with pytest.raises(fsg.InputError) as info:
        fsg.IngestSession(db, intrinsics, scene="s")
    assert str(info.value) == message


def test_depth_scale_outside_the_readers_range(tmp_path):
    db = fsg.open(str(tmp_path / "d.fsg"), readonly=False, create=True)
    with pytest.raises(fsg.InputError) as info:
        fsg.IngestSession(db, INTRINSICS, scene="s", depth_scale=1e-300)
    assert str(info.value) == "depth_scale: 1e-300 is outside [0.01, 1e+06] raw units per metre"


def test_a_nul_in_a_path_is_a_value_error(tmp_path):
    path = str(tmp_path / "new.fsg") + "\x00.txt"
    with pytest.raises(ValueError, match="embedded null character"):
        fsg.open(path, readonly=False, create=True)
    assert not (tmp_path / "new.fsg").exists()  # not truncated at the NUL
    with pytest.raises(ValueError):
        open(path, "w")  # as Python's own open


def test_a_query_in_a_missing_scene_raises_as_nodes_does(kitchen_graph_db):
    with fsg.open(str(kitchen_graph_db)) as db:
        with pytest.raises(fsg.DatabaseError) as nodes_error:
            db.nodes("nope")
        with pytest.raises(fsg.DatabaseError) as query_error:
            db.query("handle", scene="nope")
        assert query_error.value.kind == "not_found" and str(query_error.value) == str(nodes_error.value)
        assert str(query_error.value).startswith("no scene named 'nope' in ")


def test_a_config_dict_with_nan_names_the_key(tmp_path):
    db = fsg.open(str(tmp_path / "n.fsg"), readonly=False, create=True)
    with pytest.raises(fsg.InputError) as info:
        fsg.IngestSession(db, INTRINSICS, scene="s", config={"association": {"weights": [0.5, float("nan")]}})
    assert str(info.value) == "config.association.weights[1]: is not a finite number (JSON has no NaN or infinity)"
    with pytest.raises(fsg.InputError) as info:
        fsg.IngestSession(db, INTRINSICS, scene="s", interactability={"objects": {"x": float("inf")}})
    assert str(info.value) == "interactability.objects.x: is not a finite number (JSON has no NaN or infinity)"


def two_scenes(tmp_path):
    """Scene '2' has id 1, scene 'chain' id 2: the value 2 names one and numbers the other."""
    db = tmp_path / "refs.fsg"
    for name, label in (("2", "kettle"), ("chain", "oven")):
        doc = {"format": "fsg-graph", "version": 1, "scenes": [{"name": name, "nodes": [
            {"id": 1, "role": "object", "label": label, "box_min": [0, 0, 0], "box_max": [1, 1, 1]}]}]}
        (tmp_path / f"{name}.json").write_text(json.dumps(doc))
        cli("import", db, tmp_path / f"{name}.json")
    return db


def test_scene_ids_and_names_follow_the_clis_rule(tmp_path):
    path = two_scenes(tmp_path)
    expected = cli_error("stats", path, "--scene", "2")
    with fsg.open(str(path)) as db:
        assert [n.label for n in db.nodes(2)] == ["oven"]  # an int is always an id
        assert [n.label for n in db.nodes("#1")] == ["kettle"]
        assert [n.label for n in db.nodes("chain")] == ["oven"]
        with pytest.raises(fsg.DatabaseError) as info:
            db.nodes("2")
        assert info.value.kind == "invalid" and str(info.value) == expected
        assert [r.label for r in db.query("*", scene=2)] == ["oven"]
        with pytest.raises(fsg.DatabaseError) as info:
            db.graph(2**62)
        assert str(info.value).startswith("no scene with id 4611686018427387904 in ")
        assert db.node_counts(2) == {"nodes": 1, "active": 1, "tentative": 0, "retired": 0}


def test_node_counts_are_the_clis(cli_ingested_db):
    listed = json.loads(cli("scenes", cli_ingested_db, "--json").stdout)[0]
    with fsg.open(str(cli_ingested_db)) as db:
        counts = db.node_counts()
        assert counts == {k: listed[k] for k in ("nodes", "active", "tentative", "retired")}
        assert counts["nodes"] == counts["active"] + counts["tentative"] + counts["retired"]
        assert db.query("count *").count == counts["active"]
        assert db.query("count *", tentative=True).count == counts["active"] + counts["tentative"]


def test_messages_escape_control_characters(tmp_path):
    with pytest.raises(fsg.DatabaseError) as info:
        fsg.open(str(tmp_path / "\x1b[31mred\x07.fsg"))
    assert "\\x1b[31mred\\x07.fsg" in str(info.value) and "\x1b" not in str(info.value)


# ---- issue 20 item 11: a signal stops a running query ---------------------------------------

def chain_db(tmp_path, n):
    """One scene: node k+1 the only child of node k. `count * <<- *` walks n^2/2 hops."""
    nodes = [{"id": k + 1, "role": "object", "label": "box", "box_min": [k, 0, 0], "box_max": [k + 0.5, 0.5, 0.5]}
             for k in range(n)]
    edges = [{"child": k + 2, "parent": k + 1} for k in range(n - 1)]
    doc = {"format": "fsg-graph", "version": 1, "scenes": [{"name": "chain", "nodes": nodes, "edges": edges}]}
    (tmp_path / "chain.json").write_text(json.dumps(doc))
    cli("import", tmp_path / "chain.fsg", tmp_path / "chain.json")
    return tmp_path / "chain.fsg"


class Alarm(Exception):
    pass


def test_signal_alarm_stops_a_query(tmp_path):
    db = fsg.open(str(chain_db(tmp_path, SLOW_CHAIN)))

    def on_alarm(signum, frame):
        raise Alarm()

    previous = signal.signal(signal.SIGALRM, on_alarm)
    try:
        signal.alarm(1)
        t0 = time.monotonic()
        with pytest.raises(Alarm):  # not raised if the query ended first (it takes seconds)
            db.query(SLOW_QUERY)
        stopped = time.monotonic() - t0
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert stopped < 1.5, f"stopped after {stopped:.2f} s"
    assert db.query("count box").count == SLOW_CHAIN  # the handle still works


def test_ctrl_c_stops_a_query(tmp_path):
    db = fsg.open(str(chain_db(tmp_path, SLOW_CHAIN)))
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            db.query(SLOW_QUERY)
    finally:
        timer.cancel()
    assert time.monotonic() - t0 < 1.5
