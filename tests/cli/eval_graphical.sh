#!/usr/bin/env bash
# kinviz eval's graphical constructions (the scene's `graphical:` key): the velocity and
# acceleration polygons of the quick-return mechanism and Kennedy's construction of the six-bar's
# 15 instant centres, the four-bar coupler's curvature, in JSON, over time (--csv) and in text. $1: the kinviz binary, $2: the
# source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

# Quick-return: each polygon edge is the difference of its vertices (the relative velocity or
# acceleration), the parts add up, and the Coriolis part is 2 omega_lever x v_rel.
run qr eval quick_return --time 0.5 --json || fail "eval quick_return --json exited $?: $(cat "$tmp/qr.err")"
python3 - "$tmp/qr.out" <<'PY' || fail "quick_return polygons in JSON"
import json, sys
d = json.load(open(sys.argv[1]))
g = d["graphical"]
vp, ap = g["velocity_polygon"], g["acceleration_polygon"]
assert list(vp["vertices"]) == ["O", "A", "C", "B", "A_on_lever"], list(vp["vertices"])
assert list(vp["edges"]) == ["O-A", "C-B", "C-A_on_lever", "A_on_lever-A"], list(vp["edges"])
close = lambda a, b: all(abs(x - y) <= 1e-12 * (1 + abs(y)) for x, y in zip(a, b))
for key, e in vp["edges"].items():
    a, b = key.split("-")
    diff = [y - x for x, y in zip(vp["vertices"][a]["velocity"], vp["vertices"][b]["velocity"])]
    assert close(e["omega_x_r" if e["kind"] == "rotation" else "v_rel"], diff), (key, e, diff)
for key, e in ap["edges"].items():
    a, b = key.split("-")
    diff = [y - x for x, y in zip(ap["vertices"][a]["acceleration"], ap["vertices"][b]["acceleration"])]
    parts = ("normal", "tangential") if e["kind"] == "rotation" else ("coriolis", "sliding")
    assert close([x + y for x, y in zip(e[parts[0]], e[parts[1]])], diff), (key, e, diff)
# The point's velocity is the vertex; the lever's angular velocity makes the Coriolis part.
assert close(vp["vertices"]["A"]["velocity"], d["points"]["A"]["velocity"])
w = d["frames"]["lever"]["angular_velocity"][2]
v = vp["edges"]["A_on_lever-A"]["v_rel"]
assert close(ap["edges"]["A_on_lever-A"]["coriolis"], [-2 * w * v[1], 2 * w * v[0], 0]), w
PY

# Six-bar: all 15 centres, 7 at pins and 8 found in order 1..8; each agrees with the relative
# instant centre computed from the velocities (show.instant_centres is not listed: computed here).
run six eval six_bar --time 0.4 --json || fail "eval six_bar --json exited $?: $(cat "$tmp/six.err")"
python3 - "$tmp/six.out" <<'PY' || fail "six_bar Kennedy construction in JSON"
import json, sys
d = json.load(open(sys.argv[1]))
k = d["graphical"]["kennedy"]
assert k["found"] == 8, k["found"]
centres = [(i, j, c) for i in k["centres"] for j, c in k["centres"][i].items()]
assert len(centres) == 15, len(centres)
assert sorted(c["source"] for _, _, c in centres) == ["kennedy"] * 8 + ["pin"] * 7
assert sorted(c["step"] for _, _, c in centres if c["source"] == "kennedy") == list(range(1, 9))
assert all(c["found"] and not c["at_infinity"] for _, _, c in centres)
# I-crank is the pin A, crank-coupler the pin B.
assert k["centres"]["I"]["crank"]["position"] == d["points"]["A"]["position"]
assert all(abs(a - b) < 1e-12 for a, b in zip(k["centres"]["crank"]["coupler"]["position"], d["points"]["B"]["position"]))
# omega_output / omega_crank from the centres, against the kinematics.
f = d["frames"]
ratio = f["output"]["angular_velocity"][2] / f["crank"]["angular_velocity"][2]
assert abs(k["angular_velocity_ratios"]["output"] - ratio) < 1e-9, (k["angular_velocity_ratios"], ratio)
PY
run sixt eval six_bar --time 0.4 || fail "eval six_bar exited $?"
grep -q "^Kennedy's construction (8 secondary centres found)$" "$tmp/sixt.out" ||
  fail "text lacks the construction: $(cat "$tmp/sixt.out")"
grep -q "^  8\. rocker output .* from rocker-I-output and rocker-coupler-output$" "$tmp/sixt.out" ||
  fail "text lacks step 8 and its two lines: $(grep -A20 Kennedy "$tmp/sixt.out")"

# The outputs docs/eval-json.md quotes ("Graphical methods") are the program's.
doc_block() {  # doc_block MARKER: the fenced block after <!-- MARKER --> in docs/eval-json.md
  awk -v m="<!-- $1 -->" '$0 == m {on = 1; next} on && /^```$/ {if (in_block) exit; in_block = 1; next} in_block' \
    "$src/docs/eval-json.md"
}
run qrt eval quick_return --time 0.5 || fail "eval quick_return exited $?"
sed -n "/^acceleration polygon/,/^\$/p" "$tmp/qrt.out" | sed '/^$/d' >"$tmp/qr_acc.txt"
doc_block "quick_return acceleration polygon" >"$tmp/qr_acc_doc.txt"
[ -s "$tmp/qr_acc_doc.txt" ] || fail "docs/eval-json.md lacks the quick_return block"
cmp -s "$tmp/qr_acc.txt" "$tmp/qr_acc_doc.txt" ||
  fail "docs/eval-json.md quick_return block differs: $(diff "$tmp/qr_acc_doc.txt" "$tmp/qr_acc.txt")"
sed -n "/^Kennedy/,\$p" "$tmp/sixt.out" >"$tmp/six_k.txt"
doc_block "six_bar Kennedy" >"$tmp/six_k_doc.txt"
[ -s "$tmp/six_k_doc.txt" ] || fail "docs/eval-json.md lacks the six_bar block"
cmp -s "$tmp/six_k.txt" "$tmp/six_k_doc.txt" ||
  fail "docs/eval-json.md six_bar block differs: $(diff "$tmp/six_k_doc.txt" "$tmp/six_k.txt")"

# The coupler's curvature: the centre of curvature of K's path at |v|^3 / |v x a| from K, towards
# the normal part of a; the acceleration pole on the inflection circle; over time as columns.
run curv eval four_bar_curvature --time 2.6 --json || fail "eval four_bar_curvature --json exited $?: $(cat "$tmp/curv.err")"
python3 - "$tmp/curv.out" <<'PY' || fail "four_bar_curvature curvature in JSON"
import json, math, sys
d = json.load(open(sys.argv[1]))
c = d["graphical"]["curvature"]
assert c["body"] == "coupler" and c["turning"], c
k = d["points"]["K"]
v, a, p = k["velocity"], k["acceleration"], k["position"]
cross = v[0] * a[1] - v[1] * a[0]
rho = math.hypot(v[0], v[1]) ** 3 / abs(cross)
K = c["points"]["K"]
assert not K["straight"] and not K["at_instant_centre"], K
assert abs(K["radius"] - rho) < 1e-9 * (1 + rho), (K["radius"], rho)
assert abs(math.dist(K["centre_of_curvature"], p) - rho) < 1e-9 * (1 + rho)
vv = v[0] ** 2 + v[1] ** 2
an = [a[i] - (a[0] * v[0] + a[1] * v[1]) / vv * v[i] for i in range(2)]
n = math.hypot(*an)
expect = [p[i] + rho * an[i] / n for i in range(2)]
assert math.dist(K["centre_of_curvature"][:2], expect) < 1e-9 * (1 + rho), (K, expect)
ic = c["inflection_circle"]
assert abs(math.dist(c["acceleration_pole"], ic["centre"]) - ic["diameter"] / 2) < 1e-9 * (1 + ic["diameter"])
assert abs(math.dist(c["instant_centre"], ic["centre"]) - ic["diameter"] / 2) < 1e-9 * (1 + ic["diameter"])
assert c["bresse_circle"]["circle"], c["bresse_circle"]
PY
run curvt eval four_bar_curvature --time 2.6 || fail "eval four_bar_curvature exited $?"
sed -n "/^curvature of the motion/,\$p" "$tmp/curvt.out" >"$tmp/curv_txt.txt"
doc_block "four_bar_curvature curvature" >"$tmp/curv_doc.txt"
[ -s "$tmp/curv_doc.txt" ] || fail "docs/eval-json.md lacks the four_bar_curvature block"
cmp -s "$tmp/curv_txt.txt" "$tmp/curv_doc.txt" ||
  fail "docs/eval-json.md four_bar_curvature block differs: $(diff "$tmp/curv_doc.txt" "$tmp/curv_txt.txt")"
run curvcsv eval four_bar_curvature --times 0:1:0.5 --csv || fail "eval four_bar_curvature --csv exited $?"
head -1 "$tmp/curvcsv.out" | tr ',' '\n' | grep -qx "graphical.curvature.points.K.radius" ||
  fail "csv lacks the radius column"

# Over time: the columns of the construction are there at every instant.
run csv eval quick_return --times 0:2:0.5 --csv || fail "eval quick_return --csv exited $?"
head -1 "$tmp/csv.out" | tr ',' '\n' | grep -qx "graphical.acceleration_polygon.edges.A_on_lever-A.coriolis.x" ||
  fail "csv lacks the Coriolis column"
[ "$(wc -l <"$tmp/csv.out")" -eq 6 ] || fail "csv has $(wc -l <"$tmp/csv.out") lines, expected 6"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "eval graphical: ok"
