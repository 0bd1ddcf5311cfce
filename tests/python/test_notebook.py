"""docs/kinviz.ipynb executes headless (jupyter nbconvert with the python3 kernel of
python3-ipykernel), and its outputs hold the scene, the plot and the figure as PNG images and the
animation as an HTML5 video."""
import base64
import json
import os
import shutil
import subprocess


def test_notebook_executes_and_shows_the_figures(tmp_path, source_dir):
    assert shutil.which("jupyter-nbconvert"), "jupyter-nbconvert missing: install the Debian " \
                                              "package jupyter-nbconvert"
    shutil.copy(os.path.join(source_dir, "docs", "kinviz.ipynb"), tmp_path / "in.ipynb")
    r = subprocess.run(["jupyter-nbconvert", "--to", "notebook", "--execute",
                        "--ExecutePreprocessor.timeout=120", "--output", "out.ipynb", "in.ipynb"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    nb = json.load(open(tmp_path / "out.ipynb"))
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    outputs = [o for c in code for o in c["outputs"]]
    assert not [o for o in outputs if o["output_type"] == "error"]
    pngs = [base64.b64decode(o["data"]["image/png"]) for o in outputs if "image/png" in
            o.get("data", {})]
    # The scene, the plot and the figure.
    assert len(pngs) == 3 and all(p.startswith(b"\x89PNG\r\n\x1a\n") for p in pngs)
    assert all(len(p) > 5000 for p in pngs)
    printed = "".join("".join(o.get("text", "")) for o in outputs if o["output_type"] == "stream")
    assert "fastest tip speed" in printed
    videos = ["".join(o["data"]["text/html"]) for o in outputs if "text/html" in o.get("data", {})]
    assert len(videos) == 1 and videos[0].startswith("<video") and "base64," in videos[0]
