"""The live demo's widget: its controls above an image of its one figure, and a line for errors."""

import html
import inspect

import ipywidgets

from .blit import Blitter
from .figures import DEMO_DPI, new_figure
from .garbage import keep_full_collections_short
from .latest_only import LatestOnly
from .png import png_of_canvas

#: The demos' one line of CSS: a slider's handle jumps to a clicked or keyed value, as the picture
#: does, instead of gliding there for 0.3 s (a glide repaints the page for every frame of it,
#: on the cores that are drawing the new picture).
DEMO_STYLE = ("<style>.quatedu-demo .noUi-state-tap .noUi-connect, .quatedu-demo .noUi-state-tap .noUi-origin"
              " { transition: none; }</style>")
#: Seconds a control's change waits for its picture before the kernel goes on (see LiveFigure._changed).
PICTURE_WAIT = 1.0


class LiveFigure(ipywidgets.VBox):
    """A live demo's widget: its controls, an image of its persistent figure, and a message line.

    With a picture: ``picture(**the other controls, figure=...)`` draws the figure when first
    shown and again whenever a control that is not moving changed; ``show(**the moving
    controls)`` moves what it marked, and only that is drawn again (``Blitter``). A picture that
    marks nothing, and a demo without one, are drawn whole on every change: slower, just as right.
    """

    def __init__(self, draw, controls, picture=None, moving=()):
        self.draw = draw
        self.controls = controls
        self.picture, self.moving = picture, moving
        self.shown = None  # (the picture's show, and the values of the other controls it was drawn for)
        self.figure = new_figure()
        self.blitter = Blitter(self.figure)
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
        """Draw ``values`` and show them: PNG bytes straight from Agg's buffer."""
        if not _draws_into_a_figure(self.draw):
            self.image.value = _fresh_figure_png(self.draw, values)
        else:
            self.draw_frame(values)
            self.image.value = png_of_canvas(self.figure)
        self.message.value = ""

    def draw_frame(self, values):
        """Draw ``values`` into the figure's pixels: the picture again only when a control that
        is not moving changed (or the first time), else its ``show`` and only what moved."""
        if self.picture is None:
            self.draw(**values, figure=self.figure)
            self.figure.canvas.draw()
            return
        kept = {name: value for name, value in values.items() if name not in self.moving}
        moving = {name: values[name] for name in self.moving}
        if self.shown is None or self.shown[1] != kept:
            self.shown = None  # (until it is drawn: a picture that fails is tried again next time)
            show = self.picture(**kept, figure=self.figure)
            show(**moving)
            self.blitter.draw_whole()
            self.shown = (show, kept)
            return
        self.shown[0](**moving)
        if self.blitter.moving:
            self.blitter.draw_step()
        else:  # a picture that marked nothing: whatever show changed, a whole draw shows it
            self.figure.canvas.draw()

    def _show_error(self, text):
        self.message.value = f"<pre style='color: #b00'>{html.escape(text)}</pre>"


def _draws_into_a_figure(draw):
    """Whether ``draw`` takes ``figure=`` (and so can redraw into the demo's persistent figure)."""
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
