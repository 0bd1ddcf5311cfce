#!/usr/bin/env bash
# Fails when a tracked C++ source differs from what the project's .clang-format makes of it.
# usage: tests/format_check.sh CLANG_FORMAT SOURCE_DIR     (exit 77: not a git checkout, skipped)
set -euo pipefail
clang_format=$1
cd "$2"
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "format_check: $2 is not a git checkout; skipped"
  exit 77
fi
git ls-files -z '*.cpp' '*.hpp' | xargs -0 -r "$clang_format" --dry-run -Werror
