"""Named special quaternions, random batches and comparisons shared by the tests."""

import numpy as np
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import quatedu as qe

SEED = 20261212

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
HALF_TURN_X = np.array([0.0, 1.0, 0.0, 0.0])  # w = 0: a 180° turn
QUARTER_TURN_Z = np.array([np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)])
THIRD_TURN_DIAGONAL = np.array([0.5, 0.5, 0.5, 0.5])  # 120° about (1, 1, 1): x -> y -> z
TINY_TURN_Y = np.array([np.cos(5e-9), 0.0, np.sin(5e-9), 0.0])  # 1e-8 rad

SPECIAL = {
    "identity": IDENTITY,
    "half_turn_x": HALF_TURN_X,
    "quarter_turn_z": QUARTER_TURN_Z,
    "third_turn_diagonal": THIRD_TURN_DIAGONAL,
    "tiny_turn_y": TINY_TURN_Y,
    "half_turn_diagonal_xy": np.array([0.0, np.sqrt(0.5), np.sqrt(0.5), 0.0]),
}


def random_quaternions(rng, n, unit=True):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True) if unit else q


def scipy_rotation(q):
    """SciPy's Rotation of our scalar-first quaternions: the boundary says so."""
    return Rotation.from_quat(np.asarray(q), scalar_first=True)


def same_rotation(p, q, atol=1e-10):
    """True when p and q are equal or opposite (q and -q are one rotation), row by row."""
    p, q = np.asarray(p), np.asarray(q)
    return bool(np.all(np.minimum(np.abs(p - q).max(-1), np.abs(p + q).max(-1)) <= atol))


finite = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
quaternion_components = st.tuples(finite, finite, finite, finite)
unit_quaternions = quaternion_components.filter(
    lambda c: np.linalg.norm(c) > 1e-3
).map(lambda c: qe.normalize(c))
