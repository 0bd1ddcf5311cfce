#!/usr/bin/env bash
# Compositions on the command line: `figure` of a scene with panels (PNG, SVG, PDF; --time gives
# one picture), `figure --plot` and `render --plot` (a plot panel beside the picture), and their
# bad input: usage errors naming the option, scene errors at file:line:col, exit status 2 and no
# file written. $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"

# A figure of panels: the whole figure in each format, at the panels' own size.
for ext in png svg pdf; do
  run "panels_$ext" figure euler_zxz_panels -o "$tmp/panels.$ext" ||
    fail "figure euler_zxz_panels -o panels.$ext exited $?: $(cat "$tmp/panels_$ext.err")"
  grep -q "4 panels" "$tmp/panels_$ext.out" || fail "panels.$ext: $(cat "$tmp/panels_$ext.out")"
done
grep -q "Euler angles" "$tmp/panels.svg" 2>/dev/null || grep -q "<svg" "$tmp/panels.svg" ||
  fail "panels.svg is no SVG"
head -c 4 "$tmp/panels.pdf" | grep -q "%PDF" || fail "panels.pdf is no PDF"
# --size is the whole figure; --time draws one picture.
run sized figure euler_zxz_panels -o "$tmp/sized.png" --size 1200x400 ||
  fail "figure --size 1200x400 exited $?"
grep -q "(1200x400, 4 panels)" "$tmp/sized.out" || fail "sized: $(cat "$tmp/sized.out")"
run single figure euler_zxz_panels -o "$tmp/single.png" --time 1 || fail "figure --time 1 exited $?"
grep -q "panels" "$tmp/single.out" && fail "figure --time drew panels: $(cat "$tmp/single.out")"
usage_error figure "option --size: composition: 4 panels" euler_zxz_panels -o "$tmp/no.png" \
  --size 200x200
usage_error figure "option --plot: not with a figure of panels" euler_zxz_panels -o "$tmp/no.png" \
  --plot coordinates.psi.q
[ -e "$tmp/no.png" ] && fail "a failed figure wrote its file"

# figure --panels: a figure of panels without `panels:` in the scene, one per instant, each
# captioned with its time; bad values are usage errors naming the option, exit 2, no file.
run strip figure slider_crank -o "$tmp/strip.png" --panels 0:1.5:0.5 ||
  fail "figure --panels 0:1.5:0.5 exited $?: $(cat "$tmp/strip.err")"
grep -q "4 panels" "$tmp/strip.out" || fail "strip: $(cat "$tmp/strip.out")"
run strip_svg figure slider_crank -o "$tmp/strip.svg" --panels 0,1,2 --columns 1 ||
  fail "figure --panels 0,1,2 --columns 1 exited $?: $(cat "$tmp/strip_svg.err")"
grep -q "3 panels" "$tmp/strip_svg.out" || fail "strip_svg: $(cat "$tmp/strip_svg.out")"
run replaced figure euler_zxz_panels -o "$tmp/replaced.png" --panels 0,3.5 ||
  fail "figure euler_zxz_panels --panels 0,3.5 exited $?"
grep -q "2 panels" "$tmp/replaced.out" || fail "replaced: $(cat "$tmp/replaced.out")"
usage_error figure "option --panels: time 9 is outside the scene's time span" slider_crank \
  -o "$tmp/no.png" --panels 0,9
usage_error figure "option --panels: time 'x' is not a number" slider_crank -o "$tmp/no.png" \
  --panels 0,x
usage_error figure "option --panels: '0:3:0.1' is 31 instants, expected at most 24 panels" \
  slider_crank -o "$tmp/no.png" --panels 0:3:0.1
usage_error figure "option --panels: not with --times" slider_crank -o "$tmp/no.png" \
  --panels 0,1 --times 0,1
usage_error figure "option --columns: the scene has no panels" slider_crank -o "$tmp/no.png" \
  --columns 2
usage_error figure "option --columns: 'two' is not a whole number" slider_crank -o "$tmp/no.png" \
  --panels 0,1 --columns two
usage_error figure "option --plot: not with a figure of panels" slider_crank -o "$tmp/no.png" \
  --panels 0,1 --plot coordinates.theta.q
usage_error figure "option --crop: not with a figure of panels" slider_crank -o "$tmp/no.png" \
  --panels 0,1 --crop
[ -e "$tmp/no.png" ] && fail "a failed figure --panels wrote its file"

# An unknown layer in a panel's hide: one line at its place, exit 2.
cat >"$tmp/hide.yaml" <<'YAML'
frames:
  - name: A
panels:
  list:
    - {time: 0, hide: [gird]}
YAML
run hide figure "$tmp/hide.yaml" -o "$tmp/hide.png"
status=$?
[ $status -eq 2 ] || fail "figure with hide: [gird] exited $status, expected 2"
grep -q "hide.yaml:5:24: panel hide: unknown layer 'gird' (did you mean 'grid'?)" "$tmp/hide.err" ||
  fail "hide: $(cat "$tmp/hide.err")"
[ -e "$tmp/hide.png" ] && fail "a failed panels figure wrote its file"

# The plot panel: a still and frames of a render.
run fplot figure two_link -o "$tmp/plot.svg" --plot coordinates.theta1.q,points.Q.velocity.x ||
  fail "figure --plot exited $?: $(cat "$tmp/fplot.err")"
run rplot render two_link -o "$tmp/frames" --frames 0:2 --size 800x640 --plot-under \
  --plot coordinates.theta1.q || fail "render --plot exited $?: $(cat "$tmp/rplot.err")"
[ -f "$tmp/frames/frame_0001.png" ] || fail "render --plot wrote no frame_0001.png"
usage_error render "option --plot: 'points.Q.velocty.x' is not a quantity of the scene (did you mean 'points.Q.velocity.x'?)" \
  two_link -o "$tmp/bad" --plot points.Q.velocty.x
usage_error render "option --plot: 'a,,b' has an empty quantity name" two_link -o "$tmp/bad" \
  --plot a,,b
usage_error render "option --plot-under: needs --plot" two_link -o "$tmp/bad" --plot-under
usage_error figure "option --hud: not with --plot" two_link -o "$tmp/no.png" --hud \
  --plot coordinates.theta1.q
usage_error figure "option --plot: the plot panel would be" two_link -o "$tmp/no.png" \
  --size 500x300 --plot coordinates.theta1.q
[ -e "$tmp/bad/frame_0000.png" ] && fail "a failed render wrote frames"
# A phase portrait beside the mechanism: the rocker's angle against the crank's, in degrees.
require_tool pdftotext poppler-utils
run fphase figure four_bar -o "$tmp/phase.pdf" --plot coordinates.theta4.q --plot-x coordinates.theta2.q \
  --plot-units deg --plot-ylabel "rocker theta_4 / \"deg\"" ||
  fail "figure --plot-x exited $?: $(cat "$tmp/fphase.err")"
pdftotext "$tmp/phase.pdf" "$tmp/phase.txt" || fail "pdftotext fails on phase.pdf"
grep -q "rocker" "$tmp/phase.txt" && grep -q "/ °" "$tmp/phase.txt" && grep -qx "360" "$tmp/phase.txt" ||
  fail "figure --plot-x: the plot's texts: $(tr '\n' ' ' <"$tmp/phase.txt")"
run rphase render four_bar -o "$tmp/phase_frames" --frames 0:2 --size 960x540 \
  --plot coordinates.theta4.q:deg --plot-x coordinates.theta2.q:deg --plot-xrange 0:360 ||
  fail "render --plot-x exited $?: $(cat "$tmp/rphase.err")"
[ -f "$tmp/phase_frames/frame_0001.png" ] || fail "render --plot-x wrote no frame_0001.png"
usage_error figure "option --plot-x: needs --plot QUANTITIES" four_bar -o "$tmp/no.png" \
  --plot-x coordinates.theta2.q
usage_error render "option --plot-units: 'grad' is not a unit of angles" four_bar -o "$tmp/bad" \
  --plot coordinates.theta4.q --plot-units grad
usage_error figure "option --plot-xrange: '0:' is not a range" four_bar -o "$tmp/no.png" \
  --plot coordinates.theta4.q --plot-xrange 0:
usage_error figure "option --plot-x: 'coordinates.theta2.qq' is not a quantity of the scene (did you mean 'coordinates.theta2.q'?)" \
  four_bar -o "$tmp/no.png" --plot coordinates.theta4.q --plot-x coordinates.theta2.qq
usage_error figure "option --plot: 'points.K.position.x:deg': 'points.K.position.x' is in m, not an angle" \
  four_bar -o "$tmp/no.png" --plot points.K.position.x:deg
usage_error figure "option --plot-yrange: needs --plot QUANTITIES" four_bar -o "$tmp/no.png" \
  --plot-yrange 0:1
[ -e "$tmp/no.png" ] && fail "a rejected figure wrote its output file"

# The viewer's --plot: bad input is a usage error before any window opens (no display needed).
usage_error view "option --plot: 'coordinates.theta1.qq' is not a quantity of the scene (did you mean 'coordinates.theta1.q'?)" \
  two_link --plot coordinates.theta1.qq
usage_error view "option --plot: the plot panel would be 207x500 pixels" two_link --size 800x500 \
  --plot coordinates.theta1.q
usage_error view "option --plot-under: needs --plot" two_link --plot-under

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "composition commands: ok"
