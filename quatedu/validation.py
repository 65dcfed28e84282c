r"""How quatedu checks what it is given, before any formula runs.

Every public function of the library reads its arguments through the validators here,
so bad input gets one kind of answer everywhere: a ``ValueError`` that names the
argument, says what was wrong (with the index of the first bad element of a batch)
and what is accepted. Never a silent NaN, never a raw numpy or ``TypeError``.

>>> check_quaternion([1, 0, float("nan"), 0])
Traceback (most recent call last):
...
ValueError: q is [ 1.  0. nan  0.], which is non-finite (nan or inf); q must be a quaternion (w, x, y, z) of finite real numbers, or an array of them with shape (..., 4)

What the validators accept
--------------------------
- **Numbers**: integers and booleans become float64; **float32 (and other float
  dtypes) are kept**, so that chapter 15 can study float32 rounding, and the result
  of a formula has the dtype of its inputs. NaN and ±inf are refused.
- **Shapes**: the last axis holds the components (4 for a quaternion, 3 for a vector,
  3×3 for a matrix); the leading axes broadcast as in numpy (``check_broadcast``).
- **Symbols**: with ``symbolic=True`` an input holding sympy expressions becomes an
  object array and the values are not checked (sympy decides what a symbol may be).
  With ``symbolic=False`` the function is *numeric only*: sympy *numbers* are
  converted to floats, free symbols are refused, saying so.
- **Scale**: a quaternion used as a rotation or divisor (``nonzero=True``) must have
  :math:`|q|^2` in the normal range of its dtype: the zero quaternion, and ones so
  small or so large that :math:`|q|^2` underflows or overflows, are refused. Its
  length does not matter to the rotation, so scaling it towards 1 is always the fix.

The decorator ``validated`` reads the named arguments of a function this way, checks
that they broadcast, evaluates the body (in blocks for big batches, see
``BLOCK_SIZE``) and turns a floating-point overflow inside it into a ValueError. The
body of the decorated function is then only its formula, which ``qe.slerp??`` shows.
"""

import contextvars
import functools
import inspect
import math
import sys
import threading

import numpy as np

#: Large numeric batches are evaluated in blocks of this many elements (see ``validated``).
BLOCK_SIZE = 1 << 15

#: How far R Rᵀ may be from the identity (Frobenius norm) in ``check_rotation_matrix``.
#: A rotation matrix has entries of size 1, so this tolerance is relative already.
ORTHOGONALITY_TOLERANCE = 1e-6


# --- reading numbers ----------------------------------------------------------------------


def is_symbolic(*values):
    """True when any value is a sympy expression or an object array (of expressions).

    Without sympy imported nothing can be a sympy expression, so this costs no import.

    >>> import sympy as sp
    >>> is_symbolic([1.0, 2.0]), is_symbolic([sp.Symbol("w"), 0, 0, 0])
    (False, True)
    """
    sympy = sys.modules.get("sympy")
    for value in values:
        if isinstance(value, np.ndarray):  # the common cases first: they cost nothing
            if value.dtype == object:
                return True
        elif isinstance(value, (float, int)) or value is None or isinstance(value, str):
            continue
        elif sympy is not None and isinstance(value, sympy.Basic):
            return True
        elif isinstance(value, (list, tuple)) and sympy is not None and _holds_sympy(value, sympy):
            return True
    return False


def _holds_sympy(value, sympy):
    for item in value:
        if isinstance(item, sympy.Basic):
            return True
        if isinstance(item, (list, tuple)) and _holds_sympy(item, sympy):
            return True
    return False


def _array(value, name, accepted, symbolic, function):
    """``value`` as a float array (or an object array of expressions), else a ValueError."""
    try:
        array = np.asarray(value)
    except (ValueError, TypeError):  # ragged nesting, or something numpy cannot hold
        raise ValueError(
            f"{name} could not be read as an array (ragged or of mixed kinds: {value!r:.80}); "
            f"{name} must be {accepted}"
        ) from None
    kind = array.dtype.kind
    if kind == "f":
        return array
    if kind in "biu":
        return array.astype(np.float64)
    if kind == "O":
        sympy = sys.modules.get("sympy")
        if symbolic and sympy is not None and _holds_sympy(array.flat, sympy):
            return array
        try:
            return array.astype(np.float64)  # sympy numbers, Python numbers
        except (TypeError, ValueError):
            who = f"{function} is numeric only" if function else "this is numeric only"
            raise ValueError(
                f"{name} holds sympy expressions (or other objects), but {who}; {name} must be "
                f"{accepted}. Substitute numbers first (expr.subs(...)), or see the "
                "functions that accept symbols (from_axis_angle, multiply, rotate, to_matrix, …)"
            ) from None
    raise ValueError(f"{name} holds dtype {array.dtype}, not real numbers; {name} must be {accepted}")


def _index(mask):
    """The index of the first True entry of ``mask`` (a tuple of ints)."""
    return tuple(int(i) for i in np.argwhere(mask)[0])


def _at(name, array, bad):
    """``name`` and the element where ``bad`` (over the leading axes) is first True."""
    if bad.ndim == 0:
        return name, array
    where = _index(bad)
    return f"{name} at index {where}", array[where]


def _all_finite(array):
    """True when every entry is finite: one vectorised pass, and no warning for any value."""
    if array.ndim == 0:
        return math.isfinite(array)
    if array.ndim == 1 and array.size <= 16:  # one element: Python's floats are quicker here
        return all(map(math.isfinite, array.tolist()))
    if array.size > 4096:  # a batch: one sum, no temporary array
        with np.errstate(all="ignore"):
            if math.isfinite(np.add.reduce(array, axis=None)):  # nan, inf propagate; overflow can fool it...
                return True
    return bool(np.isfinite(array).all())  # ...so look closer before refusing


def _refuse_non_finite(array, name, accepted, core):
    bad = ~np.isfinite(array)
    for _ in range(core):
        bad = bad.any(axis=-1)
    where, element = _at(name, array, bad)
    raise ValueError(f"{where} is {element}, which is non-finite (nan or inf); {name} must be {accepted}")


def _require_shape(array, name, shape, holding):
    if array.ndim < len(shape) - 1 or any(want is not None and n != want for n, want in zip(array.shape[::-1], shape[:0:-1])):
        written = "(" + ", ".join("..." if n is Ellipsis else "n" if n is None else str(n) for n in shape) + ")"
        raise ValueError(f"{name} must have shape {written} with {holding}; got shape {array.shape}")


# --- the kinds of argument ----------------------------------------------------------------


class Kind:
    """One kind of argument: how it is read, its trailing (core) axes, and its value checks.

    ``core`` is the number of trailing axes that make one element (1 for a quaternion
    or vector, 2 for a matrix, 0 for a scalar such as an angle or t); the leading axes
    broadcast. ``check`` is vectorised and runs on whole batches or on their blocks.
    """

    core = 1
    shape = (...,)  # written as in the messages; None for any length
    holding = "real numbers"

    def __init__(self, accepted):
        self.accepted = accepted

    def read(self, value, name, symbolic=False, function=None):
        if type(value) is np.ndarray and value.dtype.kind == "f":
            array = value  # the usual case, read at no cost
        else:
            array = _array(value, name, self.accepted, symbolic, function)
        if self.core and array.shape[-self.core :] != self.shape[1:]:
            _require_shape(array, name, self.shape, self.holding)
        return array

    def check(self, array, name):
        if not _all_finite(array):
            _refuse_non_finite(array, name, self.accepted, self.core)


class Components(Kind):
    """Quaternions (``size=4``) or vectors (``size=3``) along the last axis.

    ``nonzero=True`` also asks for :math:`|a|^2` in the normal range of the dtype: not
    zero, and neither so small nor so large that it underflows or overflows.
    """

    def __init__(self, size, nonzero=False, noun=None):
        self.size, self.nonzero, self.shape = size, nonzero, (..., size)
        noun = noun or ("a quaternion (w, x, y, z)" if size == 4 else f"a vector of {size} components")
        self.holding = "its last axis holding " + ("(w, x, y, z)" if size == 4 else f"{size} components")
        noun = noun.replace("a ", "a non-zero ", 1) if nonzero else noun
        super().__init__(f"{noun} of finite real numbers, or an array of them with shape (..., {size})")

    def check(self, array, name):
        if not self.nonzero:
            return super().check(array, name)
        smallest, largest = _normal_range(array.dtype)
        if array.ndim == 1:  # one element, in Python floats: they overflow to inf quietly
            length2 = sum(c * c for c in array.tolist())
            if smallest <= length2 <= largest:  # nan fails both
                return
        else:
            with np.errstate(all="ignore"):
                length2 = np.einsum("...i,...i->...", array, array)
            if length2.size == 0 or (length2.min() >= smallest and length2.max() <= largest):
                return
        super().check(array, name)  # nan and inf first: they are the likelier mistake
        with np.errstate(all="ignore"):
            length2 = np.einsum("...i,...i->...", array, array)
        zero = ~np.any(array != 0, axis=-1)
        if np.any(zero):
            where, element = _at(name, array, zero)
            what = "the zero quaternion (0, 0, 0, 0)" if self.size == 4 else "the zero vector"
            lacks = "no direction and no inverse" if self.size == 4 else "no direction"
            raise ValueError(
                f"{where} is {what}, which has {lacks}; "
                f"{name} must be {self.accepted}"
            )
        tiny = length2 < smallest
        if np.any(tiny):
            where, element = _at(name, array, tiny)
            raise ValueError(
                f"{where} is {element}, so small that its squared length underflows "
                f"{array.dtype}; scale it towards 1 (its direction is what counts); {name} must be {self.accepted}"
            )
        where, element = _at(name, array, length2 > largest)
        raise ValueError(
            f"{where} is {element}, so large that its squared length overflows "
            f"{array.dtype}; scale it towards 1 (its direction is what counts); {name} must be {self.accepted}"
        )


@functools.cache
def _normal_range(dtype):
    """The squared lengths that a formula may divide by, or take the root of, in ``dtype``."""
    info = np.finfo(dtype)
    return float(info.tiny), float(info.max) / 16


class Scalars(Kind):
    """Real numbers, one per element of a batch: angles, parameters t, time steps."""

    core = 0

    def __init__(self, noun="real numbers"):
        super().__init__(f"finite {noun} (a scalar, or an array that broadcasts)")


class Matrices(Kind):
    """Square matrices (..., n, n); ``size`` fixes n, ``rotation=True`` asks for rotations."""

    core = 2

    def __init__(self, size=None, rotation=False, tolerance=ORTHOGONALITY_TOLERANCE):
        size = 3 if rotation else size
        self.size, self.rotation, self.tolerance = size, rotation, tolerance
        self.shape = (..., size, size)
        if rotation:
            self.holding = "one 3x3 rotation matrix in the last two axes"
            accepted = "a rotation matrix (finite, orthogonal, det +1) or a stack of them, shape (..., 3, 3)"
        else:
            self.holding = "one square matrix in the last two axes"
            accepted = "a square matrix of finite real numbers or a stack of them, shape (..., n, n)"
        super().__init__(accepted)

    def read(self, value, name, symbolic=False, function=None):
        array = super().read(value, name, symbolic, function)
        if self.size is None and array.shape[-1] != array.shape[-2]:
            raise ValueError(f"{name} must have shape (..., n, n) with {self.holding}; got shape {array.shape}")
        return array

    def check(self, array, name):
        super().check(array, name)
        if self.rotation:
            _check_rotation(array, name, self.tolerance, self.accepted)


def _check_rotation(R, name, tolerance, accepted):
    with np.errstate(all="ignore"):  # huge entries overflow to inf, and are refused below
        determinant, error = _rotation_defects(R)
    if not np.all(determinant > 0):
        bad = ~(determinant > 0)
        worst = determinant[_index(bad)] if determinant.ndim else determinant
        where, _ = _at(name, R, bad)
        raise ValueError(
            f"{where} is not a rotation: det {name} = {float(worst):.3g}, and a rotation has det +1 "
            f"(a negative determinant is a reflection, zero a projection); {name} must be {accepted}"
        )
    if not np.all(error <= tolerance):
        bad = ~(error <= tolerance)
        worst = error[_index(bad)] if error.ndim else error
        where, _ = _at(name, R, bad)
        raise ValueError(
            f"{where} is not a rotation: |R R^T - I| = {float(worst):.3g}, more than the accepted "
            f"{tolerance:g} (small drift, say 1e-10, is fine; re-orthogonalise a drifted matrix "
            f"first, e.g. with nearest_rotation); {name} must be {accepted}"
        )


def _rotation_defects(R):
    """det R, and |R R^T - I| (Frobenius), over the leading axes."""
    entries = np.moveaxis(R, (-2, -1), (0, 1))  # entries[row][column]
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = entries
    determinant = r00 * (r11 * r22 - r12 * r21) - r01 * (r10 * r22 - r12 * r20) + r02 * (r10 * r21 - r11 * r20)
    gram_error = sum(  # |R R^T - I|^2, from the six distinct entries of the symmetric R R^T
        (sum(entries[a, c] * entries[b, c] for c in range(3)) - (a == b)) ** 2 * (1 if a == b else 2)
        for a in range(3)
        for b in range(a, 3)
    )
    return determinant, np.sqrt(gram_error)


#: The kinds of argument of the library, named as the docstrings name them.
QUATERNION = Components(4)
NONZERO_QUATERNION = Components(4, nonzero=True)
VECTOR = Components(3)
NONZERO_VECTOR = Components(3, nonzero=True)
EULER_ANGLES = Components(3, noun="Euler angles (three per rotation)")
SCALAR = Scalars()
ROTATION_MATRIX = Matrices(rotation=True)
SQUARE_MATRIX = Matrices()


# --- the public validators ----------------------------------------------------------------


def check_quaternion(q, name="q", nonzero=False, symbolic=False):
    """``q`` as an array of quaternions (..., 4), or a ValueError that says what is wrong.

    ``nonzero=True``: also refuse the zero quaternion, and ones whose squared length
    underflows or overflows (for a rotation or a division). ``symbolic=True``: sympy
    expressions are welcome (an object array is returned, unchecked). Integers become
    float64; float32 is kept.

    >>> check_quaternion([1, 2, 3, 4])
    array([1., 2., 3., 4.])
    >>> check_quaternion([[1, 0, 0, 0], [0, 0, 0, 0]], nonzero=True)
    Traceback (most recent call last):
    ...
    ValueError: q at index (1,) is the zero quaternion (0, 0, 0, 0), which has no direction and no inverse; q must be a non-zero quaternion (w, x, y, z) of finite real numbers, or an array of them with shape (..., 4)
    """
    return _checked(NONZERO_QUATERNION if nonzero else QUATERNION, q, name, symbolic)


def check_vector(v, name="v", size=3, nonzero=False, symbolic=False):
    """``v`` as an array of vectors (..., size), or a ValueError; ``nonzero`` as in ``check_quaternion``.

    >>> check_vector([0, 0, 0], "axis", nonzero=True)
    Traceback (most recent call last):
    ...
    ValueError: axis is the zero vector, which has no direction; axis must be a non-zero vector of 3 components of finite real numbers, or an array of them with shape (..., 3)
    """
    kind = {(3, False): VECTOR, (3, True): NONZERO_VECTOR}.get((size, nonzero)) or Components(size, nonzero)
    return _checked(kind, v, name, symbolic)


def check_angles(angle, name="angle", symbolic=False):
    """Real numbers (a scalar or an array: angles, parameters), finite, or a ValueError.

    >>> check_angles([0.0, float("inf")], "t")
    Traceback (most recent call last):
    ...
    ValueError: t at index (1,) is inf, which is non-finite (nan or inf); t must be finite real numbers (a scalar, or an array that broadcasts)
    """
    return _checked(SCALAR, angle, name, symbolic)


def check_rotation_matrix(R, name="R", tolerance=ORTHOGONALITY_TOLERANCE):
    """``R`` as an array of 3×3 rotation matrices (..., 3, 3), or a ValueError.

    A rotation matrix is finite, orthogonal within ``tolerance`` (:math:`\\|RR^T - I\\|`,
    Frobenius; its entries have size 1, so this is a relative tolerance) and has det +1.

    >>> check_rotation_matrix(np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
    ...
    ValueError: R is not a rotation: det R = -1, and a rotation has det +1 (a negative determinant is a reflection, zero a projection); R must be a rotation matrix (finite, orthogonal, det +1) or a stack of them, shape (..., 3, 3)
    """
    kind = ROTATION_MATRIX if tolerance == ORTHOGONALITY_TOLERANCE else Matrices(rotation=True, tolerance=tolerance)
    return _checked(kind, R, name, False)


def check_matrix(A, name="A", size=None):
    """``A`` as an array of square matrices (..., n, n) of finite numbers, or a ValueError."""
    return _checked(SQUARE_MATRIX if size is None else Matrices(size), A, name, False)


def check_one_of(value, name, accepted):
    """``value`` if it is one of ``accepted`` (strings or flags), else a ValueError listing them."""
    if isinstance(value, (str, bool, int, float)) and value in accepted:
        return value
    raise ValueError(f"{name} is {value!r}; {name} must be one of {', '.join(map(repr, accepted))}")


def _checked(kind, value, name, symbolic):
    array = kind.read(value, name, symbolic and is_symbolic(value))
    if array.dtype != object:
        kind.check(array, name)
    return array


def leading_shapes(arrays, names, cores):
    """The broadcast of the leading axes (all but the ``cores`` trailing ones), or a ValueError."""
    shapes = [a.shape[: a.ndim - core] for a, core in zip(arrays, cores)]
    first = shapes[0]
    if all(shape == first for shape in shapes):
        return first
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError:
        described = ", ".join(f"{name} of shape {a.shape}" for a, name in zip(arrays, names))
        raise ValueError(
            f"the leading axes do not broadcast: {described} (the last axis holds the components; "
            "the others must broadcast as in numpy)"
        ) from None


def check_broadcast(**named):
    """The broadcast leading shape of checked arrays given by name, or a ValueError naming them.

    Arrays of shape (..., 4) or (..., 3) have one component axis, 0-d or scalar-like
    arrays none; pass ``(array, core)`` to say otherwise.

    >>> check_broadcast(q=np.ones((5, 4)), t=(np.ones(5), 0))
    (5,)
    """
    arrays, cores = [], []
    for value in named.values():
        array, core = value if isinstance(value, tuple) else (value, 1)
        arrays.append(np.asarray(array))
        cores.append(core)
    return leading_shapes(arrays, list(named), cores)


# --- the decorator --------------------------------------------------------------------------


#: Whether this thread is inside a validated call (``inside`` False or unset: it is not).
#: Each thread has its own: a demo's render thread inside the library does not make a call
#: on the kernel's thread an inner one, which would skip that call's boundary checks.
_calls = threading.local()


def validated(symbolic=False, blocks=True, before=None, finite_result=True, divides=False, **kinds):
    """Read and check the named arguments of a formula, then evaluate it.

    Each keyword names an argument and its kind (``QUATERNION``, ``NONZERO_QUATERNION``,
    ``VECTOR``, ``SCALAR``, ``ROTATION_MATRIX``, …). The decorated function's body then
    receives arrays that are checked and whose leading axes broadcast, so it is only
    its formula. ``symbolic=True``: sympy input runs the same body on object arrays
    (``False``: numeric only, and the error says so). ``blocks=True``: a numeric batch
    bigger than ``2 * BLOCK_SIZE`` is evaluated in blocks of ``BLOCK_SIZE``, which keeps
    the temporaries in cache (about twice as fast; the same numbers), and the body's
    result must then be an array (or tuple of arrays) over the leading axes.

    The outermost validated call on a thread is the library's boundary. It runs the body with
    floating-point errors raised, so an overflow or 0/0 from finite input (say two
    quaternions of size 1e200 multiplied) is a ValueError, never a NaN; a small
    result must be finite (unless ``finite_result=False``, for the documented
    exceptions). A ValueError is composed where it is found and names the arguments of the
    function that found it; each validated call marks the errors it finds (``found_in``).
    One found by an inner call of the library names that call's arguments, not the
    caller's, so the boundary tells it from the caller's side (see ``_in_callers_terms``). A function
    the caller gave is called with ``call_back``: what it raises is the caller's own and passes
    every boundary unchanged. With no kinds at all,
    ``@validated()`` is only that boundary. ``before``, if given, is called first with
    the arguments as passed (to recognise, say, a call in another library's order).

    ``divides=True`` says that the formula divides by the squared length of each
    non-zero argument, so that on a batch the division itself is the check of its
    scale: a zero, or a length whose square underflows or overflows, raises a
    floating-point error there, and only then are the arguments checked in full, to
    say which element it was. That saves a pass over big batches.
    """

    def decorate(formula):
        parameters = inspect.signature(formula).parameters
        names = list(parameters)
        slots = [(names.index(name), name, kind) for name, kind in kinds.items()]
        defaults = {n: p.default for n, p in parameters.items() if p.default is not p.empty}
        cores = [kind.core for _, _, kind in slots]
        function = formula.__qualname__
        # on batches, what is checked before the formula runs (see divides)
        batch_checks = [
            functools.partial(Kind.check, kind) if divides and getattr(kind, "nonzero", False) else kind.check
            for _, _, kind in slots
        ]

        def check_in_full(args, options):
            """After a floating-point error: the arguments' own, precise error, if they have one."""
            for position, name, kind in slots:
                value = args[position] if position < len(args) else options.get(name, defaults.get(name))
                array = kind.read(value, name, symbolic, function)
                if array.dtype != object:
                    kind.check(array, name)

        def evaluate(args, options):
            if not slots:  # only the boundary: nothing to read
                return formula(*args, **options)
            if before is not None:
                before(*args, **options)
            args, given = list(args), len(args)
            arrays, values, single, symbols = [], [], True, False
            for position, name, kind in slots:
                if position < given:
                    value = args[position]
                elif name in options:
                    value = options[name]
                elif name in defaults:
                    value = defaults[name]
                else:
                    raise TypeError(f"{function}() missing required argument: {name!r}")
                array = kind.read(value, name, symbolic, function)
                if position < given:
                    args[position] = array
                else:
                    options[name] = array
                arrays.append(array)
                values.append(value)
                single = single and array.ndim == kind.core
                symbols = symbols or array.dtype.kind == "O"
            if symbols:
                return _symbolically(formula, args, options, values, slots, given, function)
            leading = () if single else leading_shapes(arrays, kinds, cores)
            if single or not blocks or math.prod(leading) <= 2 * BLOCK_SIZE:
                for array, (_, name, kind), batch_check in zip(arrays, slots, batch_checks):
                    (kind.check if single else batch_check)(array, name)
                result = formula(*args, **options)
                # one element may be computed in Python floats: give back numpy's
                return np.float64(result) if type(result) is float else result
            return _in_blocks(formula, args, options, arrays, slots, leading, batch_checks)

        @functools.wraps(formula)
        def run(*args, **options):
            if getattr(_calls, "inside", False):  # inside another validated call on this thread: that one is the boundary
                try:
                    return evaluate(args, options)
                except ValueError as error:
                    if not getattr(error, "passing_through", False):  # the caller's own is left as it is
                        _found_in(error, formula, args, options)
                    raise
            _calls.inside, _calls.context = True, contextvars.copy_context()  # the caller's, numpy's settings in it
            try:
                with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"):
                    result = evaluate(args, options)
                if finite_result and not _small_and_finite(result):
                    raise FloatingPointError("a result overflowed")
                return result
            except (FloatingPointError, ZeroDivisionError, OverflowError) as error:
                if getattr(error, "passing_through", False):  # the caller's own function raised it
                    raise
                try:
                    check_in_full(args, options)
                except ValueError as error:
                    raise error from None
                raise _overflow(function, formula, args, options) from None
            except ValueError as error:
                if getattr(error, "passing_through", False):  # the caller's own function raised it
                    raise
                _found_in(error, formula, args, options)
                raise _in_callers_terms(error, function, formula, args, options) from None
            finally:
                _calls.inside = False

        return run

    return decorate


def call_back(function, *args):
    """Call ``function``, which the caller gave (``integrate_signal``'s ``omega_of_t``), from
    inside a validated call: as the caller's own code, not the library's.

    It runs outside the boundary, so its own calls of the library are boundaries of their own
    and their errors are told in its terms, and under the caller's floating-point settings,
    not the boundary's. Whatever it raises reaches the caller unchanged, the very error with
    its own type, message and traceback: it is marked ``passing_through``, so that no boundary
    on the way out rewrites a ValueError of the caller's into the library's terms, nor reads
    a ZeroDivisionError of the caller's as an overflow.

    >>> @validated()
    ... def twice(f):
    ...     return 2 * call_back(f)
    >>> twice(lambda: {}["w"])
    Traceback (most recent call last):
    KeyError: 'w'
    """
    inside = getattr(_calls, "inside", False)
    context = getattr(_calls, "context", None) if inside else None
    _calls.inside = False
    try:
        # numpy keeps its floating-point settings in a context variable: in the caller's context
        # (copied as the boundary was entered, before its own settings) they are the caller's
        return context.copy().run(function, *args) if context is not None else function(*args)
    except Exception as error:
        error.passing_through = True  # every exception has a __dict__ (BaseException's)
        raise
    finally:
        _calls.inside = inside


def _small_and_finite(result):
    """False for a small numeric result holding inf or nan (big ones had errstate's check)."""
    if isinstance(result, float):
        return math.isfinite(result)
    if isinstance(result, np.ndarray):
        return result.size > 64 or result.dtype.kind not in "fc" or _all_finite(result.reshape(-1))
    if isinstance(result, tuple):
        return all(_small_and_finite(r) for r in result)
    return True


def _raw_arguments(formula, args, options):
    """The caller's numeric arguments by name, as given (for the error messages only)."""
    try:
        bound = inspect.signature(formula).bind_partial(*args, **options).arguments
    except TypeError:
        return {}
    return {
        name: value
        for name, value in bound.items()
        if isinstance(value, (np.ndarray, list, tuple, int, float, complex, np.number)) and not isinstance(value, bool)
    }


def _culprit(name, value):
    """What is wrong with one raw argument, or None when it looks like fine numbers."""
    try:
        array = np.asarray(value)
    except (ValueError, TypeError):
        return f"{name} could not be read as an array of numbers (ragged or mixed: {value!r:.60})"
    if array.dtype.kind not in "biuf":
        if array.dtype == object and is_symbolic(array):
            return None
        return f"{name} holds dtype {array.dtype}, not real numbers"
    if array.dtype.kind != "f" or array.size == 0:
        return None
    if not np.any(array):
        return f"{name} is zero"
    if not np.isfinite(array).all():
        return f"{name} holds nan or inf (non-finite), where finite real numbers are needed"
    magnitude = np.abs(array[array != 0])
    # float64's limits 1e±150; a narrower float's square root of its own range
    big = 1e150 if array.dtype.itemsize >= 8 else float(np.finfo(array.dtype).max) ** 0.5
    small = 1e-150 if array.dtype.itemsize >= 8 else float(np.finfo(array.dtype).tiny) ** 0.5
    if magnitude.size and (magnitude.max() > big or magnitude.min() < small):
        extreme = magnitude.max() if magnitude.max() > big else magnitude.min()
        return (
            f"{name} holds {extreme:.3g}, too {'large' if extreme > 1 else 'small'} for this computation "
            f"in {array.dtype} (it overflows or underflows); give values of moderate size"
        )
    return None


def _shape(value):
    try:
        return np.shape(value)
    except (ValueError, TypeError):
        return "ragged"


def _found_in(error, formula, args, options):
    """Mark ``error`` with the validated call that found it, the innermost one: its function and
    its arguments by name (``found_with``)."""
    if not hasattr(error, "found_in"):
        error.found_in, error.found_with = formula, _bound(formula, args, options)


def _bound(formula, args, options):
    """The call's arguments by name, defaults included (None when they do not bind)."""
    try:
        bound = inspect.signature(formula).bind(*args, **options)
    except TypeError:
        return None
    bound.apply_defaults()
    return bound.arguments


def _in_callers_terms(error, function, formula, args, options):
    """The ValueError ``error`` as the caller of ``function`` is to read it.

    An error that ``function`` found itself names the caller's own arguments: it is
    returned as it is, and so is one found by an inner call that was handed the caller's
    own arguments under the same names. One found by an inner call of anything else names
    that call's arguments, which the caller never wrote; it is told again from the caller's side:
    what is wrong with the caller's arguments, if anything looks wrong, and else their
    shapes, then the inner message after "in ``function``".
    """
    error.__suppress_context__ = True
    if error.found_in is formula or _same_arguments(error.found_with, _bound(formula, args, options)):
        return error
    raw = _raw_arguments(formula, args, options)
    # a zero number (t = 0, an angle of 0) is an ordinary value, not a suspect, unless it divided
    culprits = [c for name, value in raw.items() if (c := _culprit(name, value)) and not (_shape(value) == () and c.endswith(" is zero"))]
    if culprits:
        return ValueError(f"{'; '.join(culprits)} (in {function}: {error})")
    shapes = ", ".join(f"{name} of shape {_shape(value)}" for name, value in raw.items())
    return ValueError(f"{error} (in {function}, where {shapes or 'no argument is an array'})")


def _same_arguments(inner, outer):
    """True when an inner call was given the caller's own arguments, by the caller's own names (a
    subclass's method calling its base's, a function handing its argument on): then what it says
    of them is said in the caller's terms already."""
    return bool(inner) and outer is not None and all(name in outer and outer[name] is value for name, value in inner.items())


def _overflow(function, formula, args, options):
    raw = _raw_arguments(formula, args, options)
    culprits = [c for c in (_culprit(n, v) for n, v in raw.items()) if c]
    if culprits:
        return ValueError(f"{function}: {'; '.join(culprits)}")
    sizes = []
    for name, value in raw.items():
        array = np.asarray(value)
        if array.size and array.dtype.kind in "biuf":
            magnitude = np.abs(array[array != 0]) if np.any(array != 0) else np.zeros(1)
            sizes.append(f"{name} from {float(magnitude.min()):.3g} to {float(magnitude.max()):.3g} in size")
    return ValueError(
        f"{function}: the result overflows (inf or nan) although every input is finite"
        f"{': ' if sizes else ''}{', '.join(sizes)}. Give inputs of moderate size "
        "(a rotation quaternion may always be scaled towards length 1)"
    )


def read_exactly(kind, value, name):
    """``value`` as an object array, entries as given (exact integers stay exact), shape checked."""
    try:
        array = np.asarray(value, dtype=object)
    except (ValueError, TypeError):
        raise ValueError(f"{name} could not be read as an array; {name} must be {kind.accepted}") from None
    if kind.core and array.shape[-kind.core :] != kind.shape[1:]:
        _require_shape(array, name, kind.shape, kind.holding)
    return array


def _symbolically(formula, args, options, values, slots, given, function):
    """Run ``formula`` on object arrays: every argument exact, so that sympy keeps 1 as 1."""
    arrays = []
    for value, (position, name, kind) in zip(values, slots):
        array = read_exactly(kind, value, name)
        if position < given:
            args[position] = array
        else:
            options[name] = array
        arrays.append(array)
    leading_shapes(arrays, [name for _, name, _ in slots], [kind.core for _, _, kind in slots])
    return formula(*args, **options)


def _in_blocks(formula, args, options, arrays, slots, leading, checks):
    """Evaluate ``formula`` over blocks of the (broadcast) leading axes; see ``validated``."""
    count = math.prod(leading)
    flat = []
    for array, (_, _, kind) in zip(arrays, slots):
        core = array.shape[array.ndim - kind.core :]
        if math.prod(array.shape[: array.ndim - kind.core]) == 1:
            flat.append(array.reshape(core))  # one element for all: let the formula broadcast it
        else:
            flat.append(np.broadcast_to(array, leading + core).reshape((count,) + core))

    def block(start):
        stop = start + BLOCK_SIZE
        pieces = [f if f.ndim == kind.core else f[start:stop] for f, (_, _, kind) in zip(flat, slots)]
        for piece, whole, (position, name, _), check in zip(pieces, arrays, slots, checks):
            try:
                check(piece, name)
            except ValueError:
                check(whole, name)  # the same error, with the index in the whole batch
                raise
            if position < len(args):
                args[position] = piece
            else:
                options[name] = piece
        return formula(*args, **options)

    first = block(0)
    single = not isinstance(first, tuple)
    firsts = (first,) if single else first
    results = [np.empty((count,) + f.shape[1:], f.dtype) for f in firsts]
    for result, f in zip(results, firsts):
        result[:BLOCK_SIZE] = f
    for start in range(BLOCK_SIZE, count, BLOCK_SIZE):
        for result, part in zip(results, (block(start),) if single else block(start)):
            result[start : start + BLOCK_SIZE] = part
    shaped = [r.reshape(leading + r.shape[1:]) for r in results]
    return shaped[0] if single else tuple(shaped)
