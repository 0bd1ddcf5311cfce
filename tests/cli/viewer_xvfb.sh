#!/usr/bin/env bash
# `kinviz view` in a real window under Xvfb: it starts, takes mouse and key input sent with
# xdotool, and its screenshot shows the panel. $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool Xvfb xvfb
require_tool xdotool xdotool
require_tool python3 python3
require_tool ffmpeg ffmpeg # tests/cli/png_pixels.py decodes the screenshots with it
xvfb_pid=""
viewer_pid=""
# On exit: the viewer and the X server stopped, and the temporary folder removed.
cleanup() {
  [ -n "$viewer_pid" ] && kill "$viewer_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT

# A free display number: Xvfb refuses one that is taken, so try until one stays up.
display=""
for n in $(seq 71 120); do
  [ -e "/tmp/.X$n-lock" ] && continue
  Xvfb ":$n" -screen 0 1280x800x24 -nolisten tcp >"$tmp/xvfb.log" 2>&1 &
  xvfb_pid=$!
  for _ in $(seq 50); do
    if DISPLAY=":$n" xdotool getdisplaygeometry >/dev/null 2>&1; then
      display=":$n"
      break
    fi
    kill -0 "$xvfb_pid" 2>/dev/null || break
    sleep 0.1
  done
  [ -n "$display" ] && break
  kill "$xvfb_pid" 2>/dev/null
  wait "$xvfb_pid" 2>/dev/null
  xvfb_pid=""
done
if [ -z "$display" ]; then
  echo "FAIL: could not start Xvfb: $(cat "$tmp/xvfb.log")" >&2
  exit 1
fi
export DISPLAY=$display
unset SDL_VIDEODRIVER

value() { sed -n "s/^$1=//p" "$2"; }
# The screenshot checks decode PNGs with tests/cli/png_pixels.py (through ffmpeg).
cp "$(dirname "$0")/png_pixels.py" "$tmp/png_rows.py"

# 1. Starts, renders a few frames, quits by itself, writes its screenshot and state.
if timeout 60 "$kinviz" view two_link --size 800x500 --exit-after-frames 5 \
  --screenshot "$tmp/first.png" --state "$tmp/first.state" >"$tmp/out1" 2>"$tmp/err1"; then
  [ -s "$tmp/first.png" ] || fail "no screenshot written"
  [ "$(value frames "$tmp/first.state")" = 5 ] || fail "expected 5 frames: $(cat "$tmp/first.state")"
  [ "$(value layer.velocity "$tmp/first.state")" = 1 ] || fail "velocity layer should start on"
  python3 - "$tmp/first.png" <<'PY' || fail "screenshot does not show the panel"
import sys
sys.path.insert(0, sys.argv[1].rsplit("/", 1)[0])
from png_rows import rows
w, h, bpp, rows = rows(sys.argv[1])
assert (w, h) == (800, 500), (w, h)
# The light-grey panel background on the right.
panel = sum(1 for y in range(0, h, 4) for x in range(800 - 320, 800, 4)
            if all(abs(rows[y][bpp * x + k] - 240) <= 3 for k in range(3)))
total = len(range(0, h, 4)) * len(range(800 - 320, 800, 4))
assert panel > total // 3, (panel, total)
PY
else
  fail "view exited $?: $(cat "$tmp/err1")"
fi

# 2. Runs until q: a click on the velocity checkbox and the space key change its state.
rect=$(value widget.layer.velocity "$tmp/first.state")
IFS=, read -r x0 y0 x1 y1 <<<"$rect"
cx=$(python3 -c "print(int(($x0 + $x1) / 2))" 2>/dev/null)
cy=$(python3 -c "print(int(($y0 + $y1) / 2))" 2>/dev/null)
timeout 60 "$kinviz" view two_link --size 800x500 --screenshot "$tmp/second.png" \
  --state "$tmp/second.state" >"$tmp/out2" 2>"$tmp/err2" &
viewer_pid=$!
wid=$(timeout 20 xdotool search --sync --onlyvisible --name "kinviz view" | head -1)
if [ -z "$wid" ]; then
  fail "no viewer window appeared: $(cat "$tmp/err2")"
else
  sleep 0.5
  xdotool mousemove --window "$wid" "$cx" "$cy"
  sleep 0.3
  xdotool click 1
  sleep 0.5
  xdotool key space
  sleep 0.8
  xdotool key q
fi
wait "$viewer_pid"
status=$?
viewer_pid=""
[ "$status" = 0 ] || fail "view exited $status: $(cat "$tmp/err2")"
if [ -s "$tmp/second.state" ]; then
  [ "$(value layer.velocity "$tmp/second.state")" = 0 ] ||
    fail "the click at $cx,$cy did not turn the velocity layer off"
  [ "$(value playing "$tmp/second.state")" = 1 ] || fail "space did not start playback"
  python3 -c "import sys; sys.exit(0 if float('$(value time "$tmp/second.state")') > 0 else 1)" ||
    fail "time did not advance while playing"
  cmp -s "$tmp/first.png" "$tmp/second.png" && fail "the second screenshot equals the first"
else
  fail "no state written by the second run"
fi

# 3. The plot panel (--plot): a click in the plot sets the time its x stands for (to the
# pixel's resolution) and pauses playback; the screenshot shows the plot.
plot_args=(view two_link --size 1100x680 --plot coordinates.theta1.q,coordinates.theta2.q)
if timeout 60 "$kinviz" "${plot_args[@]}" --exit-after-frames 3 --state "$tmp/plot1.state" \
  >"$tmp/out3" 2>"$tmp/err3"; then
  IFS=, read -r ax0 ay0 ax1 ay1 <<<"$(value plot.area "$tmp/plot1.state")"
  IFS=, read -r xlo xhi <<<"$(value plot.x_range "$tmp/plot1.state")"
  px=$(python3 -c "print(round($ax0 + 0.3 * ($ax1 - $ax0)))")
  py=$(python3 -c "print(round(($ay0 + $ay1) / 2))")
  timeout 60 "$kinviz" "${plot_args[@]}" --play --screenshot "$tmp/plot2.png" \
    --state "$tmp/plot2.state" >"$tmp/out4" 2>"$tmp/err4" &
  viewer_pid=$!
  wid=$(timeout 20 xdotool search --sync --onlyvisible --name "kinviz view" | head -1)
  if [ -z "$wid" ]; then
    fail "no viewer window appeared with --plot: $(cat "$tmp/err4")"
  else
    sleep 0.5
    xdotool mousemove --window "$wid" "$px" "$py"
    sleep 0.3
    xdotool click 1
    sleep 0.5
    xdotool key q
  fi
  wait "$viewer_pid"
  status=$?
  viewer_pid=""
  [ "$status" = 0 ] || fail "view --plot exited $status: $(cat "$tmp/err4")"
  if [ -s "$tmp/plot2.state" ]; then
    [ "$(value playing "$tmp/plot2.state")" = 0 ] || fail "the click in the plot did not pause"
    t=$(value time "$tmp/plot2.state")
    python3 -c "
want = $xlo + ($px - $ax0) / ($ax1 - $ax0) * ($xhi - $xlo)
pixel = ($xhi - $xlo) / ($ax1 - $ax0)
assert abs($t - want) <= pixel, ($t, want, pixel)" ||
      fail "the click at x=$px set the time $t, not the time under the pointer"
    python3 - "$tmp/plot2.png" "$ax0" "$ay0" "$ax1" "$ay1" <<'PY' || fail "the screenshot shows no plot"
import sys
sys.path.insert(0, sys.argv[1].rsplit("/", 1)[0])
from png_rows import rows
w, h, bpp, rows = rows(sys.argv[1])
x0, y0, x1, y1 = (int(float(v)) for v in sys.argv[2:])
# The series' coloured lines inside the plot area, and the grey frame at its left edge.
coloured = sum(1 for y in range(y0, y1) for x in range(x0, x1)
               if max(rows[y][bpp * x:bpp * x + 3]) - min(rows[y][bpp * x:bpp * x + 3]) > 80)
assert coloured > 300, coloured
axis = sum(1 for y in range(y0, y1) if any(max(rows[y][bpp * x:bpp * x + 3]) < 225
                                           for x in range(x0 - 1, x0 + 3)))
assert axis > 0.8 * (y1 - y0), (axis, y1 - y0)
PY
  else
    fail "no state written by the --plot run"
  fi
else
  fail "view --plot exited $?: $(cat "$tmp/err3")"
fi

[ "$failures" = 0 ] && echo "viewer under Xvfb: ok"
exit $((failures > 0))
