"""Chapter 4, the three-sphere: the checkers, the demos and the belt animation of its course module."""

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import three_sphere as chapter

D = np.deg2rad
IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])

def published_repair(quaternions):
    """The notebook's solution to the debug exercise, as a learner writes it (the module's own
    reference is a ready-made lift, which the checker refuses)."""
    quaternions = np.asarray(quaternions, dtype=float)
    path = [quaternions[0]]
    for q in quaternions[1:]:
        if np.dot(q, path[-1]) < 0:
            q = -q
        path.append(q)
    return np.array(path)


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_half_turn_landing, "b", False, "a", "−k"),
    (chapter.check_shadow_distance, lambda t: np.sin(min(t, 2 * np.pi - t) / 2) / (1 + abs(np.cos(t / 2))), False, lambda t: np.tan(t / 2), "tan(t/4)"),
    (chapter.check_ball_point, lambda axis, angle: (np.pi - np.remainder(np.pi - angle, 2 * np.pi)) * np.asarray(axis), False, lambda axis, angle: angle * np.asarray(axis), "|θ| ≤ π"),
    (chapter.check_continuous_path, published_repair, False, chapter.continuous_path_buggy, "w ≥ 0 at every frame"),
]


def the_inverse():
    x, y, z = chapter.inverse_symbols()
    r2 = x**2 + y**2 + z**2
    return [(1 - r2) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), 2 * z / (1 + r2)]


CASES.append((chapter.check_inverse_projection, lambda x, y, z: _inverse_of(x, y, z), False, lambda x, y, z: _inverse_of(x, y, z)[:1] + [c / 2 for c in _inverse_of(x, y, z)[1:]], "factor 2"))


# --- the answers that do not understand, each refused with a message that teaches ------------


def _inverse_answers():
    x, y, z = chapter.inverse_symbols()
    r2 = x**2 + y**2 + z**2
    return [
        ("a constant: the identity", lambda x, y, z: [1, 0, 0, 0], "its shadow v/(1 + w) is not p"),
        ("a value, not the function: the identity", [1, 0, 0, 0], "not its value"),
        ("the shadow's own point (0, p), never lifted to the sphere", lambda x, y, z: [0, x, y, z], "not on the unit 3-sphere"),
        ("the library call it replaces, as a value", qe.stereographic.unproject([x, y, z]), "`stereographic.unproject`'s answer pasted in"),
        ("the library's value pasted as a list", list(qe.stereographic.unproject([x, y, z])), "not its value"),
        ("the summary's inverse typed in as a list", [(1 - r2) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), 2 * z / (1 + r2)], "not its value"),
        ("the library's value pasted into a function that returns it", _returns_pasted, "whatever it is given"),
        ("a function that calls the library", lambda x, y, z: list(qe.stereographic.unproject([x, y, z])), "calls quatedu's `stereographic.unproject`"),
        ("a function that calls it under another name", _renamed_unproject, "calls quatedu's `stereographic.unproject`"),
        ("a function that calls it through a helper of its own", _through_a_helper, "calls quatedu's `stereographic.unproject`"),
        ("the light −1, where the ray starts", lambda x, y, z: [-1, 0, 0, 0], "the light"),
        ("w right, the vector part unscaled: the shown origin repaired only", lambda x, y, z: [(1 - x**2 - y**2 - z**2) / (1 + x**2 + y**2 + z**2), x, y, z], "not on the unit 3-sphere"),
        ("a unit point with the axes swapped", lambda x, y, z: [(1 - x**2 - y**2 - z**2) / (1 + x**2 + y**2 + z**2), *(2 * c / (1 + x**2 + y**2 + z**2) for c in (y, x, z))], "shadow v/(1 + w) is not p"),
        ("the summary's inverse typed into a function that ignores its arguments", lambda a, b, c: [(1 - r2) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), 2 * z / (1 + r2)], "whatever it is given"),
    ]


PASTED = list(qe.stereographic.unproject(list(chapter.inverse_symbols())))  # computed in another cell


def _returns_pasted(x, y, z):
    return PASTED


def _renamed_unproject(x, y, z):
    return [*undo([x, y, z])]


def _helper(p):
    return qe.stereographic.unproject(p)


def _through_a_helper(x, y, z):
    return list(_helper([x, y, z]))


undo = qe.stereographic.unproject  # a learner's renamed import


def _constant_path(quaternions):
    return np.tile([1.0, 0.0, 0.0, 0.0], (len(quaternions), 1))


def _path_doubled(quaternions):  # the right signs, but a length forgotten
    return 2 * published_repair(quaternions)


lift = chapter.lift_from_one  # a learner's renamed import


def shadow(points):
    """The chapter's one-line projection, as its notebook defines it."""
    points = np.asarray(points, dtype=float)
    return points[..., 1:] / (1 + points[..., :1])


def _ball_point_by_to_axis_angle(axis, angle):
    turn_axis, turn_angle = qe.to_axis_angle(qe.from_axis_angle(axis, angle))
    return turn_angle * turn_axis


def _shadow_through_exp(t):
    """q(t) from quatedu's exp, the quaternion with w ≥ 0 and |v|/(1 + w) by hand: exp builds q for the learner."""
    q = qe.exp([0.0, 0.0, 0.0, t / 2])
    q = -q if q[0] < 0 else q
    return np.linalg.norm(q[1:]) / (1 + q[0])


NOT_UNDERSTANDING = {
    chapter.check_half_turn_landing: [
        ("one point only, forgetting −k", "a", "−k"),
        ("infinity, which is −1's", "c", "full turn"),
        ("the rotation ball's point", "d", "another picture"),
        ("not an option", "k", "choose one of"),
    ],
    chapter.check_inverse_projection: _inverse_answers(),
    chapter.check_continuous_path: [
        ("a constant path", _constant_path, "only choose each quaternion's sign"),
        ("the input handed back unchanged", lambda quaternions: np.asarray(quaternions), "w ≥ 0 at every frame"),
        ("the stub's rule, w ≥ 0", chapter.continuous_path_buggy, "w ≥ 0 at every frame"),
        ("a repair of the exact half-turn samples only", chapter.continuous_path_toggle_at_zero, "w ≥ 0 at every frame"),
        ("compared with the first quaternion", chapter.continuous_path_from_first, "with the first one"),
        ("compared with the input, not the repaired path", chapter.continuous_path_from_input, "as it came in"),
        ("right signs, length changed", _path_doubled, "must not change the rotations"),
        ("the chapter's own lift, used above the exercise", chapter.lift_from_one, "ready-made lift"),
        ("a repair that calls the chapter's lift", lambda quaternions: chapter.lift_from_one(quaternions), "`lift_from_one`"),
        ("the chapter's lift under another name", lambda quaternions: lift(quaternions), "`lift_from_one`"),
        ("the module's reference", chapter.continuous_path_reference, "ready-made lift"),
        ("the library's sign alignment for squad", lambda quaternions: qe.interpolate._consistent_keys(quaternions), "`_consistent_keys`"),
    ],
    chapter.check_shadow_distance: [
        ("a constant: the 90° turn's distance, the old question's number", lambda t: np.tan(np.pi / 8), "same distance for every t"),
        ("the value printed above, √3", lambda t: np.sqrt(3), "same distance for every t"),
        ("the library call it replaces", lambda t: np.linalg.norm(qe.stereographic.project(qe.from_axis_angle([0, 0, 1], t))), "calls from_axis_angle, project"),
        ("quatedu's exp of t/2 k, the sign taken by hand", _shadow_through_exp, "calls exp"),
        ("the chapter's own one-line shadow", lambda t: np.linalg.norm(shadow(qe.from_axis_angle([0, 0, 1], t))), "calls from_axis_angle, shadow"),
        ("the library's projection of a quaternion built by hand", lambda t: np.linalg.norm(qe.stereographic.project([np.cos(t / 2), 0, 0, np.sin(t / 2)])), "calls project"),
        ("the summary's tan(t/4), true up to the half turn only", lambda t: np.tan(t / 4), "the quaternion with w ≥ 0 is then −q(t)"),
        ("v/(1 + w) of q(t), w's sign never looked at: the shown 90° only", lambda t: abs(np.sin(t / 2)) / (1 + np.cos(t / 2)), "the quaternion with w ≥ 0 is then −q(t)"),
        ("its partner −q", lambda t: 1 / np.tan(t / 4) if t else np.inf, "−q(t) lands"),
        ("the angle halved once", lambda t: np.tan(t / 2), "tan(t/4)"),
        ("the rotation vector's length", lambda t: min(t, 2 * np.pi - t), "rotation vector"),
        ("the vector part without the division", lambda t: abs(np.sin(t / 2)), "divide by 1 + w"),
        ("the division without the vector part", lambda t: 1 / (1 + abs(np.cos(t / 2))), "1/(1 + w) alone"),
        ("t read as degrees", lambda t: np.tan(min(np.deg2rad(t), 2 * np.pi - np.deg2rad(t)) / 4), "as if it were degrees"),
        ("the converter itself, run on the turn's matrix written by hand: it hands over the sign the exercise asks about",
         lambda t: (lambda q: np.linalg.norm(q[1:]) / (1 + q[0]))(qe.from_matrix([[np.cos(t), -np.sin(t), 0], [np.sin(t), np.cos(t), 0], [0, 0, 1]])),
         "calls from_matrix"),
        ("q built by from_euler", lambda t: (lambda q: np.linalg.norm(q[1:]) / (1 + abs(q[0])))(qe.from_euler([t, 0, 0], "zyx")), "calls from_euler"),
        ("q built by slerp from 1 to k", lambda t: (lambda q: np.linalg.norm(q[1:]) / (1 + abs(q[0])))(qe.slerp(qe.IDENTITY, [0, 0, 0, 1], t / np.pi)), "calls slerp"),
        ("the chapter's path points, the shadow of q(t)", lambda t: np.linalg.norm(chapter.rotation_path_points([0, 0, 1], np.rad2deg(min(t, 2 * np.pi - t)))[1]), "calls rotation_path_points"),
        ("the chapter's reference, handed in", chapter.shadow_distance_reference, "reference answer"),
        ("the chapter's reference, called", lambda t: chapter.shadow_distance_reference(t), "calls shadow_distance_reference"),
    ],
    chapter.check_ball_point: [
        ("a constant: the old question's point for 270° about z", lambda axis, angle: np.array([0, 0, -np.pi / 2]), "same point for every turn"),
        ("a constant: the identity", lambda axis, angle: np.zeros(3), "same point for every turn"),
        ("the library call it replaces", lambda axis, angle: qe.to_rotation_vector(qe.from_axis_angle(axis, angle)), "calls to_rotation_vector"),
        ("the library's axis and angle", _ball_point_by_to_axis_angle, "calls to_axis_angle"),
        ("the library's logarithm", lambda axis, angle: 2 * qe.log(qe.from_axis_angle(axis, angle))[1:], "calls log"),
        ("SciPy", lambda axis, angle: Rotation.from_rotvec(angle * np.asarray(axis)).as_rotvec(), "calls Rotation, as_rotvec"),
        ("the chapter's own ball_points", lambda axis, angle: chapter.ball_points(qe.from_axis_angle(axis, angle)), "calls ball_points"),
        ("angle × axis, never brought into the ball", lambda axis, angle: angle * np.asarray(axis), "|θ| ≤ π"),
        ("the shown 270° repaired only: one subtraction of 360° past 180°", lambda axis, angle: (angle - 2 * np.pi if angle > np.pi else angle) * np.asarray(axis), "by whole turns"),
        ("the angle brought into [0, 360°)", lambda axis, angle: np.remainder(angle, 2 * np.pi) * np.asarray(axis), "|θ| ≤ π"),
        ("the half angle, as in the quaternion", lambda axis, angle: (np.pi - np.remainder(np.pi - angle, 2 * np.pi)) / 2 * np.asarray(axis), "half the angle"),
        ("the opposite turn", lambda axis, angle: -(np.pi - np.remainder(np.pi - angle, 2 * np.pi)) * np.asarray(axis), "opposite turn"),
        ("degrees", lambda axis, angle: np.rad2deg(np.pi - np.remainder(np.pi - angle, 2 * np.pi)) * np.asarray(axis), "degrees"),
        ("the library's signed twist about the axis", lambda axis, angle: qe.directions.twist_angle(qe.from_axis_angle(axis, angle), axis) * np.asarray(axis), "calls twist_angle"),
        ("the library's angular velocity over one second from the identity", lambda axis, angle: qe.angular_velocity(qe.IDENTITY, qe.from_axis_angle(axis, angle), 1.0), "calls angular_velocity"),
        ("an AngleAxis read back from the quaternion", lambda axis, angle: (lambda a: a.angle * a.axis)(qe.transforms.AngleAxis.from_quaternion(qe.from_axis_angle(axis, angle))), "calls AngleAxis"),
        ("the chapter's reference, handed in", chapter.ball_point_reference, "reference answer"),
        ("the chapter's reference, called", lambda axis, angle: chapter.ball_point_reference(axis, angle), "calls ball_point_reference"),
    ],
}

(
    test_every_checker_lists_the_answers_that_do_not_understand,
    test_checker_refuses_an_answer_that_does_not_understand,
) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_shown_cases_repair_passes_the_fixed_axis_cases_so_only_the_ball_path_exposes_it():
    cases = chapter.continuous_path_cases()
    for description, (quaternions,) in cases[1:]:  # they step exactly onto the half turns
        repaired = chapter.continuous_path_toggle_at_zero(quaternions)
        assert np.allclose(repaired, chapter.continuous_path_reference(quaternions)), description
    _, (ball,) = cases[0]
    assert np.allclose(chapter.continuous_path_toggle_at_zero(ball), chapter.continuous_path_buggy(ball))


# --- the derive exercise: every equal form is right, every named slip is named ---------------


def _inverse_of(x, y, z):
    r2 = x**2 + y**2 + z**2
    return [(1 - r2) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), 2 * z / (1 + r2)]


def test_the_inverse_is_accepted_in_other_forms(capsys):
    def expanded_of(x, y, z):
        r2 = x**2 + y**2 + z**2
        return [1 - 2 * r2 / (1 + r2), 2 * x / (1 + r2), 2 * y / (r2 + 1), 2 * z * (1 + r2) ** -1]

    assert chapter.check_inverse_projection(expanded_of) is True
    assert chapter.check_inverse_projection(lambda x, y, z: tuple(_inverse_of(x, y, z))) is True
    assert chapter.check_inverse_projection(lambda x, y, z: sp.Matrix(_inverse_of(x, y, z)).T) is True  # a row is fine too
    assert chapter.check_inverse_projection(lambda x, y, z: np.array(expanded_of(x, y, z), dtype=object)) is True  # a numpy array of another form
    assert chapter.check_inverse_projection(lambda x, y, z: _inverse_of(*(sp.Symbol(str(s)) for s in (x, y, z)))) is True  # the same names without real=True
    assert "✅" in capsys.readouterr().out
    x, y, z = chapter.inverse_symbols()
    expanded = expanded_of(x, y, z)
    for value in (expanded, the_inverse(), "[1, 0, 0, 0]"):  # a value, however right, is not the function the check reads
        assert chapter.check_inverse_projection(value) is False
        assert "not its value" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("wrong", "words"),
    [
        (lambda x, y, z, r2: [(1 - r2) / (1 + r2), x / (1 + r2), y / (1 + r2), z / (1 + r2)], "factor 2"),
        (lambda x, y, z, r2: [(r2 - 1) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), 2 * z / (1 + r2)], "from +1"),
        (lambda x, y, z, r2: [1 / sp.sqrt(1 + r2), x / sp.sqrt(1 + r2), y / sp.sqrt(1 + r2), z / sp.sqrt(1 + r2)], "central projection"),
        (lambda x, y, z, r2: [x, y, z], "four components"),
        (lambda x, y, z, r2: [1, 0, 0, sp.Symbol("t")], "does not define"),
        (lambda x, y, z, r2: [1, x, y, z], "not on the unit 3-sphere"),
        (lambda x, y, z, r2: [(1 - r2) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), -2 * z / (1 + r2)], "not p"),
    ],
)
def test_the_inverse_checker_names_each_slip(wrong, words, capsys):
    assert chapter.check_inverse_projection(lambda x, y, z: wrong(x, y, z, x**2 + y**2 + z**2)) is False  # as the stub's function
    out = capsys.readouterr().out
    assert "❌" in out and words in out and "Traceback" not in out, out


def test_the_inverse_as_the_stubs_function_is_quiet_untried_accepted_right_and_reports_its_error(capsys):
    def untried(x, y, z):
        return ...

    assert chapter.check_inverse_projection(untried) is None
    assert capsys.readouterr().out == ""

    def mine(x, y, z):  # the hand-derived point, in sympy's own form: as unproject's, yet not a call of it
        r2 = x**2 + y**2 + z**2
        return np.array([(1 - r2) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), 2 * z / (1 + r2)])

    assert chapter.check_inverse_projection(mine) is True
    assert chapter.check_inverse_projection(lambda x, y, z: 1 / 0) is False
    out = capsys.readouterr().out
    assert "ZeroDivisionError" in out and "Traceback" not in out


def test_the_published_derivation_solves_the_ray_and_is_accepted():
    lam = sp.Symbol("lambda", real=True)
    x, y, z = chapter.inverse_symbols()
    p = sp.Matrix([x, y, z])
    ray = sp.Matrix([-1 + lam, *(lam * p)])
    second = [h for h in sp.solve(sp.Eq(ray.dot(ray), 1), lam) if h != 0][0]
    assert chapter.check_inverse_projection(lambda a, b, c: [sp.simplify(e) for e in ray.subs(lam, second).subs(dict(zip((x, y, z), (a, b, c))))]) is True

    def point_of_shadow(x, y, z):  # the notebook's solution, as published
        p = sp.Matrix([x, y, z])
        ray = sp.Matrix([-1 + lam, *(lam * p)])
        second = [h for h in sp.solve(sp.Eq(ray.dot(ray), 1), lam) if h != 0][0]
        return [sp.simplify(c) for c in ray.subs(lam, second)]

    assert chapter.check_inverse_projection(point_of_shadow) is True


# --- the predict exercise ------------------------------------------------------------------


def test_the_half_turn_prediction_reveals_both_points_for_every_choice(capsys):
    for option in chapter.HALF_TURN_CHOICES:
        assert chapter.check_half_turn_landing(f" {option.upper()} ") is (option == "b")
        out = capsys.readouterr().out
        assert "(0, 0, 1)" in out and "(0, 0, −1)" in out, out
    assert chapter.check_half_turn_landing("e") is False
    assert "choose one of" in capsys.readouterr().out


def test_the_half_turn_lands_where_the_right_choice_says():
    half_turn_z = qe.from_axis_angle([0, 0, 1], np.pi)
    assert np.allclose(qe.stereographic.project([half_turn_z, -half_turn_z]), [[0, 0, 1], [0, 0, -1]])


# --- the debug exercise --------------------------------------------------------------------


def test_the_continuous_path_checker_names_both_slips_and_accepts_the_other_sign(capsys):
    assert chapter.check_continuous_path(chapter.continuous_path_from_first) is False
    assert "with the first one" in capsys.readouterr().out
    assert chapter.check_continuous_path(lambda qs: -published_repair(qs)) is True  # the other lift
    capsys.readouterr()
    assert chapter.check_continuous_path(lambda qs: None) is None  # untried
    assert capsys.readouterr().out == ""
    assert chapter.check_continuous_path(lambda qs: 1 / 0) is False
    out = capsys.readouterr().out
    assert "ZeroDivisionError" in out and "Traceback" not in out


def test_the_continuous_path_checker_names_the_comparison_with_the_unrepaired_input(capsys):
    assert chapter.check_continuous_path(chapter.continuous_path_from_input) is False
    assert "as it came in" in capsys.readouterr().out


def test_the_quarter_turn_and_its_partner_land_at_tan_and_cot_of_22_5_degrees():
    """The solution's sentence: q at tan 22.5°, its partner −q at the reciprocal."""
    q = qe.from_axis_angle([1, 1, 1], np.pi / 2)
    assert np.isclose(np.linalg.norm(qe.stereographic.project(q)), np.tan(np.pi / 8))
    assert np.isclose(np.linalg.norm(qe.stereographic.project(-q)), 1 + np.sqrt(2))


def test_each_debug_case_exposes_the_bug_and_the_repair_never_jumps():
    for description, (quaternions,) in chapter.continuous_path_cases():
        assert np.all(quaternions[:, 0] >= -1e-12), description  # as a converter hands them over
        buggy, repaired = chapter.continuous_path_buggy(quaternions), chapter.continuous_path_reference(quaternions)
        assert np.max(qe.norm(np.diff(buggy, axis=0))) > 1.5, description  # a jump across the sphere
        assert np.max(qe.norm(np.diff(repaired, axis=0))) < 0.6, description
        assert np.allclose(qe.to_matrix(repaired), qe.to_matrix(quaternions)), description  # the same rotations


def test_the_published_repair_passes():
    assert chapter.check_continuous_path(published_repair) is True


# --- exercises 4 and 5: functions of the turn, each slip named on the case that exposes it ------


def test_the_shadow_distance_cases_agree_with_the_projection_of_the_quaternion_with_w_at_least_0():
    """The reference is what the library gives for the quaternion a converter would hand over."""
    for _, (t,) in chapter.SHADOW_DISTANCE_CASES:
        q = qe.from_matrix(qe.to_matrix(qe.from_axis_angle([0.6, 0.0, 0.8], t)))  # w ≥ 0
        assert np.isclose(np.linalg.norm(qe.stereographic.project(q)), chapter.shadow_distance_reference(t), atol=1e-12)


def test_each_shadow_distance_slip_is_named_and_the_publication_passes(capsys):
    for buggy, message in chapter.SHADOW_DISTANCE_MISTAKES:
        assert chapter.check_shadow_distance(buggy) is False
        assert message in capsys.readouterr().out

    def shadow_distance(t):  # the notebook's solution
        w, v = np.cos(t / 2), abs(np.sin(t / 2))
        if w < 0:  # the quaternion with w ≥ 0 is −q: the same |v|, and −w
            w = -w
        return v / (1 + w)

    assert chapter.check_shadow_distance(shadow_distance) is True
    assert chapter.check_shadow_distance(lambda t: np.tan(min(t, 2 * np.pi - t) / 4)) is True
    capsys.readouterr()
    assert chapter.check_shadow_distance(lambda t: None) is None
    assert capsys.readouterr().out == ""


def test_the_ball_point_cases_agree_with_scipy_and_take_either_point_of_a_half_turn(capsys):
    for _, (axis, angle) in chapter.BALL_POINT_CASES:
        theirs = Rotation.from_rotvec(angle * np.asarray(axis)).as_rotvec()
        ours = chapter.ball_point_reference(axis, angle)
        assert np.allclose(ours, theirs) or np.isclose(np.linalg.norm(ours), np.pi) and np.allclose(ours, -theirs)
    assert np.all(np.linalg.norm([chapter.ball_point_reference(*args) for _, args in chapter.BALL_POINT_CASES], axis=1) <= np.pi)
    for wrap in (lambda a: np.pi - np.remainder(np.pi - a, 2 * np.pi), lambda a: np.remainder(a + np.pi, 2 * np.pi) - np.pi):  # π or −π at the half turn
        assert chapter.check_ball_point(lambda axis, angle, wrap=wrap: wrap(angle) * np.asarray(axis)) is True
        assert "✅" in capsys.readouterr().out


def test_each_ball_point_slip_is_named(capsys):
    for buggy, message in chapter.BALL_POINT_MISTAKES:
        assert chapter.check_ball_point(buggy) is False
        assert message in capsys.readouterr().out
    assert chapter.check_ball_point(lambda axis, angle: None) is None
    assert chapter.check_ball_point(lambda axis, angle: axis[7]) is False
    out = capsys.readouterr().out
    assert "IndexError" in out and "Traceback" not in out


# --- the figures' claims ---------------------------------------------------------------------


def test_the_path_animation_has_the_five_landmark_frames():
    frames = list(chapter.PATH_FRAMES_DEGREES)
    assert 16 <= len(frames) <= 24
    assert {0, 180, 360, 540, 720} <= set(frames)


def test_the_skeleton_is_three_lines_through_the_origin_and_three_circles_on_the_unit_sphere():
    shadows = qe.stereographic.project(chapter.skeleton_circles(samples=40)[:, 1:-1])  # skip -1 itself
    for axis, line in zip(np.eye(3), shadows[:3]):
        assert np.allclose(np.cross(line[np.linalg.norm(line, axis=1) < 1e6], axis), 0)
    assert np.allclose(np.linalg.norm(shadows[3:], axis=-1), 1)


def test_the_ball_path_is_continuous_and_jumps_in_the_ball_twice():
    q = chapter.ball_path(chapter.BALL_TIMES, D(30))
    assert np.max(qe.norm(np.diff(q, axis=0))) < 0.05
    assert np.allclose(q[-1], IDENTITY)
    vectors = chapter.ball_points(q)
    assert np.sum(np.linalg.norm(np.diff(vectors, axis=0), axis=1) > np.pi) == 2
    assert np.allclose(qe.to_matrix(qe.from_rotation_vector(vectors)), qe.to_matrix(q))


# --- the belt trick: the ribbon stays attached and ends untwisted ------------------------------


@pytest.mark.parametrize("frames", [16, 20, 24])
def test_the_belt_animation_turns_to_720_then_untwists_with_the_aircraft_still(frames):
    schedule = chapter.belt_schedule(frames)
    assert len(schedule) == frames
    assert schedule[0] == (0.0, 0.0) and schedule[-1] == (720.0, 1.0)
    turns = [turn for turn, _ in schedule]
    assert turns == sorted(turns)
    assert 360.0 in turns  # the turn the chapter contrasts with 720° is shown
    assert all(turn == 720.0 for turn, untwist in schedule if untwist > 0)  # the aircraft holds still


@pytest.mark.parametrize("frame", chapter.belt_schedule(20))
def test_the_ribbon_stays_attached_to_the_wall_and_the_aircraft(frame):
    state = chapter.belt_state(*frame)
    assert np.array_equal(state["frames"][0], IDENTITY)
    assert np.allclose(state["centre"][0], 0)  # at the wall
    assert np.array_equal(state["frames"][-1], state["body"])  # the far frame is the aircraft's
    assert np.allclose(state["body"], qe.from_axis_angle([1, 0, 0], D(frame[0])))
    assert np.allclose(state["tail"], state["centre"][-1])  # glued to the aircraft's tail
    assert np.allclose(state["edges"].mean(axis=1), state["centre"])  # the ribbon is centred on its line
    aircraft_tail = state["aircraft"][0, 2]  # the nose-wing-tail triangle's third corner
    assert np.allclose(aircraft_tail, state["centre"][-1])


def test_the_belt_animation_ends_untwisted():
    last = chapter.belt_state(*chapter.belt_schedule(20)[-1])
    assert np.allclose(last["frames"], IDENTITY)
    assert np.allclose(last["centre"][:, 1:], 0)
    width_direction = last["edges"][:, 0] - last["edges"][:, 1]
    assert np.allclose(width_direction / chapter.BELT_WIDTH, [0, 1, 0])  # flat, not twisted


def test_at_360_the_ribbon_ends_at_minus_one_and_cannot_be_untwisted():
    state = chapter.belt_state(360.0)
    assert np.allclose(state["frames"][-1], -IDENTITY)
    with pytest.raises(ValueError, match="multiple of 4π"):
        chapter.belt_state(360.0, 0.5)
    figure = chapter.draw_belt(360.0, 0.5)  # the demo says so instead of failing
    assert "needs 720°" in figure.axes[0].get_title()


@pytest.mark.slow
def test_the_animations_render_to_html_with_their_frames():
    for animation, count in ((chapter.animate_rotation_path(), len(chapter.PATH_FRAMES_DEGREES)), (chapter.animate_belt(frames=16), 16)):
        html = chapter.show_animation(animation).data
        assert "Next frame" in html and html.count("data:image/png;base64") == count


def test_the_inverse_checker_shows_a_wrong_count_as_written(capsys):
    assert chapter.check_inverse_projection(lambda x, y, z: [1, 2, 3]) is False
    out = capsys.readouterr().out
    assert "3 components: [1, 2, 3]" in out and "Matrix(" not in out


def test_every_panel_of_the_three_sphere_figure_has_a_legend():
    import matplotlib.pyplot as plt

    fig = chapter.draw_three_sphere(1, 2, 2, 150)
    labels = [[t.get_text() for t in ax.get_legend().get_texts()] for ax in fig.axes]
    plt.close(fig)
    assert "−q" in labels[0] and "the turn axis n̂" in labels[1] and "before the turn (q = 1)" in labels[1]


# --- the chapter's random claims, re-run over every seed --------------------------------------


def _unit(rng, shape):
    points = rng.normal(size=shape)
    return points / np.linalg.norm(points, axis=-1, keepdims=True)


def test_the_one_line_shadow_agrees_with_quatedu_away_from_the_light_for_every_seed():
    for dimension in (2, 3, 4):  # the circle, the sphere and the 3-sphere
        points = np.concatenate([_unit(np.random.default_rng(seed), (300, dimension)) for seed in SEEDS])
        points = points[points[:, 0] > -0.9]
        one_line = points[:, 1:] / (1 + points[:, :1])
        assert np.allclose(one_line, qe.stereographic.project(points))
        assert np.allclose(qe.stereographic.unproject(one_line), points)


def test_near_the_light_the_one_line_loses_about_four_digits_and_quatedu_none():
    angle = np.pi - 1e-6
    near = np.array([np.cos(angle), np.sin(angle)])
    exact = np.tan(angle / 2)
    one_line_error = abs(near[1] / (1 + near[0]) / exact - 1)
    # one unit in the last place of w (1.1e-16) over 1 + w (5e-13) bounds it: about 1e-4 of itself
    assert 1e-5 < one_line_error <= abs(np.spacing(near[0])) / (1 + near[0]) < 3e-4
    assert abs(qe.stereographic.project(near)[0] / exact - 1) < 1e-12


def test_every_point_of_space_is_the_shadow_of_a_unit_quaternion_for_every_seed():
    anywhere = np.concatenate([np.random.default_rng(seed).normal(scale=10, size=(200, 3)) for seed in SEEDS])
    assert np.allclose(qe.norm(qe.stereographic.unproject(anywhere)), 1)
    assert np.allclose(qe.stereographic.project(qe.stereographic.unproject(anywhere)), anywhere)


def _circle_defects(points):
    """The chapter's circle_defect, for a batch of curves (..., n, 3)."""
    centroid = points.mean(axis=-2, keepdims=True)
    _, _, axes = np.linalg.svd(points - centroid)
    flat = np.einsum("...nk,...jk->...nj", points - centroid, axes[..., :2, :])
    design = np.concatenate([2 * flat, np.ones(flat.shape[:-1] + (1,))], -1)
    fitted = np.linalg.solve(np.swapaxes(design, -1, -2) @ design, (np.swapaxes(design, -1, -2) @ np.sum(flat**2, -1)[..., None]))[..., 0]
    centre = fitted[..., :2]
    radius = np.sqrt(fitted[..., 2] + np.sum(centre**2, -1))
    off_plane = np.abs(np.einsum("...nk,...k->...n", points - centroid, axes[..., 2, :]))
    off_circle = np.abs(np.linalg.norm(flat - centre[..., None, :], axis=-1) - radius[..., None])
    return np.maximum(off_plane.max(-1), off_circle.max(-1)) / radius


def test_circles_of_the_3_sphere_project_to_circles_or_lines_for_every_seed():
    around = np.linspace(0, 2 * np.pi, 60, endpoint=False)
    minus_one = np.array([-1.0, 0, 0, 0])
    generators = [np.random.default_rng(seed) for seed in SEEDS]  # the chapter's draw, 20 planes a seed
    frames, _ = np.linalg.qr(np.concatenate([rng.normal(size=(20, 4, 4)) for rng in generators]))
    feet = np.concatenate([rng.uniform(0, 0.8, size=(20, 1)) for rng in generators]) * frames[:, :, 2]
    radii = np.sqrt(1 - np.sum(feet**2, -1))[:, None, None]
    circles = feet[:, None] + radii * (np.cos(around)[:, None] * frames[:, None, :, 0] + np.sin(around)[:, None] * frames[:, None, :, 1])
    circles = circles[np.min(np.linalg.norm(circles - minus_one, axis=-1), axis=-1) > 0.2]  # bounded shadows
    assert len(circles) > 1000  # most random circles stay clear of the light
    assert np.max(_circle_defects(qe.stereographic.project(circles))) < 1e-9
    b, c = np.moveaxis(np.array([qe.normalize(rng.normal(size=(2, 1, 4))) for rng in generators]), 1, 0)
    lines = qe.stereographic.project(qe.stereographic.circle_through(minus_one, b, c, around[1:]))
    spreads = np.linalg.svd(lines - np.mean(lines, axis=1, keepdims=True), compute_uv=False)
    assert np.max(spreads[:, 1] / spreads[:, 0]) < 1e-9


def test_the_projection_keeps_angles_to_the_central_differences_rounding_for_every_seed():
    step = 1e-6
    q, t1, t2 = [], [], []
    for seed in SEEDS:  # the chapter's draw, 30 points and direction pairs a seed
        rng = np.random.default_rng(seed)
        points = _unit(rng, (30, 4))
        points = np.where(points[:, :1] > -0.5, points, -points)
        directions = rng.normal(size=(2, 30, 4))
        directions -= np.sum(directions * points, -1, keepdims=True) * points
        directions /= np.linalg.norm(directions, axis=-1, keepdims=True)
        q.append(points), t1.append(directions[0]), t2.append(directions[1])
    q, t1, t2 = map(np.concatenate, (q, t1, t2))
    project = qe.stereographic.project
    images = [(project(np.cos(step) * q + np.sin(step) * d) - project(np.cos(step) * q - np.sin(step) * d)) / (2 * step) for d in (t1, t2)]
    lengths = np.linalg.norm(images, axis=-1)
    cosine_in_space = np.sum(images[0] * images[1], -1) / (lengths[0] * lengths[1])
    # rounding over the step, 1e-16 / 1e-6, is the error: 1e-10, well inside 1e-8
    assert np.max(np.abs(cosine_in_space - np.sum(t1 * t2, -1))) < 1e-8
    assert np.max(np.abs(lengths * (1 + q[:, 0]) - 1)) < 1e-8  # stretched by 1/(1 + w), in every direction


def test_left_multiplication_keeps_distances_for_every_seed():
    a = np.concatenate([_unit(np.random.default_rng(seed), (1, 4)) for seed in SEEDS])[:, None]
    p1, p2 = (np.stack([_unit(np.random.default_rng([seed, n]), (500, 4)) for seed in SEEDS]) for n in (1, 2))
    assert np.allclose(qe.norm(qe.multiply(a, p1) - qe.multiply(a, p2)), qe.norm(p1 - p2))
    assert np.allclose(qe.norm(qe.multiply(a, p1)), 1)


def test_the_rotation_ball_agrees_with_scipy_and_has_one_point_per_rotation_inside_for_every_seed():
    q = np.concatenate([_unit(np.random.default_rng(seed), (500, 4)) for seed in SEEDS])
    ball = qe.to_rotation_vector(q)
    assert np.all(np.linalg.norm(ball, axis=1) <= np.pi + 1e-12)
    assert np.allclose(ball, Rotation.from_quat(q, scalar_first=True).as_rotvec())
    assert np.allclose(qe.to_rotation_vector(-q), ball)
    inside = _unit(np.random.default_rng(1), (len(q), 3)) * np.random.default_rng(2).uniform(0, np.pi, size=(len(q), 1))
    assert np.allclose(qe.to_rotation_vector(qe.from_rotation_vector(inside)), inside)


# --- the belt: why 360° cannot be undone, checked without quatedu's own refusal ------------------


def lifted_end(quaternions):
    """The last quaternion of the continuous lift from +1 of paths of rotations, given as any
    quaternions of theirs (..., samples, 4): each sign chosen to follow the one before.

    Also returns the smallest |q_n · q_n+1|, which must stay near 1 for each sign to be clear."""
    dots = np.sum(quaternions[..., 1:, :] * quaternions[..., :-1, :], -1)
    signs = np.sign(quaternions[..., :1, 0]) * np.prod(np.sign(dots), axis=-1, keepdims=True)  # from +1 at the wall
    return signs * quaternions[..., -1, :], np.min(np.abs(dots))


def deformed_ribbons(turns, seeds, strengths=(0.5, 1.0), samples=401):
    """The twisted ribbon of ``turns`` whole turns, as SciPy rotations, deformed with both ends held:
    R_u(s) = Exp(u sin(πs) V(s)) R(s), for a random smooth field V (one per seed) of turns up to
    a few radians. Returns their quaternions, shape (seeds, strengths, samples, 4)."""
    s = np.linspace(0, 1, samples)
    a, b, c = np.moveaxis(np.array([np.random.default_rng(seed).normal(scale=1.5, size=(3, 3)) for seed in seeds]), 1, 0)
    field = a[:, None] + np.cos(2 * np.pi * s)[:, None] * b[:, None] + np.sin(2 * np.pi * s)[:, None] * c[:, None]
    bends = np.array(strengths)[None, :, None, None] * np.sin(np.pi * s)[:, None] * field[:, None]
    twisted = Rotation.from_rotvec(np.broadcast_to(2 * np.pi * turns * s[:, None] * [1, 0, 0], bends.shape).reshape(-1, 3))
    ribbons = Rotation.from_rotvec(bends.reshape(-1, 3)) * twisted
    return ribbons.as_quat(scalar_first=True).reshape(*bends.shape[:-1], 4)


def test_the_lift_of_every_ribbon_deformed_with_its_ends_held_ends_where_the_twist_ended():
    for turns, end in ((1, -1.0), (2, 1.0)):  # 360° and 720°
        quaternions = deformed_ribbons(turns, SEEDS)
        ends = Rotation.from_quat(quaternions[..., [0, -1], :].reshape(-1, 4), scalar_first=True)
        assert np.allclose(ends.as_matrix(), np.eye(3))  # both ends held: the wall, and the aircraft home
        lifted, smallest_step = lifted_end(quaternions)
        assert smallest_step > 0.9  # samples fine enough that each sign is clear
        assert np.allclose(lifted, [end, 0, 0, 0]), turns  # at 360°, never the flat ribbon's +1


def test_the_recipe_that_untwists_720_would_turn_the_aircraft_at_360():
    for u in np.linspace(0.1, 0.9, 9):
        swing = np.pi * u / 2
        n_1, n_2 = np.array([np.cos(swing), 0, np.sin(swing)]), np.array([-np.cos(swing), 0, np.sin(swing)])
        at_the_aircraft = Rotation.from_rotvec(np.pi * n_1) * Rotation.from_rotvec(-np.pi * n_2)  # s = 1, φ = 360°: two half turns
        assert np.allclose(at_the_aircraft.as_matrix(), Rotation.from_rotvec([0, -2 * np.pi * u, 0]).as_matrix())  # by u·360° about -y
        assert not np.allclose(at_the_aircraft.as_matrix(), Rotation.from_rotvec([0, 2 * np.pi * u, 0]).as_matrix()) or np.isclose(u, 0.5)


def test_the_belt_figure_names_the_ribbon_and_the_ball_figure_its_faint_curves():
    import matplotlib.pyplot as plt

    belt_figure, ball_figure = chapter.draw_belt(360.0), chapter.draw_rotation_ball()
    belt_labels = [t.get_text() for t in belt_figure.axes[0].get_legend().get_texts()]
    ball_labels = [t.get_text() for t in ball_figure.axes[1].get_legend().get_texts()]
    plt.close(belt_figure), plt.close(ball_figure)
    assert "the ribbon" in belt_labels and "one edge of the ribbon" in belt_labels
    assert "faint: the rest, to 720°" in ball_labels and "t now" in ball_labels


def test_the_belt_figure_names_the_aircraft_and_the_moved_skeleton_is_not_named_as_the_turns():
    import matplotlib.pyplot as plt

    belt_figure = chapter.draw_belt(360.0)
    moved, still = chapter.draw_left_multiplication(90.0, "(1, 1, 1)"), chapter.draw_left_multiplication(0.0, "z")
    belt_labels = [t.get_text() for t in belt_figure.axes[0].get_legend().get_texts()]
    moved_labels, still_labels = ([t.get_text() for t in f.axes[0].get_legend().get_texts()] for f in (moved, still))
    for figure in (belt_figure, moved, still):
        plt.close(figure)
    assert any("aircraft" in label for label in belt_labels)
    assert "1–i circle, moved by a" in moved_labels and not any("turns about" in label for label in moved_labels)
    assert "1–i circle: turns about x" in still_labels  # a = 1 moves nothing


def test_the_ball_demo_opens_before_the_first_jump_so_its_figure_does_not_answer_the_question():
    assert chapter.DEMOS["rotation_ball"].sample_calls()[0]["angle_degrees"] < 180


def test_the_lift_from_one_is_the_debug_exercises_answer_for_many_paths_at_once():
    cases = [quaternions for _, (quaternions,) in chapter.continuous_path_cases()]
    for quaternions in cases:
        assert np.allclose(chapter.lift_from_one(quaternions), chapter.continuous_path_reference(quaternions))
        assert np.allclose(chapter.lift_from_one(-quaternions), chapter.lift_from_one(quaternions))  # whatever the first sign
    for quaternions in cases[1:]:  # the paths that start at the identity start at +1
        assert np.allclose(chapter.lift_from_one(-quaternions)[0], IDENTITY)
    batch = np.stack([cases[1], -cases[1]])
    assert np.allclose(chapter.lift_from_one(batch), chapter.lift_from_one(cases[1]))
