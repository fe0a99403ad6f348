#!/usr/bin/env python3
"""Writes tests/query/golden/handmade-graph.json: the hand-made graph of the
grouping and label-matching goldens (handmade_grouping.fsgq, handmade_labels.fsgq).

Room frame: metres, z up; the furniture stands against the north wall (y = 2)
and faces south (front = -y); the reference view looks north (+y), so the
viewer's right is +x. No cameras: fronts come from part children, else the
reference view. Re-run after editing:
    python3 tests/query/golden/make_handmade_graph.py
"""
import json, os

nodes, edges = [], []

def node(label, role, lo, hi, ext):
    nid = len(nodes) + 1
    nodes.append({"id": nid, "external_id": ext, "role": role, "label": label, "score": 0.9,
                  "centroid": [round((a + b) / 2, 4) for a, b in zip(lo, hi)],
                  "box_min": lo, "box_max": hi, "point_count": 0, "observation_count": 0,
                  "first_frame": -1, "last_frame": -1, "status": "active"})
    return nid

def edge(child, parent, relation, p=0.9, kind="part"):
    edges.append({"child": child, "parent": parent, "kind": kind, "relation": relation,
                  "posterior": p, "log_odds": 3.0, "decision": 2.9, "status": "confirmed"})

# A dresser (x 0..1): a wide top drawer with two knobs 4 cm apart in the middle
# (x 0.48, 0.52), under it 2 columns x 3 rows of drawers, knobs at x 0.30 and
# 0.70: knob columns 40 cm apart, the top pair between them.
dr = node("chest of drawers / dresser", "object", [0.0, 2.0, 0.0], [1.0, 2.5, 1.2], "dresser")
top = node("drawer", "carrier", [0.02, 1.98, 0.92], [0.98, 2.0, 1.18], "dresser-top")
edge(top, dr, "pull to open or close a drawer")
for k, x in enumerate([0.48, 0.52]):
    edge(node("knob", "unit", [x - 0.015, 1.95, 1.035], [x + 0.015, 1.98, 1.065], f"dresser-top-k{k}"), top,
         "pull to open or close", p=0.8)
for c, x in enumerate([0.30, 0.70]):
    for r, z in enumerate([0.75, 0.45, 0.15]):
        d = node("drawer", "carrier", [x - 0.18, 1.98, z - 0.13], [x + 0.18, 2.0, z + 0.13], f"dresser-d{c}{r}")
        edge(d, dr, "pull to open or close a drawer")
        edge(node("knob", "unit", [x - 0.015, 1.95, z - 0.015], [x + 0.015, 1.98, z + 0.015], f"dresser-k{c}{r}"), d,
             "pull to open or close", p=0.8)

# A cabinet (x 1.5..2.1) with four stacked drawers that touch (26 cm each,
# z 0..1.04), a bar handle centred on each.
cab = node("cabinet", "object", [1.5, 2.0, 0.0], [2.1, 2.5, 1.04], "cabinet")
for r in range(4):
    z0 = round(1.04 - 0.26 * (r + 1), 2)
    d = node("drawer", "carrier", [1.52, 1.98, z0], [2.08, 2.0, round(z0 + 0.26, 2)], f"cabinet-d{r}")
    edge(d, cab, "pull to open or close a drawer", p=0.95 - 0.05 * r)
    edge(node("handle", "unit", [1.72, 1.95, round(z0 + 0.12, 2)], [1.88, 1.98, round(z0 + 0.14, 2)], f"cabinet-h{r}"),
         d, "pull to open or close")

# An oven (x 2.5..3.1): a control panel with three knobs, and a door labelled
# just "door" with a handle.
oven = node("oven", "object", [2.5, 2.0, 0.0], [3.1, 2.6, 0.9], "oven")
panel = node("control panel", "carrier", [2.52, 1.98, 0.78], [3.08, 2.0, 0.88], "oven-panel")
edge(panel, oven, "adjust the oven")
for k in range(3):
    x = 2.65 + 0.15 * k
    edge(node("knob", "unit", [round(x - 0.02, 2), 1.95, 0.81], [round(x + 0.02, 2), 1.98, 0.85], f"oven-k{k}"), panel,
         "rotate to adjust the setting", p=0.85)
door = node("door", "carrier", [2.52, 1.98, 0.05], [3.08, 2.0, 0.7], "oven-door")
edge(door, oven, "pull to open or close")
edge(node("handle", "unit", [2.6, 1.94, 0.62], [3.0, 1.97, 0.66], "oven-door-h"), door, "pull to open or close")

# A kitchen cabinet (x 3.5..4.5) with two "cabinet door"s, each with a "door handle".
kc = node("kitchen cabinet", "object", [3.5, 2.0, 0.0], [4.5, 2.6, 0.9], "kitchen-cabinet")
for i, (x0, x1) in enumerate([(3.52, 3.99), (4.01, 4.48)]):
    cd = node("cabinet door", "carrier", [x0, 1.98, 0.05], [x1, 2.0, 0.85], f"kitchen-cabinet-door{i}")
    edge(cd, kc, "pull to open or close")
    hx = x1 - 0.05 if i == 0 else x0 + 0.03
    edge(node("door handle", "unit", [round(hx, 2), 1.95, 0.5], [round(hx + 0.02, 2), 1.98, 0.7],
              f"kitchen-cabinet-door{i}-h"), cd, "pull to open or close")

# On the worktop by the wall (z 0.9): a kettle and a pot, each with a lid
# centred on it and a knob on the lid; a closet beside the cabinet.
for name, x in (("kettle", 0.3), ("pot", 0.8)):
    o = node(name, "object", [x - 0.1, 1.0, 0.9], [x + 0.1, 1.2, 1.1], name)
    lid = node("lid", "carrier", [x - 0.08, 1.02, 1.1], [x + 0.08, 1.18, 1.12], f"{name}-lid")
    edge(lid, o, "lift to open")
    edge(node("knob", "unit", [x - 0.02, 1.08, 1.12], [x + 0.02, 1.12, 1.15], f"{name}-lid-k"), lid, "lift to open",
         p=0.75)
node("closet", "object", [5.0, 2.0, 0.0], [5.8, 2.6, 2.0], "closet")

doc = {"format": "fsg-graph", "version": 1, "scenes": [{
    "name": "handmade", "up": [0, 0, 1], "source": "hand-made test graph (tests/query/golden/make_handmade_graph.py)",
    "config": "", "reference_view": {"kind": "direction", "direction": [0, 1, 0]},
    "nodes": nodes, "edges": edges, "candidates": [], "candidate_history": [], "observations": []}]}
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "handmade-graph.json")
with open(out, "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
print(f"wrote {out}: {len(nodes)} nodes, {len(edges)} edges")
