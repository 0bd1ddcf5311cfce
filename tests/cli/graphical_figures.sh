#!/usr/bin/env bash
# kinviz figure of scenes with graphical constructions: the quick-return mechanism beside its
# velocity and acceleration polygons (PNG, SVG, PDF, light and dark), the six-bar with Kennedy's
# construction beside its circle diagram and step by step (a PDF of one page per step, a PNG of
# one panel per step), the four-bar coupler's curvature; --plot keeps the plot panel instead of
# the polygons. $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

for ext in png svg pdf; do
  run qr$ext figure quick_return -o "$tmp/qr.$ext" || fail "figure quick_return .$ext exited $?: $(cat "$tmp/qr$ext.err")"
  # A screen PNG is 1600x1000; an SVG or PDF is printed, 16 cm x 10 cm (605x378 at 96 dpi).
  size=1600x1000
  [ $ext = png ] || size=605x378
  grep -q "($size, with polygons)" "$tmp/qr$ext.err" "$tmp/qr$ext.out" ||
    fail "figure quick_return .$ext: no polygons reported: $(cat "$tmp/qr$ext.err" "$tmp/qr$ext.out")"
  [ -s "$tmp/qr.$ext" ] || fail "figure quick_return .$ext wrote nothing"
done
# The SVG's text, glyph runs joined: the two titles and the Coriolis key are there.
sed -e 's/<[^>]*>//g' "$tmp/qr.svg" | tr -d '\n' >"$tmp/qr_text.txt"
for words in "velocity polygon" "acceleration polygon" "Coriolis"; do
  grep -q "$words" "$tmp/qr_text.txt" || fail "the SVG lacks '$words'"
done
run qrdark figure quick_return --theme dark -o "$tmp/qr_dark.png" || fail "figure quick_return --theme dark exited $?"
# Both polygon panels (right of 56 % of the width, above and below the middle) have ink: many
# pixels away from the dark background.
PYTHONPATH="$src/tests/cli" python3 - "$tmp/qr_dark.png" <<'PY' || fail "the dark figure's polygon panels are empty"
import sys
from png_pixels import rgba
w, h, px = rgba(sys.argv[1])
bg = px[0:3]
def ink(x0, x1, y0, y1):
    n = 0
    for y in range(y0, y1, 2):
        for x in range(x0, x1, 2):
            i = 4 * (y * w + x)
            n += sum(abs(px[i + c] - bg[c]) for c in range(3)) > 120
    return n
for y0, y1 in ((0, h // 2), (h // 2, h)):
    assert ink(int(0.6 * w), w, y0, y1) > 500, (y0, ink(int(0.6 * w), w, y0, y1))
PY
run plot figure quick_return --plot coordinates.theta4.q -o "$tmp/qr_plot.png" || fail "figure quick_return --plot exited $?: $(cat "$tmp/plot.err")"
grep -q "with polygons" "$tmp/plot.err" "$tmp/plot.out" && fail "--plot still drew the polygons"
run six figure six_bar -o "$tmp/six.svg" || fail "figure six_bar exited $?: $(cat "$tmp/six.err")"
# The 15 centres are labelled I_ij: 15 texts "I" followed by a subscript.
[ "$(grep -o '>I<' "$tmp/six.svg" | wc -l)" -ge 15 ] || fail "six_bar SVG has fewer than 15 centre labels"

grep -q "with circle diagram" "$tmp/six.err" "$tmp/six.out" || fail "six_bar figure has no circle diagram"
sed -e 's/<[^>]*>//g' "$tmp/six.svg" | tr -d '\n' | grep -q "circle diagram" || fail "the six_bar SVG lacks the circle diagram's title"

# Step by step: 1 + 8 pages (the primary centres, then one secondary centre a page), each with
# its caption; the PNG has the same steps as panels.
require_tool pdfinfo poppler-utils
require_tool pdftotext poppler-utils
run steps figure six_bar --steps -o "$tmp/steps.pdf" || fail "figure six_bar --steps exited $?: $(cat "$tmp/steps.err")"
grep -q "9 pages" "$tmp/steps.err" "$tmp/steps.out" || fail "--steps did not report 9 pages: $(cat "$tmp/steps.err" "$tmp/steps.out")"
pages=$(pdfinfo "$tmp/steps.pdf" | awk '/^Pages:/ {print $2}')
[ "$pages" = 9 ] || fail "six_bar --steps PDF has $pages pages, expected 9"
pdftotext -f 1 -l 1 "$tmp/steps.pdf" - | tr -d '\n' | grep -q "7 primary centres" || fail "page 1 lacks its caption"
pdftotext -f 9 -l 9 "$tmp/steps.pdf" - | tr -d '\n' | grep -q "8\. I" || fail "page 9 lacks step 8's caption"
pdftotext -f 9 -l 9 "$tmp/steps.pdf" - | tr -d '\n' | grep -q "7 primary, 8 found" || fail "page 9's circle diagram lacks its note"
run stepspng figure six_bar --steps -o "$tmp/steps.png" || fail "figure six_bar --steps .png exited $?: $(cat "$tmp/stepspng.err")"
grep -q "9 steps" "$tmp/stepspng.err" "$tmp/stepspng.out" || fail "--steps .png did not report 9 steps"
usage_error figure "has no graphical instant_centres" four_bar_polygons --steps -o "$tmp/bad.pdf"
[ -e "$tmp/bad.pdf" ] && fail "--steps on a bad scene wrote a file"

# Animations: the polygons beside the moving mechanism, redrawn every frame; the construction
# step by step (9 steps held 1.5 s each: at 2 frames/s, 3 frames a step).
run anim render four_bar_polygons --frames 0:2 --size 800x500 -o "$tmp/anim" --quiet || fail "render four_bar_polygons exited $?: $(cat "$tmp/anim.err")"
PYTHONPATH="$src/tests/cli" python3 - "$tmp/anim/frame_0001.png" <<'PY' || fail "the animation's polygon panels are empty"
import sys
from png_pixels import rgba
w, h, px = rgba(sys.argv[1])
assert (w, h) == (800, 500), (w, h)
bg = px[0:3]
n = 0
for y in range(0, h, 2):
    for x in range(int(0.6 * w), w, 2):
        i = 4 * (y * w + x)
        n += sum(abs(px[i + c] - bg[c]) for c in range(3)) > 120
assert n > 300, n
PY
run rsteps render six_bar --steps --fps 2 --size 800x500 -o "$tmp/rsteps" --quiet || fail "render six_bar --steps exited $?: $(cat "$tmp/rsteps.err")"
[ "$(ls "$tmp/rsteps" | wc -l)" -eq 27 ] || fail "render six_bar --steps wrote $(ls "$tmp/rsteps" | wc -l) frames, expected 27"
cmp -s "$tmp/rsteps/frame_0000.png" "$tmp/rsteps/frame_0002.png" || fail "a step is not held over its frames"
cmp -s "$tmp/rsteps/frame_0002.png" "$tmp/rsteps/frame_0003.png" && fail "frames of two steps are the same"

# The coupler's curvature: the figure runs in both themes and formats.
for ext in png pdf; do
  run curv$ext figure four_bar_curvature -o "$tmp/curv.$ext" || fail "figure four_bar_curvature .$ext exited $?: $(cat "$tmp/curv$ext.err")"
done
run curvdark figure four_bar_curvature --theme dark -o "$tmp/curv_dark.svg" || fail "figure four_bar_curvature --theme dark exited $?"

# docs/graphical-methods.md: every command it shows runs (in a folder of its own).
mkdir -p "$tmp/doc"
kinviz_path=$(realpath "$kinviz")
count=0
while read -r line; do
  read -r -a words <<<"${line#kinviz }"
  (cd "$tmp/doc" && "$kinviz_path" "${words[@]}" >/dev/null 2>"$tmp/doc.err") ||
    fail "docs/graphical-methods.md: '$line' exited $?: $(cat "$tmp/doc.err")"
  count=$((count + 1))
done < <(awk '/^```sh$/ {on = 1; next} /^```$/ {on = 0} on && /^kinviz /' "$src/docs/graphical-methods.md")
[ "$count" -ge 5 ] || fail "docs/graphical-methods.md: only $count commands found"
for f in four_bar_polygons.png quick_return.png six_bar.png six_bar_steps.pdf four_bar_curvature.png; do
  [ -s "$tmp/doc/$f" ] || fail "docs/graphical-methods.md's commands did not write $f"
done

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "graphical figures: ok"
