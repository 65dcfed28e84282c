"""Chapter 9, interpolation: the checkers and the demos of its course module."""

import numpy as np
from course_laws import chapter_laws

import quatedu as qe
from quatedu.course import interpolation as chapter

D = np.deg2rad

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_short_way_midpoint, qe.from_axis_angle([0, 0, 1], D(10.5)), True,
     qe.slerp([1, 0, 0, 0], -qe.from_axis_angle([0, 0, 1], D(21)), 0.5, shortest=False), "long way"),
    (chapter.check_nlerp_midpoint_speed_ratio, 4 / np.pi, False, 1.0, "slerp's ratio"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


def test_slerp_checker_accepts_a_correct_slerp_and_names_the_usual_mistakes(capsys):
    def long_way(q0, q1, t):
        return qe.slerp(q0, q1, t, shortest=False)

    assert chapter.check_slerp_from_formula(qe.slerp) is True
    assert chapter.check_slerp_from_formula(long_way) is False
    assert "long way" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(qe.nlerp) is False
    assert "that is nlerp" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(lambda q0, q1, t: 1 / 0) is False
    assert "ZeroDivisionError" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(...) is None

    def stub(q0, q1, t): ...

    assert chapter.check_slerp_from_formula(stub) is None
    assert capsys.readouterr().out == ""


def test_nlerp_dots_prediction_reveals_the_speed_curve(capsys):
    assert chapter.check_nlerp_dots("a") is True
    assert chapter.check_nlerp_dots("b") is False
    assert "slowest at the ends" in capsys.readouterr().out


def test_nlerp_midpoint_speed_derivation_accepts_equal_forms_and_names_slips(capsys):
    import sympy as sp

    omega = sp.Symbol("Omega", positive=True)
    assert chapter.check_nlerp_midpoint_speed(2 * sp.tan(omega / 2) / omega) is True
    assert chapter.check_nlerp_midpoint_speed(2 * sp.sin(omega) / (omega * (1 + sp.cos(omega)))) is True
    for wrong, words in ((sp.Integer(1), "slerp's ratio"), (sp.tan(omega / 2) / omega, "factor 2"),
                         (2 * sp.sin(omega / 2) / omega, "chord's speed"), (sp.tan(omega) / omega, "turn (2Ω)")):
        assert chapter.check_nlerp_midpoint_speed(wrong) is False
        assert words in capsys.readouterr().out


def test_page_slerp_debug_names_each_of_its_two_bugs(capsys):
    assert chapter.check_page_slerp(chapter._page_slerp) is False
    assert "0 by 0" in capsys.readouterr().out
    assert chapter.check_page_slerp(chapter._page_slerp_short_way_only) is False
    assert "0 by 0" in capsys.readouterr().out
    assert chapter.check_page_slerp(chapter._page_slerp_equal_keys_only) is False
    assert "long way" in capsys.readouterr().out
    assert chapter.check_page_slerp(qe.slerp) is True
    assert chapter.check_page_slerp(lambda q0, q1, t: None) is None


def test_slerp_checker_runs_two_equal_keys_and_names_swapped_weights_and_minus_slerp(capsys):
    def no_fallback(q0, q1, t):  # the sine formula, short way, no fallback: 0/0 for equal keys
        q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
        q1 = -q1 if q0 @ q1 < 0 else q1
        omega = np.arccos(np.clip(q0 @ q1, -1, 1))
        return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)

    assert chapter.check_slerp_from_formula(no_fallback) is False
    out = capsys.readouterr()
    assert "two equal keys" in out.out and "Warning" not in out.err  # no RuntimeWarning for the learner
    assert chapter.check_slerp_from_formula(lambda q0, q1, t: qe.slerp(q0, q1, 1 - t)) is False
    assert "swapped" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(lambda q0, q1, t: -qe.slerp(q0, q1, t)) is False
    assert "−slerp" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(qe.slerp_by_powers) is True


def test_short_way_midpoint_names_the_key_itself_lerp_radians_and_scalar_last(capsys):
    right = qe.from_axis_angle([0, 0, 1], D(10.5))
    for wrong, words in ((qe.from_axis_angle([0, 0, 1], D(21)), "the key itself"),
                         (qe.lerp([1, 0, 0, 0], qe.from_axis_angle([0, 0, 1], D(21)), 0.5), "lerp's midpoint"),
                         (qe.from_axis_angle([0, 0, 1], 10.5), "radians"),
                         (np.roll(right, -1), "scalar last")):
        assert chapter.check_short_way_midpoint(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_short_way_midpoint(-right) is True


def test_nlerp_ratio_names_the_speed_itself_and_the_ratio_upside_down(capsys):
    for wrong, words in ((4.0, "speed in the middle itself"), (2.0, "on the sphere"), (np.pi / 4, "other way up"),
                         (0.637, "at the ends")):
        assert chapter.check_nlerp_midpoint_speed_ratio(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_nlerp_midpoint_speed_ratio(1.273) is True


def test_nlerp_speed_derivation_names_the_doubled_ratio_and_accepts_a_plain_omega(capsys):
    import sympy as sp

    omega = sp.Symbol("Omega", positive=True)
    for wrong, words in ((4 * sp.tan(omega / 2) / omega, "the 2 cancels"), (2 * sp.tan(omega / 2), "divide by the mean"),
                         (sp.sin(omega) / omega, "at the ends")):
        assert chapter.check_nlerp_midpoint_speed(wrong) is False
        assert words in capsys.readouterr().out
    plain = sp.Symbol("Omega")  # made without positive=True: still the exercise's Ω
    assert chapter.check_nlerp_midpoint_speed(2 * sp.tan(plain / 2) / plain) is True


def test_page_slerp_debug_names_nlerp(capsys):
    assert chapter.check_page_slerp(qe.nlerp) is False
    assert "that is nlerp" in capsys.readouterr().out


def test_the_lerp_panel_of_the_animation_gives_its_length_not_an_angle_it_is_not_drawn_at():
    import matplotlib

    matplotlib.use("Agg")
    animation = chapter.animate_interpolation(frames=3)
    animation._func(1)  # t = 0.5, drawn by hand
    animation._draw_was_started = True  # so matplotlib does not warn that it was never rendered
    titles = [ax.get_title() for ax in animation._fig.axes]
    assert "|q| = 0.71" in titles[0] and "°" not in titles[0] and "90°" in titles[1]


def test_the_red_lines_and_the_title_stand_at_t():
    from matplotlib.colors import to_rgba

    figure = chapter.draw_interpolation("half turn about z (180°)", 0.7)
    ax, lengths, speeds = figure.axes
    assert ax.get_title() == "t = 0.70"
    for panel in (lengths, speeds):
        (red,) = [line for line in panel.lines if to_rgba(line.get_color()) == to_rgba("tab:red")]
        assert list(red.get_xdata()) == [0.7, 0.7]
