r"""Interpolating rotations: lerp, nlerp, slerp and squad.

``t`` is a scalar or an array. It broadcasts against the leading axes of the
quaternions, so one pair with ``t`` of shape (n,) gives a path of shape (n, 4), and
batches of n pairs with ``t`` of shape (n,) give one point each. For a path of every
pair in a batch, pass ``t[:, None]``.

q and −q are the same rotation but opposite points of the 3-sphere. Going from q0 to
q1 or to −q1 are two different paths: the short one (turning by less than 180°) and
the long one. ``nlerp`` and ``slerp`` take the short one by default.
"""

import numpy as np

from .algebra import exp, inverse, log, multiply, normalize
from .arrays import dot
from .validation import (
    NONZERO_QUATERNION,
    QUATERNION,
    SCALAR,
    check_angles,
    check_one_of,
    validated,
)


def _unit(q):
    """Normalise q, leaving quaternions that are already unit bit for bit as given."""
    length2, tolerance = dot(q, q), 4 * np.finfo(q.dtype).eps
    if length2.size == 0 or (length2.min() >= 1 - tolerance and length2.max() <= 1 + tolerance):
        return q
    already = np.abs(length2 - 1) <= tolerance
    return np.where(already[..., None], q, q / np.sqrt(length2)[..., None])


def _times_i(q):
    """q i, which is perpendicular to q on the 3-sphere: (w, x, y, z) i = (-x, w, z, -y)."""
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([-x, w, z, -y], axis=-1)


@validated(q0=QUATERNION, q1=QUATERNION, t=SCALAR, symbolic=True)
def lerp(q0, q1, t):
    r"""Plain linear interpolation :math:`(1 - t)\,q_0 + t\,q_1`, *not* normalised.

    Its length dips below 1 between the ends (to :math:`\cos(\Omega/2)` at the middle
    of an arc Ω), so it is not a rotation until normalised: see ``nlerp``.
    Symbols are welcome.

    >>> lerp([1, 0, 0, 0], [0, 0, 0, 1], 0.5)
    array([0.5, 0. , 0. , 0.5])
    """
    t = t[..., None]
    return (1 - t) * q0 + t * q1


def _shortest(q0, q1, shortest):
    if not shortest:
        return q1
    # q1 and -q1 are one rotation: go to the one on q0's side of the sphere
    return np.where(dot(q0, q1)[..., None] < 0, -q1, q1)


@validated(q0=NONZERO_QUATERNION, q1=NONZERO_QUATERNION, t=SCALAR)
def nlerp(q0, q1, t, shortest=True):
    r"""Normalised lerp: :math:`\dfrac{(1-t)\,q_0 + t\,q_1}{|(1-t)\,q_0 + t\,q_1|}`.

    On the sphere and cheap, but not at constant speed: faster in the middle. With
    ``shortest=True`` (default) q1 is replaced by −q1 when :math:`q_0 \cdot q_1 < 0`.
    Antipodal inputs with ``shortest=False`` pass through zero at some t: a ValueError.
    Numeric only.

    >>> np.round(nlerp([1, 0, 0, 0], [0, 0, 0, 1], 0.5), 4)
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    q0, q1, t = _unit(q0), _shortest(q0, _unit(q1), check_one_of(shortest, "shortest", (True, False))), t[..., None]
    chord = (1 - t) * q0 + t * q1
    length = np.sqrt(dot(chord, chord))
    if not np.all(length > 0):
        raise ValueError(
            "nlerp met the zero quaternion: from q to -q (shortest=False) the chord passes "
            "through 0, which has no direction; use slerp, or shortest=True"
        )
    return chord / length[..., None]


@validated(q0=NONZERO_QUATERNION, q1=NONZERO_QUATERNION, t=SCALAR)
def slerp(q0, q1, t, shortest=True):
    r"""Spherical linear interpolation: the great-circle arc from q0 to q1 at constant speed.

    .. math::

        \operatorname{slerp}(q_0, q_1; t)
        = \frac{\sin((1-t)\Omega)\,q_0 + \sin(t\Omega)\,q_1}{\sin\Omega}
        = q_0\,(q_0^{-1} q_1)^t, \qquad \cos\Omega = q_0 \cdot q_1

    It is evaluated in the equivalent form :math:`\cos(t\Omega)\,q_0 + \sin(t\Omega)\,p`,
    with p the unit quaternion perpendicular to q0 in the plane of q0 and q1, and
    :math:`\Omega = \operatorname{atan2}(|q_1 - (q_0\cdot q_1) q_0|,\; q_0 \cdot q_1)`: no
    division by a small :math:`\sin\Omega`, so nearly equal inputs give a finite, exact
    answer. Inputs are normalised first (the zero quaternion is a ValueError);
    unit inputs are used as given, so the ends are exact. Numeric only.

    ``shortest=True`` (default) interpolates to −q1 when :math:`q_0 \cdot q_1 < 0`: the
    shorter of the two turns, ending on −q1, the same rotation as q1. With
    ``shortest=False`` the path goes to q1 as given; for exactly antipodal inputs
    (q1 = −q0, a full 360° turn) every great circle is shortest, and this function
    takes the one through :math:`q_0\,i`: a 360° turn about the body's own x axis.
    At t = 0 and t = 1 the result is exactly q0 and q1 (or −q1 after the flip).

    >>> np.round(slerp([1, 0, 0, 0], [0, 0, 0, 1], 0.5), 4)     # half of a half turn
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    q0, q1, t = _unit(q0), _unit(q1), t[..., None]
    q1 = _shortest(q0, q1, check_one_of(shortest, "shortest", (True, False)))
    cosine = dot(q0, q1)[..., None]  # cos Ω
    perpendicular = q1 - cosine * q0  # sin Ω times p
    sine = np.sqrt(dot(perpendicular, perpendicular))[..., None]
    angle = np.arctan2(sine, cosine)  # Ω
    p = _direction(perpendicular, sine, q0)
    result = np.cos(t * angle) * q0 + np.sin(t * angle) * p
    return _exact_at_the_ends(result, t, q0, q1)


def _direction(perpendicular, sine, q0):
    """p = perpendicular / sin Ω; where q1 = ±q0 (sin Ω = 0) any perpendicular will do: q0 i."""
    with np.errstate(all="ignore"):
        p = perpendicular / sine
    return p if np.all(sine > 0) else np.where(sine > 0, p, _times_i(q0))


def _exact_at_the_ends(result, t, q0, q1):
    """q0 itself at t = 0 and q1 itself at t = 1, not their images through cos, sin and a rounding."""
    if np.any((t == 0) | (t == 1)):
        return np.where(t == 0, q0, np.where(t == 1, q1, result))
    return result


@validated(q0=NONZERO_QUATERNION, q1=NONZERO_QUATERNION, t=SCALAR, blocks=False)
def slerp_by_powers(q0, q1, t, shortest=True):
    r"""Slerp written as Shoemake wrote it, :math:`q_0\,(q_0^{-1} q_1)^t`, via exp and log.

    The same path as ``slerp``; kept for teaching and as a check of it (it costs a
    log and an exp per call). Numeric only.

    >>> bool(np.allclose(slerp_by_powers([1, 0, 0, 0], [0, 0, 0, 1], 0.3),
    ...                  slerp([1, 0, 0, 0], [0, 0, 0, 1], 0.3)))
    True
    """
    q0, q1 = normalize(q0), normalize(q1)
    q1 = _shortest(q0, q1, check_one_of(shortest, "shortest", (True, False)))
    step = log(multiply(inverse(q0), q1))
    return multiply(q0, exp(t[..., None] * step))


@validated(keys=NONZERO_QUATERNION, blocks=False)
def squad_control_points(keys):
    r"""Shoemake's inner quadrangle points :math:`s_i` for the keys :math:`q_i`.

    .. math:: s_i = q_i \exp\!\left(-\tfrac{1}{4}\left(\log(q_i^{-1} q_{i+1})
              + \log(q_i^{-1} q_{i-1})\right)\right)

    with :math:`s_0 = q_0` and :math:`s_{n-1} = q_{n-1}` at the ends. ``keys`` has shape
    (n, 4) with n ≥ 2; the keys are first made sign-consistent (each on the same side
    of the sphere as the one before), so every segment takes its short way. Numeric only.

    >>> from quatedu import from_axis_angle
    >>> keys = from_axis_angle([0, 0, 1], [0.0, 1.0, 2.0])   # evenly spaced turns about z
    >>> bool(np.allclose(squad_control_points(keys), keys))  # ... need no correction
    True
    """
    keys = _consistent_keys(keys)
    points = keys.copy()
    if len(keys) > 2:
        inner, before, after = keys[1:-1], keys[:-2], keys[2:]
        inner_inverse = inverse(inner)
        tangent = log(multiply(inner_inverse, after)) + log(multiply(inner_inverse, before))
        points[1:-1] = multiply(inner, exp(-tangent / 4))
    return points


def _consistent_keys(keys):
    keys = normalize(keys)
    if keys.ndim != 2 or len(keys) < 2:
        raise ValueError(
            f"keys must have shape (n, 4) with n >= 2 key quaternions; got {keys.shape}"
        )
    signs = np.sign(np.sum(keys[1:] * keys[:-1], axis=-1))
    signs[signs == 0] = 1
    flips = np.concatenate([np.ones(1, signs.dtype), np.cumprod(signs)])
    return keys * flips[:, None]


@validated(keys=NONZERO_QUATERNION, blocks=False)
def squad(keys, t):
    r"""Smooth interpolation through a sequence of key quaternions (Shoemake 1987).

    ``t`` runs from 0 (the first key) to n − 1 (the last); segment i covers
    :math:`[i, i + 1]` with local parameter h:

    .. math:: \operatorname{squad} = \operatorname{slerp}\bigl(\operatorname{slerp}(q_i, q_{i+1}; h),\;
              \operatorname{slerp}(s_i, s_{i+1}; h);\; 2h(1 - h)\bigr)

    It passes through every key, and unlike piecewise slerp its angular velocity is
    continuous at the keys. The result has shape ``np.shape(t) + (4,)``. Numeric only.

    >>> from quatedu import from_axis_angle
    >>> keys = from_axis_angle([0, 0, 1], [0.0, 1.0, 2.0])
    >>> bool(np.allclose(squad(keys, 1.0), keys[1]))
    True
    """
    keys = _consistent_keys(keys)
    points = squad_control_points(keys)
    t = check_angles(t, "t")
    if np.any((t < 0) | (t > len(keys) - 1)):
        raise ValueError(f"t must lie in [0, {len(keys) - 1}] for {len(keys)} keys")
    segment = np.minimum(np.floor(t).astype(int), len(keys) - 2)
    h = t - segment.astype(t.dtype)
    along_keys = slerp(keys[segment], keys[segment + 1], h, shortest=False)
    along_points = slerp(points[segment], points[segment + 1], h, shortest=False)
    return slerp(along_keys, along_points, 2 * h * (1 - h), shortest=False)


@validated(path=NONZERO_QUATERNION, t=SCALAR, blocks=False)
def angular_speed(path, t):
    r"""The angular speed (radians per unit of t) along sampled rotations ``path`` at ``t``.

    Estimated between neighbouring samples, :math:`\omega_k \approx \theta(q_k, q_{k+1}) / (t_{k+1} - t_k)`,
    and reported at the midpoints of t, so it has one entry fewer than ``t``. ``path``
    has shape (n, 4) and ``t`` shape (n,), with n ≥ 2 and no two equal times. Numeric only.

    >>> t = np.linspace(0, 1, 5)
    >>> speed, _ = angular_speed(slerp([1, 0, 0, 0], [0, 0, 0, 1], t), t)   # a 180° turn
    >>> bool(np.allclose(speed, np.pi))                                        # at constant speed
    True
    """
    from .rotation import angle_between

    if path.ndim != 2 or len(path) < 2 or t.shape != path.shape[:1] or np.any(np.diff(t) == 0):
        raise ValueError(
            f"path has shape {path.shape} and t shape {t.shape}; angular_speed takes a path of "
            "shape (n, 4) sampled at n >= 2 distinct times t of shape (n,)"
        )
    return angle_between(path[:-1], path[1:]) / np.diff(t), (t[:-1] + t[1:]) / 2
