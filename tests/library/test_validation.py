"""Bad input, everywhere: every public function of the library, given NaN, ±inf, zero,
1e±200, subnormal numbers, wrong shapes, batches that do not broadcast, wrong dtypes or
symbols it does not take, answers with a ValueError that names the argument, or with a
finite and correct answer. Never a silent NaN, never a raw numpy, LinAlg or Type error.

The table ``CALLS`` holds one valid call per public function (and per public method of
the classes); ``test_every_public_function_is_fuzzed`` keeps it complete.
"""

import importlib
import inspect
import pkgutil
import re
import warnings

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import quatedu as qe
from quatedu import (
    algebra,
    belt,
    directions,
    drift,
    dual_quaternion,
    euler,
    interpolate,
    kinematics,
    rotation,
    skinning,
    statistics,
    stereographic,
    trackball,
    transforms,
    validation,
)

# --- valid arguments, one of each kind ------------------------------------------------------

Q = qe.from_axis_angle([1.0, 2.0, 3.0], 0.7)  # a unit quaternion, no zero component
P = qe.from_axis_angle([-2.0, 1.0, 0.5], 1.9)
V = np.array([0.3, -1.2, 2.0])
R = qe.to_matrix(Q)
M = np.array([[2.0, 0.3, -0.1], [0.2, 1.5, 0.4], [-0.3, 0.1, 0.9]])
DQ = dual_quaternion.from_rotation_translation(Q, V)
DP = dual_quaternion.from_rotation_translation(P, -V)
T4 = dual_quaternion.to_matrix(DQ)
KEYS = qe.from_axis_angle([0.0, 0.0, 1.0], [0.0, 0.5, 1.2, 2.0])
POINTS = skinning.cylinder_mesh(rings=3, segments=4)[0]
WEIGHTS = skinning.joint_weights(POINTS)
BONE_MATRICES = np.stack([np.eye(4), T4])
BONE_DQS = np.stack([dual_quaternion.IDENTITY, DQ])


class Call:
    """One valid call, ``function(**arguments)``; each argument is (kind, value).

    kind is one of "q" (quaternion), "v" (vector), "s" (scalar), "R" (rotation matrix),
    "M" (matrix), "dq" (dual quaternion), "p2" (screen point), "n" (a count, not fuzzed
    with floats) or "-" (not fuzzed: a name, a flag, a callable). ``scale_free`` names the
    arguments whose scale cannot change a correct answer (a quaternion as a rotation).
    ``batch`` is False where the arguments have fixed shapes (no broadcasting to test).
    ``operator``: the call is an operator (``*``, ``/``, …), whose operand of a type it does
    not take is a TypeError, as for Python's own operators: one that says what it takes, or
    Python's own "unsupported operand type(s)" for a type it knows nothing of.
    """

    def __init__(self, name, function, scale_free=(), batch=True, none_ok=(), aliases=None, operator=False, **arguments):
        self.name, self.function, self.arguments = name, function, arguments
        self.scale_free, self.batch, self.none_ok = set(scale_free), batch, set(none_ok)
        self.aliases = aliases or {}
        self.operator = operator

    def __call__(self, **replaced):
        values = {name: value for name, (_, value) in self.arguments.items()}
        values.update(replaced)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", qe.GimbalLockWarning)
            return self.function(**values)

    def __repr__(self):
        return self.name


def _camera(**kw):
    return lambda **a: getattr(qe.Camera(position=(0.0, 0.0, 5.0)), kw["method"])(**a)


def _ball(kind, method):
    def call(**a):
        ball = kind(center=(320, 240), radius=200)
        ball.push((330, 250), time_s=0.0)
        ball.move((350, 230), time_s=0.1)
        if method == "spin":
            ball.release((360, 220), time_s=0.2)
        return getattr(ball, method)(**a)

    return call


def _integrate_signal(q0, t):
    return kinematics.integrate_signal(q0, lambda s: np.array([0.1, 0.2, 0.3]) * (1 + s), t)


CALLS = [
    # algebra
    Call("algebra.multiply", algebra.multiply, p=("q", P), q=("q", Q)),
    Call("algebra.conjugate", algebra.conjugate, q=("q", Q)),
    Call("algebra.squared_norm", algebra.squared_norm, q=("q", Q)),
    Call("algebra.norm", algebra.norm, q=("q", Q)),
    Call("algebra.inverse", algebra.inverse, q=("q", Q)),
    Call("algebra.normalize", algebra.normalize, q=("q", Q)),
    Call("algebra.exp", algebra.exp, q=("q", Q)),
    Call("algebra.log", algebra.log, q=("q", Q)),
    Call("algebra.power", algebra.power, q=("q", Q), t=("s", 0.3)),
    Call("algebra.dot", algebra.dot, p=("q", P), q=("q", Q)),
    # rotation
    Call("rotation.from_axis_angle", rotation.from_axis_angle, scale_free="axis", axis=("v", V), angle=("s", 0.7)),
    Call("rotation.to_axis_angle", rotation.to_axis_angle, scale_free="q", q=("q", Q)),
    Call("rotation.rotate", rotation.rotate, scale_free="q", q=("q", Q), v=("v", V)),
    Call("rotation.to_matrix", rotation.to_matrix, scale_free="q", q=("q", Q)),
    Call("rotation.to_matrix_assuming_unit", rotation.to_matrix_assuming_unit, q=("q", Q)),
    Call("rotation.from_matrix", rotation.from_matrix, R=("R", R)),
    Call("rotation.angle_between", rotation.angle_between, scale_free="pq", p=("q", P), q=("q", Q)),
    Call("rotation.nearest_rotation", rotation.nearest_rotation, R=("M", M)),
    # euler
    Call("euler.from_euler", euler.from_euler, angles=("v", V), seq=("-", "ZYX")),
    Call("euler.to_euler", euler.to_euler, scale_free="q", q=("q", Q), seq=("-", "xzx")),
    Call("euler.euler_rate_jacobian", euler.euler_rate_jacobian, angles=("v", V), seq=("-", "XYZ")),
    Call("euler.parse_sequence", euler.parse_sequence, seq=("-", "zyx")),
    Call("euler.is_proper_euler", euler.is_proper_euler, seq=("-", "zxz")),
    # interpolate
    Call("interpolate.lerp", interpolate.lerp, q0=("q", P), q1=("q", Q), t=("s", 0.3)),
    Call("interpolate.nlerp", interpolate.nlerp, scale_free=("q0", "q1"), q0=("q", P), q1=("q", Q), t=("s", 0.3)),
    Call("interpolate.slerp", interpolate.slerp, scale_free=("q0", "q1"), q0=("q", P), q1=("q", Q), t=("s", 0.3)),
    Call("interpolate.slerp_by_powers", interpolate.slerp_by_powers, scale_free=("q0", "q1"), q0=("q", P), q1=("q", Q), t=("s", 0.3)),
    Call("interpolate.squad_control_points", interpolate.squad_control_points, batch=False, keys=("q", KEYS)),
    Call("interpolate.squad", interpolate.squad, batch=False, keys=("q", KEYS), t=("s", 1.3)),
    Call("interpolate.angular_speed", interpolate.angular_speed, batch=False, path=("q", KEYS), t=("s", np.arange(4.0))),
    # the value class
    Call("Quaternion", qe.Quaternion, batch=False, w=("s", 0.5), x=("s", 1.0), y=("s", -2.0), z=("s", 0.25)),
    Call("Quaternion.from_array", qe.Quaternion.from_array, batch=False, q=("q", Q)),
    Call("Quaternion.parse", qe.Quaternion.parse, text=("-", "1 + 2i - 3j + 0.5k")),
    Call("Quaternion.from_axis_angle", qe.Quaternion.from_axis_angle, batch=False, axis=("v", V), angle=("s", 0.7)),
    Call("Quaternion.from_matrix", qe.Quaternion.from_matrix, batch=False, R=("R", R)),
    Call("Quaternion.from_euler", qe.Quaternion.from_euler, batch=False, angles=("v", V), seq=("-", "xyz")),
    Call("Quaternion.rotate", lambda v: qe.Quaternion(*Q).rotate(v), v=("v", V)),
    Call("Quaternion.slerp", lambda other, t: qe.Quaternion(*P).slerp(other, t), batch=False, other=("q", Q), t=("s", 0.3)),
    Call("Quaternion.isclose", lambda other: qe.Quaternion(*P).isclose(other), batch=False, other=("q", Q)),
    Call("Quaternion.to_euler", lambda seq: qe.Quaternion(*P).to_euler(seq), seq=("-", "zyz")),
    # the value class's operators, with a real number (a Quaternion mixes with no array: a TypeError
    # that says so, as Python's own operators do for a type they do not take; see OPERATORS)
    Call("Quaternion + number", lambda number: qe.Quaternion(*P) + number, batch=False, operator=True, number=("s", 0.5)),
    Call("Quaternion - number", lambda number: qe.Quaternion(*P) - number, batch=False, operator=True, number=("s", 0.5)),
    Call("number - Quaternion", lambda number: number - qe.Quaternion(*P), batch=False, operator=True, number=("s", 0.5)),
    Call("Quaternion * number", lambda number: qe.Quaternion(*P) * number, batch=False, operator=True, number=("s", 2.0)),
    Call("number * Quaternion", lambda number: number * qe.Quaternion(*P), batch=False, operator=True, number=("s", 2.0)),
    Call("Quaternion / number", lambda number: qe.Quaternion(*P) / number, batch=False, operator=True, aliases={"number": ["zero"]}, number=("s", 2.0)),
    Call("number / Quaternion", lambda number: number / qe.Quaternion(*P), batch=False, operator=True, number=("s", 2.0)),
    Call("Quaternion * Quaternion", lambda q: qe.Quaternion(*P) * qe.Quaternion.from_array(q), batch=False, operator=True, q=("q", Q)),
    Call("Quaternion / Quaternion", lambda q: qe.Quaternion(*P) / qe.Quaternion.from_array(q), batch=False, aliases={"q": ["zero"]}, operator=True, q=("q", Q)),
    # transforms
    Call("Rotation2D", transforms.Rotation2D, batch=False, angle=("s", 0.4)),
    Call("Rotation2D.slerp", lambda t: transforms.Rotation2D(0.1).slerp(t, transforms.Rotation2D(2.0)), batch=False, t=("s", 0.3)),
    Call("AngleAxis", transforms.AngleAxis, batch=False, angle=("s", 0.4), axis=("v", V)),
    Call("AngleAxis.from_quaternion", transforms.AngleAxis.from_quaternion, batch=False, q=("q", Q)),
    Call("AngleAxis.from_matrix", transforms.AngleAxis.from_matrix, batch=False, R=("R", R)),
    Call("Translation", lambda vector: transforms.Translation(vector), batch=False, vector=("v", V)),
    Call("Scaling", lambda factors: transforms.Scaling(factors), batch=False, factors=("v", V)),
    Call("Transform", transforms.Transform, batch=False, none_ok=["matrix"], matrix=("M", M), dim=("-", 3)),
    Call("Transform.of", transforms.Transform.of, batch=False, thing=("M", M), dim=("-", 3)),
    Call("Transform.apply", lambda points: transforms.Transform(M, dim=3).apply(points), points=("v", V)),
    Call("Transform.apply_to_direction", lambda directions: transforms.Transform(M, dim=3).apply_to_direction(directions), directions=("v", V)),
    Call("Transform.apply_to_normal", lambda normals: transforms.Transform(M, dim=3).apply_to_normal(normals), normals=("v", V)),
    Call("Transform.translate", lambda vector: transforms.Transform(M, dim=3).translate(vector), batch=False, vector=("v", V)),
    Call("Transform.scale", lambda factors: transforms.Transform(M, dim=3).scale(factors), batch=False, factors=("v", V)),
    Call("Transform.pretranslate", lambda vector: transforms.Transform(M, dim=3).pretranslate(vector), batch=False, vector=("v", V)),
    Call("Transform.prescale", lambda factors: transforms.Transform(M, dim=3).prescale(factors), batch=False, factors=("v", V)),
    Call("Transform.rotate", lambda q: transforms.Transform(M, dim=3).rotate(qe.Quaternion.from_array(q)), batch=False, q=("q", Q)),
    Call("Transform.prerotate", lambda turn: transforms.Transform(M, dim=3).prerotate(turn), batch=False, turn=("R", R)),
    Call("Transform.shear", lambda sx, sy: transforms.Transform(np.eye(2), dim=2).shear(sx, sy), batch=False, sx=("s", 0.3), sy=("s", -0.2)),
    Call("Transform.preshear", lambda sx, sy: transforms.Transform(np.eye(2), dim=2).preshear(sx, sy), batch=False, sx=("s", 0.3), sy=("s", -0.2)),
    Call("Transform * points", lambda points: transforms.Transform(M, dim=3) * points, operator=True, points=("v", V)),
    Call("Translation * Translation", lambda vector: transforms.Translation(V) * transforms.Translation(vector), batch=False,
         aliases={"vector": ["Translation"]}, vector=("v", V)),
    Call("AngleAxis * points", lambda points: transforms.AngleAxis(0.4, V) * points, operator=True, points=("v", V)),
    Call("Transform.inverse", lambda matrix: transforms.Transform(matrix, dim=3).inverse(), batch=False, none_ok=["matrix"],
         aliases={"matrix": ["transform", "Transform"]}, matrix=("M", M)),
    Call("Transform.rotation", lambda matrix: transforms.Transform(matrix, dim=3).rotation(), batch=False, none_ok=["matrix"],
         aliases={"matrix": ["transform", "Transform"]}, matrix=("M", M)),
    # camera and trackballs
    Call("Camera", qe.Camera, batch=False, position=("v", V), orientation=("q", Q)),
    Call("Camera.rotate", _camera(method="rotate"), batch=False, q=("q", Q)),
    Call("Camera.yaw", _camera(method="yaw"), batch=False, angle=("s", 0.1)),
    Call("Camera.pitch", _camera(method="pitch"), batch=False, angle=("s", 0.1)),
    Call("Camera.roll", _camera(method="roll"), batch=False, angle=("s", 0.1)),
    Call("Camera.move", _camera(method="move"), batch=False, forward=("s", 0.5), right=("s", 0.1), up=("s", -0.2)),
    Call("Camera.look_at", _camera(method="look_at"), batch=False, eye=("v", V), target=("v", -V), up=("v", np.array([0.0, 1.0, 0.0]))),
    Call("Camera.project_segments", _camera(method="project_segments"), batch=False,
         segments=("v", np.array([[[1.0, 0, 0], [0, 1, 0]]])), near=("s", 0.1)),
    Call("ArcBall", trackball.ArcBall, batch=False, center=("p2", np.array([320.0, 240.0])), radius=("s", 200.0), initial=("q", Q)),
    Call("ArcBall.move", _ball(trackball.ArcBall, "move"), batch=False, none_ok=["time_s"], point=("p2", np.array([380.0, 200.0])), time_s=("s", 0.3)),
    Call("ArcBall.push", _ball(trackball.ArcBall, "push"), batch=False, none_ok=["time_s"], point=("p2", np.array([380.0, 200.0])), time_s=("s", 0.3)),
    Call("ArcBall.spin", _ball(trackball.ArcBall, "spin"), batch=False, dt=("s", 0.05)),
    Call("BellTrackball.move", _ball(trackball.BellTrackball, "move"), batch=False, point=("p2", np.array([380.0, 200.0]))),
    Call("NaiveTrackball.move", _ball(trackball.NaiveTrackball, "move"), batch=False, point=("p2", np.array([380.0, 200.0]))),
    # drift
    Call("drift.repeat_quaternion", drift.repeat_quaternion, batch=False, step=("q", Q), count=("n", 20), record_every=("n", 5)),
    Call("drift.repeat_matrix", drift.repeat_matrix, batch=False, step=("R", R), count=("n", 20), record_every=("n", 5)),
    Call("drift.orthogonality_error", drift.orthogonality_error, batch=False, R=("M", M)),
    Call("drift.gram_schmidt", drift.gram_schmidt, batch=False, R=("M", M)),
    Call("drift.naive_from_matrix", drift.naive_from_matrix, batch=False, R=("R", R)),
    Call("drift.half_turn_errors", drift.half_turn_errors, batch=False, angles_degrees=("s", np.array([90.0, 179.0])), axis=("v", V)),
    # kinematics
    Call("kinematics.from_rotation_vector", kinematics.from_rotation_vector, rotvec=("v", V)),
    Call("kinematics.to_rotation_vector", kinematics.to_rotation_vector, scale_free="q", q=("q", Q)),
    Call("kinematics.angular_velocity", kinematics.angular_velocity, scale_free=("q0", "q1"), q0=("q", P), q1=("q", Q), dt=("s", 0.1)),
    Call("kinematics.derivative", kinematics.derivative, q=("q", Q), omega=("v", V)),
    Call("kinematics.integrate", kinematics.integrate, q=("q", Q), omega=("v", V), dt=("s", 0.1)),
    Call("kinematics.integrate_signal", _integrate_signal, batch=False, q0=("q", Q), t=("s", np.linspace(0, 1, 5))),
    Call("kinematics.coning_motion", kinematics.coning_motion, t=("s", 0.4), half_angle=("s", 0.2), angular_frequency=("s", 3.0)),
    # stereographic
    Call("stereographic.project", stereographic.project, points=("q", Q)),
    Call("stereographic.unproject", stereographic.unproject, points=("v", V)),
    Call("stereographic.rotation_path", stereographic.rotation_path, axis=("v", V), angles=("s", 0.7)),
    Call("stereographic.great_circle", stereographic.great_circle, p=("q", P), q=("q", Q), angles=("s", 0.7)),
    Call("stereographic.circle_through", stereographic.circle_through, batch=False, a=("q", P), b=("q", Q),
         c=("q", qe.from_axis_angle([0, 1, 0], 2.5)), angles=("s", 0.7)),
    # belt
    Call("belt.ribbon_frames", belt.ribbon_frames, phi=("s", 4 * np.pi), s=("s", 0.4), untwist=("s", 0.5)),
    Call("belt.ribbon_centre_line", belt.ribbon_centre_line, s=("s", 0.4), untwist=("s", 0.5), length=("s", 2.0), bow=("s", 0.3)),
    Call("belt.ribbon_surface", belt.ribbon_surface, batch=False, frames=("q", KEYS), positions=("v", np.ones((4, 3))), width=("s", 0.1)),
    # dual quaternions
    Call("dual_quaternion.from_rotation_translation", dual_quaternion.from_rotation_translation, q=("q", Q), t=("v", V)),
    Call("dual_quaternion.to_rotation_translation", dual_quaternion.to_rotation_translation, dq=("dq", DQ)),
    Call("dual_quaternion.from_matrix", dual_quaternion.from_matrix, T=("M", T4)),
    Call("dual_quaternion.to_matrix", dual_quaternion.to_matrix, dq=("dq", DQ)),
    Call("dual_quaternion.multiply", dual_quaternion.multiply, a=("dq", DQ), b=("dq", DP)),
    Call("dual_quaternion.conjugate", dual_quaternion.conjugate, dq=("dq", DQ)),
    Call("dual_quaternion.dual_conjugate", dual_quaternion.dual_conjugate, dq=("dq", DQ)),
    Call("dual_quaternion.combined_conjugate", dual_quaternion.combined_conjugate, dq=("dq", DQ)),
    Call("dual_quaternion.norm", dual_quaternion.norm, dq=("dq", DQ)),
    Call("dual_quaternion.normalize", dual_quaternion.normalize, dq=("dq", DQ)),
    Call("dual_quaternion.is_unit", dual_quaternion.is_unit, dq=("dq", DQ)),
    Call("dual_quaternion.transform_point", dual_quaternion.transform_point, dq=("dq", DQ), p=("v", V)),
    Call("dual_quaternion.screw_parameters", dual_quaternion.screw_parameters, dq=("dq", DQ)),
    Call("dual_quaternion.from_screw_parameters", dual_quaternion.from_screw_parameters,
         axis=("v", np.array([0.0, 0.6, 0.8])), moment=("v", np.array([1.0, 0.0, 0.0])), angle=("s", 0.7), displacement=("s", 0.2)),
    Call("dual_quaternion.power", dual_quaternion.power, dq=("dq", DQ), t=("s", 0.3)),
    Call("dual_quaternion.sclerp", dual_quaternion.sclerp, a=("dq", DQ), b=("dq", DP), t=("s", 0.3)),
    Call("dual_quaternion.blend", dual_quaternion.blend, batch=False, aliases={"weights": ["weighted"]}, dqs=("dq", np.stack([DQ, DP])), weights=("s", np.array([0.3, 0.7]))),
    # skinning
    Call("skinning.cylinder_mesh", skinning.cylinder_mesh, batch=False, length=("s", 2.0), radius=("s", 0.25), rings=("n", 3), segments=("n", 4)),
    Call("skinning.joint_weights", skinning.joint_weights, batch=False, points=("v", POINTS), joint_x=("s", 1.0), width=("s", 0.5)),
    Call("skinning.linear_blend_skinning", skinning.linear_blend_skinning, batch=False, points=("v", POINTS), weights=("s", WEIGHTS), matrices=("M", BONE_MATRICES)),
    Call("skinning.dual_quaternion_skinning", skinning.dual_quaternion_skinning, batch=False, points=("v", POINTS), weights=("s", WEIGHTS), dqs=("dq", BONE_DQS)),
    Call("skinning.twisted_bones", skinning.twisted_bones, batch=False, angle=("s", 0.7), joint_x=("s", 1.0)),
    Call("skinning.bent_bones", skinning.bent_bones, batch=False, angle=("s", 0.7), joint_x=("s", 1.0)),
    Call("skinning.cross_section_radius", skinning.cross_section_radius, batch=False, points_deformed=("v", POINTS), original_points=("v", POINTS), at_x=("s", 1.0)),
    # statistics
    Call("statistics.angle_distance", statistics.angle_distance, scale_free="pq", p=("q", P), q=("q", Q)),
    Call("statistics.chordal_distance", statistics.chordal_distance, scale_free="pq", p=("q", P), q=("q", Q)),
    Call("statistics.matrix_distance", statistics.matrix_distance, scale_free="pq", p=("q", P), q=("q", Q)),
    Call("statistics.naive_mean", statistics.naive_mean, batch=False, none_ok=["weights"], qs=("q", KEYS), weights=("s", np.array([1.0, 2, 3, 4]))),
    Call("statistics.markley_mean", statistics.markley_mean, batch=False, none_ok=["weights"], qs=("q", KEYS), weights=("s", np.array([1.0, 2, 3, 4]))),
    Call("statistics.geodesic_mean", statistics.geodesic_mean, batch=False, none_ok=["weights"], qs=("q", KEYS), weights=("s", np.array([1.0, 2, 3, 4]))),
    Call("statistics.random_rotations", statistics.random_rotations, batch=False, n=("n", 5), rng=("-", 3)),
    Call("statistics.rotation_angle_density", statistics.rotation_angle_density, theta=("s", 1.2)),
    # directions
    Call("directions.shortest_arc", directions.shortest_arc, u=("v", V), v=("v", -V[::-1])),
    Call("directions.swing_twist", directions.swing_twist, q=("q", Q), axis=("v", V)),
    Call("directions.twist_angle", directions.twist_angle, q=("q", Q), axis=("v", V)),
    # the validators themselves
    Call("validation.check_quaternion", validation.check_quaternion, q=("q", Q)),
    Call("validation.check_vector", validation.check_vector, v=("v", V)),
    Call("validation.check_angles", validation.check_angles, angle=("s", 0.3)),
    Call("validation.check_rotation_matrix", validation.check_rotation_matrix, R=("R", R)),
    Call("validation.check_matrix", validation.check_matrix, A=("M", M)),
]

#: Plumbing, or not a function of numbers: covered by their own tests, not fuzzed here.
NOT_FUZZED = {
    "arrays",  # the formulas' own helpers (unstack, stack, sqrt, …), not a boundary
    "validation.Kind", "validation.Components", "validation.Scalars", "validation.Matrices",
    "validation.validated", "validation.is_symbolic", "validation.leading_shapes",
    "validation.check_broadcast", "validation.check_one_of", "validation.read_exactly", "validation.call_back",
    "euler.GimbalLockWarning",
    "statistics.ConvergenceWarning",
    # the probes take a black box of another library's functions, not numbers; the
    # fingerprints are tables of strings. Their contract (misspelt names and choices,
    # non-boxes, a box's operation that raises or answers what is not numbers) is
    # tested in test_conventions.py, "the contract"
    "conventions",
}

#: Functions whose documented answer is not finite for some finite input.
DOCUMENTED_NON_FINITE = {
    "drift.naive_from_matrix",  # the broken textbook formula: inf or nan at 180° is its lesson
    "stereographic.project",  # -1 projects to inf, the point at infinity
    "drift.half_turn_errors",  # the naive formula's error at exactly 180°
}

SPECIAL = [np.nan, np.inf, -np.inf]
SCALES = [0.0, 1e200, -1e200, 1e-200, 1e-310, 5e-324]
WRONG_SHAPES = {
    "q": [(3,), (5,), ()],
    "dq": [(4,), (7,), ()],
    "v": [(2,), (4,), ()],
    "p2": [(3,), ()],
    "R": [(3, 4), (2, 2), (3,)],
    "M": [(3, 4), (5,)],
    "s": [],
    "n": [],
}
WRONG_DTYPES = ["a string", 1 + 2j, None, [[1.0, 2.0], [3.0]], object()]


def _names(message, name):
    return re.search(rf"(?<![A-Za-z_]){re.escape(name)}(?![A-Za-z_])", message) is not None


def _finite(result):
    """True when every number in the result is finite (arrays, tuples, the classes' values)."""
    if result is None or isinstance(result, (str, bool, np.bool_)):
        return True
    if isinstance(result, (tuple, list)):
        return all(_finite(r) for r in result)
    if isinstance(result, qe.Quaternion):
        return _finite(result.components)
    if isinstance(result, qe.Camera):
        return _finite(result.position) and _finite(result.orientation)
    if isinstance(result, trackball._Ball):
        return _finite(result.rotation)
    if hasattr(result, "matrix") and callable(result.matrix):
        try:
            return _finite(result.matrix())
        except ValueError:  # a uniform Scaling has no dimension of its own
            return _finite(result.factors)
    array = np.asarray(result)
    if array.dtype == object:
        return True
    return bool(np.all(np.isfinite(array)))


def outcome(call, argument, **replaced):
    """Call with ``replaced`` arguments: None for a ValueError naming ``argument``, else the result."""
    try:
        result = call(**replaced)
    except ValueError as error:
        message = str(error)
        assert any(_names(message, n) for n in (argument, *call.aliases.get(argument, ()))), (
            f"{call}: the ValueError does not name {argument!r}: {message}"
        )
        assert error.__suppress_context__ or error.__context__ is None, f"{call}: a chained traceback for {argument}"
        return None
    except TypeError as error:
        # an operator says what it takes ("can't use * between …"); for a type it knows nothing of it
        # returns NotImplemented, so that the other operand may answer, and Python says so itself
        if not (call.operator and str(error).startswith(("can't use", "unsupported operand type(s)"))):
            pytest.fail(f"{call}({argument}=...) raised TypeError, not ValueError: {error}")
        return None
    except Exception as error:  # noqa: BLE001  (exactly what must not happen)
        pytest.fail(f"{call}({argument}=...) raised {type(error).__name__}, not ValueError: {error}")
    if call.name not in DOCUMENTED_NON_FINITE:
        assert _finite(result), f"{call}: a non-finite answer for {argument}: {result!r}"
    return result


def _batch(value, n=5):
    return np.stack([np.asarray(value, dtype=float)] * n)


def _poisoned(value, special, at):
    array = np.array(value, dtype=float)
    array.flat[at % array.size] = special
    return array


def _fuzzed(call):
    return [(name, kind, value) for name, (kind, value) in call.arguments.items() if kind != "-"]


@pytest.mark.parametrize("call", CALLS, ids=repr)
def test_valid_call_gives_a_finite_answer(call):
    assert _finite(call()) or call.name in DOCUMENTED_NON_FINITE


@pytest.mark.parametrize("call", CALLS, ids=repr)
def test_nan_and_inf_are_refused_by_name_or_answered_finitely(call):
    for name, kind, value in _fuzzed(call):
        if kind == "n":
            continue
        for special in SPECIAL:
            for at in (0, 1, -1):
                outcome(call, name, **{name: _poisoned(value, special, at)})
                if call.batch:
                    batch = _batch(value)
                    batch[2] = _poisoned(value, special, at)
                    outcome(call, name, **{name: batch})


@pytest.mark.parametrize("call", CALLS, ids=repr)
def test_extreme_scales_are_refused_by_name_or_answered_correctly(call):
    expected = call()
    for name, kind, value in _fuzzed(call):
        if kind in ("n", "R"):
            continue
        for scale in SCALES:
            result = outcome(call, name, **{name: np.asarray(value, dtype=float) * scale})
            exact = np.array_equal(np.asarray(value, dtype=float) * scale / scale, value) if scale else False
            if result is not None and name in call.scale_free and exact:  # (a subnormal scale rounds q itself)
                assert np.allclose(np.asarray(result, dtype=float), np.asarray(expected, dtype=float)), (
                    f"{call}: scaling {name} by {scale:g} changed the answer"
                )


@pytest.mark.parametrize("call", CALLS, ids=repr)
def test_wrong_shapes_and_dtypes_are_refused_by_name(call):
    for name, kind, _value in _fuzzed(call):
        for shape in WRONG_SHAPES[kind]:
            outcome(call, name, **{name: np.full(shape, 0.5)})
        for wrong in WRONG_DTYPES:
            if wrong is None and name in call.none_ok:
                continue
            assert outcome(call, name, **{name: wrong}) is None or kind == "-", f"{call} accepted {wrong!r} as {name}"


@pytest.mark.parametrize("call", [c for c in CALLS if c.batch and len(_fuzzed(c)) > 1], ids=repr)
def test_batches_that_do_not_broadcast_are_refused_by_name(call):
    (first, _, first_value), (second, _, second_value) = _fuzzed(call)[:2]
    replaced = {first: _batch(first_value, 3), second: _batch(second_value, 5)}
    for name in (first, second):
        assert outcome(call, name, **replaced) is None


# --- hypothesis: any floats at all, in any argument ------------------------------------------

any_float = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True),
    st.sampled_from([0.0, -0.0, 1e200, -1e200, 1e-200, 5e-324, 1e-310, np.nan, np.inf]),
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_any_floats_in_any_argument_give_a_named_error_or_a_finite_answer(data):
    call = data.draw(st.sampled_from([c for c in CALLS if any(k not in "-n" for _, k, _ in _fuzzed(c))]), label="call")
    name, kind, value = data.draw(st.sampled_from([a for a in _fuzzed(call) if a[1] not in "-n"]), label="argument")
    shape = np.shape(value)
    entries = data.draw(st.lists(any_float, min_size=int(np.prod(shape)), max_size=int(np.prod(shape))), label="entries")
    outcome(call, name, **{name: np.array(entries, dtype=float).reshape(shape)})


# --- the table covers the library -------------------------------------------------------------


def _public_functions():
    """Every public function and class of the library's modules, and the classes' public methods."""
    found = set()
    for module_info in pkgutil.iter_modules(qe.__path__):
        if module_info.name.startswith("_") or module_info.name == "course":
            continue
        module = importlib.import_module(f"quatedu.{module_info.name}")
        for name, thing in vars(module).items():
            if name.startswith("_") or getattr(thing, "__module__", None) != module.__name__:
                continue
            if inspect.isfunction(thing):
                found.add(f"{module_info.name}.{name}")
            elif inspect.isclass(thing):
                found.add(f"{module_info.name}.{name}")
    return found


COVERED_ELSEWHERE = {
    # methods without numeric arguments, or thin delegations to a fuzzed function
    "quaternion.Quaternion": "Quaternion",
    "transforms.Rotation2D": "Rotation2D",
    "transforms.AngleAxis": "AngleAxis",
    "transforms.Translation": "Translation",
    "transforms.Scaling": "Scaling",
    "transforms.Transform": "Transform",
    "camera.Camera": "Camera",
    "trackball.ArcBall": "ArcBall",
    "trackball.BellTrackball": "BellTrackball.move",
    "trackball.NaiveTrackball": "NaiveTrackball.move",
}


def test_every_public_function_is_fuzzed():
    fuzzed = {call.name for call in CALLS}
    missing = []
    for name in sorted(_public_functions()):
        module = name.split(".")[0]
        if module in NOT_FUZZED or name in NOT_FUZZED:
            continue
        if COVERED_ELSEWHERE.get(name, name) not in fuzzed:
            missing.append(name)
    assert not missing, f"public functions with no entry in CALLS: {missing}"


# --- the cases of the issue, by name -----------------------------------------------------------


@pytest.mark.parametrize(
    "call",
    [
        lambda: qe.inverse([np.nan, 0, 0, 1]),
        lambda: qe.multiply([np.nan, 0, 0, 1], [1, 0, 0, 0]),
        lambda: qe.rotate([np.nan, 0, 0, 1], [1, 0, 0]),
        lambda: qe.to_matrix([np.nan, 0, 0, 1]),
        lambda: qe.to_euler([np.nan, 0, 0, 1], "xyz"),
        lambda: qe.log([np.nan, 0, 0, 1]),
        lambda: qe.from_euler([np.nan, 0, 0], "xyz"),
        lambda: qe.from_axis_angle([np.nan, 0, 0], 1),
        lambda: qe.slerp([1, 0, 0, 0], [0, 1, 0, 0], np.nan),
        lambda: qe.exp([np.inf, 0, 0, 0]),
    ],
)
def test_nan_and_inf_no_longer_come_out_as_nan(call):
    with pytest.raises(ValueError, match="non-finite"):
        call()


@pytest.mark.parametrize("function", [qe.rotate, qe.to_matrix, qe.inverse, qe.normalize])
def test_a_zero_quaternion_is_one_error_not_two_chained(function):
    arguments = ([0, 0, 0, 0], [1, 0, 0]) if function is qe.rotate else ([0, 0, 0, 0],)
    with pytest.raises(ValueError, match="zero quaternion") as caught:
        function(*arguments)
    assert caught.value.__context__ is None or caught.value.__suppress_context__


def test_overflow_from_finite_input_is_a_value_error_that_names_the_arguments():
    big = [1e200, 1e200, 0, 0]
    with pytest.raises(ValueError, match=r"p holds 1e\+200, too large .* q holds 1e\+200") as caught:
        qe.multiply(big, big)
    assert caught.value.__suppress_context__


def test_a_float32_input_is_kept_and_checked_in_float32():
    q32 = Q.astype(np.float32)
    assert qe.multiply(q32, q32).dtype == np.float32
    assert qe.to_matrix(q32).dtype == np.float32
    with pytest.raises(ValueError, match="underflows float32"):
        qe.to_matrix(q32 * np.float32(1e-25))  # |q|^2 = 1e-50: not a float32
    assert np.allclose(qe.to_matrix(Q * 1e-25), R)  # ... but fine in float64


def test_nearest_rotation_takes_a_stack_of_matrices(rng):
    stack = rng.normal(size=(2, 3, 3))
    nearest = qe.nearest_rotation(stack)
    assert nearest.shape == (2, 3, 3)
    for one, many in zip(stack, nearest):
        assert np.allclose(qe.nearest_rotation(one), many)
        assert np.allclose(many @ many.T, np.eye(3)) and np.linalg.det(many) > 0


# --- symbolic input, decided per function -------------------------------------------------------

theta, a, b, c, d = sp.symbols("theta a b c d", real=True)
SYMBOLIC_Q = np.array([a, b, c, d], dtype=object)

ACCEPTS_SYMBOLS = {
    "multiply": lambda: qe.multiply(SYMBOLIC_Q, [0, 1, 0, 0]),
    "conjugate": lambda: qe.conjugate(SYMBOLIC_Q),
    "squared_norm": lambda: qe.squared_norm(SYMBOLIC_Q),
    "norm": lambda: qe.norm(SYMBOLIC_Q),
    "inverse": lambda: qe.inverse(SYMBOLIC_Q),
    "normalize": lambda: qe.normalize(SYMBOLIC_Q),
    "dot": lambda: qe.dot(SYMBOLIC_Q, SYMBOLIC_Q),
    "from_axis_angle": lambda: qe.from_axis_angle([0, 0, 1], theta),
    "rotate": lambda: qe.rotate(SYMBOLIC_Q, [1, 0, 0]),
    "to_matrix": lambda: qe.to_matrix(SYMBOLIC_Q),
    "to_matrix_assuming_unit": lambda: qe.to_matrix_assuming_unit(SYMBOLIC_Q),
    "from_euler": lambda: qe.from_euler([theta, 0, 0], "xyz"),
    "lerp": lambda: qe.lerp(SYMBOLIC_Q, [1, 0, 0, 0], theta),
    "from_rotation_vector": lambda: qe.from_rotation_vector([0, 0, theta]),
}

NUMERIC_ONLY = {
    "exp": lambda: qe.exp(SYMBOLIC_Q),
    "log": lambda: qe.log(SYMBOLIC_Q),
    "power": lambda: qe.power(SYMBOLIC_Q, 0.5),
    "to_axis_angle": lambda: qe.to_axis_angle(SYMBOLIC_Q),
    "angle_between": lambda: qe.angle_between(SYMBOLIC_Q, [1, 0, 0, 0]),
    "to_euler": lambda: qe.to_euler(SYMBOLIC_Q, "xyz"),
    "from_matrix": lambda: qe.from_matrix(sp.Matrix(3, 3, lambda i, j: theta if i == j else 0).tolist()),
    "nearest_rotation": lambda: qe.nearest_rotation([[theta, 0, 0], [0, 1, 0], [0, 0, 1]]),
    "euler_rate_jacobian": lambda: qe.euler_rate_jacobian([theta, 0, 0], "xyz"),
    "nlerp": lambda: qe.nlerp(SYMBOLIC_Q, [1, 0, 0, 0], 0.5),
    "slerp": lambda: qe.slerp(SYMBOLIC_Q, [1, 0, 0, 0], 0.5),
    "slerp_by_powers": lambda: qe.slerp_by_powers(SYMBOLIC_Q, [1, 0, 0, 0], 0.5),
    "squad_control_points": lambda: qe.squad_control_points(np.stack([SYMBOLIC_Q] * 3)),
    "squad": lambda: qe.squad(np.stack([SYMBOLIC_Q] * 3), 0.5),
    "angular_speed": lambda: qe.angular_speed(np.stack([SYMBOLIC_Q] * 3), [0, 1, 2]),
    "to_rotation_vector": lambda: qe.to_rotation_vector(SYMBOLIC_Q),
    "angular_velocity": lambda: qe.angular_velocity(SYMBOLIC_Q, [1, 0, 0, 0], 0.1),
}


def test_every_exported_function_decides_about_symbols():
    exported = {name for name in qe.__all__ if inspect.isfunction(getattr(qe, name)) and not name.startswith("check_")}
    exported -= {"is_proper_euler"}  # takes a name, not numbers
    assert exported == set(ACCEPTS_SYMBOLS) | set(NUMERIC_ONLY)


@pytest.mark.parametrize("name", sorted(ACCEPTS_SYMBOLS))
def test_functions_that_accept_symbols_compute_with_them(name):
    result = ACCEPTS_SYMBOLS[name]()
    assert np.asarray(result).dtype == object or isinstance(result, sp.Basic)
    assert "symbols are welcome" in getattr(qe, name).__doc__.lower() or name in {
        "multiply", "conjugate", "squared_norm", "norm", "inverse", "normalize", "dot", "rotate", "to_matrix",
        "from_rotation_vector",
    }


def test_symbolic_results_are_the_formulas():
    assert sp.simplify(qe.to_matrix(qe.from_axis_angle([0, 0, 1], theta))[0, 0] - sp.cos(theta)) == 0
    assert sp.simplify(qe.multiply(SYMBOLIC_Q, qe.inverse(SYMBOLIC_Q))[0] - 1) == 0
    assert sp.simplify(qe.norm(qe.normalize(SYMBOLIC_Q)) - 1) == 0


@pytest.mark.parametrize("name", sorted(NUMERIC_ONLY))
def test_numeric_only_functions_say_so_in_their_error_and_docstring(name):
    # kinematics words it its own way: "must hold numbers here: this function needs a numeric answer"
    with pytest.raises(ValueError, match="numeric only|must hold numbers"):
        NUMERIC_ONLY[name]()
    doc = " ".join(getattr(qe, name).__doc__.lower().split())
    assert re.search("numeric only|numbers only|numeric answer|numbers:|symbols? .{0,40}refused", doc), doc[:300]


def test_sympy_numbers_are_numbers_to_a_numeric_function():
    assert np.allclose(qe.exp([0, 0, 0, sp.pi / 4]), qe.exp([0, 0, 0, np.pi / 4]))


# --- the formula in sight -------------------------------------------------------------------------


@pytest.mark.parametrize(
    "function, formula",
    [
        (qe.multiply, "pw * qw - px * qx - py * qy - pz * qz"),
        (qe.rotate, "scale = 2 / (w * w + x * x + y * y + z * z)"),
        (qe.to_matrix, "stack_matrix("),
        (qe.from_matrix, "trace = r00 + r11 + r22"),
        (qe.slerp, "np.cos(t * angle) * q0 + np.sin(t * angle) * p"),
        (qe.nlerp, "chord = (1 - t) * q0 + t * q1"),
        (qe.to_euler, "middle = 2 * np.arctan2(np.sqrt(c * c + d * d), np.sqrt(a * a + b * b))"),
        (qe.from_axis_angle, "half = angle / 2"),
    ],
)
def test_reading_a_function_with_double_question_marks_shows_its_formula(function, formula):
    source = inspect.getsource(function)  # what IPython's ?? shows
    assert formula in source and "@validated(" in source


# --- parsers and printers ---------------------------------------------------------------------------

components = st.floats(allow_nan=False, allow_infinity=False, width=64)


@given(st.tuples(components, components, components, components))
def test_a_quaternion_printed_reads_back_as_the_same_quaternion(values):
    q = qe.Quaternion(*values)
    assert qe.Quaternion.parse(repr(q)) == q


@given(st.tuples(*[st.integers(-9, 9)] * 4), st.sampled_from(["{} + {}i + {}j + {}k", "{}+{}*i+{}*j+{}*k", " {} +{} i+ {} j +{}k "]))
def test_quaternions_written_by_hand_are_read(values, template):
    text = template.format(*values).replace("+-", "-").replace("+ -", "- ")
    assert qe.Quaternion.parse(text) == qe.Quaternion(*values)


@pytest.mark.parametrize("text", ["", " ", "1 2", "ii", "2i3", ".", "1++2i", "i2", "1 + 2x", "--1", "1 +", "k j", "1e", "e5", "nan", "inf"])
def test_malformed_strings_are_refused(text):
    with pytest.raises(ValueError, match="could not read"):
        qe.Quaternion.parse(text)


@given(st.text(alphabet="0123456789.eijk+-* x", max_size=12))
def test_any_string_is_read_or_refused_with_a_value_error(text):
    try:
        q = qe.Quaternion.parse(text)
    except ValueError as error:
        assert "could not read" in str(error)
    else:
        assert np.all(np.isfinite(q.components))
        assert qe.Quaternion.parse(repr(q)) == q


# --- relative tolerances ---------------------------------------------------------------------------


@given(st.floats(-12, 12), st.floats(-12, 12), st.floats(-12, 12))
def test_a_transform_is_singular_by_its_conditioning_not_its_determinant(e1, e2, e3):
    factors = 10.0 ** np.array([e1, e2, e3])
    transform = transforms.Transform(np.diag(factors), dim=3)
    if factors.min() > 1e-11 * factors.max():  # well conditioned, however small det is
        assert np.allclose(transform.inverse().linear() * factors, np.eye(3))
    elif factors.min() < 1e-13 * factors.max():
        with pytest.raises(ValueError, match="singular"):
            transform.inverse()


@given(st.floats(-100, 100))
def test_a_rotation_matrix_is_judged_the_same_at_every_scale_of_its_quaternion(exponent):
    q = Q * 10.0**exponent
    assert np.allclose(qe.from_matrix(qe.to_matrix(q)), Q)


def test_drift_below_the_orthogonality_tolerance_is_accepted_and_above_it_refused():
    drifted = R * (1 + 1e-9)
    assert np.allclose(qe.from_matrix(drifted), Q)
    with pytest.raises(ValueError, match="not a rotation"):
        qe.from_matrix(R * (1 + 1e-5))


def test_a_call_on_one_thread_keeps_its_checks_while_another_thread_is_inside_the_library():
    """The boundary is per thread: a demo's render thread inside a validated call does not
    turn the kernel's call into an inner one, which would skip its checks (a zero row
    normalised to NaN with a RuntimeWarning, instead of the promised ValueError)."""
    import threading

    from quatedu.validation import validated

    entered, release = threading.Event(), threading.Event()

    @validated()
    def busy():
        entered.set()
        release.wait(10)

    worker = threading.Thread(target=busy)
    worker.start()
    try:
        assert entered.wait(10)
        with pytest.raises(ValueError, match="zero"):
            qe.normalize(np.array([[1.0, 0, 0, 0], [0.0, 0, 0, 0]]))
    finally:
        release.set()
        worker.join()


def test_an_error_a_function_finds_itself_reaches_the_caller_as_it_was_raised():
    """Messages are composed where the error is found: the boundary passes its own on untouched."""
    from quatedu.validation import validated

    raised = ValueError("t must lie in [0, 1]; got 2")

    @validated()
    def own(t):
        raise raised

    with pytest.raises(ValueError) as caught:
        own(2)
    assert caught.value is raised and str(caught.value) == "t must lie in [0, 1]; got 2"


def test_an_error_an_inner_call_finds_is_told_with_the_callers_own_arguments():
    """An inner call names its own parameters, which the caller never wrote: the caller's
    arguments are named instead, the culprit first, then the inner message after "in …"."""
    from quatedu.validation import validated

    @validated()
    def spin(angle, times):
        return qe.from_axis_angle([0, 0, 1], angle * times)

    with pytest.raises(ValueError) as caught:
        spin(1e200, 1e200)
    message = str(caught.value)
    assert message.startswith("angle holds 1e+200, too large") and "times holds 1e+200" in message
    assert "(in test_an_error_an_inner_call_finds_is_told_with_the_callers_own_arguments.<locals>.spin: " in message

    @validated()
    def pair(a, b):
        return qe.multiply(a, b)

    with pytest.raises(ValueError) as caught:  # nothing looks wrong with either: their shapes are told
        pair(np.ones((2, 4)), np.ones((3, 4)))
    assert str(caught.value).endswith("where a of shape (2, 4), b of shape (3, 4))")


def test_an_inner_call_handed_the_callers_own_arguments_speaks_in_the_callers_terms_already():
    """A subclass's method calling its base's, a function handing its argument on: the inner
    message names the caller's arguments, by the caller's names, and reaches the caller as it is."""
    with pytest.raises(ValueError) as caught:
        trackball.ArcBall(center=(0, 0), radius=-1)  # ArcBall.__init__ hands radius to _Ball.__init__
    assert str(caught.value) == "the radius must be a positive (finite) number of pixels; got -1"
    with pytest.raises(ValueError) as caught:
        dual_quaternion.to_rotation_translation([0, 0, 0, 0, 1, 0, 0, 0])  # hands dq to normalize(dq)
    assert str(caught.value).startswith("dq has a zero real part") and "(in " not in str(caught.value)
    with pytest.raises(ValueError) as caught:  # sclerp's a is normalize's dq: another name, told from sclerp's side
        dual_quaternion.sclerp([0, 0, 0, 0, 1, 0, 0, 0], dual_quaternion.IDENTITY, 0.5)
    assert "(in sclerp, where a of shape (8,)" in str(caught.value)
    with pytest.raises(ValueError) as caught:  # a zero t is an ordinary value: not blamed for a's real part
        dual_quaternion.sclerp([0, 0, 0, 0, 1, 0, 0, 0], dual_quaternion.IDENTITY, 0.0)
    assert not str(caught.value).startswith("t is zero") and "t of shape ()" in str(caught.value)


def test_no_message_is_rewritten_by_pattern():
    import quatedu.validation as validation

    assert "re" not in vars(validation) and "import re" not in inspect.getsource(validation)


@pytest.mark.parametrize("law", [
    pytest.param(test_extreme_scales_are_refused_by_name_or_answered_correctly, id="scales"),  # zero and overflow: the boundary's own checks
    pytest.param(test_nan_and_inf_are_refused_by_name_or_answered_finitely, id="nan-inf", marks=pytest.mark.slow),
])
def test_the_fuzz_cases_hold_from_two_threads_at_once(law):
    """Every NaN, inf, zero, huge and tiny case of the table, run from two threads together: each call
    is still refused by name or answered as alone (the boundary of one thread is not the other's: a
    zero quaternion normalised while the other thread is inside a call is still a ValueError)."""
    import sys
    import threading

    start, failures = threading.Barrier(2), []

    def fuzz_everything():
        start.wait()
        for call in CALLS:
            try:
                law(call)
            except BaseException as failure:  # noqa: BLE001  (pytest.fail is a BaseException: collect it)
                failures.append(f"{call}: {type(failure).__name__}: {failure}")

    threads = [threading.Thread(target=fuzz_everything) for _ in range(2)]
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-5)  # switch threads often, so that each is often inside a call when the other enters one
    try:
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
    finally:
        sys.setswitchinterval(interval)
    assert not failures, "\n".join(failures[:5])


# --- a user's callback keeps its own error ------------------------------------------------------


def _through_integrate_signal(callback):
    return kinematics.integrate_signal(Q, lambda s: callback(), np.linspace(0, 1, 5))


def _through_a_box(callback):
    from quatedu import conventions

    def apply(q, v):
        callback()
        return qe.rotate(q, v)

    box = conventions.BlackBox("box", from_array=np.asarray, apply=apply)
    return conventions.fingerprint(box)


#: Every public function that calls a function the caller gives, and a call that routes ``callback()`` into it.
CALLBACK_TAKERS = {
    "kinematics.integrate_signal": _through_integrate_signal,
    "conventions.BlackBox": _through_a_box,  # every probe and fingerprint calls its operations
}


def test_every_function_that_takes_a_callback_is_in_the_table():
    takers = set()
    for name in _public_functions():
        module_name, _, attribute = name.partition(".")
        thing = getattr(importlib.import_module(f"quatedu.{module_name}"), attribute.split(".")[0])
        if "callable(" in inspect.getsource(thing):
            takers.add(name)
    assert takers == set(CALLBACK_TAKERS)


def _raise(error):
    raise error


CALLBACK_ERRORS = {
    "KeyError": lambda: KeyError("w"),
    "its own ValueError": lambda: ValueError("mine"),
    "ZeroDivisionError": ZeroDivisionError,  # not a floating-point error of the library's
    "AttributeError": lambda: AttributeError("'list' object has no attribute 'w'"),
}


@pytest.mark.parametrize("error", CALLBACK_ERRORS, ids=str)
@pytest.mark.parametrize("taker", CALLBACK_TAKERS, ids=str)
def test_an_error_the_callers_own_function_raises_reaches_the_caller_unchanged(taker, error):
    raised = CALLBACK_ERRORS[error]()
    with pytest.raises(type(raised)) as caught:
        CALLBACK_TAKERS[taker](lambda: _raise(raised))
    assert caught.value is raised and str(caught.value) == str(raised)  # not rewritten into the library's terms
    assert not caught.value.__suppress_context__


@pytest.mark.parametrize("taker", CALLBACK_TAKERS, ids=str)
def test_a_library_error_inside_a_callback_is_told_in_the_callbacks_terms(taker):
    """The callback's own call of the library is a boundary of its own: its message names that call's
    arguments, never the outer function's ("(in integrate_signal, where q0 of shape …)")."""
    with pytest.raises(ValueError) as caught:
        CALLBACK_TAKERS[taker](lambda: qe.normalize([0.0, 0, 0, 0]))
    assert str(caught.value).startswith("q is the zero quaternion") and " (in " not in str(caught.value)


def test_a_callback_runs_under_the_callers_floating_point_settings():
    """Inside the boundary numpy raises on overflow and 0/0; the caller's function is the caller's code:
    its 1/0 is inf where the caller lets numpy say inf, and the library then refuses that ω by name, and
    a FloatingPointError where the caller asks numpy to raise, which reaches the caller as it is."""

    def infinite_rate(s):
        return np.array([1.0, 0, 0]) / np.array([0.0, 1, 1])

    with np.errstate(divide="ignore"), pytest.raises(ValueError, match=r"omega_of_t\(0.5\) must be finite"):
        kinematics.integrate_signal(Q, infinite_rate, [0.0, 1.0])  # the exponential step reads ω at the midpoint
    with np.errstate(divide="raise"), pytest.raises(FloatingPointError, match="divide by zero"):
        kinematics.integrate_signal(Q, infinite_rate, [0.0, 1.0])


# --- float32 in, float32 out ------------------------------------------------------------------------


def _float_parts(result):
    """Every floating-point part of a result (arrays, tuples, numpy scalars; a Python float is float64)."""
    if type(result) is float:
        return [np.float64(result)]
    if isinstance(result, (tuple, list)):
        return [part for piece in result for part in _float_parts(piece)]
    array = np.asarray(result)
    return [array] if array.dtype.kind == "f" else []


def _holds_float64(call):
    """The calls whose result is held by a value class, or computed at a precision of its own (see the promise)."""
    value_class = call.name[0].isupper() or call.name.startswith("number ")
    return value_class or call.name in ("drift.repeat_quaternion", "drift.repeat_matrix")


@pytest.mark.parametrize("call", [c for c in CALLS if not _holds_float64(c) and any(k not in "-n" for _, k, _ in _fuzzed(c))], ids=repr)
def test_float32_input_gives_float32_results(call):
    """quatedu's promise: float32 input gives float32 results from every function on arrays (the value
    classes hold float64; drift's loops take their precision from their dtype argument)."""
    as_float32 = {name: np.asarray(value, dtype=np.float32) for name, kind, value in _fuzzed(call) if kind not in "-n"}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no float32 tolerance left unreachable (a ConvergenceWarning, say)
        warnings.simplefilter("ignore", qe.GimbalLockWarning)
        result = call(**as_float32)
    dtypes = [part.dtype for part in _float_parts(result)]
    assert all(dtype == np.float32 for dtype in dtypes), f"{call}: {dtypes}"
    if call.name == "drift.half_turn_errors":  # its answer is a rounding error, which float32 makes bigger: its lesson
        return
    for in_float32, in_float64 in zip(_float_parts(result), _float_parts(call()), strict=True):  # the same answer, to float32's digits
        assert np.allclose(in_float32, in_float64, rtol=1e-4, atol=1e-5), f"{call}: float32 gives another answer"


def test_the_float32_promise_says_what_it_covers():
    promise = " ".join(qe.__doc__.split())
    assert "float32 input gives float32 results from every function on arrays" in promise
    assert "value classes" in promise and "dtype" in promise


# --- an array of angles where one is expected ------------------------------------------------------

#: Three values near each scalar argument's own (an angle, a time, a length, a parameter t).
SPREAD = np.array([1.0, 0.9, 1.1])
SCALAR_ARGUMENTS = [(call, name) for call in CALLS for name, kind, value in _fuzzed(call) if kind == "s" and np.ndim(value) == 0]


@pytest.mark.parametrize(("call", "name"), SCALAR_ARGUMENTS, ids=[f"{call}-{name}" for call, name in SCALAR_ARGUMENTS])
def test_an_array_of_three_where_one_number_is_expected_broadcasts_or_is_refused_by_name(call, name):
    """Either each element of the answer is the answer for that element (broadcast), or a ValueError
    names the argument (an operator's TypeError says what it takes); never a raw error, never the
    three values silently read as the x, y, z of something."""
    value = call.arguments[name][1]
    many = outcome(call, name, **{name: value * SPREAD})
    if many is None:
        return
    each = [_float_parts(call(**{name: one})) for one in value * SPREAD]
    for k, part in enumerate(_float_parts(many)):
        singles = [one[k] for one in each]
        assert part.shape == (3, *singles[0].shape), f"{call}: {name} of shape (3,) gave shape {part.shape}"
        assert all(np.allclose(part[n], single) for n, single in enumerate(singles)), f"{call}: element {k} is not broadcast"
