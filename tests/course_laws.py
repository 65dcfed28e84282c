"""The laws every chapter's course module keeps, written once: its checkers and its demos.

A checker case is ``(checker, right, about_rotation, wrong, words)``: the right answer,
whether the exercise is about a rotation (then −q is right too), a common mistake and
words its message must hold. A demo must draw at its defaults and at its extremes.
tests/course/test_chapter_laws.py runs these over every chapter (its test file's ``CASES``,
its module's ``DEMOS``): ``pytest tests/course/test_chapter_laws.py -k gimbal_lock`` for one.
"""

import numpy as np


def case_id(case):
    return case[0].__name__


def assert_checker_laws(case, capsys):
    """Accepts the right answer (and −q), names the mistake, is quiet untried, never crashes."""
    checker, right, about_rotation, wrong, words = case
    assert checker(right) is True
    assert "✅" in capsys.readouterr().out
    if about_rotation:
        assert checker(-np.asarray(right)) is True
        capsys.readouterr()
    assert checker(wrong) is False
    out = capsys.readouterr().out
    assert "❌" in out and words in out, out
    assert checker(...) is None
    assert capsys.readouterr().out == ""
    assert checker("not a number") is False
    assert "❌" in capsys.readouterr().out


def assert_each_slip_named(checker, mistakes, capsys, either_sign=False):
    """Each of a checker's named slips, ``(wrong, message)``, is refused with its own message.

    With ``either_sign`` (an answer that is a rotation as a quaternion, where −q is the same
    rotation) the slip's negative is refused with the same message too.
    """
    for wrong, message in mistakes:
        for answer in (wrong, -np.asarray(wrong)) if either_sign else (wrong,):
            assert checker(answer) is False, f"{checker.__name__} accepted the slip {answer!r}"
            assert message in capsys.readouterr().out


def assert_demo_draws(demo):
    """The demo's drawing function draws something at its defaults and at each extreme."""
    import matplotlib.pyplot as plt

    for values in demo.sample_calls():
        figure = demo.draw(**values)
        assert figure.axes and any(ax.has_data() or ax.texts or ax.tables for ax in figure.axes), values
        plt.close(figure)


def assert_demo_redraws_in_place(demo):
    """A figure redrawn through every sample call and back looks as if drawn afresh.

    That is what keeps its artists from piling up and its autoscaled limits from creeping.
    """
    from quatedu.course.demo import new_figure

    calls = demo.sample_calls()
    fresh = new_figure()
    assert demo.draw(**calls[0], figure=fresh) is fresh
    used = new_figure()
    for values in [*calls, calls[0]]:
        demo.draw(**values, figure=used)
    assert np.array_equal(_whole_draw(used), _whole_draw(fresh)), "redrawing into a used figure changed the picture"


def _whole_draw(figure):
    figure.canvas.draw()
    return np.asarray(figure.canvas.buffer_rgba()).copy()


#: How far past a moving artist's own pixels a blitted frame may differ from a whole draw: the
#: one pixel of its anti-aliased edge, which Agg blends with whatever lies beneath it there.
EDGE_PIXELS = 1


def moving_coverage(figure):
    """Where the figure's moving artists (those marked with ``demo.moves``) draw, widened by
    EDGE_PIXELS: each drawn alone on a clear canvas, as a live demo draws them on each step."""
    from quatedu.course.demo import Blitter

    blitter = Blitter(figure)
    blitter.draw_whole()  # (a whole draw places everything: limits, views, titles)
    renderer = figure.canvas.get_renderer()
    renderer.clear()
    blitter.draw_moving()
    covered = np.asarray(renderer.buffer_rgba())[..., 3] > 0
    for _ in range(EDGE_PIXELS):
        grown = covered.copy()
        grown[1:] |= covered[:-1]
        grown[:-1] |= covered[1:]
        grown[:, 1:] |= covered[:, :-1]
        grown[:, :-1] |= covered[:, 1:]
        covered = grown
    return covered


def assert_blits_like_a_whole_draw(shown, whole, covered, where=""):
    """A blitted frame (``shown``) is the whole draw of the same state (``whole``) everywhere but
    under the moving artists (``covered``, see ``moving_coverage``).

    Under them it may differ: a step draws the moving artists over every still one, where a
    whole draw interleaves them by zorder (a still legend over a moving line; in 3-D, a still
    surface in front of a moving one is drawn behind it), and their anti-aliased edges blend
    with what lies beneath. Everywhere else the pixels are the still ones a whole draw kept, so
    they must be equal exactly: a difference there is a marked artist that show did not move, an
    unmarked one it changed, or one it made or removed.
    """
    outside = np.any(shown != whole, axis=-1) & ~covered
    assert not outside.any(), (f"{outside.sum()} pixels away from the moving artists differ from a whole draw{where}, "
                               f"the first at (row, column) {tuple(int(n) for n in np.argwhere(outside)[0])}")


def assert_demo_blits_like_a_whole_draw(demo):
    """The live demo, as its widget draws it (through its picture's ``show`` and blitting while
    only moving controls change), matches the drawing function's whole draw of the same values."""
    from quatedu.course.demo import new_figure

    widget = demo.widget()
    for values in demo.sample_calls() * 2:  # (the picture both kept and drawn again)
        widget.draw_frame(values)
        shown = np.asarray(widget.figure.canvas.buffer_rgba()).copy()
        fresh = new_figure()
        demo.draw(**values, figure=fresh)
        assert_blits_like_a_whole_draw(shown, _whole_draw(fresh), moving_coverage(fresh), f" at {values}")


#: What an artist's look is read from: whichever of these getters it has (none takes an argument).
LOOKS = ("get_text", "get_visible", "get_position", "get_xydata", "get_data_3d", "get_offsets", "get_paths",
         "get_facecolor", "get_edgecolor", "get_color", "get_alpha", "get_zorder", "get_linewidth", "get_linestyle",
         "get_marker", "get_markersize", "get_label", "get_fontsize", "get_horizontalalignment", "get_xlim", "get_ylim",
         "get_zlim", "get_xticks", "get_yticks")  # (an axes' title is a Text of its own)


def _plain_look(value):
    if hasattr(value, "vertices"):  # a Path
        return ("path", _plain_look(value.vertices))
    if isinstance(value, np.ndarray) or (isinstance(value, list | tuple) and value and isinstance(value[0], np.ndarray)):
        try:
            return ("array", np.round(np.asarray(value, dtype=float), 9).tobytes(), np.shape(value))
        except (TypeError, ValueError):
            pass
    if isinstance(value, list | tuple):
        return tuple(_plain_look(item) for item in value)
    return repr(value)


def _look(artist):
    look = [type(artist).__name__]
    for name in LOOKS:
        getter = getattr(artist, name, None)
        if getter is None:
            continue
        try:
            look.append((name, _plain_look(getter())))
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
    changes none that is not marked with ``moves``; and some marked artist is in the figure. What a
    marked artist holds (a legend's texts and boxes) is drawn with it, and so moves with it too.
    (A demo whose moving controls are text boxes has one sample: its defaults.)"""
    from quatedu.course.demo import MOVING, new_figure

    assert demo.picture is not None, "the demo has no picture"
    calls = demo.sample_calls()
    moving = [{name: values[name] for name in demo.moving} for values in calls]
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
            drawn_with = {id(part) for artist in marked for part in artist.findobj()}  # (itself and what it holds)
            looks = {id(artist): _look(artist) for artist in before if id(artist) not in drawn_with}
            stale = {id(artist) for artist in before if artist.stale}
            assert show(**values) is figure, "show returns the figure"
            after = figure.findobj()
            assert [id(artist) for artist in after] == [id(artist) for artist in before], \
                f"show added or removed artists at {still, values}"
            for artist in after:
                if id(artist) in drawn_with:
                    continue
                assert _look(artist) == looks[id(artist)], f"show changed the unmarked {artist!r} at {still, values}"
                if id(artist) not in stale | _containers(figure):
                    assert not artist.stale, f"show touched the unmarked {artist!r} at {still, values}"


def assert_demo_widget(demo):
    widget = demo.widget()
    assert bytes(widget.image.value).startswith(b"\x89PNG")  # the first image is there at once
    assert len(widget.children) == len(demo.controls()) + 3  # controls, the image, a message line, its style


# --- answers that do not understand -------------------------------------------------------------

#: The seeds a random claim of a chapter is re-run over: a sentence drawn from one random sample
#: must hold for every one of them, or be stated as the distribution they give.
SEEDS = range(200)


def assert_refuses(checker, answers, capsys):
    """Each answer that does not understand, ``(what it is, answer, words)``, is refused (False),
    with a ❌ and a message that holds ``words``: the slip named, so that it teaches."""
    for what, answer, words in answers:
        result = checker(answer)
        out = capsys.readouterr().out
        assert result is False, f"{checker.__name__} did not refuse {what}: {result!r}, {out!r}"
        assert "❌" in out and words in out, f"{checker.__name__} refused {what} without {words!r}: {out!r}"


def refusal_laws(chapter, not_understanding):
    """Two tests every chapter's test file binds: each of its checkers has its list of answers
    that do not understand (a constant, the library call the exercise replaces, a value printed
    above, a repair of the shown case only, the exact singular case, …), and refuses each one.

    ``not_understanding`` maps each checker of ``chapter`` to its ``(what, answer, words)`` list.
    """
    import pytest

    checkers = sorted(
        name for name, value in vars(chapter).items()
        if name.startswith("check_") and callable(value) and getattr(value, "__module__", "") == chapter.__name__
    )
    rows = [(checker, row) for checker, answers in not_understanding.items() for row in answers]

    def test_every_checker_lists_the_answers_that_do_not_understand():
        listed = sorted(checker.__name__ for checker in not_understanding)
        assert listed == checkers, f"checkers without a list: {sorted(set(checkers) - set(listed))}"
        for checker, answers in not_understanding.items():
            assert len(answers) >= 2, f"{checker.__name__} lists {len(answers)} answer(s) that do not understand"

    @pytest.mark.parametrize(("checker", "row"), rows, ids=[f"{c.__name__}-{r[0]}" for c, r in rows])
    def test_checker_refuses_an_answer_that_does_not_understand(checker, row, capsys):
        assert_refuses(checker, [row], capsys)

    return test_every_checker_lists_the_answers_that_do_not_understand, test_checker_refuses_an_answer_that_does_not_understand
