#!/usr/bin/env python3
"""Writes examples/kitchen-graph.json: a small hand-made functional scene graph.

Room frame: metres, z up, the furniture stands against the north wall (y ~ 2)
and faces south (front = -y); a person in front of it faces north, so their
right is +x. The reference view looks along +y (north).

Contents: a cabinet with drawers in two columns (each drawer with a handle),
an oven with a control panel of 5 knobs in a row and a door with a handle, a
kitchen cabinet with two doors, a table with a kettle (handle; lid with knob),
a wall switch that controls the ceiling light (remote edge).
Re-run after editing: python3 examples/make_kitchen_graph.py
"""
import json, os

nodes, edges = [], []

def node(label, role, lo, hi, ext=None):
    nid = len(nodes) + 1
    nodes.append({"id": nid, "external_id": ext or "", "role": role, "label": label, "score": 0.9,
                  "centroid": [round((a + b) / 2, 4) for a, b in zip(lo, hi)],
                  "box_min": lo, "box_max": hi, "point_count": 0, "observation_count": 0,
                  "first_frame": -1, "last_frame": -1, "status": "active"})
    return nid

def edge(child, parent, relation, kind="part", p=0.95):
    edges.append({"child": child, "parent": parent, "kind": kind, "relation": relation,
                  "posterior": p, "log_odds": 3.0, "decision": 2.9, "status": "confirmed"})

# Cabinet: 2 columns x 3 drawers, each with a bar handle on its front face (y = 1.38).
cab = node("cabinet", "object", [0.0, 1.4, 0.0], [1.2, 2.0, 0.9], "cab-1")
for col, (x0, x1) in enumerate([(0.02, 0.58), (0.62, 1.18)]):
    for row, (z0, z1) in enumerate([(0.62, 0.88), (0.34, 0.60), (0.06, 0.32)]):
        d = node("drawer", "carrier", [x0, 1.38, z0], [x1, 1.42, z1], f"cab-1-d{col}{row}")
        edge(d, cab, "pull to open or close a drawer", p=0.9 - 0.05 * row)
        xm, zm = (x0 + x1) / 2, (z0 + z1) / 2
        h = node("handle", "unit", [round(xm - 0.08, 3), 1.35, round(zm - 0.01, 3)],
                 [round(xm + 0.08, 3), 1.38, round(zm + 0.01, 3)], f"cab-1-h{col}{row}")
        edge(h, d, "pull to open or close", p=0.85)

# Oven: control panel with 5 knobs in a row, a door with a handle.
oven = node("oven", "object", [1.4, 1.4, 0.0], [2.0, 2.0, 0.9], "oven-1")
panel = node("control panel", "carrier", [1.42, 1.38, 0.78], [1.98, 1.42, 0.88], "oven-1-panel")
edge(panel, oven, "adjust the oven")
for k in range(5):
    x = 1.5 + 0.1 * k
    kn = node("knob", "unit", [round(x - 0.02, 3), 1.35, 0.81], [round(x + 0.02, 3), 1.38, 0.85], f"oven-1-k{k}")
    edge(kn, panel, "rotate to adjust the setting", p=0.8)
door = node("oven door", "carrier", [1.42, 1.38, 0.05], [1.98, 1.42, 0.7], "oven-1-door")
edge(door, oven, "pull to open or close")
oh = node("handle", "unit", [1.5, 1.33, 0.62], [1.9, 1.36, 0.66], "oven-1-h")
edge(oh, door, "pull to open or close")

# Kitchen cabinet further east: two doors, a handle on each near the junction.
kc = node("kitchen cabinet", "object", [3.0, 1.4, 0.0], [4.0, 2.0, 0.9], "kc-1")
for i, (x0, x1) in enumerate([(3.02, 3.49), (3.51, 3.98)]):
    dr = node("cabinet door", "carrier", [x0, 1.38, 0.05], [x1, 1.42, 0.85], f"kc-1-door{i}")
    edge(dr, kc, "pull to open or close")
    hx = x1 - 0.05 if i == 0 else x0 + 0.03
    hd = node("door handle", "unit", [round(hx, 3), 1.35, 0.5], [round(hx + 0.02, 3), 1.38, 0.7], f"kc-1-h{i}")
    edge(hd, dr, "pull to open or close", p=0.7)

# Table with a kettle (handle; lid with knob) and two bottles.
table = node("table", "object", [0.0, 0.5, 0.0], [1.0, 1.1, 0.75], "table-1")
kettle = node("kettle", "object", [0.2, 0.8, 0.75], [0.4, 1.0, 0.97], "kettle-1")
edge(node("handle", "unit", [0.4, 0.86, 0.8], [0.44, 0.94, 0.92], "kettle-1-h"), kettle, "lift and pour")
lid = node("lid", "carrier", [0.24, 0.84, 0.95], [0.36, 0.96, 0.97], "kettle-1-lid")
edge(lid, kettle, "lift to open")
edge(node("knob", "unit", [0.28, 0.88, 0.97], [0.32, 0.92, 1.0], "kettle-1-lid-k"), lid, "lift to open", p=0.75)
for i, x in enumerate([0.6, 0.7]):
    b = node("bottle", "object", [x, 0.7, 0.75], [x + 0.06, 0.76, 1.0], f"bottle-{i}")
    edge(node("cap", "unit", [x + 0.01, 0.71, 1.0], [x + 0.05, 0.75, 1.03], f"bottle-{i}-cap"), b, "rotate to open or close")

# Ceiling light and the wall switch that controls it (a remote edge).
light = node("ceiling light", "object", [1.0, 0.8, 2.4], [1.4, 1.2, 2.5], "light-1")
sw = node("light switch", "unit", [-0.05, 0.2, 1.2], [0.0, 0.3, 1.3], "switch-1")
edge(sw, light, "control, turn on or turn off", kind="remote", p=0.9)

doc = {"format": "fsg-graph", "version": 1, "scenes": [{
    "name": "demo_kitchen", "up": [0, 0, 1], "source": "hand-made example (examples/make_kitchen_graph.py)",
    "config": "", "reference_view": {"kind": "direction", "direction": [0, 1, 0]},
    "nodes": nodes, "edges": edges, "candidates": [], "candidate_history": [], "observations": []}]}
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "kitchen-graph.json")
with open(out, "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
print(f"wrote {out}: {len(nodes)} nodes, {len(edges)} edges")
