"""Exercise checkers for the chapters.

Every checker takes the learner's answer and returns True (right), False (wrong) or
None (not tried yet: the answer is still ``...``), printing one line. It is quiet when
untried, names the specific mistake when it recognises one, and, where the exercise is
about a rotation, accepts q or −q alike.
"""

import contextlib

import numpy as np

from . import algebra, rotation

TOLERANCE = 1e-6


def _say(right, message):
    print(("✅ " if right else "❌ ") + message)
    return right


def _as_array(answer, shape):
    try:
        array = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return None
    return array if array.shape == shape else None


def _close(a, b, as_rotation):
    if np.allclose(a, b, atol=TOLERANCE, equal_nan=True):
        return True
    return as_rotation and np.allclose(a, -np.asarray(b), atol=TOLERANCE, equal_nan=True)


def _check(answer, expected, mistakes=(), as_rotation=False, what="your answer"):
    """Compare an answer with ``expected``; ``mistakes`` pairs a wrong value with its message."""
    if answer is Ellipsis:
        return None
    expected = np.asarray(expected, dtype=float)
    array = _as_array(answer, expected.shape)
    if array is None:
        shape = "a number" if expected.shape == () else f"an array of shape {expected.shape}"
        return _say(False, f"{what} should be {shape}; got {answer!r}")
    if _close(array, expected, as_rotation):
        note = " (−q is the same rotation as q)" if as_rotation and not np.allclose(array, expected, atol=TOLERANCE) else ""
        return _say(True, f"right{note}.")
    for wrong, message in mistakes:
        if _close(array, wrong, as_rotation):
            return _say(False, message)
    return _say(False, f"not quite: {what} {np.round(array, 4).tolist()} is not the answer. Try again.")


def _turn(axis, degrees):
    return rotation.from_axis_angle(axis, np.deg2rad(degrees))


X, Y, Z = np.eye(3)

# --- chapter 0: conventions -------------------------------------------------------------


def scalar_first(answer):
    """SciPy's (x, y, z, w) = (0, 0, sin 22.5°, cos 22.5°) written in quatedu's (w, x, y, z)."""
    ours = _turn(Z, 45)
    scipy_order = np.roll(ours, -1)
    return _check(answer, ours, [(scipy_order, "that is still SciPy's scalar-last order (x, y, z, w): move w to the front.")], as_rotation=True)


def first_x_then_z(answer):
    """One quaternion for: first a quarter turn about x, then a quarter turn about z."""
    qx, qz = _turn(X, 90), _turn(Z, 90)
    return _check(
        answer,
        algebra.multiply(qz, qx),
        [(algebra.multiply(qx, qz), "that is multiply(qx, qz), which applies qz first: the right-hand factor acts first.")],
        as_rotation=True,
    )


def thirty_degrees_about_y(answer):
    """The quaternion of a 30° turn about y, through the radian API."""
    return _check(
        answer,
        _turn(Y, 30),
        [(rotation.from_axis_angle(Y, 30.0), "you passed 30 as radians: quatedu takes radians, so use np.deg2rad(30) or np.pi / 6.")],
        as_rotation=True,
    )


# --- chapter 1: complex numbers ---------------------------------------------------------


def turn_by_sixty(answer):
    """The complex number that turns the plane by +60°."""
    if answer is Ellipsis:
        return None
    try:
        value = complex(answer)
    except (TypeError, ValueError):
        return _say(False, f"give one complex number, such as 0.5 + 0.5j; got {answer!r}")
    expected = np.exp(1j * np.pi / 3)
    if abs(value - expected) < TOLERANCE:
        return _say(True, "right: e^{iπ/3} = 1/2 + (√3/2) i.")
    if abs(value - np.conj(expected)) < TOLERANCE:
        return _say(False, "that turns by −60° (it is the conjugate): the imaginary part should be positive.")
    if abs(value - np.exp(60j)) < TOLERANCE:
        return _say(False, "you used 60 as radians: e^{iθ} needs θ in radians, π/3 here.")
    if abs(abs(value) - 1) > TOLERANCE:
        return _say(False, f"|z| = {abs(value):.4g}: a pure turn has |z| = 1, anything else also scales.")
    return _say(False, f"{value:.4g} turns by {np.rad2deg(np.angle(value)):.4g}°, not 60°.")


def composed_angle(answer):
    """The angle in degrees of e^{i·40°} e^{i·50°}."""
    return _check(answer, 90.0, [(2000.0, "the angles add, they do not multiply: e^{ia} e^{ib} = e^{i(a+b)}.")], what="the angle")


def rotation_matrix_30(answer):
    """The 2×2 matrix of the turn by 30°, acting on column vectors."""
    c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
    matrix = np.array([[c, -s], [s, c]])
    return _check(answer, matrix, [(matrix.T, "that is the transpose, the turn by −30°: the sine below the diagonal is positive.")], what="the matrix")


# --- chapter 2: Hamilton's algebra ------------------------------------------------------


def product_by_hand(answer):
    """(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) as (w, x, y, z)."""
    p, q = [1, 2, 3, 4], [5, 6, 7, 8]
    dot_only = [1 * 5 - 2 * 6 - 3 * 7 - 4 * 8, *(1 * np.array(q[1:]) + 5 * np.array(p[1:]))]
    return _check(
        answer,
        algebra.multiply(p, q),
        [
            (algebra.multiply(q, p), "that is q p: the order matters, and the cross product changes sign."),
            (dot_only, "you left out the cross product V1 × V2."),
        ],
        what="the product",
    )


def inverse_of_one_plus_i_j_k(answer):
    """The inverse of 1 + i + j + k as (w, x, y, z)."""
    q = np.ones(4)
    conj = algebra.conjugate(q)
    return _check(
        answer,
        algebra.inverse(q),
        [
            (conj, "that is the conjugate: it is the inverse only for a unit quaternion; divide by |q|² = 4."),
            (conj / 2, "you divided by |q| = 2; the inverse is q* / |q|², so divide by 4."),
        ],
        what="the inverse",
    )


def norm_of_1234(answer):
    """The norm (length) of 1 + 2i + 3j + 4k."""
    return _check(
        answer,
        np.sqrt(30),
        [(30.0, "30 is the squared norm w² + x² + y² + z²; the norm is its square root.")],
        what="the norm",
    )


# --- chapter 3: rotating vectors --------------------------------------------------------


def quarter_turn_about_y(answer):
    """The unit quaternion of a 90° turn about y."""
    return _check(
        answer,
        _turn(Y, 90),
        [([0.0, 0.0, 1.0, 0.0], "you used θ instead of θ/2: (cos 90°, 0, sin 90°, 0) turns by 180°.")],
        as_rotation=True,
    )


def x_turned_by_third_turn(answer):
    """(1, 0, 0) turned by q = (1/2, 1/2, 1/2, 1/2)."""
    return _check(
        answer,
        [0.0, 1.0, 0.0],
        [([0.0, 0.0, 1.0], "that turns the other way: you computed q* v q, the inverse rotation, instead of q v q*.")],
        what="the vector",
    )


def length_is_kept(answer):
    """(3, 0, 0) turned by a quarter turn about z."""
    return _check(
        answer,
        [0.0, 3.0, 0.0],
        [([0.0, 1.0, 0.0], "the length was lost: the vector was normalised before turning (the source tutorial's bug).")],
        what="the vector",
    )


def first_x_then_z_matrix(answer):
    """The 3×3 matrix of: first 90° about x, then 90° about z."""
    Rx, Rz = rotation.to_matrix(_turn(X, 90)), rotation.to_matrix(_turn(Z, 90))
    return _check(
        answer,
        Rz @ Rx,
        [(Rx @ Rz, "that is Rx Rz, which applies Rz first: as with quaternions, the right-hand factor acts first.")],
        what="the matrix",
    )


# --- chapter 4: Euler angles ------------------------------------------------------------


def _euler_q(angles_degrees, seq):
    from .euler import from_euler

    return from_euler(angles_degrees, seq, degrees=True)


def zyx_by_hand(answer):
    """'ZYX' (40°, 30°, 20°) composed from three axis quaternions."""
    qz, qy, qx = _turn(Z, 40), _turn(Y, 30), _turn(X, 20)
    return _check(
        answer,
        _euler_q([40, 30, 20], "ZYX"),
        [(algebra.multiply(qx, algebra.multiply(qy, qz)), "that is qx qy qz, the extrinsic order: for intrinsic 'ZYX' the first turn, about z, stands leftmost.")],
        as_rotation=True,
    )


def extrinsic_partner_of_zxy(answer):
    """The extrinsic sequence that, with the angles reversed, equals intrinsic 'ZXY'."""
    if answer is Ellipsis:
        return None
    if not isinstance(answer, str):
        return _say(False, f"give the sequence as a string such as 'xyz'; got {answer!r}")
    if answer == "yxz":
        return _say(True, "right: intrinsic ABC(a, b, c) is extrinsic cba(c, b, a).")
    if answer == "zxy":
        return _say(False, "the same letters in lowercase: turning about fixed axes reverses the order.")
    if answer.isupper():
        return _say(False, "uppercase names are intrinsic (moving axes); the extrinsic partner is lowercase.")
    return _say(False, f"{answer!r} is not the partner: reverse the letters and make them lowercase.")


def tutorial_from_euler(answer):
    """The tutorial's FromEuler(pitch=10, yaw=20, roll=30) (degrees) as a quatedu quaternion."""
    from .euler import from_euler

    return _check(
        answer,
        _euler_q([20, 10, 30], "ZYX"),
        [
            (_euler_q([10, 20, 30], "ZYX"), "you kept the tutorial's argument order (pitch, yaw, roll): 'ZYX' takes (yaw, pitch, roll)."),
            (from_euler([20, 10, 30], "ZYX"), "you passed degrees as radians: add degrees=True."),
        ],
        as_rotation=True,
    )


# --- chapter 5: gimbal lock -------------------------------------------------------------


def det_at_pitch_60(answer):
    """|det J| of the 'ZYX' Euler-rate Jacobian at pitch 60°."""
    return _check(
        np.abs(answer) if answer is not Ellipsis and np.ndim(answer) == 0 and not isinstance(answer, str) else answer,
        0.5,
        [(np.sin(np.pi / 3), "that is sin 60°: for a Tait–Bryan sequence det J = ±cos(pitch).")],
        what="|det J|",
    )


def locked_pitches(answer):
    """The pitch angles (degrees, in [-90, 90]) at which 'ZYX' is in gimbal lock."""
    if answer is Ellipsis:
        return None
    try:
        values = sorted(float(a) for a in answer)
    except (TypeError, ValueError):
        return _say(False, f"give a list of angles in degrees, such as [10, 20]; got {answer!r}")
    if len(values) == 2 and np.allclose(values, [-90, 90]):
        return _say(True, "right: at pitch ±90° the yaw and roll axes line up.")
    if len(values) == 1 and values[0] == 0:
        return _say(False, "at pitch 0 det J = ±1: as far from gimbal lock as it gets.")
    if len(values) == 1 and abs(values[0]) == 90:
        return _say(False, "that is one of them; the other side is locked too.")
    return _say(False, f"{values} is not it: where is cos(pitch) = 0?")


def angles_at_lock(answer):
    """What to_euler returns, in degrees, for 'ZYX' (yaw 30°, pitch 90°, roll 10°)."""
    return _check(
        answer,
        [20.0, 90.0, 0.0],
        [([40.0, 90.0, 0.0], "at pitch +90° only yaw − roll is defined, not yaw + roll: check with from_euler."),
         ([30.0, 90.0, 10.0], "to_euler cannot know the split: it sets the third angle to 0 and gives the first the rest.")],
        what="the angles",
    )


def local_yaw_when_pitched_up(answer):
    """Pitched up (pitch −90° in 'ZYX'), then a local yaw of 30° about the body's vertical."""
    pitched = _euler_q([0, -90, 0], "ZYX")
    yaw = _turn(Z, 30)
    return _check(
        answer,
        algebra.multiply(pitched, yaw),
        [(algebra.multiply(yaw, pitched), "that turns about the world's z axis, which is the body's roll axis at this attitude: multiply on the right for a local turn.")],
        as_rotation=True,
    )


# --- chapter 6: interpolation ------------------------------------------------------------


def slerp_from_formula(function):
    """A learner's ``function(q0, q1, t)`` implementing slerp from the sine formula.

    A function that returns None (its body still ``...``) counts as untried.
    """
    from . import interpolate

    if function is Ellipsis:
        return None
    if not callable(function):
        return _say(False, f"give a function of (q0, q1, t); got {function!r}")
    with contextlib.suppress(Exception):  # the learner's code: its errors are reported below
        if function([1.0, 0, 0, 0], [1.0, 0, 0, 0], 0.5) is None:
            return None  # the stub, still `...`: not tried yet
    rng = np.random.default_rng(6)
    pairs = rng.normal(size=(6, 2, 4))
    pairs /= np.linalg.norm(pairs, axis=-1, keepdims=True)
    for q0, q1 in pairs:
        for t in (0.0, 0.3, 0.5, 1.0):
            try:
                got = np.asarray(function(q0, q1, t), dtype=float)
            except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
                return _say(False, f"your function raised {type(error).__name__}: {error}")
            if got.shape != (4,):
                return _say(False, f"your function should return one quaternion of shape (4,); got shape {got.shape}")
            if _close(got, interpolate.slerp(q0, q1, t), as_rotation=False):
                continue
            if _close(got, interpolate.slerp(q0, q1, t, shortest=False), as_rotation=False):
                return _say(False, "right formula, but it takes the long way when q0·q1 < 0: flip q1 first.")
            if _close(got, interpolate.nlerp(q0, q1, t), as_rotation=False):
                return _say(False, "that is nlerp: slerp weighs q0 and q1 by sin((1−t)Ω)/sin Ω and sin(tΩ)/sin Ω.")
            if _close(got, interpolate.lerp(q0, q1, t), as_rotation=False):
                return _say(False, "that is lerp: slerp weighs q0 and q1 by sines of the angle, not by 1−t and t.")
            return _say(False, f"not slerp: for t = {t} it returned {np.round(got, 4).tolist()}.")
    return _say(True, "right: your slerp matches quatedu.slerp, the short way included.")


def short_way_midpoint(answer):
    """The midpoint of the short turn from the identity to −q_z(21°)."""
    from . import interpolate

    q1 = -_turn(Z, 21)
    return _check(
        answer,
        interpolate.slerp([1, 0, 0, 0], q1, 0.5),
        [(interpolate.slerp([1, 0, 0, 0], q1, 0.5, shortest=False), "that is the midpoint of the long way, a turn by 169.5° of the 339°: flip q1 when q0·q1 < 0.")],
        as_rotation=True,
    )


def nlerp_midpoint_speed_ratio(answer):
    """nlerp's angular speed at t = 1/2 over its mean speed, for a 180° turn."""
    return _check(
        answer,
        4 / np.pi,
        [(1.0, "1 is slerp's ratio, at every t; nlerp is faster in the middle."),
         (2 / np.pi, "2/π is the ratio at the ends, where nlerp is slowest.")],
        what="the ratio",
    )


# --- chapter 9: transforms ---------------------------------------------------------------


def scale_turn_move(answer):
    """Where (1, 0) goes under: scale x by 2, then turn 90°, then move by (1, 0)."""
    return _check(
        answer,
        [1.0, 2.0],
        [([2.0, 1.0], "that moved first and scaled last: the transform is Translation * Rotation2D * Scaling, applied right to left."),
         ([0.0, 3.0], "that moved before turning: the move comes last, so it is leftmost.")],
        what="the point",
    )


def normal_after_scaling(answer):
    """The unit normal of the line y = x after Scaling(2, 1)."""
    # n = (1, -1)/√2; A = diag(2, 1): A⁻ᵀ n ∝ (0.5, -1), while A n ∝ (2, -1)
    right = np.array([0.5, -1.0]) / np.linalg.norm([0.5, -1.0])
    wrong = np.array([2.0, -1.0]) / np.linalg.norm([2.0, -1.0])
    return _check(
        answer,
        right,
        [(wrong, "you transformed it like a direction; a normal needs the inverse transpose, (A⁻¹)ᵀ n, then normalising.")],
        what="the normal",
    )


def opengl_translation_index(answer):
    """In the 16 numbers of ``data()`` (column-major), the index of the x translation."""
    return _check(answer, 12.0, [(3.0, "3 is where it sits row by row; OpenGL's column-major layout puts it at 12.")], what="the index")


# --- chapter 10: numerical drift -----------------------------------------------------------


def renormalised(answer):
    """The drifted quaternion (1.001, 0.002, 0.003, 0.004) brought back to unit length."""
    drifted = np.array([1.001, 0.002, 0.003, 0.004])
    return _check(
        answer,
        drifted / np.linalg.norm(drifted),
        [(drifted / np.sum(drifted**2), "you divided by |q|²; renormalising divides by |q|.")],
        as_rotation=True,
    )


def nearest_rotation_of_drifted(answer):
    """The rotation nearest to the drifted matrix M of the exercise (by SVD)."""
    from .drift import gram_schmidt, nearest_rotation

    M = drifted_matrix()
    return _check(
        answer,
        nearest_rotation(M),
        [(gram_schmidt(M), "that is Gram–Schmidt: a rotation, but it keeps the first column's direction; the nearest one is U Vᵀ from the SVD.")],
        what="the matrix",
    )


def drifted_matrix():
    """The drifted matrix of chapter 10's exercise: a rotation plus a small fixed error."""
    R = rotation.to_matrix(rotation.from_axis_angle([1, 2, 3], 0.8))
    return R + 1e-3 * np.array([[1.0, -2.0, 0.5], [0.3, 0.0, -1.0], [2.0, 1.0, -0.5]])


def half_turn_about_z(answer):
    """The quaternion of R = diag(−1, −1, 1), a half turn about z."""
    return _check(
        answer,
        [0.0, 0.0, 0.0, 1.0],
        [([np.nan] * 4, "NaN: that is the naive trace formula dividing by w = 0; choose the largest of 4w², 4x², 4y², 4z².")],
        as_rotation=True,
    )


# --- chapter 7: the camera ---------------------------------------------------------------


def point_in_camera_coordinates(answer):
    """The world point (1, 0, 0) in the coordinates of a camera at (0, 0, 5) looking at the origin, y up."""
    return _check(
        answer,
        [1.0, 0.0, -5.0],
        [([1.0, 0.0, 5.0], "the camera looks down its −z axis: a point in front of it has a negative z."),
         ([-1.0, 0.0, -5.0], "x to the right stays x to the right: facing −z with y up, right is +x.")],
        what="the point",
    )


def forward_after_local_yaw(answer):
    """Where a camera looks after a local yaw of +90° from the start (looking down −z, y up)."""
    return _check(
        answer,
        [-1.0, 0.0, 0.0],
        [([1.0, 0.0, 0.0], "a positive yaw (right-handed, about +y) turns the view to the left, toward −x.")],
        what="the direction",
    )


def tutorial_world_space_roll(answer):
    """The orientation after the tutorial's roll by 0.4 about orientation * UNIT_Z, as one product."""
    o = rotation.from_axis_angle([1, 2, 3], 0.7)
    local = rotation.from_axis_angle(Z, 0.4)
    return _check(
        answer,
        algebra.multiply(o, local),
        [(algebra.multiply(local, o), "that turns about the world's z axis; the turn about o's own z is o · q_z, on the right.")],
        as_rotation=True,
    )


# --- chapter 8: the trackball -------------------------------------------------------------


def arcball_drag_up_30(answer):
    """The ArcBall quaternion for a drag from the ball's centre (0, 0, 1) to (0, sin 30°, cos 30°)."""
    half = np.pi / 6
    right = [np.cos(half), -np.sin(half), 0.0, 0.0]
    return _check(
        answer,
        right,
        [([np.cos(half), np.sin(half), 0.0, 0.0], "that is p0 p1*, the turn back: the ArcBall's drag is q = p1 p0*."),
         (rotation.from_axis_angle([-1, 0, 0], half), "that turns by the arc, 30°; the ArcBall turns by twice the arc, 60°.")],
        as_rotation=True,
    )


def closed_loop_angle(answer):
    """The angle (degrees) the ArcBall is turned by after a closed mouse loop."""
    return _check(answer, 0.0, [], what="the angle")


def bell_height(answer):
    """The height z of Bell's surface at distance d = 0.8 from the centre (radius 1)."""
    return _check(
        answer,
        0.625,
        [(0.6, "√(1 − d²) = 0.6 is the sphere; beyond d² = 1/2 Bell uses the hyperbola z = 1/(2d).")],
        what="z",
    )
