"""numpy shapes and dtypes, node details, whole graphs, and open3d interop,
checked against the store's JSON export (an independent path to the same data)."""
import json

import numpy as np
import pytest

import fsg
from conftest import cli


@pytest.fixture(scope="module")
def db(cli_ingested_db):
    with fsg.open(str(cli_ingested_db)) as handle:
        yield handle


@pytest.fixture(scope="module")
def exported(cli_ingested_db):
    doc = json.loads(cli("export", cli_ingested_db, "--geometry").stdout)
    return doc["scenes"][0] if "scenes" in doc else doc


def test_result_arrays(db):
    result = db.query("handle <<- *")
    n = len(result)
    assert n > 3
    assert result.centroids.shape == (n, 3) and result.centroids.dtype == np.float64
    assert result.boxes.shape == (n, 2, 3) and result.boxes.dtype == np.float64
    for i, row in enumerate(result):
        assert row.centroid.shape == (3,) and row.centroid.dtype == np.float64
        assert not row.centroid.flags.writeable  # a view of the C++ row
        np.testing.assert_array_equal(result.centroids[i], row.centroid)
        np.testing.assert_array_equal(result.boxes[i, 0], row.box_min)
        np.testing.assert_array_equal(result.boxes[i, 1], row.box_max)
        assert np.all(row.box_min <= row.centroid) and np.all(row.centroid <= row.box_max)
    assert result[-1].id == result.rows[n - 1].id
    with pytest.raises(IndexError):
        result[n]


def test_rows_outlive_their_result(db):
    row = db.query("handle <<- *")[0]
    centroid = row.centroid
    import gc
    gc.collect()
    assert row.label and centroid.shape == (3,)
    assert row.path[0].id == row.id and row.path[0].edge is not None


def test_empty_result_arrays(db):
    result = db.query("unicorn")
    assert len(result) == 0 and result.centroids.shape == (0, 3) and result.boxes.shape == (0, 2, 3)
    assert result.note and not result


def by_id(items, key="id"):
    return {item[key]: item for item in items}


def test_node_points_and_colours_equal_the_export(db, exported):
    nodes = by_id(exported["nodes"])
    seen = 0
    for node in db.nodes():
        pts, cols = node.points, node.colors
        assert pts.dtype == np.float32 and pts.ndim == 2 and pts.shape[1] == 3
        assert cols.dtype == np.uint8 and cols.shape == pts.shape
        assert pts.shape[0] == node.point_count
        # Reconciliation hands a merged node's points to the survivor.
        assert (node.point_count > 0) == (node.status == "active"), node
        expected = nodes[node.id]
        assert (node.label, node.role, node.external_id) == (expected["label"], expected["role"], expected["external_id"])
        points = expected.get("points", {"xyz": [], "rgb": []})  # the export leaves out retired nodes' points
        np.testing.assert_array_equal(pts, np.asarray(points["xyz"], np.float32).reshape(-1, 3))
        np.testing.assert_array_equal(cols, np.asarray(points["rgb"], np.uint8).reshape(-1, 3))
        np.testing.assert_array_equal(node.centroid, expected["centroid"])
        seen += 1
    assert seen == len(nodes) > 40


def test_candidates_and_history_equal_the_export(db, exported):
    candidates = {}
    for c in exported["candidates"]:
        candidates.setdefault(c["child"], []).append(c)
    assert candidates
    for child, expected in candidates.items():
        got = db.node(child).candidates
        assert len(got) == len(expected)
        assert sorted((c.parent_id or 0, c.probability) for c in got) == \
            sorted((c["parent"] or 0, c["probability"]) for c in expected)
        # Calibrated z (docs/evaluation.md): the rest is the chance that the
        # true parent is none of the stored candidates.
        assert 0.0 < sum(c.probability for c in got) <= 1.0 + 1e-9
    some_child = next(iter(candidates))
    history = db.node(some_child).history
    expected_history = [h for h in exported["candidate_history"] if h["child"] == some_child]
    assert history and [(h.frame, h.parent_id or 0, h.probability) for h in history] == \
        [(h["frame"], h["parent"] or 0, h["probability"]) for h in expected_history]
    assert any(c.parent_id is None for cs in (db.node(k).candidates for k in candidates) for c in cs)  # null parent


def test_graph_equals_the_export(db, exported):
    g = db.graph()
    assert g.scene.name == "kitchen-s3" and g.scene.up.shape == (3,)
    assert db.graph(g.scene.id).scene.name == db.graph("kitchen-s3").scene.name == "kitchen-s3"  # id or name
    assert sorted(n.id for n in g.nodes) == sorted(n["id"] for n in exported["nodes"])
    assert sorted((e.child_id, e.parent_id, e.posterior, e.kind) for e in g.edges) == \
        sorted((e["child"], e["parent"], e["posterior"], e["kind"]) for e in exported["edges"])
    node = g.nodes[0]
    assert g.node(node.id) is node
    assert [e.child_id for e in node.children] == [e.child_id for e in db.edges() if e.parent_id == node.id]
    with pytest.raises(KeyError):
        g.node(-1)
    with_points = db.graph(points=True)
    np.testing.assert_array_equal(with_points.nodes[0].points, db.node(with_points.nodes[0].id).points)


def test_frame_of_a_node(kitchen_graph_db):
    with fsg.open(str(kitchen_graph_db)) as db:
        cabinet = db.query('="cabinet" near kettle')[0]
        frame = db.frame(cabinet.id)
    assert frame.source == "part children"
    np.testing.assert_allclose(frame.front, [0, -1, 0], atol=1e-9)
    np.testing.assert_allclose(frame.right, np.cross(frame.up, frame.front), atol=1e-12)


def test_to_open3d(db):
    o3d = pytest.importorskip("open3d")
    node = max(db.nodes(), key=lambda n: n.point_count)
    cloud = fsg.to_open3d(node)
    assert isinstance(cloud, o3d.geometry.PointCloud)
    np.testing.assert_array_equal(np.asarray(cloud.points), node.points.astype(np.float64))
    np.testing.assert_allclose(np.asarray(cloud.colors), node.colors / 255.0)


def test_images(db):
    from conftest import SEQUENCE
    rgb = fsg.read_rgb(str(SEQUENCE / "rgb" / "000000.png"))
    depth = fsg.read_depth(str(SEQUENCE / "depth" / "000000.png"))
    assert rgb.shape == (192, 256, 3) and rgb.dtype == np.uint8
    assert depth.shape == (192, 256) and depth.dtype == np.uint16 and depth.max() > 500  # millimetres


def test_iteration_reads_no_geometry_until_asked(tmp_path, cli_ingested_db):
    # A broken points blob: iterating the scene and reading rows still works,
    # because points are read only when asked; asking raises DatabaseError.
    import shutil
    import sqlite3
    path = tmp_path / "broken.fsg"
    shutil.copy(cli_ingested_db, path)
    con = sqlite3.connect(path)
    broken = con.execute("SELECT id FROM nodes WHERE geometry IS NOT NULL ORDER BY id LIMIT 1").fetchone()[0]
    con.execute("UPDATE nodes SET geometry = x'0102' WHERE id = ?", (broken,))
    con.commit()
    con.close()
    with fsg.open(str(path)) as db:
        nodes = list(db.nodes())
        assert len(nodes) > 40 and all(n.label for n in nodes)
        assert len(db.graph().nodes) == len(nodes)
        node = next(n for n in nodes if n.id == broken)
        with pytest.raises(fsg.DatabaseError) as info:
            node.points
        assert info.value.kind == "corrupt"
        assert [n for n in nodes if n.id != broken][0].points.shape[0] > 0
