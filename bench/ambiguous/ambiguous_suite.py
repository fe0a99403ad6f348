#!/usr/bin/env python3
"""The ambiguous suite of issue 21 (docs/planning.md, "The ambiguous suite").

Each case (cases.json) is a simulated scene (`fsg synth`, kind and seed) seen
only through a camera trajectory that leaves one question undecided: views of
one GT node ("focus") from a grazing angle, from far, or briefly. Per case:

  1. render the trajectory (`fsg synth` writes the scene; its own frames are
     dropped and the case's views are rendered with `fsg synth view`);
  2. ingest it; `fsg look` must call the answer undecided (else the case is
     "not ambiguous" and counts as a miss for both arms);
  3. policy arm: render `look`'s proposed view (--frames/--sweep of the case
     file: one view = one short sweep around the proposed pose), ingest the
     extended sequence as a new scene, ask again: decided (look's verdict)
     and right (every answer row is matched by `fsg eval` to one of the
     case's expected ground-truth nodes, and all of them are answered);
  4. random arm, same run: the same with `look --random SEED`'s pose (a
     feasible pose at the best pose's distance), once per seed: seeds
     random_seed .. random_seed + random_seeds - 1 (cases.json; 3 by default,
     --random-seeds N overrides), each in its own sequence copy and scene.

Every `fsg look` (both arms, and the verdicts) plans for the camera the
sequence is rendered with (`--camera`, from its manifest's intrinsics), so
the distance rule is the same for both arms and counts the frames' pixels.

    bench/ambiguous/ambiguous_suite.py FSG_BINARY WORK_DIR [--case NAME]... [--random-seeds N] [--json OUT] [--check]

Prints one line per case and both rates: the look arm's over cases, the
random arm's over case-seeds (one random view per seed per case: one seed
against one look is too small a sample to tell the arms apart by one case);
--json writes every step's result.
Every child process has a timeout.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TIMEOUT = 300  # seconds per child process


def run(cmd, expect_ok=True):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=TIMEOUT)
    if expect_ok and p.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
    return p


def gt_nodes(seq):
    with open(os.path.join(seq, "gt.json")) as f:
        scene = json.load(f)["scenes"][0]
    return {n["external_id"]: n for n in scene["nodes"]}, scene["nodes"]


def centre(n):
    return [(a + b) / 2 for a, b in zip(n["box_min"], n["box_max"])]


def case_views(case, seq):
    """The case's trajectory as (from, at, frames, sweep) around its focus node.

    angle: degrees from the focus's front (the case's horizontal "front"
    direction; 0 = head on, 90 = edge on), counter-clockwise seen from above; distance: metres, horizontal; height: camera height above the focus
    centre (metres)."""
    by_ext, _ = gt_nodes(seq)
    c = centre(by_ext[case["focus"]])
    fx, fy = case["front"]
    norm = math.hypot(fx, fy) or 1.0
    fx, fy = fx / norm, fy / norm
    out = []
    for v in case["views"]:
        a = math.radians(v["angle"])
        dx, dy = math.cos(a) * fx - math.sin(a) * fy, math.sin(a) * fx + math.cos(a) * fy
        d = v["distance"]
        pos = [c[0] + d * dx, c[1] + d * dy, c[2] + v.get("height", 0.3)]
        at = [c[0] + v.get("at_offset", [0, 0, 0])[0], c[1] + v.get("at_offset", [0, 0, 0])[1],
              c[2] + v.get("at_offset", [0, 0, 0])[2]]
        out.append((pos, at, v.get("frames", 1), v.get("sweep", 20)))
    return out


def xyz(v):
    return "%.4f,%.4f,%.4f" % tuple(v)


def render(fsg, seq, pos, at, frames, sweep):
    cmd = [fsg, "synth", "view", seq, "--from", xyz(pos), "--at", xyz(at)]
    if frames > 1:
        cmd += ["--frames", str(frames), "--sweep", str(sweep)]
    run(cmd)


def make_sequence(fsg, case, seq):
    """The scene of `fsg synth`, with only the case's views as frames."""
    if os.path.exists(seq):
        shutil.rmtree(seq)
    run([fsg, "synth", seq, "--scene", case["scene"], "--seed", str(case["seed"]), "--frames", "1",
         "--profile", case.get("profile", "realistic")])
    manifest_path = os.path.join(seq, "manifest.json")
    with open(manifest_path) as f:
        manifest = json.load(f)
    for frame in manifest["frames"]:
        for key in ("rgb", "depth", "detections"):
            if key in frame:
                os.remove(os.path.join(seq, frame[key]))
    manifest["frames"] = []
    with open(manifest_path, "w") as f:
        json.dump(manifest, f)
    for pos, at, frames, sweep in case_views(case, seq):
        render(fsg, seq, pos, at, frames, sweep)


def ingest(fsg, db, seq, scene):
    run([fsg, "ingest", db, seq, "--scene", scene, "--quiet"])


def camera_of(seq):
    """The camera the sequence's frames were rendered with, as `fsg look --camera`
    takes it ("320x240@262.5"): its manifest's intrinsics (docs/sequence-format.md),
    so that look plans for the images the proposed view will actually produce."""
    with open(os.path.join(seq, "manifest.json")) as f:
        k = json.load(f)["intrinsics"]
    if k["fx"] != k["fy"]:
        raise RuntimeError("%s: fx %r != fy %r: look plans for square pixels" % (seq, k["fx"], k["fy"]))
    return "%dx%d@%r" % (k["width"], k["height"], float(k["fx"]))


def look(fsg, db, query, scene, camera, bar=None, random_seed=None):
    """`fsg look --json` planning for `camera` (camera_of), the same for both
    arms; bar None: look's own default decision bar (docs/planning.md)."""
    cmd = [fsg, "look", db, query, "--scene", scene, "--camera", camera, "--json"]
    if bar is not None:
        cmd += ["--decided", str(bar)]
    if random_seed is not None:
        cmd += ["--random", str(random_seed)]
    return json.loads(run(cmd).stdout)


def answer(fsg, db, query, scene):
    return json.loads(run([fsg, "query", db, query, "--scene", scene, "--json"]).stdout)


def matched_truth(fsg, db, seq, scene):
    """Stored node id -> ground-truth external id, by `fsg eval`'s node match."""
    report = json.loads(run([fsg, "eval", db, "--gt", os.path.join(seq, "gt.json"), "--scene", scene, "--json"]).stdout)
    _, nodes = gt_nodes(seq)
    ext = {n["id"]: n["external_id"] for n in nodes}
    matches = report.get("with_tentative", report).get("node_matches", report["node_matches"])
    return {m["predicted"]: ext.get(m["ground_truth"]) for m in matches}


def is_right(rows, truth, expected):
    got = [truth.get(r["id"]) for r in rows]
    return bool(got) and all(g in expected for g in got) and set(got) == set(expected)


def true_answer_among_alternatives(first_answer, truth, expected):
    """Issue 21, Done-when 2: "the first answer is marked uncertain with the true
    answer among its alternatives or near-misses". The uncertainty mark is
    `look`'s verdict (undecided), checked in run_case. `first_answer` is the
    whole `fsg query --json` result: True when every expected ground-truth node
    is answered by a row that carries a reason (an uncertain row), or named by
    an alternative of a row or by a near-miss of the result."""
    offered = set()
    for row in first_answer.get("rows", []):
        if row.get("reason"):
            offered.add(row["id"])
        offered.update(alt["id"] for alt in row.get("alternatives", []))
    offered.update(miss["id"] for miss in first_answer.get("near_misses", []))
    named = {truth.get(node_id) for node_id in offered}
    return all(e in named for e in expected)


def arm(fsg, case, work, base_seq, db, first_look, random_seed):
    """One arm: render the proposed (or random) view, ingest, ask again.

    random_seed None: the policy arm (look's proposal); else the random arm
    with `look --random SEED`, in its own sequence copy and scene."""
    name = "policy" if random_seed is None else "random-%d" % random_seed
    seq = os.path.join(work, case["name"] + "-" + name)
    if os.path.exists(seq):
        shutil.rmtree(seq)
    shutil.copytree(base_seq, seq)
    camera = camera_of(seq)
    proposal = first_look if random_seed is None else look(fsg, db, case["query"], "first", camera, case.get("bar"),
                                                           random_seed)
    out = {"view": proposal.get("view")}
    if random_seed is not None:
        out["seed"] = random_seed
    if not proposal.get("view"):
        out.update(decided=False, right=False, reason=proposal.get("reason", ""))
        return out
    v = proposal["view"]
    render(fsg, seq, v["position"], v["look_at"], case["look_frames"], case["look_sweep"])
    ingest(fsg, db, seq, name)
    after = look(fsg, db, case["query"], name, camera, case.get("bar"))
    rows = answer(fsg, db, case["query"], name).get("rows", [])
    truth = matched_truth(fsg, db, seq, name)
    out.update(decided=bool(after["decided"]), answer=[truth.get(r["id"]) for r in rows],
               right=bool(after["decided"]) and is_right(rows, truth, case["expected"]),
               targets_after=after.get("targets", []))
    return out


def random_seeds(case):
    """The random arm's seeds: random_seeds consecutive seeds from random_seed."""
    first = int(case.get("random_seed", 1))
    return list(range(first, first + int(case.get("random_seeds", 1))))


def run_case(fsg, case, work):
    case_dir = os.path.join(work, case["name"])
    os.makedirs(case_dir, exist_ok=True)
    seq = os.path.join(case_dir, "seq")
    make_sequence(fsg, case, seq)
    db = os.path.join(case_dir, "case.fsg")
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(db + suffix):
            os.remove(db + suffix)
    ingest(fsg, db, seq, "first")
    camera = camera_of(seq)
    first = look(fsg, db, case["query"], "first", camera, case.get("bar"))
    first_answer = answer(fsg, db, case["query"], "first")
    first_rows = first_answer.get("rows", [])
    result = {"name": case["name"], "query": case["query"], "expected": case["expected"],
              "first": {"decided": bool(first["decided"]), "rows": first["rows"], "targets": first["targets"],
                        "used_tentative": first["used_tentative"], "reason": first["reason"]},
              "camera": camera}
    truth = matched_truth(fsg, db, seq, "first")
    result["first"]["answer"] = [truth.get(r["id"]) for r in first_rows]
    result["first"]["true_among_alternatives"] = true_answer_among_alternatives(first_answer, truth, case["expected"])
    result["ambiguous"] = not first["decided"] and bool(first["targets"])
    if not result["ambiguous"]:
        miss = {"decided": False, "right": False, "reason": "first answer not undecided"}
        result["policy"] = dict(miss)
        result["random"] = [dict(miss, seed=s) for s in random_seeds(case)]
        return result
    result["policy"] = arm(fsg, case, work, seq, db, first, None)
    result["random"] = [arm(fsg, case, work, seq, db, first, s) for s in random_seeds(case)]
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fsg")
    ap.add_argument("work")
    ap.add_argument("--case", action="append", default=[])
    ap.add_argument("--cases", default=os.path.join(HERE, "cases.json"))
    ap.add_argument("--json", default="")
    ap.add_argument("--random-seeds", type=int, default=None,
                    help="random views per case (seeds random_seed, random_seed+1, ...); "
                         "default: cases.json's random_seeds")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 unless every case ran the whole loop: no error, the first answer undecided, "
                         "and in both arms (every random seed) a view proposed, rendered, ingested and asked again")
    a = ap.parse_args()
    if a.random_seeds is not None and a.random_seeds < 1:
        sys.exit("ambiguous_suite: --random-seeds must be at least 1 (got %d)" % a.random_seeds)
    with open(a.cases) as f:
        spec = json.load(f)
    defaults = spec.get("defaults", {})
    cases = [dict(defaults, **c) for c in spec["cases"]]
    if a.random_seeds is not None:
        for c in cases:
            c["random_seeds"] = a.random_seeds
    if a.case:
        unknown = set(a.case) - {c["name"] for c in cases}
        if unknown:
            sys.exit("ambiguous_suite: no case named %s in %s" % (", ".join(sorted(unknown)), a.cases))
        cases = [c for c in cases if c["name"] in a.case]
    os.makedirs(a.work, exist_ok=True)
    results = []
    for case in cases:
        try:
            r = run_case(a.fsg, case, a.work)
        except (RuntimeError, subprocess.TimeoutExpired, KeyError, ValueError) as e:
            r = {"name": case["name"], "error": str(e), "ambiguous": False,
                 "policy": {"decided": False, "right": False},
                 "random": [{"decided": False, "right": False, "seed": s} for s in random_seeds(case)]}
        results.append(r)
        def mark(x):
            return ("decided" if x.get("decided") else "undecided") + (", right" if x.get("right") else "")
        rand_right = sum(1 for x in r["random"] if x.get("right"))
        rand_decided = sum(1 for x in r["random"] if x.get("decided"))
        print("%-26s first: %-13s look: %-17s random: %d/%d right (%d decided)%s" % (
            case["name"], "undecided" if r.get("ambiguous") else "NOT undecided", mark(r["policy"]),
            rand_right, len(r["random"]), rand_decided, ("  error: " + r["error"]) if "error" in r else ""),
            flush=True)
    n = len(results)
    policy = sum(1 for r in results if r["policy"].get("right"))
    # The random arm's rate is over case-seeds: one random view per seed per case.
    rand_views = sum(len(r["random"]) for r in results)
    rand = sum(1 for r in results for x in r["random"] if x.get("right"))
    ambiguous = sum(1 for r in results if r.get("ambiguous"))
    def offers(r):
        return r.get("ambiguous") and r.get("first", {}).get("true_among_alternatives")
    offered = sum(1 for r in results if offers(r))
    # The rate is over the cases that meet its definition: the first
    # answer undecided with the true answer among its uncertain rows,
    # alternatives or near-misses.
    policy_offered = sum(1 for r in results if offers(r) and r["policy"].get("right"))
    rand_views_offered = sum(len(r["random"]) for r in results if offers(r))
    rand_offered = sum(1 for r in results if offers(r) for x in r["random"] if x.get("right"))
    print("cases: %d, first answer undecided: %d (true answer among its uncertain rows, alternatives or near-misses: %d);"
          " decided and right after one view: look %d/%d (%.0f%%), random %d/%d case-seeds (%.0f%%);"
          " of the %d with the true answer offered: look %d/%d, random %d/%d" % (
              n, ambiguous, offered, policy, n, 100.0 * policy / max(n, 1), rand, rand_views,
              100.0 * rand / max(rand_views, 1), offered, policy_offered, offered, rand_offered, rand_views_offered))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"cases": results, "look_right": policy, "random_right": rand, "random_views": rand_views,
                       "undecided_first": ambiguous, "true_among_alternatives": offered,
                       "look_right_offered": policy_offered, "random_right_offered": rand_offered,
                       "random_views_offered": rand_views_offered, "total": n}, f, indent=2)
    if a.check:
        broken = [r["name"] for r in results
                  if "error" in r or not r.get("ambiguous")
                  or "targets_after" not in r["policy"]
                  or not r["random"] or any("targets_after" not in x for x in r["random"])]
        if broken:
            print("check failed: the loop did not run through for " + ", ".join(broken))
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
