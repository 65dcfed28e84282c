"""Chapter 12, a mouse-driven trackball: the checkers and the demos of its course module."""

import numpy as np
from course_laws import chapter_laws

import quatedu as qe
from quatedu.course import mouse_trackball as chapter

D = np.deg2rad

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_arcball_drag_up_30, qe.from_axis_angle([-1, 0, 0], D(60)), True, qe.from_axis_angle([1, 0, 0], D(60)), "p1 p0*"),
    (chapter.check_bell_height, 0.625, False, 0.6, "hyperbola"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


def test_the_mouse_loop_demo_leaves_no_figure_to_pyplot():
    # under %matplotlib widget a pyplot figure would show itself as a canvas, wherever it could
    import matplotlib.pyplot as plt

    widget = chapter.mouse_loop_demo()
    for kind in list(chapter.TRACKBALLS) * 3:
        widget.children[0].value = kind
    assert widget.renderer.wait(30)
    assert plt.get_fignums() == []


def test_trackball_demo_turns_the_aircraft_on_a_real_matplotlib_drag():
    from matplotlib.backend_bases import MouseButton, MouseEvent

    demo = chapter.TrackballDemo()
    canvas = demo.figure.canvas
    width, height = demo.figure.bbox.width, demo.figure.bbox.height
    start, end = (width / 2, height / 2), (width / 2 + 60, height / 2 + 20)
    MouseEvent("button_press_event", canvas, *start, button=MouseButton.LEFT)._process()
    MouseEvent("motion_notify_event", canvas, *end, button=MouseButton.LEFT)._process()
    MouseEvent("button_release_event", canvas, *end, button=MouseButton.LEFT)._process()
    assert not np.allclose(demo.rotation, [1, 0, 0, 0])
    # dragging right carries the point of the ball facing you (+z) to the right (+x)
    assert qe.rotate(demo.rotation, [0, 0, 1])[0] > 0
    demo.spin(0.1)


def test_trackball_canvas_draws_in_layers_and_looks_like_a_whole_render():
    from matplotlib.backend_bases import MouseButton, MouseEvent
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    demo = chapter.TrackballDemo()
    canvas = demo.figure.canvas
    x, y = demo.figure.bbox.width / 2, demo.figure.bbox.height / 2
    MouseEvent("button_press_event", canvas, x, y, button=MouseButton.LEFT)._process()
    canvas.draw()  # the first: the still layer is rendered
    for step in range(1, 6):
        MouseEvent("motion_notify_event", canvas, x + 15 * step, y + 5 * step, button=MouseButton.LEFT)._process()
        assert demo.renderer.wait(10)  # the drag step is drawn on its own thread
        canvas.draw()  # as ipympl does when the browser asks for the picture
        assert demo.layers.still_key is not None  # it went through the layers
        assert not demo.figure.stale  # else interactive pyplot asks for a draw again, and again
        layered = np.asarray(canvas.buffer_rgba()).astype(int)
        FigureCanvasAgg.draw(canvas)  # the whole figure, from nothing
        whole = np.asarray(canvas.buffer_rgba()).astype(int)
        assert np.mean(np.abs(layered - whole).max(axis=-1) > 40) < 0.002, f"drag step {step}"


def test_loop_prediction_reveals_the_answer(capsys):
    assert chapter.check_most_turned_after_a_loop("b") is True
    assert chapter.check_most_turned_after_a_loop("a") is False
    assert "telescope" in capsys.readouterr().out


def test_bell_step_derivation_names_the_arcball_slip(capsys):
    import sympy as sp

    alpha = sp.Symbol("alpha", positive=True)
    assert chapter.check_bell_step_angle(alpha) is True
    assert chapter.check_bell_step_angle(2 * sp.asin(sp.sin(alpha / 2))) is True
    assert chapter.check_bell_step_angle(2 * alpha) is False
    assert "ArcBall" in capsys.readouterr().out


def test_sphere_point_debug_names_both_bugs(capsys):
    def only_unflipped(point, c, r):  # rim handled, y not flipped
        return chapter._sphere_point_unflipped(point, c, r)

    assert chapter.check_sphere_point_function(only_unflipped) is False
    assert "grows downward" in capsys.readouterr().out
    assert chapter.check_sphere_point_function(chapter._sphere_point_without_rim) is False
    assert "rim" in capsys.readouterr().out
    assert chapter.check_sphere_point_function(chapter._sphere_point) is True


def test_closed_loop_angle_accepts_a_full_turn_and_stays_quiet_untried(capsys):
    assert chapter.check_closed_loop_angle(0) is True
    assert chapter.check_closed_loop_angle(360) is True
    assert "full turn" in capsys.readouterr().out
    assert chapter.check_closed_loop_angle(180) is False
    assert chapter.check_closed_loop_angle(...) is None
    assert chapter.check_closed_loop_angle("none") is False
    assert chapter.check_closed_loop_angle(None) is False


def test_a_drag_step_sends_one_picture_and_asks_for_no_second_draw():
    # mplot3d's own drag handler, and pyplot's stale figure, would each ask the browser for
    # another draw of every step (ipympl's draw_idle): a second render and a second trip
    import matplotlib.pyplot as plt
    from matplotlib.backend_bases import MouseButton, MouseEvent

    demo = chapter.TrackballDemo()
    canvas = demo.figure.canvas
    asked, drawn = [], []
    canvas.draw_idle = lambda *args, **kwargs: asked.append(1)
    draw = canvas.draw
    canvas.draw = lambda: (drawn.append(1), draw())
    x, y = demo.figure.bbox.width / 2, demo.figure.bbox.height / 2
    with plt.ion():  # as under %matplotlib widget
        MouseEvent("button_press_event", canvas, x, y, button=MouseButton.LEFT)._process()
        for step in range(1, 4):
            MouseEvent("motion_notify_event", canvas, x + 15 * step, y, button=MouseButton.LEFT)._process()
            assert demo.renderer.wait(10)
    assert asked == []
    assert 1 <= len(drawn) <= 3  # one per step at most (a fast drag may drop some)
