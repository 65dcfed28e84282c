"""A check for a demo's picture (issue #30): its ``show`` moves only what ``picture`` marked with ``moves``.

The live demo draws every unmarked artist once, into a background, and only the marked ones on each
step: an unmarked artist that ``show`` changed, made or removed would be left as it was first drawn.
"""

import numpy as np

#: What an artist's look is read from: whichever of these getters it has (none takes an argument).
LOOKS = ("get_text", "get_visible", "get_position", "get_xydata", "get_data_3d", "get_offsets", "get_paths",
         "get_facecolor", "get_edgecolor", "get_color", "get_alpha", "get_zorder", "get_linewidth", "get_linestyle",
         "get_marker", "get_markersize", "get_label", "get_fontsize", "get_horizontalalignment", "get_xlim", "get_ylim",
         "get_zlim", "get_xticks", "get_yticks")  # (an axes' title is a Text of its own)


def _plain(value):
    if hasattr(value, "vertices"):  # a Path
        return ("path", _plain(value.vertices))
    if isinstance(value, np.ndarray) or (isinstance(value, list | tuple) and value and isinstance(value[0], np.ndarray)):
        try:
            return ("array", np.round(np.asarray(value, dtype=float), 9).tobytes(), np.shape(value))
        except (TypeError, ValueError):
            pass
    if isinstance(value, list | tuple):
        return tuple(_plain(item) for item in value)
    return repr(value)


def _look(artist):
    look = [type(artist).__name__]
    for name in LOOKS:
        getter = getattr(artist, name, None)
        if getter is None:
            continue
        try:
            look.append((name, _plain(getter())))
        except (TypeError, ValueError, AttributeError):
            continue  # a getter that needs an argument, or a layout this artist has not had yet
    for name in ("elev", "azim", "roll"):  # a 3-D axes' view
        if hasattr(artist, name):
            look.append((name, repr(getattr(artist, name))))
    return tuple(look)


def _containers(figure):
    """What holds a moving artist, and so is marked stale when it moves: the figure and its axes."""
    return {id(figure), *(id(axes) for axes in figure.axes)}


def assert_show_moves_only_what_it_marks(demo):
    """For each set of still controls in the demo's sample calls, its picture's ``show``, called with the
    moving values of every sample call in turn, keeps the same artists (none added, none removed) and
    changes none that is not marked with ``moves``; and some marked artist is in the figure."""
    from quatedu.course.demo import MOVING, new_figure

    assert demo.picture is not None, "the demo has no picture"
    calls = demo.sample_calls()
    moving = [{name: values[name] for name in demo.moving} for values in calls]
    assert len({repr(sorted(values.items())) for values in moving}) > 1, "the sample calls give show one set of values only"
    stills = []
    for values in calls:
        still = {name: value for name, value in values.items() if name not in demo.moving}
        if still not in stills:
            stills.append(still)
    for still in stills:
        figure = new_figure()
        show = demo.picture(**still, figure=figure)
        for values in moving:
            figure.canvas.draw()  # as the live demo draws it before the next step
            before = figure.findobj()
            marked = [artist for artist in before if artist in MOVING]
            assert marked, f"nothing in the picture is marked with moves, at {still}"
            looks = {id(artist): _look(artist) for artist in before if artist not in MOVING}
            stale = {id(artist) for artist in before if artist.stale}
            assert show(**values) is figure, "show returns the figure"
            after = figure.findobj()
            assert [id(artist) for artist in after] == [id(artist) for artist in before], \
                f"show added or removed artists at {still, values}"
            for artist in after:
                if artist in MOVING:
                    continue
                assert _look(artist) == looks[id(artist)], f"show changed the unmarked {artist!r} at {still, values}"
                if id(artist) not in stale | _containers(figure):
                    assert not artist.stale, f"show touched the unmarked {artist!r} at {still, values}"
