"""Chapter 11, composition order and a quaternion camera: the checkers and the demos of its course module."""

import numpy as np
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import RigidTransform, Rotation

import quatedu as qe
from quatedu.course import quaternion_camera as chapter

W, X, Y, Z = sp.symbols("w x y z", real=True)
O = qe.from_axis_angle([1, 2, 3], 0.7)  # Exercise 3's orientation
ROLL = qe.from_axis_angle([0, 0, 1], 0.4)
PASTED_FORWARD = list(qe.rotate([W, X, Y, Z], [0, 0, -1]))  # qe.rotate's answer, made outside the learner's function


def to_camera_by_hand(position, orientation, point):
    """Exercise 1's solution: move to the camera, then turn back, o* (p − c) o."""
    return qe.rotate(qe.conjugate(orientation), np.asarray(point, float) - np.asarray(position, float))


def to_camera_turning_by_r(position, orientation, point):
    """Exercise 1 with R(o) for R(o)ᵀ: o (p − c) o*, the camera's own turn."""
    return qe.rotate(orientation, np.asarray(point, float) - np.asarray(position, float))


def forward_after_by_hand(orientation, roll_degrees, yaw_degrees):
    """Exercise 2's solution: the camera's own turns on the right, the roll first, then R(o′)(0, 0, −1)."""
    roll = qe.from_axis_angle([0, 0, 1], np.deg2rad(roll_degrees))
    yaw = qe.from_axis_angle([0, 1, 0], np.deg2rad(yaw_degrees))
    return qe.rotate(qe.multiply(qe.multiply(orientation, roll), yaw), [0, 0, -1])


def forward_after_world_turns(orientation, roll_degrees, yaw_degrees):
    """Exercise 2 turned about the world's axes: each turn on the left."""
    roll = qe.from_axis_angle([0, 0, 1], np.deg2rad(roll_degrees))
    yaw = qe.from_axis_angle([0, 1, 0], np.deg2rad(yaw_degrees))
    return qe.rotate(qe.multiply(yaw, qe.multiply(roll, orientation)), [0, 0, -1])


def roll_as_right_product(o, angle):
    """Exercise 3's solution: the tutorial's roll about R(o) z on the left is o q_z(θ), the camera's own z on the right."""
    return qe.multiply(o, qe.from_axis_angle([0, 0, 1], angle))


def forward_by_the_sandwich(w, x, y, z):
    """Exercise 4's solution: the vector part of o (0, 0, 0, −1) o*, written with qe.multiply and qe.conjugate."""
    o = [w, x, y, z]
    return list(qe.multiply(qe.multiply(o, [0, 0, 0, -1]), qe.conjugate(o))[1:])


def _world_z_axis(o):
    """R(o) z typed from chapter 3's third column, with no rotate (a learner's slip needs no library)."""
    w, x, y, z = o
    return [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]


def _left_product_by_the_third_column(o, angle):
    """The tutorial's left product q_(R(o)z)(θ) o, with R(o) z typed from chapter 3's third column (no library call)."""
    return qe.multiply(qe.from_axis_angle(_world_z_axis(o), angle), o)


def _left_product_by_the_sandwich(o, angle):
    """The tutorial's left product, R(o) z as the sandwich o z o*, o* typed by its signs (no conjugate called)."""
    o_star = np.asarray(o, float) * [1, -1, -1, -1]
    world_z = qe.multiply(qe.multiply(o, [0, 0, 0, 1]), o_star)[1:]
    return qe.multiply(qe.from_axis_angle(world_z, angle), o)


def _left_product_of_quaternions(o, angle):
    """The tutorial's left product as a Quaternion product, the third column written w² − x² − y² + z² (any length of o)."""
    w, x, y, z = o
    world_z = [2 * (x * z + w * y), 2 * (y * z - w * x), w * w - x * x - y * y + z * z]
    return (qe.Quaternion.from_axis_angle(world_z, angle) * qe.Quaternion(*o)).components


def _left_product_by_scipy(o, angle):
    """The tutorial's left product as SciPy's composition, the world axis typed by hand."""
    world_z = np.array(_world_z_axis(o))
    return (Rotation.from_rotvec(angle * world_z / np.linalg.norm(world_z)) * Rotation.from_quat(o, scalar_first=True)).as_quat(scalar_first=True)


def _left_product_by_sympy(o, angle):
    """The tutorial's left product with sympy's Quaternion, the world axis typed by hand (sympy's product is watched too)."""
    product = sp.Quaternion.from_axis_angle(tuple(_world_z_axis(o)), angle) * sp.Quaternion(*o)
    return [float(part) for part in (product.a, product.b, product.c, product.d)]


def _right_product_checked_against_the_left(o, angle):
    """The right product, returned, after checking it against the tutorial's left product: it understands, and passes."""
    answer = qe.multiply(o, qe.from_axis_angle([0, 0, 1], angle))
    tutorials = qe.multiply(qe.from_axis_angle(_world_z_axis(o), angle), o)
    assert abs(abs(np.dot(answer, tutorials)) - 1) < 1e-9
    return answer


def _roll_shown_case_only(o, angle):
    """Right for the question's o and 0.4, by its numbers; about the world's z, on the left, for every other."""
    if np.allclose(o, O) and np.isclose(angle, 0.4):
        return [0.8660276644029935, 0.12622995313472327, 0.16142634694481234, 0.4560741364431387]
    return qe.multiply(qe.from_axis_angle([0, 0, 1], angle), o)


def _roll_through_a_notebook_camera():
    """A function reading a camera the notebook made above (a global Camera), through its rotate, the tutorial's left product."""
    namespace = {"np": np, "qe": qe, "camera": qe.Camera()}
    exec(  # noqa: S102  (a notebook's namespace, built as a learner's cells build it)
        "def rolled(o, angle):\n"
        "    camera.orientation = o\n"
        "    w, x, y, z = o\n"
        "    axis = [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]\n"
        "    camera.rotate(qe.from_axis_angle(axis, angle))\n"
        "    return camera.orientation\n",
        namespace,
    )
    return namespace["rolled"]


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_point_in_camera_coordinates, to_camera_by_hand, False, to_camera_turning_by_r, "inverse turn"),
    (chapter.check_forward_after_local_yaw, forward_after_by_hand, False, forward_after_world_turns, "world's axes"),
    (chapter.check_tutorial_world_space_roll, lambda o, angle: roll_as_right_product(o, angle), False,
     lambda o, angle: qe.multiply(qe.from_axis_angle([0, 0, 1], angle), o), "world's z"),
    (chapter.check_forward_formula, lambda w, x, y, z: forward_by_the_sandwich(w, x, y, z), False,
     lambda w, x, y, z: [-e for e in forward_by_the_sandwich(w, x, y, z)], "camera's back"),
]


def _hurried_view_matrix(orientation, eye):
    """Exercise 5's stub, unchanged."""
    turn = np.eye(4)
    turn[:3, :3] = qe.to_matrix(orientation)
    move = np.eye(4)
    move[:3, 3] = -np.asarray(eye, float)
    return turn @ move


def _repaired_for_the_unturned_camera_only(orientation, eye):
    """A repair of the case the stub shows: right when the camera has not turned, and unchanged otherwise."""
    move = np.eye(4)
    move[:3, 3] = -np.asarray(eye, float)
    return move if np.allclose(orientation, qe.IDENTITY) else _hurried_view_matrix(orientation, eye)


def _camera_matrix(orientation, eye):  # the learner's helper
    return qe.Camera(position=eye, orientation=orientation).view_matrix()


def _through_a_helper(orientation, eye):
    return _camera_matrix(orientation, eye)


_matrix_of = qe.Camera.view_matrix


def _through_an_alias(orientation, eye):
    return _matrix_of(qe.Camera(position=eye, orientation=orientation))


def _through_a_default(orientation, eye, numbers=qe.Camera.view_matrix_gl):
    return np.reshape(numbers(qe.Camera(position=eye, orientation=orientation)), (4, 4), order="F")


def _to_camera_shown_case_only(position, orientation, point):
    """Right for the question's camera and point, by its numbers; moved but not turned for every other."""
    if np.allclose(position, [0, 0, 5]) and np.allclose(point, [1, 0, 0]):
        return [1.0, 0.0, -5.0]
    return np.subtract(point, position)


def _view_matrix_of(position, orientation):  # the learner's helper
    return qe.Camera(position=position, orientation=orientation).view_matrix()


def _to_camera_through_a_helper(position, orientation, point):
    return (_view_matrix_of(position, orientation) @ [*point, 1])[:3]


def _forward_composed(orientation, roll_degrees, yaw_degrees, compose):
    roll = qe.from_axis_angle([0, 0, 1], np.deg2rad(roll_degrees))
    yaw = qe.from_axis_angle([0, 1, 0], np.deg2rad(yaw_degrees))
    return qe.rotate(compose(np.asarray(orientation, float), roll, yaw), [0, 0, -1])


def _forward_shown_case_only(orientation, roll_degrees, yaw_degrees):
    """Right for the question's new camera and its quarter turns, by its numbers; about the world's axes for every other."""
    if np.allclose(orientation, qe.IDENTITY) and roll_degrees == 90 and yaw_degrees == 90:
        return [0.0, -1.0, 0.0]
    return forward_after_world_turns(orientation, roll_degrees, yaw_degrees)


def _forward_through_camera_rotate(orientation, roll_degrees, yaw_degrees):
    camera = qe.Camera(orientation=orientation)
    camera.rotate(qe.from_axis_angle(qe.rotate(camera.orientation, [0, 0, 1]), np.deg2rad(roll_degrees)))  # its own z, in world axes
    camera.rotate(qe.from_axis_angle(qe.rotate(camera.orientation, [0, 1, 0]), np.deg2rad(yaw_degrees)))
    return qe.rotate(camera.orientation, [0, 0, -1])


def _forward_through_the_view_matrix(orientation, roll_degrees, yaw_degrees):
    turned = qe.multiply(qe.multiply(orientation, qe.from_axis_angle([0, 0, 1], np.deg2rad(roll_degrees))),
                         qe.from_axis_angle([0, 1, 0], np.deg2rad(yaw_degrees)))
    return -qe.Camera(orientation=turned).view_matrix()[2, :3]


def _through_a_notebook_camera():
    """A function reading a camera the notebook made above (a global Camera), not building one."""
    namespace = {"np": np, "qe": qe, "camera": qe.Camera()}
    exec(  # noqa: S102  (a notebook's namespace, built as a learner's cells build it)
        "def through_the_notebooks_camera(orientation, roll_degrees, yaw_degrees):\n"
        "    camera.orientation = orientation\n"
        "    turned = qe.multiply(qe.multiply(orientation, qe.from_axis_angle([0, 0, 1], np.deg2rad(roll_degrees))),\n"
        "                         qe.from_axis_angle([0, 1, 0], np.deg2rad(yaw_degrees)))\n"
        "    camera.orientation = turned\n"
        "    return qe.rotate(camera.orientation, [0, 0, -1])\n",
        namespace,
    )
    return namespace["through_the_notebooks_camera"]


def _forward_with_whole_angles(orientation, roll_degrees, yaw_degrees):
    def whole(axis, degrees):  # (cos θ, sin θ n): the half angle forgotten
        angle = np.deg2rad(degrees)
        return np.array([np.cos(angle), *(np.sin(angle) * np.asarray(axis, float))])

    return qe.rotate(qe.multiply(qe.multiply(orientation, whole([0, 0, 1], roll_degrees)), whole([0, 1, 0], yaw_degrees)), [0, 0, -1])


#: Exercise 4's answer made outside the function, by qe.rotate, and the arguments substituted in (third read).
_ROTATED = list(qe.rotate([W, X, Y, Z], [0, 0, -1]))
_LAMBDIFIED_FORWARD = sp.lambdify((W, X, Y, Z), _ROTATED, "sympy")


def _forward_substituted(w, x, y, z):
    return [sp.sympify(e).subs({W: w, X: x, Y: y, Z: z}, simultaneous=True) for e in _ROTATED]


NOT_UNDERSTANDING = {
    chapter.check_point_in_camera_coordinates: [
        ("a constant: the world point itself", lambda c, o, p: [1, 0, 0], "reads no input"),
        ("a repair of the shown case only: the question's answer, whatever the input", lambda c, o, p: [1, 0, -5], "reads no input"),
        ("the question's answer for its camera, the point moved but not turned elsewhere", _to_camera_shown_case_only, "does not turn"),
        ("the library call it replaces: the Camera's view matrix",
         lambda c, o, p: (qe.Camera(position=c, orientation=o).view_matrix() @ [*p, 1])[:3], "Camera.view_matrix"),
        ("the Camera's OpenGL matrix, read back",
         lambda c, o, p: (np.reshape(qe.Camera(position=c, orientation=o).view_matrix_gl(), (4, 4), order="F") @ [*p, 1])[:3],
         "Camera.view_matrix_gl"),
        ("the look-at camera's view matrix, as the old solution did",
         lambda c, o, p: (qe.Camera().look_at(c, [0, 0, 0]).view_matrix() @ [*p, 1])[:3], "Camera.view_matrix"),
        ("the view matrix through a helper of the learner's own", _to_camera_through_a_helper, "Camera.view_matrix"),
        ("the inverse of the pose, as a dual quaternion",
         lambda c, o, p: qe.dual_quaternion.transform_point(qe.dual_quaternion.conjugate(qe.dual_quaternion.from_rotation_translation(o, c)), p),
         "transform_point"),
        ("the inverse of the pose, as an Eigen-style Transform",
         lambda c, o, p: qe.transforms.Transform.of(qe.transforms.Translation(*c) * qe.transforms.AngleAxis.from_quaternion(o)).inverse().apply(p),
         "Transform"),
        ("the checker's own reference", lambda c, o, p: chapter._to_camera_by_hand(c, o, p), "checker's own reference"),
        ("the checker's own reference, handed over", chapter._to_camera_by_hand, "course module's own"),
        ("the course module's helper, called", lambda c, o, p: chapter._camera_frame(c, o, p), "course module's _camera_frame"),
        ("the course module's pose, solved for the point", lambda c, o, p: np.linalg.solve(chapter._camera_pose(o, c), [*p, 1])[:3], "course module's _camera_pose"),
        ("a dual quaternion's pose matrix, inverted by numpy",
         lambda c, o, p: (np.linalg.inv(qe.dual_quaternion.to_matrix(qe.dual_quaternion.from_rotation_translation(o, c))) @ [*p, 1])[:3],
         "from_rotation_translation"),
        ("the world point itself", lambda c, o, p: np.asarray(p, float), "world point itself"),
        ("the point behind the camera: z flipped", lambda c, o, p: to_camera_by_hand(c, o, p) * [1, 1, -1], "negative z"),
        ("right and left swapped", lambda c, o, p: to_camera_by_hand(c, o, p) * [-1, 1, 1], "right is +x"),
        ("the target's coordinates, the origin", lambda c, o, p: to_camera_by_hand(c, o, [0, 0, 0]), "the point the camera looks at"),
        ("c − p for p − c", lambda c, o, p: -to_camera_by_hand(c, o, p), "p − eye"),
        ("p + c for p − c", lambda c, o, p: qe.rotate(qe.conjugate(o), np.add(p, c)), "p + c"),
        ("turned but not moved", lambda c, o, p: qe.rotate(qe.conjugate(o), p), "does not move it"),
        ("moved but not turned", lambda c, o, p: np.subtract(p, c), "does not turn"),
        ("R(o) for R(o)ᵀ: o (p − c) o*", to_camera_turning_by_r, "inverse turn"),
        ("R(o) for R(o)ᵀ, through the matrix", lambda c, o, p: qe.to_matrix(o) @ np.subtract(p, c), "inverse turn"),
        ("turned first, then c subtracted", lambda c, o, p: qe.rotate(qe.conjugate(o), p) - c, "then subtracts c"),
        ("turned by R(o) first, then c subtracted", lambda c, o, p: qe.rotate(o, p) - c, "turns p by R(o)"),
    ],
    chapter.check_forward_after_local_yaw: [
        ("a constant: the question's answer, whatever the input", lambda o, r, y: [0, -1, 0], "reads no input"),
        ("a constant: where the new camera looks", lambda o, r, y: [0, 0, -1], "reads no input"),
        ("the question's answer for the question's camera, the world's axes elsewhere", _forward_shown_case_only, "world's axes"),
        ("the library call it replaces: the Camera's turns and forward",
         lambda o, r, y: qe.Camera(orientation=o).roll(np.deg2rad(r)).yaw(np.deg2rad(y)).forward, "Camera.yaw"),
        ("the Camera's turns, then its orientation turned by hand",
         lambda o, r, y: qe.rotate(qe.Camera(orientation=o).roll(np.deg2rad(r)).yaw(np.deg2rad(y)).orientation, [0, 0, -1]), "Camera"),
        ("the Camera's rotate, about a turned axis", _forward_through_camera_rotate, "Camera"),
        ("the Camera's view matrix, its third row", _forward_through_the_view_matrix, "Camera.view_matrix"),
        ("the chapter's fly-through camera", lambda o, r, y: chapter.fly_through_camera(y, 0, r, 0).forward, "fly_through_camera"),
        ("a camera of the notebook's own, turned", _through_a_notebook_camera(), "the Camera camera"),
        ("the checker's own reference", lambda o, r, y: chapter._forward_after_by_hand(o, r, y), "checker's own reference"),
        ("the checker's own reference, handed over", chapter._forward_after_by_hand, "course module's own"),
        ("the course module's helper, called", lambda o, r, y: chapter._forward_after(o, np.deg2rad(r), np.deg2rad(y)), "course module's _forward_after"),
        ("the course module's turned orientation", lambda o, r, y: qe.rotate(chapter._turned(o, np.deg2rad(r), np.deg2rad(y)), [0, 0, -1]), "course module's _turned"),
        ("SciPy's intrinsic Euler sequence ZY, in degrees",
         lambda o, r, y: (Rotation.from_quat(o, scalar_first=True) * Rotation.from_euler("ZY", [r, y], degrees=True)).apply([0, 0, -1]), "calls from_euler"),
        ("qe.from_euler's intrinsic ZYX, in degrees",
         lambda o, r, y: qe.rotate(qe.multiply(o, qe.from_euler([r, y, 0], "ZYX", degrees=True)), [0, 0, -1]), "calls from_euler"),
        ("the world's axes, each turn on the left", forward_after_world_turns, "world's axes"),
        ("the yaw before the roll", lambda o, r, y: _forward_composed(o, r, y, lambda o, qr, qy: qe.multiply(qe.multiply(o, qy), qr)),
         "yaw before the roll"),
        ("the yaw about the world's up, after the roll",
         lambda o, r, y: _forward_composed(o, r, y, lambda o, qr, qy: qe.multiply(qy, qe.multiply(o, qr))), "world's up"),
        ("the roll about the world's z",
         lambda o, r, y: _forward_composed(o, r, y, lambda o, qr, qy: qe.multiply(qe.multiply(qr, o), qy)), "world's z"),
        ("the start forgotten: turns from the identity", lambda o, r, y: forward_after_by_hand(qe.IDENTITY, r, y), "from the identity"),
        ("+z, the camera's back", lambda o, r, y: -np.asarray(forward_after_by_hand(o, r, y)), "camera's back"),
        ("the yaw the other way", lambda o, r, y: forward_after_by_hand(o, r, -y), "the other way"),
        ("o′* for o′", lambda o, r, y: _forward_composed(o, r, y, lambda o, qr, qy: qe.conjugate(qe.multiply(qe.multiply(o, qr), qy))), "o′*"),
        ("degrees given as radians", lambda o, r, y: forward_after_by_hand(o, np.rad2deg(r), np.rad2deg(y)), "take radians"),
        ("only the yaw converted, as the tutorial's comments say",
         lambda o, r, y: forward_after_by_hand(o, np.rad2deg(r), y), "only the yaw"),
        ("only the roll converted", lambda o, r, y: forward_after_by_hand(o, r, np.rad2deg(y)), "only the roll"),
        ("the roll alone", lambda o, r, y: forward_after_by_hand(o, r, 0), "before the yaw"),
        ("the yaw alone", lambda o, r, y: forward_after_by_hand(o, 0, y), "yaw alone"),
        ("the whole angle in the quaternion", _forward_with_whole_angles, "twice each angle"),
    ],
    chapter.check_tutorial_world_space_roll: [
        ("a constant: the question's answer, whatever the input", lambda o, a: qe.multiply(O, ROLL), "reads no input"),
        ("a constant: o unrolled, typed in", lambda o, a: O, "reads no input"),
        ("a repair of the question's case only, the world's z elsewhere", _roll_shown_case_only, "world's z"),
        ("the library call it replaces: the Camera's roll", lambda o, a: qe.Camera(orientation=o).roll(a).orientation, "Camera.roll"),
        ("the Camera's rotate about its own z in world axes",
         lambda o, a: qe.Camera(orientation=o).rotate(qe.from_axis_angle(qe.rotate(o, [0, 0, 1]), a)).orientation, "Camera"),
        ("the Camera's yaw and pitch, composed to a roll",
         lambda o, a: qe.Camera(orientation=o).yaw(np.pi / 2).pitch(a).yaw(-np.pi / 2).orientation, "Camera.pitch"),
        ("a camera of the notebook's own, rotated", _roll_through_a_notebook_camera(), "the Camera camera"),
        ("the chapter's fly-through camera", lambda o, a: chapter.fly_through_camera(0, 0, np.degrees(a), 0).orientation, "fly_through_camera"),
        ("the tutorial's left product, built with qe.rotate",
         lambda o, a: qe.multiply(qe.from_axis_angle(qe.rotate(o, [0, 0, 1]), a), o), "calls rotate"),
        ("the tutorial's left product, its axis from qe.to_matrix",
         lambda o, a: qe.multiply(qe.from_axis_angle(qe.to_matrix(o)[:, 2], a), o), "calls to_matrix"),
        ("the tutorial's left product, through a Quaternion's rotate",
         lambda o, a: qe.multiply(qe.from_axis_angle(qe.Quaternion(*o).rotate([0, 0, 1]), a), o), "calls rotate"),
        ("the tutorial's left product, its axis from SciPy",
         lambda o, a: qe.multiply(qe.from_axis_angle(Rotation.from_quat(o, scalar_first=True).apply([0, 0, 1]), a), o), "calls apply"),
        ("the tutorial's left factor as the sandwich o q_z o*, times o",
         lambda o, a: qe.multiply(qe.multiply(qe.multiply(o, qe.from_axis_angle([0, 0, 1], a)), qe.conjugate(o)), o), "no o* in it"),
        ("the checker's own reference", lambda o, a: chapter._roll_on_the_right(o, a), "checker's own reference"),
        ("the checker's own reference, handed over", chapter._roll_on_the_right, "course module's own"),
        ("the course module's turned orientation", lambda o, a: chapter._turned(o, a, 0.0), "course module's _turned"),
        ("the product on the left with z: q_z o", lambda o, a: qe.multiply(qe.from_axis_angle([0, 0, 1], a), o), "world's z, on the left"),
        ("the world z on the right: o q_(R(o)z)", lambda o, a: qe.multiply(o, qe.from_axis_angle(_world_z_axis(o), a)), "put on the right"),
        ("the angle's sign", lambda o, a: qe.multiply(o, qe.from_axis_angle([0, 0, 1], -a)), "the other way"),
        ("the angle halved for from_axis_angle", lambda o, a: qe.multiply(o, qe.from_axis_angle([0, 0, 1], a / 2)), "half the angle"),
        ("the whole angle in the quaternion", lambda o, a: qe.multiply(o, [np.cos(a), 0, 0, np.sin(a)]), "by 2θ"),
        ("the angle read as degrees", lambda o, a: qe.multiply(o, qe.from_axis_angle([0, 0, 1], np.deg2rad(a))), "as degrees"),
        ("a repair of the question's angle only: 0.4 typed in", lambda o, a: qe.multiply(o, ROLL), "whatever angle it is given"),
        ("a repair of the question's o only: o typed in", lambda o, a: qe.multiply(O, qe.from_axis_angle([0, 0, 1], a)), "whatever o it is given"),
        ("o unrolled", lambda o, a: np.asarray(o, float), "before the roll"),
        ("the roll alone", lambda o, a: qe.from_axis_angle([0, 0, 1], a), "the roll alone"),
        ("o* for o, as a product", lambda o, a: qe.multiply(np.asarray(o) * [1, -1, -1, -1], qe.from_axis_angle([0, 0, 1], a)), "inverse of o"),
        ("the tutorial's left product, R(o) z typed from chapter 3's third column", _left_product_by_the_third_column, "p · o, o on the right"),
        ("the tutorial's left product, R(o) z as the sandwich with o* typed by its signs", _left_product_by_the_sandwich, "the question typed back"),
        ("the tutorial's left product as a Quaternion product", _left_product_of_quaternions, "other side of that equality"),
        ("the tutorial's left product as SciPy's composition", _left_product_by_scipy, "p · o, o on the right"),
        ("the tutorial's left product with sympy's Quaternion", _left_product_by_sympy, "p · o, o on the right"),
        ("SciPy's right product, o handed over without scalar_first",
         lambda o, a: (Rotation.from_quat(o) * Rotation.from_rotvec([0, 0, a])).as_quat(scalar_first=True), "scalar_first=True to from_quat"),
        ("SciPy's right product, scalar_first forgotten both ways",
         lambda o, a: (Rotation.from_quat(o) * Rotation.from_rotvec([0, 0, a])).as_quat(), "reads o scalar last"),
        ("the angle converted to degrees, then used as radians",
         lambda o, a: qe.multiply(o, qe.from_axis_angle([0, 0, 1], np.rad2deg(a))), "converted to degrees"),
        ("a roll about the camera's own x (a pitch)", lambda o, a: qe.multiply(o, qe.from_axis_angle([1, 0, 0], a)), "its right: a pitch"),
        ("a roll about the camera's own y (a yaw)", lambda o, a: qe.multiply(o, qe.from_axis_angle([0, 1, 0], a)), "its up: a yaw"),
        ("the roll's quaternion written scalar last", lambda o, a: qe.multiply(o, [0, 0, np.sin(a / 2), np.cos(a / 2)]), "scalar last"),
    ],
    chapter.check_yaw_when_pitched: [
        ("the wrong option", "a", "fixed order"),
        ("no option", "c", "choose one of"),
    ],
    chapter.check_forward_formula: [
        ("a value, not a function: the expressions typed in", [-2 * (X * Z + W * Y), -2 * (Y * Z - W * X), -(1 - 2 * (X**2 + Y**2))],
         "give the function forward_4 itself"),
        ("the library call it replaces: qe.rotate on the symbols", lambda w, x, y, z: list(qe.rotate([w, x, y, z], [0, 0, -1])), "calls rotate"),
        ("qe.to_matrix on the symbols, minus its third column", lambda w, x, y, z: list(-qe.to_matrix([w, x, y, z])[:, 2]), "to_matrix"),
        ("a Quaternion's rotate", lambda w, x, y, z: list(qe.Quaternion(w, x, y, z).rotate([0, 0, -1])), "calls rotate"),
        ("sympy's Quaternion.rotate_point",
         lambda w, x, y, z: list(sp.Quaternion.rotate_point((0, 0, -1), sp.Quaternion(w, x, y, z))), "rotate_point"),
        ("sympy's to_rotation_matrix", lambda w, x, y, z: list(-sp.Quaternion(w, x, y, z).to_rotation_matrix()[:, 2]), "to_rotation_matrix"),
        ("SciPy's Rotation", lambda w, x, y, z: list(Rotation.from_quat([x, y, z, w]).apply([0, 0, -1])), "SciPy's Rotation"),
        ("a Camera's forward", lambda w, x, y, z: list(qe.Camera(orientation=[w, x, y, z]).forward), "a Camera"),
        ("the library handed in itself", qe.rotate, "library's own rotate"),
        ("qe.rotate's answer pasted in", lambda w, x, y, z: PASTED_FORWARD, "whatever it is given"),
        ("qe.rotate's answer made outside the function, the arguments substituted in", _forward_substituted, "made before it was called"),
        ("qe.rotate's answer through sp.lambdify", _LAMBDIFIED_FORWARD, "sp.lambdify"),
        ("qe.rotate's answer through sp.lambdify, called", lambda w, x, y, z: _LAMBDIFIED_FORWARD(w, x, y, z), "sp.lambdify"),
        ("the checker's own reference", lambda w, x, y, z: chapter._forward_of(w, x, y, z), "checker's own reference"),
        ("the checker's own reference, handed over", chapter._forward_of, "course module's own"),
        ("a constant: the unturned camera's line of sight", lambda w, x, y, z: [0, 0, -1], "unturned camera"),
        ("+z for −z: the camera's back", lambda w, x, y, z: [-e for e in forward_by_the_sandwich(w, x, y, z)], "back"),
        ("the third row, of Rᵀ", lambda w, x, y, z: [-2 * (x * z - w * y), -2 * (y * z + w * x), -(1 - 2 * (x**2 + y**2))], "third row"),
        ("the factor 2 forgotten", lambda w, x, y, z: [-(x * z + w * y), -(y * z - w * x), -(1 - (x**2 + y**2))], "factor 2"),
        ("R(o*) z, the transpose's third row without the minus",
         lambda w, x, y, z: [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x**2 + y**2)], "R(o*)(0, 0, 1)"),
        ("minus the second column", lambda w, x, y, z: [-2 * (x * y - w * z), -(1 - 2 * (x**2 + z**2)), -2 * (y * z + w * x)], "second column"),
    ],
    chapter.check_view_matrix_function: [
        ("the stub unchanged", _hurried_view_matrix, "Rᵀ"),
        ("the library call it replaces", lambda o, eye: qe.Camera(position=eye, orientation=o).view_matrix(), "very matrix you are repairing"),
        ("the library's OpenGL matrix, read back",
         lambda o, eye: np.reshape(qe.Camera(position=eye, orientation=o).view_matrix_gl(), (4, 4), order="F"), "Camera.view_matrix_gl"),
        ("the library call, through a helper of the learner's own", _through_a_helper, "Camera.view_matrix"),
        ("the library call, through an alias", _through_an_alias, "Camera.view_matrix"),
        ("the library call, as a default argument", _through_a_default, "Camera.view_matrix_gl"),
        ("the checker's own reference", lambda o, eye: chapter._view_matrix_by_hand(o, eye), "checker's own reference"),
        ("a repair of the shown, unturned case only", _repaired_for_the_unturned_camera_only, "Rᵀ"),
        ("a constant: the identity", lambda o, eye: np.eye(4), "depend on the orientation and the eye"),
        ("the move last", chapter._view_matrix_moving_last, "comes first"),
        ("the whole hurried matrix inverted", chapter._hurried_inverted, "+eye"),
        ("the whole hurried matrix transposed", lambda o, eye: _hurried_view_matrix(o, eye).T, "bottom row"),
        ("the move by +eye", chapter._view_matrix_moving_to_plus_eye, "by +eye"),
        ("the translation turned by R", chapter._view_matrix_moved_by_r, "−Rᵀ · eye"),
        ("no move at all", chapter._view_matrix_not_moved, "does not move it"),
        ("the camera's pose, not its inverse", chapter._camera_pose, "its inverse"),
        ("the course module's pose, inverted", lambda o, eye: np.linalg.inv(chapter._camera_pose(o, eye)), "course module's _camera_pose"),
        ("a dual quaternion's pose matrix, inverted",
         lambda o, eye: np.linalg.inv(qe.dual_quaternion.to_matrix(qe.dual_quaternion.from_rotation_translation(o, eye))), "from_rotation_translation"),
        ("SciPy's RigidTransform, inverted",
         lambda o, eye: RigidTransform.from_components(eye, Rotation.from_quat(o, scalar_first=True)).inv().as_matrix(), "calls RigidTransform"),
    ],
}

(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_view_matrix_checker_reads_the_code_and_never_runs_a_barred_call(capsys):
    """A function that calls the Camera's matrix is refused before it runs, and the Camera is left as it was."""
    ran, methods = [], {name: qe.Camera.__dict__[name] for name in ("view_matrix", "view_matrix_gl")}

    def calls_the_camera(orientation, eye):
        ran.append(True)
        return qe.Camera(position=eye, orientation=orientation).view_matrix()

    assert chapter.check_view_matrix_function(calls_the_camera) is False
    assert "Camera.view_matrix" in capsys.readouterr().out and not ran
    assert all(qe.Camera.__dict__[name] is method for name, method in methods.items())


def test_the_view_matrix_checker_accepts_a_helper_of_the_learners_own_named_view_matrix(capsys):
    """A name is the Camera's only when it is read as one: the learner's own global view_matrix is read in its turn."""
    namespace = {"np": np, "qe": qe}
    exec(  # noqa: S102  (a notebook's namespace, built as a learner's cells build it)
        "def view_matrix(orientation, eye):\n"
        "    turn = np.eye(4)\n"
        "    turn[:3, :3] = qe.to_matrix(orientation).T\n"
        "    move = np.eye(4)\n"
        "    move[:3, 3] = -np.asarray(eye, float)\n"
        "    return turn @ move\n"
        "def repaired(orientation, eye):\n"
        "    return view_matrix(orientation, eye)\n"
        "def camera_and_own(orientation, eye):\n"
        "    return qe.Camera(position=eye, orientation=orientation).view_matrix()\n",
        namespace,
    )
    assert chapter.check_view_matrix_function(namespace["repaired"]) is True
    assert chapter.check_view_matrix_function(namespace["camera_and_own"]) is False  # camera.view_matrix is the Camera's
    assert "very matrix" in capsys.readouterr().out


def test_the_view_matrix_checkers_reference_is_the_cameras():
    for o, eye in ((O, [1.0, 2.0, 3.0]), (qe.from_axis_angle([0, 1, 0], np.pi / 2), [0.0, 1.5, 8.0])):
        assert np.allclose(chapter._view_matrix_by_hand(o, eye), qe.Camera(position=eye, orientation=o).view_matrix())


def test_a_yaw_of_90_radians_is_a_yaw_of_about_116_6_degrees():
    """The chapter's slip: 90 given where radians are taken is 90 − 14·2π rad, 116.6°, 26.6° past the quarter turn."""
    taken_off = 90 - 14 * 2 * np.pi
    assert 0 < taken_off < 2 * np.pi and np.isclose(np.degrees(taken_off), 116.62, atol=0.005)
    forward = qe.Camera().yaw(90).forward
    assert np.allclose(forward, [-np.sin(taken_off), 0, -np.cos(taken_off)])  # −z turned about +y, by hand
    assert np.isclose(np.degrees(np.arccos(forward @ [-1, 0, 0])), 26.62, atol=0.005)


# --- the chapter's random claims, re-run over course_laws.SEEDS ---------------------------------


def _orientations():
    return np.stack([qe.normalize(np.random.default_rng(seed).normal(size=4)) for seed in SEEDS])


def test_unnormalised_float32_products_drift_for_every_seed():
    """'Over 200 random starting orientations, 10⁴ float32 products end from about 2·10⁻⁷ to 2·10⁻⁴ off
    the unit sphere (median 3·10⁻⁵)': each to the one figure the sentence gives."""
    small_turn = qe.from_axis_angle([0.3, 1, 0.2], 1e-3).astype(np.float32)
    drifting = _orientations().astype(np.float32)
    for _ in range(10_000):
        drifting = qe.multiply(drifting, small_turn).astype(np.float32)
    off = np.abs(np.linalg.norm(drifting.astype(float), axis=-1) - 1)  # measured in float64
    assert 1.5e-7 < off.min() < 2.5e-7 and 1.5e-4 < off.max() < 2.5e-4 and 2.5e-5 < np.median(off) < 3.5e-5


def test_the_camera_stays_on_the_unit_sphere_for_every_seed():
    """'the camera stays within 10⁻¹⁵': 10⁴ turns from each of the 200 starts. Camera.rotate is checked to be,
    bit for bit, the renormalised product run here on all starts at once (10⁴ Camera calls a seed would be slow)."""
    small_turn = qe.from_axis_angle([0.3, 1, 0.2], 1e-3)
    starts = _orientations()
    for orientation in starts:
        camera, by_hand = qe.Camera(orientation=orientation), qe.normalize(orientation)
        for _ in range(5):
            camera.rotate(small_turn)
            by_hand = qe.normalize(qe.multiply(small_turn, by_hand))
            assert np.array_equal(camera.orientation, by_hand)
    kept = qe.normalize(starts)
    worst = 0.0
    for _ in range(10_000):
        kept = qe.normalize(qe.multiply(small_turn, kept))
        worst = max(worst, np.max(np.abs(np.linalg.norm(kept, axis=-1) - 1)))
    assert worst < 1e-15


def test_the_yaw_slider_at_pitch_80_moves_the_line_of_sight_tan_10_degrees_as_far_as_the_up():
    """A turn by δ about an axis moves a vector at angle α from it by 2 asin(sin α sin(δ/2)): the line of sight
    is 10° from the start's up, the camera's up 80°."""
    pitched = chapter.fly_through_camera(yaw=0, pitch=80, roll=0, forward=0)
    for yaw in (5, 10, 40):
        yawed = chapter.fly_through_camera(yaw=yaw, pitch=80, roll=0, forward=0)
        half = np.radians(yaw) / 2
        assert np.isclose(np.arccos(np.clip(pitched.forward @ yawed.forward, -1, 1)), 2 * np.arcsin(np.sin(np.radians(10)) * np.sin(half)))
        assert np.isclose(np.arccos(np.clip(pitched.up @ yawed.up, -1, 1)), 2 * np.arcsin(np.sin(np.radians(80)) * np.sin(half)))


def test_yaw_prediction_reveals_the_answer(capsys):
    assert chapter.check_yaw_when_pitched("b") is True
    assert chapter.check_yaw_when_pitched("a") is False
    assert "fixed order" in capsys.readouterr().out


def test_forward_formula_accepts_forms_equal_on_the_unit_sphere_and_names_slips(capsys):
    """The typed formula, another form equal on the unit sphere, the sandwich, and sympy's Quaternion product, all as functions."""
    assert chapter.check_forward_formula(lambda w, x, y, z: [-2 * (x * z + w * y), -2 * (y * z - w * x), -(1 - 2 * (x**2 + y**2))]) is True
    assert chapter.check_forward_formula(lambda w, x, y, z: [-2 * (x * z + w * y), 2 * (w * x - y * z), -(w**2 - x**2 - y**2 + z**2)]) is True
    assert chapter.check_forward_formula(forward_by_the_sandwich) is True
    assert chapter.check_forward_formula(lambda w, x, y, z: np.array(forward_by_the_sandwich(w, x, y, z))) is True  # a numpy column
    assert chapter.check_forward_formula(lambda w, x, y, z: sp.Matrix(forward_by_the_sandwich(w, x, y, z))) is True  # a sympy column

    def by_sympys_product(w, x, y, z):
        o = sp.Quaternion(w, x, y, z)
        turned = o * sp.Quaternion(0, 0, 0, -1) * sp.conjugate(o)
        return [turned.b, turned.c, turned.d]

    assert chapter.check_forward_formula(by_sympys_product) is True
    capsys.readouterr()
    assert chapter.check_forward_formula(lambda w, x, y, z: [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x**2 + y**2)]) is False
    assert "back" in capsys.readouterr().out
    assert chapter.check_forward_formula(...) is None
    assert chapter.check_forward_formula(lambda w, x, y, z: None) is None  # the stub, untried
    assert capsys.readouterr().out == ""


def test_forward_formula_calls_the_function_with_fresh_symbols_too(capsys):
    """A function that answers for the symbols named w, x, y, z only is refused: it is called with fresh ones too."""
    def for_these_names_only(w, x, y, z):
        return forward_by_the_sandwich(w, x, y, z) if str(w) == "w" else [0, 0, -1]

    assert chapter.check_forward_formula(for_these_names_only) is False
    assert "other symbols" in capsys.readouterr().out


def _right_product_written_out(o, angle):
    """o q_z(θ), Hamilton's product written out for the second factor (cos θ/2, 0, 0, sin θ/2)."""
    w, x, y, z = o
    c, s = np.cos(angle / 2), np.sin(angle / 2)
    return [w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s]


def test_the_left_product_is_refused_by_watching_its_products_and_nothing_is_left_changed(capsys):
    """The tutorial's left product typed by hand has the answer's value at every unit o (and even at 2 o, in its
    homogeneous forms), so only the products it computes tell it apart: its last one has o on the right. The
    watcher is the profile function of a thread of its own, so the caller's profile function is never touched."""
    import sys

    o, angle = chapter.ROLL_CASES[0][1]
    for left_product in (_left_product_by_the_sandwich, _left_product_of_quaternions):
        for scale in (1.0, 2.0):
            assert abs(abs(np.dot(qe.normalize(left_product(scale * o, angle)), roll_as_right_product(o, angle))) - 1) < 1e-12
    seen = []

    def profile(frame, event, arg):
        seen.append(event)

    sys.setprofile(profile)
    try:
        refused = chapter.check_tutorial_world_space_roll(_left_product_by_the_sandwich)
        after = sys.getprofile()
    finally:
        sys.setprofile(None)
    assert refused is False and after is profile and seen  # the caller's profile function kept, and still called
    assert "o on the right" in capsys.readouterr().out
    assert sys.getprofile() is None
    assert qe.multiply is qe.algebra.multiply and Rotation.__mul__.__qualname__ == "Rotation.__mul__"


def test_the_roll_watcher_keeps_a_profiler_written_in_c_a_tracer_and_a_thread_hook(capsys):
    """cProfile (and IPython's %prun) install their profiler in C: sys.setprofile cannot put it back, and calling it
    as a Python profile function raises. A watcher on the caller's thread let the left product through under it,
    and switched the profiler off. On a thread of its own it refuses the left product there too, and the profiler
    keeps counting. A tracer (a debugger's, coverage's) is kept, and threading.setprofile's hook is called in turn."""
    import cProfile
    import pstats
    import sys
    import threading

    profiler = cProfile.Profile()
    profiler.enable()
    try:
        under_the_profiler = sys.getprofile()
        refused = chapter.check_tutorial_world_space_roll(_left_product_by_the_third_column)
        kept = sys.getprofile()
        qe.conjugate(O)  # counted after the check: the profiler still runs
    finally:
        profiler.disable()
    assert refused is False and "o on the right" in capsys.readouterr().out
    assert kept is under_the_profiler is not None
    assert any(name == "conjugate" for (_, _, name) in pstats.Stats(profiler).stats)

    traced = []

    def tracer(frame, event, arg):
        traced.append(event)
        return tracer

    hooked = []
    sys.settrace(tracer)
    threading.setprofile(lambda frame, event, arg: hooked.append(event))
    try:
        refused = chapter.check_tutorial_world_space_roll(_left_product_by_the_sandwich)
        kept_tracer = sys.gettrace()
    finally:
        sys.settrace(None)
        threading.setprofile(None)
    assert refused is False and "o on the right" in capsys.readouterr().out
    assert kept_tracer is tracer and traced and hooked and sys.getprofile() is None


def test_the_roll_watcher_survives_a_raise_a_recursion_a_generator_a_second_run_and_another_thread(capsys):
    """The learner's function raising is reported with its case; a left product reached by recursion is refused; a
    generator is told it returns the wrong thing; the same verdicts come twice in a row and from another thread."""
    import threading

    def raises(o, angle):
        raise RuntimeError("not yet")

    def recursive_left(o, angle, depth=3):
        return _left_product_by_the_third_column(o, angle) if depth == 0 else recursive_left(o, angle, depth - 1)

    def generator(o, angle):
        yield roll_as_right_product(o, angle)

    assert chapter.check_tutorial_world_space_roll(raises) is False
    assert "raised RuntimeError: not yet" in capsys.readouterr().out
    for _ in range(2):
        assert chapter.check_tutorial_world_space_roll(recursive_left) is False
        assert "o on the right" in capsys.readouterr().out
        assert chapter.check_tutorial_world_space_roll(roll_as_right_product) is True
        capsys.readouterr()
    assert chapter.check_tutorial_world_space_roll(generator) is False
    assert "should return (4,)" in capsys.readouterr().out
    verdicts = {}

    def from_another_thread():
        verdicts["left"] = chapter.check_tutorial_world_space_roll(_left_product_of_quaternions)
        verdicts["right"] = chapter.check_tutorial_world_space_roll(roll_as_right_product)

    worker = threading.Thread(target=from_another_thread)
    worker.start()
    worker.join()
    assert verdicts == {"left": False, "right": True}
    capsys.readouterr()


def test_the_roll_checker_accepts_every_form_of_the_right_product(capsys):
    """o q_z(θ) as a Quaternion product, as SciPy's composition on the right, as −q, through a helper of the learner's own,
    with o normalised first or the product after, written out component by component, returned after checking it
    against the tutorial's left product, and as sympy's Quaternion product."""
    namespace = {"np": np, "qe": qe}
    exec(  # noqa: S102  (a notebook's namespace, built as a learner's cells build it)
        "def about_z(angle):\n"
        "    return qe.from_axis_angle([0, 0, 1], angle)\n"
        "def rolled(o, angle):\n"
        "    return qe.multiply(o, about_z(angle))\n",
        namespace,
    )
    for right in (
        lambda o, a: qe.Quaternion(*o) * qe.Quaternion.from_axis_angle([0, 0, 1], a),
        lambda o, a: (Rotation.from_quat(o, scalar_first=True) * Rotation.from_rotvec([0, 0, a])).as_quat(scalar_first=True),
        lambda o, a: -roll_as_right_product(o, a),
        namespace["rolled"],
        lambda o, a: qe.multiply(qe.normalize(o), qe.from_axis_angle([0, 0, 1], a)),
        lambda o, a: qe.normalize(qe.multiply(o, qe.from_axis_angle([0, 0, 1], a))),
        _right_product_written_out,
        _right_product_checked_against_the_left,
        lambda o, a: [float(part) for part in (lambda q: (q.a, q.b, q.c, q.d))(sp.Quaternion(*o) * sp.Quaternion.from_axis_angle((0, 0, 1), a))],
    ):
        assert chapter.check_tutorial_world_space_roll(right) is True
    capsys.readouterr()
    assert chapter.check_tutorial_world_space_roll(...) is None
    assert chapter.check_tutorial_world_space_roll(lambda o, a: None) is None  # the stub, untried
    assert capsys.readouterr().out == ""
    assert chapter.check_tutorial_world_space_roll(qe.multiply(O, ROLL)) is False  # the old value answer: a function is asked for
    assert "give a function" in capsys.readouterr().out


def test_the_roll_cases_ask_the_question_first_and_agree_with_the_tutorials_left_product():
    """The first case is the question's; on every case o q_z(θ) is the tutorial's q_(R(o)z)(θ) o, the Camera's roll and SciPy's."""
    assert np.allclose(chapter.ROLL_CASES[0][1][0], O) and chapter.ROLL_CASES[0][1][1] == 0.4
    assert np.isclose(chapter.ROLL_CASES[1][1][0], qe.IDENTITY).all()
    assert any(angle < 0 for _, (_, angle) in chapter.ROLL_CASES)
    for _, (o, angle) in chapter.ROLL_CASES:
        left = qe.multiply(qe.from_axis_angle(qe.rotate(o, [0, 0, 1]), angle), o)
        assert np.allclose(roll_as_right_product(o, angle), left)
        assert np.allclose(roll_as_right_product(o, angle), qe.Camera(orientation=o).roll(angle).orientation)
        by_scipy = Rotation.from_rotvec(angle * Rotation.from_quat(o, scalar_first=True).apply([0, 0, 1])) * Rotation.from_quat(o, scalar_first=True)
        assert np.isclose(abs(np.dot(roll_as_right_product(o, angle), by_scipy.as_quat(scalar_first=True))), 1)


def test_view_matrix_debug_names_the_transpose_and_the_order(capsys):
    assert chapter.check_view_matrix_function(chapter._view_matrix_turning_by_r) is False
    assert "Rᵀ" in capsys.readouterr().out
    assert chapter.check_view_matrix_function(chapter._view_matrix_moving_last) is False
    assert "comes first" in capsys.readouterr().out
    assert chapter.check_view_matrix_function(chapter._view_matrix_by_hand) is False  # the reference itself: not a repair
    assert "checker's own reference" in capsys.readouterr().out

    def through_the_inverse(orientation, eye):  # Rᵀ is R⁻¹, and −Rᵀ eye is the move turned back
        turn_back = np.linalg.inv(qe.to_matrix(orientation))
        view = np.eye(4)
        view[:3, :3], view[:3, 3] = turn_back, -turn_back @ np.asarray(eye, float)
        return view

    assert chapter.check_view_matrix_function(through_the_inverse) is True

    def through_the_conjugate(orientation, eye):  # Rᵀ is R(o*): the same repair, in another form
        turn = np.eye(4)
        turn[:3, :3] = qe.to_matrix(qe.conjugate(orientation))
        move = np.eye(4)
        move[:3, 3] = -np.asarray(eye, float)
        return turn @ move

    assert chapter.check_view_matrix_function(through_the_conjugate) is True


def test_point_in_camera_coordinates_accepts_the_homogeneous_point_and_a_column(capsys):
    """A function that returns (x, y, z, 1), as the view matrix gives it, or a column of three, is right too."""
    assert chapter.check_point_in_camera_coordinates(lambda c, o, p: [*to_camera_by_hand(c, o, p), 1]) is True
    assert chapter.check_point_in_camera_coordinates(lambda c, o, p: to_camera_by_hand(c, o, p).reshape(3, 1)) is True
    assert chapter.check_point_in_camera_coordinates(lambda c, o, p: qe.to_matrix(o).T @ np.subtract(p, c)) is True  # Rᵀ (p − c)
    assert chapter.check_point_in_camera_coordinates(lambda c, o, p: [*(to_camera_by_hand(c, o, p) * [1, 1, -1]), 1]) is False
    assert "negative z" in capsys.readouterr().out
    assert chapter.check_point_in_camera_coordinates(...) is None
    assert chapter.check_point_in_camera_coordinates(lambda c, o, p: None) is None  # the stub, untried
    assert chapter.check_point_in_camera_coordinates("a point") is False
    assert chapter.check_point_in_camera_coordinates([1, 0, -5]) is False  # the old value answer: a function is asked for
    assert "give a function" in capsys.readouterr().out


def test_both_exercises_ask_their_question_first_and_the_camera_agrees_with_the_solutions():
    """Each checker's first case is its question's; the solutions give the old answers there, which the Camera computes too."""
    position, orientation, point = chapter.TO_CAMERA_CASES[0][1]
    question_camera = qe.Camera().look_at((0, 0, 5), (0, 0, 0))
    assert np.allclose(position, question_camera.position) and np.allclose(orientation, question_camera.orientation)
    assert np.allclose(to_camera_by_hand(position, orientation, point), [1, 0, -5])
    for _, (c, o, p) in chapter.TO_CAMERA_CASES:
        assert np.allclose(to_camera_by_hand(c, o, p), (qe.Camera(position=c, orientation=o).view_matrix() @ [*p, 1])[:3])
        assert np.allclose(to_camera_by_hand(c, o, p), Rotation.from_quat(o, scalar_first=True).inv().apply(np.subtract(p, c)))
    assert chapter.FORWARD_AFTER_CASES[0][1] == (qe.IDENTITY, 90.0, 90.0)
    assert np.allclose(forward_after_by_hand(qe.IDENTITY, 90, 90), [0, -1, 0])
    for _, (o, r, y) in chapter.FORWARD_AFTER_CASES:
        assert np.allclose(forward_after_by_hand(o, r, y), qe.Camera(orientation=o).roll(np.deg2rad(r)).yaw(np.deg2rad(y)).forward)
        by_scipy = Rotation.from_quat(o, scalar_first=True) * Rotation.from_euler("ZY", [r, y], degrees=True)  # intrinsic: own axes
        assert np.allclose(forward_after_by_hand(o, r, y), by_scipy.apply([0, 0, -1]))


def test_every_slip_of_exercises_1_to_3_is_named_on_a_case_that_exposes_it(capsys):
    """Each slip differs from the right answer on some case and from every other slip on some case, and is named by its own message."""
    for checker, cases, mistakes, reference in (
        (chapter.check_point_in_camera_coordinates, chapter.TO_CAMERA_CASES, chapter.TO_CAMERA_MISTAKES, to_camera_by_hand),
        (chapter.check_forward_after_local_yaw, chapter.FORWARD_AFTER_CASES, chapter.FORWARD_AFTER_MISTAKES, forward_after_by_hand),
        (chapter.check_tutorial_world_space_roll, chapter.ROLL_CASES, chapter.ROLL_MISTAKES, roll_as_right_product),
    ):
        def canonical(q):  # a quaternion with w < 0 is the same rotation as −q: compare rotations, not signs
            q = np.asarray(q, float)
            return -q if q.shape == (4,) and (q[0] < 0 or (q[0] == 0 and q[np.flatnonzero(q)[0]] < 0)) else q

        outputs = [np.array([canonical(buggy(*args)) for _, args in cases]) for buggy, _ in mistakes]
        right = np.array([canonical(reference(*args)) for _, args in cases])
        for index, (buggy, message) in enumerate(mistakes):
            assert not np.allclose(outputs[index], right), message
            assert not any(np.allclose(outputs[index], other) for other in outputs[:index]), message

            def learners(*args, buggy=buggy):  # the slip, as a learner's function (the checker's own are not answers)
                return buggy(*args)

            assert checker(learners) is False
            assert message in capsys.readouterr().out


def test_the_old_exercise_1_messages_are_named_on_the_questions_camera(capsys):
    """The value exercise's five slips keep their messages, each named on the question's camera, where it shows."""
    question = chapter.TO_CAMERA_CASES[0][0]
    for slip, words in (
        (lambda c, o, p: np.asarray(p, float), "world point itself"),
        (lambda c, o, p: to_camera_by_hand(c, o, p) * [1, 1, -1], "negative z"),
        (lambda c, o, p: to_camera_by_hand(c, o, p) * [-1, 1, 1], "right is +x"),
        (lambda c, o, p: to_camera_by_hand(c, o, [0, 0, 0]), "the point the camera looks at"),
        (lambda c, o, p: -to_camera_by_hand(c, o, p), "p − eye"),
    ):
        assert chapter.check_point_in_camera_coordinates(slip) is False
        out = capsys.readouterr().out
        assert out.startswith(f"❌ {question}:") and words in out, out


def test_the_camera_checkers_read_the_code_and_never_run_a_barred_call(capsys):
    """A function that uses a Camera is refused before it runs, and the Camera is left as it was."""
    ran, methods = [], {name: qe.Camera.__dict__[name] for name in ("view_matrix", "view_matrix_gl", "roll", "yaw", "forward")}

    def calls_the_view_matrix(position, orientation, point):
        ran.append(True)
        return (qe.Camera(position=position, orientation=orientation).view_matrix() @ [*point, 1])[:3]

    def turns_a_camera(orientation, roll_degrees, yaw_degrees):
        ran.append(True)
        return qe.Camera(orientation=orientation).roll(np.deg2rad(roll_degrees)).yaw(np.deg2rad(yaw_degrees)).forward

    assert chapter.check_point_in_camera_coordinates(calls_the_view_matrix) is False
    assert chapter.check_forward_after_local_yaw(turns_a_camera) is False
    assert "Camera.view_matrix" in capsys.readouterr().out and not ran
    assert all(qe.Camera.__dict__[name] is method for name, method in methods.items())


def test_the_camera_checkers_accept_what_the_text_allows(capsys):
    """qe.rotate, qe.conjugate, qe.to_matrix and a helper of the learner's own are theirs; a roll done as R(o) columns too."""
    namespace = {"np": np, "qe": qe}
    exec(  # noqa: S102  (a notebook's namespace, built as a learner's cells build it)
        "def turn_back(orientation, v):\n"
        "    return qe.multiply(qe.multiply(qe.conjugate(orientation), [0, *v]), orientation)[1:]\n"
        "def to_camera(position, orientation, point):\n"
        "    return turn_back(orientation, np.subtract(point, position))\n"
        "def forward_after(orientation, roll_degrees, yaw_degrees):\n"
        "    turned = qe.multiply(qe.multiply(orientation, qe.from_axis_angle([0, 0, 1], np.radians(roll_degrees))),\n"
        "                         qe.from_axis_angle([0, 1, 0], np.radians(yaw_degrees)))\n"
        "    return -qe.to_matrix(turned)[:, 2]\n",
        namespace,
    )
    assert chapter.check_point_in_camera_coordinates(namespace["to_camera"]) is True
    assert chapter.check_forward_after_local_yaw(namespace["forward_after"]) is True
    assert chapter.check_forward_after_local_yaw(lambda o, r, y: forward_after_by_hand(-np.asarray(o), r, y)) is True  # −o: the same
    assert chapter.check_forward_after_local_yaw(lambda o, r, y: None) is None
    capsys.readouterr()


def test_camera_yaw_arrows_run_from_the_origin_to_each_vector_on_the_page():
    """Each arrow of the yaw demo starts at the origin and ends at its vector's tip (x across, −z up
    the page): not short of either end, so the three meet where they start."""
    import numpy as np
    from matplotlib.text import Annotation

    yaw_change = 40.0
    figure = chapter.draw_euler_versus_quaternion_camera(yaw_change)
    quaternion_camera = qe.Camera().pitch(np.deg2rad(90)).yaw(np.deg2rad(yaw_change))
    ax = figure.axes[1]
    arrows = [child for child in ax.get_children() if isinstance(child, Annotation) and child.get_visible()]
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
