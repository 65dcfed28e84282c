r"""Rotation vectors, angular velocity, and integrating a gyroscope's readings.

The exponential turns a rotation vector :math:`\boldsymbol\theta = \theta\hat n` (radians)
into the unit quaternion of that turn, exactly as :math:`e^{i\theta}` turns the plane:

.. math:: q = \exp\bigl(\tfrac12 \boldsymbol\theta\bigr)
            = \bigl(\cos\tfrac{\theta}{2},\; \sin\tfrac{\theta}{2}\,\hat n\bigr),

with the vector read as the pure quaternion :math:`(0, \boldsymbol\theta)`; the half comes
from the sandwich :math:`q v q^*`. A body turning at the angular velocity
:math:`\boldsymbol\omega` (rad/s) has the attitude rate

.. math:: \dot q = \tfrac12\,\boldsymbol\omega\,q \quad\text{(ω in world axes)}, \qquad
          \dot q = \tfrac12\,q\,\boldsymbol\omega \quad\text{(ω in body axes, as a gyroscope reads it)}.

World-frame rates multiply from the left, body-frame rates from the right, as in
``multiply(q2, q1)`` = first q1, then q2. Quaternions are scalar first ``(w, x, y, z)``;
SciPy's ``Rotation`` wants ``scalar_first=True`` to agree.
"""

import numpy as np

from .algebra import conjugate, exp, log, multiply
from .arrays import (
    as_components,
    as_scalars,
    cos,
    is_symbolic,
    leading_shape,
    sin,
    sqrt,
    stack,
    unstack,
)
from .validation import call_back, check_broadcast, validated

FRAMES = ("world", "body")
METHODS = ("exponential", "euler", "rk4")


# --- reading the inputs -----------------------------------------------------------------


def _where(bad):
    return "" if np.ndim(bad) == 0 else f" at index {tuple(int(i) for i in np.argwhere(bad)[0])}"


def _finite(array, name, what):
    if not is_symbolic(array) and not np.all(np.isfinite(array)):
        bad = ~np.all(np.isfinite(array), axis=-1)
        raise ValueError(f"{name} must be finite; got nan or inf{_where(bad)} ({what})")
    return array


def _numbers_only(value, name):
    if is_symbolic(value):
        raise ValueError(
            f"{name} must hold numbers here: this function needs a numeric answer "
            "(from_rotation_vector, derivative and coning_motion accept sympy symbols)"
        )


def _vectors(value, name, symbolic=False):
    if not symbolic:
        _numbers_only(value, name)
    vector = as_components(value, 3, name, symbolic and is_symbolic(value))
    return _finite(vector, name, "any real 3-vector is accepted")


def _attitudes(value, name, symbolic=False):
    if not symbolic:
        _numbers_only(value, name)
    q = as_components(value, 4, name, symbolic and is_symbolic(value))
    q = _finite(q, name, "any finite (w, x, y, z) is accepted")
    zero = np.all(q == 0, axis=-1) if not is_symbolic(q) else False
    if np.any(zero):
        raise ValueError(
            f"{name} must be a non-zero quaternion; got (0, 0, 0, 0){_where(zero)}, "
            "which is no attitude (any non-zero (w, x, y, z) is accepted)"
        )
    return q


def _time_steps(dt, name="dt"):
    _numbers_only(dt, name)
    dt = as_scalars(dt, name)
    bad = ~(np.isfinite(dt) & (dt > 0))
    if np.any(bad):
        first = float(dt[bad].flat[0])
        raise ValueError(f"{name} must be a positive finite time step; got {first!r}{_where(bad)}")
    return dt


def _choice(value, name, accepted):
    if not isinstance(value, str) or value not in accepted:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, accepted))}; got {value!r}")
    return value


def _scalars(value, name, symbolic=False):
    value = as_scalars(value, name, symbolic)
    return _finite(value[..., None], name, "any real number is accepted")[..., 0]


def _unit(q):
    return q / np.sqrt(np.sum(q * q, axis=-1, keepdims=True))


def _pure(vector):
    """The pure quaternion (0, v) of a 3-vector, so that ω can stand in a product."""
    return np.concatenate([np.zeros_like(vector[..., :1]), vector], axis=-1)


# --- rotation vectors -------------------------------------------------------------------


@validated()
def from_rotation_vector(rotvec):
    r"""The unit quaternion of the turn :math:`\boldsymbol\theta = \theta\hat n` (radians).

    .. math:: q = \exp\bigl(0, \tfrac12\boldsymbol\theta\bigr)
                = \Bigl(\cos\tfrac{\theta}{2},\; \frac{\sin(\theta/2)}{\theta}\,\boldsymbol\theta\Bigr),
              \qquad \theta = |\boldsymbol\theta|

    Numbers go through ``algebra.exp``, whose :math:`\sin(\theta/2)/\theta` is a sinc, so
    the zero vector gives the identity and tiny angles keep every digit. No wrapping:
    :math:`\theta\hat n` and :math:`(\theta + 2\pi)\hat n` give q and −q, one rotation.
    Symbols are welcome (the formula written out).

    >>> np.round(from_rotation_vector([0, 0, np.pi / 2]), 4)      # quarter turn about z
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> import sympy as sp
    >>> theta = sp.Symbol("theta", positive=True)
    >>> from_rotation_vector([0, 0, theta])
    array([cos(theta/2), 0, 0, sin(theta/2)], dtype=object)
    """
    rotvec = _vectors(rotvec, "rotvec", symbolic=True)
    if not is_symbolic(rotvec):
        return exp(_pure(rotvec / 2))  # half angle, because q acts from both sides
    x, y, z = unstack(rotvec)
    angle = sqrt(x * x + y * y + z * z)
    scale = sin(angle / 2) / angle
    return stack(cos(angle / 2), scale * x, scale * y, scale * z)


def _canonical(q):
    """q or −q, whichever has its first non-zero component positive: w > 0 if it can."""
    first = np.take_along_axis(q, np.argmax(q != 0, axis=-1)[..., None], axis=-1)
    return np.where(first < 0, -q, q)


@validated()
def to_rotation_vector(q):
    r"""The rotation vector :math:`\theta\hat n`, :math:`0 \le \theta \le \pi`, of the rotation q.

    .. math:: \boldsymbol\theta = 2\,\operatorname{vec}(\log q)
              = 2\,\operatorname{atan2}(|\mathbf{v}|, w)\,\frac{\mathbf{v}}{|\mathbf{v}|}
              \quad\text{with the sign of } q \text{ chosen so that } w \ge 0.

    q is normalised first. ``atan2`` (inside ``algebra.log``) is accurate at both ends:
    no 0/0 at the identity (which gives the zero vector) and no lost digits near π.
    Numeric only.
    A half turn (w = 0) has two answers, :math:`\pm\pi\hat n`; this function returns the
    one whose first non-zero component is positive, so that q and −q always give the same
    vector, as SciPy's ``as_rotvec`` does.

    >>> to_rotation_vector([0, 0, 0, -1]) + 0.0          # a half turn about z: +π ẑ, not −π ẑ
    array([0.        , 0.        , 3.14159265])
    """
    return _rotation_vector(_unit(_attitudes(q, "q")))


def _rotation_vector(q):
    """The rotation vector of the unit quaternion q, 2 vec(log q) of whichever of q and −q is canonical:
    ``to_rotation_vector`` once its input is read, and ``angular_velocity``'s step."""
    with np.errstate(over="ignore"):  # algebra.log's unused 1/w branch overflows for a subnormal w
        return 2 * log(_canonical(q))[..., 1:]


# --- angular velocity -------------------------------------------------------------------


@validated()
def angular_velocity(q0, q1, dt, frame="world"):
    r"""The constant angular velocity (rad/s) that takes attitude q0 to q1 in time dt.

    .. math:: \boldsymbol\omega_{\text{world}} = \frac{\boldsymbol\theta(q_1 q_0^*)}{\Delta t},
              \qquad \boldsymbol\omega_{\text{body}} = \frac{\boldsymbol\theta(q_0^* q_1)}{\Delta t}

    with :math:`\boldsymbol\theta` = ``to_rotation_vector``, so the turn is the short one
    (at most π); for a half turn, see ``to_rotation_vector``. The two answers are the
    same vector seen in two frames: :math:`\boldsymbol\omega_{\text{world}} = R(q_0)\,
    \boldsymbol\omega_{\text{body}}`. It inverts the exponential step of ``integrate``.

    Numeric only.

    >>> angular_velocity([1, 0, 0, 0], from_rotation_vector([0, 0, 0.2]), dt=0.1)
    array([0., 0., 2.])
    """
    python_number = isinstance(dt, (int, float))
    q0, q1, dt = _attitudes(q0, "q0"), _attitudes(q1, "q1"), _time_steps(dt)
    leading_shape((q0, "q0"), (q1, "q1"), (dt[..., None], "dt"))
    frame = _choice(frame, "frame", FRAMES)
    q0, q1 = _unit(q0), _unit(q1)
    # (read and checked above: the step goes to the formula itself, not through to_rotation_vector's reading again)
    step = _rotation_vector(_unit(multiply(q1, conjugate(q0)) if frame == "world" else multiply(conjugate(q0), q1)))
    if python_number:  # a plain dt takes the quaternions' precision (float32 kept), as numpy's own scalars do
        dt = dt.astype(step.dtype)
    return step / dt[..., None]


@validated()
def derivative(q, omega, frame="world"):
    r"""The attitude rate :math:`\dot q` of a body turning at angular velocity ω (rad/s).

    .. math:: \dot q = \tfrac12\,(0, \boldsymbol\omega)\,q \;\text{(world)}, \qquad
              \dot q = \tfrac12\,q\,(0, \boldsymbol\omega) \;\text{(body)}

    q is used as given (the formula is linear in q), so it also runs on sympy symbols:
    a chapter can read off the 4×4 matrix of :math:`\dot q = \tfrac12\Omega(\omega)\,q`.

    >>> derivative([1, 0, 0, 0], [0, 0, 2])              # about z at 2 rad/s
    array([0., 0., 0., 1.])
    """
    q, omega = _attitudes(q, "q", symbolic=True), _vectors(omega, "omega", symbolic=True)
    leading_shape((q, "q"), (omega, "omega"))
    frame = _choice(frame, "frame", FRAMES)
    return _derivative(q, omega, frame)


def _derivative(q, omega, frame):
    return (multiply(_pure(omega), q) if frame == "world" else multiply(q, _pure(omega))) / 2


# --- integrating ------------------------------------------------------------------------


def _step(q, rate, start, dt, method, frame, renormalize):
    """One step from the time ``start`` to ``start + dt``; ``rate(s)`` is ω at the time s."""
    h = dt[..., None]
    if method == "exponential":  # exact for constant ω: exp(ω dt / 2), from the frame's side
        turn = from_rotation_vector(rate(start + dt / 2) * h)
        q = multiply(turn, q) if frame == "world" else multiply(q, turn)
    elif method == "euler":
        q = q + h * _derivative(q, rate(start), frame)
    else:  # classical Runge–Kutta; the midpoint rate serves twice
        middle = rate(start + dt / 2)
        k1 = _derivative(q, rate(start), frame)
        k2 = _derivative(q + h / 2 * k1, middle, frame)
        k3 = _derivative(q + h / 2 * k2, middle, frame)
        k4 = _derivative(q + h * k3, rate(start + dt), frame)
        q = q + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return _unit(q) if renormalize else q


@validated()
def integrate(q, omega, dt, method="exponential", frame="world", renormalize=True):
    r"""Advance the attitude q by one step dt at the constant angular velocity ω (rad/s).

    - ``"exponential"``: :math:`q \leftarrow \exp(\tfrac12\boldsymbol\omega\,\Delta t)\,q`
      (world) or :math:`q\,\exp(\tfrac12\boldsymbol\omega\,\Delta t)` (body): exact for
      constant ω, whatever the step.
    - ``"euler"``: :math:`q \leftarrow q + \Delta t\,\dot q` (first order). Unrenormalised,
      each step multiplies the norm by :math:`\sqrt{1 + a^2}`, with
      :math:`a = |\boldsymbol\omega|\Delta t/2`: the attitude leaves the sphere.
    - ``"rk4"``: the classical Runge–Kutta step on :math:`\dot q` (fourth order). For
      constant ω it is the Taylor polynomial of degree 4 of the exponential, and
      unrenormalised it shrinks the norm a little: by :math:`\sqrt{1 - a^6/72 + a^8/576}`.

    With ``renormalize=True`` (the default) the result is divided by its norm, for every
    method (for the exponential step that changes only the rounding); pass False to watch
    the norm drift. See ``integrate_signal`` for an ω that varies in time.

    >>> quarter_turn = integrate([1, 0, 0, 0], [0, 0, np.pi / 2], dt=1.0)
    >>> np.round(quarter_turn, 4)
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    q, omega, dt = _attitudes(q, "q"), _vectors(omega, "omega"), _time_steps(dt)
    leading_shape((q, "q"), (omega, "omega"), (dt[..., None], "dt"))
    method, frame = _choice(method, "method", METHODS), _choice(frame, "frame", FRAMES)
    return _step(q, lambda s: omega, 0.0, dt, method, frame, renormalize)


@validated()
def integrate_signal(q0, omega_of_t, t, method="exponential", frame="world", renormalize=True):
    r"""Integrate a time-varying angular velocity along the time grid t, from q(t[0]) = q0.

    ``omega_of_t(s)`` returns ω (rad/s, shape (..., 3)) at the time s, in the given frame.
    Each step from t[n] to t[n+1] calls it where its method needs it: ``"euler"`` at the
    start, ``"exponential"`` at the midpoint (exact for constant ω, second order
    otherwise), ``"rk4"`` at the start, the midpoint and the end. With
    ``renormalize=True`` (the default) every step ends on the unit sphere.

    Returns the attitudes at every time of t, shape (len(t), ..., 4), the first being q0.
    The steps run one after another in a Python loop: each needs the one before.

    >>> t = np.linspace(0, 1, 11)
    >>> path = integrate_signal([1, 0, 0, 0], lambda s: [0, 0, np.pi], t)    # half a turn
    >>> np.round(path[-1], 12) + 0.0
    array([0., 0., 0., 1.])
    """
    q = _attitudes(q0, "q0")
    _numbers_only(t, "t")
    t = as_scalars(t, "t")
    if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)):
        raise ValueError(f"t must be a 1-D array of finite times; got shape {t.shape}")
    _time_steps(np.diff(t), "each step t[n+1] - t[n]")
    if not callable(omega_of_t):
        raise ValueError(  # noqa: TRY004  (quatedu reports every bad argument as a ValueError)
            "omega_of_t must be a function of time returning (..., 3); "
            f"got {type(omega_of_t).__name__} (for a constant ω, use lambda s: omega)"
        )
    method, frame = _choice(method, "method", METHODS), _choice(frame, "frame", FRAMES)

    def read_rate(s):
        omega = _vectors(call_back(omega_of_t, s), f"omega_of_t({s:g})")
        leading_shape((q, "q0"), (omega, f"omega_of_t({s:g})"))
        return omega

    path = [q]
    for start, dt in zip(t[:-1], np.diff(t)):
        path.append(_step(path[-1], read_rate, start, dt, method, frame, renormalize))
    return np.stack(np.broadcast_arrays(*path))


# --- a motion with an exact answer: coning ------------------------------------------------


@validated()
def coning_motion(t, half_angle, angular_frequency):
    r"""Coning, the classic test of a strapdown gyroscope integrator: ω(t) and the exact q(t).

    A fixed turn by :math:`\beta` about an axis that circles the horizontal plane at the
    angular frequency :math:`\Omega` (rad/s):

    .. math:: q(t) = q_z(\Omega t)\,q_x(\beta)\,q_z(-\Omega t)
                   = \bigl(\cos\tfrac{\beta}{2},\; \sin\tfrac{\beta}{2}\cos\Omega t,\;
                     \sin\tfrac{\beta}{2}\sin\Omega t,\; 0\bigr).

    The body's z axis sweeps a cone of half-angle β (``half_angle``, radians) about the
    world z axis, once every :math:`2\pi/\Omega`. Since :math:`\dot q = \tfrac{\Omega}{2}(k q - q k)`,
    the body-frame angular velocity :math:`2 q^* \dot q` is

    .. math:: \boldsymbol\omega(t) = \Omega\,\bigl(-\sin\beta\,\sin\Omega t,\;
              \sin\beta\,\cos\Omega t,\; \cos\beta - 1\bigr).

    The gyroscopes read a constant z rate :math:`-\Omega(1 - \cos\beta)`, so the sum of
    their readings over one period is not zero, yet the attitude comes back to where it
    started: rotations do not add. Returns ``(omega, q)``, of shapes (..., 3) and
    (..., 4) for t (and the parameters) of shape (...). Symbols are welcome.

    >>> omega, q = coning_motion(0.0, half_angle=np.pi / 2, angular_frequency=1.0)
    >>> np.round(omega, 12) + 0.0, np.round(q, 4)
    (array([ 0.,  1., -1.]), array([0.7071, 0.7071, 0.    , 0.    ]))
    """
    symbolic = is_symbolic(t, half_angle, angular_frequency)
    t = _scalars(t, "t", symbolic)
    beta = _scalars(half_angle, "half_angle", symbolic)
    frequency = _scalars(angular_frequency, "angular_frequency", symbolic)
    check_broadcast(t=(t, 0), half_angle=(beta, 0), angular_frequency=(frequency, 0))
    phase = frequency * t
    omega = stack(
        -frequency * sin(beta) * sin(phase),
        frequency * sin(beta) * cos(phase),
        frequency * (cos(beta) - 1),
    )
    q = stack(cos(beta / 2), sin(beta / 2) * cos(phase), sin(beta / 2) * sin(phase), 0 * phase)
    return omega, q
