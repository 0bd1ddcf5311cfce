#!/usr/bin/env bash
# kinviz figure -o .svg / .pdf / .png: every built-in example's SVG and PDF, rasterised by real
# renderers (rsvg-convert from librsvg2-bin, pdftoppm from poppler-utils), and its default PNG
# (the vector backend's drawing rasterised by cairo on the CPU) agree with its GL PNG
# (--gl osmesa) by `kinviz compare --metric perceptual` within the tolerance documented in
# docs/testing.md; the PDF's text is selectable (primes as primes) and its fonts are embedded
# subsets.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool rsvg-convert librsvg2-bin
require_tool pdftoppm poppler-utils
require_tool pdftotext poppler-utils
require_tool pdffonts poppler-utils
W=800 H=500
# Differing pixels allowed per image (anti-aliasing is ignored by the metric): 0.25% for the
# SVG, 1% for the PDF (poppler anti-aliases edges further from llvmpipe's 4x MSAA than librsvg),
# 0.5% for the CPU-raster PNG (cairo's exact coverage against 4x MSAA; measured at most 0.34%).
declare -A tol=([svg]=$((W * H / 400)) [pdf]=$((W * H / 100)) [cpu.png]=$((W * H / 200)))
# Every example, or every N-th with KINVIZ_EXAMPLES_EVERY=N (common.bash); two_link, which the
# checks below use, always.
examples=$(checked_examples)
[ -n "$examples" ] || fail "kinviz examples lists nothing"
for e in $examples; do
  # The reference: the GL raster, asked for explicitly (without --gl a PNG is the CPU raster).
  run "$e.png" figure "$e" --size ${W}x$H --gl osmesa -o "$tmp/$e.png" ||
    fail "figure $e --gl osmesa -o $e.png exited $?: $(cat "$tmp/$e.png.err")"
  for ext in cpu.png svg pdf; do
    run "$e.$ext" figure "$e" --size ${W}x$H -o "$tmp/$e.$ext" ||
      fail "figure $e -o $e.$ext exited $?: $(cat "$tmp/$e.$ext.err")"
  done
  rsvg-convert -w $W -h $H -b white "$tmp/$e.svg" -o "$tmp/$e.svg.png" || fail "rsvg-convert fails on $e.svg"
  pdftoppm -r 96 -scale-to-x $W -scale-to-y $H -png -singlefile "$tmp/$e.pdf" "$tmp/$e.pdf" ||
    fail "pdftoppm fails on $e.pdf"
  for ext in cpu.png svg pdf; do
    raster=$tmp/$e.$ext.png # the SVG's and PDF's rasterisation; the CPU raster is itself one
    [ "$ext" = cpu.png ] && raster=$tmp/$e.cpu.png
    run "cmp_$e.$ext" compare "$tmp/$e.png" "$raster" --metric perceptual --tol ${tol[$ext]} ||
      fail "$e.$ext differs from $e.png by more than ${tol[$ext]} pixels: $(grep perceptual "$tmp/cmp_$e.$ext.out")"
    echo "$e.$ext: $(grep perceptual "$tmp/cmp_$e.$ext.out" | head -1)"
  done
done

# The comparison can fail: another time of the same scene is another picture.
run other figure two_link --time 1.0 --size ${W}x$H -o "$tmp/other.svg" || fail "figure --time 1.0 -o .svg exited $?"
rsvg-convert -w $W -h $H -b white "$tmp/other.svg" -o "$tmp/other.png"
run cmp_other compare "$tmp/two_link.png" "$tmp/other.png" --metric perceptual --tol ${tol[svg]} &&
  fail "two_link at t = 1.0 passes as the figure at its figure time"

# PDF text is text: the legend and the labels can be searched and copied, in embedded subsets.
pdftotext "$tmp/two_link.pdf" "$tmp/two_link.txt" || fail "pdftotext fails on two_link.pdf"
for word in "position vector" "velocity" "trajectory"; do
  grep -q "$word" "$tmp/two_link.txt" || fail "two_link.pdf: no selectable text '$word': $(tr '\n' ' ' <"$tmp/two_link.txt")"
done
# Primes are the prime characters, in the PDF's text as on the picture: B′ and B″, not B' and B''.
run euler_pdf figure euler_zxz_panels -o "$tmp/euler_panels.pdf" || fail "figure euler_zxz_panels -o .pdf exited $?"
pdftotext "$tmp/euler_panels.pdf" "$tmp/euler_panels.txt" || fail "pdftotext fails on euler_panels.pdf"
for caption in "B′ after" "B″ after" "about x′" "about z″"; do
  grep -q "$caption" "$tmp/euler_panels.txt" || fail "euler_zxz_panels.pdf: no '$caption': $(tr '\n' ' ' <"$tmp/euler_panels.txt")"
done
grep -q "'" "$tmp/euler_panels.txt" && fail "euler_zxz_panels.pdf has an apostrophe: $(grep "'" "$tmp/euler_panels.txt")"
pdffonts "$tmp/two_link.pdf" >"$tmp/fonts.txt" || fail "pdffonts fails on two_link.pdf"
grep -q "DejaVuSans" "$tmp/fonts.txt" || fail "two_link.pdf does not use DejaVu Sans: $(cat "$tmp/fonts.txt")"
awk 'NR > 2 && ($(NF-4) != "yes" || $(NF-3) != "yes") { bad = 1 } END { exit bad }' "$tmp/fonts.txt" ||
  fail "two_link.pdf has fonts that are not embedded subsets: $(cat "$tmp/fonts.txt")"

[ $failures -eq 0 ] && echo "vector_figures: all passed"
exit $((failures > 0))
