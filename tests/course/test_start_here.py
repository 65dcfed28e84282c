"""Chapter 0, start here: the checkers and the demos of its course module."""

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import start_here as chapter

D = np.deg2rad
QX = qe.from_axis_angle([1, 0, 0], D(90))
QZ = qe.from_axis_angle([0, 0, 1], D(90))
Q45Z = qe.from_axis_angle([0, 0, 1], D(45))

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_scalar_first, lambda q: np.roll(q, 1), False, lambda q: q, "scalar-last"),
    (chapter.check_first_then, lambda first, second: qe.multiply(second, first), False,
     lambda first, second: qe.multiply(first, second), "right-hand factor acts first"),
    (chapter.check_turn_in_degrees, lambda axis, degrees: qe.from_axis_angle(axis, D(degrees)), False, lambda axis, degrees: qe.from_axis_angle(axis, degrees), "as radians"),
]


def test_each_slip_of_exercise_2_written_by_a_learner_is_named_with_either_sign(capsys):
    for slip, message in chapter.FIRST_THEN_MISTAKES:
        for sign in (1, -1):
            assert chapter.check_first_then(lambda first, second, slip=slip, sign=sign: sign * np.asarray(slip(first, second))) is False
            assert message in capsys.readouterr().out


def test_equivalent_right_answers_are_accepted(capsys):

    for right in (lambda first, second: -qe.multiply(second, first),  # −q: the same rotation
                  lambda first, second: np.array(qe.Quaternion(*second) * qe.Quaternion(*first)),  # the same product, through the class
                  lambda first, second: qe.multiply(qe.normalize(second), qe.normalize(first))):
        assert chapter.check_first_then(right) is True
    for right in (lambda q: np.roll(q, 1), lambda q: np.r_[q[3], q[:3]], lambda q: [q[3], q[0], q[1], q[2]]):
        assert chapter.check_scalar_first(right) is True
    for right in (lambda axis, degrees: qe.from_axis_angle(axis, np.radians(degrees)), lambda axis, degrees: qe.from_axis_angle(axis, degrees * np.pi / 180)):
        assert chapter.check_turn_in_degrees(right) is True
    capsys.readouterr()


@pytest.mark.parametrize(
    ("checker", "mistakes"),
    [(chapter.check_scalar_first, chapter.SCALAR_FIRST_MISTAKES), (chapter.check_turn_in_degrees, chapter.TURN_IN_DEGREES_MISTAKES),
     (chapter.check_first_then, chapter.FIRST_THEN_MISTAKES)],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_slip_of_a_function_exercise_is_named_on_a_case_that_exposes_it(checker, mistakes, capsys):
    for buggy, message in mistakes:
        assert checker(buggy) is False
        assert message in capsys.readouterr().out
    assert checker(lambda *args: None) is None
    assert capsys.readouterr().out == ""


def test_the_function_exercises_cases_agree_with_scipy():
    from scipy.spatial.transform import Rotation

    for _, (q_scipy,) in chapter.SCALAR_FIRST_CASES:
        assert np.allclose(chapter.scalar_first_reference(q_scipy), Rotation.from_quat(q_scipy).as_quat(scalar_first=True))
    for _, (axis, degrees) in chapter.TURN_IN_DEGREES_CASES:
        theirs = Rotation.from_rotvec(D(degrees) * np.asarray(axis) / np.linalg.norm(axis)).as_quat(scalar_first=True)
        assert np.isclose(abs(chapter.turn_in_degrees_reference(axis, degrees) @ theirs), 1)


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
    t = chapter.angle_symbol()
    c, s = sp.cos(t / 2), sp.sin(t / 2)
    for right in (
        sp.Matrix(np.roll(qe.from_axis_angle([0, 0, 1], t), -1)),
        [0, 0, s, c],
        [0, 0, -s, -c],
        sp.Matrix([0, 0, sp.cos(t / 2 - sp.pi / 2), sp.sin(t / 2 + sp.pi / 2)]),
        np.roll(qe.from_axis_angle([0, 0, 1], t), -1),  # the numpy array the library gives, not wrapped in a Matrix
        [0, 0, sp.sin(sp.Symbol("theta") / 2), sp.cos(sp.Symbol("theta") / 2)],  # the learner's own theta
        "[0, 0, sin(theta/2), cos(theta/2)]",
    ):
        assert chapter.check_turn_about_z(right) is True
        assert "✅" in capsys.readouterr().out
    slips = {
        "θ instead of θ/2": [0, 0, sp.sin(t), sp.cos(t)],
        "this course's order": [c, 0, 0, s],
        "turns by −θ": [0, 0, -s, c],
        "as if it were degrees": [0, 0, sp.sin(t * sp.pi / 360), sp.cos(t * sp.pi / 360)],
        "sin and cos are swapped": [0, 0, c, s],
    }
    for words, wrong in slips.items():
        assert chapter.check_turn_about_z(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_turn_about_z(...) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_turn_about_z([0, s, c]) is False
    assert "shape" in capsys.readouterr().out
    assert chapter.check_turn_about_z("cos(") is False
    assert "❌" in capsys.readouterr().out


def test_from_axis_repair_finds_each_bug_and_accepts_the_fix(capsys):
    slips = {
        chapter.tutorial_from_axis: "(x, y, z, w)",
        chapter._from_axis_full_angle: "halved",
        chapter._from_axis_unnormalised: "unit vector first",
        chapter._from_axis_degrees: "as if it were degrees",
    }
    for buggy, words in slips.items():
        assert chapter.check_from_axis_repair(buggy) is False
        assert words in capsys.readouterr().out
    for right in (lambda a, t: -np.roll(chapter.tutorial_from_axis(a, t), 1), lambda a, t: np.roll(chapter.tutorial_from_axis(a, t), 1)):
        assert chapter.check_from_axis_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(axis, angle): ...

    assert chapter.check_from_axis_repair(untried) is None
    assert chapter.check_from_axis_repair(lambda axis, angle: axis[5]) is False
    out = capsys.readouterr().out
    assert "IndexError" in out and "Traceback" not in out


def test_the_demo_prints_what_the_chapter_says_at_a_full_turn():
    """At 360° ... the left title reads q = (−1, 0, 0, 0)": the titles as the demo draws them."""
    assert chapter.rotation_titles(1, 1, 1, 360) == ["q = (−1.000, +0.000, +0.000, +0.000)", "−q = (+1.000, +0.000, +0.000, +0.000)"]


def _jpl_product(p, q):
    """JPL's product, from its rule ij = −k: Hamilton's with the cross product negated."""
    pw, pv, qw, qv = p[..., :1], p[..., 1:], q[..., :1], q[..., 1:]
    return np.concatenate([pw * qw - np.sum(pv * qv, axis=-1, keepdims=True), pw * qv + qw * pv - np.cross(pv, qv)], axis=-1)


def test_jpls_product_is_hamiltons_with_the_factors_swapped_for_every_seed():
    p, q = np.stack([np.random.default_rng(seed).normal(size=(2, 4)) for seed in SEEDS], axis=1)
    assert np.abs(_jpl_product(p, q) - qe.multiply(q, p)).max() < 1e-12


T = chapter.angle_symbol()
HALF_COS, HALF_SIN = sp.cos(T / 2), sp.sin(T / 2)
SCIPY_Q = np.array([0, 0, 0.38268343, 0.92387953])


def _reorder_by_scipy(q):
    from scipy.spatial.transform import Rotation as R

    return R.from_quat(q).as_quat(scalar_first=True)


def _turn_by_from_euler(axis, degrees):
    """Right only for the coordinate axes: the learner's use of a degrees flag, read and refused."""
    return qe.from_euler([0, degrees, 0], "xyz", degrees=True)


def _from_axis_by_scipy(axis, angle):
    from scipy.spatial.transform import Rotation

    return Rotation.from_rotvec(angle * np.asarray(axis, float) / np.linalg.norm(axis)).as_quat(scalar_first=True)


def _from_axis_w_made_positive(axis, angle):
    """The repair, with w made positive by flipping w alone (not all of q): another turn past the half turn."""
    q = np.roll(chapter.tutorial_from_axis(axis, angle), 1)
    return np.r_[abs(q[0]), q[1:]]


# the answers that do not understand, each refused with a message that names the slip
def _composed_by_scipy(first, second):
    return (Rotation.from_quat(second, scalar_first=True) * Rotation.from_quat(first, scalar_first=True)).as_quat(scalar_first=True)


def _question_pair_only(first, second):
    if np.allclose(first, QZ) and np.allclose(second, QX):
        return qe.multiply(QX, QZ)
    return qe.multiply(first, second)


def test_the_cases_of_exercise_2_tell_the_orders_apart_but_one_and_agree_with_scipy():
    commuting = [d for d, (first, second) in chapter.FIRST_THEN_CASES
                 if np.isclose(abs(qe.dot(qe.multiply(first, second), qe.multiply(second, first))), 1)]
    assert len(commuting) == 1 and "does not matter" in commuting[0]
    for _, (first, second) in chapter.FIRST_THEN_CASES:
        theirs = (Rotation.from_quat(second, scalar_first=True) * Rotation.from_quat(first, scalar_first=True)).as_quat(scalar_first=True)
        assert np.isclose(abs(qe.dot(chapter.first_then_reference(first, second), theirs)), 1)
    question = chapter.FIRST_THEN_CASES[0][1]
    assert np.allclose(question, [QZ, QX])
    assert np.isclose(abs(qe.dot(chapter.first_then_reference(*question), Rotation.from_euler("zx", [90, 90], degrees=True).as_quat(scalar_first=True))), 1)


NOT_UNDERSTANDING = {
    chapter.check_scalar_first: [
        ("a constant, the identity", lambda q: np.array([1.0, 0, 0, 0]), "same quaternion for every input"),
        ("the answer for the printed quaternion, copied out", lambda q: np.roll(SCIPY_Q, 1), "same quaternion for every input"),
        ("the library call it replaces", lambda q: Rotation.from_quat(q).as_quat(scalar_first=True), "calls Rotation, as_quat, from_quat"),
        ("SciPy under another name", _reorder_by_scipy, "calls"),
        ("the value printed in the exercise, unchanged", lambda q: q, "scalar-last"),
        ("the list reversed: right for the printed quaternion only", lambda q: q[::-1], "reversing the list"),
        ("w moved the wrong way", lambda q: np.roll(q, -1), "the wrong way"),
        ("the first and last entries swapped: right for the printed quaternion only", lambda q: np.asarray(q)[[3, 1, 2, 0]], "swapped the first and last"),
        ("two entries moved", lambda q: np.roll(q, 2), "two entries"),
    ],
    chapter.check_first_then: [
        ("the old value answer, the question's quaternion", qe.multiply(QX, QZ), "give a function"),
        ("a constant: the question's answer for every pair", lambda first, second: qe.multiply(QX, QZ), "same quaternion for every pair"),
        ("a constant, the identity", lambda first, second: [1.0, 0, 0, 0], "same quaternion for every pair"),
        ("quatedu's from_euler, the question's pair only", lambda first, second: qe.from_euler([np.pi / 2, np.pi / 2], "zx"), "calls from_euler"),
        ("SciPy's from_euler", lambda first, second: Rotation.from_euler("zx", [90, 90], degrees=True).as_quat(scalar_first=True), "calls"),
        ("SciPy's Rotation composition, in the right order", _composed_by_scipy, "calls"),
        ("the course's reference, handed in", chapter.first_then_reference, "course module's own"),
        ("the course's reference, called", lambda first, second: chapter.first_then_reference(first, second), "first_then_reference"),
        ("a repair of the question's pair only, the other order elsewhere", _question_pair_only, "right-hand factor acts first"),
        ("the wrong order, multiply(first, second)", lambda first, second: qe.multiply(first, second), "right-hand factor acts first"),
        ("numpy's * on the components", lambda first, second: np.asarray(second) * np.asarray(first), "component by component"),
        ("the sum of the two", lambda first, second: np.add(first, second), "adds the two quaternions"),
        ("the normalised sum", lambda first, second: qe.normalize(np.add(first, second)), "normalised sum"),
        ("only the second turn", lambda first, second: second, "only the second turn"),
        ("only the first turn", lambda first, second: first, "only the first turn"),
        ("the sandwich second first second*", lambda first, second: qe.multiply(qe.multiply(second, first), qe.conjugate(second)), "carried into the second's axes"),
        ("the course's own other-order slip, called with the turns swapped", lambda first, second: chapter._first_then_wrong_order(second, first), "_first_then_wrong_order"),
        ("a Camera turned about world axes: q · orientation, the order decided for you",
         lambda first, second: qe.Camera(orientation=first).rotate(second).orientation, "calls Camera"),
        ("the conjugate of the answer, q* for q", lambda first, second: qe.conjugate(qe.multiply(second, first)), "conjugate of the answer"),
        ("the conjugate of the other order", lambda first, second: qe.conjugate(qe.multiply(first, second)), "other order too"),
    ],
    chapter.check_turn_in_degrees: [
        ("a constant, the value for 30° about y", lambda axis, degrees: qe.from_axis_angle([0, 1, 0], D(30)), "same quaternion for every axis"),
        ("SciPy's degrees flag", lambda axis, degrees: Rotation.from_rotvec(degrees * np.asarray(axis) / np.linalg.norm(axis), degrees=True).as_quat(scalar_first=True), "takes degrees itself"),
        ("quatedu's own degrees flag, through from_euler", _turn_by_from_euler, "takes degrees itself"),
        ("the degrees read as radians", lambda axis, degrees: qe.from_axis_angle(axis, degrees), "as radians"),
        ("the whole angle, by hand", lambda axis, degrees: np.r_[np.cos(D(degrees)), np.sin(D(degrees)) * np.asarray(axis) / np.linalg.norm(axis)], "θ instead of θ/2"),
        ("the angle halved by the learner, and again by from_axis_angle", lambda axis, degrees: qe.from_axis_angle(axis, D(degrees) / 2), "halves the angle itself"),
        ("scalar last", lambda axis, degrees: np.roll(qe.from_axis_angle(axis, D(degrees)), -1), "scalar last"),
        ("converted the wrong way", lambda axis, degrees: qe.from_axis_angle(axis, np.rad2deg(degrees)), "the wrong way"),
        ("the half-angle formula by hand, the axis not normalised: right for unit axes only", lambda axis, degrees: np.r_[np.cos(D(degrees) / 2), np.sin(D(degrees) / 2) * np.asarray(axis)], "unit vector"),
        ("the course's own turn(axis, degrees), which the checkers use", lambda axis, degrees: chapter.turn(axis, degrees), "the course's own turn"),
        ("the checker's reference solution, handed in", chapter.turn_in_degrees_reference, "the course's own turn_in_degrees_reference"),
        ("the checker's reference solution, inside a lambda", lambda axis, degrees: chapter.turn_in_degrees_reference(axis, degrees), "the course's own turn_in_degrees_reference"),
        ("the angle's sign dropped: turns the other way", lambda axis, degrees: qe.from_axis_angle(axis, -D(degrees)), "the other way"),
    ],
    chapter.check_order_prediction: [
        ("option b, the other order", "b", "the left-hand factor does not act first"),
        ("option c, the other order and clockwise", "c", "turning clockwise"),
        ("option d, as if y were left alone", "d", "Both turns move y"),
        ("not an option", "z", "choose one of"),
    ],
    chapter.check_turn_about_z: [
        ("a constant, the identity", [0, 0, 0, 1], "does not depend on θ"),
        ("the value at θ = π/2, computed above", [0, 0, np.sin(np.pi / 4), np.cos(np.pi / 4)], "does not depend on θ"),
        ("the library call, in this course's order", sp.Matrix(qe.from_axis_angle([0, 0, 1], T)), "this course's order"),
        ("the whole angle", [0, 0, sp.sin(T), sp.cos(T)], "θ instead of θ/2"),
        ("sin and cos swapped", [0, 0, HALF_COS, HALF_SIN], "sin and cos are swapped"),
        ("the sine and cosine halved, not the angle", [0, 0, sp.sin(T) / 2, sp.cos(T) / 2], "not the angle"),
        ("sin(θ/2) in the x entry", [HALF_SIN, 0, 0, HALF_COS], "turns about x"),
        ("−θ, negated as a whole", [0, 0, HALF_SIN, -HALF_COS], "turns by −θ"),
        ("degrees, and the whole angle", [0, 0, sp.sin(T * sp.pi / 180), sp.cos(T * sp.pi / 180)], "as if it were degrees"),
    ],
    chapter.check_from_axis_repair: [
        ("the library call it replaces", qe.from_axis_angle, "builds the quaternion for you"),
        ("the library inside a lambda", lambda axis, angle: qe.from_axis_angle(axis, angle), "builds the quaternion for you"),
        ("quatedu's exp of (0, θ/2 n)", lambda axis, angle: qe.exp(np.r_[0.0, np.asarray(axis, float) / np.linalg.norm(axis) * angle / 2]),
         "calls exp"),
        ("quatedu's power of a unit", lambda axis, angle: qe.power(np.r_[0.0, np.asarray(axis, float) / np.linalg.norm(axis)], angle / np.pi),
         "calls power"),
        ("SciPy", _from_axis_by_scipy, "builds the quaternion for you"),
        ("a constant, the identity", lambda axis, angle: np.array([1.0, 0, 0, 0]), "the identity for every axis"),
        ("the tutorial unrepaired", chapter.tutorial_from_axis, "(x, y, z, w)"),
        ("w and x swapped: right only for a turn about x", chapter._from_axis_ends_swapped, "swapped w and x"),
        ("the array reversed: right only about y", chapter._from_axis_reversed, "reversing the array"),
        ("q normalised instead of the axis: right for unit axes only", chapter._from_axis_normalised_after, "normalise the axis first"),
        ("w moved the wrong way", chapter._from_axis_rolled_back, "the wrong way"),
        ("the angle halved twice", chapter._from_axis_halved_twice, "halved twice"),
        ("w made positive: right up to the half turn only", _from_axis_w_made_positive, "270°"),
        ("the library's rotation vector, θ n", lambda axis, angle: qe.from_rotation_vector(angle * np.asarray(axis) / np.linalg.norm(axis)), "calls from_rotation_vector"),
        ("the library's Eigen-like AngleAxis", lambda axis, angle: qe.transforms.AngleAxis(angle, axis).quaternion(), "calls AngleAxis"),
        ("the library's path of turns about an axis", lambda axis, angle: qe.stereographic.rotation_path(axis, angle)[0], "calls rotation_path"),
        ("Exercise 3's reference, the angle in degrees", lambda axis, angle: chapter.turn_in_degrees_reference(axis, np.rad2deg(angle)), "calls turn_in_degrees_reference"),
    ],
}

(
    test_every_checker_lists_the_answers_that_do_not_understand,
    test_checker_refuses_an_answer_that_does_not_understand,
) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_scipy_agrees_with_the_course_apart_from_its_storage_order_for_every_seed():
    """SciPy, "in the rest (Hamilton's product, r2 * r1 for first r1, then r2, active turns of column vectors)",
    agrees with the course: for each seed's pair of unit quaternions, given to SciPy scalar first."""
    from scipy.spatial.transform import Rotation

    first, second = np.stack([qe.normalize(np.random.default_rng(seed).normal(size=(2, 4))) for seed in SEEDS], axis=1)
    v = np.array([1.0, 2.0, 3.0])
    scipy_first, scipy_second = Rotation.from_quat(first, scalar_first=True), Rotation.from_quat(second, scalar_first=True)
    product = (scipy_second * scipy_first).as_quat(scalar_first=True)
    assert np.abs(np.abs(np.sum(product * qe.multiply(second, first), axis=-1)) - 1).max() < 1e-12
    assert np.abs(scipy_first.as_matrix() - qe.to_matrix(first)).max() < 1e-12
    assert np.abs(scipy_first.apply(v) - qe.rotate(first, v)).max() < 1e-12
    assert np.abs(Rotation.from_rotvec([0, 0, np.pi / 2]).as_quat() - [0, 0, np.sin(np.pi / 4), np.cos(np.pi / 4)]).max() < 1e-15  # scalar last by default


def test_the_from_axis_repair_may_use_numpys_exp(capsys):
    """numpy's exp is not quatedu's: a repair that takes cos and sin of θ/2 from e^{iθ/2} is the learner's own."""
    def from_axis(axis, angle):
        n = np.asarray(axis, float) / np.linalg.norm(axis)
        half = np.exp(0.5j * angle)
        return np.r_[half.real, half.imag * n]

    assert chapter.check_from_axis_repair(from_axis) is True, capsys.readouterr().out
