"""Chapter 2, Hamilton's algebra: type two quaternions, see their products."""

import numpy as np

from .. import algebra
from ..quaternion import Quaternion
from .demo import Demo, moves, panels
from .exercise import (
    calls,
    check,
    check_choice,
    check_expression,
    check_function,
    library_shortcut,
    reads_no_input,
    say,
)
from .kit import presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)

UNIT_NAMES = ("1", "i", "j", "k")


def draw_product(p_text, q_text, figure=None):
    """The product p q of two typed quaternions, and where it sits in Hamilton's table.

    ``p_text`` and ``q_text`` are written like ``"i"``, ``"-k"`` or ``"1 + 2i - 3j + 0.5k"``.
    When both are ±1, ±i, ±j or ±k, the table cell of the product is highlighted.
    """
    return product_picture(figure)(p_text, q_text)


def product_picture(figure=None):
    """``draw_product``'s Hamilton table and its title, drawn once; returns ``show(p_text, q_text)``,
    which colours the product's cell, writes the products (or what could not be read) and returns the figure.

    The gold cell is the same table laid over the first, with every cell hidden but the product's:
    a step draws that one cell and the products, not the sixteen cells' text again.
    """
    fig, (table_ax, text_ax) = panels(figure, (10, 4), None, None, width_ratios=(1.2, 1))
    units = np.eye(4)
    table_ax.set_axis_off()
    cells = [[str(Quaternion.from_array(algebra.multiply(a, b))) for b in units] for a in units]

    def hamilton_table():
        table = table_ax.table(
            cellText=cells, rowLabels=[f"   {name}   " for name in UNIT_NAMES],  # (spaces: room about the labels,
            colLabels=UNIT_NAMES, loc="center", cellLoc="center", rowLoc="center",  # whose cells fit their text)
        )
        table.scale(1, 2)
        return table

    hamilton_table()  # every cell white
    gold = moves(hamilton_table())  # the same cells over them: only the product's shows, in gold
    for cell in gold.get_celld().values():
        cell.set_facecolor("gold")
        cell.set_visible(False)
    table_ax.set_title("row × column; gold: the cell of p q, sign aside")
    text_ax.set_axis_off()
    products = moves(text_ax.text(0, 0.9, "", va="top", family="monospace"))
    error = moves(text_ax.text(0, 0.5, "", wrap=True, color="tab:red"))

    def show(p_text, q_text):
        for cell in gold.get_celld().values():
            cell.set_visible(False)
        try:
            p, q = Quaternion.parse(p_text), Quaternion.parse(q_text)
        except ValueError as reason:
            products.set_text("")
            error.set_text(str(reason))
            return fig
        error.set_text("")
        row, column = _unit_index(p), _unit_index(q)
        if row is not None and column is not None:
            gold[row + 1, column].set_visible(True)
        products.set_text("\n".join([
            f"p = {p}",
            f"q = {q}",
            "",
            f"p q = {p * q}",
            f"q p = {q * p}",
            "",
            f"|p| |q| = {float(p.norm() * q.norm()):.4g}",
            f"|p q|   = {float((p * q).norm()):.4g}",
        ]))
        return fig

    return show


def _unit_index(q):
    """0-3 when q is ±1, ±i, ±j or ±k (the sign ignored), else None."""
    components = np.asarray(q.components, float)
    nonzero = np.flatnonzero(components)
    if len(nonzero) == 1 and abs(components[nonzero[0]]) == 1:
        return int(nonzero[0])
    return None


def _product_controls():
    import ipywidgets

    return {
        "p_text": ipywidgets.Text(value="i", description="p =", continuous_update=False),
        "q_text": ipywidgets.Text(value="j", description="q =", continuous_update=False),
    }


P_BY_HAND, Q_BY_HAND = np.array([1, 2, 3, 4]), np.array([5, 6, 7, 8])


def _scalar_vector_product(p, q, dot_sign=-1, cross=True):
    """(S1 S2 − V1·V2, S1 V2 + S2 V1 + V1 × V2), with the slips a hand calculation makes."""
    (s1, v1), (s2, v2) = (p[0], p[1:]), (q[0], q[1:])
    return np.array([s1 * s2 + dot_sign * (v1 @ v2), *(s1 * v2 + s2 * v1 + (np.cross(v1, v2) if cross else 0))])


def _product_in_the_other_order(p, q):
    return algebra.multiply(q, p)


def _each_scalar_with_its_own_vector(p, q):
    (s1, v1), (s2, v2) = (p[0], p[1:]), (q[0], q[1:])
    return np.array([s1 * s2 - v1 @ v2, *(s1 * v1 + s2 * v2 + np.cross(v1, v2))])


#: The slips of exercise 1, as functions of (p, q), each with its message.
PRODUCT_MISTAKES = [
    (_product_in_the_other_order, "that is q p: the order matters, and the cross product V1 × V2 changes sign."),
    (lambda p, q: _scalar_vector_product(p, q, cross=False), "you left out the cross product V1 × V2."),
    (lambda p, q: _scalar_vector_product(p, q, dot_sign=+1), "the scalar part is S1 S2 − V1·V2: i² = j² = k² = −1 makes the dot product count negatively."),
    (_each_scalar_with_its_own_vector, "each scalar multiplies the other's vector: the vector part is S1 V2 + S2 V1 + V1 × V2."),
    (lambda p, q: p * q, "that multiplies component by component; the product of quaternions mixes them: use the table."),
    (lambda p, q: p + q, "that is the sum p + q, component by component; the product multiplies every unit of p by every unit of q."),
]

#: Where exercise 1 runs the learner's ``product(p, q)``: the pair of the old question, ij and ji
#: (the table's own cells, where the order shows), a real factor, and two pairs with every component set.
PRODUCT_CASES = [
    ("(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)", (P_BY_HAND.astype(float), Q_BY_HAND.astype(float))),
    ("i j", (np.eye(4)[1], np.eye(4)[2])),
    ("j i", (np.eye(4)[2], np.eye(4)[1])),
    ("2 (1 − i + j − k), a real factor", (np.array([2.0, 0.0, 0.0, 0.0]), np.array([1.0, -1.0, 1.0, -1.0]))),
    ("(0.5 − 1.5i + 2j + 0.25k)(−1 + 3i − 0.5j + 2k)", (np.array([0.5, -1.5, 2.0, 0.25]), np.array([-1.0, 3.0, -0.5, 2.0]))),
    ("(2 + i − j + 3k)(−3 + 2i + 4j − k)", (np.array([2.0, 1.0, -1.0, 3.0]), np.array([-3.0, 2.0, 4.0, -1.0]))),
]

#: What computes the product for the learner: quatedu's, sympy's and SciPy's, and the chapter's own
#: symbolic expansion above the exercise, evaluated.
READY_MADE_PRODUCTS = {"multiply", "Quaternion", "Rotation", "lambdify", "by_hand", "ours", "scalar_vector", "left_matrix", "right_matrix", "expanded", "jpl_product"}


def _the_course_s_own(function, what, allowed=()):
    """This module's own right product handed over as the answer (its slips are not answers, and are named),
    or a learner's function that calls this module's helpers (its products, inverses and conjugates, right
    or slipped) or another chapter's course product, which compute the answer for it."""
    if function is _scalar_vector_product:
        return f"that is the course's own {function.__name__}: {what}"
    if getattr(function, "__module__", None) == __name__:
        return None  # a slip of this module's own, handed in: check_function names it
    helpers = {name: thing for name, thing in globals().items()
               if callable(thing) and getattr(thing, "__module__", None) == __name__ and name not in allowed and not name.startswith(("check_", "draw_", "sv_symbols", "product_demo"))}
    used = calls(function, helpers, library_only=True) | calls(function, OTHER_CHAPTERS_PRODUCTS)
    if used:
        return f"your function calls the course's own {', '.join(sorted(used))}, which does that work for you: {what}"
    return None


#: Other chapters' course modules that multiply quaternions (chapter 14's Eigen-style product, chapter 7's sympy one).
OTHER_CHAPTERS_PRODUCTS = {"hamilton_product", "_sympy_product"}


def check_product_by_hand(function):
    """The learner's ``product(p, q)``, written from the table or the (S, V) form, run on the cases
    that expose each slip; a call of quatedu's, sympy's or SciPy's product is refused by reading the code."""
    if function is Ellipsis:
        return None
    if callable(function):
        what = "write the product yourself, from the table or the (S, V) form; qe.multiply confirms it afterwards."
        shortcut = library_shortcut(function, READY_MADE_PRODUCTS, what) or _the_course_s_own(function, what)
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, PRODUCT_CASES):
            return say(False, "your function gives the same quaternion for every p and q: the product of the question, copied out, answers that pair only.")
    return check_function(function, algebra.multiply, PRODUCT_CASES, PRODUCT_MISTAKES, what="your product")


ONE_PLUS_I_J_K = np.ones(4)


def _inverse_z_unflipped(q):
    w, x, y, z = q
    return np.array([w, -x, -y, z]) / (w * w + x * x + y * y + z * z)


def _inverse_componentwise(q):
    with np.errstate(divide="ignore"):
        return 1 / np.asarray(q, dtype=float)


#: The slips of exercise 2, as functions of q.
INVERSE_MISTAKES = [
    (lambda q: algebra.conjugate(q), "that is the conjugate: it is the inverse only for a unit quaternion; divide by |q|²."),
    (lambda q: algebra.conjugate(q) / np.sqrt(algebra.squared_norm(q)), "you divided by |q|; the inverse is q* / |q|², so divide by the squared norm."),
    (lambda q: np.asarray(q) / algebra.squared_norm(q), "you divided q by |q|², but forgot to conjugate it: the inverse is q* / |q|²."),
    (_inverse_componentwise, "that inverts each component: the inverse is q* / |q|², so that q q⁻¹ = 1."),
    (_inverse_z_unflipped, "z kept its sign, as in the source tutorial's q*: the conjugate flips all three of x, y and z."),
    (lambda q: -algebra.conjugate(q) / algebra.squared_norm(q), "w changed sign too: the conjugate keeps w and flips x, y and z."),
]

#: Where exercise 2 runs the learner's ``inverse(q)``: the 1 + i + j + k of the old question, the
#: unit k (where the conjugate alone is right), a real 2, and two more with |q| ≠ 1.
INVERSE_BY_HAND_CASES = [
    ("q = 1 + i + j + k", (ONE_PLUS_I_J_K,)),
    ("q = k, a unit quaternion", (np.eye(4)[3],)),
    ("q = 2, a real", (np.array([2.0, 0.0, 0.0, 0.0]),)),
    ("q = 2 − 3j + 4k", (np.array([2.0, 0.0, -3.0, 4.0]),)),
    ("q = 0.5 + i − 2j + 0.5k", (np.array([0.5, 1.0, -2.0, 0.5]),)),
]

#: What inverts for the learner: the inverse itself, the conjugate it is built from, and the classes that hold them.
READY_MADE_INVERSES = {"inverse", "conjugate", "Quaternion", "Rotation", "tutorial_inverse", "power", "log"}


def check_inverse_by_hand(function):
    """The learner's ``inverse(q)``, written as q* / |q|² from the components, run on the cases that
    expose each slip; a call of the library's inverse or conjugate is refused by reading the code."""
    if function is Ellipsis:
        return None
    if callable(function):
        what = "write q* and |q|² from the components yourself; qe.inverse confirms it afterwards."
        shortcut = library_shortcut(function, READY_MADE_INVERSES, what) or _the_course_s_own(function, what)
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, INVERSE_BY_HAND_CASES):
            return say(False, "your function gives the same quaternion for every q: the inverse of 1 + i + j + k, copied out, inverts that q only.")
    with np.errstate(divide="ignore", invalid="ignore"):  # 1/q componentwise is the learner's own inf, named above
        return check_function(function, algebra.inverse, INVERSE_BY_HAND_CASES, INVERSE_MISTAKES, what="your inverse")


#: The slips of exercise 3.
NORM_MISTAKES = [
    (30.0, "30 is the squared norm w² + x² + y² + z²; the norm is its square root."),
    (10.0, "10 is the sum of the components; the norm is the square root of the sum of their squares."),
    (np.sqrt(29), "√29 is the length of the vector part alone; the norm counts w too: √(1 + 4 + 9 + 16)."),
    (np.sqrt(10), "√10 is the square root of the sum of the components; the norm squares each component first."),
    (1.0, "1 is the norm of a unit quaternion; 1 + 2i + 3j + 4k is not one: square its four components and add."),
]


#: A norm this close to a value, but not to the digits printed, was rounded from it.
ROUNDED = 0.02


def _hint_for_norm(answer):
    for wrong, message in NORM_MISTAKES:  # a slip rounded to fewer digits is still that slip
        if abs(float(answer) - wrong) < ROUNDED:
            return message
    if abs(float(answer) - np.sqrt(30)) < ROUNDED:
        return "close, but rounded: √30 = 5.4772…; type four digits (5.477), or let numpy compute it."
    return f"not quite: your norm squared is {float(answer) ** 2:.4g}; the norm squared is w² + x² + y² + z²."


def check_norm_of_1234(answer):
    """The norm (length) of 1 + 2i + 3j + 4k."""
    return check(answer, np.sqrt(30), NORM_MISTAKES, what="the norm", hint=_hint_for_norm)


# --- derive: the commutator, in the (S, V) form ------------------------------------------------


def sv_symbols():
    """The symbols of exercise 4: the scalar parts S1, S2, the vector parts V1, V2, and their
    products dot = V1·V2 and cross = V1 × V2, all plain real symbols (a vector part of the answer
    is a sum of V1, V2 and cross with scalar coefficients)."""
    import sympy

    return sympy.symbols("S1 S2 V1 V2 dot cross", real=True)


COMPONENT_FORM = ("that is pq − qp in components, which sympy and qe.multiply compute for you: this exercise asks for the (S, V) form, "
                  "[scalar part, vector part] in S1, S2, V1, V2, dot and cross.")


def check_commutator(answer):
    """p q − q p in the (S, V) form, ``[scalar part, vector part]`` in the symbols of ``sv_symbols``:
    (0, 2 V1 × V2), that is ``[0, 2 * cross]``. The library has no (S, V) form to hand over: a
    component answer (four entries in w1 … z2) is refused with that said."""
    import sympy

    if answer is Ellipsis:
        return None
    S1, S2, V1, V2, dot, cross = symbols = sv_symbols()
    if isinstance(answer, str):  # "[0, 2*cross]": its names are the exercise's symbols
        try:
            answer = sympy.sympify(answer, locals={str(s): s for s in symbols})
        except (sympy.SympifyError, TypeError, ValueError, SyntaxError):
            return say(False, f"p q − q p should be [scalar part, vector part] in S1, S2, V1, V2, dot and cross; got {answer!r}")
    if _has_four_entries(answer):
        return say(False, COMPONENT_FORM)
    if _is_constant_matrix(answer):
        return say(False, "your p q − q p does not depend on p and q: write pq and qp in the (S, V) form and subtract.")
    same_in_both = S1 * V2 + S2 * V1
    return check_expression(
        answer,
        [0, 2 * cross],
        symbols,
        [
            ([0, 0], "that is 0, as if quaternions commuted; the table says ij = k but ji = −k."),
            ([0, cross], "that is V1 × V2: p q has + V1 × V2 and q p has − V1 × V2, so the difference holds it twice."),
            ([0, -2 * cross], "that is q p − p q, the other order: in p q the cross product is + V1 × V2."),
            ([-2 * dot, 0], "the dot product is the same in both orders (V1·V2 = V2·V1): the scalar parts cancel."),
            ([-2 * dot, 2 * cross], "the dot product is the same in both orders (V1·V2 = V2·V1): the scalar parts cancel."),
            ([0, 2 * same_in_both + 2 * cross], "S1 V2 + S2 V1 is the same in both orders: it cancels, and only the cross product is left."),
            ([0, 2 * same_in_both], "S1 V2 + S2 V1 is the same in both orders, so it cancels; what changes sign is the cross product."),
            ([2 * (S1 * S2 - dot), 2 * same_in_both], "that is p q + q p: the cross products cancelled and the rest doubled; subtract q p instead."),
            ([0, 2 * V1 * V2], "V1 V2 is not a product of vectors sympy knows: write V1 × V2 as the symbol cross."),
        ],
        what="p q − q p",
    )


def _is_constant_matrix(answer):
    """A list or Matrix of numbers other than all zeros (that slip has its own message)."""
    import sympy

    if not isinstance(answer, (list, tuple, sympy.MatrixBase)):
        return False
    try:
        entries = list(sympy.Matrix(answer))
    except (TypeError, ValueError, sympy.SympifyError):
        return False
    return all(sympy.sympify(e).is_number for e in entries) and any(sympy.sympify(e) != 0 for e in entries)


def _has_four_entries(answer):
    import sympy

    try:
        return len(sympy.Matrix(answer)) == 4 if isinstance(answer, (list, tuple, sympy.MatrixBase, np.ndarray)) else False
    except (TypeError, ValueError, sympy.SympifyError):
        return False


# --- predict: k j i -----------------------------------------------------------------------------

KJI_CHOICES = {
    "a": "k j i = −1, like i j k",
    "b": "k j i = +1",
    "c": "k j i = −i",
    "d": "k j i = k",
}


def check_kji_prediction(answer):
    """Predict k j i before the computation reveals it (Hamilton's line says i j k = −1)."""
    return check_choice(
        answer,
        "b",
        KJI_CHOICES,
        "k j = −i, and (−i) i = −i² = +1: reversing the order of the three units flips the sign of the product, "
        "because each swap of two different units flips it and the reversal is three swaps.",
    )


# --- debug: the source tutorial's conjugate and inverse ---------------------------------------


def tutorial_inverse(q):
    """The inverse as the source tutorial prints it: 1/q = q* / N(q), with its q* = w − xi − yj − k."""
    w, x, y, z = q
    conjugate = np.array([w, -x, -y, z])  # the tutorial's formula drops the z of −zk: here, z is left unflipped
    squared_norm = x * x + y * y + z * z + w * w  # the tutorial's N(q)
    return conjugate / squared_norm


def _inverse_dividing_by_the_norm(q):
    return algebra.conjugate(q) / np.sqrt(np.sum(np.square(q)))


def _inverse_without_division(q):
    return algebra.conjugate(q)


#: The cases that expose the bugs: z ≠ 0, and |q| ≠ 1.
INVERSE_CASES = [("q = k", ([0.0, 0.0, 0.0, 1.0],)), ("q = 1 + i + j + k", ([1.0, 1.0, 1.0, 1.0],)), ("q = 2 − 3j + 4k", ([2.0, 0.0, -3.0, 4.0],))]


def _negated_tutorial_inverse(q):
    return -tutorial_inverse(q)


def _conjugate_flipping_w(q):
    w, x, y, z = q
    return np.array([-w, -x, -y, -z]) / (w * w + x * x + y * y + z * z)


#: The library names that do the repair's work: the inverse itself, and the conjugate the tutorial got wrong.
LIBRARY_INVERSES = {"inverse", "conjugate", "Quaternion", "power", "log"}


def check_inverse_repair(function):
    """The learner's repair of ``tutorial_inverse``: right on every case in ``INVERSE_CASES``,
    written from the tutorial's two formulas, not by calling quatedu's inverse or conjugate."""
    used = calls(function, LIBRARY_INVERSES) | ({"inverse"} if function in (algebra.inverse, Quaternion.inverse) else set())
    if used:
        return say(False, f"your inverse calls {', '.join(sorted(used))} from the library: repair the tutorial's own line for q* instead, so that it flips x, y and z.")
    own = callable(function) and _the_course_s_own(function, "repair the tutorial's own line for q* instead, so that it flips x, y and z.", allowed={"tutorial_inverse"})
    if own:
        return say(False, own)
    return check_function(
        function,
        algebra.inverse,
        INVERSE_CASES,
        [
            (tutorial_inverse, "z still keeps its sign: the conjugate flips all three of x, y and z."),
            (_inverse_dividing_by_the_norm, "you divided by |q|; the tutorial's N(q) is the squared norm, and the squared norm is what the inverse needs: q⁻¹ = q* / |q|²."),
            (_inverse_without_division, "that is the conjugate alone, the inverse only when |q| = 1; divide by |q|²."),
            (_negated_tutorial_inverse, "negating the whole result flips w and z as well: only x, y and z change sign in q*, w keeps its sign."),
            (_conjugate_flipping_w, "w changed sign too: the conjugate keeps w and flips x, y and z."),
        ],
        what="your inverse",
    )


DEMOS = {"product": Demo(draw_product, _product_controls, product_picture, moving=("p_text", "q_text"))}


def product_demo():
    """Type two quaternions, see p q, q p, and the cell of Hamilton's table."""
    return DEMOS["product"].widget()
