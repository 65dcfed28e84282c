"""The Demo machinery: a plain drawing function and the ipywidgets controls that drive it.

A chapter's drawing function is plain matplotlib: ``draw_x(..., figure=None)`` takes
its axes from ``panels`` and returns the figure. Called by a chapter, it draws a new
figure. Driven by a live demo, it redraws into the demo's one persistent figure, whose
axes ``panels`` made on the first call and empties on each later one: that is several
times faster than building a figure, and it is all a chapter has to know.

The live demo (``Demo.widget``) is the controls above an ``ipywidgets.Image``. Its
first image is drawn at once, so that a page executed without a browser (nbval,
nbconvert, papermill, Voilà, the static site) holds it. After that a control's change
records the latest values and wakes a render thread, which draws them, renders the
figure with Agg (``Layers``: the still parts, such as ticks and their labels, and the
legends, tables and titles that say what they said before, are kept as pixels, and only
what moved is drawn again; a legend asked for again as it was is put back, not made
anew) and sends PNG bytes to the image. The change waits for that picture before the
kernel goes idle, and values that come in meanwhile replace each other: a fast drag
drops the values it had no time for, instead of queueing them. Once built, a demo freezes
what the kernel holds (``keep_full_collections_short``), so that the full garbage
collections a drag brings due walk only what was made since. A drawing function that makes
the live demo fast keeps its axes' limits and its legends' places fixed (an autoscaled
limit or a ``loc="best"`` legend follows the data, so it is drawn again every time)
and draws many like lines as one collection. There is no Output widget, no pyplot figure
and no ``interactive``, so nothing depends on mimicking Output widgets, which is what
makes nbclient stall (jupyter/nbclient#312).

``sample_calls`` lists calls with each control at its default and its extremes, which
the tests and benchmarks/widgets.py make headlessly.
"""

import gc
import html
import struct
import threading
import traceback
import weakref
import zlib
from collections.abc import Callable
from dataclasses import dataclass

import ipywidgets
import matplotlib.figure
import matplotlib.legend
import matplotlib.legend_handler
import matplotlib.table
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg

#: Dots per inch of a live demo's image: readable on a projector, quick to render and send.
DEMO_DPI = 80
#: The demos' one line of CSS: a slider's handle jumps to a clicked or keyed value, as the picture
#: does, instead of gliding there for 0.3 s (a glide repaints the page for every frame of it,
#: on the cores that are drawing the new picture).
DEMO_STYLE = ("<style>.quatedu-demo .noUi-state-tap .noUi-connect, .quatedu-demo .noUi-state-tap .noUi-origin"
              " { transition: none; }</style>")
#: zlib level of the PNG: 1 encodes several times faster than the default, a little larger.
PNG_COMPRESSION = 1
#: Seconds a control's change waits for its picture before the kernel goes on (see LiveFigure._changed).
PICTURE_WAIT = 1.0


@dataclass(frozen=True)
class Demo:
    """A drawing function and a factory for the ipywidgets controls that drive it.

    Where most of the picture stays while some controls move (the ``moving`` ones: a
    parameter t, say), a demo may also give ``picture(**the other controls, figure=None)``,
    which draws what stays and returns ``show(**the moving controls)``, which draws the
    rest in place: while only moving controls change, the live demo calls only ``show``.
    ``draw`` stays the one function a chapter calls; it is ``picture`` then ``show``.
    """

    draw: Callable
    controls: Callable[[], dict]
    picture: Callable | None = None
    moving: tuple[str, ...] = ()

    def widget(self):
        """The live demo: controls above, the figure below, redrawn on every change."""
        return LiveFigure(self.draw, self.controls(), self.picture, self.moving)

    def sample_calls(self):
        """Keyword arguments for draw: all defaults, then each control at its extremes."""
        controls = self.controls()
        defaults = {name: control.value for name, control in controls.items()}
        calls = [defaults]
        for name, control in controls.items():
            for value in _extremes(control):
                calls.append({**defaults, name: value})
        return calls


#: The artists a picture's ``show`` changes, marked by ``moves``: a live demo redraws only these.
MOVING = weakref.WeakSet()


def moves(*artists):
    """Mark the artists a picture's ``show`` updates (with ``set_data``, ``set_text``, ...): the
    live demo draws everything else once, and only these on each step. Returns the first artist,
    so that ``line = moves(ax.plot(...)[0])`` reads as the drawing it is."""
    for artist in artists:
        MOVING.add(artist)
    return artists[0] if artists else None


def new_figure(dpi=DEMO_DPI):
    """A figure drawn by Agg alone: pyplot never sees it, so no backend displays it by itself."""
    from matplotlib.figure import Figure

    figure = Figure(dpi=dpi)
    FigureCanvasAgg(figure)
    return figure


def panels(figure, figsize, *projections, width_ratios=None):
    """A figure and its axes, side by side: one per projection (``None`` for 2-D, ``"3d"``).

    Without a figure, a new pyplot figure of size ``figsize`` (inches). With one that has
    no axes yet, its axes are made; with one that has them, they are emptied of what the
    last call drew, their limits free again, and returned for a redraw.
    """
    if figure is None:
        import matplotlib.pyplot as plt

        figure = plt.figure(figsize=figsize)
    if len(figure.axes) != len(projections):
        figure.clear()
        figure.set_size_inches(figsize)
        grid = figure.add_gridspec(1, len(projections), width_ratios=width_ratios)
        for n, projection in enumerate(projections):
            keep_legends(figure.add_subplot(grid[0, n], projection=projection))
        keep_legends(figure)
    else:
        for axes in figure.axes:
            empty(axes)
    return figure, figure.axes[0] if len(projections) == 1 else list(figure.axes)


def remove_all(artists):
    """Take a list of artists off their axes and empty the list: what a picture's ``show`` drew
    the last time, before it draws again."""
    for artist in artists:
        artist.remove()
    artists.clear()


def empty(axes):
    """Remove what a drawing put on ``axes`` (lines, collections, patches, texts, images, tables,
    the legend), keeping its ticks, labels, view and frame: much quicker than ``axes.clear()``."""
    remove_all([*axes.lines, *axes.collections, *axes.patches, *axes.texts, *axes.images, *axes.tables])
    if axes.get_legend() is not None:
        axes.get_legend().remove()
    axes.set_prop_cycle(None)  # the next line takes the first colour again
    if axes.name != "3d":  # (every 3-D drawing sets its limits: autoscaling them would be wasted)
        axes.relim()  # forget the old data's extent: the next plot autoscales afresh
        axes.set_autoscale_on(True)  # and limits the last call set by hand are free again


def keep_legends(owner):
    """Let ``owner`` (an axes or a figure) hand back the legend its last drawing made, if the new one is alike.

    A redraw empties the axes and calls ``legend(...)`` again. When the legend it asks for
    has the same entries (labels, and handles that look the same, wherever their data are)
    and the same options as the one the last drawing made, that legend is put back instead
    of a new one: making a legend builds an artist for every entry and measures every text,
    a few milliseconds of each frame. Called by ``panels`` on the axes and figure it makes.
    """
    make = type(owner).legend.__get__(owner)  # matplotlib's own legend, bound to owner
    kept = {}

    def legend(*args, **options):
        handles, labels, rest = matplotlib.legend._parse_legend_args(
            owner.axes if isinstance(owner, matplotlib.figure.Figure) else [owner], *args, **options)
        key = (tuple(labels), tuple(_handle_look(h) for h in handles), _plain(rest))
        old = kept.get(key)
        if old is None:
            kept.clear()  # (only the latest is worth keeping)
            kept[key] = old = make(handles, labels, **rest)
        elif not _attached(old, owner):
            _attach(old, owner)
        return old

    owner.legend = legend


def _handle_look(handle):
    """How a legend entry's handle looks (its data do not matter: the legend draws its own sample)."""
    if isinstance(handle, tuple | list):
        return tuple(_handle_look(h) for h in handle)
    return _look(handle, skip=("xydata",))


def _plain(options):
    return tuple((name, _rounded(np.ravel(value)) if isinstance(value, np.ndarray)
                  else _plain(value) if isinstance(value, dict)
                  else repr(sorted(vars(value).items())) if isinstance(value, matplotlib.legend_handler.HandlerBase)
                  else repr(value))
                 for name, value in sorted(options.items(), key=lambda item: repr(item[0])))


def _attached(legend, owner):
    return legend in owner.legends if isinstance(owner, matplotlib.figure.Figure) else owner.get_legend() is legend


def _attach(legend, owner):
    """Put a removed legend back where ``legend()`` puts a new one (``remove`` unset its figure and axes)."""
    if isinstance(owner, matplotlib.figure.Figure):
        legend.set_figure(owner)
        owner.legends.append(legend)
        legend._remove_method = owner.legends.remove
    else:
        legend.axes = owner
        legend.set_figure(owner.get_figure(root=False))
        owner.legend_ = legend
        legend._remove_method = owner._remove_legend
    legend.stale = True


#: How many labels' pixels a live demo keeps: enough for every label of a frame and a few more.
LABELS_KEPT = 32


class Layers:
    """Render a live demo's figure in layers, redrawing only what changed.

    The still layer (the figure's and axes' backgrounds, frames, ticks and their labels,
    3-D panes) is rendered once and kept as pixels while the axes' limits, ticks and
    view stay as they were. The label layer (legends, tables and titles) is kept as pixels too,
    one patch per legend, table or title, for as long as what it says and where it stands stay
    the same. Each redraw then pastes the still layer, draws only what the drawing
    function made that is new (lines, surfaces, texts, a changed title or legend) and
    pastes the labels on top. Text is most of what Agg spends its time on: tick labels,
    legends and titles are nearly all of it.

    A legend placed by ``loc="best"`` is drawn afresh each time, since its place follows
    the data. Titles are placed again only when their extents change (placing one measures
    every tick label of its axes, as a whole draw does).
    """

    def __init__(self, figure):
        self.figure = figure
        self.still = None
        self.still_key = None
        self.labels = {}  # a label's key -> (left, top, its pixels)
        self.titled = {}  # axes -> (its titles' extents where they start, where they were placed)

    def _place_titles(self, axes, renderer):
        """Place the axes' titles as a whole draw would, measuring the tick labels only for new extents."""
        if axes._autotitlepos is False:
            return  # placed by hand
        extents = _title_extents(axes, renderer)
        placed = self.titled.get(axes)
        if extents is None or placed is None or placed[0] != extents:
            axes.apply_aspect()
            axes._update_title_position(renderer)  # what a whole draw does, for this axes alone
            placed = self.titled[axes] = (extents, [title.get_position() for title in _titles(axes)])
        for title, place in zip(_titles(axes), placed[1]):
            title.set_position(place)

    def render(self):
        canvas = self.figure.canvas
        key = _still_key(self.figure)
        if key != self.still_key:
            with _hidden(_moving_artists(self.figure), "animated", True):
                FigureCanvasAgg.draw(canvas)  # (animated artists are left out; Agg's own draw, whatever the canvas)
            self.still = canvas.copy_from_bbox(self.figure.bbox)
            self.still_key = key
            self.labels = {}  # labels stand where their axes put them: draw them again
            self.titled = {}
        renderer = canvas.get_renderer()
        for axes in self.figure.axes:
            self._place_titles(axes, renderer)
        labels = [(label, key) for label in _labels(self.figure) if (key := _label_key(label)) is not None]
        for label, key in labels:
            self.labels[key] = self.labels.pop(key, None) or _pixels_of(label, renderer)  # (the newest last)
        for key in list(self.labels)[:-LABELS_KEPT]:
            del self.labels[key]  # a label that says a slider's value would otherwise pile up
        canvas.restore_region(self.still)
        with _still_parts_hidden(self.figure), _hidden([label for label, _ in labels], "visible", False), \
                _titles_where_they_are(self.figure):
            self.figure.draw(renderer)
        for _, key in labels:
            _paste(renderer, *self.labels[key])
        # What the canvas shows is the figure as it is. (Hiding and showing its parts marked it stale:
        # a pyplot figure in interactive mode, such as an ipympl canvas, would ask to be drawn again.)
        self.figure.stale = False


def _titles(axes):
    return axes.title, axes._left_title, axes._right_title


def _title_extents(axes, renderer):
    """How low an axes' titles reach when they start from the top of the axes, as a draw starts them.

    A draw then lifts each title until its bottom clears what is above the axes (the still
    layer's business) and lines them up, so titles whose bottoms start where they started
    before end where they ended, whatever they say and however wide. (With an offset text
    above the y axis, what a title says decides whether it touches it: no key.)
    """
    if any(ax.yaxis.offsetText.get_visible() and ax.yaxis.offsetText.get_text() for ax in axes.figure.axes):
        return None
    extents = []
    for title in _titles(axes):
        title.set_position((title.get_position()[0], 1.0))
        box = title.get_window_extent(renderer) if title.get_text() else None
        extents.append(None if box is None else (title.get_position()[0], *_rounded((box.y0,))))
    return tuple(extents)


def _labels(figure):
    """The legends, tables and titles of a figure: what the label layer may keep as pixels."""
    for axes in figure.axes:
        yield from _titles(axes)
        if axes.get_legend() is not None:
            yield axes.get_legend()
        yield from axes.tables
    yield from figure.legends
    if figure._suptitle is not None:
        yield figure._suptitle


def _label_key(label):
    """What a label's pixels depend on, or None for one drawn afresh (hidden, empty or "best")."""
    if not label.get_visible():
        return None
    if isinstance(label, matplotlib.table.Table):
        return ("table", label._loc, _rounded(label.axes.bbox.bounds),
                *((position, cell.get_text().get_text(), _rounded(cell.get_facecolor()), _rounded(cell.get_edgecolor()),
                   _rounded((cell.get_width(), cell.get_height())), cell.visible_edges)
                  for position, cell in sorted(label.get_celld().items())))
    if isinstance(label, matplotlib.legend.Legend):
        if label._loc == 0:  # "best": its place depends on the data
            return None
        if label not in _LEGEND_LOOKS:
            _LEGEND_LOOKS[label] = tuple(_look(artist) for artist in _descendants(label))
        return ("legend", label._loc, _rounded(label.get_bbox_to_anchor().bounds), label._ncols, *_LEGEND_LOOKS[label])
    if not label.get_text():
        return None
    return ("text", _look(label), _rounded(label.get_transform().transform(label.get_position())))


#: How each legend's entries look, taken once: a legend is made whole by ``legend()`` (and put back
#: whole by ``keep_legends``); none of the course's drawings changes one afterwards.
_LEGEND_LOOKS = weakref.WeakKeyDictionary()

_LOOKS = ("text", "color", "facecolor", "edgecolor", "linewidth", "linestyle", "marker", "markersize",
          "markerfacecolor", "markeredgecolor", "alpha", "hatch", "fontsize", "fontfamily", "fontweight",
          "rotation", "horizontalalignment", "verticalalignment", "sizes", "xydata", "visible", "fillstyle",
          "markeredgewidth", "drawstyle", "dash_capstyle", "solid_capstyle", "label")


def _look(artist, skip=()):
    """How an artist looks, as plain values (numbers rounded, so that equal looks compare equal)."""
    look = [type(artist).__name__]
    for name in _LOOKS:
        if name in skip:
            continue
        getter = getattr(artist, f"get_{name}", None)
        if getter is not None:
            value = getter()
            look.append(_rounded(np.ravel(value)) if isinstance(value, np.ndarray) else repr(value))
    return tuple(look)


def _descendants(artist):
    for child in artist.get_children():
        yield child
        yield from _descendants(child)


def _pixels_of(label, renderer):
    """The label drawn alone on a clear canvas: (left, top, its RGBA pixels)."""
    renderer.clear()
    label.draw(renderer)
    box = label.get_window_extent(renderer)
    height, width = int(renderer.height), int(renderer.width)
    left, right = max(int(np.floor(box.x0)) - 2, 0), min(int(np.ceil(box.x1)) + 2, width)
    top, bottom = max(height - int(np.ceil(box.y1)) - 2, 0), min(height - int(np.floor(box.y0)) + 2, height)
    pixels = np.asarray(renderer.buffer_rgba())[top:bottom, left:right].copy()
    return left, top, pixels


def _paste(renderer, left, top, pixels):
    """Lay a label's pixels over the canvas (Agg's RGBA is not premultiplied: blend by alpha)."""
    below = np.asarray(renderer.buffer_rgba())[top:top + pixels.shape[0], left:left + pixels.shape[1]]
    alpha = pixels[..., 3:].astype(np.uint16)  # (in integers: 255 · 255 fits in 16 bits)
    below[..., :3] = ((pixels[..., :3] * alpha + below[..., :3] * (255 - alpha) + 127) // 255).astype(np.uint8)


class _titles_where_they_are:
    """Keep the axes' titles where they were placed for their texts: placing them measures every tick label."""

    def __init__(self, figure):
        self.figure = figure

    def __enter__(self):
        self.before = [(axes, axes._autotitlepos) for axes in self.figure.axes]
        for axes, _ in self.before:
            axes._autotitlepos = False

    def __exit__(self, *_):
        for axes, before in self.before:
            axes._autotitlepos = before


def _moving_artists(figure):
    for axes in figure.axes:
        yield from (*axes.lines, *axes.collections, *axes.patches, *axes.texts, *axes.images, *axes.tables)
        yield from (axes.title, axes._left_title, axes._right_title)
        if axes.get_legend() is not None:
            yield axes.get_legend()
    yield from (*figure.texts, *figure.legends)
    if figure._suptitle is not None:
        yield figure._suptitle


class _hidden:
    def __init__(self, artists, what, value):
        self.artists, self.what, self.value = list(artists), what, value

    def __enter__(self):
        self.before = [getattr(a, f"get_{self.what}")() for a in self.artists]
        for artist in self.artists:
            getattr(artist, f"set_{self.what}")(self.value)

    def __exit__(self, *_):
        for artist, before in zip(self.artists, self.before):
            getattr(artist, f"set_{self.what}")(before)


class _still_parts_hidden:
    def __init__(self, figure):
        self.figure = figure

    def __enter__(self):
        self.patches = _hidden([self.figure.patch, *(a.patch for a in self.figure.axes)], "visible", False)
        self.patches.__enter__()
        self.axes_on = [(axes, _axis_on(axes)) for axes in self.figure.axes]
        for axes, _ in self.axes_on:
            axes.set_axis_off()

    def __exit__(self, *_):
        for axes, on in self.axes_on:
            if on:
                axes.set_axis_on()
        self.patches.__exit__()


def _axis_on(axes):
    return axes._axis3don if axes.name == "3d" else axes.axison


def _still_key(figure):
    """What the still layer's pixels depend on: when any of it changes, render it again."""
    key = [tuple(figure.get_size_inches()), figure.dpi]
    for axes in figure.axes:
        key += [axes.name, _rounded(axes.get_position().bounds), _axis_on(axes), _rounded(axes.get_xlim()),
                _rounded(axes.get_ylim())]
        axes_of = [axes.xaxis, axes.yaxis] + ([axes.zaxis] if axes.name == "3d" else [])
        for axis in axes_of:
            formatter = axis.get_major_formatter()
            key += [axis.get_scale(), _rounded(axis.get_majorticklocs()), axis.get_label_text(),
                    type(formatter).__name__, tuple(getattr(formatter, "seq", ()) or ())]
        if axes.name == "3d":
            key += [_rounded(axes.get_zlim()), axes.elev, axes.azim, axes.roll, _rounded(axes._box_aspect)]
        else:
            key += [axes.get_aspect(), axes.xaxis_inverted(), axes.yaxis_inverted()]
    return key


def _rounded(values):
    """Nine significant digits: autoscaled limits wobble in their last bits from call to call."""
    return tuple(float(f"{value:.9g}") for value in values)


def png_of_canvas(figure):
    """What Agg last rendered of the figure, as PNG bytes (never bbox_inches="tight": that renders twice).

    Written here rather than by Pillow, which tries five filters on every row: a figure is
    mostly flat colour, which zlib packs as well unfiltered, in a third of the time.
    """
    pixels = np.asarray(figure.canvas.buffer_rgba())
    height, width, _ = pixels.shape
    rows = np.empty((height, 1 + 3 * width), np.uint8)  # each row: filter type 0 (none), then its pixels
    rows[:, 0] = 0
    rows[:, 1:].reshape(height, width, 3)[...] = pixels[..., :3]  # RGB (no transparency), copied once
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8 bits, RGB, deflate, no interlace
    return b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib.compress(rows, PNG_COMPRESSION)) \
        + _chunk(b"IEND", b"")


def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def keep_full_collections_short():
    """Move every object the kernel holds now into the garbage collector's permanent generation.

    A chapter's kernel holds a great many objects (sympy's expressions and caches, the
    chapter's figures, its data), and CPython's full collection walks every one of them.
    Each step of a demo leaves a few objects that outlive the young collections, so every
    twenty or so steps a full one comes due in the middle of a step and delays its picture
    by as long as that walk takes. Frozen (``gc.freeze``), the objects held now are left out
    of every later collection, which walks only what was made since. They are still freed
    when their last reference goes; only garbage in a reference cycle among them would stay,
    so what is garbage now is collected first. A live demo calls this once it is built.
    """
    gc.collect()
    gc.freeze()


class LiveFigure(ipywidgets.VBox):
    """A live demo's widget: its controls, an image of its persistent figure, and a message line."""

    def __init__(self, draw, controls, picture=None, moving=()):
        self.draw = draw
        self.controls = controls
        self.picture, self.moving = picture, moving
        self.shown = None  # (the picture's show, and the values it was drawn for)
        self.figure = new_figure()
        self.layers = Layers(self.figure)
        self.image = ipywidgets.Image(format="png")
        self.message = ipywidgets.HTML()  # a redraw's error shows here, not in whichever cell runs
        style = ipywidgets.HTML(DEMO_STYLE, layout=ipywidgets.Layout(display="none"))
        super().__init__([*controls.values(), self.image, self.message, style])
        self.add_class("quatedu-demo")
        self.render(self.values())  # the first image, now: a page executed without a browser keeps it
        self.renderer = LatestOnly(self.render, on_error=self._show_error)
        for control in controls.values():
            control.observe(self._changed, "value")
        keep_full_collections_short()

    def _changed(self, _change):
        """A control moved: the render thread draws the latest values, and the change waits for
        that picture (at most PICTURE_WAIT), so that the kernel says it is idle only once the
        picture is on its way. JupyterLab redraws its toolbar's kernel status at busy and at idle;
        after the picture, that redraw no longer keeps it waiting. And ipywidgets sends a
        control's next value only after the idle: during a drag, the values that came in
        meanwhile wait in the browser, where only the latest of them is kept."""
        self.renderer.submit(self.values())
        self.renderer.wait(PICTURE_WAIT)

    def values(self):
        return {name: control.value for name, control in self.controls.items()}

    def render(self, values):
        """Draw ``values`` into the figure and show it: PNG bytes straight from Agg's buffer."""
        if not _draws_into_a_figure(self.draw):
            self.image.value = _fresh_figure_png(self.draw, values)
            self.message.value = ""
            return
        self.draw_into_figure(values)
        self.layers.render()
        self.image.value = png_of_canvas(self.figure)
        self.message.value = ""

    def draw_into_figure(self, values):
        """Draw ``values`` into the figure: with a picture, drawn again only when a control other
        than the moving ones changed, then shown."""
        if self.picture is None:
            self.draw(**values, figure=self.figure)
            return
        kept = {name: value for name, value in values.items() if name not in self.moving}
        if self.shown is None or self.shown[1] != kept:
            self.shown = (self.picture(**kept, figure=self.figure), kept)
        self.shown[0](**{name: values[name] for name in self.moving})

    def _show_error(self, text):
        self.message.value = f"<pre style='color: #b00'>{html.escape(text)}</pre>"


def _draws_into_a_figure(draw):
    """Whether ``draw`` takes ``figure=`` (and so can redraw into the demo's persistent figure)."""
    import inspect

    return "figure" in inspect.signature(draw).parameters


def _fresh_figure_png(draw, values):
    """The slower way, for a drawing function that makes its own figure each time.

    The figure is closed at once, so no backend shows it by itself under some cell.
    """
    import matplotlib.pyplot as plt

    figure = draw(**values)
    try:
        figure.set_dpi(DEMO_DPI)
        figure.canvas.draw()
        return png_of_canvas(figure)
    finally:
        plt.close(figure)


class LatestOnly:
    """Call ``work(values)`` on a thread of its own, always with the latest values submitted.

    Values submitted while a call runs replace each other: the next call gets the last
    of them, the rest are dropped. The thread starts with the first submission.
    """

    def __init__(self, work, on_error=None):
        self.work = work
        self.on_error = on_error
        self._latest = None
        self._lock = threading.Lock()
        self._wake = threading.Event()
        self._idle = threading.Event()
        self._idle.set()
        self._thread = None

    def submit(self, values):
        with self._lock:
            self._latest = values
            self._idle.clear()
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, name="quatedu-demo", daemon=True)
                self._thread.start()
        self._wake.set()

    def _run(self):
        while True:
            self._wake.wait()
            self._wake.clear()
            with self._lock:
                values, self._latest = self._latest, None
            if values is not None:
                try:
                    self.work(values)
                except Exception:  # noqa: BLE001  (a thread has no caller to raise to: show it)
                    if self.on_error is None:
                        traceback.print_exc()
                    else:
                        self.on_error(traceback.format_exc())
            with self._lock:
                if self._latest is None:
                    self._idle.set()

    def wait(self, timeout=None):
        """Wait until the latest values submitted are done; False if ``timeout`` (s) passed first,
        or at once if called from the work itself, which cannot wait for itself."""
        if threading.current_thread() is self._thread:
            return False
        return self._idle.wait(timeout)


def _extremes(control):
    if isinstance(control.value, bool):
        return [not control.value]
    if hasattr(control, "min") and hasattr(control, "max"):
        return [control.min, control.max]
    if hasattr(control, "options"):
        options = list(control.options)
        return [o[1] if isinstance(o, tuple) else o for o in (options[0], options[-1])]
    return []


def slider(value, low, high, step, description):
    return ipywidgets.FloatSlider(
        value=value, min=low, max=high, step=step, description=description, continuous_update=True
    )
