#!/usr/bin/env bash
# Every kind of bad input to oto_explore: one line on stderr that names the
# file (and key), exit code 2, and no output directory.
#   tests/cli/bad_input.sh BUILD_BIN_DIR SOURCE_DIR
set -uo pipefail
BIN="$1/oto_explore"
SRC="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0

# A valid base world (the mini world's mesh) to break one thing at a time.
cp "$SRC/worlds/mini.obj" "$T/mini.obj"
cp "$SRC/worlds/mini.route.csv" "$T/mini.route.csv"
world() {  # world FILE MESH START [EXTRA]
  cat > "$1" <<YAML
name: t
mesh: $2
start:
  position_m: $3
bounds:
  min_m: [-1, -1, -1]
  max_m: [31, 21, 4]
route: mini.route.csv
${4:-}
YAML
}
START=$(grep -A1 '^start:' "$SRC/worlds/mini.yaml" | sed -n 's/.*position_m: *//p')

expect_fail() {  # expect_fail NAME PATTERN ARGS...
  local name="$1" pattern="$2"; shift 2
  local out="$T/out-$name"
  "$BIN" "$@" --out "$out" --no-render > "$T/stdout" 2> "$T/stderr"
  local rc=$?
  local lines
  lines=$(wc -l < "$T/stderr")
  if [[ $rc -ne 2 ]]; then echo "FAIL $name: exit $rc (want 2)"; cat "$T/stderr"; fails=$((fails+1)); return; fi
  if [[ -e "$out" ]] || compgen -G "$out.partial-*" > /dev/null; then echo "FAIL $name: output left behind"; fails=$((fails+1)); return; fi
  if ! grep -q -- "$pattern" "$T/stderr"; then echo "FAIL $name: stderr lacks '$pattern':"; cat "$T/stderr"; fails=$((fails+1)); return; fi
  if [[ $lines -ne 1 ]] && ! grep -q '^usage:' "$T/stderr"; then echo "FAIL $name: $lines lines"; cat "$T/stderr"; fails=$((fails+1)); return; fi
  echo "ok   $name: $(head -1 "$T/stderr")"
}

world "$T/ok.yaml" mini.obj "$START"
"$BIN" --world "$T/ok.yaml" --out "$T/out-ok" --no-render --cache-dir "$T/cache" > /dev/null 2>&1 \
  || { echo "FAIL baseline run"; fails=$((fails+1)); }

world "$T/nomesh.yaml" absent.obj "$START"
expect_fail missing_mesh "absent.obj" --world "$T/nomesh.yaml"
printf 'v 0 0 0\nf 1 2 9 x\n\001\002' > "$T/corrupt.obj"
world "$T/corrupt.yaml" corrupt.obj "$START"
expect_fail corrupt_mesh "corrupt.obj" --world "$T/corrupt.yaml"
printf '# empty\nv 0 0 0\n' > "$T/empty.obj"
world "$T/empty.yaml" empty.obj "$START"
expect_fail empty_mesh "empty.obj" --world "$T/empty.yaml"
printf 'name: [oops\nmesh: mini.obj\n' > "$T/syntax.yaml"
expect_fail yaml_syntax "syntax.yaml" --world "$T/syntax.yaml"
world "$T/unknown.yaml" mini.obj "$START" "speed: 3"
expect_fail unknown_key "key 'speed'" --world "$T/unknown.yaml"
world "$T/type.yaml" mini.obj "[1, north, 0]"
expect_fail wrong_type "key 'start.position_m'" --world "$T/type.yaml"
world "$T/air.yaml" mini.obj "[5, 5, 2.5]"
expect_fail start_in_air "key 'start.position_m'" --world "$T/air.yaml"
world "$T/wall.yaml" mini.obj "[0, 0, 0]"
expect_fail start_in_obstacle "key 'start.position_m'" --world "$T/wall.yaml"
printf 'lidar:\n  max_range_m: -3\n' > "$T/neg.yaml"
expect_fail negative_range "key 'lidar.max_range_m'" --world "$T/ok.yaml" --config "$T/neg.yaml"
printf 'lidar:\n  channels: 0\n' > "$T/ch.yaml"
expect_fail zero_channels "key 'lidar.channels'" --world "$T/ok.yaml" --config "$T/ch.yaml"
printf 'vehicle:\n  max_speed_mps: 0\n' > "$T/speed.yaml"
expect_fail zero_speed "key 'vehicle.max_speed_mps'" --world "$T/ok.yaml" --config "$T/speed.yaml"
printf 'lidar:\n  channels: sixteen\n' > "$T/chtype.yaml"
expect_fail config_wrong_type "key 'lidar.channels'" --world "$T/ok.yaml" --config "$T/chtype.yaml"
expect_fail missing_world "absent.yaml" --world "$T/absent.yaml"
expect_fail unknown_method "unknown method" --world "$T/ok.yaml" --method teleport
printf 'x,y,z\n1,2\n' > "$T/bad_route.csv"
expect_fail bad_route "bad_route.csv" --world "$T/ok.yaml" --route "$T/bad_route.csv"

# Not bad input: a bench passes --measure-full-frontier to every method; for
# one without TARE's frontier detector it is a no-op with a one-line note.
"$BIN" --world "$T/ok.yaml" --method nbvp --measure-full-frontier --out "$T/nbvp" --no-render > /dev/null 2> "$T/stderr"
rc=$?
if [[ $rc -ne 0 || ! -f "$T/nbvp/summary.json" ]] || ! grep -q "no effect with --method nbvp" "$T/stderr"; then
  echo "FAIL full_frontier_on_nbvp: exit $rc"; cat "$T/stderr"; fails=$((fails+1))
fi

# --out never destroys what it did not write: a user's folder or file is
# refused (exit 2, one line, untouched); an earlier run needs --replace.
out_case() {  # out_case NAME PATTERN OUT [ARGS...]: exit 2, one line naming OUT
  local name="$1" pattern="$2" out="$3"; shift 3
  "$BIN" --world "$T/ok.yaml" --method route --out "$out" --no-render "$@" > /dev/null 2> "$T/stderr"
  local rc=$?
  if [[ $rc -ne 2 || $(wc -l < "$T/stderr") -ne 1 ]] || ! grep -q -- "$pattern" "$T/stderr"; then
    echo "FAIL $name: exit $rc"; cat "$T/stderr"; fails=$((fails+1))
  fi
}
mkdir -p "$T/mine" && echo precious > "$T/mine/notes.txt"
out_case out_user_folder "not the folder of an earlier run" "$T/mine" --replace
[[ "$(cat "$T/mine/notes.txt" 2> /dev/null)" == precious && $(ls "$T/mine" | wc -l) -eq 1 ]] \
  || { echo "FAIL out_user_folder: the folder was touched"; fails=$((fails+1)); }
echo precious > "$T/myfile"
out_case out_file "is not a folder" "$T/myfile" --replace
[[ "$(cat "$T/myfile")" == precious ]] || { echo "FAIL out_file: the file was touched"; fails=$((fails+1)); }
"$BIN" --world "$T/ok.yaml" --method route --out "$T/run1" --no-render > /dev/null 2>&1 || { echo "FAIL first run"; fails=$((fails+1)); }
out_case out_earlier_run "pass --replace" "$T/run1"
touch "$T/run1/marker"
"$BIN" --world "$T/ok.yaml" --method route --out "$T/run1" --no-render --replace > /dev/null 2> "$T/stderr" \
  && [[ -f "$T/run1/summary.json" && ! -e "$T/run1/marker" ]] \
  || { echo "FAIL out_replace: an earlier run is not replaced with --replace"; cat "$T/stderr"; fails=$((fails+1)); }

# The registry, as --list-methods prints it (oto_bench reads the same list).
listed=$("$BIN" --list-methods | awk '{print $1}' | tr '\n' ' ')
[[ "$listed" == "route tare oto nbvp gbp oracle nearest_frontier " ]] \
  || { echo "FAIL list_methods: '$listed'"; fails=$((fails+1)); }

[[ $fails -eq 0 ]] && echo "all bad-input cases rejected" || echo "$fails failures"
exit $((fails > 0))
