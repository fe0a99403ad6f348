#!/usr/bin/env python3
"""The RedKitchen run-level targets of issue 19 (docs/ingest.md, "RedKitchen, run level"):
for each sequence (fsg synth project with examples/redkitchen-runs-annotations.json), ingest it
and count (a) how many non-tentative nodes answer `cabinet` and `table` inside each annotated
cabinet run and the table (one node each is the target), (b) for each annotated handle, how
many rows of `handle <- door <- cabinet` lie on it (within 6 cm of its centre) and whether the
door on the row is the annotated handle's own door (the nearest annotated door to the row's
door). Boxes are compared in the scene frame (gt.json is in it). The last line gives the
per-sequence counts, in the order the sequences were given.
  scripts/redkitchen-run-targets.py FSG_BINARY SEQ_DIR...   (FSG_INGEST_CONFIG=FILE: engine settings)
"""
import json, os, subprocess, sys, tempfile

def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True, timeout=600).stdout

def centre(n):
    return [(lo + hi) / 2 for lo, hi in zip(n["box_min"], n["box_max"])]

def dist(a, b):
    return sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5

def inside(p, n, pad):
    return all(lo - pad <= x <= hi + pad for x, lo, hi in zip(p, n["box_min"], n["box_max"]))

fsg, seqs = sys.argv[1], sys.argv[2:]
one_node_seeds = {}
per_seed = {}  # per target, the node count of each sequence; "handles": handles answered right
handle_ok = handle_total = 0
for seq in seqs:
    gt = json.load(open(os.path.join(seq, "gt.json")))
    scene = gt["scenes"][0] if "scenes" in gt else gt
    nodes = {n["external_id"]: n for n in scene["nodes"]}
    with tempfile.TemporaryDirectory() as tmp:
        db = os.path.join(tmp, "g.fsg")
        config = ["--config", os.environ["FSG_INGEST_CONFIG"]] if os.environ.get("FSG_INGEST_CONFIG") else []
        run(fsg, "ingest", db, seq, "--quiet", "--scene", "rk", *config)
        def rows(q):
            return json.loads(run(fsg, "query", db, "--json", q))["rows"]
        def centroid_of(node_id):
            return json.loads(run(fsg, "show", db, str(node_id), "--json"))["centroid"]
        line = []
        for ext, label in [("cabinet-1", "cabinet"), ("cabinet-2", "cabinet"), ("table", "table")]:
            n = sum(1 for r in rows(label) if inside(r["centroid"], nodes[ext], 0.05))
            one_node_seeds.setdefault(ext, 0)
            one_node_seeds[ext] += n == 1
            per_seed.setdefault(ext, []).append(n)
            line.append(f"{ext}: {n} node(s)")
        hrows = rows("handle <- door <- cabinet")
        ok_before = handle_ok
        doors = [e for e in nodes if e.startswith("door-") and "/" not in e]
        for h in [e for e in nodes if e.endswith("/handle")]:
            hc = centre(nodes[h])
            on = [r for r in hrows if dist(r["centroid"], hc) < 0.06]
            own = h.split("/")[0]
            ok = len(on) == 1 and min(doors, key=lambda d: dist(centre(nodes[d]), centroid_of(on[0]["path"][1]["id"]))) == own
            handle_total += 1
            handle_ok += ok
        per_seed.setdefault("handles", []).append(handle_ok - ok_before)
        line.append(f"handles answered once under their own door: {handle_ok} of {handle_total} so far")
        print(os.path.basename(seq.rstrip('/')) + ": " + "; ".join(line), flush=True)
print("one node in", ", ".join(f"{k}: {v} of {len(seqs)} seeds" for k, v in one_node_seeds.items()))
print(f"handles answered exactly once under their own door: {handle_ok} of {handle_total} handle-seeds")
print("per sequence, in the order given:", "; ".join(f"{k} {' '.join(map(str, v))}" for k, v in per_seed.items()))
