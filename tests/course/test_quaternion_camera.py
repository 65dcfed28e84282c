"""Chapter 11, composition order and a quaternion camera: the checkers and the demos of its course module."""


from course_laws import chapter_laws

import quatedu as qe
from quatedu.course import quaternion_camera as chapter

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_point_in_camera_coordinates, [1, 0, -5], False, [1, 0, 5], "negative z"),
    (chapter.check_forward_after_local_yaw, [-1, 0, 0], False, [1, 0, 0], "to the left"),
    (chapter.check_tutorial_world_space_roll,
     qe.multiply(qe.from_axis_angle([1, 2, 3], 0.7), qe.from_axis_angle([0, 0, 1], 0.4)), True,
     qe.multiply(qe.from_axis_angle([0, 0, 1], 0.4), qe.from_axis_angle([1, 2, 3], 0.7)), "world's z"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


def test_yaw_prediction_reveals_the_answer(capsys):
    assert chapter.check_yaw_when_pitched("b") is True
    assert chapter.check_yaw_when_pitched("a") is False
    assert "fixed order" in capsys.readouterr().out


def test_forward_formula_accepts_forms_equal_on_the_unit_sphere_and_names_slips(capsys):
    import sympy as sp

    w, x, y, z = sp.symbols("w x y z", real=True)
    assert chapter.check_forward_formula([-2 * (x * z + w * y), -2 * (y * z - w * x), -(1 - 2 * (x**2 + y**2))]) is True
    assert chapter.check_forward_formula([-2 * (x * z + w * y), 2 * (w * x - y * z), -(w**2 - x**2 - y**2 + z**2)]) is True
    assert chapter.check_forward_formula([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x**2 + y**2)]) is False
    assert "back" in capsys.readouterr().out
    assert chapter.check_forward_formula([-2 * (x * z - w * y), -2 * (y * z + w * x), -(1 - 2 * (x**2 + y**2))]) is False
    assert "third row" in capsys.readouterr().out


def test_view_matrix_debug_names_the_transpose_and_the_order(capsys):
    assert chapter.check_view_matrix_function(chapter._view_matrix_turning_by_r) is False
    assert "Rᵀ" in capsys.readouterr().out
    assert chapter.check_view_matrix_function(chapter._view_matrix_moving_last) is False
    assert "comes first" in capsys.readouterr().out
    assert chapter.check_view_matrix_function(lambda o, eye: qe.Camera(position=eye, orientation=o).view_matrix()) is True


def test_point_in_camera_coordinates_accepts_the_homogeneous_point_and_a_column(capsys):
    import numpy as np

    assert chapter.check_point_in_camera_coordinates([1, 0, -5, 1]) is True
    assert chapter.check_point_in_camera_coordinates(np.array([[1], [0], [-5]])) is True
    assert chapter.check_point_in_camera_coordinates([1, 0, 5, 1]) is False
    assert "negative z" in capsys.readouterr().out
    assert chapter.check_point_in_camera_coordinates(...) is None
    assert chapter.check_point_in_camera_coordinates("a point") is False


def test_camera_yaw_arrows_run_from_the_origin_to_each_vector_on_the_page():
    """Each arrow of the yaw demo starts at the origin and ends at its vector's tip (x across, −z up
    the page): not short of either end, so the three meet where they start."""
    import numpy as np
    from matplotlib.text import Annotation

    yaw_change = 40.0
    figure = chapter.draw_euler_versus_quaternion_camera(yaw_change)
    quaternion_camera = qe.Camera().pitch(np.deg2rad(90)).yaw(np.deg2rad(yaw_change))
    ax = figure.axes[1]
    arrows = [child for child in ax.get_children() if isinstance(child, Annotation)]
    tips = sorted(tuple(np.round(arrow.xy, 9)) for arrow in arrows)
    expected = [(v[0], -v[2]) for v in (quaternion_camera.forward, quaternion_camera.up, quaternion_camera.right)]
    expected = sorted(tuple(np.round(tip, 9)) for tip in expected if np.hypot(*tip) >= 0.05)
    assert tips == expected and len(tips) == 3
    figure.canvas.draw()
    to_pixels = ax.transData.transform
    for arrow in arrows:
        assert arrow.xyann == (0, 0)
        shaft = arrow.arrow_patch.get_path().vertices  # in pixels once drawn
        start, tip = to_pixels([(0, 0), arrow.xy])
        line_width = arrow.arrow_patch.get_linewidth() * figure.dpi / 72
        assert np.min(np.linalg.norm(shaft - start, axis=1)) < 0.5
        # the head's path stops where the miter of its stroke lands on the tip (matplotlib's own
        # allowance for the line's width, about 1.4 widths here); a 2-point shrink would add 1 more
        assert np.min(np.linalg.norm(shaft - tip, axis=1)) < 1.5 * line_width
