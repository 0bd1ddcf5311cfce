#!/usr/bin/env bash
# Every command the docs show runs (tests/cli/doc_commands.py): each ```sh block of README.md
# and docs/**/*.md, with its outputs written and its quoted output matched.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3
require_tool ffmpeg ffmpeg
python3 "$src/tests/cli/doc_commands.py" "$kinviz" "$src"
