r"""Hamilton's algebra: the product, conjugate, norm, inverse, exp, log and powers.

A quaternion :math:`q = w + x\,i + y\,j + z\,k` is stored as the array ``(w, x, y, z)``
(scalar first). Hamilton's rules :math:`i^2 = j^2 = k^2 = ijk = -1` fix the product;
everything else follows from it.
"""

import contextlib

import numpy as np

from . import arrays
from .arrays import as_components, blockwise, is_symbolic, leading_shape, sqrt, stack, unstack


def _quaternions(*named, symbolic=None):
    """Read quaternion arguments given as ``(value, name)`` pairs."""
    if symbolic is None:
        symbolic = is_symbolic(*(value for value, _ in named))
    arrays = [as_components(value, 4, name, symbolic) for value, name in named]
    leading_shape(*zip(arrays, (name for _, name in named)))
    return arrays


def multiply(p, q):
    r"""The Hamilton product :math:`pq`.

    .. math::

        pq = (p_w q_w - \mathbf{p}\cdot\mathbf{q},\;
              p_w \mathbf{q} + q_w \mathbf{p} + \mathbf{p}\times\mathbf{q})

    written out component by component below. The product is associative but not
    commutative. As rotations, ``multiply(q2, q1)`` means "first q1, then q2": the
    right-hand factor acts first.

    >>> i, j, k = np.eye(4)[1:]
    >>> multiply(i, j)        # ij = k
    array([0., 0., 0., 1.])
    >>> multiply(j, i)        # ji = -k: the order matters
    array([ 0.,  0.,  0., -1.])
    """
    p, q = _quaternions((p, "p"), (q, "q"))
    return _hamilton_product(p, q)


@blockwise(1, 1)
def _hamilton_product(p, q):
    pw, px, py, pz = unstack(p)
    qw, qx, qy, qz = unstack(q)
    return stack(
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
    )


def conjugate(q):
    r"""The conjugate :math:`q^* = (w, -x, -y, -z)`; it reverses products, :math:`(pq)^* = q^* p^*`.

    >>> conjugate([1, 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    (q,) = _quaternions((q, "q"))
    w, x, y, z = unstack(q)
    return stack(w, -x, -y, -z)


def squared_norm(q):
    r"""The squared length :math:`w^2 + x^2 + y^2 + z^2 = q q^*`.

    Some texts (and numpy-quaternion's ``norm()``) call this the norm; here the norm
    is its square root.

    >>> squared_norm([1, 2, 3, 4])
    np.float64(30.0)
    """
    (q,) = _quaternions((q, "q"))
    return _squared_norm(q)


def _squared_norm(q):
    w, x, y, z = unstack(q)
    return w * w + x * x + y * y + z * z


def norm(q):
    r"""The length :math:`|q| = \sqrt{w^2 + x^2 + y^2 + z^2}`; it is multiplicative, :math:`|pq| = |p||q|`.

    >>> round(float(norm([1, 2, 3, 4])), 3)   # sqrt(30)
    5.477
    """
    return sqrt(squared_norm(q))


def _require_nonzero(length, q, action):
    if isinstance(length, float) and length != 0 or is_symbolic(length):
        return
    zero = np.asarray(length) == 0
    if np.any(zero):
        where = "" if np.ndim(zero) == 0 else f" at index {tuple(map(int, np.argwhere(zero)[0]))}"
        raise ValueError(
            f"cannot {action} the zero quaternion (0, 0, 0, 0){where}: it has no "
            "direction and no inverse; any non-zero quaternion is accepted"
        )


@contextlib.contextmanager
def reporting_zero_quaternions(q, action):
    """Run a formula that divides by |q|²; if it meets the zero quaternion, say where.

    The division itself is the check (numpy raises instead of returning inf), so a
    batch costs no extra pass unless it does hold a zero quaternion.
    """
    try:
        with np.errstate(divide="raise"):
            yield
    except FloatingPointError:
        _require_nonzero(squared_norm(q), q, action)
        raise


def inverse(q):
    r"""The inverse :math:`q^{-1} = q^* / |q|^2`, so that :math:`q q^{-1} = 1`.

    For a unit quaternion the inverse is the conjugate. The zero quaternion has no
    inverse: a ValueError says so.

    >>> inverse([0, 0, 0, 2])    # (2k)^-1 = -k/2
    array([ 0. , -0. , -0. , -0.5])
    """
    (q,) = _quaternions((q, "q"))
    length2 = _squared_norm(q)
    _require_nonzero(length2, q, "invert")
    return conjugate(q) / np.asarray(length2)[..., None]


def normalize(q):
    r"""The unit quaternion :math:`q / |q|`: same direction, length one.

    The zero quaternion and non-finite components are a ValueError, never a NaN.

    >>> normalize([0, 3, 0, 4])
    array([0. , 0.6, 0. , 0.8])
    """
    (q,) = _quaternions((q, "q"))
    if not is_symbolic(q) and not np.isfinite(q).all():
        raise ValueError(
            "cannot normalise a quaternion with non-finite components (nan or inf); "
            f"got {q if q.ndim == 1 else 'a batch containing one'}"
        )
    length = sqrt(_squared_norm(q))
    _require_nonzero(length, q, "normalise")
    return q / np.asarray(length)[..., None]


def _vector_length(q):
    _, x, y, z = unstack(q)
    return np.sqrt(x * x + y * y + z * z)


def exp(q):
    r"""The exponential :math:`e^{q} = e^{w}\,(\cos|\mathbf{v}|,\; \sin|\mathbf{v}|\,\hat{\mathbf{v}})`.

    For a pure quaternion :math:`\tfrac{\theta}{2}\hat{n}` this is the unit quaternion
    of a turn by :math:`\theta` about :math:`\hat{n}`. Finite for a zero vector part
    (``sin|v|/|v|`` is evaluated as a sinc).

    >>> np.round(exp([0, 0, 0, np.pi / 4]), 4)    # a quarter turn about z
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    (q,) = _quaternions((q, "q"), symbolic=False)
    w, x, y, z = unstack(q)
    angle = _vector_length(q)
    scale = np.exp(w)
    vector_scale = scale * np.sinc(angle / np.pi)  # sin|v| / |v|, finite at 0
    return stack(scale * np.cos(angle), vector_scale * x, vector_scale * y, vector_scale * z)


def log(q):
    r"""The principal logarithm :math:`\log q = (\ln|q|,\; \operatorname{atan2}(|\mathbf{v}|, w)\,\hat{\mathbf{v}})`.

    The vector part has length in :math:`[0, \pi]`, so :math:`\exp(\log q) = q`. For a
    negative real quaternion (vector part zero, :math:`w < 0`) every axis is equally
    good; this function returns the one along :math:`i`, :math:`(\ln|w|, \pi, 0, 0)`.
    The zero quaternion has no logarithm: a ValueError.

    >>> np.round(log([np.cos(0.3), 0, np.sin(0.3), 0]), 12)
    array([0. , 0. , 0.3, 0. ])
    """
    (q,) = _quaternions((q, "q"), symbolic=False)
    length = norm(q)
    _require_nonzero(length, q, "take the logarithm of")
    w, x, y, z = unstack(q)
    vector_length = _vector_length(q)
    angle = np.arctan2(vector_length, w)
    has_axis = vector_length > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        # atan2(|v|, w)/|v| tends to 1/w as |v| -> 0 with w > 0
        factor = np.where(has_axis, angle / vector_length, 1.0 / w)
    negative_real = ~has_axis & (w < 0)
    factor = np.where(negative_real, 0.0, factor)
    return stack(
        np.log(length),
        np.where(negative_real, np.pi, factor * x),
        factor * y,
        factor * z,
    )


def power(q, t):
    r"""The power :math:`q^t = \exp(t \log q)`, for a real exponent ``t``.

    For a unit quaternion of a turn by :math:`\theta`, :math:`q^t` is the turn by
    :math:`t\theta` about the same axis. ``t`` broadcasts against the leading axes of q.

    >>> half_turn_z = [0, 0, 0, 1]
    >>> np.round(power(half_turn_z, 0.5), 4)      # the square root: a quarter turn
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    t = np.asarray(t, dtype=float)
    return exp(t[..., None] * log(q))


def dot(p, q):
    r"""The 4-D dot product :math:`p \cdot q = p_w q_w + p_x q_x + p_y q_y + p_z q_z`.

    For unit quaternions it is the cosine of the angle between them on the 3-sphere,
    which is half the angle of the rotation from p to q.

    >>> dot([1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5])
    np.float64(0.5)
    """
    p, q = _quaternions((p, "p"), (q, "q"))
    return arrays.dot(p, q)
