"""A tiny planner: ask the scene graph which handle to grasp, print grasp targets
with their approach direction (the same answers as examples/planner/main.cpp).

    PYTHONPATH=build/python python3 examples/python/planner.py DB ["QUERY"]
"""
import sys

import fsg

query = sys.argv[2] if len(sys.argv) > 2 else 'handle <- drawer[2 from top][leftmost] <- ="cabinet" near kettle'
db = fsg.open(sys.argv[1])
result = db.query(query)
print("query:", query)
if not result:
    print("no grasp target:", result.note)
for row in result:
    print(f"grasp {row.label} #{row.id} ({row.external_id})  confidence {row.confidence:.3f}")
    print("  centroid", " ".join(f"{v:.3f}" for v in row.centroid))
    # Approach along -front of the carrier (next on the path); a front that is only a guess
    # ("scene centroid") gives way to the next node's, e.g. the drawer's cabinet.
    frames = [(step.label, db.frame(step.id)) for step in row.path[1:]] or [(row.label, db.frame(row.id))]
    label, frame = next(((l, f) for l, f in frames if f.source != "scene centroid"), frames[0])
    print("  approach", " ".join(f"{v + 0.0:.3f}" for v in -frame.front), f"(front of the {label}, from {frame.source})")
