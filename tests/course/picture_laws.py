"""What a demo's picture promises its live demo: ``show`` moves only the artists marked with ``demo.moves``.

The live demo draws everything unmarked once, into a background, and only the marked
artists on each step (issue #30). So ``show`` must add no artist and remove none, and
leave every unmarked one as it was: the figure drawn without its marked artists, the
background, is the same picture whatever the moving controls say; and the marked artists
drawn over that background make the figure a whole draw makes.
"""

import numpy as np

from quatedu.course.demo import MOVING, new_figure


def _pixels(figure):
    figure.canvas.draw()
    return np.asarray(figure.canvas.buffer_rgba()).copy()


def _background(figure):
    """The figure drawn without its marked artists (``animated``, so that a draw leaves them out and
    still places them, titles and all): the live demo's background."""
    marked = [artist for artist in figure.findobj() if artist in MOVING]
    for artist in marked:
        artist.set_animated(True)
    try:
        return _pixels(figure)
    finally:
        for artist in marked:
            artist.set_animated(False)


#: The share of pixels a blitted frame may differ from a whole draw by (3-D depth order aside), as course_laws allows.
DIFFERING = 0.002


def _blitted(figure, background):
    """The figure as a blitting live demo draws it: its background restored, then each marked artist
    drawn over it (``restore_region`` and ``draw_artist``, after ``do_3d_projection`` for a 3-D one)."""
    canvas = figure.canvas
    canvas.restore_region(background)
    axes = figure.axes
    marked = [artist for artist in figure.findobj() if artist in MOVING]
    marked.sort(key=lambda artist: (axes.index(artist.axes) if artist.axes in axes else len(axes), artist.get_zorder()))
    for artist in marked:
        if hasattr(artist, "do_3d_projection"):
            artist.do_3d_projection()
        figure.draw_artist(artist)
    return np.asarray(canvas.buffer_rgba()).copy()


def _background_region(figure):
    """The live demo's background as a canvas region (``copy_from_bbox``), ready to restore."""
    _background(figure)
    return figure.canvas.copy_from_bbox(figure.bbox)


def assert_show_moves_only_marked_artists(demo, more_moving=()):
    """For each picture of the demo's sample calls (its still controls), ``show`` at every sample
    of the moving ones keeps the figure's artists (the same objects, none added or removed) and
    its background; the moving controls do move something; and the frame a blitting live demo
    draws (the background, then the marked artists over it) looks like the whole figure drawn.

    ``more_moving``: values of the moving controls to show too (a text box has no extremes to sample).
    """
    assert demo.picture is not None and demo.moving, "the demo has no picture and moving controls"
    calls = demo.sample_calls()
    moving = []
    for shown in [*({name: values[name] for name in demo.moving} for values in calls), *more_moving]:
        if shown not in moving:
            moving.append(shown)
    pictures = []
    for values in calls:
        kept = {name: value for name, value in values.items() if name not in demo.moving}
        if kept not in pictures:
            pictures.append(kept)
    for kept in pictures:
        figure = new_figure()
        show = demo.picture(**kept, figure=figure)
        assert show(**moving[0]) is figure
        background, first = _background(figure), _pixels(figure)  # (drawn once first: ticks are made as they are drawn)
        artists = figure.findobj()
        assert any(artist in MOVING for artist in artists), f"the picture at {kept} marks no artist"
        moved = False
        for values in [*moving[1:], moving[0]]:
            assert show(**values) is figure
            now = figure.findobj()
            assert len(now) == len(artists) and all(a is b for a, b in zip(now, artists)), \
                f"show({values}) added or removed artists (picture at {kept})"
            assert np.array_equal(_background(figure), background), \
                f"show({values}) changed an artist it does not mark (picture at {kept})"
            whole = _pixels(figure)
            moved = moved or not np.array_equal(whole, first)
            blitted = _blitted(figure, _background_region(figure))
            differing = np.mean(np.abs(blitted.astype(int) - whole).max(axis=-1) > 40)
            assert differing < DIFFERING, f"blitted, show({values}) differs from a whole draw in {differing:.2%} of the pixels"
        assert moved, f"no moving control changed the picture at {kept}"
