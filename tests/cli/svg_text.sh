#!/usr/bin/env bash
# kinviz figure -o .svg: the labels are <text> elements whose text is the labels' (two_link's
# velocity v_Q: "v" in bold italic DejaVu Serif, its subscript "Q" in a smaller tspan; the
# legend's words with their spaces), with no glyph outlines; --svg-text outlines writes cairo's
# glyph outlines and no <text>; a bad --svg-text exits 2 naming the option. A real browser draws
# the SVG as the PNG: headless Chromium's screenshot of the SVG and `figure -o x.png` agree by
# `kinviz compare --metric perceptual` within the tolerance below, and the same SVG with its text
# moved by one pixel does not; Chromium's search finds the labels (and nothing in the outlines).
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
require_tool chromium chromium
W=800 H=500
# Differing pixels allowed (anti-aliasing is ignored by the metric): 0.25% on the light theme, as
# for librsvg (tests/cli/vector_figures.sh; measured 387 for two_link, 728 for euler_zxz_panels),
# 0.4% on the dark one, where Chromium draws light text on a dark ground thinner than cairo
# (measured 907 for two_link).
declare -A tol=([light]=$((W * H / 400)) [dark]=$((W * H / 250)))

# chromium_headless OUT ARGS...: headless Chromium in a new empty profile, quiet, without the
# network; its log in $tmp/chromium.log, its standard output in OUT.
chromium_headless() {
  local out=$1 profile
  shift
  profile=$(mktemp -d "$tmp/chromium.XXXXXX")
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" "$@" >"$out" 2>"$tmp/chromium.log"
  local status=$?
  rm -rf "$profile"
  return $status
}
# screenshot SVG PNG: the SVG as Chromium shows it at W x H.
screenshot() {
  chromium_headless "$tmp/chromium.out" --screenshot="$2" --window-size=$W,$H "file://$1" ||
    fail "chromium fails on $1: $(tail -3 "$tmp/chromium.log")"
  [ -s "$2" ] || fail "chromium wrote no screenshot of $1: $(tail -3 "$tmp/chromium.log")"
}
# found SVG WORDS...: which of the words Chromium's search (window.find) finds in the SVG, put
# inline into a page, as "word=true|false ...".
found() {
  local svg=$1 page=$tmp/find.html
  shift
  {
    echo '<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>'
    sed 1d "$svg" # without its XML declaration
    printf '<script>document.title = [%s].map(w => w + "=" + window.find(w, true, false, true)).join(" ");</script>' \
      "$(printf '"%s",' "$@")"
    echo '</body></html>'
  } >"$page"
  chromium_headless "$tmp/find.dom" --dump-dom "file://$page" || fail "chromium fails on $page: $(tail -3 "$tmp/chromium.log")"
  sed -n 's:.*<title>\(.*\)</title>.*:\1:p' "$tmp/find.dom"
}

run svg figure two_link --size ${W}x$H -o "$tmp/two_link.svg" || fail "figure -o .svg exited $?: $(cat "$tmp/svg.err")"
python3 - "$tmp/two_link.svg" <<'PY' || fail "two_link.svg's text is not the labels'"
import sys
import xml.etree.ElementTree as ET
NS = "{http://www.w3.org/2000/svg}"
root = ET.parse(sys.argv[1]).getroot()
bad = []
texts = [t for t in root.iter(NS + "text") if t.get("aria-hidden") != "true"]
content = ["".join(t.itertext()) for t in texts]
if len(texts) < 10:
    bad.append(f"{len(texts)} <text> elements, expected every label's")
# v_Q: a run of bold italic DejaVu Serif with "v", then a smaller run of italic serif with "Q".
def runs(text):
    return [(r.attrib, "".join(r.itertext())) for r in text.findall(NS + "tspan")]
found = False
for t in texts:
    r = runs(t)
    if [s for _, s in r] == ["v", "Q"]:
        v, q = r[0][0], r[1][0]
        found = ("DejaVu Serif" in v.get("font-family", "") and v.get("font-style") == "italic"
                 and v.get("font-weight") == "bold" and "DejaVu Serif" in q.get("font-family", "")
                 and q.get("font-style") == "italic" and q.get("font-weight") is None
                 and float(q["font-size"]) < float(v["font-size"]))
        if found:
            break
if not found:
    bad.append("no <text> of v in bold italic DejaVu Serif with a smaller italic tspan Q: "
               + repr([runs(t) for t in texts if "".join(t.itertext()) == "vQ"]))
# Every glyph at its own position, so no viewer lays the text out anew.
for t in texts:
    for glyph in t.iter(NS + "tspan"):
        if glyph.text and (glyph.get("x") is None or glyph.get("y") is None):
            bad.append(f"a glyph without its position: {glyph.text!r}")
# The legend's entries: its line sample (two box-drawing strokes) and its words, spaces and all.
for words in ["position vector", "velocity", "trajectory", "\u03c9 \u00d7 r (relative part)"]:
    if "\u2501\u2501 " + words not in content:
        bad.append(f"no <text> '{words}' in {content}")
families = {r.get("font-family") for t in texts for r in t.iter(NS + "tspan") if r.get("font-family")}
if not families <= {"'DejaVu Serif', serif", "'DejaVu Sans', sans-serif"}:
    bad.append(f"font families {families}")
if root.find(f".//{NS}symbol") is not None:
    bad.append("glyph outlines (<symbol>) in a text SVG")
if bad:
    print("\n".join(bad), file=sys.stderr)
    sys.exit(1)
PY

# A browser's search finds the labels, the legend's words and the symbols with their subscripts.
words=("position vector" "velocity" "vQ" $'\u03c9F2' $'\u00d7 rPQ' $'\u03b81')
expected=$(printf '%s=true ' "${words[@]}")
[ "$(found "$tmp/two_link.svg" "${words[@]}")" = "${expected% }" ] ||
  fail "Chromium's search does not find the labels: $(found "$tmp/two_link.svg" "${words[@]}")"

# --svg-text outlines: cairo's glyphs, no text.
run outlines figure two_link --size ${W}x$H --svg-text outlines -o "$tmp/outlines.svg" ||
  fail "figure --svg-text outlines exited $?: $(cat "$tmp/outlines.err")"
grep -q 'xlink:href="#glyph' "$tmp/outlines.svg" || fail "--svg-text outlines has no glyph outlines"
grep -q '<text' "$tmp/outlines.svg" && fail "--svg-text outlines has <text> elements"
[ "$(found "$tmp/outlines.svg" velocity)" = "velocity=false" ] ||
  fail "Chromium's search finds text in glyph outlines: $(found "$tmp/outlines.svg" velocity)"
run text figure two_link --size ${W}x$H --svg-text text -o "$tmp/text.svg" || fail "figure --svg-text text exited $?"
cmp -s "$tmp/text.svg" "$tmp/two_link.svg" || fail "--svg-text text is not the default"
usage_error figure "option --svg-text: 'paths' is not a way to draw text, expected text or outlines" \
  two_link --svg-text paths -o "$tmp/bad.svg"
usage_error figure "option --svg-text: only for an .svg output, not .pdf" two_link --svg-text outlines -o "$tmp/bad.pdf"
usage_error figure "option --svg-text: only for an .svg output, not .png" two_link --svg-text text -o "$tmp/bad.png"
for f in bad.svg bad.pdf bad.png; do [ -e "$tmp/$f" ] && fail "a rejected figure wrote $f"; done

# In Chromium as in the PNG: a picture, a dark one, a figure of panels (titles and captions).
for case in "two_link light" "two_link dark" "euler_zxz_panels light"; do
  read -r e theme <<<"$case"
  name=$e.$theme
  run "$name.svg" figure "$e" --theme "$theme" --size ${W}x$H -o "$tmp/$name.svg" || fail "figure $e --theme $theme -o .svg exited $?"
  run "$name.png" figure "$e" --theme "$theme" --size ${W}x$H -o "$tmp/$name.png" || fail "figure $e --theme $theme -o .png exited $?"
  screenshot "$tmp/$name.svg" "$tmp/$name.chromium.png"
  run "cmp_$name" compare "$tmp/$name.png" "$tmp/$name.chromium.png" --metric perceptual --tol ${tol[$theme]} ||
    fail "$name.svg in Chromium differs from $name.png by more than ${tol[$theme]} pixels: $(grep perceptual "$tmp/cmp_$name.out")"
  echo "$name.svg in Chromium: $(grep perceptual "$tmp/cmp_$name.out" | head -1)"
done

# The comparison sees the text: moved one pixel to the right, it is rejected.
sed 's/matrix(0.75,0,0,0.75,0,0)" text-rendering/matrix(0.75,0,0,0.75,0.75,0)" text-rendering/' \
  "$tmp/two_link.light.svg" >"$tmp/moved.svg"
cmp -s "$tmp/moved.svg" "$tmp/two_link.light.svg" && fail "two_link.svg has no text layer at the page's origin to move"
screenshot "$tmp/moved.svg" "$tmp/moved.png"
run cmp_moved compare "$tmp/two_link.light.png" "$tmp/moved.png" --metric perceptual --tol ${tol[light]} &&
  fail "two_link.svg with its text one pixel to the right passes as the PNG"

[ $failures -eq 0 ] && echo "svg_text: all passed"
exit $((failures > 0))
