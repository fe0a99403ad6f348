"""The README's two Python examples run and print what they promise."""
import json
import os
import re
import subprocess
import sys

from conftest import CHILD_TIMEOUT_SECONDS, SEQUENCE, SOURCE, cli

EXAMPLES = SOURCE / "examples" / "python"


def run(script, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)], capture_output=True, text=True,
                       env=os.environ, stdin=subprocess.DEVNULL, timeout=CHILD_TIMEOUT_SECONDS)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_planner_prints_the_grasp_target(kitchen_graph_db):
    out = run("planner.py", kitchen_graph_db)
    # The same target as the C++ planner example (tests/query.cmake, QueryPlannerExample).
    assert out == ('query: handle <- drawer[2 from top][leftmost] <- ="cabinet" near kettle\n'
                   "grasp handle #5 (cab-1-h01)  confidence 0.722\n"
                   "  centroid 0.300 1.365 0.470\n"
                   "  approach 0.000 1.000 0.000 (from face of its parent drawer #4)\n"
                   '  handle #5 <- part p=0.85 "pull to open or close"\n'
                   '  drawer #4 <- part p=0.85 "pull to open or close a drawer"\n'
                   "  cabinet #1\n")


def test_planner_reports_no_target(kitchen_graph_db):
    out = run("planner.py", kitchen_graph_db, "unicorn <- drawer")
    assert out.startswith("query: unicorn <- drawer\nno grasp target: ")


def test_online_ingest_loop(tmp_path, cli_ingested_db):
    db = tmp_path / "online.fsg"
    out = run("online_ingest.py", db, SEQUENCE)
    progress = re.findall(r"^frame (\d+): (\d+) detections, (\d+) nodes, (\d+) handles stored$", out, re.M)
    assert [int(p[0]) for p in progress] == [7, 15, 23]
    stored = [int(p[3]) for p in progress]
    assert stored[0] > 0 and stored == sorted(stored)  # committed batches are visible while ingesting
    final = re.search(r"^scene 'kitchen-s3': (\d+) nodes; (\d+) handles on cabinet drawers$", out, re.M)
    assert final, out
    stats = json.loads(cli("stats", cli_ingested_db, "--json").stdout)
    assert int(final.group(1)) == stats["scenes"][0]["nodes"]["total"]
    assert int(final.group(2)) == int(cli("query", cli_ingested_db, "count handle <- drawer <- cabinet").stdout)
    # The loop's graph is the CLI's (batches of 4 frames instead of 20 change only when commits happen).
    assert cli("export", db, "--geometry").stdout == cli("export", cli_ingested_db, "--geometry").stdout


def test_readme_shows_what_the_planner_prints(kitchen_graph_db):
    readme = (SOURCE / "README.md").read_text()
    section = readme.split("## Python\n", 1)[1].split("\n## ", 1)[0]
    command = "$ PYTHONPATH=build/python /usr/bin/python3 examples/python/planner.py kitchen.fsg\n"
    assert command in section
    shown = section.split(command, 1)[1].split("```", 1)[0]
    assert shown == run("planner.py", kitchen_graph_db)
    assert "examples/python/online_ingest.py live.fsg" in section
