#!/bin/sh
# Regenerates grammar/generated/ (the C++ parser) from grammar/FSGQL.g4 with
# Debian's antlr4 tool (4.7.2) and records the grammar's SHA-256 beside the
# output; the test `grammar_hash` fails when the two disagree. The build itself
# never runs Java: the generated code is checked in.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root/grammar"
command -v antlr4 >/dev/null || { echo "antlr4 not found (apt-get install antlr4)" >&2; exit 1; }
rm -rf generated.tmp
antlr4 -Dlanguage=Cpp -visitor -no-listener -package fsgql -o generated.tmp FSGQL.g4
# Keep only the C++ sources (the .interp/.tokens files are tool by-products).
mkdir -p generated
rm -f generated/*.cpp generated/*.h
cp generated.tmp/*.cpp generated.tmp/*.h generated/
rm -rf generated.tmp
sha256sum FSGQL.g4 | cut -d' ' -f1 > generated/FSGQL.g4.sha256
echo "regenerated grammar/generated from FSGQL.g4 ($(cat generated/FSGQL.g4.sha256))"
