"""Online ingest from Python: feed a recorded sequence frame by frame, as a ROS
node feeds camera frames with its detector's output, and ask the growing graph
a question between frames.

    PYTHONPATH=build/python python3 examples/python/online_ingest.py OUT.fsg [SEQUENCE]

SEQUENCE defaults to the bundled examples/kitchen-sequence (docs/sequence-format.md).
"""
import json
import pathlib
import sys

import numpy as np

import fsg


def frames(seq):
    """The keyword arguments of IngestSession.feed for each frame of an fsg-sequence folder."""
    manifest = json.loads((seq / "manifest.json").read_text())
    for index, f in enumerate(manifest["frames"]):
        dets = json.loads((seq / f["detections"]).read_text()) if "detections" in f else {}
        yield dict(index=index, rgb=fsg.read_rgb(str(seq / f["rgb"])), depth=fsg.read_depth(str(seq / f["depth"])),
                   pose=np.array(f["camera_to_world"]), detections=dets.get("detections", []),
                   edge_scores=dets.get("edge_scores"), timestamp=f["timestamp"], frame_id=f["id"])


def ingest(db, seq, **session_options):
    """Ingests the sequence folder `seq` into a new scene of `db`; returns the scene name."""
    manifest = json.loads((seq / "manifest.json").read_text())
    scene = manifest.get("name", seq.name)
    interactability = str(seq / manifest["interactability"]) if "interactability" in manifest else None
    session = fsg.IngestSession(db, manifest["intrinsics"], manifest.get("up", [0, 0, 1]), scene=scene,
                                depth_scale=manifest["depth_scale"], interactability=interactability,
                                source=str(seq), **session_options)
    for frame in frames(seq):
        report = session.feed(**frame)
        # The store holds every committed batch: ask it now (a scene not committed yet
        # does not exist, and querying it raises, as db.nodes does).
        if frame["index"] % 8 == 7 and session.scene_id:
            handles = db.query("count handle <<- *", scene=scene).count
            print(f"frame {frame['index']}: {report['detections']} detections, {session.node_count} nodes, "
                  f"{handles} handles stored")
    session.finish()
    return scene


if __name__ == "__main__":
    db = fsg.open(sys.argv[1], readonly=False, create=True)
    seq = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else pathlib.Path(__file__).parents[1] / "kitchen-sequence"
    scene = ingest(db, seq, batch_frames=4)
    result = db.query("handle <- drawer <- cabinet", scene=scene)
    print(f"scene '{scene}': {len(list(db.nodes(scene)))} nodes; {result.count} handles on cabinet drawers")
    for row in result:
        print(f"  {row.label} #{row.id} at", " ".join(f"{v:.3f}" for v in row.centroid), f"confidence {row.confidence:.3f}")
