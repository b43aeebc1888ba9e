#!/usr/bin/env bash
# The generator is deterministic and the committed worlds are exactly what it
# writes with the recorded seed; bad arguments exit 2.
#   tests/cli/worldgen.sh BUILD_BIN_DIR SOURCE_DIR
set -euo pipefail
BIN="$1/oto_worldgen"
SRC="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$BIN" --world all --seed 1 --out "$T/a" > /dev/null
"$BIN" --world all --seed 1 --out "$T/b" > /dev/null
for f in "$T"/a/*; do
  name=$(basename "$f")
  cmp "$f" "$T/b/$name" || { echo "FAIL: $name differs between two runs"; exit 1; }
  cmp "$f" "$SRC/worlds/$name" || { echo "FAIL: committed worlds/$name is not the generator's output"; exit 1; }
done
"$BIN" --world maze --seed 2 --out "$T/c" > /dev/null
if cmp -s "$T/a/maze.obj" "$T/c/maze.obj"; then echo "FAIL: seed 2 gave the same maze"; exit 1; fi
set +e
"$BIN" --world moon --seed 1 --out "$T/d" 2> /dev/null; rc1=$?
"$BIN" --world maze --seed minus --out "$T/d" 2> /dev/null; rc2=$?
set -e
[[ $rc1 -eq 2 && $rc2 -eq 2 ]] || { echo "FAIL: bad arguments gave exit $rc1 / $rc2 (want 2)"; exit 1; }
echo "worldgen deterministic; committed worlds match seed 1; variants differ; bad arguments rejected"
