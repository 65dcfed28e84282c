"""How quatedu lays out its arrays: components on the last axis, numeric or symbolic.

Every function in quatedu takes array-likes whose *last* axis holds the components
(four for a quaternion ``(w, x, y, z)``, three for a vector); leading axes broadcast
as in numpy. How inputs are read and checked (dtypes, shapes, NaN, symbols) is the
business of ``quatedu.validation``; this module holds what the formulas use to unpack
and stack components, and the elementwise functions (``sqrt``, ``sin``, ``cos``,
``atan2``) that dispatch between numpy's ufuncs for numbers and sympy's functions for
symbols, so that the very same formula runs on both.
"""

import numpy as np

from .validation import (
    SCALAR,
    Components,
    is_symbolic,
    leading_shapes,
    read_exactly,
)


def as_components(value, size, name, symbolic=False):
    """Return ``value`` as an array whose last axis has ``size`` components (read, not checked).

    ``symbolic=True`` keeps the entries as Python/sympy objects (exact integers stay
    exact); otherwise the result is a floating array. A wrong last axis or dtype is a
    ValueError that says what is expected. See ``quatedu.validation`` for the checks.
    """
    kind = Components(size)
    return read_exactly(kind, value, name) if symbolic else kind.read(value, name)


def as_scalars(value, name, symbolic=False):
    """Return ``value`` (angles, parameters) as a float array, or an object array."""
    return read_exactly(SCALAR, value, name) if symbolic else SCALAR.read(value, name)


def leading_shape(*arrays_and_names):
    """The broadcast of the leading (non-component) axes, or a ValueError naming them.

    Each argument is a pair ``(array, name)``; the last axis of each array is its
    component axis and takes no part in broadcasting.
    """
    arrays = [array for array, _ in arrays_and_names]
    return leading_shapes(arrays, [name for _, name in arrays_and_names], [1] * len(arrays))


def unstack(array):
    """The components along the last axis, as a tuple of contiguous arrays.

    Copying the components out once, instead of working on strided views, makes
    every elementwise step on a large batch run about three times faster.
    """
    if array.ndim == 1 and array.dtype != object:  # one numeric quaternion: no copy needed
        # float64 as Python floats, whose arithmetic is the same and three times quicker
        return tuple(array.tolist()) if array.dtype == np.float64 else tuple(array)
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
    if all(isinstance(entry, (np.floating, float)) for row in rows for entry in row):
        return np.array(rows)  # one numeric matrix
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
