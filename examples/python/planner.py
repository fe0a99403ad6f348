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
    # A gripper comes at the node along -front of its approach frame.
    print("  approach", " ".join(f"{v + 0.0:.3f}" for v in -row.approach.front), f"(from {row.approach.source})")
    for step in row.path:  # the chain that justified the answer, with each edge's affordance
        edge = f' <- {step.edge.kind} p={step.edge.posterior:.2f} "{step.edge.relation}"' if step.edge else ""
        print(f"  {step.label} #{step.id}{edge}")
