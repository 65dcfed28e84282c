"""How quatedu reads its inputs: arrays of quaternions and vectors, numeric or symbolic.

Every function in quatedu takes array-likes whose *last* axis holds the components
(four for a quaternion ``(w, x, y, z)``, three for a vector); leading axes broadcast
as in numpy. A numeric input becomes a float array (integers are promoted to
float64, float32 is kept so that precision can be studied). An input holding sympy
expressions becomes a numpy *object* array, so that the very same formula runs on
symbols and a chapter can derive a result with the code that computes it.

The elementwise functions here (``sqrt``, ``sin``, ``cos``, ``atan2``) dispatch on
that distinction: numpy's ufuncs for numbers, sympy's functions for symbols.
"""

import functools
import math

import numpy as np

#: Large numeric batches are evaluated in blocks of this many elements (see ``blockwise``).
BLOCK_SIZE = 1 << 15


def is_symbolic(*values):
    """True when any value is a sympy expression or an object array (of expressions).

    >>> import sympy as sp
    >>> is_symbolic([1.0, 2.0]), is_symbolic([sp.Symbol("w"), 0, 0, 0])
    (False, True)
    """
    for value in values:
        if isinstance(value, np.ndarray):  # the common cases first: they cost no import
            if value.dtype == object:
                return True
        elif not isinstance(value, (float, int)):
            import sympy

            if isinstance(value, sympy.Basic) or np.asarray(value).dtype == object:
                return True
    return False


def as_components(value, size, name, symbolic=False):
    """Return ``value`` as an array whose last axis has ``size`` components.

    ``symbolic=True`` keeps the entries as Python/sympy objects (exact integers stay
    exact); otherwise the result is a floating array. A wrong last axis is a
    ValueError that says which shape was expected.
    """
    array = np.asarray(value, dtype=object) if symbolic else _as_float(value, name)
    if array.ndim == 0 or array.shape[-1] != size:
        what = "(w, x, y, z)" if size == 4 else f"{size} components"
        raise ValueError(
            f"{name} must have shape (..., {size}) with its last axis holding {what}; "
            f"got shape {array.shape}"
        )
    return array


def as_scalars(value, name, symbolic=False):
    """Return ``value`` (angles, parameters) as a float array, or an object array."""
    return np.asarray(value, dtype=object) if symbolic else _as_float(value, name)


def _as_float(value, name):
    array = np.asarray(value)
    if array.dtype.kind in "biu":
        return array.astype(np.float64)
    if array.dtype.kind == "f":
        return array
    raise ValueError(
        f"{name} must hold real numbers (or sympy expressions); got dtype {array.dtype}"
    )


def leading_shape(*arrays_and_names):
    """The broadcast of the leading (non-component) axes, or a ValueError naming them.

    Each argument is a pair ``(array, name)``; the last axis of each array is its
    component axis and takes no part in broadcasting.
    """
    shapes = [array.shape[:-1] for array, _ in arrays_and_names]
    if all(shape == shapes[0] for shape in shapes):
        return shapes[0]
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError:
        described = ", ".join(
            f"{name} of shape {array.shape}" for array, name in arrays_and_names
        )
        raise ValueError(
            f"the leading axes do not broadcast: {described} "
            "(the last axis holds the components; the others must broadcast as in numpy)"
        ) from None


def unstack(array):
    """The components along the last axis, as a tuple of contiguous arrays.

    Copying the components out once, instead of working on strided views, makes
    every elementwise step on a large batch run about three times faster.
    """
    if array.ndim == 1 and array.dtype != object:  # one numeric quaternion: no copy needed
        return tuple(array)
    return tuple(np.ascontiguousarray(np.moveaxis(array, -1, 0)))


def stack(*components):
    """Stack components along a new last axis, broadcasting them first.

    The result is a view of a component-major block (each component contiguous),
    which is what the next ``unstack`` wants; numpy treats it as any other array.
    """
    if all(isinstance(c, (np.floating, float)) for c in components):  # one numeric quaternion
        return np.array(components)
    return np.moveaxis(np.stack(np.broadcast_arrays(*components)), 0, -1)


def stack_matrix(rows):
    """Stack a nested sequence of 3×3 entries into an array of shape (..., 3, 3)."""
    entries = np.broadcast_arrays(*(entry for row in rows for entry in row))
    block = np.stack(entries).reshape((3, 3) + entries[0].shape)
    return np.moveaxis(block, (0, 1), (-2, -1))


def dot(a, b):
    """The dot product along the last axis (einsum is faster than a sum here)."""
    if a.dtype == object or b.dtype == object:
        return np.sum(a * b, axis=-1)
    return np.einsum("...i,...i->...", a, b)


def _elementwise(numeric, symbolic_name):
    def function(*args):
        if is_symbolic(*args):
            import sympy

            return np.vectorize(getattr(sympy, symbolic_name), otypes=[object])(*args)
        return numeric(*args)

    function.__name__ = symbolic_name
    function.__doc__ = (
        f"Elementwise ``{symbolic_name}``: numpy for numbers, sympy for symbols."
    )
    return function


sqrt = _elementwise(np.sqrt, "sqrt")
sin = _elementwise(np.sin, "sin")
cos = _elementwise(np.cos, "cos")
atan2 = _elementwise(np.arctan2, "atan2")


def blockwise(*core_ndims):
    """Evaluate a numeric formula over blocks of its (broadcast) leading axes.

    ``core_ndims`` gives, per argument, how many trailing axes are its own (1 for a
    quaternion or vector, 2 for a matrix, 0 for a scalar such as t). On a batch of a
    million, one numpy expression allocates temporaries of megabytes each, and filling
    fresh memory costs more than the arithmetic; in blocks of ``BLOCK_SIZE`` the
    temporaries stay small, in cache, and are reused, which about halves the time.
    The results are the same numbers. Small and symbolic inputs go straight through;
    keyword arguments are passed to every call unchanged.
    """

    def decorate(formula):
        @functools.wraps(formula)
        def run(*arrays, **options):
            if all(a.ndim == k for a, k in zip(arrays, core_ndims)):  # one of each
                return formula(*arrays, **options)
            cores = [a.shape[a.ndim - k :] for a, k in zip(arrays, core_ndims)]
            leading = np.broadcast_shapes(*(a.shape[: a.ndim - k] for a, k in zip(arrays, core_ndims)))
            count = math.prod(leading)
            if count <= 2 * BLOCK_SIZE or any(a.dtype == object for a in arrays):
                return formula(*arrays, **options)
            flat = [
                np.broadcast_to(a, leading + core).reshape((count,) + core)
                for a, core in zip(arrays, cores)
            ]
            first = formula(*(f[:BLOCK_SIZE] for f in flat), **options)
            result = np.empty((count,) + first.shape[1:], first.dtype)
            result[:BLOCK_SIZE] = first
            for start in range(BLOCK_SIZE, count, BLOCK_SIZE):
                block = (f[start : start + BLOCK_SIZE] for f in flat)
                result[start : start + BLOCK_SIZE] = formula(*block, **options)
            return result.reshape(leading + first.shape[1:])

        return run

    return decorate
