#!/usr/bin/env bash
# kinviz examples / check / eval against the built-in scenes; exit status and error format.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

# `kinviz examples` lists every file of assets/scenes, one line each.
"$kinviz" examples >"$tmp/examples" 2>"$tmp/err" || fail "examples exited $?: $(cat "$tmp/err")"
count=0
for f in "$src"/assets/scenes/*.yaml; do
  name=$(basename "$f" .yaml)
  count=$((count + 1))
  grep -q "^$name " "$tmp/examples" || fail "examples does not list $name"
done
[ "$(wc -l <"$tmp/examples")" -eq "$count" ] || fail "examples prints $(wc -l <"$tmp/examples") lines for $count scenes"

# `kinviz check` passes on every example (every N-th with KINVIZ_EXAMPLES_EVERY=N), by name and
# by path.
for name in $(checked_examples); do
  f="$src/assets/scenes/$name.yaml"
  "$kinviz" check "$name" >"$tmp/check" 2>"$tmp/err" || fail "check $name exited $?: $(cat "$tmp/err")"
  grep -q ": ok$" "$tmp/check" || fail "check $name does not say ok"
  "$kinviz" check "$f" >/dev/null 2>"$tmp/err" || fail "check $f exited $?: $(cat "$tmp/err")"
done

# `kinviz eval two_link --time 0.5 --json` is JSON with the expected keys and values.
if "$kinviz" eval two_link --time 0.5 --json >"$tmp/eval.json" 2>"$tmp/err"; then
  python3 -m json.tool "$tmp/eval.json" >/dev/null || fail "eval --json is not valid JSON"
  python3 - "$tmp/eval.json" <<'PY' || fail "eval --json content"
import json, math, sys
d = json.load(open(sys.argv[1]))
for key in ("scene", "time", "expressed_in", "coordinates", "frames", "points", "vectors"):
    assert key in d, "missing key " + key
assert d["scene"] == "two_link" and d["time"] == 0.5 and d["expressed_in"] == "I"
assert set(d["frames"]) >= {"I", "F1", "F2"}, d["frames"].keys()
for key in ("position", "rotation", "angular_velocity", "angular_acceleration", "velocity",
            "acceleration", "icr"):
    assert key in d["frames"]["F2"], "frame F2 lacks " + key
for p in ("O", "P", "Q"):
    assert set(d["points"][p]) == {"position", "velocity", "acceleration"}, p
assert set(d["coordinates"]) == {"theta1", "theta2"}
# The tip position in closed form.
t = 0.5
t1 = math.pi / 6 + 0.45 * math.sin(0.9 * t)
t2 = math.pi / 3 + 0.6 * math.sin(1.4 * t)
q = d["points"]["Q"]["position"]
assert abs(q[0] - (math.cos(t1) + 0.75 * math.cos(t1 + t2))) < 1e-12, q
assert abs(q[1] - (math.sin(t1) + 0.75 * math.sin(t1 + t2))) < 1e-12, q
# The dynamics block: the seed's two-link equations of motion in closed form (uniform bars).
dyn = d["dynamics"]
assert set(dyn) == {"tau", "mass_matrix", "bias", "energy"}, dyn.keys()
a1, a2, m1, m2, g = 1.0, 0.75, 2.0, 1.5, 9.81
l1, l2, I1, I2 = a1 / 2, a2 / 2, m1 * a1 * a1 / 12, m2 * a2 * a2 / 12
c = d["coordinates"]
td1, td2 = c["theta1"]["qd"], c["theta2"]["qd"]
tdd1, tdd2 = c["theta1"]["qdd"], c["theta2"]["qdd"]
c2, s2 = math.cos(t2), math.sin(t2)
M11 = m1 * l1 * l1 + I1 + m2 * (a1 * a1 + l2 * l2 + 2 * a1 * l2 * c2) + I2
M12 = m2 * (l2 * l2 + a1 * l2 * c2) + I2
M22 = m2 * l2 * l2 + I2
h = m2 * a1 * l2 * s2
G1 = (m1 * l1 + m2 * a1) * g * math.cos(t1) + m2 * l2 * g * math.cos(t1 + t2)
G2 = m2 * l2 * g * math.cos(t1 + t2)
b1, b2 = -h * (2 * td1 * td2 + td2 * td2) + G1, h * td1 * td1 + G2
M = dyn["mass_matrix"]
for (r, col, v) in ((0, 0, M11), (0, 1, M12), (1, 0, M12), (1, 1, M22)):
    assert abs(M[r][col] - v) < 1e-12, (r, col, M)
assert abs(dyn["bias"]["theta1"] - b1) < 1e-12 and abs(dyn["bias"]["theta2"] - b2) < 1e-12
assert abs(dyn["tau"]["theta1"] - (M11 * tdd1 + M12 * tdd2 + b1)) < 1e-12, dyn["tau"]
assert abs(dyn["tau"]["theta2"] - (M12 * tdd1 + M22 * tdd2 + b2)) < 1e-12, dyn["tau"]
T = 0.5 * (M11 * td1 * td1 + 2 * M12 * td1 * td2 + M22 * td2 * td2)
V = (m1 * l1 + m2 * a1) * g * math.sin(t1) + m2 * l2 * g * math.sin(t1 + t2)
e = dyn["energy"]
assert abs(e["kinetic"] - T) < 1e-12 and abs(e["potential"] - V) < 1e-12, e
assert abs(e["total"] - (T + V)) < 1e-12, e
PY
else
  fail "eval two_link --json exited $?: $(cat "$tmp/err")"
fi
# Names with control characters (newline, tab, NUL, 0x01, 0x7f) and quotes stay valid JSON.
printf '%s\n' 'name: "a\nb\tc\0d\x01e\x7f\"q\\"' 'frames:' '  - name: "F\nG"' \
  'points:' '  - {name: "P\0", frame: "F\nG"}' >"$tmp/names.yaml"
"$kinviz" eval "$tmp/names.yaml" --json >"$tmp/names.json" 2>"$tmp/err" ||
  fail "eval --json of control-character names exited $?: $(cat "$tmp/err")"
python3 - "$tmp/names.json" <<'PY' || fail "eval --json with control characters: $(cat "$tmp/names.json")"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["scene"] == "a\nb\tc\0d\x01e\x7f\"q\\", repr(d["scene"])
assert "F\nG" in d["frames"] and "P\0" in d["points"], (d["frames"].keys(), d["points"].keys())
PY
# A motion that is not finite where it is evaluated (a pole between check's samples, keyframes
# that overflow) is one line at the motion and exit status 2, for eval, figure and check.
printf '%s\n' 'name: pole' 'time: {start: 0, end: 2}' 'frames:' '  - name: A' \
  '    joint: {type: revolute, coordinate: q, motion: "1/(t-1.01)"}' >"$tmp/pole.yaml"
for args in "eval $tmp/pole.yaml --time 1.01" "figure $tmp/pole.yaml --time 1.01 -o $tmp/pole.png"; do
  "$kinviz" $args >/dev/null 2>"$tmp/err"
  status=$?
  [ "$status" -eq 2 ] || fail "'$args': exit status $status, expected 2"
  grep -q "^$tmp/pole.yaml:5:52: motion of 'q' is not finite at t = 1.01" "$tmp/err" ||
    fail "'$args': stderr is '$(cat "$tmp/err")'"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "'$args': more than one line on stderr"
done
[ ! -e "$tmp/pole.png" ] || fail "figure at a pole wrote a file"
# The same pole in a motion given with --set is located at --set, not at the scene line it
# replaced.
"$kinviz" eval two_link --time 0.25 --set 'theta1=1/(t-0.25)' >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] || fail "eval with a --set pole: exit status is not 2"
grep -q "^--set:1:8: in --set theta1: motion is not finite at t = 0.25" "$tmp/err" ||
  fail "eval with a --set pole: stderr is '$(cat "$tmp/err")', expected --set:1:8: ..."
printf '%s\n' 'name: big' 'frames:' '  - name: A' \
  '    joint: {type: revolute, motion: {keyframes: [[0, -1e308], [0.001, 1e308], [1, 0]]}}' \
  >"$tmp/big.yaml"
"$kinviz" check "$tmp/big.yaml" >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 2 ] || fail "check of overflowing keyframes: exit status $status, expected 2"
grep -q "^$tmp/big.yaml:4:37: joint of frame 'A' motion keyframes: key index 1: the cubic spline from value -1e+308 to 1e+308 in 0.001 s overflows a double, expected smaller values or wider key spacing$" "$tmp/err" ||
  fail "check of overflowing keyframes: '$(cat "$tmp/err")'"
# Times beyond the documented limits answer at once with the limit, exit status 2.
for args in "diff_drive --time 1e6" "diff_drive --time 1e308" "diff_drive --time -1e20" \
  "four_bar --time 1e5"; do
  "$kinviz" eval $args >/dev/null 2>"$tmp/err"
  status=$?
  [ "$status" -eq 2 ] || fail "eval $args: exit status $status, expected 2"
  grep -q "docs/limits.md" "$tmp/err" || fail "eval $args: '$(cat "$tmp/err")'"
done
"$kinviz" eval two_link --time 0.5 >"$tmp/eval.txt" 2>"$tmp/err" || fail "eval text exited $?"
grep -q "theta1" "$tmp/eval.txt" || fail "eval text lacks the coordinates"

# A bad scene file: exit status 2 and exactly one line `file:line:col: message` on stderr.
printf 'name: bad\nframes:\n  - name: A\n    joint: {type: revolute, motion: "0.5*sinn(t)"}\n' >"$tmp/bad.yaml"
"$kinviz" check "$tmp/bad.yaml" >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 2 ] || fail "bad scene: exit status $status, expected 2"
[ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "bad scene: stderr has $(wc -l <"$tmp/err") lines: $(cat "$tmp/err")"
grep -q "^$tmp/bad.yaml:4:42: " "$tmp/err" || fail "bad scene: stderr is '$(cat "$tmp/err")'"
"$kinviz" eval "$tmp/bad.yaml" --time 1 >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 2 ] || fail "eval of a bad scene: exit status $status, expected 2"
grep -q "^$tmp/bad.yaml:4:42: " "$tmp/err" || fail "eval of a bad scene: stderr is '$(cat "$tmp/err")'"

# A scene that does not exist: 2 and a one-line message.
"$kinviz" check two_lnk >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 2 ] || fail "missing scene: exit status $status, expected 2"
grep -q "two_lnk:1:1: .*did you mean 'two_link'" "$tmp/err" || fail "missing scene: '$(cat "$tmp/err")'"

# Unknown options and commands: 2.
for args in "eval two_link --tiem 0.5" "check two_link --bogus" "examples --nope" "frobnicate"; do
  # shellcheck disable=SC2086
  "$kinviz" $args >/dev/null 2>"$tmp/err"
  status=$?
  [ "$status" -eq 2 ] || fail "'$args': exit status $status, expected 2"
  [ -s "$tmp/err" ] || fail "'$args': nothing on stderr"
done

# --set overrides a parameter; a bad --set name is an error (2).
"$kinviz" eval one_link --time 0 --json --set a1=2 >"$tmp/set.json" 2>"$tmp/err" || fail "--set a1=2 exited $?"
python3 -c "
import json, math, sys
p = json.load(open(sys.argv[1]))['points']['P']['position']
assert abs(p[0] - 2 * math.cos(math.pi / 8)) < 1e-12, p
" "$tmp/set.json" || fail "--set a1=2 did not move P"
"$kinviz" eval one_link --set a11=2 >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 2 ] || fail "bad --set name: exit status $status, expected 2"
grep -q "^--set:1:1: 'a11' is neither" "$tmp/err" || fail "bad --set name: '$(cat "$tmp/err")'"

# --set with a unit inside a sum: 30 deg is the number 30 in degrees, so the rate stays 0.5 rad/s;
# a unit after an expression is an error at its column (--set counts in NAME=VALUE).
"$kinviz" eval euler_zxz --time 2 --json --set "psi=0.5*t + 30 deg" >"$tmp/setdeg.json" 2>"$tmp/err" ||
  fail "--set psi=0.5*t + 30 deg exited $?: $(cat "$tmp/err")"
python3 -c "
import json, math, sys
c = json.load(open(sys.argv[1]))['coordinates']['psi']
assert abs(c['q'] - (1 + math.pi / 6)) < 1e-15 and c['qd'] == 0.5 and c['qdd'] == 0, c
" "$tmp/setdeg.json" || fail "--set psi=0.5*t + 30 deg: $(cat "$tmp/setdeg.json")"
"$kinviz" eval euler_zxz --set "psi=(0.5*t + 30) deg" >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 2 ] || fail "--set with a misplaced unit: exit status $status, expected 2"
grep -q "^--set:1:18: .*'deg' must follow a number (as in 30 deg); write (EXPR)\*deg" "$tmp/err" ||
  fail "--set with a misplaced unit: '$(cat "$tmp/err")'"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all scene command checks passed"
