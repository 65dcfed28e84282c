"""Blitting: draw a figure whole once, keep its pixels, then draw only what moves over them.

This is matplotlib's own recipe for fast animation (its "Faster rendering by using blitting"
tutorial), on its public API: the artists marked with ``moves`` are set animated, so that a
whole draw leaves them out; the pixels of that draw are kept (``copy_from_bbox``) and the
moving artists drawn over them (``draw_artist``). A step puts the kept pixels back
(``restore_region``) and draws the moving artists again, in their new places.

Two things a whole draw does that a step does not: the moving artists are drawn over every
still one (a whole draw interleaves them by zorder, so a still legend a moving line crosses
is drawn over it there: mark such a legend as moving too); and the axes' titles keep the
places the whole draw gave them.
"""

import threading

from matplotlib.collections import Collection
from matplotlib.patches import Patch

from .moves import MOVING


class Blitter:
    """Draw ``figure`` whole (``draw_whole``), then, after its moving artists changed, only these (``draw_step``).

    Any whole draw of the figure's canvas, whoever asks for it (an ipympl canvas the browser
    asks to draw, say), keeps its pixels as the background and draws the moving artists over
    them: the canvas always shows the whole picture.
    """

    def __init__(self, figure):
        self.figure = figure
        self.moving = []  # the moving artists, in the order a whole draw draws them
        self.background = None
        self.lock = threading.RLock()  # a step and a whole draw's last part, one at a time
        figure.canvas.mpl_connect("draw_event", self._drawn)

    def draw_whole(self):
        """Mark the figure's moving artists animated and draw it from nothing (an ipympl canvas sends it too)."""
        with self.lock:
            found = self.figure.findobj(lambda artist: artist in MOVING)
            self.moving = sorted(found, key=self._drawing_order(found))
            for artist in self.moving:
                artist.set_animated(True)  # a whole draw leaves it out
            self.figure.canvas.draw()  # (then _drawn keeps the still pixels and draws the moving artists)

    def draw_step(self):
        """Put back the still pixels and draw the moving artists as they are now."""
        with self.lock:
            if self.background is None:
                self.draw_whole()
                return
            self.figure.canvas.restore_region(self.background)
            self.draw_moving()

    def _drawn(self, event):
        """After a whole draw of the canvas: keep its pixels, then draw the moving artists over them."""
        if not self.moving or event.canvas.is_saving():  # (a saved figure draws its animated artists itself)
            return
        with self.lock:
            self.background = event.canvas.copy_from_bbox(self.figure.bbox)
            self.draw_moving()

    def draw_moving(self):
        """Draw the moving artists over what the canvas holds, as a whole draw would draw them.

        A 3-D collection or patch is projected first (``do_3d_projection``), as ``Axes3D.draw``
        does before it draws anything; in a 3-D axes that orders its artists by depth
        (``computed_zorder``), the moving ones are ordered among themselves the same way, the
        farthest first. (A Line3D and a Text3D project themselves when drawn.)
        """
        by_axes = {}
        for artist in self.moving:
            by_axes.setdefault(artist.axes, []).append(artist)
        for axes, artists in by_axes.items():
            solids = [a for a in artists if isinstance(a, Collection | Patch) and hasattr(a, "do_3d_projection")
                      and a.get_visible()]
            depths = {artist: artist.do_3d_projection() for artist in solids}
            if depths and getattr(axes, "computed_zorder", False):
                places = sorted(artist.get_zorder() for artist in depths)
                for artist, zorder in zip(sorted(depths, key=depths.get, reverse=True), places):
                    artist.set_zorder(zorder)  # (as Axes3D.draw orders them)
                artists = sorted(artists, key=lambda artist: artist.get_zorder())
            for artist in artists:
                self.figure.draw_artist(artist)

    def _drawing_order(self, artists):
        """The order a whole draw draws ``artists`` in: by the zorder of what holds them in the
        figure (their axes, or themselves), then by their own zorder within an axes."""
        axes_order = {axes: n for n, axes in enumerate(self.figure.axes)}

        def key(artist):
            holder = artist.axes if artist.axes is not None else artist
            return holder.get_zorder(), axes_order.get(artist.axes, len(axes_order)), artist.get_zorder()

        return key
