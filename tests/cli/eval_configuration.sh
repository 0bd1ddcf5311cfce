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

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
