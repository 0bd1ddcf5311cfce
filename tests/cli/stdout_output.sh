#!/usr/bin/env bash
# Output to standard output: `figure -o /dev/stdout` writes the image alone to stdout (the
# "wrote" line goes to stderr) through a pipe or a redirection, never replacing /dev/stdout;
# messages about 5,000-byte paths are one short line.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"

"$kinviz" figure two_link --time 0.5 -o "$tmp/file.png" >"$tmp/file.out" 2>&1 ||
  fail "figure -o file exited $?: $(cat "$tmp/file.out")"
grep -q "^kinviz: wrote $tmp/file.png (" "$tmp/file.out" || fail "no wrote line on stdout: $(cat "$tmp/file.out")"

# Redirected to a file.
"$kinviz" figure two_link --time 0.5 -o /dev/stdout >"$tmp/redirected.png" 2>"$tmp/err" ||
  fail "figure -o /dev/stdout > file exited $?: $(cat "$tmp/err")"
cmp -s "$tmp/file.png" "$tmp/redirected.png" || fail "-o /dev/stdout > file is not the image alone"
grep -q "^kinviz: wrote /dev/stdout (" "$tmp/err" || fail "the wrote line is not on stderr: $(cat "$tmp/err")"
[ -L /dev/stdout ] || [ -c /dev/stdout ] || fail "/dev/stdout was replaced"
ls "$(dirname "$(readlink -f /dev/stdout 2>/dev/null || echo /dev/x)")"/.stdout.tmp-* >/dev/null 2>&1 &&
  fail "a temporary file was left next to stdout"

# Through a pipe.
"$kinviz" figure two_link --time 0.5 -o /dev/stdout 2>"$tmp/err" | cat >"$tmp/piped.png"
cmp -s "$tmp/file.png" "$tmp/piped.png" || fail "-o /dev/stdout | cat is not the image alone"

# compare names a 5,000-byte path in a short line.
long="$tmp/$(printf 'a/%.0s' $(seq 1 2490))x.png"
[ "${#long}" -gt 4990 ] || fail "the long path is only ${#long} bytes"
"$kinviz" compare "$long" "$tmp/file.png" >/dev/null 2>"$tmp/err"
status=$?
[ $status -eq 2 ] || fail "compare with a missing long path exited $status, expected 2"
[ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "compare: $(wc -l <"$tmp/err") lines"
[ "$(wc -c <"$tmp/err")" -lt 200 ] || fail "compare: $(wc -c <"$tmp/err") bytes: $(head -c 300 "$tmp/err")"
grep -q "bytes)" "$tmp/err" || fail "compare does not say how long the path is: $(cat "$tmp/err")"

exit $((failures > 0))
