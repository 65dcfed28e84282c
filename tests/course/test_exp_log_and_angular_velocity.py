"""Chapter 8, exp, log and angular velocity: the checkers, the demos and the lab's motions."""

import functools

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import exp_log_and_angular_velocity as chapter
from quatedu.kinematics import derivative as rate_of  # the renamed import a learner might write
from quatedu.kinematics import integrate as library_step

CYCLE_ROTVEC = 2 * np.pi / 3 / np.sqrt(3) * np.ones(3)
Q0, Q1 = chapter.two_attitudes()
BODY_RATE = qe.angular_velocity(Q0, Q1, 0.1, frame="body")
WORLD_RATE = qe.angular_velocity(Q0, Q1, 0.1, frame="world")
wx, wy, wz = sp.symbols("omega_x omega_y omega_z", real=True)
BODY_MATRIX = sp.Matrix([[0, -wx, -wy, -wz], [wx, 0, wz, -wy], [wy, -wz, 0, wx], [wz, wy, -wx, 0]])
WORLD_MATRIX = sp.Matrix([[0, -wx, -wy, -wz], [wx, 0, -wz, wy], [wy, wz, 0, -wx], [wz, -wy, wx, 0]])


def body_matrix(a, b, c):
    """Ω(ω) for ω = (a, b, c) in body axes, written out: the right answer of exercise 2."""
    return sp.Matrix([[0, -a, -b, -c], [a, 0, c, -b], [b, -c, 0, a], [c, b, -a, 0]])


def world_matrix(a, b, c):
    return sp.Matrix([[0, -a, -b, -c], [a, 0, -c, b], [b, c, 0, -a], [c, -b, a, 0]])


def rotation_vector_by_hand(q):
    q = np.asarray(q, float)
    q = -q if q[0] < 0 else q  # the short way: q and −q are one rotation
    s = np.linalg.norm(q[1:])
    return 2 * np.arctan2(s, q[0]) * q[1:] / s if s > 0 else np.zeros(3)


def body_rate_by_hand(q0, q1, dt):
    return rotation_vector_by_hand(qe.multiply(qe.conjugate(q0), q1)) / dt


def repaired_gyro_step(q, omega_body, dt):
    return qe.multiply(q, qe.from_rotation_vector(np.asarray(omega_body, float) * dt))


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_rotation_vector_by_hand, rotation_vector_by_hand, False, lambda q: rotation_vector_by_hand(q) / 2, "twice"),
    (chapter.check_body_rate_matrix, body_matrix, False, world_matrix, "world-frame"),
    (chapter.check_rk4_norm_prediction, "b", False, "a", "Taylor polynomial"),
    (chapter.check_gyro_step, repaired_gyro_step, False, chapter.buggy_gyro_step, "θ/2"),
    (chapter.check_body_rate_from_two_attitudes, body_rate_by_hand, False,
     lambda q0, q1, dt: qe.to_rotation_vector(qe.multiply(q1, qe.conjugate(q0))) / dt, "world axes"),
]


# --- answers that do not understand ------------------------------------------------------------

Q = sp.Matrix(sp.symbols("w x y z", real=True))


def fixed_angle_only(q, omega_body, dt):
    return qe.multiply(qe.from_rotation_vector(np.asarray(omega_body, float) * dt), q)


def fixed_frame_only(q, omega_body, dt):
    return qe.multiply(q, qe.from_rotation_vector(2 * np.asarray(omega_body, float) * dt))


def halved_twice(q, omega_body, dt):
    return qe.multiply(q, qe.from_rotation_vector(np.asarray(omega_body, float) * dt / 2))


def breaks_at_rest(q, omega_body, dt):
    """The model solution, written with the axis ω/|ω| and no care for ω = 0."""
    rotvec = np.asarray(omega_body, float) * dt
    angle = np.linalg.norm(rotvec)
    with np.errstate(invalid="ignore"):
        turn = np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * rotvec / angle])
    return qe.multiply(q, turn)


def right_at_rest_only(q, omega_body, dt):
    """A repair of the case that ends the stub's list: nothing turns, so hand q back."""
    return np.asarray(q, float)


def helper_that_integrates(q, omega_body, dt):
    return qe.kinematics.integrate(q, omega_body, dt, frame="body")


def through_a_helper(q, omega_body, dt):
    return helper_that_integrates(q, omega_body, dt)


def axis_not_unit(q, omega_body, dt):
    rotvec = np.asarray(omega_body, float) * dt
    angle = np.linalg.norm(rotvec)
    return qe.multiply(q, np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * rotvec]))


def screw_of_the_turn(q):
    """The dual quaternion's screw of the motion (q, no shift): its angle and unit axis, flipped to w >= 0."""
    axis, _, angle, _ = qe.dual_quaternion.screw_parameters(qe.dual_quaternion.from_rotation_translation(q, [0, 0, 0]))
    return angle * axis


def from_scipys_mrp(q):
    """SciPy's modified Rodrigues parameters p = n tan(θ/4), already the short way: θ = 4 atan |p|."""
    p = Rotation.from_quat(q, scalar_first=True).as_mrp()
    size = np.linalg.norm(p)
    return 4 * np.arctan(size) * p / size if size > 0 else np.zeros(3)


def twist_about_v(q):
    """The library's twist angle about v/|v|: the angle handed over once the axis is known."""
    q = np.asarray(q, float)
    q = -q if q[0] < 0 else q
    s = np.linalg.norm(q[1:])
    return qe.directions.twist_angle(q, q[1:] / s) * q[1:] / s if s > 0 else np.zeros(3)


def flipped_by_sign(q):
    """The flip written sign(w) q: at w = 0 it makes q zero."""
    q = np.sign(q[0]) * np.asarray(q, float)
    s = np.linalg.norm(q[1:])
    return 2 * np.arctan2(s, q[0]) * q[1:] / s if s > 0 else np.zeros(3)


def scipy_magnitude_times_axis(q):
    """SciPy's Rotation.magnitude for the angle, the rest by hand."""
    q = np.asarray(q, float)
    q = -q if q[0] < 0 else q
    s = np.linalg.norm(q[1:])
    return Rotation.from_quat(q, scalar_first=True).magnitude() * q[1:] / s if s > 0 else np.zeros(3)


def rate_by_another_name(a, b, c):
    return 2 * sp.Matrix(list(rate_of(list(Q), [a, b, c], frame="body"))).jacobian(Q)


def q_dot_of(omega):
    return qe.kinematics.derivative(list(Q), omega, frame="body")


def omega_through_a_helper(a, b, c):
    return 2 * sp.Matrix(list(q_dot_of([a, b, c]))).jacobian(Q)


BODY_RATE_OF = functools.partial(qe.kinematics.derivative, frame="body")


def omega_from_a_partial(a, b, c):
    return 2 * sp.Matrix(list(BODY_RATE_OF(list(Q), [a, b, c]))).jacobian(Q)


def omega_from_an_euler_step(a, b, c):
    step = qe.kinematics.integrate(list(Q), [a, b, c], 1.0, method="euler", frame="body", renormalize=False)
    return 2 * (sp.Matrix(list(step)) - Q).jacobian(Q)


def omega_from_integrate_signal(a, b, c):
    path = qe.kinematics.integrate_signal(list(Q), lambda t: [a, b, c], [0, 1], method="euler", frame="body", renormalize=False)
    return 2 * (sp.Matrix(list(path[-1])) - Q).jacobian(Q)


def right_at_the_question_only(a, b, c):
    return body_matrix(a, b, c) if str(a) == "omega_x" else sp.zeros(4, 4)


#: Exercise 2's answer made outside the function, by the library, and the arguments substituted in (third read).
_OMEGA_SYMBOLS = sp.symbols("omega_x omega_y omega_z", real=True)
_LIBRARY_OMEGA = 2 * sp.Matrix(list(qe.kinematics.derivative(list(Q), list(_OMEGA_SYMBOLS), frame="body"))).jacobian(Q)
_LAMBDIFIED_OMEGA = sp.lambdify(_OMEGA_SYMBOLS, _LIBRARY_OMEGA, "sympy")


def _omega_substituted(a, b, c):
    return _LIBRARY_OMEGA.subs(dict(zip(_OMEGA_SYMBOLS, (a, b, c))), simultaneous=True)


#: Exercise 2's slips of order and conjugate (fourth read), each written as a learner would.
SCALAR_LAST = [1, 2, 3, 0]  # (w, x, y, z) → (x, y, z, w)


def q_times(omega_quaternion, left=False, conjugate_q=False):
    q = qe.conjugate(list(Q)) if conjugate_q else list(Q)
    return sp.Matrix(list(qe.multiply(omega_quaternion, q) if left else qe.multiply(q, omega_quaternion)))


def omega_scalar_last(rows_last=True, columns_last=True, world=False):
    def omega_matrix(a, b, c):
        rate = q_times([0, a, b, c], left=world)
        rows = sp.Matrix([rate[i] for i in SCALAR_LAST]) if rows_last else rate
        return rows.jacobian([Q[i] for i in SCALAR_LAST] if columns_last else list(Q))
    return omega_matrix


NOT_UNDERSTANDING = {
    chapter.check_rotation_vector_by_hand: [
        ("a constant: the cycle's rotation vector, from the solution", lambda q: CYCLE_ROTVEC, "reads no input"),
        ("a constant: the identity's rotation vector", lambda q: np.zeros(3), "reads no input"),
        ("the library call it replaces", qe.to_rotation_vector, "library's own"),
        ("the library call inside a function", lambda q: qe.to_rotation_vector(q), "calls to_rotation_vector"),
        ("twice the vector part of the library's log", lambda q: 2 * qe.log(q)[1:], "calls log"),
        ("the library's axis and angle", lambda q: np.prod(qe.to_axis_angle(q)[::-1], dtype=object), "calls to_axis_angle"),
        ("SciPy's as_rotvec", lambda q: Rotation.from_quat(q, scalar_first=True).as_rotvec(), "calls as_rotvec"),
        ("the vector part of q", lambda q: np.asarray(q, float)[1:], "sin(θ/2) n̂"),
        ("twice the vector part of q, not of log q", lambda q: 2 * np.asarray(q, float)[1:], "not of q"),
        ("vec(log q), not twice it", lambda q: rotation_vector_by_hand(q) / 2, "twice it"),
        ("degrees", lambda q: np.degrees(rotation_vector_by_hand(q)), "degrees"),
        ("the long way round, no flip when w < 0", chapter.ROTATION_VECTOR_MISTAKES[6][0], "long way round"),
        ("the axis v/|v| with no care for the identity (0/0)", chapter._rotvec_nan_at_identity, "NaN"),
        ("right for the shown q only, by its numbers", lambda q: CYCLE_ROTVEC if np.allclose(q, chapter.CYCLE) else np.asarray(q, float)[1:], "sin(θ/2) n̂"),
        ("the library's angular_velocity from the identity in 1 s", lambda q: qe.angular_velocity(qe.IDENTITY, q, 1.0), "calls angular_velocity"),
        ("SciPy's magnitude for the angle", scipy_magnitude_times_axis, "calls magnitude"),
        ("the dual quaternion's screw_parameters of the turn", screw_of_the_turn, "calls screw_parameters"),
        ("SciPy's as_mrp, n tan(θ/4) the short way", from_scipys_mrp, "calls as_mrp"),
        ("the library's twist_angle about v/|v|", twist_about_v, "calls twist_angle"),
        ("the flip written sign(w) q, zero at w = 0", flipped_by_sign, "np.sign(0) is 0"),
        ("q read scalar last, as SciPy's default stores it", lambda q: rotation_vector_by_hand(np.asarray(q, float)[[1, 2, 3, 0]]), "scalar last"),
        ("the course module's own reference, handed over", chapter._rotvec_by(1.0), "course module's own"),
        ("the course module's helper, called", lambda q: chapter._rotvec_by(1.0)(q), "calls the course module's _rotvec_by"),
        ("the course module's rate from the identity in 1 s", lambda q: chapter._rate(qe.IDENTITY, q, 1.0), "calls the course module's _rate"),
    ],
    chapter.check_body_rate_matrix: [
        ("a constant: the zero matrix", lambda a, b, c: sp.zeros(4, 4), "zero matrix"),
        ("a constant: the identity", lambda a, b, c: sp.eye(4), "reads no input"),
        ("a value, not the function: the matrix pasted in", BODY_MATRIX, "not its value"),
        ("the library's derivative, a Jacobian away", lambda a, b, c: 2 * sp.Matrix(list(qe.kinematics.derivative(list(Q), [a, b, c], frame="body"))).jacobian(Q),
         "calls qe.kinematics.derivative"),
        ("the library's derivative in its default frame", lambda a, b, c: 2 * sp.Matrix(list(qe.kinematics.derivative(list(Q), [a, b, c]))).jacobian(Q),
         "calls qe.kinematics.derivative"),
        ("the library's derivative imported under another name", rate_by_another_name, "calls qe.kinematics.derivative"),
        ("the library's derivative inside a helper of one's own", omega_through_a_helper, "calls qe.kinematics.derivative"),
        ("the library's derivative, frozen with functools.partial", omega_from_a_partial, "calls qe.kinematics.derivative"),
        ("an unrenormalised Euler step of the library's integrate, over dt = 1", omega_from_an_euler_step, "calls qe.kinematics.integrate"),
        ("the library's integrate_signal over one step", omega_from_integrate_signal, "integrate_signal"),
        ("the course module's own reference, handed over", chapter._rate_matrix, "course module's own"),
        ("the course module's reference, called", lambda a, b, c: chapter._rate_matrix("body", (a, b, c)), "calls the course module's _rate_matrix"),
        ("the matrix in ω_x, ω_y, ω_z, handed back whatever the input (the question's case only)", lambda a, b, c: BODY_MATRIX, "whatever it is given"),
        ("right at the question's symbols only", right_at_the_question_only, "for ω_x, ω_y, ω_z only"),
        ("the cross-product matrix [ω]×", lambda a, b, c: sp.Matrix([[0, -c, b], [c, 0, -a], [-b, a, 0]]), "3×3"),
        ("q (0, ω) itself, no Jacobian", lambda a, b, c: sp.Matrix(list(qe.multiply(list(Q), [0, a, b, c]))), "column of four"),
        ("the world-frame matrix, ω q", world_matrix, "world-frame"),
        ("the world-frame matrix, from quatedu's product in the other order",
         lambda a, b, c: sp.Matrix(list(qe.multiply([0, a, b, c], list(Q)))).jacobian(Q), "world-frame"),
        ("the transpose", lambda a, b, c: body_matrix(a, b, c).T, "transpose"),
        ("the ½ kept inside", lambda a, b, c: body_matrix(a, b, c) / 2, "already holds the ½"),
        ("the ½ doubled", lambda a, b, c: 2 * body_matrix(a, b, c), "twice Ω"),
        ("sympy's Quaternion(0, ω).product_matrix_right, Ω itself", lambda a, b, c: sp.Quaternion(0, a, b, c).product_matrix_right,
         "product_matrix_right"),
        ("sympy's product_matrix_left, the world-frame matrix", lambda a, b, c: sp.Quaternion(0, a, b, c).product_matrix_left,
         "product_matrix_left"),
        ("the library's Ω made outside the function, the arguments substituted in", _omega_substituted, "made before it was called"),
        ("the library's Ω held as a default argument", lambda a, b, c, m=_LIBRARY_OMEGA: m.subs(dict(zip(_OMEGA_SYMBOLS, (a, b, c))), simultaneous=True),
         "made before it was called"),
        ("the library's Ω through sp.lambdify", _LAMBDIFIED_OMEGA, "sp.lambdify"),
        ("the library's Ω through sp.lambdify, called", lambda a, b, c: _LAMBDIFIED_OMEGA(a, b, c), "sp.lambdify"),
        ("q* ω: the conjugate where q belongs", lambda a, b, c: q_times([0, a, b, c], conjugate_q=True).jacobian(Q), "matrix of q* ω"),
        ("ω q*: the conjugate, and ω on the left", lambda a, b, c: q_times([0, a, b, c], left=True, conjugate_q=True).jacobian(Q),
         "matrix of ω q*"),
        ("(q ω)*: the conjugate of the product", lambda a, b, c: sp.Matrix(list(qe.conjugate(list(q_times([0, a, b, c]))))).jacobian(Q),
         "conjugate of the product"),
        ("ω written scalar last, (ω_x, ω_y, ω_z, 0), in a scalar-first product", lambda a, b, c: q_times([a, b, c, 0]).jacobian(Q),
         "scalar last and read scalar first"),
        ("the whole matrix for q scalar last, (x, y, z, w)", omega_scalar_last(), "stored scalar last"),
        ("the world-frame matrix for q scalar last", omega_scalar_last(world=True), "world-frame matrix (ω on the left), and"),
        ("the rows scalar last, the columns scalar first", omega_scalar_last(columns_last=False), "rows are in scalar-last order"),
        ("the columns scalar last, the rows scalar first", omega_scalar_last(rows_last=False), "columns are in scalar-last order"),
        ("Ω of ω_x alone, the other components dropped", lambda a, b, c: body_matrix(a, 0, 0), "has no ω_y, ω_z"),
    ],
    chapter.check_rk4_norm_prediction: [
        ("the wrong option a (as Euler)", "a", "you predicted"),
        ("the wrong option c (exactly 1)", "c", "you predicted"),
        ("a word, not an option", "shrinks", "choose one of"),
        ("no such option", "d", "choose one of"),
    ],
    chapter.check_gyro_step: [
        ("the stub as given", chapter.buggy_gyro_step, "θ/2"),
        ("the library call it replaces", lambda q, w, dt: qe.kinematics.integrate(q, w, dt, frame="body"), "asks you to write"),
        ("the library call in its default frame", lambda q, w, dt: qe.kinematics.integrate(q, w, dt), "asks you to write"),
        ("a constant: q handed back, right only at rest", right_at_rest_only, "does not move"),
        ("the half angle repaired, the frame not", fixed_angle_only, "wrong frame"),
        ("the frame repaired, the angle not", fixed_frame_only, "θ/2"),
        ("the half taken twice", halved_twice, "halves the angle"),
        ("the model solution exactly at rest (0/0)", breaks_at_rest, "NaN"),
        ("the library function itself", qe.kinematics.integrate, "asks you to write"),
        ("the library call, frozen with functools.partial", functools.partial(qe.kinematics.integrate, frame="body"), "asks you to write"),
        ("the library call imported under another name", lambda q, w, dt: library_step(q, w, dt, frame="body"), "asks you to write"),
        ("the library call inside a helper of one's own", through_a_helper, "asks you to write"),
        ("the course module's own step, called", lambda q, w, dt: chapter._gyro_step(q, w, dt), "calls the course module's _gyro_step"),
        ("the course module's own step, frozen", functools.partial(chapter._gyro_step, body=True), "course module's own"),
        ("integrate_signal over one step", lambda q, w, dt: qe.kinematics.integrate_signal(q, lambda t: np.asarray(w, float), [0, dt], method="exponential", frame="body")[-1], "asks you to write"),
        ("the turn reversed (a conjugate too many)", lambda q, w, dt: repaired_gyro_step(q, -np.asarray(w, float), dt), "the other way"),
        ("degrees", lambda q, w, dt: repaired_gyro_step(q, np.degrees(np.asarray(w, float)), dt), "degrees"),
        ("the axis left as ω dt, not unit", axis_not_unit, "unit"),
        ("an Euler step, as the lab wrote one", lambda q, w, dt: q + dt / 2 * qe.multiply(q, [0, *w]), "Euler step"),
        ("an Euler step, renormalised", lambda q, w, dt: qe.normalize(q + dt / 2 * qe.multiply(q, [0, *w])), "Euler step, renormalised"),
    ],
    chapter.check_body_rate_from_two_attitudes: [
        ("a constant: the rate of the two attitudes, from the solution", lambda q0, q1, dt: np.array([0.4, -0.2, 1.0]), "reads no input"),
        ("a constant: the lab's constant ω, printed in the text above", lambda q0, q1, dt: chapter.CONSTANT_OMEGA, "reads no input"),
        ("the library call it replaces, shown in the lab", lambda q0, q1, dt: qe.angular_velocity(q0, q1, dt, frame="body"), "calls angular_velocity"),
        ("the library call through its module", lambda q0, q1, dt: qe.kinematics.angular_velocity(q0, q1, dt, frame="body"), "calls angular_velocity"),
        ("the library call, partly applied", functools.partial(qe.angular_velocity, frame="body"), "calls angular_velocity"),
        ("the library function itself", qe.angular_velocity, "library's own"),
        ("the library call in its default frame", lambda q0, q1, dt: qe.angular_velocity(q0, q1, dt), "calls angular_velocity"),
        ("world axes, q1 q0*", lambda q0, q1, dt: qe.to_rotation_vector(qe.multiply(q1, qe.conjugate(q0))) / dt, "world axes"),
        ("the turn back, q1* q0", lambda q0, q1, dt: qe.to_rotation_vector(qe.multiply(qe.conjugate(q1), q0)) / dt, "back to q0"),
        ("the rotation vector of q1 alone", lambda q0, q1, dt: qe.to_rotation_vector(q1) / dt, "from the identity to q1"),
        ("degrees per second", lambda q0, q1, dt: np.degrees(body_rate_by_hand(q0, q1, dt)), "degrees"),
        ("half the rate: vec(log) of the step", lambda q0, q1, dt: body_rate_by_hand(q0, q1, dt) / 2, "half the rate"),
        ("the step's rotation vector, not a rate", lambda q0, q1, dt: body_rate_by_hand(q0, q1, dt) * dt, "divide it by dt"),
        ("the difference quotient in ω = 2 q* q̇, first order",
         lambda q0, q1, dt: 2 * qe.multiply(qe.conjugate(q0), (np.asarray(q1) - q0) / dt)[1:], "difference quotient"),
        ("the long way when q1 is stored as −q1", chapter.BODY_RATE_MISTAKES[8][0], "long way round"),
        ("the course module's own reference, handed over", chapter._rate, "course module's own"),
        ("the course module's helper, called", lambda q0, q1, dt: chapter._rate(q0, q1, dt), "calls the course module's _rate"),
    ],
}

(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_debug_checker_reads_the_code_and_leaves_the_library_alone(capsys):
    """The refusal reads the learner's code (``exercise.calls``); it never switches a library
    function off, which other threads would see, and a refused step is not even run."""
    integrate, integrate_signal = qe.kinematics.integrate, qe.kinematics.integrate_signal
    library_as_it_was, ran, library_whole = dict(vars(qe.kinematics)), [], []

    def calls_the_library(q, w, dt):
        ran.append(True)
        return qe.kinematics.integrate(q, w, dt, frame="body")

    def repaired_and_watching(q, w, dt):
        library_whole.append(vars(qe.kinematics) == library_as_it_was)  # the library, as the learner's code sees it
        return repaired_gyro_step(q, w, dt)

    assert chapter.check_gyro_step(calls_the_library) is False and ran == []
    assert chapter.check_gyro_step(repaired_and_watching) is True and library_whole and all(library_whole)
    chapter.check_gyro_step(lambda q, w, dt: 1 / 0)
    capsys.readouterr()
    assert qe.kinematics.integrate is integrate and qe.kinematics.integrate_signal is integrate_signal


def test_the_debug_checker_accepts_a_repair_written_with_helpers(capsys):
    def turn_of(omega_body, dt):
        return qe.from_rotation_vector(np.asarray(omega_body, float) * dt)

    def with_a_helper(q, omega_body, dt):
        return qe.multiply(q, turn_of(omega_body, dt))

    assert chapter.check_gyro_step(with_a_helper) is True
    capsys.readouterr()


def test_exercise_1_has_no_rotation_vector_code_above_it():
    """The rule in code is exercise 1 (fourth read): no cell above it computes a rotation vector by hand
    (the batch version that stood there held all of the answer but the identity), and the batch version,
    now in the solution, is right at the identity too."""
    import json
    from pathlib import Path

    cells = json.loads((Path(__file__).parents[2] / "notebooks" / "08-exp-log-and-angular-velocity.ipynb").read_text())["cells"]
    sources = ["".join(cell["source"]) for cell in cells]
    exercise = next(i for i, source in enumerate(sources) if "**Exercise 1.**" in source)
    above = [source for source, cell in zip(sources[:exercise], cells) if cell["cell_type"] == "code"]
    assert not any("arctan2" in source or "def rotation_vector" in source for source in above)
    solution = next(source for source in sources[exercise:] if "def rotation_vector(q):" in source)
    assert "where=length > 0" in solution


def test_a_helper_of_ones_own_named_rotation_vector_is_accepted(capsys):
    """The page no longer hands a batch rotation_vector over above the exercise, so a learner's own
    helper of that name is theirs."""
    def rotation_vector(q):
        return rotation_vector_by_hand(q)

    assert chapter.check_rotation_vector_by_hand(lambda q: rotation_vector(q)) is True
    capsys.readouterr()


def test_exercise_5_shows_no_rate_above_its_question():
    import inspect

    shown = inspect.getsource(chapter.two_attitudes) + (chapter.two_attitudes.__doc__ or "")
    for component in ("0.4", "-0.2", "−0.2", "1.0"):
        assert component not in shown, component


# --- recall: the rotation vector of the cycle and the body rate ------------------------------


def test_the_cycle_answer_is_scipys_rotation_vector(capsys):
    scipy_rotvec = Rotation.from_quat(chapter.CYCLE, scalar_first=True).as_rotvec()
    assert np.allclose(scipy_rotvec, CYCLE_ROTVEC) and np.allclose(rotation_vector_by_hand(chapter.CYCLE), CYCLE_ROTVEC)


def test_a_half_turn_may_point_either_way(capsys):
    """A half turn (w = 0) has two rotation vectors, ±π n̂: a hand-written one that gives −π n̂ is right."""
    def minus_at_half_turns(q):
        out = rotation_vector_by_hand(q)
        return -out if np.asarray(q, float)[0] == 0 else out

    assert chapter.check_rotation_vector_by_hand(minus_at_half_turns) is True
    assert chapter.check_rotation_vector_by_hand(...) is None
    assert chapter.check_rotation_vector_by_hand(lambda q: None) is None
    capsys.readouterr()


def test_the_two_attitudes_are_a_body_rate_apart():
    assert np.allclose(BODY_RATE, [0.4, -0.2, 1.0], rtol=0, atol=1e-12)  # the written-out numbers: 16 digits
    assert np.allclose(WORLD_RATE, qe.rotate(Q0, BODY_RATE))
    scipy_body = (Rotation.from_quat(Q0, scalar_first=True).inv() * Rotation.from_quat(Q1, scalar_first=True)).as_rotvec() / 0.1
    assert np.allclose(scipy_body, BODY_RATE)


def test_the_body_rate_checker_accepts_the_library_rotation_vector(capsys):
    """Exercise 5 replaces angular_velocity, not to_rotation_vector (exercise 1's): that one may be used."""
    assert chapter.check_body_rate_from_two_attitudes(lambda q0, q1, dt: qe.to_rotation_vector(qe.multiply(qe.conjugate(q0), q1)) / dt) is True
    assert chapter.check_body_rate_from_two_attitudes(body_rate_by_hand) is True
    assert chapter.check_body_rate_from_two_attitudes(...) is None
    capsys.readouterr()


# --- derive: Ω(ω) -----------------------------------------------------------------------------


def test_the_body_rate_matrix_is_right_multiplication_by_omega():
    q = sp.Matrix(sp.symbols("w x y z", real=True))
    product = qe.multiply(list(q), [0, wx, wy, wz])
    assert sp.simplify(BODY_MATRIX * q - sp.Matrix(list(product))) == sp.zeros(4, 1)
    assert body_matrix(wx, wy, wz) == BODY_MATRIX and world_matrix(wx, wy, wz) == WORLD_MATRIX
    assert chapter._rate_matrix("body") == BODY_MATRIX and chapter._rate_matrix("world") == WORLD_MATRIX


def by_hamiltons_product(a, b, c):
    """The published derivation: q (0, ω) by quatedu's product, its coefficients read off."""
    return sp.Matrix(list(qe.multiply(list(Q), [0, a, b, c]))).jacobian(Q)


def by_sympys_quaternion(a, b, c):
    product = sp.Quaternion(*Q) * sp.Quaternion(0, a, b, c)
    return sp.Matrix([product.a, product.b, product.c, product.d]).jacobian(Q)


@pytest.mark.parametrize(
    "equivalent",
    [body_matrix, by_hamiltons_product, by_sympys_quaternion,
     lambda a, b, c: body_matrix(a, b, c).tolist(), lambda a, b, c: 2 * (body_matrix(a, b, c) / 2), lambda a, b, c: -body_matrix(a, b, c).T,
     lambda a, b, c: np.array(body_matrix(a, b, c).tolist(), dtype=object),
     lambda a, b, c: sp.Matrix(4, 4, lambda i, j: sp.expand(body_matrix(a, b, c)[i, j] * (sp.sin(a) ** 2 + sp.cos(a) ** 2))),
     lambda a, b, c: body_matrix(*(sp.Symbol(str(s)) for s in (a, b, c)))],
    ids=["written out", "Hamilton's product", "sympy's Quaternion", "nested lists", "a half doubled", "minus its transpose", "a numpy array",
         "times sin² + cos²", "the same names without real=True"],
)
def test_the_derive_checker_accepts_every_equal_form(equivalent, capsys):
    assert chapter.check_body_rate_matrix(equivalent) is True
    assert "✅" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("wrong", "words"),
    [(world_matrix, "world-frame"), (lambda a, b, c: body_matrix(a, b, c).T, "transpose"),
     (lambda a, b, c: body_matrix(a, b, c) / 2, "already holds the ½"), (lambda a, b, c: 2 * body_matrix(a, b, c), "twice Ω")],
)
def test_the_derive_checker_names_each_slip(wrong, words, capsys):
    assert chapter.check_body_rate_matrix(wrong) is False
    assert words in capsys.readouterr().out


def test_the_derive_checker_refuses_unknown_symbols(capsys):
    assert chapter.check_body_rate_matrix(lambda a, b, c: body_matrix(a, b, c) * sp.Symbol("h")) is False
    assert "does not define" in capsys.readouterr().out


def test_the_derive_checker_is_quiet_untried_and_reports_an_error(capsys):
    def untried(omega_x, omega_y, omega_z):
        ...

    assert chapter.check_body_rate_matrix(...) is None
    assert chapter.check_body_rate_matrix(untried) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_body_rate_matrix(lambda a, b, c: 1 / 0) is False
    out = capsys.readouterr().out
    assert "ZeroDivisionError" in out and "Traceback" not in out


def test_the_derive_checker_reads_the_code_and_never_runs_a_refused_one(capsys):
    ran = []

    def calls_the_library(a, b, c):
        ran.append(True)
        return 2 * sp.Matrix(list(qe.kinematics.derivative(list(Q), [a, b, c], frame="body"))).jacobian(Q)

    derivative = qe.kinematics.derivative
    assert chapter.check_body_rate_matrix(calls_the_library) is False and ran == []
    assert qe.kinematics.derivative is derivative
    capsys.readouterr()


# --- predict: RK4's norm ------------------------------------------------------------------------


def test_the_prediction_is_what_rk4_does():
    omega, dt = chapter.CONSTANT_OMEGA, 0.1
    q = qe.IDENTITY
    for _ in range(1000):
        q = qe.kinematics.integrate(q, omega, dt, method="rk4", renormalize=False)
    a = np.linalg.norm(omega) * dt / 2
    assert qe.norm(q) < 1
    assert np.isclose(qe.norm(q), (1 - a**6 / 72 + a**8 / 576) ** 500, rtol=1e-12)


@pytest.mark.parametrize("wrong", ["a", "C", " c "])
def test_the_prediction_checker_reveals_after_a_wrong_choice(wrong, capsys):
    assert chapter.check_rk4_norm_prediction(wrong) is False
    assert "a⁶/72" in capsys.readouterr().out


# --- debug: the gyroscope step ------------------------------------------------------------------


def test_the_debug_checker_accepts_each_repair_and_minus_q(capsys):
    assert chapter.check_gyro_step(repaired_gyro_step) is True
    assert chapter.check_gyro_step(lambda q, w, dt: -repaired_gyro_step(q, w, dt)) is True
    assert chapter.check_gyro_step(lambda q, w, dt: qe.multiply(q, qe.exp([0, *(np.asarray(w, float) * dt / 2)]))) is True
    capsys.readouterr()


def test_the_debug_checker_is_quiet_for_an_untouched_stub(capsys):
    def stub(q, omega_body, dt):
        ...

    assert chapter.check_gyro_step(stub) is None
    assert capsys.readouterr().out == ""


# --- the lab's motions ---------------------------------------------------------------------------


@pytest.mark.parametrize("motion", chapter.MOTIONS)
def test_each_motion_reads_the_rate_of_its_exact_attitude(motion):
    omega_of_t, exact_of_t = chapter.gyroscope_motion(motion)
    t, h = np.linspace(0.1, 4.9, 7), 1e-5
    rate = qe.angular_velocity(exact_of_t(t - h), exact_of_t(t + h), 2 * h, frame="body")
    assert np.allclose(rate, omega_of_t(t), atol=1e-8)


def test_an_unknown_motion_is_refused_by_name():
    with pytest.raises(ValueError, match="motion must be one of"):
        chapter.gyroscope_motion("spinning")


def test_the_lab_ends_exactly_at_its_duration_and_not_on_a_whole_period():
    t, path, exact = chapter.integrate_motion("coning", "rk4", 0.33)
    assert t[-1] == chapter.DURATION and path.shape == exact.shape == (len(t), 4)
    periods = chapter.DURATION * chapter.CONING_FREQUENCY / (2 * np.pi)
    assert abs(periods - round(periods)) > 0.25


# --- the figures ----------------------------------------------------------------------------------


@pytest.mark.parametrize("method", list(chapter.METHOD_NAMES))
def test_the_gyroscope_titles_fit_in_the_figure(method):
    import matplotlib.pyplot as plt

    fig = chapter.draw_gyroscope(0.02, method, "constant ω", renormalize=False)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        box = ax.title.get_window_extent(renderer)
        assert 0 <= box.x0 and box.x1 <= fig.bbox.width, (method, ax.get_title())
    plt.close(fig)


def test_the_figures_name_and_colour_each_method_as_the_demo_does():
    import matplotlib.pyplot as plt

    steps = chapter.LAB_STEPS
    errors = {(motion, key): steps**2 for motion in chapter.MOTIONS for key in chapter.METHOD_COLOURS}
    fig = chapter.plot_convergence(steps, errors)
    labels = [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    assert sorted(label.split(":")[0] for label in labels) == sorted(chapter.METHOD_NAMES)
    plt.close(fig)
    t = np.linspace(0, 1, 5)
    fig = chapter.plot_norm_drift(t, {"Euler": 1 + t, "exponential map": np.ones(5)})
    colours = {line.get_label(): line.get_color() for line in fig.axes[0].get_lines()}
    assert colours["Euler"] == chapter.METHOD_COLOURS["euler"] and colours["exponential map"] == chapter.METHOD_COLOURS["exponential"]
    plt.close(fig)


# --- the chapter's random batches, over every seed -------------------------------------------------


def test_rotation_vectors_agree_with_scipy_and_come_back_for_every_seed():
    """The chapter's batches of seed 8, re-drawn for every seed of ``SEEDS`` at once."""
    rotvecs = np.concatenate([np.random.default_rng(seed).uniform(-3, 3, size=(100, 3)) for seed in SEEDS])
    quaternions = qe.from_rotation_vector(rotvecs)  # longer than π too: up to 3√3 = 5.2 rad
    assert np.allclose(quaternions, Rotation.from_rotvec(rotvecs).as_quat(scalar_first=True))
    attitudes = qe.normalize(np.concatenate([np.random.default_rng(seed).normal(size=(200, 4)) for seed in SEEDS]))
    rotvecs_back = qe.to_rotation_vector(attitudes)
    assert np.allclose(rotvecs_back, Rotation.from_quat(attitudes, scalar_first=True).as_rotvec())
    assert np.all(np.linalg.norm(rotvecs_back, axis=-1) <= np.pi)
    inside = rotvecs[np.linalg.norm(rotvecs, axis=-1) < np.pi - 1e-6]
    assert np.allclose(qe.to_rotation_vector(qe.from_rotation_vector(inside)), inside)


def test_at_a_half_turn_quatedu_and_scipy_pick_the_same_sign_for_every_seed():
    """The chapter checks four half turns (w = 0); here 50 random axes for each seed."""
    axes = np.concatenate([np.random.default_rng(seed).normal(size=(50, 3)) for seed in SEEDS])
    half_turns = np.concatenate([np.zeros((len(axes), 1)), axes / np.linalg.norm(axes, axis=-1, keepdims=True)], axis=-1)
    ours = qe.to_rotation_vector(half_turns)
    assert np.allclose(ours, Rotation.from_quat(half_turns, scalar_first=True).as_rotvec())
    assert np.allclose(ours, qe.to_rotation_vector(-half_turns))  # both signs have w ≥ 0: one answer
    first_nonzero = ours[np.arange(len(ours)), np.argmax(np.abs(ours) > 1e-12, axis=-1)]
    assert np.all(first_nonzero > 0)


# --- a sampled gyroscope -------------------------------------------------------------------------

SAMPLED_ORDERS = {"start": 1, "mean": 2, "coning": 2, "rk4": 2}


def scipy_sampled_error(rule, n):
    """The same rules, composed with SciPy's Rotation: an oracle that shares no quatedu code."""
    omega_of_t, exact_of_t = chapter.gyroscope_motion("coning")
    t = np.linspace(0, chapter.DURATION, n + 1)
    samples, h = omega_of_t(t), chapter.DURATION / n
    turns = {"start": h * samples[:-1], "mean": h * (samples[:-1] + samples[1:]) / 2}
    turns["coning"] = turns["mean"] + h**2 / 12 * np.cross(samples[:-1], samples[1:])
    attitude = Rotation.from_quat(exact_of_t(0.0), scalar_first=True)
    for turn in Rotation.from_rotvec(turns[rule]):
        attitude = attitude * turn  # body axes: on the right
    return (Rotation.from_quat(exact_of_t(chapter.DURATION), scalar_first=True).inv() * attitude).magnitude()


def test_the_sampled_rules_match_scipy_composing_the_same_turns():
    errors = chapter.sampled_final_errors(chapter.LAB_STEPS[:2])
    for rule in ("start", "mean", "coning"):
        assert np.allclose(errors[rule], [scipy_sampled_error(rule, n) for n in (10, 20)], rtol=1e-9), rule


def test_each_sampled_rule_has_its_order_on_coning():
    """Halving h divides the error by 2^p: each local slope within 0.1 of p, a tenth of the gap to p ± 1."""
    steps = chapter.LAB_STEPS
    errors = chapter.sampled_final_errors(steps)
    for rule, order in SAMPLED_ORDERS.items():
        local = np.log2(errors[rule][-3:-1] / errors[rule][-2:])
        assert np.all(np.abs(local - order) < 0.1), (rule, local)


@pytest.mark.parametrize(("half_angle", "frequency"), [(0.2, 1.0), (1.0, 3.0)], ids=["thin slow cone", "wide fast cone"])
def test_each_sampled_rule_has_its_order_on_other_cones(half_angle, frequency):
    """The orders are the rules', not the lab's cone's: the same on two other cones (5 s, no whole period)."""
    assert abs(np.modf(chapter.DURATION * frequency / (2 * np.pi))[0] - 0.5) < 0.4
    errors = {rule: [] for rule in SAMPLED_ORDERS}
    for n in (40, 80, 160):
        t = np.linspace(0, chapter.DURATION, n + 1)
        rates, attitudes = qe.kinematics.coning_motion(t, half_angle, frequency)
        for rule in SAMPLED_ORDERS:
            errors[rule].append(qe.angle_between(attitudes[-1], chapter.integrate_samples(attitudes[0], rates, t, rule)[-1]))
    for rule, order in SAMPLED_ORDERS.items():
        local = np.log2(np.array(errors[rule][:-1]) / errors[rule][1:])
        assert np.all(np.abs(local - order) < 0.1), (rule, local)


def test_rk4_on_samples_reads_only_the_samples():
    omega_of_t, exact_of_t = chapter.gyroscope_motion("coning")
    t = np.linspace(0, chapter.DURATION, 21)
    path = chapter.integrate_samples(exact_of_t(0.0), omega_of_t(t), t, "rk4")
    between = (omega_of_t(t[:-1]) + omega_of_t(t[1:])) / 2  # the straight line's midpoints, by hand
    by_hand = [exact_of_t(0.0)]
    for start, end, middle, h in zip(omega_of_t(t[:-1]), omega_of_t(t[1:]), between, np.diff(t)):
        def rate(p, w):
            return qe.multiply(p, [0, *w]) / 2

        q = by_hand[-1]
        k1 = rate(q, start)
        k2 = rate(q + h / 2 * k1, middle)
        k3 = rate(q + h / 2 * k2, middle)
        k4 = rate(q + h * k3, end)
        by_hand.append(qe.normalize(q + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)))
    assert np.allclose(path, by_hand, atol=1e-14)


def test_an_unknown_sampled_rule_is_refused_by_name():
    with pytest.raises(ValueError, match="rule must be one of"):
        chapter.integrate_samples(qe.IDENTITY, np.zeros((2, 3)), [0.0, 1.0], "midpoint")


def test_the_sampled_figure_labels_every_line():
    import matplotlib.pyplot as plt

    steps = chapter.LAB_STEPS
    errors = {rule: steps**order for rule, order in SAMPLED_ORDERS.items()}
    fig = chapter.plot_sampled_convergence(steps, errors, between=steps**2)
    ax = fig.axes[0]
    assert len(ax.get_legend().get_texts()) == len(ax.get_lines()) == len(SAMPLED_ORDERS) + 1
    plt.close(fig)


def test_the_coning_figure_has_a_legend_entry_for_the_body_axes():
    import matplotlib.pyplot as plt

    from quatedu.course.kit import BODY_AXES

    fig = plt.figure()
    chapter._draw_coning_into(fig, 0.3)
    labels = [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    assert BODY_AXES in labels and "path of the body's z axis" in labels
    plt.close(fig)


def test_the_presenters_sampled_figure_shows_the_four_rules_and_the_midpoint_reading():
    import matplotlib.pyplot as plt

    fig = chapter.sampled_convergence_figure()
    labels = [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    assert [label.split(":")[0] for label in labels[:4]] == list(chapter.SAMPLED_RULES.values())
    assert "slope 2.0" in labels[4] or "slope 1.9" in labels[4]  # the midpoint reading: second order
    plt.close(fig)


def test_rotation_vector_by_hand_accepts_other_right_forms(capsys):
    """Exercise 1 written another way than the solution: the half angle from arccos or arcsin (w >= 0 after the flip), the
    long way's angle wrapped into [-π, π] in place of the flip, the batch version of the solution, a guard of |v| = 0 by a
    tiny epsilon; each is right on every case, and accepted."""

    def flipped(q):
        q = np.asarray(q, float)
        return (-q if q[0] < 0 else q), np.linalg.norm(q[1:])

    def by_arccos(q):
        q, s = flipped(q)
        return 2 * np.arccos(np.clip(q[0], -1, 1)) * q[1:] / s if s > 0 else np.zeros(3)

    def by_arcsin(q):
        q, s = flipped(q)
        return 2 * np.arcsin(min(s, 1.0)) * q[1:] / s if s > 0 else np.zeros(3)

    def wrapped_not_flipped(q):
        q = np.asarray(q, float)
        s = np.linalg.norm(q[1:])
        angle = (2 * np.arctan2(s, q[0]) + np.pi) % (2 * np.pi) - np.pi
        return angle * q[1:] / s if s > 0 else np.zeros(3)

    def batch(q):
        q = np.where(q[..., :1] < 0, -q, q)
        length = np.linalg.norm(q[..., 1:], axis=-1, keepdims=True)
        return 2 * np.arctan2(length, q[..., :1]) * np.divide(q[..., 1:], length, out=np.zeros_like(q[..., 1:]), where=length > 0)

    def epsilon_guard(q):
        q, s = flipped(q)
        return 2 * np.arctan2(s, q[0]) * q[1:] / (s + 1e-300)

    for right in (by_arccos, by_arcsin, wrapped_not_flipped, batch, epsilon_guard):
        assert chapter.check_rotation_vector_by_hand(right) is True, right.__name__
        assert "✅ right: your rotation_vector_1 passes" in capsys.readouterr().out
