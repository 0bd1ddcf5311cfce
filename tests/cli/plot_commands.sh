#!/usr/bin/env bash
# kinviz eval --times (JSON Lines, CSV) and kinviz plot: the tables hold what eval --json
# prints instant by instant, bad options are usage errors naming the option, plots are written
# as PNG, SVG and PDF that agree with each other (rasterised by rsvg-convert and pdftoppm).
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
require_tool rsvg-convert librsvg2-bin
require_tool pdftoppm poppler-utils
require_tool pdftotext poppler-utils

# JSON Lines: one object per line, each the object of `eval --time T --json`.
run jsonl eval four_bar --times 0:1:0.25 --json || fail "eval --times --json exited $?: $(cat "$tmp/jsonl.err")"
[ "$(wc -l <"$tmp/jsonl.out")" -eq 5 ] || fail "eval --times 0:1:0.25 --json: $(wc -l <"$tmp/jsonl.out") lines, expected 5"
for t in 0 0.5 1; do
  run "single_$t" eval four_bar --time "$t" --json || fail "eval --time $t --json exited $?"
done
python3 - "$tmp" <<'PY' || fail "eval --times --json lines differ from eval --time --json"
import json, sys
d = sys.argv[1]
lines = [json.loads(l) for l in open(d + "/jsonl.out")]
for t, k in (("0", 0), ("0.5", 2), ("1", 4)):
    single = json.load(open(d + "/single_" + t + ".out"))
    assert lines[k] == single, (t, lines[k], single)
PY

# CSV: a header of dotted names and one row per instant with the same numbers as the JSON.
run csv eval spatial_arm --times 0.5,1.5,0.25 --csv || fail "eval --times --csv exited $?: $(cat "$tmp/csv.err")"
run json15 eval spatial_arm --time 1.5 --json || fail "eval spatial_arm --time 1.5 --json exited $?"
python3 - "$tmp" <<'PY' || fail "eval --csv row differs from eval --json"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/csv.out")))
assert len(rows) == 3, len(rows)
assert [r["time"] for r in rows] == ["0.5", "1.5", "0.25"]
j = json.load(open(d + "/json15.out"))
row = rows[1]
assert float(row["coordinates.q1.qd"]) == j["coordinates"]["q1"]["qd"]
assert float(row["points.E.velocity.x"]) == j["points"]["E"]["velocity"][0]
assert float(row["frames.L3.rotation.x.y"]) == j["frames"]["L3"]["rotation"][0][1]
assert "scene" not in row and "expressed_in" not in row  # text is not a column
PY
head -1 "$tmp/csv.out" | grep -q "^time,coordinates.q1.q,coordinates.q1.qd," ||
  fail "eval --csv header: $(head -c 200 "$tmp/csv.out")"

usage_error eval "option --times: step 0 is not positive" two_link --times 0:1:0 --csv
usage_error eval "option --times: end 1 is before start 2" two_link --times 2:1:0.1 --csv
usage_error eval "option --times: time 'a' is not a number" two_link --times 0,a --csv
usage_error eval "option --times: cannot be combined with --time" two_link --time 1 --times 0:1:0.5 --json
usage_error eval "option --times: prints a table" two_link --times 0:1:0.5
usage_error eval "option --times:.*limit of 10000000" two_link --times 0:1e9:0.01 --csv
usage_error eval "option --csv: cannot be combined with --json" two_link --csv --json

# Plots in the three formats; the SVG and the PDF look like the PNG.
W=900 H=560
for ext in png svg pdf; do
  run "plot_$ext" plot two_link --y coordinates.theta1.q,coordinates.theta2.q --size ${W}x$H -o "$tmp/plot.$ext" ||
    fail "plot -o plot.$ext exited $?: $(cat "$tmp/plot_$ext.err")"
  [ -s "$tmp/plot.$ext" ] || fail "plot -o plot.$ext wrote nothing"
done
rsvg-convert -w $W -h $H -b white "$tmp/plot.svg" -o "$tmp/plot.svg.png" || fail "rsvg-convert fails on plot.svg"
pdftoppm -r 96 -scale-to-x $W -scale-to-y $H -png -singlefile "$tmp/plot.pdf" "$tmp/plot.pdf" ||
  fail "pdftoppm fails on plot.pdf"
for ext in svg pdf; do
  run "cmp_$ext" compare "$tmp/plot.png" "$tmp/plot.$ext.png" --metric perceptual --tol $((W * H / 100)) ||
    fail "plot.$ext differs from plot.png: $(grep perceptual "$tmp/cmp_$ext.out")"
done
pdftotext "$tmp/plot.pdf" "$tmp/plot.txt" && grep -q "Two-link" "$tmp/plot.txt" ||
  fail "plot.pdf: the title is not selectable text"
run phase plot four_bar --x points.K.position.x --y points.K.position.y -o "$tmp/coupler.png" ||
  fail "plot --x (a coupler curve) exited $?: $(cat "$tmp/phase.err")"

usage_error plot "option --y: 'points.Q.velocty.x' is not a quantity of the scene (did you mean 'points.Q.velocity.x'?)" \
  two_link --y points.Q.velocty.x -o "$tmp/x.png"
usage_error plot "option --x: 'tme' is not a quantity" two_link --x tme --y time -o "$tmp/x.png"
usage_error plot "option --y: missing" two_link -o "$tmp/x.png"
usage_error plot "option -o:" two_link --y time -o "$tmp/x.jpg"
usage_error plot "option --samples: 1 is out of range" two_link --y time --samples 1 -o "$tmp/x.png"
usage_error plot "option --to:.*is not after --from" two_link --y time --from 2 --to 1 -o "$tmp/x.png"
usage_error plot "option --theme:" two_link --y time --theme blue -o "$tmp/x.png"
# Angles in degrees (per quantity, or --units deg), the author's labels and ranges: the PDF's
# text shows the units as ISO 80000 writes them and the ticks at multiples of 90°; in radians
# an angle axis over a turn is labelled in multiples of pi/2.
run deg plot four_bar --x coordinates.theta2.q:deg --y coordinates.theta4.q:deg -o "$tmp/deg.pdf" ||
  fail "plot --x coordinates.theta2.q:deg exited $?: $(cat "$tmp/deg.err")"
pdftotext "$tmp/deg.pdf" "$tmp/deg.txt" || fail "pdftotext fails on deg.pdf"
grep -q "/ °" "$tmp/deg.txt" || fail "deg.pdf: no / ° in its labels: $(cat "$tmp/deg.txt")"
for tick in 90 180 270 360; do
  grep -qx "$tick" "$tmp/deg.txt" || fail "deg.pdf: no tick $tick°: $(tr '\n' ' ' <"$tmp/deg.txt")"
done
run units plot two_link --y coordinates.theta1.q,coordinates.theta1.qd --units deg -o "$tmp/units.pdf" ||
  fail "plot --units deg exited $?: $(cat "$tmp/units.err")"
pdftotext "$tmp/units.pdf" "$tmp/units.txt" || fail "pdftotext fails on units.pdf"
grep -q "/ °" "$tmp/units.txt" && grep -q "/ (°/s)" "$tmp/units.txt" ||
  fail "plot --units deg: the legend lacks / ° and / (°/s): $(tr '\n' ' ' <"$tmp/units.txt")"
run rad plot four_bar --x coordinates.theta2.q --y coordinates.theta4.q -o "$tmp/rad.pdf" ||
  fail "plot --x coordinates.theta2.q exited $?: $(cat "$tmp/rad.err")"
pdftotext "$tmp/rad.pdf" "$tmp/rad.txt" || fail "pdftotext fails on rad.pdf"
for tick in "π/2" "π" "3π/2" "2π"; do
  grep -qx "$tick" "$tmp/rad.txt" || fail "rad.pdf: no tick $tick: $(tr '\n' ' ' <"$tmp/rad.txt")"
done
run labels plot two_link --y coordinates.theta1.q:deg --xlabel "time since release" \
  --ylabel "shoulder angle" --xrange 1:3 --yrange 10:60 -o "$tmp/labels.pdf" ||
  fail "plot --xlabel --ylabel --xrange --yrange exited $?: $(cat "$tmp/labels.err")"
pdftotext "$tmp/labels.pdf" "$tmp/labels.txt" || fail "pdftotext fails on labels.pdf"
grep -q "time since release" "$tmp/labels.txt" && grep -q "shoulder angle" "$tmp/labels.txt" ||
  fail "plot --xlabel/--ylabel: $(tr '\n' ' ' <"$tmp/labels.txt")"
grep -q "/ °\|/ s" "$tmp/labels.txt" && fail "plot --xlabel/--ylabel kept the default labels"
grep -qx "10" "$tmp/labels.txt" && grep -qx "60" "$tmp/labels.txt" ||
  fail "plot --yrange 10:60: the axis does not end at 10 and 60: $(tr '\n' ' ' <"$tmp/labels.txt")"

usage_error plot "option --units: 'grad' is not a unit of angles, expected deg or rad" \
  two_link --y coordinates.theta1.q --units grad -o "$tmp/x.png"
usage_error plot "option --y: 'coordinates.theta1.q:grad' asks for the unit 'grad', expected :deg or :rad" \
  two_link --y coordinates.theta1.q:grad -o "$tmp/x.png"
usage_error plot "option --x: 'points.Q.position.x:deg': 'points.Q.position.x' is in m, not an angle" \
  two_link --x points.Q.position.x:deg --y time -o "$tmp/x.png"
usage_error plot "option --xrange: '3:1' does not end after it starts, expected A:B with A < B" \
  two_link --y time --xrange 3:1 -o "$tmp/x.png"
usage_error plot "option --yrange: '0-1' is not a range, expected A:B with A < B" \
  two_link --y time --yrange 0-1 -o "$tmp/x.png"
usage_error plot "option --ylabel: 'v_{Q': '{' opens a group that is not closed" \
  two_link --y time --ylabel "v_{Q" -o "$tmp/x.png"
[ -e "$tmp/x.png" ] && fail "a rejected plot wrote its output file"

[ $failures -eq 0 ] && echo "plot_commands: all passed"
exit $((failures > 0))
