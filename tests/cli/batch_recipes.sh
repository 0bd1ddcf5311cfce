#!/usr/bin/env bash
# docs/batch.md's shell and Slurm recipes, run as they are written (each block the doc marks
# "run by tests/cli/batch_recipes.sh (NAME)"), with `kinviz` the built binary on PATH: the render
# in four parts with GNU parallel and as a Slurm array (each task run with its
# SLURM_ARRAY_TASK_ID) gives the one-process render's PNG frames byte for byte; the frames encoded
# once give the one-process video's decoded frames exactly; the parts' videos joined with
# ffmpeg's concat demuxer have every frame, each within 40 dB PSNR of the one-process video's;
# the batch of scenes and the sweeps write their files, each sweep's numbers those of one eval.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
require_tool parallel parallel
require_tool ffmpeg ffmpeg
mkdir -p "$tmp/bin"
ln -s "$(cd "$(dirname "$kinviz")" && pwd)/$(basename "$kinviz")" "$tmp/bin/kinviz"
export PATH="$tmp/bin:$PATH"
export PARALLEL_HOME="$tmp/parallel-home"

# block NAME: the text of docs/batch.md's block marked (NAME).
block() {
  python3 - "$src/docs/batch.md" "$1" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r"run by tests/cli/batch_recipes\.sh \(" + re.escape(sys.argv[2]) +
              r"\) -->\n```\w*\n(.*?)^```", text, flags=re.S | re.M)
if not m:
    sys.exit("docs/batch.md has no block (%s)" % sys.argv[2])
print(m.group(1), end="")
PY
}
# run_block NAME DIR [VAR=VALUE...]: runs the block in DIR with bash -e.
run_block() {
  local name=$1 dir=$2
  shift 2
  mkdir -p "$dir"
  block "$name" >"$tmp/$name.sh" || { fail "no block ($name)"; return 1; }
  (cd "$dir" && env "$@" bash -e "$tmp/$name.sh") >"$tmp/$name.out" 2>&1 ||
    { fail "block ($name) failed: $(tail -n 20 "$tmp/$name.out")"; return 1; }
}
# same_frames A B: the folders hold the same PNG files, byte for byte.
same_frames() {
  local a=$1 b=$2 n=0 f
  [ "$(ls "$a")" = "$(ls "$b")" ] || { fail "$b holds other files than $a"; return; }
  for f in "$a"/frame_*.png; do
    cmp -s "$f" "$b/$(basename "$f")" || fail "$b/$(basename "$f") differs from $f"
    n=$((n + 1))
  done
  [ $n -eq 40 ] || fail "$a holds $n frames, expected 40"
}
# decoded VIDEO: the MD5 of each decoded frame, one a line.
decoded() { ffmpeg -loglevel error -i "$1" -f framemd5 - | grep -v '^#' | awk -F, '{print $6}'; }

run_block one-process "$tmp/one"
run_block parallel-render "$tmp/par"
same_frames "$tmp/one/whole" "$tmp/par/frames"
for k in 0 1 2 3; do
  run_block render.sbatch "$tmp/slurm" SLURM_ARRAY_TASK_ID=$k
done
same_frames "$tmp/one/whole" "$tmp/slurm/frames"

run_block encode "$tmp/par"
[ "$(decoded "$tmp/par/encoded.mp4")" = "$(decoded "$tmp/one/whole.mp4")" ] ||
  fail "the frames encoded once are not the one-process video's frames"
run_block concat "$tmp/par"
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 "$tmp/par/joined.mp4")
[ "$frames" = 40 ] || fail "joined.mp4 has $frames frames, expected 40"
psnr=$(ffmpeg -hide_banner -i "$tmp/par/joined.mp4" -i "$tmp/one/whole.mp4" \
  -lavfi "psnr" -f null - 2>&1 | sed -n 's/.*PSNR.* min:\([0-9.inf]*\).*/\1/p')
python3 -c "import sys; sys.exit(0 if float('$psnr'.replace('inf','1e9') or 0) > 40 else 1)" ||
  fail "joined.mp4's worst frame is at PSNR '$psnr' dB of the one-process video, expected > 40"

run_block parallel-batch "$tmp/batch"
for s in two_link four_bar slider_crank; do
  [ -s "$tmp/batch/$s.png" ] || fail "the batch wrote no $s.png"
done
for a in 0.5 0.6 0.7 0.8; do
  "$kinviz" eval two_link --set a2=$a --time 1 --json >"$tmp/expected.json"
  cmp -s "$tmp/batch/a2_$a.json" "$tmp/expected.json" || fail "a2_$a.json is not eval's output"
done
for k in 0 37 99; do
  run_block sweep.sbatch "$tmp/sweep" SLURM_ARRAY_TASK_ID=$k
done
a2=$(awk 'BEGIN { print 0.5 + 0.005 * 37 }')
"$kinviz" eval two_link --set a2="$a2" --times 0:4.5:0.05 --csv >"$tmp/expected.csv"
cmp -s "$tmp/sweep/sweep_37.csv" "$tmp/expected.csv" || fail "sweep_37.csv is not eval's output"
[ -s "$tmp/sweep/sweep_0.csv" ] && [ -s "$tmp/sweep/sweep_99.csv" ] || fail "the sweep's files"

[ $failures -eq 0 ] || exit 1
echo "batch_recipes: ok"
