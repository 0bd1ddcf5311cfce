#!/usr/bin/env bash
# The test robots' meshes (assets/robots/meshes/) are what tools/gen-robot-meshes writes: a
# fresh run into a temporary folder gives the committed files byte for byte. And a scene drawn
# with them (tests/scenes/mesh_arm.yaml) loads, draws and refuses a missing mesh at its key.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
python3 "$src/tools/gen-robot-meshes" "$tmp/meshes" || fail "tools/gen-robot-meshes failed"
for f in housing.stl tube.stl finger.obj wheel.dae; do
  cmp -s "$tmp/meshes/$f" "$src/assets/robots/meshes/$f" ||
    fail "assets/robots/meshes/$f differs from a fresh run of tools/gen-robot-meshes"
done
[ "$(ls "$tmp/meshes" | wc -l)" -eq "$(ls "$src/assets/robots/meshes" | wc -l)" ] ||
  fail "assets/robots/meshes/ holds files tools/gen-robot-meshes does not write"

# The mesh scene: checked, drawn as PNG and SVG.
run check check "$src/tests/scenes/mesh_arm.yaml" || fail "check mesh_arm: $(cat "$tmp/check.err")"
run png figure "$src/tests/scenes/mesh_arm.yaml" -o "$tmp/arm.png" || fail "figure PNG: $(cat "$tmp/png.err")"
run svg figure "$src/tests/scenes/mesh_arm.yaml" -o "$tmp/arm.svg" || fail "figure SVG: $(cat "$tmp/svg.err")"

# A missing mesh: file:line:col of its `file:` key, exit 2, nothing written.
sed -e "s#\.\./\.\./assets#$src/assets#" -e 's#meshes/tube.stl#meshes/no_such_tube.stl#' \
  "$src/tests/scenes/mesh_arm.yaml" >"$tmp/broken.yaml"
run broken figure "$tmp/broken.yaml" -o "$tmp/broken.png"
status=$?
[ $status -eq 2 ] || fail "a missing mesh exited $status, expected 2"
grep -q "broken.yaml:[0-9]*:[0-9]*: body 'L2' mesh '.*no_such_tube.stl': no such mesh file" "$tmp/broken.err" ||
  fail "missing mesh message: $(cat "$tmp/broken.err")"
[ ! -e "$tmp/broken.png" ] || fail "a missing mesh left broken.png behind"

[ $failures -eq 0 ]
