"""Chapter 3, rotating vectors: the checkers and the demos of its course module."""

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, assert_each_slip_named, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import rotating_vectors as chapter
from quatedu.course import start_here
from quatedu.course.exercise import close

D = np.deg2rad
QX = qe.from_axis_angle([1, 0, 0], D(90))
QY = qe.from_axis_angle([0, 1, 0], D(90))
QZ = qe.from_axis_angle([0, 0, 1], D(90))
RX, RY, RZ = qe.to_matrix(QX), qe.to_matrix(QY), qe.to_matrix(QZ)
RX_60 = qe.to_matrix(qe.from_axis_angle([1, 0, 0], D(60)))
THIRD_TURN = np.array([0.5, 0.5, 0.5, 0.5])


def sandwich(q, v):  # the model answer of exercise 2
    return qe.multiply(qe.multiply(q, np.r_[0, v]), qe.conjugate(q))[1:]


def sandwich_other_way(q, v):  # the commonest slip: q* v q
    return qe.multiply(qe.multiply(qe.conjugate(q), np.r_[0, v]), q)[1:]


def half_angle_quaternion(axis, angle):  # the model answer of exercise 1
    unit_axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.r_[np.cos(angle / 2), np.sin(angle / 2) * unit_axis]


def whole_angle_quaternion(axis, angle):  # the commonest slip of exercise 1: θ for θ/2
    unit_axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.r_[np.cos(angle), np.sin(angle) * unit_axis]


def matrix_of_two_turns(first, second):  # the model answer of exercise 4
    return qe.to_matrix(qe.multiply(second, first))


def matrix_of_two_turns_other_order(first, second):  # its commonest slip: q_first q_second
    return qe.to_matrix(qe.multiply(first, second))


def repaired(q):  # the model answer of exercise 6
    w, x, y, z = q
    scale = np.sqrt(x * x + y * y + z * z)
    if scale == 0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    return np.array([x, y, z]) / scale, 2 * np.arccos(np.clip(w, -1, 1))


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_half_angle_quaternion, half_angle_quaternion, False, whole_angle_quaternion, "θ/2"),
    (chapter.check_sandwich, sandwich, False, sandwich_other_way, "other way"),
    (chapter.check_quarter_turn_prediction, "c", False, "a", "clockwise"),
    (chapter.check_matrix_of_two_turns, matrix_of_two_turns, False, matrix_of_two_turns_other_order, "other order"),
]


def test_rotation_with_a_zero_axis_still_draws():
    assert chapter.draw_rotation(0, 0, 0, 45).axes


@pytest.mark.parametrize(
    ("checker", "mistakes", "about_rotation"),
    [
        (chapter.check_half_angle_quaternion, chapter.HALF_ANGLE_MISTAKES, False),
        (chapter.check_sandwich, chapter.SANDWICH_MISTAKES, False),
        (chapter.check_matrix_of_two_turns, chapter.TWO_TURNS_MISTAKES, False),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, about_rotation, capsys):
    assert_each_slip_named(checker, mistakes, capsys, either_sign=about_rotation)


def test_the_slips_of_exercises_1_and_4_differ_where_they_are_named():
    """Each slip is wrong (and unlike every other) on the case where the checker first meets it."""
    for reference, cases, mistakes, as_rotation in [
        (qe.from_axis_angle, chapter.HALF_ANGLE_CASES, chapter.HALF_ANGLE_MISTAKES, True),
        (matrix_of_two_turns, chapter.TWO_TURNS_CASES, chapter.TWO_TURNS_MISTAKES, False),
    ]:
        for slip, message in mistakes:
            with np.errstate(all="ignore"):
                wrong_at = [i for i, (_, args) in enumerate(cases)
                            if not close(np.asarray(slip(*args), float), reference(*args), as_rotation)]
            assert wrong_at, f"the slip {message!r} is right on every case"


def test_the_order_matters_on_the_question_and_not_about_one_axis():
    first, second = chapter.TWO_TURNS_CASES[0][1]
    assert np.allclose(matrix_of_two_turns(first, second), RX_60 @ RY)
    assert not np.allclose(matrix_of_two_turns(first, second), matrix_of_two_turns_other_order(first, second))
    same_axis = chapter.TWO_TURNS_CASES[3][1]
    assert np.allclose(matrix_of_two_turns(*same_axis), matrix_of_two_turns_other_order(*same_axis))
    assert np.allclose(matrix_of_two_turns(*same_axis), qe.to_matrix(qe.from_axis_angle([0, 0, 1], D(80))))


def test_degrees_are_named_in_exercise_1(capsys):
    def read_as_degrees(axis, angle):
        return half_angle_quaternion(axis, np.deg2rad(angle))

    def fed_in_degrees(axis, angle):
        return half_angle_quaternion(axis, np.rad2deg(angle))

    for slip in (read_as_degrees, fed_in_degrees):
        assert chapter.check_half_angle_quaternion(slip) is False
        assert "degrees" in capsys.readouterr().out


def test_equivalent_right_answers_are_accepted(capsys):
    def wrapped_to_w_positive(axis, angle):  # -q where w < 0: the same rotation
        q = half_angle_quaternion(axis, angle)
        return -q if q[0] < 0 else q

    def as_a_list(axis, angle):  # scalar first, written out, the axis normalised by hand
        x, y, z = axis
        length = np.sqrt(x * x + y * y + z * z)
        s = np.sin(angle / 2) / length
        return [np.cos(angle / 2), s * x, s * y, s * z]

    for right in (wrapped_to_w_positive, as_a_list):
        assert chapter.check_half_angle_quaternion(right) is True
    assert chapter.check_matrix_of_two_turns(lambda first, second: qe.to_matrix(second) @ qe.to_matrix(first)) is True
    assert chapter.check_matrix_of_two_turns(lambda first, second: (qe.Quaternion(*second) * qe.Quaternion(*first)).to_matrix()) is True
    first, second = chapter.TWO_TURNS_CASES[0][1]
    assert np.allclose(matrix_of_two_turns(first, second), Rotation.from_euler("yx", [90, 60], degrees=True).as_matrix())  # SciPy agrees
    assert chapter.check_sandwich(lambda q, v: qe.multiply(qe.multiply(q, np.r_[0, v]), qe.conjugate(q))) is True  # (0, v') too
    assert chapter.check_sandwich(lambda q, v: qe.multiply(q, qe.multiply(np.r_[0, v], qe.conjugate(q)))[1:]) is True  # associativity
    capsys.readouterr()


def test_quarter_turn_prediction_and_its_reveal_are_true(capsys):
    assert chapter.check_quarter_turn_prediction("c") is True
    for wrong in "abde":
        assert chapter.check_quarter_turn_prediction(wrong) is False
        assert "counter-clockwise" in capsys.readouterr().out
    assert chapter.check_quarter_turn_prediction(...) is None
    v = np.array([3.0, 0.0, 0.0])
    turned = Rotation.from_rotvec([0, 0, np.pi / 2]).apply(v)  # SciPy, independent of quatedu
    assert np.allclose(turned, [0, 3, 0]) and np.allclose(qe.rotate(QZ, v), turned) and np.allclose(sandwich(QZ, v), turned)
    assert np.allclose(sandwich_other_way(QZ, v), [0, -3, 0])  # q* v q: the clockwise turn
    assert np.allclose(qe.rotate(qe.from_axis_angle([0, 0, 1], np.pi), v), [-3, 0, 0])  # the half turn
    assert np.allclose(qe.rotate(QZ, [0, 0, 3]), [0, 0, 3])  # along the axis: unchanged
    assert np.allclose(np.cross([0, 0, 1], [1, 0, 0]), [0, 1, 0])  # z × x = y


def test_nothing_above_exercise_3_shows_where_a_quarter_turn_about_z_sends_x():
    """The chapter's cells above exercise 3, and exercise 2's cases (whose messages show a right
    answer), turn nothing by a quarter turn about z."""
    import json
    from pathlib import Path

    cells = json.loads((Path(__file__).parents[2] / "notebooks" / "03-rotating-vectors.ipynb").read_text())["cells"]
    above = "".join("".join(c["source"]) for c in cells[: next(i for i, c in enumerate(cells) if "**Exercise 3" in "".join(c["source"]))])
    for telling in ("x goes to y", "x to y", "quarter_turn_z", "pure_x", "(0, 3, 0)", "about z and v"):
        assert telling not in above, telling
    for _, (q, _v) in chapter.SANDWICH_CASES:
        assert not np.allclose(np.abs(q), np.abs(QZ))
    earlier = "".join("".join(c["source"]) for name in ("00-start-here", "01-complex-numbers-and-2d-rotation", "02-hamiltons-algebra")
                      for c in json.loads((Path(__file__).parents[2] / "notebooks" / f"{name}.ipynb").read_text())["cells"])
    for telling in ("rotate(quarter_turn_z, [1, 0, 0])", "x itself turns to y", "[(z, x)"):  # nor do the chapters before it
        assert telling not in earlier, telling


def test_the_sandwich_cases_tell_the_sandwich_from_the_rotation():
    q2, v = chapter.SANDWICH_CASES[2][1]
    assert np.isclose(qe.norm(q2), 2)
    assert np.allclose(sandwich(q2, v), 4 * Rotation.from_quat(q2, scalar_first=True).apply(v))  # |q|^2 times the turn
    assert not np.allclose(sandwich(q2, v), qe.rotate(q2, v))


def test_q_v_without_q_star_is_named_as_a_quaternion_and_as_its_vector_part(capsys):
    assert chapter.check_sandwich(lambda q, v: qe.multiply(q, np.r_[0, v])) is False
    assert "q (0, v) alone" in capsys.readouterr().out
    assert chapter.check_sandwich(lambda q, v: qe.multiply(q, np.r_[0, v])[1:]) is False
    assert "q (0, v) alone" in capsys.readouterr().out


def test_half_sandwich_prediction_and_its_reveal(capsys):
    assert chapter.check_half_sandwich_prediction("b") is True
    for wrong in "ac":
        assert chapter.check_half_sandwich_prediction(wrong) is False
        assert "θ/2 = 45°" in capsys.readouterr().out
    assert chapter.check_half_sandwich_prediction(...) is None
    half = qe.multiply(QX, [0, 0, 1, 0])
    assert np.allclose(half, [0, 0, np.sqrt(0.5), np.sqrt(0.5)])  # the reveal is true
    assert np.allclose(qe.multiply(half, qe.conjugate(QX)), [0, 0, 0, 1])  # "a" is the full sandwich
    assert not np.isclose(qe.multiply(QX, [0, 1, 0, 0])[0], 0)  # along the axis q v is not pure


def test_first_column_accepts_every_form_equal_for_every_q_and_names_each_slip(capsys):
    w, x, y, z = chapter.matrix_symbols()
    q = [w, x, y, z]
    length2 = w**2 + x**2 + y**2 + z**2
    rights = [
        sp.Matrix([w**2 + x**2 - y**2 - z**2, 2 * (x * y + w * z), 2 * (x * z - w * y)]),
        sp.Matrix(qe.multiply(qe.multiply(q, [0, 1, 0, 0]), qe.conjugate(q))[1:]),
        [length2 - 2 * (y**2 + z**2), 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y],
        length2 * sp.Matrix(qe.to_matrix(q))[:, 0],
    ]
    for right in rights:
        assert chapter.check_first_column(right) is True
        assert "✅" in capsys.readouterr().out
    inverse_turn = sp.Matrix(qe.multiply(qe.multiply(qe.conjugate(q), [0, 1, 0, 0]), q)[1:])  # q* v q
    assert chapter.check_first_column(inverse_turn) is False
    assert "inverse turn" in capsys.readouterr().out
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

    for right in (repaired, any_axis_at_identity, with_atan2):
        assert chapter.check_axis_angle_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q): ...

    assert chapter.check_axis_angle_repair(untried) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_axis_angle_repair(lambda q: q) is False  # four numbers, not (axis, angle)
    out = capsys.readouterr().out
    assert "❌" in out and "Traceback" not in out
    assert chapter.check_axis_angle_repair(...) is None
    assert chapter.check_axis_angle_repair(3) is False


def test_the_360_degree_titles_read_as_the_text_says():
    """"At 360° the left title reads q = (−1, 0, 0, 0) … the right title reads −q = (1, 0, 0, 0)"."""
    left, right = (ax.get_title() for ax in chapter.draw_rotation(1, 1, 1, 360).axes[:2])
    assert left.startswith("q = (−1.000, +0.000, +0.000, +0.000)") and right.startswith("−q = (+1.000, +0.000, +0.000, +0.000)")


def test_untried_function_exercises_are_quiet(capsys):
    def untried_sandwich(q, v): ...

    assert chapter.check_sandwich(untried_sandwich) is None
    assert chapter.check_sandwich(...) is None
    assert capsys.readouterr().out == ""


# --- the chapter's claims, re-run ---------------------------------------------------------------


def _draws(size, seeds=SEEDS):
    return np.concatenate([np.random.default_rng(seed).normal(size=size) for seed in seeds])


def test_the_sandwich_is_rodrigues_and_halves_for_every_seed():
    """The chapter draws one axis and vector from seed 3: the same holds for all 200 seeds."""
    axis = _draws((1, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    vector, angle = _draws((1, 3)), 1.1
    dot = np.sum(axis * vector, axis=1, keepdims=True)
    rodrigues = vector * np.cos(angle) + (1 - np.cos(angle)) * dot * axis + np.sin(angle) * np.cross(axis, vector)
    q = qe.from_axis_angle(axis, angle)
    assert np.allclose(qe.rotate(q, vector), rodrigues)
    assert np.allclose(Rotation.from_rotvec(axis * angle).apply(vector), rodrigues)  # SciPy agrees
    perpendicular = np.cross(axis, vector)
    half_way = qe.multiply(q, np.concatenate([np.zeros((len(q), 1)), perpendicular], axis=1))
    assert np.allclose(half_way[:, 0], 0)
    assert np.allclose(half_way[:, 1:], Rotation.from_rotvec(axis * angle / 2).apply(perpendicular))
    along = qe.multiply(q, np.concatenate([np.zeros((len(q), 1)), axis], axis=1))
    assert np.allclose(along[:, 0], -np.sin(angle / 2))


def test_the_double_cover_and_the_matrix_hold_for_every_seed():
    """Seed 33's and seed 3's batches in the chapter: back from a matrix is q or −q, and
    quatedu's matrix and turn agree with SciPy, for all seeds."""
    q = _draws((50, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    R = qe.to_matrix(q)
    for back in (qe.from_matrix(R), Rotation.from_matrix(R).as_quat(scalar_first=True)):
        assert np.allclose(np.abs(np.sum(back * q, axis=1)), 1)
    assert np.allclose(R, Rotation.from_quat(q, scalar_first=True).as_matrix())
    vectors = _draws((50, 3))
    assert np.allclose(qe.rotate(q, vectors), Rotation.from_quat(q, scalar_first=True).apply(vectors))
    assert np.allclose(R @ np.swapaxes(R, 1, 2), np.eye(3)) and np.allclose(np.linalg.det(R), 1)
    rotvecs = _draws((10, 3))
    axes, angles = qe.to_axis_angle(Rotation.from_rotvec(rotvecs).as_quat(scalar_first=True))
    assert np.allclose(axes * angles[:, None], Rotation.from_rotvec(rotvecs).as_rotvec())


def test_only_q_and_minus_q_give_the_identity_matrix():
    w, x, y, z = sp.symbols("w x y z", real=True)
    R = sp.Matrix(qe.to_matrix([w, x, y, z])).subs(w**2 + x**2 + y**2 + z**2, 1)
    solutions = sp.solve([R[0, 0] - 1, R[1, 1] - 1, R[2, 2] - 1, w**2 + x**2 + y**2 + z**2 - 1], [w, x, y, z], dict=True)
    assert sorted(tuple(s[v] for v in (w, x, y, z)) for s in solutions) == [(-1, 0, 0, 0), (1, 0, 0, 0)]


def test_acos_loses_every_digit_of_a_nanoradian_turn():
    tiny = qe.from_axis_angle([0, 0, 1], 1e-9)
    assert tiny[0] == 1.0 and 2 * np.arccos(tiny[0]) == 0.0
    assert np.isclose(2 * np.arctan2(np.linalg.norm(tiny[1:]), tiny[0]), 1e-9, rtol=1e-12, atol=0)


# --- answers that do not understand -------------------------------------------------------------


def rotate_by_matrix(q, v):
    return qe.to_matrix(q) @ np.asarray(v, float)


def question_case_only_1(axis, angle):  # the question's answer typed in: right for 90° about y only
    return np.array([np.cos(np.pi / 4), 0.0, np.sin(np.pi / 4), 0.0])


def vector_part_normalised(axis, angle):  # 0/0 at no turn: NaN in a notebook, where numpy only warns
    vector = np.sin(angle / 2) * np.asarray(axis, float)
    with np.errstate(all="ignore"):
        return np.r_[np.cos(angle / 2), vector / np.linalg.norm(vector)]


def shown_case_only(q, v):  # the first case typed in: right for the third turn on x only
    return np.array([0.0, 1.0, 0.0])


def identity_only_repair(q):  # the identity repaired (the case the text shows), not -1
    if np.array_equal(q, [1.0, 0.0, 0.0, 0.0]):
        return np.array([1.0, 0.0, 0.0]), 0.0
    return chapter.tutorial_get_axis_angle(q)


W, X, Y, Z = chapter.matrix_symbols()
PRINTED_R = sp.Matrix([
    [1 - 2 * (Y**2 + Z**2), 2 * (X * Y - W * Z), 2 * (X * Z + W * Y)],
    [2 * (X * Y + W * Z), 1 - 2 * (X**2 + Z**2), 2 * (Y * Z - W * X)],
    [2 * (X * Z - W * Y), 2 * (Y * Z + W * X), 1 - 2 * (X**2 + Y**2)],
])  # the unit form the chapter prints

def _axis_angle_by_log(q):
    vector = 2 * qe.log(q)[1:]
    angle = np.linalg.norm(vector)
    return (vector / angle if angle else np.array([1.0, 0.0, 0.0])), angle


NOT_UNDERSTANDING = {
    chapter.check_half_angle_quaternion: [
        ("a constant", lambda axis, angle: np.array([1.0, 0, 0, 0]), "same quaternion for every"),
        ("a repair of the question's case only", question_case_only_1, "same quaternion for every"),
        ("the library call it replaces", lambda axis, angle: qe.from_axis_angle(axis, angle), "calls from_axis_angle"),
        ("kinematics.integrate: the rate angle n̂ for one second from 1, which is exp",
         lambda axis, angle: qe.kinematics.integrate(np.array([1.0, 0, 0, 0]), angle * np.asarray(axis, float) / np.linalg.norm(axis), 1.0), "calls integrate"),
        ("a Camera's private turn about its own axis", lambda axis, angle: qe.Camera()._turn_locally(axis, angle).orientation, "calls Camera, _turn_locally"),
        ("the library function itself, the checker's reference", qe.from_axis_angle, "library's own from_axis_angle"),
        ("the library's rotation vector", lambda axis, angle: qe.from_rotation_vector(angle * np.asarray(axis) / np.linalg.norm(axis)), "calls from_rotation_vector"),
        ("the library's exponential of (0, θ/2 n̂)", lambda axis, angle: qe.exp(np.r_[0, angle / 2 * np.asarray(axis) / np.linalg.norm(axis)]), "calls exp"),
        ("a power of the pure unit axis, the half turn", lambda axis, angle: qe.power(np.r_[0, np.asarray(axis) / np.linalg.norm(axis)], angle / np.pi), "calls power"),
        ("slerp from 1 to the half turn", lambda axis, angle: qe.slerp([1.0, 0, 0, 0], np.r_[0, np.asarray(axis) / np.linalg.norm(axis)], angle / np.pi), "calls slerp"),
        ("the library's Quaternion from an axis and angle", lambda axis, angle: np.asarray(qe.Quaternion.from_axis_angle(axis, angle)), "calls from_axis_angle"),
        ("sympy's Quaternion from an axis and angle", lambda axis, angle: np.array(sp.Quaternion.from_axis_angle(tuple(np.asarray(axis) / np.linalg.norm(axis)), angle).to_Matrix(), float).ravel(), "calls from_axis_angle"),
        ("the library's Eigen-style AngleAxis", lambda axis, angle: np.asarray(qe.transforms.AngleAxis(angle, axis).quaternion()), "calls AngleAxis"),
        ("SciPy's rotation vector", lambda axis, angle: Rotation.from_rotvec(angle * np.asarray(axis) / np.linalg.norm(axis)).as_quat(scalar_first=True), "calls as_quat, from_rotvec"),
        ("SciPy's Euler angles about y", lambda axis, angle: Rotation.from_euler("y", angle).as_quat(scalar_first=True), "calls as_quat, from_euler"),
        ("SciPy's from_quat normalising an unnormalised axis", lambda axis, angle: Rotation.from_quat(np.r_[np.cos(angle / 2), np.sin(angle / 2) * np.asarray(axis)], scalar_first=True).as_quat(scalar_first=True), "calls as_quat, from_quat"),
        ("the library's matrix, converted", lambda axis, angle: qe.from_matrix(Rotation.from_rotvec(angle * np.asarray(axis) / np.linalg.norm(axis)).as_matrix()), "from_matrix"),
        ("the course's turn, in degrees", lambda axis, angle: chapter.turn(axis, np.rad2deg(angle)), "calls the course's own turn"),
        ("chapter 0's reference, in degrees", lambda axis, angle: start_here.turn_in_degrees_reference(axis, np.rad2deg(angle)), "calls the course's own turn_in_degrees_reference"),
        ("the course module's own slip machinery", lambda axis, angle: chapter._half_angle(axis, angle), "calls the course's own _half_angle"),
        ("the whole angle, not its half", whole_angle_quaternion, "θ instead of θ/2"),
        ("the angle read as degrees", lambda axis, angle: half_angle_quaternion(axis, np.deg2rad(angle)), "degrees"),
        ("scalar last", lambda axis, angle: np.roll(half_angle_quaternion(axis, angle), -1), "scalar last"),
        ("the axis not normalised", lambda axis, angle: np.r_[np.cos(angle / 2), np.sin(angle / 2) * np.asarray(axis, float)], "not normalised"),
        ("the whole quaternion normalised afterwards", lambda axis, angle: qe.normalize(np.r_[np.cos(angle / 2), np.sin(angle / 2) * np.asarray(axis, float)]), "normalising the whole quaternion"),
        ("the vector part normalised (0/0 at no turn)", vector_part_normalised, "normalises the vector part"),
        ("the angle's sign dropped", lambda axis, angle: half_angle_quaternion(axis, abs(angle)), "sign was lost"),
        ("the other way round", lambda axis, angle: half_angle_quaternion(axis, -angle), "other way"),
        ("cos and sin swapped", lambda axis, angle: np.r_[np.sin(angle / 2), np.cos(angle / 2) * np.asarray(axis) / np.linalg.norm(axis)], "swapped"),
        ("w made positive on its own, above π", lambda axis, angle: np.abs(half_angle_quaternion(axis, angle)) * np.r_[1, np.sign(np.sin(angle / 2)) * np.sign(axis)], "made positive on its own"),
        ("the axis and angle side by side", lambda axis, angle: np.r_[np.asarray(axis) / np.linalg.norm(axis), angle], "side by side"),
    ],
    chapter.check_sandwich: [
        ("a constant", lambda q, v: np.array([0.0, 1.0, 0.0]), "same vector for every"),
        ("a repair of the shown case only", shown_case_only, "same vector for every"),
        ("the library call it replaces", lambda q, v: qe.rotate(q, v), "calls rotate"),
        ("the library function itself", qe.rotate, "library's own rotate"),
        ("SciPy's apply", lambda q, v: Rotation.from_quat(q, scalar_first=True).apply(v), "calls apply"),
        ("the matrix instead of the sandwich", rotate_by_matrix, "calls to_matrix"),
        ("the inverse turn, q* v q", sandwich_other_way, "other way"),
        ("q v alone", lambda q, v: qe.multiply(q, np.r_[0, v])[1:], "q (0, v) alone"),
        ("q v q, no conjugate", lambda q, v: qe.multiply(qe.multiply(q, np.r_[0, v]), q)[1:], "conjugate"),
        ("the vector normalised first", lambda q, v: sandwich(q, np.asarray(v, float) / np.linalg.norm(v)), "normalised"),
        ("v multiplied as a bare 3-vector", lambda q, v: qe.multiply(qe.multiply(q, v), qe.conjugate(q)), "pure quaternion (0, v)"),
        ("q normalised first, as qe.rotate does", lambda q, v: sandwich(np.asarray(q) / np.linalg.norm(q), v), "scales by |q|²"),
        ("the inverse for the conjugate, as the rule's cell does for 2q", lambda q, v: qe.multiply(qe.multiply(q, np.r_[0, v]), qe.inverse(q))[1:], "q (0, v) q⁻¹"),
        ("the library's unit-q matrix", lambda q, v: qe.to_matrix_assuming_unit(q) @ v, "calls to_matrix_assuming_unit"),
        ("the printed unit-q matrix typed in", chapter._unit_matrix_times, "only for |q| = 1"),
        ("the course's own sandwich, handed in", chapter.sandwich, "the course's own sandwich"),
        ("the course's own sandwich, inside a lambda", lambda q, v: chapter.sandwich(q, v), "calls the course's own sandwich"),
        ("the unit-q matrix of the course, on q/|q|, scaled by |q|²", lambda q, v: chapter._unit_matrix_times(np.asarray(q) / np.linalg.norm(q), v) * np.dot(q, q), "calls the course's own _unit_matrix_times"),
        ("the library's dual quaternion, moving the point", lambda q, v: qe.dual_quaternion.transform_point(qe.dual_quaternion.from_rotation_translation(np.asarray(q) / np.linalg.norm(q), [0, 0, 0]), v) * np.dot(q, q), "calls transform_point"),
    ],
    chapter.check_quarter_turn_prediction: [
        ("the clockwise turn, q* v q", "a", "counter-clockwise"),
        ("the half turn", "b", "half turn"),
        ("the vector normalised, as the tutorial does", "d", "lost the length"),
        ("v unturned", "e", "along the axis"),
        ("the vector typed in, not a choice", [0, 3, 0], "choose one of"),
        ("a non-option", "x", "choose one of"),
    ],
    chapter.check_matrix_of_two_turns: [
        ("a constant", lambda first, second: np.eye(3), "same matrix for every"),
        ("a repair of the question's case only", lambda first, second: RX_60 @ RY, "same matrix for every"),
        ("a Camera turned about world axes, q · orientation: the order decided for you",
         lambda first, second: qe.to_matrix(qe.Camera(orientation=first).rotate(second).orientation), "calls Camera"),
        ("SciPy's Rotation composition", lambda first, second: (Rotation.from_quat(second, scalar_first=True) * Rotation.from_quat(first, scalar_first=True)).as_matrix(), "calls Rotation, as_matrix, from_quat"),
        ("SciPy's from_euler, which composes for you", lambda first, second: Rotation.from_euler("yx", [90, 60], degrees=True).as_matrix(), "from_euler"),
        ("SciPy's matrices composed as Rotations", lambda first, second: (Rotation.from_matrix(qe.to_matrix(second)) * Rotation.from_matrix(qe.to_matrix(first))).as_matrix(), "calls Rotation, as_matrix, from_matrix"),
        ("the library's from_euler of the Euler angles", lambda first, second: qe.to_matrix(qe.from_euler([np.pi / 2, np.pi / 3, 0.0], "yxz")), "calls from_euler"),
        ("the library's AngleAxis product", lambda first, second: (qe.transforms.AngleAxis.from_quaternion(second) * qe.transforms.AngleAxis.from_quaternion(first)).to_matrix(), "calls AngleAxis, from_quaternion"),
        ("the checker's reference, handed in", chapter._matrix_of_two_turns, "the checker's answer"),
        ("the checker's reference, inside a lambda", lambda first, second: chapter._matrix_of_two_turns(first, second), "calls the course's own _matrix_of_two_turns"),
        ("the other order, q_first q_second", matrix_of_two_turns_other_order, "q_first q_second"),
        ("the matrices in the other order", lambda first, second: qe.to_matrix(first) @ qe.to_matrix(second), "other order"),
        ("the transposed answer", lambda first, second: matrix_of_two_turns(first, second).T, "transpose"),
        ("the inverse of the other order, both conjugated", lambda first, second: qe.to_matrix(qe.multiply(qe.conjugate(second), qe.conjugate(first))), "inverse of the other order"),
        ("the second turn's matrix transposed, R(second)ᵀ R(first)", lambda first, second: qe.to_matrix(second).T @ qe.to_matrix(first), "second turn's matrix is transposed"),
        ("the second turn conjugated, second* first", lambda first, second: qe.to_matrix(qe.multiply(qe.conjugate(second), first)), "second turn's matrix is transposed"),
        ("the first turn's matrix transposed, R(second) R(first)ᵀ", lambda first, second: qe.to_matrix(second) @ qe.to_matrix(first).T, "first turn's matrix is transposed"),
        ("the first turn conjugated, second first*", lambda first, second: qe.to_matrix(qe.multiply(second, qe.conjugate(first))), "first turn's matrix is transposed"),
        ("the first transposed and the order reversed, R(first)ᵀ R(second)", lambda first, second: qe.to_matrix(first).T @ qe.to_matrix(second), "this does `second` first"),
        ("the product of the second transposed and the first, transposed", lambda first, second: (qe.to_matrix(second).T @ qe.to_matrix(first)).T, "this does `second` first"),
        ("the second transposed and the order reversed, R(first) R(second)ᵀ", lambda first, second: qe.to_matrix(first) @ qe.to_matrix(second).T, "undoes `second` before"),
        ("first second*, as quaternions", lambda first, second: qe.to_matrix(qe.multiply(first, qe.conjugate(second))), "undoes `second` before"),
        ("the transposes multiplied in the order of the turns, R(first)ᵀ R(second)ᵀ", lambda first, second: qe.to_matrix(first).T @ qe.to_matrix(second).T, "the same matrix as R(first)ᵀ R(second)ᵀ"),
        ("the transposes multiplied the other way, R(second)ᵀ R(first)ᵀ", lambda first, second: qe.to_matrix(second).T @ qe.to_matrix(first).T, "the factors stand in the right order, but each turn is conjugated"),
        ("each turn conjugated, in the right order, second* first*", lambda first, second: qe.to_matrix(qe.multiply(qe.conjugate(second), qe.conjugate(first))), "the same matrix as R(second)ᵀ R(first)ᵀ"),
        ("the first turn with its axis turned", lambda first, second: qe.to_matrix(qe.multiply(qe.multiply(second, first), qe.conjugate(second))), "axis turned"),
        ("the matrices multiplied element by element", lambda first, second: qe.to_matrix(first) * qe.to_matrix(second), "element by element"),
        ("only the first turn", lambda first, second: qe.to_matrix(first), "only the first turn"),
        ("only the second turn", lambda first, second: qe.to_matrix(second), "only the second turn"),
        ("the quaternion, not its matrix", lambda first, second: qe.multiply(second, first), "should return (3, 3)"),
    ],
    chapter.check_half_sandwich_prediction: [
        ("the whole turn, as the full sandwich gives", "a", "θ/2 = 45°"),
        ("not a vector", "c", "θ/2 = 45°"),
        ("a non-option", "45°", "choose one of"),
    ],
    chapter.check_first_column: [
        ("a constant", 0, "shape"),
        ("the printed matrix, whole", PRINTED_R, "shape"),
        ("the printed matrix's first column", PRINTED_R[:, 0], "for a unit q"),
        ("the library call, R's column", sp.Matrix(qe.to_matrix([W, X, Y, Z]))[:, 0], "for a unit q"),
        ("the printed matrix's first row", PRINTED_R[0, :].T, "first row"),
        ("the inverse turn, q* e_x q", sp.Matrix(qe.multiply(qe.multiply(qe.conjugate([W, X, Y, Z]), [0, 1, 0, 0]), [W, X, Y, Z])[1:]), "inverse turn"),
        ("half of it", sp.Matrix([W**2 + X**2 - Y**2 - Z**2, 2 * (X * Y + W * Z), 2 * (X * Z - W * Y)]) / 2, "factor 2"),
        ("|q|^2 times the printed unit-q column", (W**2 + X**2 + Y**2 + Z**2) * PRINTED_R[:, 0], "already assumes |q| = 1"),
    ],
    chapter.check_axis_angle_repair: [
        ("a constant", lambda q: (np.array([1.0, 0, 0]), 0.0), "same (axis, angle) for every q"),
        ("the library call it replaces", lambda q: qe.to_axis_angle(q), "calls to_axis_angle"),
        ("the library function itself", qe.to_axis_angle, "library's own to_axis_angle"),
        ("SciPy's rotation vector", lambda q: (Rotation.from_quat(q, scalar_first=True).as_rotvec(), 1.0), "calls as_rotvec"),
        ("the tutorial's function unrepaired, at the exact identity", chapter.tutorial_get_axis_angle, "identity has no axis"),
        ("a repair of the shown case only, the identity and not -1", identity_only_repair, "identity has no axis"),
        ("the zero vector as the identity's axis", chapter._zero_axis_at_identity, "zero vector is no axis"),
        ("the zero vector from np.nan_to_num", lambda q: (np.nan_to_num(chapter.tutorial_get_axis_angle(q)[0]), 2 * np.arccos(q[0])), "zero vector is no axis"),
        ("the library's rotation vector", lambda q: (np.array([1.0, 0, 0]), np.linalg.norm(qe.to_rotation_vector(q))), "calls to_rotation_vector"),
        ("SciPy's angle", lambda q: (np.array([1.0, 0, 0]), Rotation.from_quat(q, scalar_first=True).magnitude()), "calls magnitude"),
        ("the angle in degrees", chapter._angle_in_degrees, "degrees"),
        ("(angle, axis), the other order", lambda q: tuple(reversed(repaired(q))), "in that order"),
        ("the course's own model repair, handed in", chapter._repaired, "the course's own _repaired"),
        ("the course's own model repair, inside a lambda", lambda q: chapter._repaired(q), "calls the course's own _repaired"),
        ("the course's own 'angle not doubled' slip, doubled back", lambda q: (chapter._axis_angle_without_the_two(q)[0], 2 * chapter._axis_angle_without_the_two(q)[1]), "calls the course's own _axis_angle_without_the_two"),
        ("the library's Eigen-style AngleAxis", lambda q: (lambda t: (t.axis, t.angle))(qe.transforms.AngleAxis.from_quaternion(q)), "calls AngleAxis, from_quaternion"),
        ("twice the library's log, the rotation vector", _axis_angle_by_log, "calls log"),
    ],
}

(
    test_every_checker_lists_the_answers_that_do_not_understand,
    test_checker_refuses_an_answer_that_does_not_understand,
) = refusal_laws(chapter, NOT_UNDERSTANDING)
