#!/usr/bin/env bash
# docs/homework.md runs as a test: every `$ kinviz ...` line of its ```console blocks is run (in a
# scratch folder where docs/ is the source's), and the lines quoted under it must be the
# command's output, in order; a line "..." stands for any number of lines left out. A command
# whose block quotes nothing must succeed, and a figure it writes (-o FILE.png) must be a PNG.
# $1: the kinviz binary, $2: the source directory.
set -u
source "$(dirname "$0")/common.bash"
require_tool python3 python3

ln -s "$(cd "$2" && pwd)/docs" "$tmp/docs"
python3 - "$kinviz" "$2/docs/homework.md" "$tmp" <<'PY' || fail "docs/homework.md does not match the program"
import os, shlex, subprocess, sys

kinviz, doc, cwd = sys.argv[1:4]
kinviz = os.path.abspath(kinviz)
blocks, block, inside = [], None, False
for number, line in enumerate(open(doc, encoding="utf-8").read().split("\n"), 1):
    if line.startswith("```console"):
        inside, block = True, []
    elif inside and line.startswith("```"):
        inside = False
        blocks.append(block)
    elif inside:
        block.append((number, line))
assert not inside, "an unclosed ```console block"

def matches(expected, actual):
    """Whether the expected lines (with "..." gaps) are the actual lines."""
    def at(e, a):
        if e == len(expected):
            return a == len(actual)
        if expected[e] == "...":
            return any(at(e + 1, k) for k in range(a, len(actual) + 1))
        return a < len(actual) and actual[a] == expected[e] and at(e + 1, a + 1)
    return at(0, 0)

commands = 0
failures = 0
for block in blocks:
    runs = []
    for number, line in block:
        if line.startswith("$ "):
            runs.append((number, line[2:], []))
        else:
            assert runs, f"homework.md:{number}: output before any command"
            runs[-1][2].append(line.rstrip())
    for number, command, expected in runs:
        words = shlex.split(command)
        assert words[0] == "kinviz", f"homework.md:{number}: not a kinviz command: {command}"
        result = subprocess.run([kinviz] + words[1:], cwd=cwd, capture_output=True, text=True)
        commands += 1
        actual = [l.rstrip() for l in result.stdout.rstrip("\n").split("\n")]
        if result.returncode != 0:
            print(f"homework.md:{number}: '{command}' exited {result.returncode}: {result.stderr}")
            failures += 1
        elif expected and not matches(expected, actual):
            print(f"homework.md:{number}: '{command}' printed\n" + "\n".join(actual))
            failures += 1
        if "-o" in words and result.returncode == 0:
            out = os.path.join(cwd, words[words.index("-o") + 1])
            if not os.path.exists(out) or open(out, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
                print(f"homework.md:{number}: {out} is not a PNG")
                failures += 1
assert commands >= 9, f"only {commands} commands in docs/homework.md"
sys.exit(1 if failures else 0)
PY

exit $((failures > 0))
