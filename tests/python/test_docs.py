"""A doc claim is a test: every ```python block of docs/python.md and docs/batch.md runs, each as
a script of its own in a fresh folder (which sees the source tree's assets/ and tests/), and
must exit 0; and the README's line that makes `import kinviz` work works, from the source tree."""
import os
import re
import subprocess
import sys

import pytest

SOURCE = os.environ.get("KINVIZ_SOURCE_DIR", "")
BUILD = os.environ.get("KINVIZ_BUILD_DIR", "")


def python_blocks(doc):
    text = open(os.path.join(SOURCE, doc), encoding="utf-8").read()
    found = []
    for m in re.finditer(r"^```python\n(.*?)^```", text, flags=re.S | re.M):
        found.append((doc + ":%d" % (text[:m.start()].count("\n") + 1), m.group(1)))
    return found


BLOCKS = [b for doc in ("docs/python.md", "docs/batch.md") for b in python_blocks(doc)]


def test_the_docs_have_examples():
    assert len([b for b in BLOCKS if b[0].startswith("docs/python.md")]) >= 8
    assert [b for b in BLOCKS if b[0].startswith("docs/batch.md")]


@pytest.mark.parametrize("where,code", BLOCKS, ids=[b[0] for b in BLOCKS])
def test_block_runs(tmp_path, where, code):
    for d in ("assets", "tests"):
        os.symlink(os.path.join(SOURCE, d), tmp_path / d)
    (tmp_path / "block.py").write_text(code)
    r = subprocess.run([sys.executable, "block.py"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, "%s:\n%s\n%s" % (where, code, r.stderr[-3000:])


def test_readme_line_makes_import_work():
    readme = open(os.path.join(SOURCE, "README.md"), encoding="utf-8").read()
    lines = [l for l in readme.splitlines() if l.startswith("PYTHONPATH=build/python python3")]
    assert len(lines) == 1, "the README shows one PYTHONPATH line"
    # The README's build folder is build/; this build's may be another one.
    line = lines[0].replace("build/python", os.path.join(BUILD, "python"), 1)
    line = line.replace("python3", sys.executable, 1)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    r = subprocess.run(["bash", "-c", line], cwd=SOURCE, capture_output=True, text=True, env=env)
    assert r.returncode == 0 and r.stdout.strip(), r.stderr
