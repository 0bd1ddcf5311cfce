# Shared set-up of the command-line tests (sourced; not a test itself).
# $1: the kinviz binary, $2: the source directory. Gives $kinviz, $src, a temporary folder $tmp
# removed on exit, fail MESSAGE (counts into $failures) and run NAME ARGS... (runs kinviz,
# keeps stdout/stderr in $tmp/NAME.out / .err, returns its status) and
# usage_error COMMAND EXPECT ARGS... (kinviz COMMAND ARGS... must exit 2 with EXPECT on one line
# of stderr that names kinviz COMMAND --help), checked_examples (the built-in examples a test goes over) and
# require_tool NAME PACKAGE (a tool the test needs; packages.txt lists its package).
kinviz=$1
src=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
run() {
  local name=$1
  shift
  "$kinviz" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"
  local status=$?
  # A crash (a signal, or a sanitizer's abort) shows its own report in the test's log: that is
  # where ./run-tests looks for LeakSanitizer's tracer crashes, and where a reader needs it.
  if [ $status -ge 128 ]; then
    echo "run $name: kinviz $* ended with status $status; its stderr:" >&2
    tail -n 40 "$tmp/$name.err" >&2
  fi
  return $status
}
usage_error() {
  local command=$1 expect=$2
  shift 2
  run bad "$command" "$@"
  local status=$?
  [ $status -eq 2 ] || fail "$command $* exited $status, expected 2"
  grep -q -- "$expect" "$tmp/bad.err" || fail "$command $*: stderr lacks '$expect': $(cat "$tmp/bad.err")"
  # One line, naming the command's --help (the usage itself only with --help).
  [ "$(wc -l <"$tmp/bad.err")" -eq 1 ] || fail "$command $*: stderr is not one line: $(cat "$tmp/bad.err")"
  grep -q "(kinviz $command --help shows the usage)$" "$tmp/bad.err" ||
    fail "$command $*: the line does not name kinviz $command --help: $(cat "$tmp/bad.err")"
}
# checked_examples: the names of the built-in examples a test goes over, one per line; with
# KINVIZ_EXAMPLES_EVERY=N every N-th only, and two_link always (the sanitizer build sets it: there
# the point is the memory checks of the same code, which a few examples exercise).
checked_examples() {
  "$kinviz" examples | awk -v n="${KINVIZ_EXAMPLES_EVERY:-1}" '(NR - 1) % n == 0 || $1 == "two_link" {print $1}'
}
# require_tool NAME PACKAGE: the test needs the program NAME, from the Debian package PACKAGE
# (listed in packages.txt, which ./run-tests installs); without it the test fails at once with
# one line naming both.
require_tool() {
  command -v "$1" >/dev/null 2>&1 && return 0
  echo "FAIL: $1 is not installed (Debian package $2, listed in packages.txt)" >&2
  exit 1
}
