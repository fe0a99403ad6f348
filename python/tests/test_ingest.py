"""Python online ingest of the bundled sequence gives the graph `fsg ingest`
gives (exports compared byte for byte, points included), with COCO RLE masks
and with boolean mask arrays; a query from another thread runs while feed runs."""
import json
import sqlite3
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import fsg
from conftest import CHILD_TIMEOUT_SECONDS, SEQUENCE, SOURCE, cli

sys.path.insert(0, str(SOURCE / "examples" / "python"))
import online_ingest  # noqa: E402  (the example is the loop under test)


def rle_to_bool(rle):
    """COCO RLE (uncompressed counts, column-major, starting with zeros) -> H x W bool."""
    h, w = rle["size"]
    flat = np.repeat(np.arange(len(rle["counts"])) % 2 == 1, rle["counts"])
    assert flat.size == h * w
    return flat.reshape(w, h).T


def export(db_path):
    return cli("export", db_path, "--geometry").stdout


@pytest.fixture(scope="module")
def cli_export(cli_ingested_db):
    return export(cli_ingested_db)


def test_example_loop_gives_the_cli_graph(tmp_path, cli_export):
    path = tmp_path / "py.fsg"
    db = fsg.open(str(path), readonly=False, create=True)
    assert online_ingest.ingest(db, SEQUENCE) == "kitchen-s3"
    assert export(path) == cli_export
    assert db.export(geometry=True) == cli_export
    assert db.export() == cli("export", path).stdout
    assert '"point' in cli_export and cli_export.count('"label"') > 40  # a real graph, with geometry


def test_boolean_mask_arrays_give_the_same_graph(tmp_path, cli_export):
    path = tmp_path / "bool.fsg"
    db = fsg.open(str(path), readonly=False, create=True)
    manifest_intrinsics = {"width": 256, "height": 192, "fx": 210.0, "fy": 210.0, "cx": 127.5, "cy": 95.5}
    session = fsg.IngestSession(db, fsg.Intrinsics(**manifest_intrinsics), np.array([0.0, 0.0, 1.0]),
                                scene="kitchen-s3", source=str(SEQUENCE))
    for frame in online_ingest.frames(SEQUENCE):
        for d in frame["detections"]:
            d["mask"] = rle_to_bool(d["mask"])
            d["box"] = np.array(d["box"])
            d["score"] = np.float64(d["score"])
        assert frame["detections"][0]["mask"].dtype == np.bool_
        session.feed(**frame)
    session.finish()
    assert export(path) == cli_export


def test_float_metres_depth_gives_the_same_graph(tmp_path, cli_export):
    path = tmp_path / "metres.fsg"
    db = fsg.open(str(path), readonly=False, create=True)
    session = fsg.IngestSession(db, dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5),
                                scene="kitchen-s3", source=str(SEQUENCE))
    for frame in online_ingest.frames(SEQUENCE):
        frame["depth"] = (frame["depth"] * (1.0 / 1000.0)).astype(np.float32)  # the readers' conversion
        session.feed(**frame)
    session.finish()
    assert export(path) == cli_export


def test_query_from_another_thread_while_feed_runs(tmp_path):
    """Deterministic: the test holds the database's write lock, so feed's commit
    waits inside C++ until the test lets go; meanwhile this thread must run
    Python and a query. Were the GIL held in feed, this thread could not run
    until the commit gave up (busy timeout) and feed raised."""
    path = tmp_path / "threads.fsg"
    db = fsg.open(str(path), readonly=False, create=True)
    session = fsg.IngestSession(db, dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5),
                                scene="kitchen-s3", source=str(SEQUENCE), batch_frames=1)
    frame = next(online_ingest.frames(SEQUENCE))
    lock = sqlite3.connect(str(path), isolation_level=None)
    lock.execute("BEGIN IMMEDIATE")  # the write lock the commit needs
    entered, returned, failure = threading.Event(), threading.Event(), []

    def feeder():
        try:
            entered.set()
            session.feed(**frame)  # fuses, then waits for the write lock in its commit
        except Exception as e:
            failure.append(e)
        returned.set()

    thread = threading.Thread(target=feeder)
    thread.start()
    assert entered.wait(10)
    time.sleep(0.3)  # feed is now fusing or waiting for the lock, in C++
    during = db.query("count *").count
    assert not returned.is_set(), "feed returned although its commit could not take the write lock"
    lock.execute("ROLLBACK")  # let the commit through
    thread.join(30)
    assert returned.is_set() and not failure, failure
    assert during == 0  # nothing was committed while the query ran
    after = db.query("count *").count  # the commit is seen by the next query (data_version changed)
    # A query leaves tentative nodes out (a node seen once at a false
    # positive's score is one since the score counts as existence evidence).
    assert after > 0 and after == len([n for n in db.nodes() if n.status == "active" and not n.tentative])


def test_queries_follow_the_commits_of_a_feeding_thread(tmp_path, cli_ingested_db):
    path = tmp_path / "follow.fsg"
    db = fsg.open(str(path), readonly=False, create=True)
    session = fsg.IngestSession(db, dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5),
                                scene="kitchen-s3", source=str(SEQUENCE), batch_frames=1)
    frames = list(online_ingest.frames(SEQUENCE))
    failure = []

    def feeder():
        try:
            for frame in frames:
                session.feed(**frame)
            session.finish()
        except Exception as e:  # reported by the main thread
            failure.append(e)

    thread = threading.Thread(target=feeder)
    counts = []
    thread.start()
    while thread.is_alive():
        counts.append(db.query("count *").count)
        time.sleep(0.002)
    thread.join()
    assert not failure, failure
    assert len(set(counts)) >= 3  # the commits (one per frame) became visible as they happened
    assert db.query("count *").count == int(cli("query", cli_ingested_db, "count *").stdout.split()[0])


def test_resume_continues_to_the_same_graph(tmp_path, cli_export):
    path = tmp_path / "resume.fsg"
    db = fsg.open(str(path), readonly=False, create=True)
    intrinsics = dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5)
    frames = list(online_ingest.frames(SEQUENCE))
    first = fsg.IngestSession(db, intrinsics, scene="kitchen-s3", source=str(SEQUENCE))
    for frame in frames[:13]:
        first.feed(**frame)  # frames 0-12: one batch of 20 is not full, so nothing after the scene is committed
    first.commit()           # frames 0-12 committed; the session is then dropped unfinished
    del first
    again = fsg.IngestSession(db, intrinsics, scene="kitchen-s3", source=str(SEQUENCE), resume=True)
    assert again.resume_after == 12
    for frame in frames[13:]:
        again.feed(**frame)
    again.finish()
    assert export(path) == cli_export


def test_config_and_ablation_as_the_cli_takes_them(tmp_path):
    config = {"hierarchy": {"min_score": 0.5}}
    config_file = tmp_path / "config.json"
    config_file.write_text(json.dumps(config))
    cli_db = tmp_path / "cli.fsg"
    cli("ingest", cli_db, SEQUENCE, "--config", config_file, "--ablation", "no-go-count")
    expected = export(cli_db)
    assert expected != export_default_cached(tmp_path)  # the options change the graph
    for given in (config, str(config_file)):  # a dict, or the file `fsg ingest --config` reads
        path = tmp_path / f"py{len(str(given))}.fsg"
        db = fsg.open(str(path), readonly=False, create=True)
        online_ingest.ingest(db, SEQUENCE, config=given, ablation="no-go-count")
        assert export(path) == expected


def export_default_cached(tmp_path):
    path = tmp_path / "default.fsg"
    if not path.exists():
        cli("ingest", path, SEQUENCE)
    return export(path)


def test_interactability_as_a_dict_or_a_file(tmp_path):
    extra = {"format": "fsg-interactability", "version": 1, "units": {"knob": {"relation": "twist it"}}}
    map_file = tmp_path / "map.json"
    map_file.write_text(json.dumps(extra))
    db = fsg.open(str(tmp_path / "maps.fsg"), readonly=False, create=True)
    intrinsics = dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5)
    # A session writes its scene with its first commit (finish() of no frames here).
    fsg.IngestSession(db, intrinsics, scene="from-dict", interactability=extra).finish()
    fsg.IngestSession(db, intrinsics, scene="from-file", interactability=str(map_file)).finish()
    fsg.IngestSession(db, intrinsics, scene="default").finish()
    configs = {s.name: json.loads(s.config_json) for s in db.scenes()}
    assert configs["from-dict"] == configs["from-file"] != configs["default"]
    assert "twist it" in json.dumps(configs["from-file"]["interactability"])


def test_queries_see_commits_of_another_process(tmp_path, cli_export):
    path = tmp_path / "shared.fsg"
    script = (
        "import sys; sys.path.insert(0, {examples!r}); import fsg, online_ingest, pathlib\n"
        "seq = pathlib.Path({seq!r}); frames = list(online_ingest.frames(seq))\n"
        "db = fsg.open({path!r}, readonly=False, create=True)\n"
        "s = fsg.IngestSession(db, dict(width=256, height=192, fx=210.0, fy=210.0, cx=127.5, cy=95.5),\n"
        "                      scene='kitchen-s3', source=str(seq), resume={resume})\n"
        "for f in frames[s.resume_after + 1:][:{count}]: s.feed(**f)\n"
        "s.commit() if {count} < 24 else s.finish()\n").format
    common = dict(examples=str(SOURCE / "examples" / "python"), seq=str(SEQUENCE), path=str(path))
    subprocess.run([sys.executable, "-c", script(resume=False, count=10, **common)], check=True,
                   timeout=CHILD_TIMEOUT_SECONDS)
    db = fsg.open(str(path))
    partial = db.query("count *").count
    subprocess.run([sys.executable, "-c", script(resume=True, count=24, **common)], check=True,
                   timeout=CHILD_TIMEOUT_SECONDS)
    final = db.query("count *").count  # the same handle: its snapshot was refreshed
    assert 0 < partial != final
    assert final == fsg.open(str(path)).query("count *").count
    assert export(path) == cli_export
