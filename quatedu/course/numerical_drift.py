"""Chapter 15, numerical drift: error curves, and matrix to quaternion near a half turn."""

import matplotlib.pyplot as plt
import numpy as np

from .. import rotation
from ..drift import gram_schmidt, half_turn_errors, nearest_rotation
from .demo import Demo, panels
from .exercise import check, check_choice, check_expression, check_function
from .kit import presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)


def draw_errors(curves, xlabel, ylabel, title):
    """Error curves on log–log axes: ``curves`` maps a label to (x, error)."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, (x, error) in curves.items():
        ax.loglog(x, np.maximum(np.abs(error), 1e-18), label=label)
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
    ax.legend()
    return fig


def draw_near_half_turn(angle_degrees, figure=None):
    """Matrix → quaternion error against the turn angle, naive formula versus Shepperd's."""
    angles = 180 - np.logspace(-8, 2, 300)
    naive, shepperd = half_turn_errors(angles)
    naive_here, shepperd_here = half_turn_errors(np.array([angle_degrees]))
    fig, ax = panels(figure, (7, 4), None)
    ax.loglog(180 - angles, np.maximum(naive, 1e-17), color="tab:red", label="naive: w = ½√(1 + tr R)")
    ax.loglog(180 - angles, np.maximum(shepperd, 1e-17), color="tab:blue", label="Shepperd: the largest of 4w², 4x², 4y², 4z²")
    where = max(180 - angle_degrees, 1e-8)  # (180° is drawn at 10⁻⁸, 0 error at 10⁻¹⁷: a log axis has no 0)
    here_style = dict(ms=8, mfc="white", mew=2, zorder=3, ls="none")  # white-faced, above the lines
    broken = not np.isfinite(naive_here[0])
    if broken:  # the formula divided by w = 0: no error to plot, a mark at the top instead
        ax.plot([where], [1.0], "X", color="tab:red", ms=10, zorder=3, ls="none", label="naive: divides by w = 0")
    else:
        ax.plot([where], [max(naive_here[0], 1e-17)], "o", color="tab:red", label="this angle", **here_style)
    ax.plot([where], [max(shepperd_here[0], 1e-17)], "o", color="tab:blue", label=None if not broken else "this angle", **here_style)
    naive_text = "divides by w = 0" if broken else f"{naive_here[0]:.1e}"
    ax.set(xlim=(10**2.5, 10**-8.5), ylim=(10**-18, 10),  # fixed, whatever the angle (and 180° − angle falls to the right)
           xlabel="180° − angle (degrees)  (180° drawn at 10⁻⁸)", ylabel="|q − q_true|  (0 drawn at 10⁻¹⁷)",
           title=f"{angle_degrees:.6g}°: naive {naive_text}, Shepperd {shepperd_here[0]:.1e}".replace("e-", "e−"))
    ax.legend(loc="upper left", fontsize="small")  # (small: clear of the naive curve's top end)
    fig.subplots_adjust(bottom=0.15)  # (room for the two-part axis label)
    return fig


def _half_turn_controls():
    import ipywidgets

    return {"angle_degrees": ipywidgets.Dropdown(options=[90.0, 170.0, 179.0, 179.9, 179.99, 179.999, 179.9999, 180.0], value=179.99, description="angle (°)")}


def check_renormalised(answer):
    """The drifted quaternion (1.001, 0.002, 0.003, 0.004) brought back to unit length."""
    drifted = np.array([1.001, 0.002, 0.003, 0.004])
    return check(
        answer,
        drifted / np.linalg.norm(drifted),
        [
            (drifted / np.sum(drifted**2), "you divided by |q|²; renormalising divides by |q|."),
            (drifted, "that is the drifted quaternion itself, of length 1.0010: divide it by its length."),
        ],
        as_rotation=True,
    )


def check_nearest_rotation_of_drifted(answer):
    """The rotation nearest to the drifted matrix M of the exercise (by SVD)."""
    M = drifted_matrix()
    return check(
        answer,
        nearest_rotation(M),
        [
            (gram_schmidt(M), "that is Gram–Schmidt: a rotation, but it keeps the first column's direction; the nearest one is U Vᵀ from the SVD."),
            (M, "that is the drifted matrix itself, not a rotation: its nearest rotation is U Vᵀ from its SVD."),
            (nearest_rotation(M).T, "that is the transpose of the nearest rotation: with M = U Σ Vᵀ it is U Vᵀ, not V Uᵀ."),
        ],
        what="the matrix",
    )


def drifted_matrix():
    """The drifted matrix of chapter 15's exercise: a rotation plus a small fixed error."""
    R = rotation.to_matrix(rotation.from_axis_angle([1, 2, 3], 0.8))
    return R + 1e-3 * np.array([[1.0, -2.0, 0.5], [0.3, 0.0, -1.0], [2.0, 1.0, -0.5]])


def check_half_turn_about_z(answer):
    """The quaternion of R = diag(−1, −1, 1), a half turn about z."""
    return check(
        answer,
        [0.0, 0.0, 0.0, 1.0],
        [
            ([np.nan] * 4, "NaN: that is the naive trace formula dividing by w = 0; choose the largest of 4w², 4x², 4y², 4z²."),
            ([0.0, 0.0, 1.0, 0.0], "that is a half turn about y in this course's order (w, x, y, z): z = 1 written scalar last? Put w first."),
            ([1.0, 0.0, 0.0, 0.0], "that is the identity; a half turn has w = cos 90° = 0."),
        ],
        as_rotation=True,
    )

DEMOS = {"near_half_turn": Demo(draw_near_half_turn, _half_turn_controls)}


def near_half_turn_demo():
    """Matrix to quaternion near 180°, the naive formula against Shepperd's."""
    return DEMOS["near_half_turn"].widget()


def check_drift_after_n_products(answer):
    """Derive: |q_n| − 1 to first order in δ, after n products of a step with |s|² = 1 + δ."""
    import sympy

    n, delta = sympy.symbols("n delta")
    if isinstance(answer, sympy.Expr) and answer.has(sympy.Order):
        answer = answer.removeO()  # sympy's series(...) adds O(delta**2): first order is what is asked
    return check_expression(
        answer,
        n * delta / 2,
        [n, delta],
        [
            (n * delta, "n δ is |q_n|² − 1; the norm is its square root, which halves a small error."),
            (delta / 2, "that is the error of one step; n products compound it n times."),
            ((1 + delta) ** (n / 2) - 1, "that is exact, not first order: expand (1 + δ)^(n/2) for small δ."),
        ],
        what="|q_n| − 1",
    )


def check_float32_step_in_float64(answer):
    """Predict: a float32 step multiplied in float64, after 10⁵ products."""
    return check_choice(
        answer,
        "a",
        {"a": "the float32 chain's drift, about −1.7·10⁻³", "b": "float64's tiny drift, below 10⁻¹⁰"},
        "The stored step's own length error compounds, whatever precision the products round to: the cell below measures it.",
    )


def _renormalise_by_squared_norm(q):
    w, x, y, z = np.asarray(q, float)
    return np.array([w, x, y, z]) / (w * w + x * x + y * y + z * z)


def _renormalise(q):
    q = np.asarray(q, float)
    return q / np.sqrt(q @ q)


def check_renormalise_function(function):
    """Debug: a renormalisation written from the tutorial's norm without a square root."""
    cases = [
        ("a quaternion of length 2", (np.array([2.0, 0.0, 0.0, 0.0]),)),
        ("the drifted (1.001, 0.002, 0.003, 0.004)", (np.array([1.001, 0.002, 0.003, 0.004]),)),
        ("a short (0.1, 0.2, 0.2, 0.4)", (np.array([0.1, 0.2, 0.2, 0.4]),)),
    ]
    mistakes = [(_renormalise_by_squared_norm, "that divides by |q|², the tutorial's norm without its square root: the result is not of length 1.")]
    return check_function(function, _renormalise, cases, mistakes, what="renormalise")
