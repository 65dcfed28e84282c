"""Chapter 15, numerical drift: the checkers and the demos of its course module."""

import numpy as np
from course_laws import chapter_laws

import quatedu as qe
from quatedu import drift
from quatedu.course import numerical_drift as chapter

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_renormalised, qe.normalize([1.001, 0.002, 0.003, 0.004]), True,
     np.array([1.001, 0.002, 0.003, 0.004]) / np.sum(np.square([1.001, 0.002, 0.003, 0.004])), "|q|²"),
    (chapter.check_nearest_rotation_of_drifted, drift.nearest_rotation(chapter.drifted_matrix()), False,
     drift.gram_schmidt(chapter.drifted_matrix()), "Gram–Schmidt"),
    (chapter.check_half_turn_about_z, [0, 0, 0, 1], True, [np.nan] * 4, "naive trace formula"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


def test_drift_derivation_accepts_any_form_of_n_delta_over_2_and_names_the_slips(capsys):
    import sympy as sp

    n, delta = sp.symbols("n delta")
    assert chapter.check_drift_after_n_products(n * delta / 2) is True
    assert chapter.check_drift_after_n_products(sp.Rational(1, 2) * delta * n) is True
    assert chapter.check_drift_after_n_products(sp.series((1 + delta) ** (n / 2) - 1, delta, 0, 2)) is True  # with its O(δ²)
    for wrong, words in ((n * delta, "square root"), (delta / 2, "one step"), ((1 + delta) ** (n / 2) - 1, "first order")):
        assert chapter.check_drift_after_n_products(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_drift_after_n_products(...) is None


def test_float32_step_prediction_reveals_the_answer_either_way(capsys):
    assert chapter.check_float32_step_in_float64("a") is True
    assert chapter.check_float32_step_in_float64("b") is False
    assert "stored step" in capsys.readouterr().out


def test_renormalise_debug_names_the_missing_square_root(capsys):
    assert chapter.check_renormalise_function(lambda q: np.asarray(q) / np.linalg.norm(q)) is True
    assert chapter.check_renormalise_function(chapter._renormalise_by_squared_norm) is False
    assert "square root" in capsys.readouterr().out
    assert chapter.check_renormalise_function(lambda q: None) is None


def test_exercise_slips_are_named(capsys):
    drifted = np.array([1.001, 0.002, 0.003, 0.004])
    M = chapter.drifted_matrix()
    for checker, wrong, words in (
        (chapter.check_renormalised, drifted, "drifted quaternion itself"),
        (chapter.check_nearest_rotation_of_drifted, M, "drifted matrix itself"),
        (chapter.check_nearest_rotation_of_drifted, drift.nearest_rotation(M).T, "transpose"),
        (chapter.check_half_turn_about_z, [0, 0, 1, 0], "scalar last"),
        (chapter.check_half_turn_about_z, [1, 0, 0, 0], "identity"),
    ):
        assert checker(wrong) is False
        assert words in capsys.readouterr().out


def test_the_half_turn_legend_covers_no_point_of_either_curve():
    """At every angle the dropdown offers, the legend sits where neither error curve runs."""
    from quatedu.course.demo import new_figure

    for angle in chapter._half_turn_controls()["angle_degrees"].options:
        figure = chapter.draw_near_half_turn(angle, figure=new_figure())
        figure.canvas.draw()
        ax = figure.axes[0]
        box = ax.get_legend().get_window_extent()
        for line in ax.lines[:2]:  # the naive and the Shepperd curves
            points = line.get_transform().transform(line.get_xydata())
            inside = (points[:, 0] > box.x0) & (points[:, 0] < box.x1) & (points[:, 1] > box.y0) & (points[:, 1] < box.y1)
            assert not inside.any(), f"at {angle}° the legend covers {inside.sum()} points of {line.get_label()!r}"
