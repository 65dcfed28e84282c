"""Chapter 2, Hamilton's algebra: the checkers and the demos of its course module."""

import functools

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, assert_each_slip_named, refusal_laws

import quatedu as qe
from quatedu.course import hamiltons_algebra as chapter


def _eigen_product(p, q):
    from quatedu.course import eigen_transforms

    return eigen_transforms.hamilton_product(p, q)


def _product_by_hand(p, q):
    """The notebook's solution: the (S, V) form."""
    s1, v1, s2, v2 = p[0], np.asarray(p[1:]), q[0], np.asarray(q[1:])
    return np.array([s1 * s2 - v1 @ v2, *(s1 * v2 + s2 * v1 + np.cross(v1, v2))])


def _product_from_the_table(p, q):
    """The sixteen terms, each pair of units read off the table."""
    a1, b1, c1, d1 = p
    a2, b2, c2, d2 = q
    return [a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2, a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2, a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2, a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2]


def _inverse_by_hand(q):
    w, x, y, z = q
    return np.array([w, -x, -y, -z]) / (w * w + x * x + y * y + z * z)


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_product_by_hand, lambda p, q: _product_by_hand(p, q), False, lambda p, q: _product_by_hand(q, p), "q p"),
    (chapter.check_inverse_by_hand, lambda q: _inverse_by_hand(q), False, lambda q: np.array([q[0], -q[1], -q[2], -q[3]]), "conjugate"),
    (chapter.check_norm_of_1234, np.sqrt(30), False, 30, "squared norm"),
]


def test_product_highlights_the_table_cell_and_reports_typos():
    figure = chapter.draw_product("i", "j")
    table, gold = figure.axes[0].tables  # the table, and the same cells laid over it showing the gold one
    shown = [key for key, cell in gold.get_celld().items() if cell.get_visible()]
    assert shown == [(2, 2)] and gold[2, 2].get_facecolor()[:3] != (1.0, 1.0, 1.0)  # row i (2nd data row), column j
    assert "k" in table[2, 2].get_text().get_text() == gold[2, 2].get_text().get_text()
    figure = chapter.draw_product("i", "jx")
    assert any("could not read" in t.get_text() for t in figure.axes[1].texts)


# every slip a checker names is recognised, with its own message, and every equivalent right answer is accepted
@pytest.mark.parametrize(
    ("checker", "mistakes"),
    [
        (chapter.check_norm_of_1234, chapter.NORM_MISTAKES),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, capsys):
    assert_each_slip_named(checker, mistakes, capsys)


def test_norm_accepts_the_printed_precision(capsys):
    assert chapter.check_norm_of_1234(5.477) is True
    assert chapter.check_norm_of_1234(np.float32(np.sqrt(30))) is True
    assert chapter.check_norm_of_1234(5.2) is False
    assert "not quite" in capsys.readouterr().out
    assert chapter.check_norm_of_1234(5.48) is False  # three digits: rounded, and said so
    assert "rounded" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("checker", "mistakes"),
    [(chapter.check_product_by_hand, chapter.PRODUCT_MISTAKES), (chapter.check_inverse_by_hand, chapter.INVERSE_MISTAKES)],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_slip_of_a_function_exercise_is_named_on_a_case_that_exposes_it(checker, mistakes, capsys):
    for buggy, message in mistakes:
        assert checker(buggy) is False
        assert message in capsys.readouterr().out
    assert checker(lambda *args: None) is None
    assert capsys.readouterr().out == ""


def test_product_and_inverse_accept_every_right_function_and_agree_with_sympy(capsys):
    for right in (_product_by_hand, _product_from_the_table):
        assert chapter.check_product_by_hand(right) is True
    assert chapter.check_inverse_by_hand(_inverse_by_hand) is True
    assert chapter.check_inverse_by_hand(lambda q: list(np.array([q[0], -q[1], -q[2], -q[3]]) / np.sum(np.square(q)))) is True
    capsys.readouterr()
    for _, (p, q) in chapter.PRODUCT_CASES:  # the reference is sympy's product too
        theirs = sp.Quaternion(*p) * sp.Quaternion(*q)
        assert np.allclose(qe.multiply(p, q), [float(c) for c in (theirs.a, theirs.b, theirs.c, theirs.d)])
    for _, (q,) in chapter.INVERSE_BY_HAND_CASES:
        assert np.allclose(qe.multiply(q, qe.inverse(q)), [1, 0, 0, 0])


def test_commutator_accepts_every_form_and_names_each_slip(capsys):
    S1, S2, V1, V2, dot, cross = chapter.sv_symbols()
    pq, qp = [S1 * S2 - dot, S1 * V2 + S2 * V1 + cross], [S2 * S1 - dot, S2 * V1 + S1 * V2 - cross]
    for form in ([0, 2 * cross], sp.Matrix(pq) - sp.Matrix(qp), [a - b for a, b in zip(pq, qp)], (0, cross + cross), "[0, 2*cross]"):
        assert chapter.check_commutator(form) is True
        assert "✅" in capsys.readouterr().out
    assert chapter.check_commutator(...) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_commutator([0, 0, 2 * cross]) is False  # three entries
    assert "shape" in capsys.readouterr().out
    assert chapter.check_commutator([0, 2 * sp.Symbol("t")]) is False
    assert "does not define" in capsys.readouterr().out


def test_the_sv_answer_is_the_component_commutator():
    """(0, 2 cross) of the (S, V) form is what the product gives in components: (0, 2 V1 × V2)."""
    w1, x1, y1, z1, w2, x2, y2, z2 = sp.symbols("w1 x1 y1 z1 w2 x2 y2 z2", real=True)
    p, q = [w1, x1, y1, z1], [w2, x2, y2, z2]
    difference = sp.Matrix(qe.multiply(p, q)) - sp.Matrix(qe.multiply(q, p))
    assert sp.expand(difference - sp.Matrix([0, *(2 * sp.Matrix(p[1:]).cross(sp.Matrix(q[1:])))])) == sp.zeros(4, 1)


def test_kji_prediction_reveals_the_answer_either_way(capsys):
    assert chapter.check_kji_prediction(" B ") is True
    assert "+1" in capsys.readouterr().out
    for wrong in "acd":
        assert chapter.check_kji_prediction(wrong) is False
        assert "three swaps" in capsys.readouterr().out
    assert chapter.check_kji_prediction("e") is False
    assert "choose one of" in capsys.readouterr().out
    assert chapter.check_kji_prediction(...) is None


def test_the_kji_reveal_is_true():
    from quatedu import algebra

    one, i, j, k = np.eye(4)
    assert np.array_equal(algebra.multiply(algebra.multiply(k, j), i), one)


def test_inverse_repair_finds_each_bug_and_accepts_the_fix(capsys):
    assert chapter.check_inverse_repair(chapter.tutorial_inverse) is False
    assert "z still keeps its sign" in capsys.readouterr().out

    def divides_by_the_norm(q):
        w, x, y, z = q
        return np.array([w, -x, -y, -z]) / np.sqrt(w * w + x * x + y * y + z * z)

    assert chapter.check_inverse_repair(divides_by_the_norm) is False
    assert "you divided by |q|" in capsys.readouterr().out
    assert chapter.check_inverse_repair(lambda q: np.array([q[0], -q[1], -q[2], -q[3]])) is False
    assert "conjugate alone" in capsys.readouterr().out

    def fixed(q):
        w, x, y, z = q
        return np.array([w, -x, -y, -z]) / (x * x + y * y + z * z + w * w)

    from quatedu import algebra

    for right in (fixed, lambda q: list(np.array([q[0], -q[1], -q[2], -q[3]]) / algebra.squared_norm(q))):
        assert chapter.check_inverse_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q): ...

    assert chapter.check_inverse_repair(untried) is None
    assert chapter.check_inverse_repair(lambda q: 1 / 0) is False
    out = capsys.readouterr().out
    assert "ZeroDivisionError" in out and "Traceback" not in out


def _rotation_inverse(q):
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(q, scalar_first=True).inv().as_quat(scalar_first=True)


def _commutator_by_sympy():
    p, q = sp.Quaternion(W1, X1, Y1, Z1), sp.Quaternion(W2, X2, Y2, Z2)
    difference = p * q - q * p
    return [difference.a, difference.b, difference.c, difference.d]


def _tutorial_conjugate_only_fixed(q):
    """A repair of the conjugate that forgets the tutorial divides by N(q): right for q = k only."""
    w, x, y, z = q
    return np.array([w, -x, -y, -z])


def _fixed_by_the_library(q):
    return qe.conjugate(q) / qe.squared_norm(q)


def _one(q):
    return np.array([1.0, 0.0, 0.0, 0.0])


W1, X1, Y1, Z1, W2, X2, Y2, Z2 = sp.symbols("w1 x1 y1 z1 w2 x2 y2 z2", real=True)
V1, V2 = sp.Matrix([X1, Y1, Z1]), sp.Matrix([X2, Y2, Z2])
S_1, S_2, V_1, V_2, DOT, CROSS = chapter.sv_symbols()
by_hand = list(qe.multiply([W1, X1, Y1, Z1], [W2, X2, Y2, Z2]))  # the chapter's expansion, as its notebook names it


def _product_by_sympy(p, q):
    product = sp.Quaternion(*p) * sp.Quaternion(*q)
    return np.array([product.a, product.b, product.c, product.d], dtype=float)


def _product_by_scipy(p, q):
    from scipy.spatial.transform import Rotation

    return (Rotation.from_quat(p, scalar_first=True) * Rotation.from_quat(q, scalar_first=True)).as_quat(scalar_first=True)


def _product_for_the_printed_pair_only(p, q):
    """The (S, V) form with the cross product's sign guessed from the shown pair: right when V1 × V2 = 0 only."""
    s1, v1, s2, v2 = p[0], np.asarray(p[1:]), q[0], np.asarray(q[1:])
    return np.array([s1 * s2 - v1 @ v2, *(s1 * v2 + s2 * v1)])


def _inverse_z_unflipped(q):
    w, x, y, z = q
    return np.array([w, -x, -y, z]) / (w * w + x * x + y * y + z * z)


# the answers that do not understand, each refused with a message that names the slip
NOT_UNDERSTANDING = {
    chapter.check_product_by_hand: [
        ("a constant: the product of the question, copied out", lambda p, q: np.array([-60.0, 12, 30, 24]), "same quaternion for every p and q"),
        ("the library call it replaces", qe.multiply, "library's own multiply"),
        ("the library inside a lambda", lambda p, q: qe.multiply(p, q), "calls multiply"),
        ("sympy's Quaternion", _product_by_sympy, "calls Quaternion"),
        ("SciPy's composition", _product_by_scipy, "calls Rotation"),
        ("the chapter's own expansion, evaluated", lambda p, q: [float(c.subs(dict(zip(sp.symbols("w1 x1 y1 z1 w2 x2 y2 z2", real=True), [*p, *q])))) for c in by_hand], "calls by_hand"),
        ("the course's own helper", chapter._scalar_vector_product, "course's own"),
        ("the other order, q p", lambda p, q: _product_by_hand(q, p), "that is q p"),
        ("the cross product left out: right when V1 × V2 = 0 only, as for a real factor", _product_for_the_printed_pair_only, "left out the cross product"),
        ("the dot product added", lambda p, q: np.r_[p[0] * q[0] + np.dot(p[1:], q[1:]), _product_by_hand(p, q)[1:]], "count negatively"),
        ("numpy's componentwise *", lambda p, q: np.asarray(p) * np.asarray(q), "component by component"),
        ("the sum p + q", lambda p, q: np.asarray(p) + np.asarray(q), "the sum p + q"),
        ("the course's own helper inside a lambda", lambda p, q: chapter._scalar_vector_product(np.asarray(p), np.asarray(q)), "calls the course's own _scalar_vector_product"),
        ("the course's own helper, as a partial", functools.partial(chapter._scalar_vector_product, dot_sign=-1), "calls the course's own _scalar_vector_product"),
        ("the course's own 'other order' slip, with the factors swapped back", lambda p, q: chapter._product_in_the_other_order(q, p), "calls the course's own _product_in_the_other_order"),
        ("chapter 14's Eigen-style product", lambda p, q: _eigen_product(p, q), "calls the course's own hamilton_product"),
    ],
    chapter.check_inverse_by_hand: [
        ("a constant: the inverse of 1 + i + j + k, copied out", lambda q: np.array([0.25, -0.25, -0.25, -0.25]), "same quaternion for every q"),
        ("the library call it replaces", qe.inverse, "library's own inverse"),
        ("the library inside a lambda", lambda q: qe.inverse(q), "calls inverse"),
        ("the library's conjugate, divided by hand", lambda q: qe.conjugate(q) / np.sum(np.square(q)), "calls conjugate"),
        ("the Quaternion class", lambda q: np.asarray(qe.Quaternion(*q).inverse().components, dtype=float), "calls Quaternion"),
        ("SciPy's inverse of the rotation: right for unit q only", lambda q: _rotation_inverse(q), "calls Rotation"),
        ("the conjugate alone: right for the unit k only", lambda q: np.array([q[0], -q[1], -q[2], -q[3]]), "that is the conjugate"),
        ("divided by |q|", lambda q: np.array([q[0], -q[1], -q[2], -q[3]]) / np.sqrt(np.sum(np.square(q))), "divided by |q|"),
        ("q divided by |q|², not conjugated", lambda q: np.asarray(q) / np.sum(np.square(q)), "forgot to conjugate"),
        ("each component inverted", lambda q: 1 / np.asarray(q, dtype=float), "inverts each component"),
        ("the tutorial's conjugate, z unflipped", _inverse_z_unflipped, "z kept its sign"),
        ("the inverse negated", lambda q: -_inverse_by_hand(q), "w changed sign"),
        ("the course's own slip (the conjugate alone), divided by hand", lambda q: chapter._inverse_without_division(q) / np.sum(np.square(q)), "calls the course's own _inverse_without_division"),
        ("the course's own slip (divided by |q|), divided by |q| again", lambda q: chapter._inverse_dividing_by_the_norm(q) / np.linalg.norm(q), "calls the course's own _inverse_dividing_by_the_norm"),
        ("the library's power q^−1", lambda q: qe.power(q, -1), "calls power"),
        ("the library's exp(−log q)", lambda q: qe.exp(-qe.log(q)), "calls log"),
    ],
    chapter.check_norm_of_1234: [
        ("a constant, the norm of a unit quaternion", 1, "unit quaternion"),
        ("the squared norm", 30, "squared norm"),
        ("the sum of the components", 10, "sum of the components"),
        ("the vector part only", np.sqrt(29), "vector part alone"),
        ("the norm printed in the chapter, of another quaternion", 7, "your norm squared is 49"),
        ("rounded to three digits", 5.48, "rounded"),
        ("the vector part only, rounded", 5.39, "vector part alone"),
    ],
    chapter.check_commutator: [
        ("a constant: zero, as if quaternions commuted", [0, 0], "as if quaternions commuted"),
        ("a constant that is not zero", [0, 2], "does not depend on p and q"),
        ("the library call, in components", sp.Matrix(qe.multiply([W1, X1, Y1, Z1], [W2, X2, Y2, Z2])) - sp.Matrix(qe.multiply([W2, X2, Y2, Z2], [W1, X1, Y1, Z1])), "in components"),
        ("sympy's Quaternion, in components", _commutator_by_sympy(), "in components"),
        ("the value printed above, (0, 2 V1 × V2) in components", [0, *(2 * V1.cross(V2))], "in components"),
        ("V1 × V2 once", [0, CROSS], "holds it twice"),
        ("the other order, q p − p q", [0, -2 * CROSS], "the other order"),
        ("the scalar parts not cancelled", [-2 * DOT, 0], "the scalar parts cancel"),
        ("S1 V2 + S2 V1 not cancelled", [0, 2 * (S_1 * V_2 + S_2 * V_1) + 2 * CROSS], "the same in both orders"),
        ("p q + q p", [2 * (S_1 * S_2 - DOT), 2 * (S_1 * V_2 + S_2 * V_1)], "p q + q p"),
        ("V1 × V2 written as a product of symbols", [0, 2 * V_1 * V_2], "the symbol cross"),
    ],
    chapter.check_kji_prediction: [
        ("option a, like ijk", "a", "three swaps"),
        ("option c", "c", "three swaps"),
        ("option d", "d", "three swaps"),
        ("not an option", "+1", "choose one of"),
    ],
    chapter.check_inverse_repair: [
        ("the library call it replaces", qe.inverse, "from the library"),
        ("the library inside a lambda", lambda q: qe.inverse(q), "from the library"),
        ("the library's conjugate for the line that was wrong", _fixed_by_the_library, "from the library"),
        ("the Quaternion class", lambda q: np.asarray(qe.Quaternion(*q).inverse()), "from the library"),
        ("a constant", _one, "not"),
        ("the tutorial unrepaired", chapter.tutorial_inverse, "z still keeps its sign"),
        ("a repair of the conjugate that drops the division: right for the unit q = k only", _tutorial_conjugate_only_fixed, "conjugate alone"),
        ("the whole result negated: right for q = k only", lambda q: -chapter.tutorial_inverse(q), "negating the whole result"),
        ("the course's own slip (the conjugate alone), divided by hand", lambda q: chapter._inverse_without_division(q) / np.sum(np.square(q)), "calls the course's own _inverse_without_division"),
        ("the library's power q^−1", lambda q: qe.power(q, -1), "calls power"),
        ("the library's exp(−log q)", lambda q: qe.exp(-qe.log(q)), "calls log"),
    ],
}

(
    test_every_checker_lists_the_answers_that_do_not_understand,
    test_checker_refuses_an_answer_that_does_not_understand,
) = refusal_laws(chapter, NOT_UNDERSTANDING)


# --- the chapter's random claims, over every seed -------------------------------------------------


def _unit_batches(size):
    """One batch of ``size`` unit quaternion pairs per seed, stacked: (seeds, 2, size, 4)."""
    return np.stack([qe.normalize(np.random.default_rng(seed).normal(size=(2, size, 4))) for seed in SEEDS])


def test_the_product_agrees_with_scipy_up_to_sign_for_every_seed():
    """SciPy composes rotations, and a rotation is q or −q: the chapter's 100 pairs agree up to sign, for each seed."""
    from scipy.spatial.transform import Rotation

    p, q = _unit_batches(100).transpose(1, 0, 2, 3).reshape(2, -1, 4)
    theirs = (Rotation.from_quat(p, scalar_first=True) * Rotation.from_quat(q, scalar_first=True)).as_quat(scalar_first=True)
    assert np.abs(np.abs(np.sum(qe.multiply(p, q) * theirs, axis=-1)) - 1).max() < 1e-12


def test_unit_quaternions_stay_unit_and_invert_by_conjugation_for_every_seed():
    q = _unit_batches(1000)[:, 0].reshape(-1, 4)
    assert np.abs(qe.norm(qe.multiply(q, q[::-1])) - 1).max() < 1e-12
    assert np.abs(qe.inverse(q) - qe.conjugate(q)).max() < 1e-12


def test_the_norm_is_multiplicative_for_every_seed():
    """|pq| = |p||q| (Euler's four-square identity) on arbitrary, not only unit, quaternions."""
    p, q = np.random.default_rng(0).normal(size=(2, len(SEEDS) * 100, 4)) * 3
    assert np.allclose(qe.norm(qe.multiply(p, q)), qe.norm(p) * qe.norm(q), rtol=1e-12)
