"""A picture's ``show`` moves only what it marked (issue #30's demo model, quatedu/course/demo.py).

The live demo draws everything unmarked once, as a background, and only the artists marked
with ``demo.moves`` on each step: ``show`` must neither add nor remove an artist, and must
leave every unmarked one as it was.
"""

import numpy as np


def _containers(figure):
    """The figure and its axes: a marked artist's change marks them stale too (matplotlib
    passes staleness up to the parents), so they are not blamed for it."""
    return {id(figure), *(id(axes) for axes in figure.axes)}


def assert_show_moves_only_marked_artists(demo):
    """For every sample call: ``show`` (the picture drawn for the other controls) keeps the figure's
    artists the same objects, none added or removed, and changes none that is not in ``MOVING``.

    An unchanged artist is one matplotlib does not mark stale: every public setter
    (``set_data``, ``set_text``, ``set_xlim``, ...) marks the artist it changes. (Every artist
    is marked fresh first, as a render leaves the ones it draws.)
    """
    from quatedu.course.demo import MOVING, new_figure

    assert demo.picture is not None, "the demo has no picture"
    for values in demo.sample_calls():
        kept = {name: value for name, value in values.items() if name not in demo.moving}
        moving = {name: values[name] for name in demo.moving}
        figure = new_figure()
        show = demo.picture(**kept, figure=figure)
        assert show(**moving) is figure
        figure.canvas.draw()
        before = figure.findobj()
        for artist in before:  # (some are never drawn, and so stay stale: a 3-D axes' spines, an empty text)
            artist.stale = False
        for other in demo.sample_calls():  # show at every other value of the moving controls
            show(**{name: other[name] for name in demo.moving})
        after = figure.findobj()
        assert [id(a) for a in after] == [id(a) for a in before], f"show added or removed artists at {values}"
        changed = [a for a in after if a.stale and a not in MOVING and id(a) not in _containers(figure)]
        assert not changed, f"show changed artists it did not mark with moves: {changed[:5]} at {values}"
        assert any(a in MOVING for a in after), "the picture marked nothing as moving"
        np.testing.assert_equal(len(after), len(before))
