#!/usr/bin/env bash
# Printed sizes (app/cli/print_size.hpp): a vector figure without --size is 16 cm x 10 cm with
# 9 pt labels; --size in lengths, --width and --font-size set the printed size and the label
# size; a PNG at --dpi has them at that resolution. A real LaTeX (pdflatex, texlive-latex-base)
# includes the figures at their natural size, and the label height is measured in the typeset
# PDF (pdftotext -bbox: a word's box is as tall as its font size). Bad lengths exit 2.
set -u
source "$(dirname "$0")/common.bash"
require_tool pdflatex texlive-latex-base
require_tool pdftotext poppler-utils
require_tool pdfinfo poppler-utils
require_tool pdfimages poppler-utils
require_tool python3 python3

# The page size of a PDF in points, "W H".
page() { pdfinfo "$1" | awk '/^Page size:/ {print $3, $5}'; }
near() { python3 -c "import sys; sys.exit(0 if abs($1 - $2) <= $3 else 1)"; }

run default figure two_link -o "$tmp/default.pdf" || fail "figure -o .pdf exited $?: $(cat "$tmp/default.err")"
read -r w h <<<"$(page "$tmp/default.pdf")"
# 16 cm = 453.54 pt, 10 cm = 283.46 pt, to the nearest pixel at 96 dpi (0.75 pt).
near "$w" 453.54 0.4 && near "$h" 283.46 0.4 || fail "default PDF is $w x $h pt, expected 16 cm x 10 cm (453.5 x 283.5)"
run narrow figure two_link --width 8.5cm --font-size 8pt -o "$tmp/narrow.pdf" ||
  fail "figure --width 8.5cm --font-size 8pt exited $?: $(cat "$tmp/narrow.err")"
read -r w h <<<"$(page "$tmp/narrow.pdf")"
near "$w" 240.94 0.4 && near "$h" 150.59 0.4 || fail "--width 8.5cm PDF is $w x $h pt, expected 240.9 x 150.6"
run sized figure two_link --size 12cmx80mm -o "$tmp/sized.svg" || fail "figure --size 12cmx80mm -o .svg exited $?"
grep -q 'width="340.5pt" height="226.5pt"' "$tmp/sized.svg" ||
  fail "SVG --size 12cmx80mm is not 340.5 x 226.5 pt (12 cm x 8 cm at whole pixels): $(head -c 300 "$tmp/sized.svg")"
# A PNG at 300 dpi, 8 cm wide: 945 pixels, pHYs 11811 pixels per metre.
# README's: --size 1000x650 --dpi 300 is 8.47 cm x 5.5 cm (240 x 156 pt) with 9 pt labels.
run readme_pdf figure two_link --size 1000x650 --dpi 300 -o "$tmp/readme.pdf" || fail "figure --size 1000x650 --dpi 300 -o .pdf exited $?"
[ "$(page "$tmp/readme.pdf")" = "240 156" ] || fail "--size 1000x650 --dpi 300 PDF is $(page "$tmp/readme.pdf") pt, expected 240 156"
run readme_png figure two_link --size 1000x650 --dpi 300 -o "$tmp/readme.png" || fail "figure --size 1000x650 --dpi 300 exited $?"
grep -q "(1000x650)" "$tmp/readme_png.out" "$tmp/readme_png.err" || fail "figure --size 1000x650 --dpi 300 is not 1000x650"
run png figure two_link --width 8cm --dpi 300 -o "$tmp/print.png" || fail "figure --width 8cm --dpi 300 exited $?"
grep -q "(945x591)" "$tmp/png.out" "$tmp/png.err" ||
  fail "figure --width 8cm --dpi 300: $(cat "$tmp/png.out" "$tmp/png.err"), expected 945x591"

# Each figure on its own page of a LaTeX document, at its natural size.
cat >"$tmp/doc.tex" <<'TEX'
\documentclass{article}
\usepackage[a4paper,margin=1cm]{geometry}
\usepackage{graphicx}
\pagestyle{empty}
\begin{document}
\noindent\includegraphics{default.pdf}\newpage
\noindent\includegraphics{narrow.pdf}\newpage
\noindent\includegraphics{print.png}\newpage
\noindent\includegraphics{readme.pdf}
\end{document}
TEX
(cd "$tmp" && pdflatex -interaction=nonstopmode -halt-on-error doc.tex >latex.log 2>&1) ||
  fail "pdflatex failed: $(tail -n 20 "$tmp/latex.log")"
pdftotext -bbox "$tmp/doc.pdf" "$tmp/doc.html" 2>"$tmp/pdftotext.err" || fail "pdftotext -bbox failed"
# The height of the point labels O, P, Q (one italic capital each; the tallest word, not a
# subscript P of v_P) on each page, in points.
heights=$(python3 - "$tmp/doc.html" <<'PY'
import re, sys
html = open(sys.argv[1]).read()
for page in html.split("<page ")[1:]:
    hs = [float(b) - float(a) for a, b, word in
          re.findall(r'yMin="([\d.]+)" xMax="[\d.]+" yMax="([\d.]+)">([^<]*)</word>', page)
          if word in ("O", "P", "Q")]
    print("%.2f" % max(hs) if hs else "none")
PY
)
read -r h_default h_narrow _ h_readme <<<"$(echo $heights)"
[ "$h_default" != none ] && near "$h_default" 9 0.3 ||
  fail "the default figure's point labels are $h_default pt tall in the typeset PDF, expected 9 pt"
[ "$h_narrow" != none ] && near "$h_narrow" 8 0.3 ||
  fail "the --font-size 8pt figure's point labels are $h_narrow pt tall in the typeset PDF, expected 8 pt"
grep -q "Overfull" "$tmp/doc.log" && fail "a figure does not fit the page: $(grep Overfull "$tmp/doc.log")"
[ "$h_readme" != none ] && near "$h_readme" 9 0.3 ||
  fail "the --size 1000x650 --dpi 300 figure's point labels are $h_readme pt tall, expected 9 pt"
# The PNG is typeset at its pHYs resolution: 945 pixels at 300 per inch, 8 cm wide.
pdfimages -list "$tmp/doc.pdf" | awk '$1 == 3 && $4 == 945 && $5 == 591 && $13 == 300 && $14 == 300 {ok = 1} END {exit !ok}' ||
  fail "the PNG is not typeset 945 x 591 pixels at 300 ppi: $(pdfimages -list "$tmp/doc.pdf")"

# Bad lengths: exit 2 with the reason.
usage_error figure "mixes pixels and lengths" two_link --size 12cmx800 -o "$tmp/bad.pdf"
usage_error figure "has no unit" two_link --width 8.5 -o "$tmp/bad.pdf"
usage_error figure "expected a number and one of the units mm, cm, in, pt" two_link --width 8.5km -o "$tmp/bad.pdf"
usage_error figure "expected a length from 4pt to 72pt" two_link --font-size 100pt -o "$tmp/bad.pdf"
usage_error figure "not with a printed size" two_link --width 8cm --scale 2 -o "$tmp/bad.png"
usage_error figure "expected 1 .. 8192" two_link --width 100cm --dpi 600 -o "$tmp/bad.png"
usage_error figure "not with --size" two_link --width 8cm --size 800x500 -o "$tmp/bad.png"
[ ! -e "$tmp/bad.pdf" ] && [ ! -e "$tmp/bad.png" ] || fail "a bad length left a file behind"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "printed sizes: pages, label heights in LaTeX and bad lengths checked"
