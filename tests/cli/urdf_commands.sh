#!/usr/bin/env bash
# URDF robots on the command line (docs/urdf.md): a URDF file is a scene for check, eval, figure
# and render; --package-path finds package:// meshes (a missing one names the link and the
# places looked in, exit 2, nothing written); the notes of ignored elements and the warning of
# a motion beyond a limit go to stderr once. $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
robots="$src/assets/robots"

# check and eval of the four test robots, straight from their URDF files.
for robot in ur5 diff_drive gripper stage; do
  run check "check" "$robots/$robot.urdf" || fail "check $robot.urdf: $(cat "$tmp/check.err")"
  grep -q "^$robot.urdf: ok" "$tmp/check.out" || grep -q ": ok" "$tmp/check.out" ||
    fail "check $robot.urdf: no ok line: $(head -3 "$tmp/check.out")"
  [ ! -s "$tmp/check.err" ] || fail "check $robot.urdf printed on stderr: $(cat "$tmp/check.err")"
  run eval eval "$robots/$robot.urdf" --time 0 --json || fail "eval $robot.urdf: $(cat "$tmp/eval.err")"
  python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$tmp/eval.out" ||
    fail "eval $robot.urdf --json is not JSON"
done
# The UR5's coordinates are its joints' names; the tool flange at the default pose lies where the
# DH parameters put it: x = a2 + a3 = -0.81725, y = -(d4 + d6) = -0.19145, z = d1 - d5 = -0.005491.
run eval eval "$robots/ur5.urdf" --time 0 --json || fail "eval ur5: $(cat "$tmp/eval.err")"
python3 - "$tmp/eval.out" <<'PY' || fail "eval ur5.urdf: the tool flange is not at the DH position"
import json, sys
d = json.load(open(sys.argv[1]))
text = json.dumps(d)
for name in ("shoulder_pan_joint", "wrist_3_joint"):
    assert name in text, name
frames = d["frames"]
tool = frames["tool0"] if isinstance(frames, dict) else [f for f in frames if f["name"] == "tool0"][0]
p = tool["position"]
expect = (-0.81725, -0.19145, 0.089159 - 0.09465)
assert all(abs(a - b) < 1e-12 for a, b in zip(p, expect)), p
PY

# A figure of a URDF file: a PNG of the robot.
run fig figure "$robots/ur5.urdf" -o "$tmp/ur5.png" || fail "figure ur5.urdf: $(cat "$tmp/fig.err")"
[ -s "$tmp/ur5.png" ] || fail "figure ur5.urdf wrote no PNG"

# Ignored elements are noted once on stderr, never an error.
cat >"$tmp/noted.urdf" <<'XML'
<robot name="noted">
  <link name="base"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <link name="arm"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    <dynamics damping="0.1"/></joint>
  <gazebo reference="base"/>
</robot>
XML
run noted check "$tmp/noted.urdf" || fail "check noted.urdf: $(cat "$tmp/noted.err")"
[ "$(grep -c 'note: <collision> (2 in the file)' "$tmp/noted.err")" -eq 1 ] ||
  fail "the collisions are not noted once: $(cat "$tmp/noted.err")"
grep -q "noted.urdf:6: note: <gazebo>" "$tmp/noted.err" || fail "gazebo not noted: $(cat "$tmp/noted.err")"
grep -q "noted.urdf:5: note: <dynamics>" "$tmp/noted.err" || fail "dynamics not noted: $(cat "$tmp/noted.err")"

# A motion beyond a joint's limit: a warning at the motion, the command still succeeds.
cat >"$tmp/stage.yaml" <<EOF2
time: {start: 0, end: 2}
robot:
  urdf: $robots/stage.urdf
  motion:
    x_joint: "0.2*t"
EOF2
run limit check "$tmp/stage.yaml" || fail "check stage.yaml: $(cat "$tmp/limit.err")"
grep -q "stage.yaml:5:14: warning: joint 'x_joint' reaches .* beyond its upper limit 0.3" "$tmp/limit.err" ||
  fail "no limit warning: $(cat "$tmp/limit.err")"

# package:// meshes: found through --package-path, else a located error and nothing written; a
# file that is not a mesh is an error at its <visual>.
mkdir -p "$tmp/ws/src/arm/meshes"
echo "<package><name>arm</name></package>" >"$tmp/ws/src/arm/package.xml"
cp "$src/assets/robots/meshes/housing.stl" "$tmp/ws/src/arm/meshes/base.stl"
cat >"$tmp/arm.urdf" <<'XML'
<robot name="arm">
  <link name="base">
    <visual><geometry><mesh filename="package://arm/meshes/base.stl"/></geometry></visual>
  </link>
</robot>
XML
run mesh check "$tmp/arm.urdf" --package-path "$tmp/ws" || fail "check arm.urdf --package-path: $(cat "$tmp/mesh.err")"
ROS_PACKAGE_PATH="$tmp/ws" run mesh_ros check "$tmp/arm.urdf" ||
  fail "check arm.urdf with ROS_PACKAGE_PATH: $(cat "$tmp/mesh_ros.err")"
run missing figure "$tmp/arm.urdf" --package-path "$tmp/nothing" -o "$tmp/arm.png"
[ $? -eq 2 ] || fail "a missing mesh: exit status not 2"
grep -q "arm.urdf:3:1: the mesh 'package://arm/meshes/base.stl' of link 'base' is not found; looked in: $tmp/nothing (no package 'arm')" "$tmp/missing.err" ||
  fail "missing mesh message: $(cat "$tmp/missing.err")"
[ ! -e "$tmp/arm.png" ] || fail "a missing mesh wrote the figure"
echo "not a mesh" >"$tmp/ws/src/arm/meshes/base.stl"
run broken figure "$tmp/arm.urdf" --package-path "$tmp/ws" -o "$tmp/arm.png"
[ $? -eq 2 ] || fail "a broken mesh: exit status not 2"
grep -q "^$tmp/arm.urdf:3:1: the mesh 'package://arm/meshes/base.stl' of link 'base' " "$tmp/broken.err" ||
  fail "broken mesh message: $(cat "$tmp/broken.err")"
[ ! -e "$tmp/arm.png" ] || fail "a broken mesh wrote the figure"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "URDF robots: check, eval, figure, notes, limits and package paths as documented"
