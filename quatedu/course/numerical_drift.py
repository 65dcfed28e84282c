"""Chapter 15, numerical drift: error curves, and matrix to quaternion near a half turn."""

from fractions import Fraction

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.legend_handler import HandlerTuple

from .. import algebra, rotation
from ..drift import gram_schmidt, half_turn_errors, naive_from_matrix, nearest_rotation
from .demo import Demo, moves, panels
from .exercise import (
    calls,
    check_choice,
    check_expression,
    check_function,
    reads_no_input,
    say,
)
from .kit import presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)


def draw_errors(curves, xlabel, ylabel, title):
    """Error curves on log–log axes: ``curves`` maps a label to (x, error)."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, (x, error) in curves.items():
        ax.loglog(x, np.maximum(np.abs(error), 1e-18), label=label)
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
    ax.legend()
    return fig


def random_steps(seeds, smallest=0.001, largest=0.1):
    """One small step per seed: a random axis and an angle uniform in [smallest, largest] radians."""
    steps = []
    for seed in seeds:
        rng = np.random.default_rng(seed)
        axis, angle = rng.normal(size=3), rng.uniform(smallest, largest)
        steps.append(rotation.from_axis_angle(axis, angle))
    return np.array(steps)


def stored_step_drift(steps, count, dtype):
    """What each stored step alone makes of ``count`` products: (|q| − 1, |RᵀR − I|, det R), one entry per step.

    Each step is rounded to ``dtype``, as a chain stores it, and then raised to the power
    ``count`` without rounding that matters: |s|² is summed in exact fractions, so
    |q_n| = (|s|²)^(n/2); the matrix is squared repeatedly (27 products for a million), in float64
    for a float32 step (rounding near 10⁻¹⁶ · count, far below its drift) and in 40-digit
    mpmath for a float64 one.
    """
    steps = np.atleast_2d(np.asarray(steps, float))
    stored = steps.astype(dtype).astype(float)
    excess = np.array([float(sum(Fraction(c) ** 2 for c in step) - 1) for step in stored])  # |s|² − 1, exact
    length_error = np.expm1(count / 2 * np.log1p(excess))
    matrices = rotation.to_matrix(steps).astype(dtype).astype(float)
    if dtype == np.float32:
        powers = np.linalg.matrix_power(matrices, count)
        errors = np.swapaxes(powers, -1, -2) @ powers - np.eye(3)
        return length_error, np.sqrt(np.sum(errors**2, axis=(-2, -1))), np.linalg.det(powers)
    import mpmath

    orthogonality, determinant = [], []
    with mpmath.workdps(40):
        for matrix in matrices:
            power = mpmath.matrix(matrix.tolist()) ** count
            orthogonality.append(float(mpmath.mnorm(power.T * power - mpmath.eye(3), "f")))
            determinant.append(float(mpmath.det(power)))
    return length_error, np.array(orthogonality), np.array(determinant)


def draw_near_half_turn(angle_degrees, figure=None):
    """Matrix → quaternion error against the turn angle, naive formula versus Shepperd's."""
    return near_half_turn_picture(figure=figure)(angle_degrees)


def near_half_turn_picture(figure=None):
    """``draw_near_half_turn``'s curves, axes and legends, drawn once; returns ``show(angle_degrees)``,
    which marks each method's error at that angle, shows the legend that names the marks, writes
    the title and returns the figure.

    At 180° the naive formula divides by w = 0: it has no error to plot, so an X at the top
    stands in for its mark, and a second legend, which names the X, replaces the first.
    """
    angles = 180 - np.logspace(-8, 2, 300)
    naive, shepperd = half_turn_errors(angles)
    fig, ax = panels(figure, (7, 4), None)
    for legend in list(fig.legends):  # a figure drawn into before keeps its last legends
        legend.remove()
    naive_curve, = ax.loglog(180 - angles, np.maximum(naive, 1e-17), color="tab:red", label="naive: w = ½√(1 + tr R)")
    shepperd_curve, = ax.loglog(180 - angles, np.maximum(shepperd, 1e-17), color="tab:blue", label="Shepperd: the largest of 4w², 4x², 4y², 4z²")
    here_style = dict(ms=8, mfc="white", mew=2, zorder=3, ls="none")  # white-faced, above the lines
    naive_here = moves(ax.plot([1], [1], "o", color="tab:red", **here_style)[0])
    divides = moves(ax.plot([1], [1], "X", color="tab:red", ms=10, zorder=3, ls="none", label="naive: divides by w = 0")[0])
    shepperd_here = moves(ax.plot([1], [1], "o", color="tab:blue", **here_style)[0])
    ax.set(xlim=(10**2.5, 10**-8.5), ylim=(10**-18, 10),  # fixed, whatever the angle (and 180° − angle falls to the right)
           xlabel="180° − angle (degrees)  (180° drawn at 10⁻⁸)", ylabel="|q − q_true|  (≤ 10⁻¹⁷ drawn at 10⁻¹⁷)")
    title = moves(ax.set_title(""))
    # one entry for the marks of both methods at this angle, red and blue (blue alone where the X stands for red)
    options = dict(handler_map={tuple: HandlerTuple(ndivide=None, pad=0.3)}, fontsize="small",  # (small: clear of the naive curve's top end)
                   loc="upper left", bbox_to_anchor=(0, 0, 1, 1), bbox_transform=ax.transAxes)  # where the axes' own legend goes
    marks = moves(fig.legend([naive_curve, shepperd_curve, (naive_here, shepperd_here)],
                             [naive_curve.get_label(), shepperd_curve.get_label(), "this angle"], **options))
    broken_marks = moves(fig.legend([naive_curve, shepperd_curve, divides, (shepperd_here,)],
                                    [naive_curve.get_label(), shepperd_curve.get_label(), divides.get_label(), "this angle"], **options))
    fig.subplots_adjust(bottom=0.15)  # (room for the two-part axis label)

    def show(angle_degrees):
        (naive_error,), (shepperd_error,) = half_turn_errors(np.array([angle_degrees]))
        where = max(180 - angle_degrees, 1e-8)  # (180° is drawn at 10⁻⁸, 0 error at 10⁻¹⁷: a log axis has no 0)
        broken = not np.isfinite(naive_error)  # the formula divided by w = 0: a mark at the top instead
        naive_here.set_visible(not broken)
        divides.set_visible(broken)
        marks.set_visible(not broken)
        broken_marks.set_visible(broken)
        if broken:
            divides.set_data([where], [1.0])
        else:
            naive_here.set_data([where], [max(naive_error, 1e-17)])
        shepperd_here.set_data([where], [max(shepperd_error, 1e-17)])
        naive_text = "divides by w = 0" if broken else f"{naive_error:.1e}"
        title.set_text(f"{angle_degrees:.6g}°: naive {naive_text}, Shepperd {shepperd_error:.1e}".replace("e-", "e−"))
        return fig

    return show


def _half_turn_controls():
    import ipywidgets

    return {"angle_degrees": ipywidgets.Dropdown(options=[90.0, 170.0, 179.0, 179.9, 179.99, 179.999, 179.9999, 180.0], value=179.99, description="angle (°)")}


#: The drifted quaternion of exercise 1, of length 1.0010.
DRIFTED_QUATERNION = (1.001, 0.002, 0.003, 0.004)

#: The options of exercise 1's prediction: what renormalising does to the rotation the drifted quaternion stands for.
RENORMALISING_CHOICES = {
    "a": "its axis and angle change a little, by about as much as its length (0.1 %)",
    "b": "its axis and angle stay exactly as they were: only its length changes",
    "c": "its axis stays, but its angle grows, because w = 1.001 shrinks to about 0.999986",
}


def check_renormalising_prediction(answer):
    """Predict what renormalising (1.001, 0.002, 0.003, 0.004) does to the rotation it stands for."""
    return check_choice(
        answer,
        "b",
        RENORMALISING_CHOICES,
        "The axis v/|v| and the angle 2 atan2(|v|, w) are ratios of the components, and dividing all four by |q| leaves every "
        "ratio alone: the rotation is the same. What goes is the stretch: q v q* of the drifted q turns v and also multiplies its "
        "length by |q|² ≈ 1.0020, and q/|q| only turns it (the solutions cell checks both).",
    )


def _refused(function, forbidden, exercise):
    """The message refusing ``function`` when it is, or its code reaches, one of ``forbidden``
    (name shown → library function); else None.

    The learner's code is read with ``calls``, never run for this: by attribute name
    (``qe.normalize``, ``drift.normalize``), an alias, a default argument, a closure, a
    ``functools.partial`` or a helper of their own. Nothing in the library is switched off.
    A helper of the learner's own that only shares the library function's name
    (``def normalize(q): …``) is theirs, not the library's: it is read, not refused.
    """
    for name, library in forbidden.items():
        if function is library:
            return say(False, f"that is {name} itself: {exercise}")
    if getattr(function, "__module__", None) == __name__:
        return None  # one of this module's own slips, handed in to test the checker: check_function names it
    short = {name.rsplit(".", 1)[-1]: name for name in forbidden}
    used = sorted(short[key] for key in calls(function, {key: forbidden[name] for key, name in short.items()}, library_only=True))
    if used:
        return say(False, f"it calls {' and '.join(used)}, which is what the exercise asks you to write yourself: {exercise}")
    return None


def reflected_matrix():
    """A drifted matrix whose determinant is negative: its U Vᵀ is a reflection, and the sign fix matters."""
    return drifted_matrix() @ np.diag([1.0, 1.0, -1.0])


def _svd_without_the_sign_fix(M):
    U, _, Vt = np.linalg.svd(np.asarray(M, float))
    return U @ Vt


def _svd_with_V_for_Vt(M):
    """``U @ Vh.T``: numpy's third output taken for V, when it is already Vᵀ."""
    U, _, Vt = np.linalg.svd(np.asarray(M, float))
    return U @ np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt.T))]) @ Vt.T


def _svd_first_column_flipped(M):
    """The sign fix on U's first column (the largest singular value's), not its last."""
    U, _, Vt = np.linalg.svd(np.asarray(M, float))
    return U @ np.diag([np.sign(np.linalg.det(U @ Vt)), 1.0, 1.0]) @ Vt


def _svd_negated(M):
    """−U Vᵀ when det(U Vᵀ) < 0: a rotation (in 3-D, det(−R) = −det R), but a far one."""
    U, _, Vt = np.linalg.svd(np.asarray(M, float))
    return np.sign(np.linalg.det(U @ Vt)) * (U @ Vt)


def _svd_transposed(M):
    return nearest_rotation(np.asarray(M, float)).T


def _nearest_ready_made():
    """What exercise 2 asks the learner to write: the library's nearest rotation, and SciPy's ready-made U Vᵀ."""
    import scipy.linalg
    from scipy.spatial.transform import Rotation

    return {"qe.nearest_rotation": nearest_rotation, "scipy.linalg.polar": scipy.linalg.polar,
            "scipy.linalg.orthogonal_procrustes": scipy.linalg.orthogonal_procrustes,
            "Rotation.align_vectors": Rotation.align_vectors,
            "numerical_drift._svd_transposed": _svd_transposed}  # (its transpose is the reference)


_NEAREST_READY_MADE = _nearest_ready_made()


def check_nearest_rotation(function):
    """Write ``nearest(M)``, the rotation nearest to M, from ``np.linalg.svd``.

    It runs on the exercise's drifted matrix and on one whose determinant is negative
    (the case the sign fix is for); a function whose code reads the library's
    ``nearest_rotation`` is refused before it runs (its code is read with ``calls``).
    """
    if function is not Ellipsis and callable(function):
        refused = _refused(function, _NEAREST_READY_MADE, "the exercise is to build it from np.linalg.svd.")
        if refused is not None:
            return refused
        if {"Transform", "rotation"} <= calls(function, {"Transform": (), "rotation": ()}, library_only=True):
            return say(False, "it calls Transform.rotation (chapter 13), the polar decomposition, which is the nearest rotation ready made: "
                              "the exercise is to build it from np.linalg.svd.")
    cases = [
        ("the drifted matrix", (drifted_matrix(),)),
        ("a drifted matrix with det < 0", (reflected_matrix(),)),
    ]
    mistakes = [
        (gram_schmidt, "that is Gram–Schmidt: a rotation, but it keeps the first column's direction; the nearest one is U Vᵀ from the SVD."),
        (lambda M: np.asarray(M, float), "that is the matrix itself, not a rotation: its nearest rotation is U Vᵀ from its SVD."),
        (lambda M: np.eye(3), "that is the identity, whatever M is: the nearest rotation is U Vᵀ from M's SVD."),
        (_svd_transposed, "that is the transpose of the nearest rotation: with M = U Σ Vᵀ it is U Vᵀ, not V Uᵀ."),
        (_svd_without_the_sign_fix, "U Vᵀ has det = −1 here: a reflection, not a rotation; flip the sign of U's last column when det(U Vᵀ) < 0."),
        (_svd_with_V_for_Vt, "np.linalg.svd returns U, Σ and Vᵀ (not V): its third output is already Vᵀ, so U Vᵀ is U @ Vt, with no .T."),
        (_svd_first_column_flipped, "a rotation, but not the nearest: the sign fix goes on U's last column, the one of the smallest singular value (numpy sorts them largest first), which moves M least."),
        (_svd_negated, "−U Vᵀ is a rotation, but the farthest one: it flips all three columns; flip only U's last column, the one of the smallest singular value."),
    ]
    return check_function(function, nearest_rotation, cases, mistakes, what="your nearest rotation")


def drifted_matrix():
    """The drifted matrix of chapter 15's exercise: a rotation plus a small fixed error."""
    R = rotation.to_matrix(rotation.from_axis_angle([1, 2, 3], 0.8))
    return R + 1e-3 * np.array([[1.0, -2.0, 0.5], [0.3, 0.0, -1.0], [2.0, 1.0, -0.5]])


def half_turn_matrix():
    """Exercise 3's matrix: entries in ninths, trace −1 (so w = 0), its axis not given."""
    return np.array([[-7.0, 4.0, 4.0], [4.0, -1.0, 8.0], [4.0, 8.0, -1.0]]) / 9


def _shepperd_table(R):
    """The squares 4w², 4x², 4y², 4z² and the symmetric table whose row k is 4 q_k q."""
    R = np.asarray(R, float)
    t = np.trace(R)
    squares = np.array([1 + t, 1 + 2 * R[0, 0] - t, 1 + 2 * R[1, 1] - t, 1 + 2 * R[2, 2] - t])
    wx, wy, wz = R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]
    xy, xz, yz = R[0, 1] + R[1, 0], R[0, 2] + R[2, 0], R[1, 2] + R[2, 1]
    table = np.array([[squares[0], wx, wy, wz], [wx, squares[1], xy, xz], [wy, xy, squares[2], yz], [wz, xz, yz, squares[3]]])
    return squares, table


def _shepperd_branch(R, k):
    """Row k of the table over 4 q_k, whatever k's square: a branch chosen without looking."""
    squares, table = _shepperd_table(R)
    with np.errstate(all="ignore"):
        return table[k] / (2 * np.sqrt(squares[k]))


def _shepperd_always_x(R):
    return _shepperd_branch(R, 1)


def _shepperd_smallest(R):
    return _shepperd_branch(R, int(np.argmin(_shepperd_table(R)[0])))


def _shepperd_scalar_last(R):
    return np.roll(rotation.from_matrix(np.asarray(R, float)), -1)


def _shepperd_sums_and_differences_swapped(R):
    """The products from the sums where the differences belong, and the other way round."""
    R = np.asarray(R, float)
    squares, _ = _shepperd_table(R)
    wx, wy, wz = R[2, 1] + R[1, 2], R[0, 2] + R[2, 0], R[1, 0] + R[0, 1]
    xy, xz, yz = R[0, 1] - R[1, 0], R[0, 2] - R[2, 0], R[1, 2] - R[2, 1]
    table = np.array([[squares[0], wx, wy, wz], [wx, squares[1], xy, xz], [wy, xy, squares[2], yz], [wz, xz, yz, squares[3]]])
    k = int(np.argmax(squares))
    with np.errstate(all="ignore"):
        return table[k] / (2 * np.sqrt(squares[k]))


def _shepperd_without_the_root(R):
    squares, table = _shepperd_table(R)
    k = int(np.argmax(squares))
    return table[k] / (4 * squares[k])


def _shepperd_over_8_q(R):
    squares, table = _shepperd_table(R)
    k = int(np.argmax(squares))
    return table[k] / (4 * np.sqrt(squares[k]))


def _the_exercise_s_answer(R):
    return np.array([0.0, 1.0, 2.0, 2.0]) / 3


def _naive_from_matrix(R):
    with np.errstate(all="ignore"):
        return naive_from_matrix(np.asarray(R, float))


def _turn_matrix(axis, degrees):
    return rotation.to_matrix(rotation.from_axis_angle(axis, np.deg2rad(degrees)))


def _shepperd_cases():
    return [
        ("the exercise's matrix, trace −1", (half_turn_matrix(),)),
        ("a half turn about x, diag(1, −1, −1)", (np.diag([1.0, -1.0, -1.0]),)),
        ("the identity", (np.eye(3),)),
        ("a turn of 179.9999° about (1, 2, 2)/3", (_turn_matrix([1, 2, 2], 179.9999),)),
        ("a turn of 40° about (−2, 1, 3)", (_turn_matrix([-2, 1, 3], 40.0),)),
    ]


def check_shepperd(function):
    """Write ``shepperd(R)``: the quaternion of a rotation matrix by Shepperd's steps.

    It runs on the exercise's half turn (trace −1, where the naive formula gives NaN), a
    half turn about x (only the x branch is defined), the identity (only the w branch),
    179.9999° (where the naive formula keeps five digits) and an ordinary turn; q and −q are
    both right. A function whose code reaches ``from_matrix`` (quatedu's or SciPy's) is
    refused before it runs (its code is read with ``calls``).
    """
    cases = _shepperd_cases()
    if function is not Ellipsis and callable(function):
        refused = _refused(function, {"from_matrix": rotation.from_matrix, "numerical_drift._shepperd_table": _shepperd_table,
                                      "numerical_drift._shepperd_branch": _shepperd_branch},
                           "the exercise is to take Shepperd's steps yourself.")
        if refused is not None:
            return refused
        if reads_no_input(function, cases):
            return say(False, "it gives the same quaternion for every matrix: read the four squares off R's diagonal and trace, and the rest off its other entries.")
    mistakes = [
        (_naive_from_matrix, "that is the naive trace formula: it divides by 4w, and w = 0 here (tr R = −1), or nearly; take the largest of 4w², 4x², 4y², 4z²."),
        (_shepperd_always_x, "always the x branch: it divides by 4x, which is 0 here; take the branch of the largest of the four squares."),
        (_shepperd_smallest, "that takes the smallest of the four squares, which can be 0: take the largest, never below 1."),
        (_shepperd_scalar_last, "that has w last: this course's order is (w, x, y, z)."),
        (_shepperd_without_the_root, "that divides row k by 4 · 4q_k², a square: the component is q_k = ½√(4q_k²), and row k over 4 q_k is q."),
        (_shepperd_over_8_q, "that divides by 4√(4q_k²) = 8 q_k, twice too much: q_k = ½√(4q_k²), so divide row k by 4 q_k = 2√(4q_k²)."),
        (_the_exercise_s_answer, "that is the exercise's matrix's quaternion, (0, 1/3, 2/3, 2/3), given for another matrix: compute the squares of each R."),
        (_shepperd_sums_and_differences_swapped, "sums and differences swapped: R₂₁ − R₁₂ = 4wx (the differences go with w), R₀₁ + R₁₀ = 4xy (the sums pair x, y, z)."),
    ]
    return check_function(function, rotation.from_matrix, cases, mistakes, as_rotation=True, what="your shepperd")


DEMOS = {"near_half_turn": Demo(draw_near_half_turn, _half_turn_controls, near_half_turn_picture, moving=("angle_degrees",))}


def near_half_turn_demo():
    """Matrix to quaternion near 180°, the naive formula against Shepperd's."""
    return DEMOS["near_half_turn"].widget()


def check_drift_after_n_products(answer):
    """Derive: |q_n| − 1 to first order in δ, after n products of a step with |s|² = 1 + δ."""
    import sympy

    n, delta = sympy.symbols("n delta")
    if isinstance(answer, sympy.Expr) and answer.has(sympy.Order):
        answer = answer.removeO()  # sympy's series(...) adds O(delta**2): first order is what is asked
    if isinstance(answer, (int, float, sympy.Number)) and not isinstance(answer, bool) and answer != 0:
        return say(False, f"{answer} is a number, one chain's drift; the exercise asks for |q_n| − 1 for any n and δ: write it in n and delta.")
    return check_expression(
        answer,
        n * delta / 2,
        [n, delta],
        [
            (n * delta, "n δ is |q_n|² − 1; the norm is its square root, which halves a small error."),
            (delta / 2, "that is the error of one step; n products compound it n times."),
            ((1 + delta) ** (n / 2) - 1, "that is exact, not first order: expand (1 + δ)^(n/2) for small δ."),
            (sympy.Integer(0), "0 would hold for a step of length exactly 1; the stored step has |s|² = 1 + δ, and n products compound it."),
            (1 + n * delta / 2, "that is |q_n| itself, to first order: the exercise asks for |q_n| − 1."),
            (1 + n * delta, "that is |q_n|², to first order: take its square root, and subtract 1."),
            (n * sympy.log(1 + delta) / 2, "that is log |q_n|, exactly: to first order in δ, log(1 + δ) ≈ δ."),
            (n * delta / 4, "halved twice: |s| = √(1 + δ) ≈ 1 + δ/2, and n products multiply that error by n, no further halving."),
        ],
        what="|q_n| − 1",
    )


def check_float32_step_in_float64(answer):
    """Predict: a float32 step multiplied in float64, after 10⁵ products."""
    return check_choice(
        answer,
        "a",
        {"a": "the float32 chain's drift, about −1.7·10⁻³", "b": "float64's tiny drift, below 10⁻¹⁰"},
        "For this step, the stored step's own length error compounds, whatever precision the products round to: the cell below measures it.",
    )


def _renormalise_by_squared_norm(q):
    w, x, y, z = np.asarray(q, float)
    return np.array([w, x, y, z]) / (w * w + x * x + y * y + z * z)


def _renormalise(q):
    q = np.asarray(q, float)
    return q / np.sqrt(q @ q)


def _halve(q):
    return np.asarray(q, float) / 2


def _identity_always(q):
    return np.array([1.0, 0.0, 0.0, 0.0])


def _renormalise_ready_made():
    """What exercise 5 asks the learner to write: every call that hands a unit quaternion back."""
    from scipy.spatial.transform import Rotation

    from ..quaternion import Quaternion

    return {"qe.normalize": algebra.normalize, "Quaternion.normalized": Quaternion.normalized,
            "Rotation.from_quat": Rotation.from_quat,  # (SciPy normalises what it is given)
            "numerical_drift._renormalise": _renormalise}


_RENORMALISE_READY_MADE = _renormalise_ready_made()


def check_renormalise_function(function):
    """Debug: a renormalisation written from the tutorial's norm without a square root.

    Run on a quaternion of length 2 (where dividing by |q|² shows), the drifted one, a short
    one and one with negative components; a function whose code reads ``qe.normalize`` is
    refused before it runs (its code is read with ``calls``).
    """
    if function is not Ellipsis and callable(function):
        refused = _refused(function, _RENORMALISE_READY_MADE, "the exercise is to fix the division.")
        if refused is not None:
            return refused
    cases = [
        ("a quaternion of length 2", (np.array([2.0, 0.0, 0.0, 0.0]),)),
        ("the drifted (1.001, 0.002, 0.003, 0.004)", (np.array([1.001, 0.002, 0.003, 0.004]),)),
        ("a short (0.1, 0.2, 0.2, 0.4)", (np.array([0.1, 0.2, 0.2, 0.4]),)),
        ("(−0.3, 0.1, −0.5, 0.2), with negative components", (np.array([-0.3, 0.1, -0.5, 0.2]),)),
    ]
    mistakes = [
        (_renormalise_by_squared_norm, "that divides by |q|², the tutorial's norm without its square root: the result is not of length 1."),
        (_halve, "that halves every quaternion: right for the one of length 2 only; divide each q by its own length √(w² + x² + y² + z²)."),
        (_identity_always, "that returns the identity whatever q is: renormalising keeps q's direction and changes only its length."),
        (lambda q: np.asarray(q, float) / q[0], "that divides by w, which makes w = 1, not the length 1: divide by √(w² + x² + y² + z²)."),
    ]
    return check_function(function, _renormalise, cases, mistakes, what="renormalise")
