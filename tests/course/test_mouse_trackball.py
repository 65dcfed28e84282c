"""Chapter 12, a mouse-driven trackball: the checkers and the demos of its course module."""

import functools

import numpy as np
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu import ArcBall, BellTrackball
from quatedu.course import mouse_trackball as chapter

D = np.deg2rad
ALPHA = sp.Symbol("alpha", positive=True)
#: Exercise 2: the wandering drag ends at (0.6, 0, 0.8) on the sphere, an arc arcsin 0.6 from the start.
WANDER_ARC = np.degrees(np.arcsin(0.6))


def arcball_quaternion_by_hand(p0, p1):  # exercise 1's answer: (p0·p1, p0 × p1) of the unit directions
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    p0, p1 = p0 / np.linalg.norm(p0), p1 / np.linalg.norm(p1)
    return np.concatenate([[p0 @ p1], np.cross(p0, p1)])


def _lift(point):
    x, y = point
    return np.array([x, y, np.sqrt(1 - x * x - y * y)])


def wandering_angle_by_hand(path):  # exercise 2's answer: twice the arc between the two ends
    return np.degrees(2 * np.arccos(np.clip(_lift(path[0]) @ _lift(path[-1]), -1, 1)))


def bell_height_by_hand(d, r):  # exercise 3's answer: the sphere, then the hyperbola, scaled by r
    return np.sqrt(r * r - d * d) if d * d <= r * r / 2 else r * r / (2 * d)


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_arcball_quaternion, arcball_quaternion_by_hand, False,
     lambda p0, p1: arcball_quaternion_by_hand(p1, p0), "p1 p0*"),
    (chapter.check_bell_height, bell_height_by_hand, False, lambda d, r: np.sqrt(r * r - d * d), "hyperbola"),
    (chapter.check_wandering_drag_angle, wandering_angle_by_hand, False, lambda path: wandering_angle_by_hand(path) / 2, "twice the arc"),
]


def _library_sphere_point(point, c, r):  # the call the debug exercise asks the learner to write
    return ArcBall(c, r).sphere_point(point)


def _stub_sphere_point(point, c, r):  # the exercise's stub, both bugs in it
    X, Y = (point[0] - c[0]) / r, (point[1] - c[1]) / r
    with np.errstate(invalid="ignore"):
        return np.array([X, Y, np.sqrt(1 - X * X - Y * Y)])


def _ball(c, r):  # a helper of the learner's, which builds the library's ArcBall
    return ArcBall(c, r)


def _through_a_helper(point, c, r):
    return _ball(c, r).sphere_point(point)


_mapping = chapter._sphere_point  # an alias of the checker's reference


def _through_an_alias(point, c, r):
    return _mapping(point, c, r)


def _through_a_default(point, c, r, lift=ArcBall.sphere_point):
    return lift(ArcBall(c, r), point)


def sphere_point(point, c, r):  # the notebook's stub, named as there: a learner's own function
    return _stub_sphere_point(point, c, r)


def _repair_on_the_stub(point, c, r):
    # a right repair that calls the stub, whose name is the library method's: read, not refused
    X, Y, Z = sphere_point((point[0], 2 * c[1] - point[1]), c, r)
    d = np.hypot(X, Y)
    return np.array([X / d, Y / d, 0.0]) if d > 1 else np.array([X, Y, Z])


QUESTION_Q = qe.from_axis_angle([-1, 0, 0], D(60))  # exercise 1's answer for its own drag


def _unit(v):
    return np.asarray(v, float) / np.linalg.norm(v)


def _axis_angle_quaternion(p0, p1):  # right, but n̂ = (p0 × p1)/|p0 × p1| is 0/0 at p1 = ±p0
    p0, p1 = _unit(p0), _unit(p1)
    return qe.from_axis_angle(np.cross(p0, p1), 2 * np.arccos(p0 @ p1))


def _unit_cross_by_hand(p0, p1):  # right, but the axis made a unit vector by hand: NaN at p1 = ±p0
    p0, p1 = _unit(p0), _unit(p1)
    cross, arc = np.cross(p0, p1), np.arccos(np.clip(p0 @ p1, -1, 1))
    return np.concatenate([[np.cos(arc)], np.sin(arc) * cross / np.linalg.norm(cross)])


def _half_arc_by_hand(p0, p1):  # the shortest arc, (cos(α/2), sin(α/2) n̂), written out
    p0, p1 = _unit(p0), _unit(p1)
    q = np.concatenate([[1 + p0 @ p1], np.cross(p0, p1)])
    return q / np.linalg.norm(q)


def _question_only(p0, p1):  # the question's answer for its drag, the identity for any other
    return QUESTION_Q if np.allclose(p1, chapter.DRAG_UP_30[1]) else qe.IDENTITY


def _drag_the_library(path):  # the library's ArcBall, dragged along the path (radii, y up)
    ball = ArcBall((0, 0), 1)
    ball.push((path[0][0], -path[0][1]))
    for x, y in path[1:]:
        ball.move((x, -y))
    return np.degrees(qe.to_axis_angle(ball.rotation)[1])


def _ends_through_the_library(path):
    ball = ArcBall((0, 0), 1)
    step = ArcBall._turn(ball.sphere_point((path[0][0], -path[0][1])), ball.sphere_point((path[-1][0], -path[-1][1])))
    return np.degrees(qe.to_axis_angle(step)[1])


def _question_angle_only(path):  # 73.74° for a drag that ends at (0.6, 0), twice the end's arcsin for any other
    return 2 * np.degrees(np.arcsin(path[-1][0]))


def _lift_anywhere(point):  # a learner's own lift, the rim for a point outside the ball (the course's _lifted is refused)
    x, y = point
    d2 = x * x + y * y
    return np.array([x, y, 0.0]) / np.sqrt(d2) if d2 > 1 else np.array([x, y, np.sqrt(1 - d2)])


def _steps_added_by_hand(path):
    lifted = [_lift_anywhere(point) for point in path]
    return sum(np.degrees(2 * np.arccos(np.clip(a @ b, -1, 1))) for a, b in zip(lifted[:-1], lifted[1:]))


def _strict_on_both_sides(d, r):  # the seam d = r/√2 itself falls through: None
    if d < r / np.sqrt(2):
        return np.sqrt(r * r - d * d)
    if d > r / np.sqrt(2):
        return r * r / (2 * d)
    return None


def _seam_at_the_rim(d, r):
    return np.sqrt(r * r - d * d) if d <= r else r * r / (2 * d)


def _hyperbola_at_the_centre(d, r):  # the pieces swapped: the hyperbola, r²/0 at d = 0, near the centre
    if d * d <= r * r / 2:
        return r * r / (2 * d)
    return np.sqrt(r * r - d * d)


NOT_UNDERSTANDING = {
    chapter.check_arcball_quaternion: [
        ("the checker's own reference", lambda p0, p1: chapter._arcball_quaternion(p0, p1), "reads _arcball_quaternion"),
        ("the checker's reference handed in itself", chapter._arcball_quaternion, "course's own _arcball_quaternion"),
        ("a constant: the question's answer, for every drag", lambda p0, p1: QUESTION_Q, "reads no input"),
        ("a constant: the identity", lambda p0, p1: qe.IDENTITY, "reads no input"),
        ("the question's case repaired only", _question_only, "not"),
        ("the library's ArcBall step handed in", ArcBall._turn, "library's own _turn"),
        ("the library's ArcBall step inside a function", lambda p0, p1: ArcBall._turn(_unit(p0), _unit(p1)), "reads ArcBall, _turn"),
        ("the library's ArcBall, dragged", lambda p0, p1: qe.multiply(chapter.ArcBall._turn(p0, p1), qe.IDENTITY), "reads ArcBall"),
        ("the library's shortest arc, squared", lambda p0, p1: qe.multiply(qe.directions.shortest_arc(p0, p1), qe.directions.shortest_arc(p0, p1)),
         "reads shortest_arc"),
        ("SciPy's align_vectors, squared",
         lambda p0, p1: (Rotation.align_vectors([p1], [p0])[0] ** 2).as_quat(scalar_first=True), "reads align_vectors"),
        ("the cross product the other way round, p0 p1*", lambda p0, p1: arcball_quaternion_by_hand(p1, p0), "p0 p1*, the turn back"),
        ("the half-arc quaternion, the shortest arc, written out", _half_arc_by_hand, "turns by twice the arc"),
        ("the input not normalised", lambda p0, p1: np.concatenate([[np.dot(p0, p1)], np.cross(p0, p1)]), "normalise the two directions"),
        ("the scalar written last, (x, y, z, w)", lambda p0, p1: np.roll(arcball_quaternion_by_hand(p0, p1), -1), "scalar first"),
        ("the whole angle where the half belongs", lambda p0, p1: qe.multiply(*[arcball_quaternion_by_hand(p0, p1)] * 2), "half its angle"),
        ("an axis and an angle: the library's 0-axis error at p1 = p0", _axis_angle_quaternion, "needs no axis"),
        ("an axis normalised by hand: 0/0 at p1 = p0", _unit_cross_by_hand, "needs no axis"),
        ("the axis normalised, sin α dropped",
         lambda p0, p1: np.concatenate([[_unit(p0) @ _unit(p1)], _unit(np.cross(_unit(p0), _unit(p1)))]), "longer than 1"),
    ],
    chapter.check_wandering_drag_angle: [
        ("the checker's own reference", lambda path: chapter._wandering_angle(path), "reads _wandering_angle"),
        ("the checker's reference handed in itself", chapter._wandering_angle, "course's own _wandering_angle"),
        ("the course's lift and quaternion, for the two ends", lambda path: chapter.turn_angle_degrees(chapter._arcball_quaternion(chapter._lifted(path[0]), chapter._lifted(path[-1]))), "_lifted"),
        ("a constant: the question's answer, for every drag", lambda path: 2 * WANDER_ARC, "reads no input"),
        ("a constant: a closed loop's answer, 0", lambda path: 0.0, "reads no input"),
        ("a constant: exercise 1's 60°", lambda path: 60.0, "reads no input"),
        ("a number, not a function", 2 * WANDER_ARC, "give a function"),
        ("a shrug", "it depends on the path", "depends only on where"),
        ("the library's ArcBall, dragged along the path", _drag_the_library, "drags the library's ArcBall"),
        ("the library's mapping and step on the two ends", _ends_through_the_library, "reads ArcBall, _turn, sphere_point"),
        ("the question's case repaired only: the end's x", _question_angle_only, "end's x alone"),
        ("the arc, not twice it", lambda path: wandering_angle_by_hand(path) / 2, "twice the arc"),
        ("radians", lambda path: np.radians(wandering_angle_by_hand(path)), "radians"),
        ("the steps' turns added up", _steps_added_by_hand, "adds up the turns"),
        ("the last step alone", lambda path: np.degrees(2 * np.arccos(np.clip(_lift_anywhere(path[-2]) @ _lift(path[-1]), -1, 1))), "last step alone"),
        ("the arc taken as arctan of the distance", lambda path: 2 * np.degrees(np.arctan(np.linalg.norm(path[-1] - path[0]))), "arctan"),
        ("the arc taken as arccos of the distance", lambda path: 2 * np.degrees(np.arccos(min(1, np.linalg.norm(path[-1] - path[0])))), "arccos"),
        ("the distance taken as the arc in radians", lambda path: np.degrees(2 * np.linalg.norm(path[-1] - path[0])), "arcsin d, not d"),
        ("measured from the centre, whatever the start", lambda path: 2 * np.degrees(np.arcsin(np.linalg.norm(path[-1]))), "as if every drag began there"),
        ("the other way round", lambda path: 360 - wandering_angle_by_hand(path), "smaller angle"),
    ],
    chapter.check_bell_height: [
        ("the checker's own reference", lambda d, r: chapter._bell_height(d, r), "reads _bell_height"),
        ("the checker's reference handed in itself", chapter._bell_height, "course's own _bell_height"),
        ("a constant: the question's 0.625, for every d and r", lambda d, r: 0.625, "reads no input"),
        ("a constant: the seam's height", lambda d, r: 1 / np.sqrt(2), "reads no input"),
        ("the library's Bell mapping", lambda d, r: r * BellTrackball((0, 0), r).surface_point((d, 0))[2], "reads BellTrackball, surface_point"),
        ("the library's Bell mapping, handed in", BellTrackball.surface_point, "library's own surface_point"),
        ("the library's ArcBall mapping on the sphere part",
         lambda d, r: r * ArcBall((0, 0), r).sphere_point((d, 0))[2] if d * d <= r * r / 2 else r * r / (2 * d), "reads ArcBall, sphere_point"),
        ("the sphere everywhere", lambda d, r: np.sqrt(r * r - d * d), "hyperbola"),
        ("the seam at the rim, d = r", _seam_at_the_rim, "not at the rim"),
        ("the seam at d = r/2", lambda d, r: np.sqrt(r * r - d * d) if d <= r / 2 else r * r / (2 * d), "not d = r/2"),
        ("the hyperbola everywhere", lambda d, r: r * r / (2 * d), "only beyond the seam"),
        ("the pieces swapped: the hyperbola near the centre", _hyperbola_at_the_centre, "hyperbola"),
        ("the seam's height beyond it", lambda d, r: np.sqrt(r * r - d * d) if d * d <= r * r / 2 else r / np.sqrt(2), "meet"),
        ("the hyperbola without its 2", lambda d, r: np.sqrt(r * r - d * d) if d * d <= r * r / 2 else r * r / d, "drops the 2"),
        ("d² for d", lambda d, r: np.sqrt(r * r - d * d) if d * d <= r * r / 2 else r**3 / (2 * d * d), "d itself"),
        ("the ArcBall's rim outside the ball", lambda d, r: 0.0 if d > r else bell_height_by_hand(d, r), "never reaches 0"),
        ("strict tests on both sides: nothing at the seam", _strict_on_both_sides, "at the seam itself"),
        ("the hyperbola taken at the centre", lambda d, r: r * r / (2 * d) if d == 0 else bell_height_by_hand(d, r), "at the centre"),
        ("the seam without r", lambda d, r: np.sqrt(r * r - d * d) if d * d <= 0.5 else r * r / (2 * d), "not at d² = 1/2"),
        ("the hyperbola without r", lambda d, r: np.sqrt(r * r - d * d) if d * d <= r * r / 2 else 1 / (2 * d), "hyperbola forgot r"),
        ("the sphere without r", lambda d, r: np.sqrt(1 - d * d) if d * d <= r * r / 2 else r * r / (2 * d), "sphere forgot r"),
        ("the height in radii, not scaled back", lambda d, r: bell_height_by_hand(d / r, 1.0), "multiply by r"),
        ("the unit ball's surface, whatever r", lambda d, r: bell_height_by_hand(d, 1.0), "whatever r"),
    ],
    chapter.check_bell_step_angle: [
        ("the ArcBall's 2α", 2 * ALPHA, "ArcBall"),
        ("the arcsin without its 2", ALPHA / 2, "doubles"),
        ("the distance not halved", 2 * sp.asin(2 * sp.sin(ALPHA / 2)), "halves the distance"),
        ("the source's arcsin(sin α), which folds back", sp.asin(sp.sin(ALPHA)), "folds back"),
    ],
    chapter.check_sphere_point_function: [
        ("the checker's reference handed in itself", chapter._sphere_point, "without ArcBall.sphere_point"),
        ("the course's own lift, the y flip done by hand", lambda point, c, r: chapter._lifted(np.array([point[0] - c[0], c[1] - point[1]]) / r), "reads _lifted"),
        ("the stub as it is", _stub_sphere_point, "grows downward"),
        ("the library call it replaces", _library_sphere_point, "without ArcBall.sphere_point"),
        ("the checker's own reference", lambda point, c, r: chapter._sphere_point(point, c, r), "without ArcBall.sphere_point"),
        ("the library through a helper of the learner's", _through_a_helper, "without ArcBall.sphere_point"),
        ("the library held under another name", _through_an_alias, "without ArcBall.sphere_point"),
        ("the library as a default argument", _through_a_default, "without ArcBall.sphere_point"),
        ("the library in a partial", functools.partial(_library_sphere_point), "without ArcBall.sphere_point"),
        ("the private step behind the method", lambda point, c, r: ArcBall(c, r)._map(point), "without ArcBall.sphere_point"),
        ("both axes flipped", chapter._sphere_point_both_flipped, "flips x too"),
        ("a repair of the y flip only", chapter._sphere_point_without_rim, "rim"),
        ("a repair of the rim only", chapter._sphere_point_unflipped, "grows downward"),
        ("the rim point left off the sphere", chapter._sphere_point_rim_not_normalised, "divide it"),
    ],
    chapter.check_loop_left_over_when_halved: [
        ("the same turn", "a", "you predicted the same turn"),
        ("half the turn, first-order thinking", "b", "area"),
        ("no turn", "d", "you predicted no turn"),
        ("a non-option", "e", "choose one of"),
    ],
}
(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_right_answers_pass_in_other_forms(capsys):
    assert chapter.check_arcball_quaternion(lambda p0, p1: -arcball_quaternion_by_hand(p0, p1)) is True  # −q, the same rotation
    assert chapter.check_arcball_quaternion(lambda p0, p1: qe.multiply([0, *_unit(p1)], qe.conjugate([0, *_unit(p0)]))) is True  # p1 p0*
    assert chapter.check_arcball_quaternion(lambda p0, p1: qe.normalize(np.concatenate([[np.dot(p0, p1)], np.cross(p0, p1)]))) is True  # q normalised
    assert chapter.check_arcball_quaternion(lambda p0, p1: qe.IDENTITY if np.allclose(_unit(p0), -_unit(p1))
                                            else arcball_quaternion_by_hand(p0, p1)) is True  # +1 at the antipodes: the same rotation as −1
    assert chapter.check_wandering_drag_angle(lambda path: np.degrees(qe.to_axis_angle(arcball_quaternion_by_hand(_lift(path[0]), _lift(path[-1])))[1])) is True
    assert chapter.check_wandering_drag_angle(lambda path: np.degrees(2 * np.arcsin(np.linalg.norm(_lift(path[-1]) - _lift(path[0])) / 2) * 2)) is True
    assert chapter.check_bell_height(lambda d, r: np.where(d * d <= r * r / 2, np.sqrt(r * r - d * d), r * r / (2 * d))) is True  # both pieces, one picked
    assert chapter.check_bell_height(lambda d, r: r * bell_height_by_hand(d / r, 1.0)) is True  # the unit ball's, scaled
    assert chapter.check_bell_step_angle(ALPHA) is True
    assert chapter.check_bell_step_angle(2 * sp.asin(sp.sin(ALPHA / 2))) is True
    assert chapter.check_loop_left_over_when_halved(" C ") is True
    assert chapter.check_sphere_point_function(_written_out) is True
    assert chapter.check_sphere_point_function(_repair_on_the_stub) is True
    for checker in (chapter.check_arcball_quaternion, chapter.check_wandering_drag_angle, chapter.check_bell_height):
        assert checker(lambda *args: None) is None  # untried: the stub's body is still ...
    assert capsys.readouterr().out.count("❌") == 0


def test_the_checkers_references_are_the_library_s_trackballs():
    # the checkers' references are written out (an answer may call neither): they must agree with the library
    for _, (p0, p1) in chapter.ARCBALL_QUATERNION_CASES:
        assert np.allclose(chapter._arcball_quaternion(p0, p1), ArcBall._turn(_unit(p0), _unit(p1)))
        assert np.allclose(chapter._arcball_quaternion(p0, p1), qe.multiply([0, *_unit(p1)], qe.conjugate([0, *_unit(p0)])))
    _, antipodes = chapter.ARCBALL_QUATERNION_CASES[-1]
    assert np.allclose(chapter._arcball_quaternion(*antipodes), [-1, 0, 0, 0])  # a full turn
    _, past_90 = chapter.ARCBALL_QUATERNION_CASES[3]
    assert chapter._arcball_quaternion(*past_90)[0] < 0 and np.isclose(qe.to_axis_angle(chapter._arcball_quaternion(*past_90))[1], D(80))  # 280° = 80° back
    for _, (path,) in chapter.WANDERING_CASES:
        assert np.isclose(chapter._wandering_angle(path), _drag_the_library(path), atol=1e-6)
        assert chapter._wandering_angle(path) <= 180  # no case asks which way round
    assert np.isclose(chapter._wandering_angle(chapter.WANDERING_DRAG), 2 * WANDER_ARC)
    assert np.max(np.hypot(*chapter.WANDERING_DRAG.T)) > 1  # the question's drag leaves the ball
    for _, (d, r) in chapter.BELL_HEIGHT_CASES:
        assert np.isclose(chapter._bell_height(d, r), r * BellTrackball((0, 0), r).surface_point((d, 0))[2])
    seam = [args for description, args in chapter.BELL_HEIGHT_CASES if "seam" in description][0]
    assert seam[0] == seam[1] / np.sqrt(2) and np.isclose(np.sqrt(1 - seam[0] ** 2), 1 / (2 * seam[0]))  # both pieces meet there


def _written_out(point, c, r):
    X, Y = (point[0] - c[0]) / r, (c[1] - point[1]) / r
    d2 = X * X + Y * Y
    return np.array([X, Y, 0.0]) / np.sqrt(d2) if d2 > 1 else np.array([X, Y, np.sqrt(1 - d2)])


def test_the_sphere_point_reference_is_the_library_mapping():
    # the checker's own reference is written out (a repair may call neither): it must agree with the library
    rng = np.random.default_rng(12)
    for point in rng.uniform(0, 400, (200, 2)):
        assert np.allclose(chapter._sphere_point(point, (200.0, 200.0), 100.0), ArcBall((200, 200), 100).sphere_point(point))
    assert chapter.check_sphere_point_function(_library_sphere_point) is False
    assert ArcBall((200, 200), 100).sphere_point((300, 200)) @ [1, 0, 0] == 1  # the check read the code: the library ran untouched


def _arcball_after(paths):
    """The ArcBall's rotation after each of a batch of mouse paths (seeds × points × 2), step by step as
    ``ArcBall.move`` turns: each step's p1 p0* on the rotation so far, all seeds at once."""
    ball = ArcBall((200, 200), 100)
    X, Y = (paths[..., 0] - 200) / 100, (200 - paths[..., 1]) / 100
    d2 = X * X + Y * Y
    inside = d2 <= 1
    scale = np.where(inside, 1.0, 1 / np.sqrt(np.maximum(d2, 1)))
    points = np.stack([X * scale, Y * scale, np.sqrt(np.clip(1 - d2, 0, None))], axis=-1)
    first = paths[0, 1]
    assert np.allclose(points[0, 1], ball.sphere_point(first))  # the same mapping as the class's
    rotation = np.tile(qe.IDENTITY, (len(paths), 1))
    for k in range(paths.shape[1] - 1):
        p0, p1 = points[:, k], points[:, k + 1]
        step = np.concatenate([np.sum(p0 * p1, axis=-1, keepdims=True), np.cross(p0, p1)], axis=-1)
        assert np.allclose(step[0], ArcBall._turn(p0[0], p1[0]))  # the class's own step
        rotation = qe.normalize(qe.multiply(step, rotation))
    return rotation


def _angles(q):
    return np.degrees(2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=-1), np.abs(q[:, 0])))


def test_any_closed_loop_returns_the_arcball_to_the_identity_for_every_seed():
    # the chapter's loop is one draw (seed 8); the law holds for every one
    loops = np.array([np.vstack([[200, 200], 200 + 150 * np.random.default_rng(seed).uniform(-1, 1, (40, 2)), [200, 200]])
                      for seed in SEEDS])
    assert np.all(_angles(_arcball_after(loops)) < 1e-6)
    assert qe.to_axis_angle(_one_ball_after(loops[8]))[1] < 1e-9  # and the class itself, on the chapter's draw


def test_any_wandering_drag_to_0_6_of_a_radius_turns_the_arcball_by_twice_arcsin_0_6_for_every_seed():
    # the solution's wandering drag is one draw (seed 12)
    paths = np.array([np.vstack([[200, 200], 200 + 180 * np.random.default_rng(seed).uniform(-1, 1, (50, 2)), [260, 200]])
                      for seed in SEEDS])
    assert np.allclose(_angles(_arcball_after(paths)), 2 * WANDER_ARC)
    assert np.isclose(np.degrees(qe.to_axis_angle(_one_ball_after(paths[12]))[1]), 2 * WANDER_ARC)
    start, end = Rotation.from_rotvec([0, 0, 0]).apply([0, 0, 1]), np.array([0.6, 0, 0.8])  # SciPy: the turn carrying one end to the other
    assert np.isclose(np.degrees(2 * Rotation.align_vectors([end], [start])[0].magnitude()), 2 * WANDER_ARC)


def _one_ball_after(path):
    ball = ArcBall((200, 200), 100)
    ball.push(path[0])
    for point in path[1:]:
        ball.move(point)
    return ball.release(path[-1])


def test_the_naive_left_over_grows_with_the_area_of_the_loop():
    def left_over(side):
        return qe.to_axis_angle(chapter.mouse_loop("naive", side)[1])[1]

    assert abs(left_over(30) / left_over(60) - 1 / 4) < 0.01  # the chapter: "a quarter (0.255 of it)"
    assert np.isclose(left_over(15), (15 / 100) ** 2, rtol=0.01)  # "(side/r)² radians, within 1 % for a 15 px square"
    assert np.isclose(left_over(30) / left_over(60), 0.255, atol=5e-4)


def test_the_source_tutorial_move_turns_by_the_arc_and_folds_back_beyond_90_degrees():
    for arc in np.linspace(1, 179, 89):
        p0, p1 = chapter.step_across_the_ball(arc)
        a, b = (np.array([x, y, np.sqrt(1 - x * x - y * y)]) for x, y in (p0, p1))
        expected = arc if arc <= 90 else 180 - arc  # arcsin(sin α)
        turn = Rotation.from_quat(chapter.source_tutorial_move(p0, p1), scalar_first=True)
        assert np.isclose(np.degrees(turn.magnitude()), expected)
        assert np.allclose(turn.as_rotvec() / turn.magnitude(), np.cross(a, b) / np.linalg.norm(np.cross(a, b)))
        if arc <= 90:  # the point under the mouse stays under it
            assert np.allclose(turn.apply(a), b)
    m_axis, angle = chapter.source_tutorial_axis_angle((-1.0, 0.0), (1.0, 0.0))
    assert angle == 0 and np.all(m_axis == 0)


def test_the_step_angle_figure_has_a_legend_entry_for_each_line():
    figure = chapter.draw_step_angles()
    ax = figure.axes[0]
    assert len(ax.get_legend().get_texts()) == len(ax.lines) == 4
    assert chapter.step_angles_picture().data.startswith(b"\x89PNG")


def test_the_trackball_view_has_the_body_axes_in_its_legend():
    import matplotlib.pyplot as plt

    figure = chapter.draw_mouse_loop("naive")
    body = figure.axes[1]
    assert "body x, y, z" in [text.get_text() for text in body.get_legend().get_texts()]
    assert "the mouse's path" in [text.get_text() for text in figure.axes[0].texts]
    plt.close(figure)


def test_the_mouse_loop_demo_leaves_no_figure_to_pyplot():
    # under %matplotlib widget a pyplot figure would show itself as a canvas, wherever it could
    import matplotlib.pyplot as plt

    widget = chapter.mouse_loop_demo()
    for kind in list(chapter.TRACKBALLS) * 3:
        widget.children[0].value = kind
    assert widget.renderer.wait(30)
    assert plt.get_fignums() == []


def _mouse(canvas, name, x, y):
    """A mouse event as the canvas makes one, handed to what is connected to it (matplotlib's own way)."""
    from matplotlib.backend_bases import MouseButton, MouseEvent

    event = MouseEvent(name, canvas, x, y, button=MouseButton.LEFT)
    canvas.callbacks.process(name, event)


def test_trackball_demo_turns_the_aircraft_on_a_real_matplotlib_drag():
    demo = chapter.TrackballDemo()
    canvas = demo.figure.canvas
    width, height = demo.figure.bbox.width, demo.figure.bbox.height
    start, end = (width / 2, height / 2), (width / 2 + 60, height / 2 + 20)
    _mouse(canvas, "button_press_event", *start)
    _mouse(canvas, "motion_notify_event", *end)
    _mouse(canvas, "button_release_event", *end)
    assert not np.allclose(demo.rotation, [1, 0, 0, 0])
    # dragging right carries the point of the ball facing you (+z) to the right (+x)
    assert qe.rotate(demo.rotation, [0, 0, 1])[0] > 0
    demo.spin(0.1)


def test_a_trackball_drag_step_looks_like_a_whole_draw_of_the_turned_aircraft():
    from course_laws import assert_blits_like_a_whole_draw, moving_coverage

    demo = chapter.TrackballDemo()
    canvas = demo.figure.canvas
    x, y = demo.figure.bbox.width / 2, demo.figure.bbox.height / 2
    _mouse(canvas, "button_press_event", x, y)
    for step in range(1, 6):
        _mouse(canvas, "motion_notify_event", x + 15 * step, y + 5 * step)
        assert demo.renderer.wait(10)  # the drag step is drawn on its own thread
        stepped = np.asarray(canvas.buffer_rgba()).copy()
        whole = chapter.new_figure(dpi=demo.figure.dpi)  # the same attitude, drawn whole
        whole.set_size_inches(demo.figure.get_size_inches())
        chapter.trackball_view(whole.add_subplot(projection="3d"))(demo.rotation)
        whole.canvas.draw()
        assert_blits_like_a_whole_draw(stepped, np.asarray(whole.canvas.buffer_rgba()).copy(),
                                       moving_coverage(whole), f" at drag step {step}")


def test_a_drag_step_draws_only_the_aircraft_and_asks_for_no_whole_draw():
    # mplot3d's own drag handler, and pyplot's stale figure, would each ask for a whole draw of
    # every step (ipympl's draw_idle: a second render and a second trip to the browser); a whole
    # draw, whoever asks for it, is a draw_event
    import matplotlib.pyplot as plt

    demo = chapter.TrackballDemo()
    canvas = demo.figure.canvas
    whole_draws = []
    canvas.mpl_connect("draw_event", lambda event: whole_draws.append(1))
    x, y = demo.figure.bbox.width / 2, demo.figure.bbox.height / 2
    with plt.ion():  # as under %matplotlib widget
        _mouse(canvas, "button_press_event", x, y)
        for step in range(1, 4):
            _mouse(canvas, "motion_notify_event", x + 15 * step, y)
            assert demo.renderer.wait(10)
    assert whole_draws == []
    assert [artist.get_animated() for artist in demo.blitter.moving] == [True, True]  # the aircraft and its axes


def test_a_whole_draw_of_the_trackball_canvas_still_shows_the_aircraft():
    from course_laws import assert_blits_like_a_whole_draw, moving_coverage

    # the browser may ask the canvas to draw itself whole (a reload): the moving artists are drawn over it
    demo = chapter.TrackballDemo()
    demo.turn(qe.from_axis_angle([1, 1, 0], 1.0))
    demo.figure.canvas.draw()
    shown = np.asarray(demo.figure.canvas.buffer_rgba()).copy()
    for artist in demo.blitter.moving:
        artist.set_animated(False)  # (drawn in their places among the still ones)
    demo.figure.canvas.draw()
    whole = np.asarray(demo.figure.canvas.buffer_rgba()).copy()
    assert_blits_like_a_whole_draw(shown, whole, moving_coverage(demo.figure))
