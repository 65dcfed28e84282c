"""Live demos: a chapter's figure, and the controls that move it.

A chapter draws its demo's figure with plain matplotlib, in two parts:

- ``picture(**the other controls, figure=None)`` draws everything that stays while the
  moving controls move (axes, limits, ticks, legends, still curves), marks the artists
  that will move with ``moves`` (``line = moves(ax.plot(...)[0])``), and returns
- ``show(**the moving controls)``, which only updates those marked artists
  (``set_data``, ``set_verts``, ``set_text``, ...) and returns the figure.

``draw_x(..., figure=None)``, the function the chapter's page calls, is
``picture(...)(...)``: without a figure it draws a new one. ``panels`` lays out its axes
(with a figure, it clears it first). ``Demo(draw_x, controls, picture, moving=(...))``
binds them to ipywidgets controls; ``moving`` names the controls ``show`` takes.

The live demo (``Demo.widget()``, a ``LiveFigure``) is the controls above an
``ipywidgets.Image`` of one persistent figure. When a control that is not moving changes
(and at first) it calls ``picture`` then ``show``, draws the figure whole without the
moving artists and keeps those pixels; when only moving controls change it calls ``show``,
puts the kept pixels back and draws the moving artists over them (``Blitter``: matplotlib's
blitting). Its first image is drawn at once, so that a page executed without a browser
(nbval, nbconvert, Voilà, the static site) holds it. A change wakes a render thread that
keeps only the latest values (``LatestOnly``): a fast drag drops the values it had no
time for instead of queueing them, and the change waits for its picture before the kernel
goes idle. Once built, a demo freezes what the kernel holds (``keep_full_collections_short``).
A demo without a picture (or one that marks nothing) is drawn whole on every change.

``Demo.sample_calls`` lists calls with each control at its default and its extremes, which
the tests and benchmarks/widgets.py make headlessly.
"""

from collections.abc import Callable
from dataclasses import dataclass

import ipywidgets

from .blit import Blitter
from .figures import DEMO_DPI, new_figure, panels
from .garbage import keep_full_collections_short
from .latest_only import LatestOnly
from .live_figure import PICTURE_WAIT, LiveFigure
from .moves import MOVING, moves
from .png import png_of_canvas

__all__ = ["DEMO_DPI", "MOVING", "PICTURE_WAIT", "Blitter", "Demo", "LatestOnly", "LiveFigure",
           "keep_full_collections_short", "moves", "new_figure", "panels", "png_of_canvas", "slider"]


@dataclass(frozen=True)
class Demo:
    """A drawing function, a factory for the ipywidgets controls that drive it, and, for a
    live demo that moves only what moves, its ``picture`` and the names of its ``moving``
    controls (see the module's docstring). ``draw`` stays the one function a chapter calls."""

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
