#!/usr/bin/python3
"""Writes the seed paper's reference outputs (HHOpenFunGraph) from a simulated
fsg sequence, for fsg's tests. The repository of that pipeline ships no output
files, so this writes them in exactly its schemas (file names, keys, dtypes,
shapes; docs/interchange.md lists each):

  frontend SEQ RUN [--schema 1|2|3] [--inference-only] [--key-prefix P] [--key-suffix S]
           [--sequence-root DIR]
      A front-end run folder as its save_frame2d_result writes it: RUN/frames/
      <frame_key>.json (a Frame2DResult) + <frame_key>.npz (boxes, scores,
      masks and their _raw / _inference variants), run_config.json naming SEQ.
      --schema 1 and 2 write the older files its loader still reads (v1: no
      schema_version, no inference fields, NPZ with boxes/scores/masks only;
      v2: inference fields but no local_relations_final). --inference-only
      writes masks only at half resolution (masks_inference, downsample 2).
      --key-prefix and --key-suffix wrap the frame keys, --sequence-root names another folder
      in run_config.json (the 7-Scenes copy below).

  seven-scenes SEQ OUT DETS
      The same frames in the 7-Scenes layout (frame-XXXXXX.color.png, .depth.png,
      .pose.txt, camera-intrinsics.txt, gravity-direction.txt) and their
      fsg-detections files in DETS/frame-XXXXXX.json (for --detections DETS).

  map SEQ MAP_DIR [--defect KIND] [--string-nodes]
      A map folder as save_map and the functional graph step write it:
      map_nodes.json, map_nodes.npz, final_hierarchical_graph.json and
      remote_relation_graph.json, from SEQ's ground-truth graph (gt.json),
      points sampled on a grid inside each box, plus one remote edge (knob ->
      oven) when the ground truth has none. --defect writes one malformed
      file: wrong-dtype, offsets-mismatch, unknown-edge-type, dangling-node.

Runs with Debian's /usr/bin/python3 and python3-numpy only.
"""
import argparse
import hashlib
import json
import os
import sys

import numpy as np

ROLE_LETTER = {"object": "O", "carrier": "C", "unit": "U"}


def read_json(path):
    with open(path, "r", encoding="utf-8") as f:
        return json.load(f)


def write_json(path, payload):
    # As the reference's write_json_atomic: UTF-8, indent 2, trailing newline.
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(payload, f, ensure_ascii=False, indent=2)
        f.write("\n")


def decode_rle(mask, height, width):
    """COCO RLE (uncompressed counts, column-major) -> bool (H, W)."""
    size = mask["size"]
    if list(size) != [height, width]:
        raise SystemExit(f"mask size {size} is not {height}x{width}")
    counts = mask["counts"]
    if isinstance(counts, str):
        raise SystemExit("compressed RLE masks are not supported by this fixture generator")
    flat = np.zeros(height * width, dtype=bool)
    pos, value = 0, False
    for run in counts:
        if value:
            flat[pos:pos + run] = True
        pos += run
        value = not value
    return flat.reshape((width, height)).T


def box_containment(parent, child):
    """Share of the child box inside the parent box (the reference's 'contain')."""
    x0, y0 = max(parent[0], child[0]), max(parent[1], child[1])
    x1, y1 = min(parent[2], child[2]), min(parent[3], child[3])
    inter = max(0.0, x1 - x0) * max(0.0, y1 - y0)
    area = max(1e-9, (child[2] - child[0]) * (child[3] - child[1]))
    return float(inter / area)


def frontend(args):
    seq = os.path.abspath(args.seq)
    run = os.path.abspath(args.run)
    manifest = read_json(os.path.join(seq, "manifest.json"))
    width, height = manifest["intrinsics"]["width"], manifest["intrinsics"]["height"]
    root = os.path.abspath(args.sequence_root) if args.sequence_root else seq
    write_json(os.path.join(run, "run_config.json"), {
        "data": {"dataset": "fsg-sequence", "dataset_root": os.path.relpath(root, run)},
        "frontend_commit": "fixture",
    })
    write_json(os.path.join(run, "global_atlas.json"), {"objects": [], "remote_relation_candidates": []})
    for index, frame in enumerate(manifest["frames"]):
        if "detections" not in frame:
            continue
        dets = read_json(os.path.join(seq, frame["detections"]))
        detections, masks, index_of = [], [], {}
        for i, d in enumerate(dets.get("detections", [])):
            role = d.get("role")
            if role is None:
                raise SystemExit(f"frame {frame['id']}: detection {d['id']} has no role (the reference needs O/C/U)")
            letter = ROLE_LETTER.get(str(role).lower(), str(role).upper())
            index_of[str(d["id"])] = i
            detections.append({"det_id": i, "label": d["label"], "role": letter, "score": d["score"],
                               "box_xyxy": [float(v) for v in d["box"]]})
            masks.append(decode_rle(d["mask"], height, width))
        relations = []
        for e in dets.get("edge_scores", []):
            p, c = index_of[str(e["parent"])], index_of[str(e["child"])]
            edge_type = detections[p]["role"] + "-" + detections[c]["role"]
            if edge_type not in ("O-C", "C-U", "O-U"):
                raise SystemExit(f"frame {frame['id']}: edge score {e} joins {edge_type}")
            relations.append({
                "edge_type": edge_type, "parent_det_id": p, "child_det_id": c,
                "parent_role": edge_type[0], "child_role": edge_type[2],
                "contain": box_containment(detections[p]["box_xyxy"], detections[c]["box_xyxy"]),
                # fsg reads the mask containment as the pair's s_2D (docs/interchange.md).
                "mask_contain": e["score"],
                "pass_threshold": True, "selected": True,
                "relation_text": f"{detections[c]['label']} of the {detections[p]['label']}",
                "source_stage": "after_cov",
            })
        n = len(detections)
        boxes = np.asarray([d["box_xyxy"] for d in detections], dtype=np.float32).reshape(n, 4)
        scores = np.asarray([d["score"] for d in detections], dtype=np.float32).reshape(n)
        masks_raw = np.stack(masks, axis=0) if masks else np.zeros((0, height, width), dtype=bool)
        key = args.key_prefix + frame["id"] + args.key_suffix
        debug_edges = [{"type": r["edge_type"], "parent_idx": r["parent_det_id"], "child_idx": r["child_det_id"],
                        "parent_label": detections[r["parent_det_id"]]["label"],
                        "child_label": detections[r["child_det_id"]]["label"],
                        "contain": r["contain"], "mask_contain": r["mask_contain"], "pass_thr": True,
                        "selected": True, "relation": r["relation_text"]} for r in relations]
        result = {
            "schema_version": args.schema, "frame_idx": index, "frame_key": key,
            "image_path": os.path.join(seq, frame["rgb"]), "image_height": height, "image_width": width,
            "scene_type": "kitchen", "scene_locked": True, "tags_en": sorted({d["label"] for d in detections}),
            "tags_zh": [], "frame_result": {}, "graph_frame_result": {},
            "detections": detections, "local_relations": relations,
            "label_to_role": {d["label"]: d["role"] for d in detections},
            "u_to_allowed_parents": {}, "c_to_allowed_parents": {},
            "local_rel_debug": {"local_rel": {"raw": {"edges": debug_edges}, "after_cov": {"edges": debug_edges}}},
            "remote_rel_2d": {}, "timing_ms": {"total": 1.0}, "warnings": [],
        }
        half_h, half_w = (height + 1) // 2, (width + 1) // 2
        inference = args.schema >= 2 or args.inference_only
        if inference:
            inf_h, inf_w = (half_h, half_w) if args.inference_only else (height, width)
            result.update({
                "inference_image_height": inf_h, "inference_image_width": inf_w,
                "image_transform": {"raw_height": height, "raw_width": width, "resized_height": height,
                                    "resized_width": width, "crop_left": 0, "crop_top": 0, "crop_width": width,
                                    "crop_height": height, "downsample": 2 if args.inference_only else 1,
                                    "inference_height": inf_h, "inference_width": inf_w},
                "coordinate_space": "raw",
            })
            for d in detections:
                d["box_xyxy_inference"] = [v / 2 for v in d["box_xyxy"]] if args.inference_only else d["box_xyxy"]
        if args.schema == 3:
            result["local_relations_final"] = relations
            result["local_relation_candidates_raw"] = [dict(r, source_stage="raw") for r in relations]
            result["relation_diagnostics"] = {"num_raw_candidates": len(relations),
                                              "num_final_relations": len(relations)}
        if args.schema == 1:
            del result["schema_version"]  # the reference reads a missing version as 1
        write_json(os.path.join(run, "frames", key + ".json"), result)
        npz = os.path.join(run, "frames", key + ".npz")
        if args.inference_only:
            masks_inf = masks_raw[:, ::2, ::2]
            np.savez_compressed(npz, boxes_inference=boxes / 2, scores=scores, masks_inference=masks_inf)
        elif args.schema == 1:
            np.savez_compressed(npz, boxes=boxes, scores=scores, masks=masks_raw)
        else:
            np.savez_compressed(npz, boxes=boxes, boxes_raw=boxes, boxes_inference=boxes, scores=scores,
                                masks=masks_raw, masks_raw=masks_raw, masks_inference=masks_raw)


def seven_scenes(args):
    """Copies SEQ's frames into the 7-Scenes layout (images are copied byte for byte)."""
    import shutil
    seq, out, dets = (os.path.abspath(p) for p in (args.seq, args.out, args.dets))
    manifest = read_json(os.path.join(seq, "manifest.json"))
    if float(manifest["depth_scale"]) != 1000.0:
        raise SystemExit("7-Scenes depth is in millimetres: the sequence's depth_scale must be 1000")
    k = manifest["intrinsics"]
    os.makedirs(out, exist_ok=True)
    os.makedirs(dets, exist_ok=True)
    np.savetxt(os.path.join(out, "camera-intrinsics.txt"),
               np.array([[k["fx"], 0, k["cx"]], [0, k["fy"], k["cy"]], [0, 0, 1]], dtype=float))
    np.savetxt(os.path.join(out, "gravity-direction.txt"), -np.asarray(manifest["up"], dtype=float)[None, :])
    for frame in manifest["frames"]:
        stem = os.path.join(out, "frame-" + frame["id"])
        shutil.copyfile(os.path.join(seq, frame["rgb"]), stem + ".color.png")
        shutil.copyfile(os.path.join(seq, frame["depth"]), stem + ".depth.png")
        np.savetxt(stem + ".pose.txt", np.asarray(frame["camera_to_world"], dtype=float))
        if "detections" in frame:
            d = read_json(os.path.join(seq, frame["detections"]))
            d["frame"] = "frame-" + frame["id"]
            write_json(os.path.join(dets, "frame-" + frame["id"] + ".json"), d)


def label_feature(label, dim=16):
    """A deterministic unit vector per label (a stand-in for a CLIP feature)."""
    seed = int.from_bytes(hashlib.sha256(label.encode()).digest()[:4], "little")
    v = np.random.default_rng(seed).normal(size=dim)
    return v / np.linalg.norm(v)


def grid_points(lo, hi, k=3):
    axes = [np.linspace(lo[a], hi[a], k) for a in range(3)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def map_folder(args):
    seq = os.path.abspath(args.seq)
    out = os.path.abspath(args.map)
    gt = read_json(os.path.join(seq, "gt.json"))["scenes"][0]
    node_id = {n["id"]: f"node_{n['id']:04d}" for n in gt["nodes"]}
    role_of = {n["id"]: ROLE_LETTER[n["role"]] for n in gt["nodes"]}
    label_of = {n["id"]: n["label"] for n in gt["nodes"]}
    nodes, pts, cols, feats, cents, mins, maxs = [], [], [], [], [], [], []
    # One track that never became a graph node: in map_nodes, not in the final graph.
    extra = {"id": 0, "role": "object", "label": "clutter", "box_min": [9, 9, 0], "box_max": [9.2, 9.2, 0.2]}
    node_id[0], role_of[0], label_of[0] = "node_rejected", "O", "clutter"
    ordered = sorted([*gt["nodes"], extra], key=lambda n: node_id[n["id"]])
    for n in ordered:
        lo, hi = np.asarray(n["box_min"], float), np.asarray(n["box_max"], float)
        p = grid_points(lo, hi)
        rgb = {"O": [200, 60, 60], "C": [60, 200, 60], "U": [60, 60, 200]}[role_of[n["id"]]]
        pts.append(p)
        cols.append(np.tile(np.asarray(rgb, float), (len(p), 1)))
        feats.append(label_feature(n["label"]))
        cents.append(n.get("centroid", list((lo + hi) / 2)))
        mins.append(lo)
        maxs.append(hi)
        nodes.append({
            "node_id": node_id[n["id"]], "role": role_of[n["id"]], "label_votes": {n["label"]: 3.0},
            "top_label": n["label"], "centroid_world": list(map(float, cents[-1])),
            "bbox_min_world": list(map(float, lo)), "bbox_max_world": list(map(float, hi)),
            "bbox_diag_world": float(np.linalg.norm(hi - lo)), "semantic_weight_sum": 3.0, "obs_count": 3,
            "first_seen_frame": 0, "last_seen_frame": 2, "observed_frames": [0, 1, 2],
            "observation_ids": [f"{k}:{n['id']}" for k in range(3)], "last_box_xyxy": [0, 0, 10, 10],
            "last_frame_key": "000002", "state": "stable" if n["id"] else "rejected",
            "graph_eligible": bool(n["id"]), "graph_node_confidence": 0.9 if n["id"] else 0.0,
            "graph_eligibility_reason": "stable" if n["id"] else "rejected",
        })
    offsets = np.cumsum([0] + [len(p) for p in pts]).astype(np.int64)
    arrays = dict(
        point_offsets=offsets,
        points_world=np.concatenate(pts).astype(np.float32),
        colors_rgb=np.concatenate(cols).astype(np.float32),
        appearance_hist=np.full((len(ordered), 8), 1 / np.sqrt(8), dtype=np.float32),
        semantic_features=np.stack(feats).astype(np.float32),
        centroids=np.asarray(cents, dtype=np.float32),
        bbox_min=np.asarray(mins, dtype=np.float32),
        bbox_max=np.asarray(maxs, dtype=np.float32),
    )
    if args.defect == "wrong-dtype":
        arrays["point_offsets"] = offsets.astype(np.float64)
    if args.defect == "offsets-mismatch":
        arrays["point_offsets"] = np.concatenate([offsets[:-1], [offsets[-1] + 5]]).astype(np.int64)
    write_json(os.path.join(out, "map_nodes.json"),
               {"nodes": nodes, "node_ids": [x["node_id"] for x in nodes]})
    np.savez_compressed(os.path.join(out, "map_nodes.npz"), **arrays)

    local, remote = [], []
    for e in gt["edges"]:
        c, p = e["child"], e["parent"]
        rec = {"parent_node_id": node_id[p], "child_node_id": node_id[c], "parent_role": role_of[p],
               "child_role": role_of[c], "parent_label": label_of[p], "child_label": label_of[c],
               "relation_text": e.get("relation", ""), "status": "confirmed", "provisional": False}
        if e.get("kind", "part") == "remote":
            rec.update({"edge_type": "remote", "source": "llm_remote_prior_3d_current_best", "remote_score": 0.8,
                        "observed_remote_count": 1})
            remote.append(rec)
            continue
        rec["edge_type"] = role_of[p] + "-" + role_of[c]
        if rec["edge_type"] == "C-U":
            rec.update({"hierarchy_score": 0.85, "surface_distance_m": 0.01, "cprior_source": "atlas"})
        else:
            rec.update({"posterior": 0.9, "log_odds": 2.5, "lambda_score": 2.39, "support_count": 3})
        rec["graph_stage"] = "final_hierarchical_graph"
        rec["functional_status"] = "complete" if rec["relation_text"].strip() else "pending"
        local.append(rec)
    if not remote:
        # The simulated kitchen has no remote relation; the reference's LLM atlas
        # proposes some (a knob turns the oven on), so the fixture has one.
        knob = next(n for n in gt["nodes"] if "knob" in n["label"])
        oven = next(n for n in gt["nodes"] if "oven" in n["label"])
        remote.append({"parent_node_id": node_id[oven["id"]], "child_node_id": node_id[knob["id"]],
                       "edge_type": "remote", "parent_role": role_of[oven["id"]], "child_role": role_of[knob["id"]],
                       "parent_label": oven["label"], "child_label": knob["label"],
                       "relation_text": "turn on or turn off", "source": "llm_remote_prior_3d_current_best",
                       "status": "provisional", "provisional": True, "remote_score": 0.8,
                       "observed_remote_count": 0})
    if args.defect == "unknown-edge-type":
        local[0]["edge_type"] = "O-X"
    if args.defect == "dangling-node":
        local[0]["child_node_id"] = "node_9999"
    graph_nodes = [x for x in nodes if x["graph_eligible"]]
    listed = ([x["node_id"] for x in graph_nodes] if args.string_nodes else
              [{"node_id": x["node_id"], "role": x["role"], "label": x["top_label"],
                "centroid_world": x["centroid_world"], "display_centroid_world": x["centroid_world"]}
               for x in graph_nodes])
    stage_meta = {"graph_complete": True, "is_final_graph": True}
    write_json(os.path.join(out, "final_hierarchical_graph.json"),
               {"graph_stage": "final_hierarchical_graph", "nodes": listed, "edges": local + remote, **stage_meta})
    write_json(os.path.join(out, "remote_relation_graph.json"),
               {"graph_stage": "remote_relation_graph", "nodes": listed, "edges": remote})


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    f = sub.add_parser("frontend")
    f.add_argument("seq")
    f.add_argument("run")
    f.add_argument("--schema", type=int, choices=(1, 2, 3), default=3)
    f.add_argument("--inference-only", action="store_true")
    f.add_argument("--key-prefix", default="")
    f.add_argument("--key-suffix", default="")
    f.add_argument("--sequence-root")
    z = sub.add_parser("seven-scenes")
    z.add_argument("seq")
    z.add_argument("out")
    z.add_argument("dets")
    m = sub.add_parser("map")
    m.add_argument("seq")
    m.add_argument("map")
    m.add_argument("--defect", choices=("wrong-dtype", "offsets-mismatch", "unknown-edge-type", "dangling-node"))
    m.add_argument("--string-nodes", action="store_true")
    args = ap.parse_args()
    {"frontend": frontend, "map": map_folder, "seven-scenes": seven_scenes}[args.what](args)


if __name__ == "__main__":
    sys.exit(main())
