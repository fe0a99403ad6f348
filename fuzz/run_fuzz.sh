#!/bin/sh
# Builds the parser+binder fuzz target with clang++ -fsanitize=fuzzer,address
# (incrementally, in OUT) and runs it for SECONDS seconds over a copy of the
# checked-in corpus of malformed queries. Exit 0: no crash.
#   fuzz/run_fuzz.sh SRC_DIR OUT_DIR [SECONDS]
set -eu
src=$1; out=$2; secs=${3:-60}
cxx=${FSG_FUZZ_CXX:-clang++}
antlr_inc=$(dirname "$(find /usr/include -name antlr4-runtime.h | head -1)")
mkdir -p "$out/obj" "$out/shim"
# clang rejects one header of Debian's ANTLR 4.9 runtime (InterpreterDataReader.h,
# unused here): compile against a copy of the umbrella header without it.
grep -v InterpreterDataReader "$antlr_inc/antlr4-runtime.h" > "$out/shim/antlr4-runtime.h.new"
cmp -s "$out/shim/antlr4-runtime.h.new" "$out/shim/antlr4-runtime.h" 2>/dev/null || mv "$out/shim/antlr4-runtime.h.new" "$out/shim/antlr4-runtime.h"
rm -f "$out/shim/antlr4-runtime.h.new"
flags="-std=c++17 -O1 -g -fsanitize=fuzzer-no-link,address -I$src -I$src/grammar/generated -I$out/shim -isystem $antlr_inc -isystem /usr/include/eigen3 -w"
objs=""
for f in grammar/generated/FSGQLLexer.cpp grammar/generated/FSGQLParser.cpp grammar/generated/FSGQLVisitor.cpp \
         grammar/generated/FSGQLBaseVisitor.cpp query/ast.cpp query/errors.cpp query/parse.cpp query/label_matcher.cpp \
         query/binder.cpp query/edge_rule.cpp query/spatial.cpp query/positions.cpp query/scene_data.cpp engine/graph.cpp \
         storage/centroid_index.cpp fuzz/fuzz_query.cpp; do
  o="$out/obj/$(echo "$f" | tr / _).o"
  if [ ! -f "$o" ] || [ "$src/$f" -nt "$o" ] || [ -n "$(find "$src/query" "$src/grammar" -name '*.h' -newer "$o" | head -1)" ]; then
    $cxx $flags -c "$src/$f" -o "$o"
  fi
  objs="$objs $o"
done
$cxx -fsanitize=fuzzer,address $objs -lantlr4-runtime -o "$out/fuzz_query"
rm -rf "$out/corpus" && cp -r "$src/fuzz/corpus" "$out/corpus"
# -timeout: one input may not take over 5 s; -rss_limit_mb bounds memory.
"$out/fuzz_query" "$out/corpus" -max_total_time="$secs" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
  -dict="$src/fuzz/fsgql.dict" 2>&1 | tail -25
