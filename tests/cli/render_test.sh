#!/usr/bin/env bash
# kinviz render: frame ranges numbered as in the full run, byte-identical output across ranges
# and llvmpipe thread counts, --scale and the default text scale of large frames, videos ffprobe accepts, exit statuses, no temporary files left.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
require_tool ffmpeg ffmpeg # kinviz render --video runs it
require_tool ffprobe ffmpeg
small=(--size 320x200 --quiet)

# A frame range and the full run give the same bytes, under the full run's frame names.
run range render two_link --frames 10:14 -o "$tmp/A" "${small[@]}" ||
  fail "render --frames 10:14 exited $?: $(cat "$tmp/range.err")"
run full render two_link --duration 0.5 -o "$tmp/full" "${small[@]}" ||
  fail "render --duration 0.5 exited $?: $(cat "$tmp/full.err")"
[ "$(ls "$tmp/A" | tr '\n' ' ')" = "frame_0010.png frame_0011.png frame_0012.png frame_0013.png " ] ||
  fail "--frames 10:14 wrote: $(ls "$tmp/A" | tr '\n' ' ')"
[ "$(ls "$tmp/full" | wc -l)" -eq 15 ] || fail "--duration 0.5 at 30 fps wrote $(ls "$tmp/full" | wc -l) frames, expected 15"
for k in 0010 0011 0012 0013; do
  cmp -s "$tmp/A/frame_$k.png" "$tmp/full/frame_$k.png" ||
    fail "frame_$k.png of --frames 10:14 differs from the full run"
done
cmp -s "$tmp/full/frame_0000.png" "$tmp/full/frame_0014.png" && fail "frames 0 and 14 are identical (nothing moves?)"

# llvmpipe's thread count (read once per process) does not change a byte.
for n in 1 2; do
  LP_NUM_THREADS=$n run "threads$n" render two_link --frames 3:5 -o "$tmp/T$n" "${small[@]}" ||
    fail "LP_NUM_THREADS=$n render exited $?: $(cat "$tmp/threads$n.err")"
done
for k in 0003 0004; do
  cmp -s "$tmp/T1/frame_$k.png" "$tmp/T2/frame_$k.png" ||
    fail "frame_$k.png differs between LP_NUM_THREADS=1 and 2"
  cmp -s "$tmp/T1/frame_$k.png" "$tmp/full/frame_$k.png" ||
    fail "frame_$k.png with LP_NUM_THREADS=1 differs from the default run"
done

# --scale multiplies the pixel size, line widths and text; without it a render's text and
# lines grow by max(1, height / 720): --size 1440x1080 is --size 960x720 --scale 1.5.
pngsize() { python3 -c 'import struct,sys; print(*struct.unpack(">II", open(sys.argv[1],"rb").read()[16:24]))' "$1"; }
run scale2 render two_link --frames 0:1 --scale 2 -o "$tmp/S2" "${small[@]}" ||
  fail "render --scale 2 exited $?: $(cat "$tmp/scale2.err")"
[ "$(pngsize "$tmp/S2/frame_0000.png")" = "640 400" ] || fail "render --size 320x200 --scale 2 frame is $(pngsize "$tmp/S2/frame_0000.png")"
run auto render two_link --frames 0:1 --size 1440x1080 --quiet -o "$tmp/AUTO" || fail "render --size 1440x1080 exited $?"
run explicit render two_link --frames 0:1 --size 960x720 --scale 1.5 --quiet -o "$tmp/EXPL" || fail "render --scale 1.5 exited $?"
cmp -s "$tmp/AUTO/frame_0000.png" "$tmp/EXPL/frame_0000.png" ||
  fail "render --size 1440x1080 is not drawn at scale 1.5 (as --size 960x720 --scale 1.5)"
run unscaled render two_link --frames 0:1 --size 1440x1080 --scale 1 --quiet -o "$tmp/ONE" || fail "render --scale 1 exited $?"
cmp -s "$tmp/AUTO/frame_0000.png" "$tmp/ONE/frame_0000.png" && fail "render --scale 1 at 1080 rows equals the default (no growth)"

# Videos: ffprobe reads them and counts 12 frames (0.4 s at 30 fps).
for ext in mp4 webm gif; do
  if run "video_$ext" render two_link --duration 0.4 -o "$tmp/V$ext" --video "$tmp/v.$ext" "${small[@]}"; then
    frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
      -of csv=p=0 "$tmp/v.$ext" 2>"$tmp/ffprobe.err")
    [ "$frames" = "12" ] || fail "$ext: ffprobe counts '$frames' frames, expected 12: $(cat "$tmp/ffprobe.err")"
    size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$tmp/v.$ext")
    [ "$size" = "320,200" ] || fail "$ext: ffprobe reports size '$size', expected 320,200"
    [ "$(ls "$tmp/V$ext" | wc -l)" -eq 12 ] || fail "$ext: $(ls "$tmp/V$ext" | wc -l) PNG frames, expected 12"
  else
    fail "render --video v.$ext exited $?: $(cat "$tmp/video_$ext.err")"
  fi
done

# Bad options: exit status 2, a message naming the problem and the usage line.
bad() { usage_error render "$@"; }
bad "unknown option" two_link --bogus -o "$tmp/bad"
bad "\-\-frames" two_link --frames 5:2 -o "$tmp/bad"
bad "\-\-frames" two_link --frames 10 -o "$tmp/bad"
bad "selects no frame" two_link --frames 500:600 -o "$tmp/bad"
bad "\-\-fps" two_link --fps -3 -o "$tmp/bad"
bad "\-\-duration" two_link --duration 0 -o "$tmp/bad"
bad "\-\-samples" two_link --samples 0 -o "$tmp/bad"
bad "\-\-theme" two_link --theme blue -o "$tmp/bad"
bad "option --video: .*\.avi.*\.mp4, \.webm, \.gif" two_link --video "$tmp/x.avi" -o "$tmp/bad"
bad "option --video: .*\.mp4, \.webm, \.gif" two_link --video "$tmp/novideo" -o "$tmp/bad"
bad "\-\-scale" two_link --scale 0 -o "$tmp/bad"
bad "\-\-scale" two_link --scale 17 -o "$tmp/bad"
bad "exactly one SCENE" -o "$tmp/bad"
run bad render no_such_scene -o "$tmp/bad"
[ $? -eq 2 ] || fail "render no_such_scene: expected exit 2"
grep -q "no_such_scene" "$tmp/bad.err" || fail "render no_such_scene: message does not name it: $(cat "$tmp/bad.err")"
[ -e "$tmp/bad" ] && fail "a rejected render created its output folder"

# An output folder that cannot be created: exit 1, a message naming it, nothing half-written.
touch "$tmp/plain_file"
run unwritable render two_link --frames 0:2 -o "$tmp/plain_file/frames" "${small[@]}"
status=$?
[ $status -eq 1 ] || fail "render into an unwritable folder exited $status, expected 1"
grep -q "plain_file/frames" "$tmp/unwritable.err" || fail "unwritable folder: message does not name it: $(cat "$tmp/unwritable.err")"
run unwritable_video render two_link --frames 0:2 -o "$tmp/UV" --video "$tmp/plain_file/v.mp4" "${small[@]}"
status=$?
[ $status -eq 1 ] || fail "render --video into an unwritable folder exited $status, expected 1"
grep -q "plain_file/v.mp4" "$tmp/unwritable_video.err" || fail "unwritable video: message does not name it: $(cat "$tmp/unwritable_video.err")"

# No temporary file anywhere.
leftovers=$(find "$tmp" -name '*.tmp*')
[ -z "$leftovers" ] || fail "temporary files left behind: $leftovers"

[ $failures -eq 0 ] && echo "render_test: all passed"
exit $((failures > 0))
