# Shared set-up of the command-line tests (sourced; not a test itself).
# $1: the kinviz binary, $2: the source directory. Gives $kinviz, $src, a temporary folder $tmp
# removed on exit, fail MESSAGE (counts into $failures) and run NAME ARGS... (runs kinviz,
# keeps stdout/stderr in $tmp/NAME.out / .err, returns its status).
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
}
