"""kinviz from Python: exact kinematics, dynamics, figures and animations of a scene.

    import kinviz
    arm = kinviz.Scene("two_link", set={"l1": 0.9})
    table = arm.evaluate(arm.times(0, 4.5, 0.01))      # {quantity path: numpy array}
    arm.figure(time=1.0, size="800x500")               # a Figure, shown inline in Jupyter

Every call runs what the command line runs (`kinviz eval`, `figure`, `plot`, `render`) in this
process, with the command's options as keyword arguments (docs/python.md).
"""

import base64

from . import _kinviz
from ._kinviz import SceneError, examples, number_text, version

__all__ = ["Scene", "Figure", "Animation", "SceneError", "examples", "number_text", "version"]

_MIME = {"png": "image/png", "svg": "image/svg+xml", "pdf": "application/pdf",
         "mp4": "video/mp4", "webm": "video/webm", "gif": "image/gif"}


class Figure:
    """The bytes of a figure or plot (PNG, SVG or PDF), shown inline by Jupyter."""

    def __init__(self, data, format):
        self.data = data
        self.format = format

    @property
    def mime_type(self):
        return _MIME[self.format]

    def save(self, path):
        """Writes the bytes to `path`."""
        with open(path, "wb") as f:
            f.write(self.data)

    def _repr_png_(self):
        return self.data if self.format == "png" else None

    def _repr_svg_(self):
        return self.data.decode("utf-8") if self.format == "svg" else None

    def _repr_pdf_(self):
        return self.data if self.format == "pdf" else None

    def __repr__(self):
        return f"<kinviz.Figure {self.format}, {len(self.data)} bytes>"


class Animation:
    """The bytes of an animation (MP4, WebM or GIF); Jupyter shows it as an HTML5 video (a GIF
    as an image)."""

    def __init__(self, data, format):
        self.data = data
        self.format = format

    @property
    def mime_type(self):
        return _MIME[self.format]

    def save(self, path):
        """Writes the bytes to `path`."""
        with open(path, "wb") as f:
            f.write(self.data)

    def _repr_html_(self):
        src = "data:%s;base64,%s" % (self.mime_type, base64.b64encode(self.data).decode("ascii"))
        if self.format == "gif":
            return '<img src="%s"/>' % src
        return '<video controls loop autoplay muted src="%s"></video>' % src

    def __repr__(self):
        return f"<kinviz.Animation {self.format}, {len(self.data)} bytes>"


class Scene(_kinviz.SceneBinding):
    """A scene: a built-in example's name or a scene file's path, with parameter overrides
    (`set={"l1": 0.9}` is `--set l1=0.9`). A SceneError carries the `file:line:col` message."""

    def __init__(self, source, set=None):
        if not isinstance(source, str):
            raise TypeError("source: expected an example's name or a scene file's path (str), "
                            "got %s" % type(source).__name__)
        if set is not None and not isinstance(set, dict):
            raise TypeError("option 'set': expected a dict {name: value}, got %s"
                            % type(set).__name__)
        super().__init__(source, set or {})
        self._set = dict(set or {})

    def with_set(self, **overrides):
        """The same scene with more overrides (`arm.with_set(l1=0.8)`)."""
        merged = dict(self._set)
        merged.update(overrides)
        return Scene(self.source, merged)

    def times(self, start=None, stop=None, step=None):
        """The instants `--times A:B:STEP` gives (A, A + STEP, ... up to B; default: the scene's
        span at its frame rate), as a numpy array."""
        start = self.start_time if start is None else start
        stop = self.end_time if stop is None else stop
        step = 1.0 / self.fps if step is None else step
        return _kinviz.time_list("%s:%s:%s" % (number_text(start), number_text(stop),
                                               number_text(step)))

    def figure(self, format="png", **options):
        """The figure `kinviz figure` draws with these options (time, size, theme, hide, ...)."""
        return Figure(self._figure(format, options), format)

    def plot(self, y, format="png", **options):
        """The plot `kinviz plot --y Y` draws (y: a quantity path or a list of them)."""
        options["y"] = y
        return Figure(self._plot(format, options), format)

    def animation(self, format="mp4", **options):
        """The video `kinviz render --video` makes with these options (fps, duration, size...)."""
        return Animation(self._animation(format, options), format)

    def _repr_png_(self):
        return self.figure("png", size="800x500").data

    def __repr__(self):
        extra = "".join(", %s=%r" % kv for kv in self._set.items())
        return "kinviz.Scene(%r%s)" % (self.source, extra)
