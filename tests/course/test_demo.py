"""The Demo machinery shared by the chapters: a live demo keeps up with a hand, and what it shows is the picture."""

import gc
import threading
import time
import weakref

import ipywidgets
import numpy as np
from course_laws import assert_blits_like_a_whole_draw, moving_coverage

from quatedu.course.demo import MOVING, Demo, LatestOnly, moves, new_figure, panels, slider


def test_a_fast_drag_drops_stale_values_and_ends_on_the_latest():
    done, release = [], threading.Event()

    def slow(values):
        release.wait(5)  # the first call blocks while the drag goes on
        done.append(values)

    worker = LatestOnly(slow)
    for value in range(50):
        worker.submit(value)
    release.set()
    assert worker.wait(10)
    assert done[-1] == 49
    assert len(done) <= 3  # the one under way, perhaps one more, the latest: no backlog


def _line_demo():
    """A demo of one slider, angle, drawn as a line rising to it."""

    def draw(angle, figure=None):
        from quatedu.course.demo import panels

        fig, ax = panels(figure, (3, 2), None)
        ax.plot([0, 1], [0, angle])
        ax.set_ylim(-1, 1)
        return fig

    return Demo(draw, lambda: {"angle": slider(0.0, -1.0, 1.0, 0.1, "angle")})


def test_a_live_demo_shows_its_first_image_at_once_and_a_new_one_for_a_change():
    widget = _line_demo().widget()
    first = bytes(widget.image.value)
    assert first.startswith(b"\x89PNG")
    widget.controls["angle"].value = 0.5
    assert widget.renderer.wait(10)
    assert bytes(widget.image.value) != first
    assert widget.message.value == ""
    assert not any(isinstance(child, ipywidgets.Output) for child in widget.children)  # nbclient#312


def test_a_change_returns_only_once_its_picture_is_sent():
    # The kernel says it is idle when the change's handler returns: the picture is sent before
    # that, so JupyterLab's redraw at idle does not hold it back, and ipywidgets sends the next
    # value of a drag only after it.
    widget = _line_demo().widget()
    for angle in (0.5, -0.3, 0.9):
        before = bytes(widget.image.value)
        widget.controls["angle"].value = angle
        assert bytes(widget.image.value) != before  # no waiting here: the change itself waited


def test_a_live_demo_leaves_what_the_kernel_held_out_of_later_collections():
    held_before = [[]]  # a container the collector tracks, made before the demo
    widget = _line_demo().widget()
    tracked = gc.get_objects()  # every generation but the permanent one
    assert not any(obj is held_before for obj in tracked), "what the kernel held before the demo was not frozen"
    assert not any(obj is widget.figure for obj in tracked), "the demo's own figure was not frozen"

    class Node:
        pass

    node = Node()
    node.me = node  # garbage in a cycle, made after the demo: later collections still find it
    alive = weakref.ref(node)
    del node
    gc.collect()
    assert alive() is None


def test_work_that_waits_for_itself_goes_on():
    answers = []
    worker = LatestOnly(lambda values: answers.append(worker.wait()))  # no timeout: it would hang
    worker.submit(1)
    assert worker.wait(10)
    assert answers == [False]


def test_an_error_in_a_redraw_is_shown_in_the_demo():
    def draw(angle, figure=None):
        from quatedu.course.demo import panels

        if angle > 0:
            raise ValueError("no positive angles here")
        return panels(figure, (3, 2), None)[0]

    widget = Demo(draw, lambda: {"angle": slider(0.0, -1.0, 1.0, 0.1, "angle")}).widget()
    widget.controls["angle"].value = 0.5
    assert widget.renderer.wait(10)
    time.sleep(0.05)
    assert "no positive angles here" in widget.message.value


def test_the_demo_png_holds_exactly_the_pixels_agg_rendered():
    import io

    import numpy as np
    import PIL.Image

    from quatedu.course.demo import new_figure, png_of_canvas

    figure = new_figure()
    axes = figure.add_subplot()
    axes.plot([0, 1], [0, 1], color="tab:orange")
    axes.set_title("a title")
    figure.canvas.draw()
    decoded = np.asarray(PIL.Image.open(io.BytesIO(png_of_canvas(figure))).convert("RGB"))
    assert np.array_equal(decoded, np.asarray(figure.canvas.buffer_rgba())[..., :3])


def _pixels(figure):
    figure.canvas.draw()
    return np.asarray(figure.canvas.buffer_rgba()).copy()


def _shown(widget):
    return np.asarray(widget.figure.canvas.buffer_rgba()).copy()


def _line_picture(calls=None):
    """A picture of one fixed control, colour, and one moving, t: a line rising to t, a marker
    at its tip, a title that says t, over a still grid, a still curve and a still legend."""

    def picture(colour="tab:blue", figure=None):
        if calls is not None:
            calls.append(colour)
        fig, ax = panels(figure, (4, 3), None)
        ax.plot(np.linspace(0, 1, 50), np.linspace(0, 1, 50) ** 2, color="0.6", label="t²")  # still
        ax.set(xlim=(0, 1), ylim=(-1, 1))
        ax.grid(True)
        line = moves(ax.plot([0, 1], [0, 0], color=colour, lw=2, label="rising to t")[0])
        tip = moves(ax.plot([1], [0], "o", color=colour)[0])
        title = moves(ax.set_title(""))
        ax.legend(loc="lower right")

        def show(t):
            line.set_ydata([0, t])
            tip.set_ydata([t])
            title.set_text(f"t = {t:+.2f}")
            return fig

        return show

    def draw(t, colour="tab:blue", figure=None):
        return picture(colour, figure=figure)(t)

    controls = lambda: {"t": slider(0.0, -1.0, 1.0, 0.05, "t"),
                        "colour": ipywidgets.Dropdown(options=["tab:blue", "tab:red"], value="tab:blue")}
    return Demo(draw, controls, picture, moving=("t",))


def test_a_blitted_step_looks_like_a_whole_draw_of_the_same_state():
    # (course_laws.assert_blits_like_a_whole_draw says where they may differ, and why)
    demo = _line_picture()
    widget = demo.widget()
    for values in [{"t": t, "colour": colour} for colour in ("tab:blue", "tab:red") for t in (0.3, -0.8, 1.0, 0.0)]:
        widget.draw_frame(values)
        fresh = new_figure()
        demo.draw(**values, figure=fresh)
        whole, covered = _pixels(fresh), moving_coverage(fresh)
        assert covered.any() and covered.mean() < 0.2  # the line, the tip and the title: a small part
        assert_blits_like_a_whole_draw(_shown(widget), whole, covered, f" at {values}")


def test_a_step_that_forgot_to_move_an_artist_differs_from_a_whole_draw():
    # the law's tolerance lets through only what lies under the moving artists as they are now
    import pytest

    demo = _line_picture()
    widget = demo.widget()
    widget.draw_frame({"t": 0.9, "colour": "tab:blue"})
    fresh = new_figure()
    demo.draw(t=-0.9, figure=fresh)
    with pytest.raises(AssertionError, match="away from the moving artists"):
        assert_blits_like_a_whole_draw(_shown(widget), _pixels(fresh), moving_coverage(fresh))


def test_only_a_control_that_does_not_move_draws_the_picture_again():
    calls, whole_draws = [], []
    widget = _line_picture(calls).widget()
    widget.figure.canvas.mpl_connect("draw_event", lambda event: whole_draws.append(1))
    assert calls == ["tab:blue"]  # the first image
    for t in (0.1, 0.2, 0.3):
        widget.controls["t"].value = t
    assert calls == ["tab:blue"] and whole_draws == []  # steps: show, then the moving artists alone
    widget.controls["colour"].value = "tab:red"
    assert calls == ["tab:blue", "tab:red"] and len(whole_draws) == 1


def test_the_moving_artists_are_left_out_of_the_whole_draw_and_drawn_over_it():
    widget = _line_picture().widget()
    moving = widget.blitter.moving
    assert len(moving) == 3 and all(artist.get_animated() and artist in MOVING for artist in moving)
    assert set(moving) == set(widget.figure.findobj(lambda artist: artist in MOVING))
    assert [artist.get_text() for artist in moving if hasattr(artist, "get_text")] == ["t = +0.00"]


def _body_picture():
    """A 3-D picture: a still ghost triangle and still axes, and a moving triangle (a Poly3DCollection),
    its edges (a Line3DCollection) and a Line3D, all turned about z by the moving angle."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    triangle = np.array([[1.0, 0, 0], [-0.5, 0.8, 0.2], [-0.5, -0.8, -0.2]])

    def turned(angle):
        c, s = np.cos(angle), np.sin(angle)
        return triangle @ np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])

    def picture(figure=None):
        fig, ax = panels(figure, (4, 4), "3d")
        ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1))
        ax.add_collection3d(Poly3DCollection([triangle], facecolor="0.85", alpha=0.5))  # still
        body = moves(ax.add_collection3d(Poly3DCollection([triangle], facecolor="tab:orange", edgecolor="k")))
        edges = moves(ax.add_collection3d(Line3DCollection([triangle[:2]], colors="tab:blue", linewidths=2)))
        nose = moves(ax.plot([0, 1], [0, 0], [0, 0.5], color="tab:red")[0])

        def show(angle):
            corners = turned(angle)
            body.set_verts([corners])
            edges.set_segments([corners[:2]])
            nose.set_data_3d(*np.transpose([[0, 0, 0], corners[0]]))
            return fig

        return show

    return Demo(lambda angle, figure=None: picture(figure)(angle), lambda: {"angle": slider(0.0, -3.0, 3.0, 0.1, "angle")},
                picture, moving=("angle",))


def test_3d_moving_artists_are_projected_and_drawn_over_the_still_ones():
    demo = _body_picture()
    widget = demo.widget()
    for angle in (0.5, 1.7, -2.9, 3.0):
        widget.draw_frame({"angle": angle})
        fresh = new_figure()
        demo.draw(angle=angle, figure=fresh)
        assert_blits_like_a_whole_draw(_shown(widget), _pixels(fresh), moving_coverage(fresh), f" at {angle}")


def test_a_demo_without_a_picture_is_drawn_whole_each_time():
    demo = _line_demo()
    widget = demo.widget()
    for angle in (0.4, -0.7):
        widget.draw_frame({"angle": angle})
        assert np.array_equal(_shown(widget), _pixels(demo.draw(angle, figure=new_figure())))


def test_a_picture_that_marks_nothing_is_drawn_whole_each_time():
    """An older picture, whose show draws anew what it drew last time: shown right, if slower."""

    def picture(figure=None):
        fig, ax = panels(figure, (3, 2), None)
        ax.set_ylim(-1, 1)
        drawn = []

        def show(angle):
            for artist in drawn:
                artist.remove()
            drawn[:] = ax.plot([0, 1], [0, angle], color="k")
            ax.set_title(f"{angle:.1f}")
            return fig

        return show

    demo = Demo(lambda angle, figure=None: picture(figure)(angle), lambda: {"angle": slider(0.0, -1.0, 1.0, 0.1, "angle")},
                picture, moving=("angle",))
    widget = demo.widget()
    for angle in (0.4, -0.7):
        widget.draw_frame({"angle": angle})
        assert np.array_equal(_shown(widget), _pixels(demo.draw(angle, figure=new_figure())))


def test_panels_clears_a_used_figure_and_lays_it_out_afresh():
    from matplotlib.text import Text

    figure = new_figure()
    _, (left, right) = panels(figure, (6, 3), None, "3d")
    left.plot([0, 1], [0, 1])
    figure.subplots_adjust(left=0.3)
    figure.suptitle("old")
    _, axes = panels(figure, (4, 3), None)
    assert figure.axes == [axes] and not axes.lines and axes is not left
    assert "old" not in [text.get_text() for text in figure.findobj(Text)] and tuple(figure.get_size_inches()) == (4, 3)
    assert np.array_equal(_pixels(figure), _pixels(panels(new_figure(), (4, 3), None)[0]))


def test_a_saved_live_figure_holds_its_moving_artists_too():
    import io

    import PIL.Image

    demo = _line_picture()
    widget = demo.widget()
    widget.controls["t"].value = 0.7
    assert widget.renderer.wait(10)
    buffer = io.BytesIO()
    widget.figure.savefig(buffer, format="png", dpi=widget.figure.dpi)  # (a saved figure draws its animated artists)
    fresh = new_figure()
    demo.draw(0.7, figure=fresh)
    assert np.array_equal(np.asarray(PIL.Image.open(buffer).convert("RGBA")), _pixels(fresh))
    widget.controls["t"].value = -0.2  # and the next step starts from the still pixels, not the saved frame
    assert widget.renderer.wait(10)
    demo.draw(-0.2, figure=fresh)
    assert_blits_like_a_whole_draw(_shown(widget), _pixels(fresh), moving_coverage(fresh))
