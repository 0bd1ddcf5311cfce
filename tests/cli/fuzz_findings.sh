#!/usr/bin/env bash
# The findings of a grammar-aware fuzzing round, each from its few-line reproducer: a quintic
# track through huge keys, a flat sum of many terms, an output name that is also an input, an
# ancillary PNG chunk over the limits, a four-bar at its toggle, a frame folder named like a
# video.
# (Strict YAML and the messages are cases of tests/bad_inputs.) $1: the kinviz binary, $2: the
# source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

# 1. Quintic keys of 1e16 and 1.3e17: check, eval, figure answer finite numbers (the sparse solve
# crashed); the spline is linear in its values, so q(0.5) is 1e16 times that of a unit key.
for key in 1e16 '1.3e17'; do
  cat >"$tmp/quintic.yaml" <<YAML
time: {start: 0, end: 2, fps: 10}
frames:
  - name: B
    joint: {type: prismatic, axis: x, coordinate: q, motion: {keyframes: [[0, 0], [1, $key], [2, 0]], interpolation: quintic}}
YAML
  run check check "$tmp/quintic.yaml" || fail "check of a quintic key $key exited $?: $(cat "$tmp/check.err")"
  run eval eval "$tmp/quintic.yaml" --time 0.5 --json || fail "eval of a quintic key $key exited $?"
  python3 - "$tmp/eval.out" "$key" <<'PY' || fail "eval of a quintic key $key: numbers not finite or not scaled"
import json, math, sys
q = json.load(open(sys.argv[1]))["coordinates"]["q"]
key = float(sys.argv[2])
# The unit spline through (0,0), (1,1), (2,0) at t = 0.5, by hand: symmetry makes q'(1) = 0 and
# jerk continuity gives q''(1) = -20/3, so the first quintic piece gives q(0.5) = 19/48.
unit = {"q": 0.3958333333333333}
assert all(isinstance(q[k], (int, float)) and math.isfinite(q[k]) for k in ("q", "qd", "qdd")), q
assert abs(q["q"] / key - unit["q"]) < 1e-12, q
PY
  run figure figure "$tmp/quintic.yaml" --time 0.5 -o "$tmp/quintic.png" ||
    fail "figure of a quintic key $key exited $?: $(cat "$tmp/figure.err")"
done

# 2. A flat sum of 10,000 terms compiles and is checked at once; of a million terms (2 MB, under
# the 4 MiB file limit) it is a located error naming the limit, echoing 57 bytes of it.
python3 -c "
import sys
for n, name in ((5000, 'sum5k'), (1000000, 'sum1m')):
    open(sys.argv[1] + '/' + name + '.yaml', 'w').write(
        'time: {start: 0, end: 10, fps: 30}\nframes:\n  - name: B\n    joint: {type: revolute, '
        'axis: z, coordinate: q, motion: \"' + '+'.join(['t'] * n) + '\"}\n')
" "$tmp"
run check check "$tmp/sum5k.yaml" || fail "a sum of 5000 terms: check exited $?"
[ "$(wc -c <"$tmp/check.out")" -lt 2000 ] || fail "check echoes a long expression whole: $(wc -c <"$tmp/check.out") bytes"
grep -q "expression: t+t+t.*\.\.\. (9999 bytes)" "$tmp/check.out" || fail "check does not shorten the expression: $(head -c 400 "$tmp/check.out")"
run eval eval "$tmp/sum5k.yaml" --time 2 --json || fail "a sum of 5000 terms: eval exited $?"
python3 -c "import json,sys; q=json.load(open(sys.argv[1]))['coordinates']['q']; assert q['q']==10000 and q['qd']==5000, q" \
  "$tmp/eval.out" || fail "a sum of 5000 terms: wrong numbers"
run check check "$tmp/sum1m.yaml"
[ $? -eq 2 ] || fail "a sum of a million terms: check exited $?, expected 2"
[ "$(cat "$tmp/check.err")" = "$tmp/sum1m.yaml:4:62: in joint of frame 'B' motion 't+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t+t...': expression too long: 1999999 operations after folding constants, at most 10000 are supported (see docs/limits.md)" ] ||
  fail "a sum of a million terms: '$(head -c 400 "$tmp/check.err")'"

# 3. No command writes over one of its inputs, under any name of it: a usage error before any work.
"$kinviz" figure two_link --time 0.5 -o "$tmp/a.png" >/dev/null || fail "figure exited $?"
cp "$tmp/a.png" "$tmp/b.png"
ln -s "$tmp/a.png" "$tmp/link.png"
cp "$src/assets/scenes/two_link.yaml" "$tmp/scene.yaml"
cp "$tmp/scene.yaml" "$tmp/scene.orig"
ln -s "$tmp/scene.yaml" "$tmp/scene_link.png"
for diff in a.png b.png link.png; do
  run compare compare "$tmp/a.png" "$tmp/b.png" --diff "$tmp/$diff"
  [ $? -eq 2 ] || fail "compare --diff $diff (an input): exit status $?, expected 2"
  grep -q "option --diff: '.*$diff' is also an input of the command" "$tmp/compare.err" ||
    fail "compare --diff $diff: '$(cat "$tmp/compare.err")'"
done
cmp -s "$tmp/a.png" "$tmp/b.png" || fail "compare replaced an input"
usage_error figure "option -o: '$tmp/scene_link.png' is also an input of the command ('$tmp/scene.yaml')" \
  "$tmp/scene.yaml" -o "$tmp/scene_link.png"
usage_error plot "option -o: '$tmp/scene_link.png' is also an input of the command" \
  "$tmp/scene.yaml" -o "$tmp/scene_link.png" --y coordinates.theta1.q
ln -s "$tmp/scene.yaml" "$tmp/scene_link.gif"
usage_error render "option --video: '$tmp/scene_link.gif' is also an input of the command" \
  "$tmp/scene.yaml" --video "$tmp/scene_link.gif" -o "$tmp/frames"
cmp -s "$tmp/scene.yaml" "$tmp/scene.orig" || fail "a command replaced its scene"
[ ! -e "$tmp/frames" ] || fail "a rejected render created its output folder"

# 6. PNG limits of docs/limits.md: ancillary chunks of 16 MiB and 1000 in all are read, one byte
# or one chunk more is an invalid PNG (exit status 2).
python3 - "$tmp" <<'PY'
import struct, sys, zlib
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
def png(path, extra):
    ihdr = struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)
    idat = zlib.compress(b"\x00\xff\x00\x00\xff")
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + b"".join(extra) +
                chunk(b"IDAT", idat) + chunk(b"IEND", b""))
d = sys.argv[1]
text = lambda n: chunk(b"tEXt", b"k\x00" + b"x" * (n - 2))
png(d + "/big_ok.png", [text(16 << 20)])
png(d + "/big.png", [text((16 << 20) + 1)])
png(d + "/many_ok.png", [text(8)] * 1000)
png(d + "/many.png", [text(8)] * 1001)
png(d + "/plain.png", [])
PY
for ok in big_ok many_ok; do
  run compare compare "$tmp/plain.png" "$tmp/$ok.png" || fail "compare $ok.png (at the limit) exited $?: $(cat "$tmp/compare.err")"
done
run compare compare "$tmp/plain.png" "$tmp/big.png"
[ $? -eq 2 ] || fail "a 16 MiB + 1 ancillary chunk: exit status $?, expected 2"
grep -q "invalid PNG: ancillary chunk 'tEXt' at byte 33 has 16777217 bytes, more than the limit of 16777216 bytes (16 MiB)" "$tmp/compare.err" ||
  fail "a 16 MiB + 1 ancillary chunk: '$(cat "$tmp/compare.err")'"
run compare compare "$tmp/plain.png" "$tmp/many.png"
[ $? -eq 2 ] || fail "1001 ancillary chunks: exit status $?, expected 2"
grep -q "invalid PNG: ancillary chunk 'tEXt' at byte 20033 is one more than the limit of 1000 ancillary chunks" "$tmp/compare.err" ||
  fail "1001 ancillary chunks: '$(cat "$tmp/compare.err")'"

# 8. A non-Grashof four-bar whose crank reaches the toggle at t = 1 s at rest: there the loop's
# rates are not defined (null, rates_defined false, the text says so), never roundoff (they were
# 0 and -5.9e5); before it they are the closed form of the velocity loop equation.
cat >"$tmp/toggle.yaml" <<'YAML'
parameters: {a: 1.4, b: 0.6, c: 0.7, d: 1.0, th: 1.1000277069974402}
time: {start: 0, end: 2, fps: 30}
frames:
  - name: crank
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "th - 0.3*(t-1)^2"}
  - name: coupler
    parent: crank
    position: [a, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta3, motion: {solve: -3.0997}}
  - name: rocker
    position: [d, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta4, motion: {solve: 2.2219}}
loops:
  - name: L
    a: {frame: coupler, position: [b, 0, 0]}
    b: {frame: rocker, position: [c, 0, 0]}
    components: [x, y]
points:
  - {name: C, frame: rocker, position: [c, 0, 0]}
show:
  points: [C]
  velocity: [C]
  acceleration: [C]
YAML
run eval eval "$tmp/toggle.yaml" --time 1 --json || fail "eval at the toggle exited $?: $(cat "$tmp/eval.err")"
python3 - "$tmp/eval.out" <<'PY' || fail "eval at the toggle: rates not reported as undefined"
import json, sys
d = json.load(open(sys.argv[1]))
for name in ("theta3", "theta4"):
    q = d["coordinates"][name]
    assert q["qd"] is None and q["qdd"] is None, q
assert d["singularities"]["loop_toggle"]["rates_defined"] is False, d["singularities"]
assert d["singularities"]["loop_toggle"]["near_toggle"] is True
assert d["coordinates"]["theta2"]["qd"] == 0 and d["coordinates"]["theta2"]["qdd"] == -0.6
PY
run eval eval "$tmp/toggle.yaml" --time 1 || fail "eval (text) at the toggle exited $?"
grep -q "AT THE TOGGLE: the rates and accelerations of the loop (nan above) are not defined" "$tmp/eval.out" ||
  fail "the text at the toggle does not say the rates are undefined: $(grep -A3 singularities "$tmp/eval.out")"
run eval eval "$tmp/toggle.yaml" --time 0.5 --json || fail "eval before the toggle exited $?"
python3 - "$tmp/eval.out" <<'PY' || fail "eval before the toggle: rates are not the closed form"
import json, math, sys
d = json.load(open(sys.argv[1]))
c = d["coordinates"]
a, b, cc = 1.4, 0.6, 0.7
t2, t3, t4 = (c[n]["q"] for n in ("theta2", "theta3", "theta4"))
w2 = c["theta2"]["qd"]
# B + b e(th3_abs) = D + c e(th4), th3_abs = t2 + t3: differentiate, eliminate (Freudenstein).
p3 = t2 + t3
w3abs = a * w2 * math.sin(t4 - t2) / (b * math.sin(p3 - t4))
w4 = a * w2 * math.sin(p3 - t2) / (cc * math.sin(p3 - t4))
assert abs(c["theta4"]["qd"] - w4) < 1e-9 * max(1, abs(w4)), (c["theta4"]["qd"], w4)
assert abs(c["theta3"]["qd"] - (w3abs - w2)) < 1e-9 * max(1, abs(w3abs)), (c["theta3"]["qd"], w3abs - w2)
assert d["singularities"]["loop_toggle"]["rates_defined"] is True
PY
# Driven into the toggle at a nonzero crank rate (the rates there are unbounded: they were printed
# as 7.4e4 and 3.8e15): null too, never a number made of roundoff.
sed 's/motion: "th - 0.3\*(t-1)^2"/motion: "th + 0.5*(t-1)"/' "$tmp/toggle.yaml" >"$tmp/driven.yaml"
grep -q 'th + 0.5\*(t-1)' "$tmp/driven.yaml" || fail "the driven toggle scene was not made"
run eval eval "$tmp/driven.yaml" --time 1 --json || fail "eval driven into the toggle exited $?: $(cat "$tmp/eval.err")"
python3 - "$tmp/eval.out" <<'PY' || fail "eval driven into the toggle: rates not reported as undefined: $(head -c 600 "$tmp/eval.out")"
import json, sys
d = json.load(open(sys.argv[1]))
for name in ("theta3", "theta4"):
    q = d["coordinates"][name]
    assert q["qd"] is None and q["qdd"] is None, q
assert d["coordinates"]["theta2"]["qd"] == 0.5
assert d["singularities"]["loop_toggle"]["rates_defined"] is False, d["singularities"]
PY
for t in 1 0.9; do
  run figure figure "$tmp/toggle.yaml" --time $t -o "$tmp/toggle.png" ||
    fail "figure at t = $t (the toggle) exited $?: $(cat "$tmp/figure.err")"
done
run check check "$tmp/toggle.yaml" || fail "check of the toggle scene exited $?: $(cat "$tmp/check.err")"

# 9. A frame folder named like a video or a picture is a usage error pointing to --video or to
# figure, never a folder of that name.
for name in clip.gif clip.MP4 clip.webm; do
  usage_error render "option -o: '$tmp/$name' names a video, but -o is the folder for the PNG frames; expected --video $tmp/$name" \
    two_link -o "$tmp/$name" --frames 0:2
  [ ! -e "$tmp/$name" ] || fail "render -o $name made a folder of that name"
done
usage_error render "option -o: '$tmp/still.png' names a picture, but -o is the folder for the PNG frames; expected a folder name (kinviz figure -o $tmp/still.png draws one picture)" \
  two_link -o "$tmp/still.png" --frames 0:2
[ ! -e "$tmp/still.png" ] || fail "render -o still.png made a folder of that name"

# Found by the generated target: a frame at 1e15 made the ground grid a loop without end (its
# step below a double's spacing there) that took all memory. Now the figure is drawn, within 2 GB.
# Under AddressSanitizer (ASAN_OPTIONS set, as the CI's second stage does) an address-space cap
# leaves no room for its shadow memory: the bound is ASan's own RSS limit there.
for ext in png svg; do
  (
    if [ -n "${ASAN_OPTIONS:-}" ]; then
      export ASAN_OPTIONS="$ASAN_OPTIONS:hard_rss_limit_mb=2000"
    else
      ulimit -v 2000000
    fi
    timeout 20 "$kinviz" figure "$src/tests/fuzz/corpus/far_frame_grid.yaml" --size 200x130 \
      -o "$tmp/far.$ext" >"$tmp/far.out" 2>"$tmp/far.err"
  ) || fail "figure of a frame at 1e15 ($ext) exited $?: $(head -c 300 "$tmp/far.err")"
  [ -s "$tmp/far.$ext" ] || fail "figure of a frame at 1e15 wrote no $ext"
done

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all fuzz findings fixed"
