#!/usr/bin/env bash
# kinviz figure of scenes with graphical constructions: the quick-return mechanism beside its
# velocity and acceleration polygons (PNG, SVG, PDF, light and dark), the six-bar with Kennedy's
# construction; --plot keeps the plot panel instead of the polygons. $1: the kinviz binary, $2:
# the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

for ext in png svg pdf; do
  run qr$ext figure quick_return -o "$tmp/qr.$ext" || fail "figure quick_return .$ext exited $?: $(cat "$tmp/qr$ext.err")"
  grep -q "(1600x1000, with polygons)" "$tmp/qr$ext.err" "$tmp/qr$ext.out" ||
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
for f in four_bar_polygons.png quick_return.png six_bar.png; do
  [ -s "$tmp/doc/$f" ] || fail "docs/graphical-methods.md's commands did not write $f"
done

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "graphical figures: ok"
