"""The module against the command line: the same numbers byte for byte (eval --csv, --json,
the dynamics of --q/--qd/--qdd), the same figure bytes, the same error messages; bad options
from Python as TypeError/ValueError naming the option; one scene used from several threads."""
import json
import math
import os
import re
import threading

import numpy
import pytest

import kinviz
from conftest import run_cli


def test_examples_are_the_cli_examples():
    listed = [line.split()[0] for line in run_cli("examples").stdout.decode().splitlines()]
    assert kinviz.examples() == listed


@pytest.mark.parametrize("name,times", [("two_link", "0:4.5:0.05"), ("spatial_arm", "0:2:0.01"),
                                        ("four_bar", "0:1:0.1")])
def test_csv_is_eval_csv_byte_for_byte(name, times):
    scene = kinviz.Scene(name)
    cli = run_cli("eval", name, "--times", times, "--csv").stdout.decode()
    assert scene.csv(times) == cli
    # The arrays hold the numbers the CSV prints, each printed the same.
    table = scene.evaluate(times)
    header, *rows = cli.splitlines()
    paths = header.split(",")
    assert paths == list(table) == scene.quantities()
    for c, path in enumerate(paths):
        column = table[path]
        assert column.shape == (len(rows),)
        for k, row in enumerate(rows):
            field = row.split(",")[c]
            v = column[k]
            assert (field == "" if not math.isfinite(v) else kinviz.number_text(v) == field), (path, k)


def test_one_instant_is_eval_json_with_set_and_frame():
    scene = kinviz.Scene("two_link", set={"a1": 0.8})
    cli = run_cli("eval", "two_link", "--time", "0.7", "--json", "--in", "F1", "--set",
                  "a1=0.8").stdout.decode()
    assert scene.json(0.7, frame="F1") == cli
    values = scene.evaluate(0.7, frame="F1")
    doc = json.loads(cli)
    assert values["time"] == 0.7
    assert values["coordinates.theta1.q"] == doc["coordinates"]["theta1"]["q"]
    # The CSV of one instant too.
    assert scene.csv(0.7, frame="F1") == run_cli(
        "eval", "two_link", "--time", "0.7", "--csv", "--in", "F1", "--set",
        "a1=0.8").stdout.decode()


def test_dynamics_are_eval_json_with_q_qd_qdd():
    scene = kinviz.Scene("two_link")
    names = scene.dynamics()["coordinates"]
    q = {names[0]: 0.4, names[1]: -0.3}
    qd = [0.5, 1.25]
    qdd = numpy.array([0.1, -2.0])
    d = scene.dynamics(q=q, qd=qd, qdd=qdd, time=0.5)
    given = lambda values: ",".join("%s=%s" % (n, kinviz.number_text(v)) for n, v in values)
    cli = json.loads(run_cli(
        "eval", "two_link", "--time", "0.5", "--json", "--q", given(q.items()), "--qd",
        given(zip(names, qd)), "--qdd", given(zip(names, qdd))).stdout)["dynamics"]
    assert [d["tau"][i] for i in range(len(names))] == [cli["tau"][n] for n in names]
    assert [d["h"][i] for i in range(len(names))] == [cli["bias"][n] for n in names]
    assert d["M"].tolist() == cli["mass_matrix"]
    assert d["energy"] == cli["energy"]
    assert d["M"].shape == (len(names), len(names))


@pytest.mark.parametrize("fmt,options,args", [
    ("png", {"size": "400x250"}, ["--size", "400x250"]),
    ("png", {"time": 1.5, "theme": "dark", "hide": ["traces"], "scale": 1.5, "size": "300x200"},
     ["--time", "1.5", "--theme", "dark", "--hide", "traces", "--scale", "1.5", "--size",
      "300x200"]),
    ("svg", {"width": "8cm", "font_size": "8pt"}, ["--width", "8cm", "--font-size", "8pt"]),
])
def test_figure_bytes_are_the_cli_figure(tmp_path, fmt, options, args):
    out = str(tmp_path / ("f." + fmt))
    run_cli("figure", "two_link", "-o", out, *args)
    data, cli = kinviz.Scene("two_link").figure(fmt, **options).data, open(out, "rb").read()
    if fmt == "svg":
        # cairo numbers its surfaces per process: the SVG's group is "surface1" in a fresh
        # process (the CLI's), "surfaceN" after N-1 drawings in this one; nothing else differs.
        data = re.sub(rb'id="surface\d+"', b'id="surface1"', data)
    assert data == cli


def test_pdf_figure_plot_and_animation():
    scene = kinviz.Scene("two_link")
    assert scene.figure("pdf").data.startswith(b"%PDF-")
    plot = scene.plot("coordinates.theta1.q", format="svg", size="640x400")
    assert b"<svg" in plot.data
    mp4 = scene.animation("mp4", duration=0.2, size="320x200")
    assert mp4.data[4:8] == b"ftyp"
    gif = scene.animation("gif", duration=0.1, size="160x100", fps=10)
    assert gif.data.startswith(b"GIF89a")


def test_jupyter_reprs():
    scene = kinviz.Scene("two_link")
    assert scene._repr_png_().startswith(b"\x89PNG\r\n\x1a\n")
    svg = scene.figure("svg", size="400x250")
    assert svg._repr_svg_().lstrip().startswith("<?xml") and svg._repr_png_() is None
    html = scene.animation("mp4", duration=0.1, size="160x100")._repr_html_()
    assert html.startswith("<video") and "data:video/mp4;base64," in html


def test_scene_error_carries_the_cli_message(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("title: bad\nframes:\n  - name: B\n    parent: Q\n    joint: revolute\n")
    expected = run_cli("check", str(path), check=False)
    assert expected.returncode == 2
    with pytest.raises(kinviz.SceneError) as e:
        kinviz.Scene(str(path))
    assert str(e.value) == expected.stderr.decode().strip()
    assert str(e.value).startswith("%s:%d:%d: " % (e.value.file, e.value.line, e.value.column))
    assert e.value.file == str(path) and e.value.line > 1
    assert isinstance(e.value, ValueError)
    with pytest.raises(kinviz.SceneError, match="not_a_scene"):
        kinviz.Scene("not_a_scene")


def test_bad_options_name_the_option():
    scene = kinviz.Scene("two_link")
    with pytest.raises(ValueError, match="unknown option 'sise'.*size"):
        scene.figure(sise="400x250")
    with pytest.raises(ValueError, match="unknown option 'o'"):
        scene.figure(o="x.png")
    with pytest.raises(TypeError, match="'size'.*bool"):
        scene.figure(size=True)
    with pytest.raises(TypeError, match="'transparent' is a flag"):
        scene.figure(transparent="yes")
    with pytest.raises(TypeError, match="'time'.*object"):
        scene.figure(time=object())
    with pytest.raises(ValueError, match="--theme must be light or dark, got 'purple'"):
        scene.figure(theme="purple")
    with pytest.raises(ValueError, match="format: 'bmp'"):
        scene.figure("bmp")
    with pytest.raises(ValueError, match="'time'.*finite"):
        scene.figure(time=float("nan"))
    with pytest.raises(TypeError, match="'times'"):
        scene.evaluate([[0, 1], [2, 3]])
    with pytest.raises(TypeError, match="'frame'"):
        scene.evaluate(0.5, frame=3)
    with pytest.raises(ValueError, match="--in 'Z' is not a frame"):
        scene.evaluate(0.5, frame="Z")
    with pytest.raises(ValueError, match="--times"):
        scene.evaluate("1:0:0.1")
    with pytest.raises(ValueError, match="'times'.*50,000,000 values"):
        scene.evaluate("0:5000:0.001")
    with pytest.raises(TypeError, match="'set'"):
        kinviz.Scene("two_link", set=[("a1", 1)])
    with pytest.raises(TypeError, match="source"):
        kinviz.Scene(3)
    with pytest.raises(kinviz.SceneError, match="a9"):
        kinviz.Scene("two_link", set={"a9": 1})
    with pytest.raises(ValueError, match="'qd': 1 values, expected 2"):
        kinviz.Scene("two_link").dynamics(qd=[1.0])
    with pytest.raises(ValueError, match="no inertia"):
        kinviz.Scene("four_bar").dynamics()


def test_one_scene_from_four_threads():
    scene = kinviz.Scene("spatial_arm")
    times = numpy.linspace(0, 2, 2001)
    serial_table = scene.evaluate(times)
    serial_figure = scene.figure("png", size="320x200", time=0.5).data
    results, errors = [None] * 4, []

    def work(i):
        try:
            table = scene.evaluate(times)
            figure = scene.figure("png", size="320x200", time=0.5).data
            results[i] = all(numpy.array_equal(table[p], serial_table[p], equal_nan=True)
                             for p in serial_table) and figure == serial_figure
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and results == [True] * 4


def test_heavy_calls_release_the_gil():
    scene = kinviz.Scene("spatial_arm")
    ticks = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1

    t = threading.Thread(target=count)
    t.start()
    try:
        scene.evaluate(scene.times(0, 10, 1e-4))
    finally:
        done.set()
        t.join()
    assert ticks[0] > 1000


def test_times_are_the_cli_grid():
    scene = kinviz.Scene("two_link")
    grid = scene.times(0, 1, 0.1)
    assert grid.tolist() == [float(x) for x in
                             (r.split(",")[0] for r in
                              run_cli("eval", "two_link", "--times", "0:1:0.1", "--csv")
                              .stdout.decode().splitlines()[1:])]
    assert len(scene.times()) == round((scene.end_time - scene.start_time) * scene.fps) + 1


def test_a_long_table_split_over_threads_is_the_one_thread_table():
    # 20,001 instants of spatial_arm (its state at t is a function of t alone) are evaluated on
    # several threads, each a run of rows; any run of the rows evaluated alone, on one thread,
    # gives the same numbers bit for bit (app/eval/quantity_table.hpp).
    scene = kinviz.Scene("spatial_arm")
    grid = scene.times(0, 2, 1e-4)
    table = scene.evaluate(grid)
    for first in (0, 6660, 10000, 13330, 19990):
        alone = scene.evaluate(grid[first:first + 11])
        for path, column in table.items():
            assert numpy.array_equal(column[first:first + 11], alone[path], equal_nan=True), path
