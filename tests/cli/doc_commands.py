#!/usr/bin/env python3
"""Runs every command the docs show: each ```sh block of README.md and docs/**/*.md, as a user
would type it, with kinviz being the built binary. A block runs as one bash script (set -e) in a
fresh folder that sees the source tree's assets/, docs/ and tests/; it must exit 0 within its
time, and every file it names after -o, --video or --screenshot, or redirects its output to,
must exist and not be empty. Where the text quotes the output of a block (a ```text block right
after it), the block's standard output must be exactly that text.

A block is left out only with a reason, written on the line before it:
<!-- doc-test: skip: REASON --> (the set-up commands, a long fuzzing campaign, a viewer under
its own X server: each is run by the test named in its reason). ./run-tests is the test suite
itself and is left out of every block.

usage: doc_commands.py KINVIZ_BINARY SOURCE_DIR
"""
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```(\w*)\s*$")
SKIP = re.compile(r"<!--\s*doc-test:\s*skip:\s*(.+?)\s*-->")
OUTPUT_OPTIONS = ("-o", "--video", "--screenshot")


def blocks(path):
    """(line, language, text, skip reason, quoted output) of each fenced block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    found = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, lang = i, m.group(1)
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        body = "\n".join(lines[i + 1:j])
        reason = None
        k = start - 1
        while k >= 0 and not lines[k].strip():
            k -= 1
        if k >= 0:
            s = SKIP.search(lines[k])
            if s:
                reason = s.group(1)
        found.append([start + 1, lang, body, reason, None, j])
        i = j + 1
    # A ```text block right after a ```sh block quotes its output.
    for a, b in zip(found, found[1:]):
        if a[1] == "sh" and b[1] == "text":
            between = lines[a[5] + 1:b[0] - 1]
            if all(not x.strip() for x in between):
                a[4] = b[2] + "\n"
    return [(f[0], f[1], f[2], f[3], f[4]) for f in found]


def outputs(script):
    """The files a block writes: after -o, --video, --screenshot, or a > redirect."""
    files = []
    joined = script.replace("\\\n", " ")
    for line in joined.split("\n"):
        try:
            words = shlex.split(line, comments=True)
        except ValueError:
            continue
        for k, w in enumerate(words):
            if w in OUTPUT_OPTIONS and k + 1 < len(words):
                files.append(words[k + 1])
            elif w == ">" and k + 1 < len(words):
                files.append(words[k + 1])
            elif w.startswith(">") and len(w) > 1 and w[1] not in ">&":
                files.append(w[1:])
    return files


def main():
    kinviz, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    docs = [os.path.join(src, "README.md")] + sorted(
        glob.glob(os.path.join(src, "docs", "**", "*.md"), recursive=True))
    failures = ran = skipped = 0
    for doc in docs:
        name = os.path.relpath(doc, src)
        for line, lang, body, reason, quoted in blocks(doc):
            if lang != "sh" or "kinviz" not in body:
                continue
            where = f"{name}:{line}"
            if reason:
                skipped += 1
                print(f"skip {where}: {reason}")
                continue
            script = "\n".join(l for l in body.split("\n")
                               if not l.strip().startswith("./run-tests"))
            script = re.sub(r"(^|[\s;&|(])\./kinviz\b", r"\1kinviz", script, flags=re.M)
            with tempfile.TemporaryDirectory() as work:
                for d in ("assets", "docs", "tests"):
                    os.symlink(os.path.join(src, d), os.path.join(work, d))
                prologue = 'set -e\nkinviz() { "$KINVIZ_BIN" "$@"; }\n'
                env = dict(os.environ, KINVIZ_BIN=kinviz)
                try:
                    r = subprocess.run(["bash", "-c", prologue + script], cwd=work, env=env,
                                       capture_output=True, text=True, timeout=180)
                except subprocess.TimeoutExpired:
                    failures += 1
                    print(f"FAIL {where}: did not finish within 180 s", file=sys.stderr)
                    continue
                ran += 1
                if r.returncode != 0:
                    failures += 1
                    print(f"FAIL {where}: exit status {r.returncode}\n{script}\n"
                          f"{r.stderr[-2000:]}", file=sys.stderr)
                    continue
                for f in outputs(script):
                    p = os.path.join(work, f)
                    if not os.path.isfile(p) or os.path.getsize(p) == 0:
                        failures += 1
                        print(f"FAIL {where}: wrote no {f}", file=sys.stderr)
                if quoted is not None and r.stdout != quoted:
                    failures += 1
                    print(f"FAIL {where}: printed\n{r.stdout}\nwhere the doc quotes\n{quoted}",
                          file=sys.stderr)
    print(f"{ran} documented command blocks ran, {skipped} skipped with a reason")
    if ran < 10:
        print(f"FAIL: only {ran} blocks found", file=sys.stderr)
        failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
