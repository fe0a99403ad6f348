#!/usr/bin/env python3
# Writes examples/redkitchen-annotations.json (python3 make_redkitchen_annotations.py OUT):
# the boxes of the RedKitchen base cabinets from points measured by back-projecting the
# registered depth of frames 100, 140, 660, 700, 740 and 760 (`fsg synth project` writes
# them; docs/simulator.md, "Writing an annotation file"). Two runs of red base cabinets,
# each door with a bar handle centred under its top edge; one cabinet per door.
import json, math
def dot(a,b): return sum(x*y for x,y in zip(a,b))
def add(*vs): return tuple(sum(v[i] for v in vs) for i in range(3))
def sc(k,v): return tuple(k*x for x in v)
def nz(v): n=math.sqrt(dot(v,v)); return sc(1/n,v)
def cross(a,b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
# The measuring frame (world coordinates of its axes): X along the sink run, Y its normal
# (into the room), Z up, corrected so that door tops are level (the gravity file is a few
# degrees off here).
X=(-0.9970963338770432, -0.048161804422967226, -0.05898594378056565)
Y=(0.030787612765199646, 0.45350796075008215, -0.8907202997779505)
Z=(0.06964929195031572, -0.8899499818141611, -0.45070833806331323)
def world(p): return add(sc(p[0],X), sc(p[1],Y), sc(p[2],Z))
def frame_axes(e1, e2, e3): return [world(e1), world(e2), world(e3)]
boxes=[]
def box(id, label, role, parent, relation, axes, c_local, half):
    # c_local: centre in the run frame (coordinates along the run's axes, in the measuring frame)
    center = add(*[sc(c_local[i], axes[i]) for i in range(3)])
    boxes.append({"id": id, "label": label, "role": role, "parent": parent, "relation": relation,
                  "center": [round(x, 4) for x in center], "half_extents": [round(h, 4) for h in half],
                  "axes": [[round(x, 4) for x in a] for a in axes]})
rel = "pull to open or close"
# Run 1 (under the sink): along X, doors face +Y at Y = -2.88, tops at Z = -0.76,
# bottoms at -1.39; the plinth and floor below, the counter top at -0.72.
ax1 = frame_axes((1,0,0),(0,1,0),(0,0,1))
run1 = [("a", 1.37, 1.80, 1.56), ("b", 0.933, 1.37, 1.135), ("c", 0.49, 0.933, 0.705), ("d", 0.03, 0.49, 0.23)]
for name, x0, x1, hx in run1:
    c = f"cabinet-1{name}"; d = f"door-1{name}"
    box(c, "cabinet", "object", None, "", ax1, ((x0+x1)/2, -2.91-0.27, (-1.60-0.72)/2), ((x1-x0)/2, 0.27, (1.60-0.72)/2))
    box(d, "door", "carrier", c, rel, ax1, ((x0+x1)/2, -2.885, (-1.39-0.76)/2), ((x1-x0)/2-0.003, 0.025, (1.39-0.76)/2))
    box(d + "/handle", "handle", "unit", d, rel, ax1, (hx, -2.8675, -0.80), (0.10, 0.0225, 0.025))
# Run 2 (by the window): from the corner (X 1.83, Y -2.86) towards the room's end (Y -1.20),
# doors facing -X; measured on the faces: X' = 1.757 at Y -1.40, 1.831 at -2.70, handle
# heights -0.80 .. -0.86 along it, so the run's own axes:
e1 = nz((-0.057, 0.998, 0.046))                 # along the run, towards the room's end (right-handed with e2, e3)
e3 = nz(add((0,0,1), sc(-e1[2], e1)))            # up, perpendicular to it
e2 = cross(e3, e1)                               # the door normal, into the room (-X)
assert e2[0] < 0
ax2 = frame_axes(e1, e2, e3)
def local2(p):  # measuring-frame point -> run-2 coordinates
    return (dot(p,e1), dot(p,e2), dot(p,e3))
face = local2((1.79, -2.0, -0.80))               # a point on the door faces by a handle
s = lambda y: local2((1.757 + (1.831-1.757)*(y+1.40)/(-1.30), y, -0.80))[0]
handles2 = [("a", -1.35, -1.57), ("b", -1.80, -2.19), ("c", -2.44, -2.74)]
hs = [(s(a)+s(b))/2 for _, a, b in handles2]
bounds = [s(-1.20), (hs[0]+hs[1])/2, (hs[1]+hs[2])/2, s(-2.86)]
for k, (name, a, b) in enumerate(handles2):
    s0, s1 = sorted((bounds[k], bounds[k+1]))
    c = f"cabinet-2{name}"; d = f"door-2{name}"
    top = face[2] + 0.04
    box(c, "cabinet", "object", None, "", ax2, ((s0+s1)/2, face[1]-0.025-0.27, top + 0.04 - (0.88)/2), ((s1-s0)/2, 0.27, 0.88/2))
    box(d, "door", "carrier", c, rel, ax2, ((s0+s1)/2, face[1]-0.005, top - 0.315), ((s1-s0)/2-0.003, 0.025, 0.315))
    box(d + "/handle", "handle", "unit", d, rel, ax2, ((s(a)+s(b))/2, face[1]+0.0125, face[2]), (abs(s(b)-s(a))/2, 0.0225, 0.025))
# The table top (fitted to its real extent, 2.2 x 0.95 m, so the mug's end is on it),
# the mug standing on it, and a cup, measured on frame-000600.
boxes.append({"id": "table", "label": "table", "role": "object", "parent": None, "relation": "",
              "center": [0.1151, 0.0386, 1.7583], "half_extents": [1.1000, 0.4750, 0.0220],
              "axes": [[0.9999, 0.0138, -0.0090], [0.0142, -0.4490, 0.8934], [0.0083, -0.8934, -0.4491]]})
boxes.append({"id": "mug", "label": "mug", "role": "object", "parent": None, "relation": "",
              "center": [0.2670, -0.0615, 1.8134], "half_extents": [0.0500, 0.0500, 0.0435],
              "axes": [[0.9999, 0.0140, -0.0089], [0.0140, -0.4264, 0.9044], [0.0089, -0.9044, -0.4265]]})
boxes.append({"id": "cup", "label": "cup", "role": "object", "parent": None, "relation": "",
              "center": [-0.7276, -0.1454, 1.9530], "half_extents": [0.0612, 0.0451, 0.0492],
              "axes": [[-0.9995, 0.0101, -0.0293], [0.0307, 0.4650, -0.8848], [0.0047, -0.8853, -0.4650]]})
out = {"format": "fsg-annotations", "version": 1, "scene": "redkitchen",
       "comment": "7-Scenes RedKitchen (depth-camera world frame, metres): the two runs of base cabinets (7 doors, each with a bar handle, one cabinet per door), the table, a mug and a cup. Positions measured by back-projecting the depth of frames 100, 140, 660, 700, 740 and 760 (docs/simulator.md).",
       "boxes": boxes}
import sys
with open(sys.argv[1] if len(sys.argv) > 1 else 'redkitchen-annotations.json', 'w') as f:
    f.write('{\n  "format": "fsg-annotations", "version": 1, "scene": "redkitchen",\n')
    f.write('  "comment": ' + json.dumps(out["comment"]) + ',\n  "boxes": [\n')
    f.write(',\n'.join('    ' + json.dumps(b) for b in boxes) + '\n  ]\n}\n')
print(len(boxes), 'boxes')
