r"""Euler angles in all 24 conventions, named as SciPy names them, and gimbal lock.

A sequence is three axis letters. **Lowercase** (``'xyz'``) is *extrinsic*: turn about
the fixed world axes, first x, then y, then z. **Uppercase** (``'XYZ'``) is *intrinsic*:
turn about the body's moving axes. Consecutive axes differ, giving 12 sequences:
six Tait–Bryan (three different axes, ``'xyz'``, …) and six proper Euler (first and
last the same, ``'zxz'``, …). Twelve sequences × two kinds = 24 names, which pair up into
12 distinct parametrisations: intrinsic ``ABC(a, b, c)`` equals extrinsic ``cba(c, b, a)``.
Each of the 24 reaches every rotation; what differs is which three numbers name it.

As quaternions, with :math:`q_x(\alpha)` the turn about x:

.. math:: \texttt{'xyz'}(\alpha, \beta, \gamma) = q_z(\gamma)\,q_y(\beta)\,q_x(\alpha),
          \qquad \texttt{'XYZ'}(\alpha, \beta, \gamma) = q_x(\alpha)\,q_y(\beta)\,q_z(\gamma)

(the right-hand factor acts first). Angles are radians unless ``degrees=True``.
"""

import itertools
import warnings

import numpy as np

from .algebra import multiply
from .arrays import cos, sin
from .rotation import rotate
from .validation import EULER_ANGLES, NONZERO_QUATERNION, check_one_of, validated

AXES = "xyz"

#: The 12 axis sequences, lowercase; each is a name twice (extrinsic and intrinsic).
AXIS_SEQUENCES = tuple(
    "".join(s) for s in itertools.product(AXES, repeat=3) if s[0] != s[1] and s[1] != s[2]
)
#: All 24 accepted names: extrinsic (lowercase) then intrinsic (uppercase).
SEQUENCES = AXIS_SEQUENCES + tuple(s.upper() for s in AXIS_SEQUENCES)

#: How close (radians) the middle angle may come to its singular value before
#: ``to_euler`` reports gimbal lock. SciPy uses the same threshold.
GIMBAL_LOCK_TOLERANCE = 1e-7


class GimbalLockWarning(UserWarning):
    """The middle Euler angle is at its singular value: the first and third axes line up.

    Only their sum (or difference) is determined; ``to_euler`` then sets the third
    angle to 0 and returns angles that still reproduce the rotation.
    """


def parse_sequence(seq, angles=None, *, name="seq"):
    """Check an Euler sequence name; return ``(axes, extrinsic)`` with axes as 0, 1, 2.

    Given the angles too, a call in SciPy's order (``from_euler("xyz", angles)``) is
    recognised and the error says that the arguments are swapped. ``name`` is the
    caller's name for the sequence, which the error names.

    >>> parse_sequence("ZYX")
    ((2, 1, 0), False)
    """
    if isinstance(angles, str) and angles in SEQUENCES and not isinstance(seq, str):
        raise ValueError(
            f"the arguments look swapped: quatedu takes the angles first and the sequence second, "
            f"from_euler(angles, {angles!r}); SciPy's Rotation.from_euler takes the sequence first"
        )
    if not isinstance(seq, str) or seq not in SEQUENCES:
        raise ValueError(
            f"unknown Euler sequence {seq!r} for {name}: give three axes from x, y, z, all lowercase "
            "(extrinsic, fixed axes) or all uppercase (intrinsic, moving axes), with no "
            f"axis twice in a row. Accepted: {', '.join(SEQUENCES)}"
        )
    return tuple(AXES.index(a) for a in seq.lower()), seq.islower()


def is_proper_euler(seq):
    """True for a proper Euler sequence (first axis = last axis, e.g. ``'zxz'``).

    >>> is_proper_euler("ZXZ"), is_proper_euler("xyz")
    (True, False)
    """
    axes, _ = parse_sequence(seq)
    return axes[0] == axes[2]


def _in_scipys_order(*args, **options):
    """Called with the arguments as given: say so when they are in SciPy's order."""
    first = args[0] if args else options.get("angles", options.get("q"))
    parse_sequence(args[1] if len(args) > 1 else options.get("seq"), first)


def _axis_turn(axis, angle):
    """The quaternion of a turn by ``angle`` about coordinate axis 0, 1 or 2."""
    half = angle / 2
    q = np.zeros(np.shape(angle) + (4,), dtype=angle.dtype)
    q[..., 0] = cos(half)
    q[..., axis + 1] = sin(half)
    return q


@validated(angles=EULER_ANGLES, symbolic=True, before=_in_scipys_order)
def from_euler(angles, seq, degrees=False):
    r"""The unit quaternion of three Euler angles in the convention ``seq``.

    The three axis turns are composed with Hamilton products, later turns on the
    left for extrinsic sequences and on the right for intrinsic ones (see the module
    docstring). ``angles`` has shape (..., 3); symbols are welcome.

    >>> np.round(from_euler([0, 0, 90], "xyz", degrees=True), 4)   # yaw 90°
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> bool(np.allclose(from_euler([0.1, 0.2, 0.3], "XYZ"),
    ...                  from_euler([0.3, 0.2, 0.1], "zyx")))      # the same parametrisation, read backwards
    True
    """
    axes, extrinsic = parse_sequence(seq)
    if check_one_of(degrees, "degrees", (True, False)):
        angles = np.deg2rad(angles) if angles.dtype != object else angles * _sympy_pi() / 180
    turns = [_axis_turn(axis, angles[..., n]) for n, axis in enumerate(axes)]
    first, second, third = turns
    if extrinsic:
        return multiply(third, multiply(second, first))
    return multiply(multiply(first, second), third)


@validated(angles=EULER_ANGLES, blocks=False, before=_in_scipys_order)
def euler_rate_jacobian(angles, seq, degrees=False):
    r"""The matrix J with :math:`\omega = J\,\dot{\boldsymbol\theta}`: Euler-angle rates to angular velocity.

    :math:`\omega` is the angular velocity in world axes. Column n of J is the world
    direction of the n-th turn's axis at these angles: for intrinsic ``ABC``,
    :math:`(e_A,\; R_A e_B,\; R_A R_B e_C)`; for extrinsic ``abc``,
    :math:`(R_c R_b e_a,\; R_c e_b,\; e_c)`. Where :math:`\det J = 0` a direction of
    turning cannot be reached by any angle rates: that is gimbal lock
    (:math:`\det J = \pm\cos\beta` for Tait–Bryan, :math:`\pm\sin\beta` for proper Euler). Numeric only.

    >>> J = euler_rate_jacobian([0.3, np.pi / 2, -0.2], "ZYX")
    >>> round(abs(float(np.linalg.det(J))), 12)       # pitch 90°: locked
    0.0
    """
    axes, extrinsic = parse_sequence(seq)
    if check_one_of(degrees, "degrees", (True, False)):
        angles = np.deg2rad(angles)
    turns = [_axis_turn(axis, angles[..., n]) for n, axis in enumerate(axes)]
    unit = np.eye(3, dtype=angles.dtype)
    if extrinsic:
        outer = multiply(turns[2], turns[1])
        columns = [rotate(outer, unit[axes[0]]), rotate(turns[2], unit[axes[1]]), np.broadcast_to(unit[axes[2]], angles.shape)]
    else:
        inner = multiply(turns[0], turns[1])
        columns = [np.broadcast_to(unit[axes[0]], angles.shape), rotate(turns[0], unit[axes[1]]), rotate(inner, unit[axes[2]])]
    return np.stack(columns, axis=-1)


def _sympy_pi():
    import sympy

    return sympy.pi


def _one_turn_wrapped(angle):
    """Angles in [-2π, 2π] moved into [-π, π) by adding or subtracting one turn.

    Exact, because subtracting 2π from a number within a factor two of it is, and
    with no branch or floor division per element: two to four times quicker than the
    usual ``(angle + π) % 2π - π``, which also rounds: it sends 1e-20 to 0, and the
    float just below -π to π.

    >>> _one_turn_wrapped(np.array([-4.0, -np.pi, 1e-20, 3.0, np.pi]))
    array([ 2.28318531e+00, -3.14159265e+00,  1.00000000e-20,  3.00000000e+00,
           -3.14159265e+00])
    """
    turns = (angle >= np.pi).astype(angle.dtype) - (angle < -np.pi)  # 1, 0 or -1
    return angle - 2 * np.pi * turns


@validated(q=NONZERO_QUATERNION, before=_in_scipys_order)
def to_euler(q, seq, degrees=False):
    r"""The Euler angles of q in the convention ``seq``, as SciPy returns them.

    Bernardes and Viollet's direct method (2022): permute q's components so that the
    sequence looks like a proper Euler one, then

    .. math:: \beta = 2\operatorname{atan2}\bigl(\sqrt{c^2+d^2}, \sqrt{a^2+b^2}\bigr),
              \quad \theta_\pm = \operatorname{atan2}(b, a) \pm \operatorname{atan2}(d, c)

    Ranges: first and third angles in :math:`[-\pi, \pi)`, the middle in
    :math:`[-\pi/2, \pi/2]` (Tait–Bryan) or :math:`[0, \pi]` (proper Euler).

    **Gimbal lock.** When the middle angle is within ``GIMBAL_LOCK_TOLERANCE`` of
    :math:`\pm\pi/2` (Tait–Bryan) or of 0 or π (proper Euler), the first and third axes
    coincide and only a sum or difference of their angles is defined. A
    ``GimbalLockWarning`` is issued, the third angle is set to 0, and the first takes
    the whole turn, so the angles still reproduce the rotation (as SciPy does).
    Numeric only (the branches of atan2 and the lock test need numbers).

    >>> np.round(to_euler(from_euler([10, 20, 30], "zyx", degrees=True), "zyx",
    ...                   degrees=True), 9)
    array([10., 20., 30.])
    """
    axes, extrinsic = parse_sequence(seq)
    w = q[..., 0]
    if not extrinsic:
        axes = axes[::-1]  # intrinsic ABC(a, b, c) is extrinsic cba(c, b, a)
    i, j, k = axes
    proper = i == k
    if proper:
        k = 3 - i - j  # the axis that the sequence does not name
    sign = (i - j) * (j - k) * (k - i) // 2  # +1 for a cyclic order x->y->z, else -1
    qi, qj, qk = q[..., i + 1], q[..., j + 1], sign * q[..., k + 1]
    if proper:
        a, b, c, d = w, qi, qj, qk
    else:
        a, b, c, d = w - qj, qi + qk, qj + w, qk - qi
    try:
        with np.errstate(under="raise"):  # a square below the smallest normal float loses digits
            middle = 2 * np.arctan2(np.sqrt(c * c + d * d), np.sqrt(a * a + b * b))
    except FloatingPointError:  # a, b, c or d below about 1e-154: np.hypot keeps every digit, 3x slower
        middle = 2 * np.arctan2(np.hypot(c, d), np.hypot(a, b))
    half_sum, half_difference = np.arctan2(b, a), np.arctan2(d, c)
    first, third = half_sum - half_difference, half_sum + half_difference

    at_zero = middle <= GIMBAL_LOCK_TOLERANCE  # middle is in [0, pi] here
    at_pi = middle >= np.pi - GIMBAL_LOCK_TOLERANCE
    locked = at_zero | at_pi
    if np.any(locked):
        # Give the whole turn to the user's first angle, which is the extrinsic first
        # angle here, or the extrinsic third one for an intrinsic sequence.
        if extrinsic:
            first = np.where(at_zero, 2 * half_sum, np.where(at_pi, -2 * half_difference, first))
            third = np.where(locked, 0.0, third)
        else:
            third = np.where(at_zero, 2 * half_sum, np.where(at_pi, 2 * half_difference, third))
            first = np.where(locked, 0.0, first)
    if not proper:
        third = sign * third
        middle = middle - np.pi / 2  # in [-pi/2, pi/2]; a proper middle angle stays in [0, pi]
    first, third = _one_turn_wrapped(first), _one_turn_wrapped(third)
    angles = np.stack([first, middle, third] if extrinsic else [third, middle, first], axis=-1)
    if np.any(locked):
        warnings.warn(
            f"gimbal lock in {seq!r}: the first and third axes line up, so only the sum "
            "or difference of their angles is defined; the third angle is set to 0",
            GimbalLockWarning,
            stacklevel=3,  # past the validating decorator, to the caller
        )
    return np.rad2deg(angles) if check_one_of(degrees, "degrees", (True, False)) else angles
