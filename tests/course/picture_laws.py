"""What a demo's picture promises its live demo: ``show`` moves only the artists marked with ``demo.moves``.

The live demo draws everything unmarked once, into a background, and only the marked
artists on each step (issue #30). So ``show`` must add no artist and remove none, and
leave every unmarked one as it was: the figure drawn without its marked artists, the
background, is the same picture whatever the moving controls say.
"""

import numpy as np

from quatedu.course.demo import MOVING, new_figure


def _pixels(figure):
    figure.canvas.draw()
    return np.asarray(figure.canvas.buffer_rgba()).copy()


def _background(figure):
    """The figure drawn without its marked artists (and so without what they hold): the live demo's background."""
    marked = [artist for artist in figure.findobj() if artist in MOVING]
    shown = [artist.get_visible() for artist in marked]
    for artist in marked:
        artist.set_visible(False)
    try:
        return _pixels(figure)
    finally:
        for artist, visible in zip(marked, shown):
            artist.set_visible(visible)


def assert_show_moves_only_marked_artists(demo, more_moving=()):
    """For each picture of the demo's sample calls (its still controls), ``show`` at every sample
    of the moving ones keeps the figure's artists (the same objects, none added or removed) and
    its background; and the moving controls do move something.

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
            moved = moved or not np.array_equal(_pixels(figure), first)
        assert moved, f"no moving control changed the picture at {kept}"
