"""How inputs are read: symbolic dispatch, shapes, and blockwise evaluation of big batches."""

import numpy as np
import pytest
import sympy as sp
from named_quaternions import random_quaternions

import quatedu as qe
from quatedu import arrays
from quatedu.validation import BLOCK_SIZE

BIG = 3 * BLOCK_SIZE + 17  # several blocks and a ragged last one


def test_symbolic_values_are_recognised():
    assert arrays.is_symbolic(sp.Symbol("w"))
    assert arrays.is_symbolic(np.array([sp.Symbol("w"), 0], dtype=object))
    assert not arrays.is_symbolic(np.ones(4))


def test_elementwise_functions_dispatch_on_symbols():
    assert arrays.sqrt(np.array(4.0)) == 2.0
    assert arrays.sqrt(sp.Symbol("a", positive=True) ** 2) == sp.Symbol("a", positive=True)


@pytest.mark.parametrize(
    "function, arguments",
    [
        (qe.multiply, lambda q, v, t: (q, q[::-1])),
        (qe.rotate, lambda q, v, t: (q, v)),
        (qe.to_matrix, lambda q, v, t: (q,)),
        (qe.from_matrix, lambda q, v, t: (qe.to_matrix(q),)),
        (qe.to_euler, lambda q, v, t: (q, "ZXZ")),
        (qe.slerp, lambda q, v, t: (q, q[::-1], t)),
    ],
    ids=["multiply", "rotate", "to_matrix", "from_matrix", "to_euler", "slerp"],
)
def test_big_batches_give_the_same_numbers_as_small_ones(function, arguments, rng):
    q = random_quaternions(rng, BIG)
    v, t = rng.normal(size=(BIG, 3)), rng.uniform(0, 1, BIG)
    whole = function(*arguments(q, v, t))
    pieces = [function(*(a[n : n + 1000] if isinstance(a, np.ndarray) else a for a in arguments(q, v, t)))
              for n in range(0, BIG, 1000)]
    assert np.array_equal(whole, np.concatenate(pieces))


def test_big_batches_keep_their_leading_shape(rng):
    q = random_quaternions(rng, BIG - 17).reshape(3, BLOCK_SIZE, 4)
    assert qe.to_matrix(q).shape == (3, BLOCK_SIZE, 3, 3)
    assert qe.multiply(q, q[0]).shape == q.shape


def test_a_zero_quaternion_deep_in_a_big_batch_is_reported_where_it_is(rng):
    q = random_quaternions(rng, BIG)
    q[2 * BLOCK_SIZE + 5] = 0
    with pytest.raises(ValueError, match=rf"index \({2 * BLOCK_SIZE + 5},\)"):
        qe.to_matrix(q)
    with pytest.raises(ValueError, match="zero quaternion"):
        qe.rotate(q, np.ones(3))


def test_one_quaternion_gives_the_same_numbers_and_dtype_as_a_batch(rng):
    q = random_quaternions(rng, 5)
    v = rng.normal(size=(5, 3))
    for n in range(5):
        assert np.array_equal(qe.multiply(q[n], q[4 - n]), qe.multiply(q, q[::-1])[n])
        assert np.array_equal(qe.rotate(q[n], v[n]), qe.rotate(q, v)[n])
    single = qe.multiply(q[0].astype(np.float32), q[1].astype(np.float32))
    assert single.dtype == np.float32 and single.shape == (4,)
