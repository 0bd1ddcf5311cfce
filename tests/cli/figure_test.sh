#!/usr/bin/env bash
# kinviz figure: --time, --times (stroboscopic), the scene's figure time, --scale, --transparent,
# --dpi (PNG pHYs, SVG/PDF page size), --crop, the output format by extension
# (read back through ffmpeg's PNG decoder), exit statuses.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
require_tool ffmpeg ffmpeg # tests/cli/png_pixels.py decodes the PNGs with it
require_tool pdfinfo poppler-utils
# pnginfo FILE: prints "WIDTH HEIGHT A_TOPLEFT A_TOPRIGHT A_BOTTOMLEFT A_BOTTOMRIGHT A_CENTREROW_MIN"
# (alpha 255 for a PNG without an alpha channel), decoded by tests/cli/png_pixels.py.
pnginfo() {
  python3 - "$1" "$(dirname "$0")" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
from png_pixels import rgba
w, h, pixels = rgba(sys.argv[1])
alpha = pixels[3::4]
mid = min(alpha[(h // 2) * w:(h // 2 + 1) * w])
print(w, h, alpha[0], alpha[w - 1], alpha[(h - 1) * w], alpha[h * w - 1], mid)
PY
}
small=(--size 320x200)

# --time: the requested size, opaque.
run time figure two_link --time 1.0 -o "$tmp/t1.png" "${small[@]}" ||
  fail "figure --time 1.0 exited $?: $(cat "$tmp/time.err")"
read -r w h a1 a2 a3 a4 _ <<<"$(pnginfo "$tmp/t1.png")"
[ "$w x $h" = "320 x 200" ] || fail "figure --size 320x200 is $w x $h"
[ "$a1 $a2 $a3 $a4" = "255 255 255 255" ] || fail "opaque figure has corner alphas $a1 $a2 $a3 $a4"
grep -q "t1.png (320x200)" "$tmp/time.out" || fail "figure does not report what it wrote: $(cat "$tmp/time.out")"

# --stage-times: the same picture, one line on stderr with every stage of a figure.
run stages figure two_link --time 1.0 -o "$tmp/stages.png" "${small[@]}" --stage-times ||
  fail "figure --stage-times exited $?: $(cat "$tmp/stages.err")"
cmp -s "$tmp/t1.png" "$tmp/stages.png" || fail "figure --stage-times draws another picture"
for stage in scene motion framing fonts finishing drawing encode write total; do
  grep -Eq "^kinviz: stages:.* $stage [0-9.]+ ms" "$tmp/stages.err" ||
    fail "figure --stage-times does not report the stage '$stage': $(cat "$tmp/stages.err")"
done
run stages_svg figure two_link -o "$tmp/stages.svg" --stage-times ||
  fail "figure --stage-times to SVG exited $?"
grep -Eq "^kinviz: stages: scene .* drawing [0-9.]+ ms, write [0-9.]+ ms, total" "$tmp/stages_svg.err" ||
  fail "figure --stage-times to SVG: $(cat "$tmp/stages_svg.err")"

# Another time is another picture; without --time the scene's figure time (two_link: 0.25).
run time2 figure two_link --time 2.0 -o "$tmp/t2.png" "${small[@]}" || fail "figure --time 2.0 exited $?"
cmp -s "$tmp/t1.png" "$tmp/t2.png" && fail "figures at t = 1 and t = 2 are identical"
run default figure two_link -o "$tmp/default.png" "${small[@]}" || fail "figure (default time) exited $?"
run quarter figure two_link --time 0.25 -o "$tmp/quarter.png" "${small[@]}" || fail "figure --time 0.25 exited $?"
cmp -s "$tmp/default.png" "$tmp/quarter.png" || fail "the default figure is not the scene's figure time 0.25"

# --times: a stroboscope ending at the last time; it differs from the last pose alone.
run times figure two_link --times 0,0.5,1.0 -o "$tmp/strobe.png" "${small[@]}" ||
  fail "figure --times exited $?: $(cat "$tmp/times.err")"
read -r w h _ <<<"$(pnginfo "$tmp/strobe.png")"
[ "$w x $h" = "320 x 200" ] || fail "stroboscopic figure is $w x $h"
cmp -s "$tmp/strobe.png" "$tmp/t1.png" && fail "--times 0,0.5,1.0 is identical to --time 1.0 (no ghosts)"

# --scale 2 doubles the pixel size.
run scale figure two_link --time 1.0 --scale 2 -o "$tmp/s2.png" "${small[@]}" ||
  fail "figure --scale 2 exited $?: $(cat "$tmp/scale.err")"
read -r w h _ <<<"$(pnginfo "$tmp/s2.png")"
[ "$w x $h" = "640 x 400" ] || fail "figure --size 320x200 --scale 2 is $w x $h, expected 640 x 400"

# --transparent: the background (corners) has alpha 0, the mechanism stays opaque (without the
# grid, whose lines may pass through a corner).
run transparent figure two_link --time 1.0 --transparent --hide grid -o "$tmp/tr.png" "${small[@]}" ||
  fail "figure --transparent exited $?: $(cat "$tmp/transparent.err")"
read -r w h a1 a2 a3 a4 _ <<<"$(pnginfo "$tmp/tr.png")"
[ "$a1 $a2 $a3 $a4" = "0 0 0 0" ] || fail "transparent figure has corner alphas $a1 $a2 $a3 $a4"
python3 - "$tmp/tr.png" <<'PY' || fail "transparent figure: PNG has no alpha channel"
import struct, sys
d = open(sys.argv[1], "rb").read()
assert d[25] == 6, "colour type %d" % d[25]
PY

# --dpi: the PNG's pHYs chunk (pixels per metre, rounded) and the SVG / PDF page size in
# points (pixels * 72 / dpi); without --dpi a PNG has no pHYs and vectors are at 96 dpi.
phys() {
  python3 - "$1" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
pos = 8
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    if kind == b"pHYs":
        x, y, unit = struct.unpack(">IIB", data[pos + 8:pos + 17])
        print(x, y, unit)
        sys.exit(0)
    pos += 12 + n
print("none")
PY
}
run dpi figure two_link --dpi 300 -o "$tmp/dpi.png" "${small[@]}" || fail "figure --dpi 300 exited $?: $(cat "$tmp/dpi.err")"
[ "$(phys "$tmp/dpi.png")" = "11811 11811 1" ] || fail "figure --dpi 300: pHYs is $(phys "$tmp/dpi.png"), expected 11811 11811 1"
[ "$(phys "$tmp/t1.png")" = "none" ] || fail "figure without --dpi has a pHYs chunk"
run dpi_svg figure two_link --dpi 192 -o "$tmp/dpi.svg" "${small[@]}" || fail "figure --dpi 192 -o .svg exited $?: $(cat "$tmp/dpi_svg.err")"
grep -q 'width="120pt" height="75pt"' "$tmp/dpi.svg" || fail "SVG at --dpi 192 is not 120pt x 75pt: $(head -c 300 "$tmp/dpi.svg")"
run dpi_pdf figure two_link --dpi 192 -o "$tmp/dpi.pdf" "${small[@]}" || fail "figure --dpi 192 -o .pdf exited $?: $(cat "$tmp/dpi_pdf.err")"
grep -aq 'MediaBox \[ *0 0 120 75 *\]' "$tmp/dpi.pdf" || fail "PDF at --dpi 192 has no 120 x 75 pt MediaBox"
run svg96 figure two_link -o "$tmp/d96.svg" "${small[@]}" || fail "figure -o .svg exited $?"
grep -q 'width="240pt" height="150pt"' "$tmp/d96.svg" || fail "SVG without --dpi is not 240pt x 150pt (96 dpi)"
head -c 5 "$tmp/d96.svg" | grep -q '<?xml' || fail "figure -o x.svg did not write an SVG"
head -c 5 "$tmp/dpi.pdf" | grep -q '%PDF' || fail "figure -o x.pdf did not write a PDF"
[ "$(head -c 4 "$tmp/dpi.png" | tail -c 3)" = "PNG" ] || fail "figure -o x.png did not write a PNG"

# --crop [N]: trimmed to the content plus N pixels (default 12) before --scale; the same
# rectangle as PNG, SVG and PDF (page = pixels * 72 / dpi); the GL path crops alike.
run crop figure two_link --crop -o "$tmp/crop.png" || fail "figure --crop exited $?: $(cat "$tmp/crop.err")"
read -r cw ch ca _ <<<"$(pnginfo "$tmp/crop.png")"
{ [ "$cw" -lt 1600 ] || [ "$ch" -lt 1000 ]; } ||
  fail "figure --crop is $cw x $ch, not smaller than the 1600 x 1000 figure"
[ "$ca" = 255 ] || fail "figure --crop: the corner is not the opaque background"
run crop20 figure two_link --crop 20 -o "$tmp/crop20.png" || fail "figure --crop 20 exited $?"
read -r c20w c20h _ <<<"$(pnginfo "$tmp/crop20.png")"
[ $((c20w - cw)) -eq 16 ] && [ $((c20h - ch)) -eq 16 ] ||
  fail "figure --crop 20 is $c20w x $c20h, expected 16 px more than --crop ($cw x $ch) each way"
run crop_gl figure two_link --crop=20 --gl osmesa -o "$tmp/crop_gl.png" || fail "figure --crop --gl exited $?"
read -r gw gh _ <<<"$(pnginfo "$tmp/crop_gl.png")"
[ "$gw x $gh" = "$c20w x $c20h" ] || fail "figure --crop 20 --gl is $gw x $gh, expected $c20w x $c20h"
# A printed figure crops alike: the PNG at 96 dpi has the vector figure's picture (16 cm x 10 cm
# at 96 pixels per inch), whose page is 0.75 pt per pixel.
run crop96 figure two_link --crop 20 --dpi 96 -o "$tmp/crop96.png" || fail "figure --crop --dpi 96 exited $?"
read -r p96w p96h _ <<<"$(pnginfo "$tmp/crop96.png")"
run crop_svg figure two_link --crop 20 -o "$tmp/crop.svg" || fail "figure --crop -o .svg exited $?"
grep -q "width=\"$(python3 -c "print('%g' % ($p96w * 0.75))")pt\"" "$tmp/crop.svg" ||
  fail "SVG --crop 20 is not $p96w px wide at 0.75 pt per px: $(head -c 300 "$tmp/crop.svg")"
run crop_pdf figure two_link --crop 20 -o "$tmp/crop.pdf" || fail "figure --crop -o .pdf exited $?"
[ "$(pdfinfo "$tmp/crop.pdf" | awk '/^Page size:/ {print $3, $5}')" = "$(python3 -c "print('%g %g' % ($p96w * 0.75, $p96h * 0.75))")" ] ||
  fail "PDF --crop 20 is not $p96w x $p96h px at 0.75 pt per px: $(pdfinfo "$tmp/crop.pdf" | grep 'Page size')"
run crop_s2 figure two_link --crop 20 --scale 2 -o "$tmp/crop_s2.png" || fail "figure --crop --scale 2 exited $?"
read -r s2w s2h _ <<<"$(pnginfo "$tmp/crop_s2.png")"
[ $((s2w - 2 * c20w)) -ge -2 ] && [ $((s2w - 2 * c20w)) -le 2 ] ||
  fail "figure --crop 20 --scale 2 is $s2w px wide, expected about twice $c20w"

# Bad input: exit 2 with the message and the usage line; no file written.
bad() { usage_error figure "$@"; }
for ext in jpg bmp PNG.gz; do
  bad "option -o: .*'.*\.$ext'.*\.png, \.svg or \.pdf" two_link -o "$tmp/bad.$ext" "${small[@]}"
  [ -e "$tmp/bad.$ext" ] && fail "figure -o bad.$ext wrote a file"
done
bad "option -o: .*no extension.*\.png, \.svg or \.pdf" two_link -o "$tmp/noext" "${small[@]}"
[ -e "$tmp/noext" ] && fail "figure -o without extension wrote a file"
bad "option --dpi" two_link --dpi 0 -o "$tmp/bad.png"
bad "option --dpi" two_link --dpi 20000 -o "$tmp/bad.svg"
bad "\-\-dpi" two_link --dpi many -o "$tmp/bad.pdf"
bad "option --hud" two_link --hud -o "$tmp/bad.svg"
bad "option --crop: .*HUD" two_link --crop --hud -o "$tmp/bad.png"
bad "option --crop" two_link --crop 2000 -o "$tmp/bad.png"
bad "option --crop" two_link --crop=-3 -o "$tmp/bad.png"
bad "\-o FILE.png, FILE.svg or FILE.pdf" two_link
bad "\-\-time" two_link --time soon -o "$tmp/bad.png"
bad "\-\-times" two_link --times 0,,1 -o "$tmp/bad.png"
bad "\-\-times" two_link --times 0,x -o "$tmp/bad.png"
bad "\-\-scale" two_link --scale 0 -o "$tmp/bad.png"
bad "\-\-scale" two_link --scale 17 -o "$tmp/bad.png"
bad "8192" two_link --size 4000x4000 --scale 3 -o "$tmp/bad.png"
bad "\-\-size" two_link --size 320 -o "$tmp/bad.png"
bad "unknown option" two_link --frames 0:2 -o "$tmp/bad.png"
bad "exactly one SCENE" -o "$tmp/bad.png"
run bad figure no_such_scene -o "$tmp/bad.png"
[ $? -eq 2 ] || fail "figure no_such_scene: expected exit 2"
for f in bad.png bad.svg bad.pdf; do [ -e "$tmp/$f" ] && fail "a rejected figure wrote $f"; done

# An unwritable output: exit 1, the file named, no temporary file left.
touch "$tmp/plain_file"
run unwritable figure two_link -o "$tmp/plain_file/f.png" "${small[@]}"
status=$?
[ $status -eq 1 ] || fail "figure into an unwritable folder exited $status, expected 1"
grep -q "plain_file/f.png" "$tmp/unwritable.err" || fail "unwritable figure: message does not name the file: $(cat "$tmp/unwritable.err")"
leftovers=$(find "$tmp" -name '*.tmp*')
[ -z "$leftovers" ] || fail "temporary files left behind: $leftovers"

[ $failures -eq 0 ] && echo "figure_test: all passed"
exit $((failures > 0))
