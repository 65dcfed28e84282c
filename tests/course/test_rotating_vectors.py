"""Chapter 3, rotating vectors: the checkers and the demos of its course module."""

import numpy as np
import pytest
from course_laws import assert_each_slip_named, chapter_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import rotating_vectors as chapter

D = np.deg2rad
QX = qe.from_axis_angle([1, 0, 0], D(90))
QZ = qe.from_axis_angle([0, 0, 1], D(90))
RX = qe.to_matrix(QX)
RZ = qe.to_matrix(QZ)

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_quarter_turn_about_y, qe.from_axis_angle([0, 1, 0], D(90)), True, [0, 0, 1, 0], "θ/2"),
    (chapter.check_x_turned_by_third_turn, [0, 1, 0], False, [0, 0, 1], "other way"),
    (chapter.check_length_is_kept, [0, 3, 0], False, [0, 1, 0], "normalised"),
    (chapter.check_first_x_then_z_matrix, RZ @ RX, False, RX @ RZ, "applies Rz first"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


def test_rotation_with_a_zero_axis_still_draws():
    assert chapter.draw_rotation(0, 0, 0, 45).axes


@pytest.mark.parametrize(
    ("checker", "mistakes", "about_rotation"),
    [
        (chapter.check_quarter_turn_about_y, chapter.QUARTER_TURN_MISTAKES, True),
        (chapter.check_x_turned_by_third_turn, chapter.THIRD_TURN_MISTAKES, False),
        (chapter.check_length_is_kept, chapter.LENGTH_MISTAKES, False),
        (chapter.check_first_x_then_z_matrix, chapter.FIRST_X_THEN_Z_MISTAKES, False),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, about_rotation, capsys):
    assert_each_slip_named(checker, mistakes, capsys, either_sign=about_rotation)


def test_degrees_read_as_radians_is_named_in_every_recall_checker(capsys):
    assert chapter.check_quarter_turn_about_y(qe.from_axis_angle([0, 1, 0], 90)) is False
    assert "degrees" in capsys.readouterr().out
    assert chapter.check_length_is_kept(qe.rotate(qe.from_axis_angle([0, 0, 1], 90), [3, 0, 0])) is False
    assert "degrees" in capsys.readouterr().out


def test_equivalent_right_answers_are_accepted(capsys):
    assert chapter.check_quarter_turn_about_y([np.sqrt(0.5), 0, np.sqrt(0.5), 0]) is True
    assert chapter.check_quarter_turn_about_y([0.7071, 0, 0.7071, 0]) is True  # the precision printed
    assert chapter.check_x_turned_by_third_turn([0, 0, 1, 0]) is True  # the pure quaternion (0, v')
    assert chapter.check_x_turned_by_third_turn((0, 1, 0)) is True
    assert chapter.check_first_x_then_z_matrix(Rotation.from_euler("xz", [90, 90], degrees=True).as_matrix()) is True
    capsys.readouterr()


def test_q_v_without_q_star_is_named_as_a_quaternion_and_as_its_vector_part(capsys):
    q_v = qe.multiply([0.5, 0.5, 0.5, 0.5], [0, 1, 0, 0])
    assert chapter.check_x_turned_by_third_turn(q_v) is False
    assert "q v q*" in capsys.readouterr().out
    assert chapter.check_x_turned_by_third_turn(q_v[1:]) is False
    assert "q v alone" in capsys.readouterr().out


def test_half_sandwich_prediction_and_its_reveal(capsys):
    assert chapter.check_half_sandwich_prediction("b") is True
    for wrong in "ac":
        assert chapter.check_half_sandwich_prediction(wrong) is False
        assert "θ/2 = 45°" in capsys.readouterr().out
    assert chapter.check_half_sandwich_prediction(...) is None
    half = qe.multiply(QZ, [0, 1, 0, 0])
    assert np.allclose(half, [0, np.sqrt(0.5), np.sqrt(0.5), 0])  # the reveal is true
    assert not np.isclose(qe.multiply(QZ, [0, 0, 0, 1])[0], 0)  # along the axis q v is not pure


def test_first_column_accepts_every_form_equal_on_the_unit_sphere_and_names_each_slip(capsys):
    import sympy as sp

    w, x, y, z = chapter.matrix_symbols()
    q = [w, x, y, z]
    rights = [
        sp.Matrix([1 - 2 * (y**2 + z**2), 2 * (x * y + w * z), 2 * (x * z - w * y)]),
        sp.Matrix([w**2 + x**2 - y**2 - z**2, 2 * (x * y + w * z), 2 * (x * z - w * y)]),
        sp.Matrix(qe.multiply(qe.multiply(q, [0, 1, 0, 0]), qe.conjugate(q))[1:]),
        [2 * (w**2 + x**2) - 1, 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y],
    ]
    for right in rights:
        assert chapter.check_first_column(right) is True
        assert "✅" in capsys.readouterr().out
    row = sp.Matrix([1 - 2 * (y**2 + z**2), 2 * (x * y - w * z), 2 * (x * z + w * y)])
    inverse_turn = sp.Matrix(qe.multiply(qe.multiply(qe.conjugate(q), [0, 1, 0, 0]), q)[1:])  # q* v q
    for wrong in (row, inverse_turn):
        assert chapter.check_first_column(wrong) is False
        assert "transposed" in capsys.readouterr().out
    assert chapter.check_first_column(sp.Matrix([1 - (y**2 + z**2), x * y + w * z, x * z - w * y])) is False
    assert "factor 2" in capsys.readouterr().out
    assert chapter.check_first_column(sp.Matrix(qe.multiply(q, [0, 1, 0, 0]))) is False  # q v: four entries
    assert "shape" in capsys.readouterr().out
    assert chapter.check_first_column(...) is None


def test_axis_angle_repair_finds_each_bug_and_accepts_every_right_fix(capsys):
    assert chapter.check_axis_angle_repair(chapter.tutorial_get_axis_angle) is False
    assert "identity has no axis" in capsys.readouterr().out
    for buggy, words in [
        (chapter._axis_angle_without_the_two, "θ/2"),
        (chapter._axis_angle_unnormalised, "not a unit vector"),
        (chapter._zero_axis_at_identity, "zero vector is no axis"),
    ]:
        assert chapter.check_axis_angle_repair(buggy) is False
        assert words in capsys.readouterr().out

    def any_axis_at_identity(q):  # z rather than x at the identity, and angles above π kept
        w, x, y, z = q
        scale = np.sqrt(x * x + y * y + z * z)
        if scale == 0:
            return np.array([0.0, 0.0, 1.0]), 0.0
        return np.array([x, y, z]) / scale, 2 * np.arccos(np.clip(w, -1, 1))

    def with_atan2(q):
        q = np.asarray(q, float) * (1 if q[0] >= 0 else -1)
        scale = np.linalg.norm(q[1:])
        return (q[1:] / scale if scale else np.array([1.0, 0, 0])), 2 * np.arctan2(scale, q[0])

    for right in (any_axis_at_identity, with_atan2, qe.to_axis_angle):
        assert chapter.check_axis_angle_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q): ...

    assert chapter.check_axis_angle_repair(untried) is None
    assert chapter.check_axis_angle_repair(lambda q: q) is False  # four numbers, not (axis, angle)
    out = capsys.readouterr().out
    assert "❌" in out and "Traceback" not in out
    assert chapter.check_axis_angle_repair(...) is None
    assert chapter.check_axis_angle_repair(3) is False
