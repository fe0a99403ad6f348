"""fsg.to_networkx (issue 24, item 12): a whole graph and a query result as
networkx.MultiDiGraph, checked against the store's own lists and the CLI's
JSON; a clear ImportError when networkx is missing."""
import subprocess
import sys

import pytest

import fsg
from conftest import CHILD_TIMEOUT_SECONDS, cli_json

nx = pytest.importorskip("networkx", reason="python3-networkx is not installed (scripts/install-deps.sh)")

QUERY = "handle <- drawer[top] <- cabinet"


@pytest.fixture(scope="module")
def db(cli_ingested_db):
    with fsg.open(str(cli_ingested_db)) as handle:
        yield handle


def test_a_graph_becomes_a_multidigraph_with_every_node_and_edge(db):
    graph = db.graph()
    g = fsg.to_networkx(graph)
    assert isinstance(g, nx.MultiDiGraph)
    assert g.graph == {"scene": graph.scene.name, "scene_id": graph.scene.id, "up": tuple(graph.scene.up)}
    assert sorted(g.nodes) == sorted(n.id for n in graph.nodes)
    for n in graph.nodes:
        expected = n.to_dict()
        del expected["id"]
        assert g.nodes[n.id] == expected
    assert g.number_of_edges() == len(graph.edges) > 10
    for e in graph.edges:
        # parent -> child, keyed by kind
        assert g.edges[e.parent_id, e.child_id, e.kind] == {
            "id": e.id, "child": e.child_id, "parent": e.parent_id, "kind": e.kind, "relation": e.relation,
            "posterior": e.posterior, "log_odds": e.log_odds, "decision": e.decision, "status": e.status}


def test_descendants_of_an_object_are_its_parts(db):
    graph = db.graph()
    g = fsg.to_networkx(graph)
    parts = nx.subgraph_view(g, filter_edge=lambda u, v, k: k == "part")
    children = {}
    for e in graph.edges:
        if e.kind == "part":
            children.setdefault(e.parent_id, set()).add(e.child_id)
    obj = max(children, key=lambda p: len(children[p]))
    assert set(parts.successors(obj)) == children[obj]
    below, frontier = set(), set(children[obj])
    while frontier:  # the store's edges walked by hand
        below |= frontier
        frontier = {c for p in frontier for c in children.get(p, ())} - below
    assert nx.descendants(parts, obj) == below


def test_a_result_becomes_its_rows_paths(db, cli_ingested_db):
    result = db.query(QUERY)
    expected = cli_json(cli_ingested_db, QUERY)
    g = fsg.to_networkx(result)
    assert g.graph == {"scene": expected["scene"], "count": expected["count"]}
    answers = {r["id"] for r in expected["rows"]}
    steps = {s["id"]: s for r in expected["rows"] for s in r["path"]}
    assert set(g.nodes) == set(steps) and answers <= set(steps)
    for row in expected["rows"]:
        attrs = dict(g.nodes[row["id"]])
        assert attrs.pop("answer") is True
        assert attrs == {k: v for k, v in row.items() if k not in ("id", "path")}
    for i, s in steps.items():
        if i not in answers:
            assert g.nodes[i] == {"external_id": s["external_id"], "label": s["label"], "role": s["role"],
                                  "answer": False}
    edges = set()
    for row in expected["rows"]:
        path = row["path"]
        for s, nxt in zip(path, path[1:]):
            child, parent = (nxt["id"], s["id"]) if s["edge"]["arrow"] == "->" else (s["id"], nxt["id"])
            edges.add((parent, child, s["edge"]["kind"]))
            assert g.edges[parent, child, s["edge"]["kind"]] == {
                "child": child, "parent": parent, "kind": s["edge"]["kind"], "relation": s["edge"]["relation"],
                "posterior": s["edge"]["posterior"]}
    assert set(g.edges(keys=True)) == edges and len(edges) >= 2
    # A path of the graph: the cabinet reaches each answer through part edges.
    for row in expected["rows"]:
        assert nx.has_path(g, row["path"][-1]["id"], row["id"])


def test_an_empty_result_is_an_empty_graph(db):
    g = fsg.to_networkx(db.query("count drawer"))
    assert g.number_of_nodes() == 0 and g.graph["count"] == db.query("count drawer").count > 0


def test_without_networkx_the_error_says_what_to_install(cli_ingested_db):
    # A child interpreter where `import networkx` fails, as on a machine without the package.
    script = (
        "import sys; sys.modules['networkx'] = None\n"
        "import fsg\n"
        f"db = fsg.open({str(cli_ingested_db)!r})\n"
        "try:\n"
        "    fsg.to_networkx(db.graph())\n"
        "except ImportError as e:\n"
        "    print(e)\n")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True,
                         timeout=CHILD_TIMEOUT_SECONDS).stdout
    assert out == "fsg.to_networkx needs the networkx package (Debian: apt-get install python3-networkx)\n"


def test_other_arguments_are_a_type_error(db):
    with pytest.raises(TypeError, match="to_networkx"):
        fsg.to_networkx(db)
