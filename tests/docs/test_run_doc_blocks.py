#!/usr/bin/env python3
"""The docs test's own test: a rotted example must fail, and say which block
and why; wildcards, here-documents, exit codes and skips behave as documented
in docs/README.md. usage: test_run_doc_blocks.py BUILT_FSG CHECKOUT"""

import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

FSG, SOURCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
RUNNER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "run_doc_blocks.py")


def run(markdown, shared=""):
    with tempfile.TemporaryDirectory() as d:
        doc = os.path.join(d, "doc.md")
        with open(doc, "w", encoding="utf-8") as f:
            f.write(textwrap.dedent(markdown))
        p = subprocess.run([sys.executable, RUNNER, doc, "--fsg", FSG, "--source", SOURCE, "--shared", shared],
                           capture_output=True, text=True, timeout=300)
        return p.returncode, p.stdout


IMPORT = "$ fsg import k.fsg examples/kitchen-graph.json\nimported scene 'demo_kitchen': 38 nodes, 30 edges\n"


class RunDocBlocks(unittest.TestCase):
    def test_matching_transcript_passes_with_wildcards_and_here_documents(self):
        code, out = run("Text.\n\n```console doctest\n" + IMPORT + textwrap.dedent("""\
            $ fsg query k.fsg 'count knob <- "control panel"'
            5
            $ fsg scenes k.fsg
            id  name ...
            ...
            $ fsg repl k.fsg <<'EOF'
            count cap
            count lid
            EOF
            2
            1
            $ fsg query k.fsg 'count knob' --scene nope
            fsg query: no scene 'nope' ...
            [exit 1]
            ```

            ```sh doctest
            test -f k.fsg
            ```
            """))
        self.assertEqual(code, 0, out)
        self.assertIn("2 passed, 0 failed, 0 skipped", out)

    def test_wrong_output_names_the_block_the_command_and_both_outputs(self):
        code, out = run("# t\n\n```console doctest\n" + IMPORT +
                        "$ fsg query k.fsg 'count knob <- \"control panel\"'\n6\n```\n")
        self.assertEqual(code, 1, out)
        self.assertRegex(out, r"FAIL \S*/doc\.md:3 \(block 1, ```console doctest\)")
        self.assertIn("fsg query k.fsg 'count knob <- \"control panel\"'", out)
        self.assertIn("why: the output differs from the doc", out)
        self.assertIn("    | 6\n", out)
        self.assertIn("    | 5\n", out)

    def test_wrong_exit_code_fails(self):
        code, out = run("```console doctest\n$ fsg query none.fsg knob\n```\n")
        self.assertEqual(code, 1, out)
        self.assertIn("why: exit code 1, the doc expects 0", out)
        code, out = run("```console doctest\n" + IMPORT + "$ fsg scenes k.fsg\n...\n[exit 1]\n```\n")
        self.assertEqual(code, 1, out)
        self.assertIn("why: exit code 0, the doc expects 1", out)

    def test_failing_script_block_fails(self):
        code, out = run("```sh doctest\nfsg scenes missing.fsg\necho not reached\n```\n")
        self.assertEqual(code, 1, out)
        self.assertIn("why: the block exited 1 (expected 0)", out)
        self.assertNotIn("| not reached", out)

    def test_an_empty_result_does_not_match_a_row_pattern(self):
        # README's old example printed "(0 rows)": a row pattern catches that.
        code, out = run("```console doctest\n" + IMPORT +
                        "$ fsg query k.fsg 'handle <- lid'\nid  ...\n... handle ...\n...\n```\n")
        self.assertEqual(code, 1, out)
        self.assertIn("(0 rows)", out)

    def test_unknown_marking_and_stray_lines_fail(self):
        code, out = run("```console doctest needs-shred\n$ true\n```\n")
        self.assertEqual(code, 1, out)
        self.assertIn("unknown marking 'console needs-shred'", out)
        code, out = run("```console doctest\noutput before any command\n```\n")
        self.assertEqual(code, 1, out)
        self.assertIn("neither a '$ ' command nor output of one", out)

    def test_needs_shared_skips_visibly_without_the_data(self):
        code, out = run("```console doctest needs-shared\n$ ls ../shared/data\n```\n", shared="/nonexistent")
        self.assertEqual(code, 77, out)
        self.assertRegex(out, r"SKIP \S*/doc\.md:1 \(block 1, ```console doctest needs-shared\): needs \.\./shared/data")

    def test_unmarked_blocks_are_not_run_and_a_file_without_marks_fails(self):
        code, out = run("```console\n$ false\n```\n")
        self.assertEqual(code, 1, out)
        self.assertIn("no block is marked runnable", out)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
