#!/usr/bin/env python3
# Writes examples/redkitchen-runs-annotations.json (python3 make_redkitchen_runs.py [IN] [OUT]):
# the RedKitchen annotation as SceneFun3D and FunGraph3D annotate kitchens, one cabinet per
# run of doors with all its doors, derived from the per-door annotation
# (examples/redkitchen-annotations.json, made by make_redkitchen_annotations.py): each run's
# cabinet is the union of its per-door cabinet boxes along the run's own axes (the boxes of a
# run share their axes); doors, handles, the table, the cup and the mug are kept as they are.
import json, sys
here = __file__.rsplit("/", 1)[0] if "/" in __file__ else "."
src = sys.argv[1] if len(sys.argv) > 1 else here + "/redkitchen-annotations.json"
dst = sys.argv[2] if len(sys.argv) > 2 else here + "/redkitchen-runs-annotations.json"
a = json.load(open(src))
def dot(u, v): return sum(x * y for x, y in zip(u, v))
runs = {}  # run name -> per-door cabinet boxes
for b in a["boxes"]:
    if b["label"] == "cabinet":
        runs.setdefault(b["id"][:-1], []).append(b)  # cabinet-1a -> cabinet-1
out = []
for name, cabs in sorted(runs.items()):
    axes = cabs[0]["axes"]
    assert all(c["axes"] == axes for c in cabs), name + ": the boxes of a run share their axes"
    lo = [min(dot(c["center"], axes[k]) - c["half_extents"][k] for c in cabs) for k in range(3)]
    hi = [max(dot(c["center"], axes[k]) + c["half_extents"][k] for c in cabs) for k in range(3)]
    mid = [(l + h) / 2 for l, h in zip(lo, hi)]
    center = [sum(mid[k] * axes[k][i] for k in range(3)) for i in range(3)]
    out.append({"id": name, "label": "cabinet", "role": "object", "parent": None, "relation": "",
                "center": [round(x, 4) for x in center], "half_extents": [round((h - l) / 2, 4) for l, h in zip(lo, hi)],
                "axes": axes})
for b in a["boxes"]:
    if b["label"] == "cabinet":
        continue
    b = dict(b)
    if b["label"] == "door":
        b["parent"] = b["parent"][:-1]  # the run's cabinet
    out.append(b)
a["boxes"] = out
a["scene"] = a["scene"] + "-runs"
a["comment"] = ("7-Scenes RedKitchen (depth-camera world frame, metres), annotated per run: the two runs of base "
                "cabinets as one cabinet each with all its doors (4 and 3, each with a bar handle), the table, a mug "
                "and a cup. Derived by examples/make_redkitchen_runs.py from redkitchen-annotations.json.")
with open(dst, "w") as f:
    json.dump(a, f, indent=1)
    f.write("\n")
print("wrote", dst, len(out), "boxes")
