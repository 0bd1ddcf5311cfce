#!/usr/bin/env bash
# tests/bad_inputs/NAME.yaml: `kinviz check NAME.yaml [ARGS from NAME.args]` exits 2 and prints
# exactly the one line in NAME.expected. $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"

cd "$src/tests/bad_inputs" || exit 1
count=0
for input in *.yaml *.urdf; do
  name=${input%.*}
  count=$((count + 1))
  extra=()
  [ -f "$name.args" ] && mapfile -t extra <"$name.args"
  timeout 20 "$kinviz" check "$input" "${extra[@]}" >"$tmp/out" 2>"$tmp/err"
  status=$?
  [ $status -eq 2 ] || fail "$name: exit status $status, expected 2"
  [ -f "$name.expected" ] || {
    fail "$name: no $name.expected"
    continue
  }
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$name: stderr has $(wc -l <"$tmp/err") lines"
  cmp -s "$tmp/err" "$name.expected" ||
    fail "$name: stderr is '$(head -c 400 "$tmp/err")', expected '$(head -c 400 "$name.expected")'"
  [ ! -s "$tmp/out" ] || fail "$name: printed on stdout: $(head -c 200 "$tmp/out")"
done
[ $count -ge 20 ] || fail "only $count bad inputs found"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s) in $count bad inputs" >&2
  exit 1
fi
echo "all $count bad inputs rejected with their exact message"
