#!/usr/bin/env bash
# Hostile command-line input: each case gives one clear line and the right exit status at once
# (2 for bad input, 1 for a runtime failure), never a crash, a hang, a huge allocation or a
# replaced device. $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

# expect STATUS MESSAGE ARGS...: kinviz ARGS... exits STATUS with MESSAGE on stderr's first line.
expect() {
  local want=$1 message=$2
  shift 2
  timeout 20 "$kinviz" "$@" >"$tmp/out" 2>"$tmp/err"
  local status=$?
  [ $status -eq "$want" ] || fail "kinviz $*: exit status $status, expected $want: $(head -c 300 "$tmp/err")"
  [ "$(head -n 1 "$tmp/err")" = "$message" ] ||
    fail "kinviz ${*:0:4}: stderr is '$(head -c 300 "$tmp/err")', expected '$message'"
}

# Frame counts that overflow int: a usage error naming the option and the limit, not one frame.
expect 2 "kinviz: option --fps: 1e9 is out of range, expected a number in (0, 1000] (see docs/limits.md)" \
  render two_link --fps 1e9 -o "$tmp/r"
expect 2 "kinviz: option --duration: 1e308 is out of range, expected a number in (0, 1e+06] (see docs/limits.md)" \
  render two_link --duration 1e308 -o "$tmp/r"
expect 2 "kinviz: option --duration: 1000000 s at 1000 frames/s is more than 1000000 frames, expected at most 1000000 frames (see docs/limits.md)" \
  render two_link --duration 1e6 --fps 1000 -o "$tmp/r"
# The numbers of a message are the ones given, not rounded (1000.001 s, not 1000 s).
expect 2 "kinviz: option --duration: 1000.001 s at 1000 frames/s is more than 1000000 frames, expected at most 1000000 frames (see docs/limits.md)" \
  render two_link --duration 1000.001 --fps 1000 -o "$tmp/r"
[ ! -e "$tmp/r" ] || fail "a rejected render created its output folder"
expect 2 "kinviz: option --frames: '0x1:5' is not a frame range, expected A:B with 0 <= A < B (half-open)" \
  render two_link --frames 0x1:5 -o "$tmp/r"
expect 2 "kinviz: option --duration: 1e308 is out of range, expected a number in (0, 1e+06] (see docs/limits.md)" \
  view two_link --duration 1e308
# A scene whose own time span has too many frames: render says so at once (not 1e9 frames).
printf 'time: {start: 0, end: 1000, fps: 1000000}\n' >"$tmp/long.yaml"
expect 2 "$tmp/long.yaml:1:1: the scene's time span, 1000 s at 1000000 frames/s is more than 1000000 frames, expected at most 1000000 frames (see docs/limits.md); choose --duration or --fps" \
  render "$tmp/long.yaml" -o "$tmp/r"
[ ! -e "$tmp/r" ] || fail "a rejected render created its output folder"
rm -f "$tmp/long.yaml"

# Options: spelled as written, close suggestions only, strict decimal numbers, ranges up front.
expect 2 "kinviz: option -o needs a value" figure two_link -o
expect 2 "kinviz: unknown option '--nope'" figure two_link --nope
expect 2 "kinviz: unknown option '--tme' (did you mean '--time'?)" figure two_link --tme 1
expect 2 "kinviz: option --scale: 0.001 is out of range, expected a number in [0.25, 16] (see docs/limits.md)" \
  figure two_link --scale 0.001 -o "$tmp/s.png"
expect 2 "kinviz: option --time: '0x10' is not a number, expected a decimal number such as 2, 0.5 or 1e-3" \
  eval two_link --time 0x10
expect 2 "kinviz compare: option --tol: '0x10' is not a non-negative decimal number, expected e.g. 0, 2 or 0.5" \
  compare a.png b.png --tol 0x10
expect 2 "kinviz: option -o: the file name is empty, expected a path" figure two_link -o ''
long=$(printf 'a%.0s' $(seq 5000))
expect 2 "kinviz: option -o: 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...aaaaaaaaaaaaaaaaaaaaaaaaaa.png (5004 bytes)' is longer than 4095 bytes, expected a shorter path (see docs/limits.md)" \
  figure two_link -o "$long.png"
expect 2 "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...aaaaaaaaaaaaaaaaaaaaaaaaaaaaaa (5000 bytes):1:1: the path is 5000 bytes long, longer than the system allows (File name too long)" \
  check "$long"
[ -z "$(ls "$tmp")" ] || [ "$(ls "$tmp")" = "$(printf 'err\nout')" ] || fail "rejected commands left files: $(ls "$tmp")"

# A FIFO as a scene: refused at once instead of blocking.
mkfifo "$tmp/scene.yaml"
expect 2 "$tmp/scene.yaml:1:1: the scene is a FIFO, not a regular file, expected a YAML scene file" \
  check "$tmp/scene.yaml"
rm -f "$tmp/scene.yaml"

# A device as output is written in place (never replaced) and its error reported.
# (figure wants an extension: full.png is a symbolic link to /dev/full.)
ln -s /dev/full "$tmp/full.png"
expect 1 "kinviz: $tmp/full.png: cannot write: No space left on device" figure two_link -o "$tmp/full.png" --size 64x40
[ -c /dev/full ] || fail "/dev/full is no longer a character device"
[ -L "$tmp/full.png" ] || fail "the link to /dev/full was replaced"
rm -f "$tmp/full.png"

# The file size limit: an error, not death by SIGXFSZ, and no temporary left.
mkdir "$tmp/small"
(
  ulimit -f 4
  timeout 60 "$kinviz" figure two_link -o "$tmp/small/f.png" >"$tmp/out" 2>"$tmp/err"
  echo $? >"$tmp/status"
)
[ "$(cat "$tmp/status")" = 1 ] || fail "file size limit: exit status $(cat "$tmp/status"), expected 1"
grep -q "f.png: cannot write: File too large" "$tmp/err" || fail "file size limit: '$(cat "$tmp/err")'"
[ -z "$(ls -A "$tmp/small")" ] || fail "file size limit left $(ls -A "$tmp/small")"

# PNG headers that claim huge sizes: rejected before allocating (the limit below would be hit).
python3 - "$tmp" <<'PY'
import struct, sys, zlib
def chunk(t, d, n=None):
    return struct.pack('>I', len(d) if n is None else n) + t + d + struct.pack('>I', zlib.crc32(t + d))
sig = b'\x89PNG\r\n\x1a\n'
def ihdr(w, h): return chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 6, 0, 0, 0))
tail = chunk(b'IDAT', zlib.compress(b'\0' * 10)) + chunk(b'IEND', b'')
open(sys.argv[1] + '/30000.png', 'wb').write(sig + ihdr(30000, 30000) + tail)
open(sys.argv[1] + '/65536.png', 'wb').write(sig + ihdr(65536, 65536) + tail)
open(sys.argv[1] + '/chunk.png', 'wb').write(sig + ihdr(1, 1) + struct.pack('>I', 0x7ffffff0) + b'tEXtabcd')
w = h = 8192  # valid, 1-bit grey: 8 kB on disk, 256 MiB as RGBA
raw = (b'\0' + b'\0' * (w // 8)) * h
open(sys.argv[1] + '/8k.png', 'wb').write(sig + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 1, 0, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))
PY
# AddressSanitizer reserves terabytes of shadow address space at start, so a sanitizer build
# cannot run under `ulimit -v`: there the limits are left out (the decoder must still refuse the
# files before allocating, which ASan's own allocation limit then checks) and the out-of-memory
# case, which needs the limit, is run by the Release build only.
asan=0
if ldd "$kinviz" 2>/dev/null | grep -q libasan; then asan=1; fi
vlimit() { [ "$asan" = 1 ] || ulimit -v "$1"; }
for f in 30000 65536 chunk; do
  (
    vlimit 1000000
    "$kinviz" compare "$tmp/$f.png" "$tmp/$f.png" >"$tmp/out" 2>"$tmp/err"
    echo $? >"$tmp/status"
  )
  [ "$(cat "$tmp/status")" = 2 ] || fail "compare $f.png: exit status $(cat "$tmp/status"), expected 2: $(cat "$tmp/err")"
  grep -q "^kinviz compare: $tmp/$f.png: invalid PNG: " "$tmp/err" || fail "compare $f.png: '$(cat "$tmp/err")'"
done
# Out of memory is a clear error (exit 1), not an uncaught std::bad_alloc.
if [ "$asan" = 0 ]; then
  (
    ulimit -v 400000
    "$kinviz" compare "$tmp/8k.png" "$tmp/8k.png" >"$tmp/out" 2>"$tmp/err"
    echo $? >"$tmp/status"
  )
  [ "$(cat "$tmp/status")" = 1 ] || fail "out of memory: exit status $(cat "$tmp/status"), expected 1"
  grep -q "^kinviz: out of memory" "$tmp/err" || fail "out of memory: '$(cat "$tmp/err")'"
fi

# SIGTERM and SIGINT during a render leave no .NAME.tmp-PID files behind.
for sig in TERM INT; do
  rm -rf "$tmp/sig"
  # A background job of a script starts with SIGINT ignored (and kinviz keeps it so): restore it.
  python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execv(sys.argv[1], sys.argv[1:])' \
    "$kinviz" render two_link -o "$tmp/sig" --size 1280x720 --quiet >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 200); do
    [ -e "$tmp/sig/frame_0003.png" ] && break
    sleep 0.05
  done
  kill -s $sig $pid
  wait $pid
  status=$?
  [ $status -gt 128 ] || fail "SIG$sig: render exited $status, expected death by the signal"
  left=$(find "$tmp/sig" -name '.*tmp*' | head -3)
  [ -z "$left" ] || fail "SIG$sig left temporaries: $left"
done

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all robustness checks passed"
