#!/usr/bin/env bash
# A configuration from the command line (--q, --qd, --qdd), mobile-base inputs by --set, and the
# terms of the formulas (--terms, --relative-to) of kinviz eval.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

# --q/--qd/--qdd set the evaluated instant exactly, with units; what is not given keeps the
# scene's motion there (theta2's rate and acceleration at t = 0.5).
run plain eval two_link --time 0.5 --json || fail "eval two_link exited $?"
run conf eval two_link --time 0.5 --json --q theta1=40deg,theta2=-0.3 --qd theta1=0.6 \
  --qdd "theta1=0.5,theta2=atan2(1, 2)" || fail "--q exited $?: $(cat "$tmp/conf.err")"
python3 - "$tmp/plain.out" "$tmp/conf.out" <<'PY' || fail "--q values: $(cat "$tmp/conf.out")"
import json, math, sys
plain = json.load(open(sys.argv[1]))["coordinates"]
c = json.load(open(sys.argv[2]))["coordinates"]
assert abs(c["theta1"]["q"] - math.radians(40)) < 1e-15, c
assert c["theta1"]["qd"] == 0.6 and c["theta1"]["qdd"] == 0.5, c
assert c["theta2"]["q"] == -0.3 and abs(c["theta2"]["qdd"] - math.atan2(1, 2)) < 1e-15, c
assert abs(c["theta2"]["qd"] - plain["theta2"]["qd"]) < 1e-15, (c, plain)
PY
# The dynamics see the same state: tau of the set state equals the closed form's terms.
run confterms eval two_link --time 0 --json --terms --q theta1=40deg,theta2=30deg \
  --qd theta1=0.6,theta2=-0.4 --qdd theta1=0.5,theta2=0.2 ||
  fail "--terms --q exited $?: $(cat "$tmp/confterms.err")"
python3 - "$tmp/confterms.out" <<'PY' || fail "--terms dynamics: $(cat "$tmp/confterms.out")"
import json, math, sys
d = json.load(open(sys.argv[1]))
t = d["terms"]["dynamics"]
# Uniform bars a1 = 1, a2 = 0.75, m1 = 2, m2 = 1.5 (two_link.yaml), gravity -9.81 e2.
a1, a2, m1, m2, g = 1.0, 0.75, 2.0, 1.5, 9.81
l1, l2, I1, I2 = a1 / 2, a2 / 2, m1 * a1**2 / 12, m2 * a2**2 / 12
th1, th2, w1, w2 = math.radians(40), math.radians(30), 0.6, -0.4
h = m2 * a1 * l2 * math.sin(th2)
C = [-h * (2 * w1 * w2 + w2 * w2), h * w1 * w1]
G = [(m1 * l1 + m2 * a1) * g * math.cos(th1) + m2 * l2 * g * math.cos(th1 + th2),
     m2 * l2 * g * math.cos(th1 + th2)]
M11 = m1 * l1**2 + I1 + m2 * (a1**2 + l2**2 + 2 * a1 * l2 * math.cos(th2)) + I2
M12 = m2 * (l2**2 + a1 * l2 * math.cos(th2)) + I2
M22 = m2 * l2**2 + I2
for k, name in enumerate(["theta1", "theta2"]):
    assert abs(t["C_qd"][name] - C[k]) < 1e-12, (name, t["C_qd"], C)
    assert abs(t["G"][name] - G[k]) < 1e-12, (name, t["G"], G)
assert abs(t["M"][0][0] - M11) < 1e-12 and abs(t["M"][0][1] - M12) < 1e-12
assert abs(t["M"][1][1] - M22) < 1e-12
for name in ["theta1", "theta2"]:
    s = t["M_qdd"][name] + t["C_qd"][name] + t["G"][name] + t["D_qd"][name]
    assert abs(s - d["dynamics"]["tau"][name]) < 1e-12, (name, s, d["dynamics"]["tau"])
PY

# Bad names and values: usage errors, exit status 2, with a suggestion.
expect_usage() {  # NAME PATTERN ARGS...
  local name=$1 pattern=$2
  shift 2
  run "$name" "$@"
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit status $status, expected 2"
  grep -q -- "$pattern" "$tmp/$name.err" || fail "$name: stderr '$(cat "$tmp/$name.err")'"
  [ ! -s "$tmp/$name.out" ] || fail "$name: printed '$(cat "$tmp/$name.out")'"
}
expect_usage badname "option --q: 'thta1' is not a coordinate of the scene.*did you mean 'theta1'" \
  eval two_link --q thta1=1
expect_usage badqd "option --qd: 'theta3' is not a coordinate" eval two_link --qd theta3=1
expect_usage badvalue "option --q: 'theta1=40dg': unexpected 'd'" eval two_link --q theta1=40dg
expect_usage noeq "option --qdd: 'theta1' is not NAME=VALUE" eval two_link --qdd theta1
expect_usage novalue "option --q: 'theta1=' is not NAME=VALUE" eval two_link --q theta1=
expect_usage baseinput "^--set:1:12: in --set robot.left 'abc': unknown name 'abc'" \
  eval diff_drive --set robot.left=abc
expect_usage twice "option --q: 'theta1' is given twice" eval two_link --q theta1=1,theta1=2
expect_usage linked "option --q: 'robot.x' is integrated from the inputs of mobile base 'robot'" \
  eval diff_drive --q robot.x=1
expect_usage solved "option --q: 'theta3' is solved by the loops" eval four_bar --q theta3=1
expect_usage withset "option --q: 'theta1' is also given a motion by --set" \
  eval two_link --q theta1=1 --set theta1=2
expect_usage withtimes "option --times: --q, --qd and --qdd set one instant" \
  eval two_link --times 0:1:0.5 --json --q theta1=1
expect_usage relto "option --relative-to: 'F3' is neither a point nor a frame.*did you mean" \
  eval two_link --relative-to F3

# A mobile base's inputs are set like parameters: both wheels at 1 rad/s drive straight at r.
run base eval diff_drive --time 1 --json --set robot.left=1 --set robot.right=1 ||
  fail "--set robot.left exited $?: $(cat "$tmp/base.err")"
python3 - "$tmp/base.out" <<'PY' || fail "--set robot.left/right: $(cat "$tmp/base.out")"
import json, sys
c = json.load(open(sys.argv[1]))["coordinates"]
assert abs(c["robot.x"]["qd"] - 0.1) < 1e-12 and c["robot.theta"]["qd"] == 0, c
PY
run basebad eval diff_drive --set robot.lft=1
[ $? -eq 2 ] || fail "--set robot.lft: exit status, expected 2"
grep -q "^--set:1:1: 'robot.lft' is neither .*did you mean 'robot.left'" "$tmp/basebad.err" ||
  fail "--set robot.lft: '$(cat "$tmp/basebad.err")'"

# --terms in the text: every term of the formulas, and the totals they sum to.
run terms eval two_link --time 0.5 --relative-to P || fail "--relative-to P exited $?"
for want in "Q: body F1, base point B = P" "+ 2 omega x v_rel" "+ omega x (omega x r_BQ)" \
  "equations of motion: tau = M(q) q'' + C(q, q') q' + G(q) + D q'"; do
  grep -qF -- "$want" "$tmp/terms.out" || fail "--terms text lacks '$want'"
done
grep -q -- "-0\.000000" "$tmp/terms.out" && fail "--terms text has a negative zero"
# The plot's quantities include the terms when asked for.
run termscsv eval rotating_frame --times 0:1:0.5 --csv --terms || fail "--terms --csv exited $?"
head -1 "$tmp/termscsv.out" | grep -q "terms.points.P.acceleration.centripetal.x" ||
  fail "--terms --csv lacks the terms columns"
run termsplot plot two_link -o "$tmp/terms.png" --y terms.points.Q.velocity.omega_x_r.x,terms.dynamics.C_qd.theta1 ||
  fail "plot of terms exited $?: $(cat "$tmp/termsplot.err")"
[ -s "$tmp/terms.png" ] || fail "plot of terms wrote nothing"

# --angles deg: angles and rates in degrees, labelled; with --in F2, R_IF2 (not the identity
# R_F2F2) and omega in I and in each frame's own axes; matrices as aligned blocks.
run deg eval two_link --time 0 --in F2 --angles deg || fail "--angles deg exited $?: $(cat "$tmp/deg.err")"
grep -q "^  theta1  *30\.000000 .* deg$" "$tmp/deg.out" || fail "theta1 not 30 deg: $(cat "$tmp/deg.out")"
grep -q "angular velocity .* deg/s$" "$tmp/deg.out" || fail "omega not in deg/s"
grep -q "^frame F2 in I: rotation R_IF2 " "$tmp/deg.out" || fail "no R_IF2 at the top"
grep -q "rotation R_IF2 " "$tmp/deg.out" || fail "F2's rotation is not R_IF2"
grep -q "R_F2F2" "$tmp/deg.out" && fail "R_F2F2 printed"
[ "$(grep -c '^      in I ' "$tmp/deg.out")" -eq 2 ] || fail "omega in I not beside each frame's"
grep -q "^      in F1 " "$tmp/deg.out" || fail "F1's omega in F1 missing"
grep -q -- "-0\.000000" "$tmp/deg.out" && fail "negative zero in the text"
python3 - "$tmp/deg.out" <<'PY' || fail "rotation rows not aligned: $(grep -A2 'rotation R_' "$tmp/deg.out")"
import sys
lines = open(sys.argv[1]).read().split("\n")
blocks = 0
for i, l in enumerate(lines):
    if "rotation R_" in l:
        cols = {lines[i + k].index("(") for k in range(3)}
        assert len(cols) == 1, (l, cols)
        blocks += 1
assert blocks == 3, blocks
PY
run degrad eval two_link --angles rad || fail "--angles rad exited $?"
grep -q "angular velocity .* rad/s$" "$tmp/degrad.out" || fail "--angles rad: omega not in rad/s"
expect_usage degbad "option --angles: 'grad' is not a unit of angle" eval two_link --angles grad
expect_usage degjson "option --angles: the JSON and CSV are in radians" eval two_link --angles deg --json

# A spatial motion in a scene left planar: no ICR of the projection, but the screw axis, and
# planar_motion false in the JSON.
cat >"$tmp/spatial.yaml" <<'YAML'
name: spatial
frames:
  - name: B
    joint: {type: spherical, sequence: zxz, coordinates: [psi, theta, phi], motion: ["0.5*t", "0.3 + 0.2*t", "0.1*t"]}
YAML
run spatial eval "$tmp/spatial.yaml" --time 1 || fail "spatial scene exited $?: $(cat "$tmp/spatial.err")"
grep -q "ICR  *none: the frame leaves the xy plane of I" "$tmp/spatial.out" || fail "no note: $(cat "$tmp/spatial.out")"
grep -q "screw axis  *through" "$tmp/spatial.out" || fail "no screw axis: $(cat "$tmp/spatial.out")"
run spatialj eval "$tmp/spatial.yaml" --time 1 --json || fail "spatial --json exited $?"
python3 -c 'import json,sys; i=json.load(open(sys.argv[1]))["frames"]["B"]["icr"]; assert i["planar_motion"] is False, i' \
  "$tmp/spatialj.out" || fail "planar_motion of the spatial frame"
run planarj eval two_link --json || fail "two_link --json exited $?"
python3 -c 'import json,sys; i=json.load(open(sys.argv[1]))["frames"]["F2"]["icr"]; assert i["planar_motion"] is True, i' \
  "$tmp/planarj.out" || fail "planar_motion of two_link"

# Exactly and nearly singular: named apart, each with the lost direction.
run sing eval two_link --q theta2=0 || fail "stretched two_link exited $?"
grep -q "point Q .*  SINGULAR (sigma min <= 1e-12 sigma max: round-off)" "$tmp/sing.out" ||
  fail "stretched arm not singular: $(cat "$tmp/sing.out")"
grep -q "lost direction .*rates that do not move it: theta1" "$tmp/sing.out" || fail "no lost direction"
run near eval two_link --q theta2=0.005 || fail "nearly stretched two_link exited $?"
grep -q "point Q .*  NEAR SINGULAR (sigma min < 0.01 sigma max)" "$tmp/near.out" ||
  fail "nearly stretched arm: $(cat "$tmp/near.out")"
grep -q "rates that hardly move it" "$tmp/near.out" || fail "near singular: no lost direction"
# A mobile base: input Jacobian and rolling constraint, no pose-coordinate arm lines.
run dd eval diff_drive --time 1 || fail "diff_drive exited $?"
grep -q "^mobile base robot: body twist" "$tmp/dd.out" || fail "no mobile base section"
grep -q "rolling constraint" "$tmp/dd.out" || fail "no rolling constraint"
grep -q "jacobian sigma" "$tmp/dd.out" && fail "diff_drive still has arm singularity lines"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
