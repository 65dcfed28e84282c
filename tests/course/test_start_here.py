"""Chapter 0, start here: the checkers and the demos of its course module."""

import numpy as np
import pytest
from course_laws import assert_each_slip_named, chapter_laws

import quatedu as qe
from quatedu.course import start_here as chapter

D = np.deg2rad
QX = qe.from_axis_angle([1, 0, 0], D(90))
QZ = qe.from_axis_angle([0, 0, 1], D(90))
Q45Z = qe.from_axis_angle([0, 0, 1], D(45))

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_scalar_first, Q45Z, True, np.roll(Q45Z, -1), "scalar-last"),
    (chapter.check_first_x_then_z, qe.multiply(QZ, QX), True, qe.multiply(QX, QZ), "applies qz first"),
    (chapter.check_thirty_degrees_about_y, qe.from_axis_angle([0, 1, 0], D(30)), True, qe.from_axis_angle([0, 1, 0], 30), "as radians"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


@pytest.mark.parametrize(
    ("checker", "mistakes"),
    [
        (chapter.check_scalar_first, chapter.SCALAR_FIRST_MISTAKES),
        (chapter.check_first_x_then_z, chapter.FIRST_X_THEN_Z_MISTAKES),
        (chapter.check_thirty_degrees_about_y, chapter.THIRTY_DEGREES_MISTAKES),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message_with_either_sign(checker, mistakes, capsys):
    assert_each_slip_named(checker, mistakes, capsys, either_sign=True)


def test_equivalent_right_answers_are_accepted(capsys):
    from scipy.spatial.transform import Rotation

    assert chapter.check_scalar_first([0.9239, 0, 0, 0.3827]) is True  # the precision printed
    assert chapter.check_scalar_first(Rotation.from_rotvec([0, 0, np.pi / 4]).as_quat(scalar_first=True)) is True
    assert chapter.check_first_x_then_z(Rotation.from_euler("xz", [90, 90], degrees=True).as_quat(scalar_first=True)) is True
    assert chapter.check_thirty_degrees_about_y(qe.from_axis_angle([0, 2, 0], np.pi / 6)) is True
    capsys.readouterr()


def test_order_prediction_and_its_reveal(capsys):
    assert chapter.check_order_prediction("A") is True
    for wrong in "bcd":
        assert chapter.check_order_prediction(wrong) is False
        assert "applies qx first" in capsys.readouterr().out
    assert chapter.check_order_prediction(...) is None
    y = [0, 1, 0]
    assert np.allclose(qe.rotate(qe.multiply(QZ, QX), y), [0, 0, 1])
    assert np.allclose(qe.rotate(qe.multiply(QX, QZ), y), [-1, 0, 0])


def test_turn_about_z_accepts_q_minus_q_and_other_forms_and_names_each_slip(capsys):
    import sympy as sp

    t = chapter.angle_symbol()
    c, s = sp.cos(t / 2), sp.sin(t / 2)
    for right in (
        sp.Matrix(qe.from_axis_angle([0, 0, 1], t)),
        [c, 0, 0, s],
        [-c, 0, 0, -s],
        sp.Matrix([sp.sin(t / 2 + sp.pi / 2), 0, 0, sp.cos(t / 2 - sp.pi / 2)]),
    ):
        assert chapter.check_turn_about_z(right) is True
        assert "✅" in capsys.readouterr().out
    slips = {
        "θ instead of θ/2": [sp.cos(t), 0, 0, sp.sin(t)],
        "scalar last": [0, 0, s, c],
        "turns by −θ": [c, 0, 0, -s],
        "as if it were degrees": [sp.cos(t * sp.pi / 360), 0, 0, sp.sin(t * sp.pi / 360)],
    }
    for words, wrong in slips.items():
        assert chapter.check_turn_about_z(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_turn_about_z(...) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_turn_about_z([c, 0, s]) is False
    assert "shape" in capsys.readouterr().out
    assert chapter.check_turn_about_z("cos(") is False
    assert "❌" in capsys.readouterr().out


def test_from_axis_repair_finds_each_bug_and_accepts_the_fix(capsys):
    slips = {
        chapter.tutorial_from_axis: "(x, y, z, w)",
        chapter._from_axis_full_angle: "halved",
        chapter._from_axis_unnormalised: "normalised",
        chapter._from_axis_degrees: "as if it were degrees",
    }
    for buggy, words in slips.items():
        assert chapter.check_from_axis_repair(buggy) is False
        assert words in capsys.readouterr().out
    for right in (qe.from_axis_angle, lambda a, t: -qe.from_axis_angle(a, t), lambda a, t: np.roll(chapter.tutorial_from_axis(a, t), 1)):
        assert chapter.check_from_axis_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(axis, angle): ...

    assert chapter.check_from_axis_repair(untried) is None
    assert chapter.check_from_axis_repair(lambda axis, angle: axis[5]) is False
    out = capsys.readouterr().out
    assert "IndexError" in out and "Traceback" not in out
