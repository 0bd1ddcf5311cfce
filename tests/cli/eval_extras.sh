#!/usr/bin/env bash
# kinviz eval's instant centres, --jacobian and singularity flags, in JSON and in text.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

# four_bar lists four bodies: six relative instant centres, in JSON and in the text.
run ic eval four_bar --time 0.6 --json || fail "eval four_bar --json exited $?: $(cat "$tmp/ic.err")"
python3 - "$tmp/ic.out" <<'PY' || fail "four_bar instant centres in JSON"
import json, sys
d = json.load(open(sys.argv[1]))
pairs = [(i, j) for i in d["instant_centres"] for j in d["instant_centres"][i]]
assert pairs == [("I", "crank"), ("I", "coupler"), ("I", "rocker"), ("crank", "coupler"),
                 ("crank", "rocker"), ("coupler", "rocker")], pairs
# crank-coupler is the pin B, coupler-rocker the pin C.
for (i, j), p in ((("crank", "coupler"), "B"), (("coupler", "rocker"), "C")):
    c, q = d["instant_centres"][i][j]["position"], d["points"][p]["position"]
    assert all(abs(a - b) < 1e-9 for a, b in zip(c, q)), (i, j, c, q)
assert "near_toggle" in d["singularities"]["loop_toggle"]
PY
run ict eval four_bar --time 0.6 || fail "eval four_bar exited $?"
[ "$(grep -c '^  \(I\|crank\|coupler\) \(crank\|coupler\|rocker\) ' "$tmp/ict.out")" -eq 6 ] ||
  fail "text lacks the six instant centres: $(cat "$tmp/ict.out")"
grep -q "constraint jacobian sigma min" "$tmp/ict.out" || fail "text lacks the loop toggle flag"

# --jacobian: J qdot is the velocity, in JSON (with --in) and in the text.
run jac eval two_link --time 0.5 --jacobian Q --in F1 --json || fail "--jacobian Q exited $?: $(cat "$tmp/jac.err")"
python3 - "$tmp/jac.out" <<'PY' || fail "--jacobian Q in JSON"
import json, sys
d = json.load(open(sys.argv[1]))
j = d["jacobian"]
assert j["point"] == "Q" and j["in"] == "F1", j
v = [sum(j["linear"][c][k] * d["coordinates"][c]["qd"] for c in j["linear"]) for k in range(3)]
assert all(abs(a - b) < 1e-12 for a, b in zip(v, d["points"]["Q"]["velocity"])), v
PY
run jact eval two_link --time 0.5 --jacobian F2 || fail "--jacobian F2 exited $?"
grep -q "^jacobian of frame F2" "$tmp/jact.out" || fail "text lacks the jacobian: $(cat "$tmp/jact.out")"
[ "$(grep -c 'angular (.*linear (' "$tmp/jact.out")" -eq 2 ] || fail "text lacks the two columns"
usage_error eval "option --jacobian: 'nope' is neither a point nor a frame" two_link --jacobian nope

# A stretched arm and a gimbal lock are flagged.
run str eval two_link --set theta2=0.001 || fail "stretched two_link exited $?"
grep -q "point Q .*NEAR SINGULAR" "$tmp/str.out" || fail "stretched arm not flagged: $(cat "$tmp/str.out")"
run gim eval euler_zxz --time 0 --json || fail "euler_zxz exited $?"
python3 -c 'import json,sys; g=json.load(open(sys.argv[1]))["singularities"]["gimbal_lock"]["B"]; assert g["near"] and g["distance"] == 0, g' \
  "$tmp/gim.out" || fail "gimbal lock of euler_zxz at t = 0 not flagged"

exit $((failures > 0))
