#!/usr/bin/env python3
"""Runs the shell blocks of one Markdown file that are marked runnable, and
compares their output where the file shows it. The marking convention is in
docs/README.md ("Docs that run"); in short:

  ```console doctest          $ lines are commands; the lines after one are its
  $ fsg scenes k.fsg          output (stdout and stderr as a terminal shows them);
  id  name ...                "..." alone on a line matches any lines, inside a
  ```                         line any text; "[exit N]" ends an expected failure.

  ```sh doctest               the whole block runs as one bash script
  fsg init k.fsg              (set -euo pipefail); it must exit 0.
  ```

Add "needs-shared" to the info string when a block reads ../shared; it is
skipped (and says so) when that folder is absent.

The blocks of one file run in order in one fresh folder that holds links to the
checkout's examples/, data/, docs/ and scripts/, `build/cli/fsg` and `fsg` (on
PATH) for the fresh build, and ../shared for the real data when there is one.
Every command runs on a pseudo-terminal, so the output interleaves as a reader
at a terminal sees it.

usage: run_doc_blocks.py DOC.md --fsg BUILT_FSG --source CHECKOUT [--shared DIR]
exit: 0 all passed (some may be skipped), 1 a block failed, 77 all were skipped.
"""

import argparse
import os
import pty
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time

KNOWN_WORDS = {"doctest", "needs-shared"}
COMMAND_TIMEOUT = 600  # seconds; a hung command fails the block


class Block:
    def __init__(self, line, lang, words, lines):
        self.line = line  # line number of the opening fence
        self.lang = lang
        self.words = words
        self.lines = lines

    def name(self, doc, index):
        return "%s:%d (block %d, ```%s %s)" % (doc, self.line, index, self.lang, " ".join(self.words))


def read_blocks(path):
    """Fenced blocks whose info string has the word "doctest"."""
    blocks, current = [], None
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if current is None:
                m = re.match(r"^```(\S*)\s*(.*)$", line)
                if m and m.group(1):
                    words = m.group(2).split()
                    current = Block(number, m.group(1), words, []) if "doctest" in words else Block(number, "", [], None)
                elif m:
                    current = Block(number, "", [], None)
            elif line.strip() == "```":
                if current.lines is not None:
                    blocks.append(current)
                current = None
            elif current.lines is not None:
                current.lines.append(line)
    return blocks


def parse_console(lines):
    """[(command, expected output lines or None, expected exit code)]."""
    steps, i = [], 0
    while i < len(lines):
        line = lines[i]
        if not line.startswith("$ "):
            raise ValueError("line %d of the block is neither a '$ ' command nor output of one: %r" % (i + 1, line))
        command = [line[2:]]
        i += 1
        while command[-1].endswith("\\") and i < len(lines):  # continued command line
            command.append(lines[i])
            i += 1
        here = re.search(r"<<-?\s*'?(\w+)'?", "\n".join(command))
        if here:  # a here-document is part of the command
            while i < len(lines):
                command.append(lines[i])
                i += 1
                if command[-1].strip() == here.group(1):
                    break
        expected = []
        while i < len(lines) and not lines[i].startswith("$ "):
            expected.append(lines[i])
            i += 1
        code = 0
        if expected and re.fullmatch(r"\[exit (\d+)\]", expected[-1].strip()):
            code = int(re.fullmatch(r"\[exit (\d+)\]", expected[-1].strip()).group(1))
            expected = expected[:-1]
        steps.append(("\n".join(command), expected, code))
    return steps


def run_on_terminal(command, cwd, env):
    """Runs `command` with bash on a pseudo-terminal; (exit code, output)."""
    master, slave = pty.openpty()
    proc = subprocess.Popen(["bash", "-c", command], cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=slave,
                            stderr=slave, start_new_session=True)
    os.close(slave)
    chunks, deadline = [], time.monotonic() + COMMAND_TIMEOUT
    while True:
        ready, _, _ = select.select([master], [], [], 1.0)
        if ready:
            try:
                data = os.read(master, 65536)
            except OSError:  # EIO: the terminal's last writer is gone
                data = b""
            if not data:
                break
            chunks.append(data)
        elif proc.poll() is not None:
            continue  # drain what is left, until EIO
        if time.monotonic() > deadline:
            proc.kill()
            chunks.append(b"\n[killed after %d s]\n" % COMMAND_TIMEOUT)
            break
    code = proc.wait()
    os.close(master)
    text = b"".join(chunks).decode("utf-8", "replace").replace("\r\n", "\n")
    return code, text


def normalised(text):
    lines = [l.rstrip() for l in text.split("\n")]
    while lines and not lines[-1]:
        lines.pop()
    return lines


def matches(expected, actual):
    """`...` alone on a line: any lines (also none); inside a line: any text."""
    pattern = ""
    for line in expected:
        if line.strip() == "...":
            pattern += r"(?:[^\n]*\n)*?"
        else:
            pattern += ".*?".join(re.escape(part) for part in line.rstrip().split("...")) + r"\n"
    return re.fullmatch(pattern, "\n".join(actual) + "\n" if actual else "", re.DOTALL) is not None


def report(name, why, command=None, expected=None, actual=None):
    print("FAIL %s" % name)
    if command is not None:
        print("  command:\n    " + command.replace("\n", "\n    "))
    print("  why: " + why)
    if expected is not None:
        print("  expected output (from the doc):")
        for l in expected or ["(none)"]:
            print("    | " + l)
    if actual is not None:
        print("  actual output:")
        for l in actual or ["(none)"]:
            print("    | " + l)


def make_sandbox(args):
    root = tempfile.mkdtemp(prefix="fsg-doctest-")
    work = os.path.join(root, "work")
    os.makedirs(os.path.join(work, "build", "cli"))
    for d in ("examples", "data", "docs", "scripts"):
        os.symlink(os.path.join(args.source, d), os.path.join(work, d))
    os.symlink(args.fsg, os.path.join(work, "build", "cli", "fsg"))
    bindir = os.path.join(root, "bin")
    os.makedirs(bindir)
    os.symlink(args.fsg, os.path.join(bindir, "fsg"))
    if args.shared:
        os.symlink(args.shared, os.path.join(root, "shared"))
    env = dict(os.environ)
    env.update({"PATH": bindir + os.pathsep + env.get("PATH", ""), "HOME": root, "FSG_HISTORY": "",
                "TERM": "dumb", "COLUMNS": "100", "LC_ALL": "C.UTF-8"})
    return root, work, env


def main():
    p = argparse.ArgumentParser()
    p.add_argument("doc")
    p.add_argument("--fsg", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--shared", default="")
    args = p.parse_args()
    args.fsg, args.source = os.path.abspath(args.fsg), os.path.abspath(args.source)
    args.shared = os.path.abspath(args.shared) if args.shared else ""
    if args.shared and not os.path.isdir(os.path.join(args.shared, "data")):
        args.shared = ""
    doc = os.path.relpath(os.path.abspath(args.doc), args.source)
    if doc.startswith(".."):  # not a page of this checkout: its full path
        doc = os.path.abspath(args.doc)
    blocks = read_blocks(args.doc)
    if not blocks:
        print("FAIL %s: no block is marked runnable (```console doctest / ```sh doctest)" % doc)
        return 1
    root, work, env = make_sandbox(args)
    failed = skipped = passed = 0
    try:
        for index, block in enumerate(blocks, 1):
            name = block.name(doc, index)
            unknown = [w for w in block.words if w not in KNOWN_WORDS]
            if unknown or block.lang not in ("console", "sh"):
                report(name, "unknown marking %r (known: ```console or ```sh with %s)" %
                       (" ".join([block.lang] + unknown), ", ".join(sorted(KNOWN_WORDS))))
                failed += 1
                continue
            if "needs-shared" in block.words and not args.shared:
                print("SKIP %s: needs ../shared/data, which is absent" % name)
                skipped += 1
                continue
            if block.lang == "sh":
                script = "set -euo pipefail\n" + "\n".join(block.lines)
                code, out = run_on_terminal(script, work, env)
                if code != 0:
                    report(name, "the block exited %d (expected 0)" % code, "\n".join(block.lines), None, normalised(out))
                    failed += 1
                else:
                    passed += 1
                continue
            try:
                steps = parse_console(block.lines)
            except ValueError as e:
                report(name, str(e))
                failed += 1
                continue
            ok = True
            for command, expected, want in steps:
                code, out = run_on_terminal(command, work, env)
                actual = normalised(out)
                if code != want:
                    report(name, "exit code %d, the doc expects %d" % (code, want), command, expected, actual)
                    ok = False
                    break
                if expected and not matches(expected, actual):
                    report(name, "the output differs from the doc", command, expected, actual)
                    ok = False
                    break
            if ok:
                passed += 1
                print("ok   %s: %d command(s)" % (name, len(steps)))
            else:
                failed += 1
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print("%s: %d passed, %d failed, %d skipped" % (doc, passed, failed, skipped))
    if failed:
        return 1
    return 77 if skipped and not passed else 0


if __name__ == "__main__":
    sys.exit(main())
