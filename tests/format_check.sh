#!/usr/bin/env bash
# Fails when a tracked C++ source differs from what the project's .clang-format makes of it.
# usage: tests/format_check.sh CLANG_FORMAT SOURCE_DIR     (SOURCE_DIR: a git checkout)
set -euo pipefail
clang_format=$1
# require_tool NAME PACKAGE: as in the command-line tests (tests/cli/common.bash), a missing tool
# fails the test with one line naming it and its Debian package.
require_tool() {
  command -v "$1" >/dev/null 2>&1 && return 0
  echo "FAIL: $1 is not installed (Debian package $2, listed in packages.txt)" >&2
  exit 1
}
require_tool "$clang_format" clang-format
require_tool git git
cd "$2"
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "FAIL: $2 is not a git checkout: the format test checks the files git ls-files lists" >&2
  exit 1
fi
git ls-files -z '*.cpp' '*.hpp' | xargs -0 -r "$clang_format" --dry-run -Werror
