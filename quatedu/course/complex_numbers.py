"""Chapter 1, complex numbers and 2-D rotation: the letter F turned by e^{iθ}."""

import numpy as np

from .demo import Demo, moves, panels, slider
from .exercise import (
    PRINTED_TOLERANCE,
    TOLERANCE,
    calls,
    check,
    check_choice,
    check_expression,
    check_function,
    reads_no_input,
    say,
)
from .kit import LETTER_F, presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)


def draw_complex_rotation(angle, figure=None):
    """The letter F turned by multiplying every point by e^{iθ} (θ = ``angle``, radians)."""
    return complex_rotation_picture(figure)(angle)


def complex_rotation_picture(figure=None):
    """``draw_complex_rotation``'s plane, circle, F and legend, drawn once; returns ``show(angle)``,
    which turns the F, the arc and the segment to e^{iθ}, writes the title and returns the figure."""
    points = LETTER_F[:, 0] + 1j * LETTER_F[:, 1]
    fig, ax = panels(figure, (7, 5), None)
    circle = np.exp(1j * np.linspace(0, 2 * np.pi, 200))
    ax.plot(circle.real, circle.imag, color="0.85", lw=1, label="unit circle")
    ax.fill(points.real, points.imag, color="0.8", label="z")
    turned = moves(ax.fill(points.real, points.imag, color="tab:blue", alpha=0.8, label=r"$e^{i\theta} z$")[0])
    arc = moves(ax.plot([], [], color="tab:red", lw=3, label=r"$\theta$")[0])  # thick: the legend tells it from the thin segment
    segment = moves(ax.plot([], [], color="tab:red", lw=1.5, label=r"0 to $e^{i\theta}$")[0])
    ax.set(xlim=(-1.3, 1.3), ylim=(-1.3, 1.3), aspect="equal", xlabel="real", ylabel="imaginary")
    title = moves(ax.set_title(""))
    ax.axhline(0, color="0.6", lw=0.5)
    ax.axvline(0, color="0.6", lw=0.5)
    ax.legend(loc="upper left", bbox_to_anchor=(1, 1))  # outside: inside, the turned F would run under it
    fig.subplots_adjust(left=0.13, right=0.7)

    def show(angle):
        turn = np.exp(1j * angle)
        turned_points = turn * points
        turned.set_xy(np.column_stack([turned_points.real, turned_points.imag]))
        arc_points = np.exp(1j * np.linspace(0, angle, 50)) * 0.3
        arc.set_data(arc_points.real, arc_points.imag)
        segment.set_data([0, turn.real], [0, turn.imag])
        # (plain text, superscripts and all: mathtext would be parsed anew for every new angle)
        title.set_text(f"θ = {np.rad2deg(angle):.0f}°,  eⁱᶿ = {round(turn.real, 3) + 0.0:.3f} "
                       f"{'−' if turn.imag < -0.0005 else '+'} {abs(turn.imag):.3f}i".replace("-", "−"))
        return fig

    return show


def _complex_rotation_controls():
    import numpy as np

    return {"angle": slider(np.pi / 6, -np.pi, np.pi, np.pi / 36, "θ (rad)")}


SIXTY = np.exp(1j * np.pi / 3)
#: The slips of exercise 1.
SIXTY_MISTAKES = [
    (np.conj(SIXTY), "that turns by −60° (it is the conjugate): the imaginary part should be positive."),
    (np.exp(60j), "you used 60 as radians: e^{iθ} needs θ in radians, π/3 here."),
    (SIXTY.imag + 1j * SIXTY.real, "that is e^{i·30°}, the turn of the figure above (or cos and sin swapped): the real part is cos 60° = 1/2."),
    (60, "60 is the angle; the exercise asks for the complex number e^{iθ} that turns by it."),
    (np.pi / 3, "π/3 is the angle, in radians; the exercise asks for the complex number e^{iθ} that turns by it."),
    (np.exp(np.pi / 3), "that is e^{π/3}, a real number that only scales: the exponent needs its i, e^{iπ/3}."),
]

#: A number this close to the right one, but not to the digits printed, was rounded.
ROUNDED = 0.02


def check_turn_by_sixty(answer):
    """The complex number that turns the plane by +60°."""
    if answer is Ellipsis:
        return None
    try:
        value = complex(answer)
    except (TypeError, ValueError):
        return say(False, f"give one complex number, such as 0.5 + 0.5j; got {answer!r}")
    expected = np.exp(1j * np.pi / 3)
    if abs(value - expected) < TOLERANCE:
        return say(True, "right: e^{iπ/3} = 1/2 + (√3/2) i.")
    for wrong, message in SIXTY_MISTAKES:  # typed to the digits printed, too: no slip is that close to the answer
        if abs(value - wrong) < PRINTED_TOLERANCE:
            return say(False, message)
    if abs(value - expected) < PRINTED_TOLERANCE:
        return say(True, "right, to the precision printed: e^{iπ/3} = 1/2 + (√3/2) i.")
    for wrong, message in SIXTY_MISTAKES:  # a slip rounded to two digits is still that slip
        if abs(value - wrong) < ROUNDED:
            return say(False, message)
    if abs(value - expected) < ROUNDED:
        return say(False, "close, but rounded: √3/2 = 0.8660…; type four digits, or let numpy compute it.")
    if abs(abs(value) - 1) > PRINTED_TOLERANCE:
        return say(False, f"|z| = {abs(value):.4g}: a pure turn has |z| = 1, anything else also scales.")
    return say(False, f"{value:.4g} turns by {np.rad2deg(np.angle(value)):.4g}°, not 60°.")


#: The slips of exercise 2 (the angle in degrees).
COMPOSED_ANGLE_MISTAKES = [
    (2000.0, "the angles add, they do not multiply: e^{ia} e^{ib} = e^{i(a+b)}."),
    (10.0, "the angles add, they do not subtract: e^{ia} e^{ib} = e^{i(a+b)}."),
    (np.pi / 2, "that is the angle in radians (np.angle gives radians); the exercise asks degrees: np.rad2deg."),
    (45.0, "45° is the mean of the two angles; turns compose by multiplying e^{ia} e^{ib}, and that does not average them."),
    (np.rad2deg(np.angle(np.exp(40j) * np.exp(50j))), "you gave np.exp 40 and 50 as radians: convert the angles with np.deg2rad before the product."),
    (np.angle(np.exp(40j) * np.exp(50j)), "you gave np.exp 40 and 50 as radians (convert them with np.deg2rad first), and np.angle answers in radians too."),
]



def _hint_for_composed_angle(answer):
    return f"not quite: {float(answer):.4g}° is not the angle of e^{{i·40°}} e^{{i·50°}}; multiply the two numbers and read the angle of the product."


def check_composed_angle(answer):
    """The angle in degrees of e^{i·40°} e^{i·50°}."""
    if answer is not Ellipsis and not isinstance(answer, str) and np.ndim(answer) == 0:
        try:
            if abs(float(answer) - np.pi / 2) < PRINTED_TOLERANCE:  # radians typed to the digits printed
                return say(False, COMPOSED_ANGLE_MISTAKES[2][1])
        except (TypeError, ValueError):
            pass
    return check(answer, 90.0, COMPOSED_ANGLE_MISTAKES, what="the angle", hint=_hint_for_composed_angle)


def _turn_matrix(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


#: Where exercise 3 runs the learner's ``turn_matrix_3(angle)``: the question's 30° (π/6), a turn the
#: other way, a quarter turn (where cos and sin, swapped, show), the half turn −I and 2 rad.
TURN_MATRIX_CASES = [
    ("30° (π/6), the question's turn", (np.pi / 6,)),
    ("−50°", (np.deg2rad(-50.0),)),
    ("a quarter turn, π/2", (np.pi / 2,)),
    ("the half turn, π", (np.pi,)),
    ("2 rad", (2.0,)),
]


def _turn_matrix_swapped(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[s, -c], [c, s]])


def _turn_matrix_in_degrees(angle):
    c, s = np.cos(np.deg2rad(angle)), np.sin(np.deg2rad(angle))
    return np.array([[c, -s], [s, c]])


def _turn_matrix_transposed(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, s], [-s, c]])


#: The slips of exercise 3, as functions of the angle (radians).
TURN_MATRIX_MISTAKES = [
    (_turn_matrix_transposed, "that is the transpose, the turn by −θ (the matrix for row vectors, p R): on column vectors the sine below the diagonal is positive, +sin θ."),
    (_turn_matrix_in_degrees, "you converted the angle as if it were degrees: it is already in radians, so use np.cos(angle) and np.sin(angle) as they are."),
    (_turn_matrix_swapped, "cos and sin are swapped: cos θ sits on the diagonal (at θ = 0 the matrix is the identity)."),
    (lambda angle: np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), -np.cos(angle)]]), "that matrix has determinant −1, a mirror, not a turn: both diagonal entries are +cos θ."),
]

#: The ready-made 2-D and 3-D rotations, quatedu's, SciPy's and sympy's, and this module's own, that hand a
#: turn's matrix (or the turned point) over instead of the learner's cos and sin.
ROTATIONS_READY_MADE = {
    "rotate_2d", "_turn_matrix", "Rotation2D", "Rotation", "from_euler", "from_rotvec", "from_matrix", "as_matrix",
    "rotate", "from_axis_angle", "from_rotation_vector", "to_matrix", "AngleAxis", "rot_axis3", "rot_ccw_axis3", "rot_givens",
}


def check_turn_matrix(function):
    """The learner's ``turn_matrix_3(angle)``: the 2×2 matrix of the turn by ``angle`` radians on column
    vectors, written with cos and sin, run on the question's 30° and on other turns."""
    if function is Ellipsis:
        return None
    if callable(function):
        used = calls(function, ROTATIONS_READY_MADE) | ({"_turn_matrix"} if function is _turn_matrix else set())
        if used:
            return say(False, f"your turn_matrix_3 calls {', '.join(sorted(used))}, a ready-made rotation: write the matrix yourself, from np.cos(angle) and np.sin(angle).")
        if reads_no_input(function, TURN_MATRIX_CASES):
            return say(False, "your function gives the same matrix for every angle: it must build the turn by the angle it is given, not return one matrix copied out.")
    return check_function(function, _turn_matrix, TURN_MATRIX_CASES, TURN_MATRIX_MISTAKES, what="your turn_matrix_3")


# --- predict: multiplying by 2i ------------------------------------------------------------------

TWO_I_CHOICES = {
    "a": "a quarter turn, nothing else",
    "b": "a quarter turn, and twice the size",
    "c": "a half turn",
    "d": "twice the size, no turn",
}


#: What each wrong prediction misread, said before the reveal.
TWO_I_SLIPS = {
    "a": "The turn is right, but 2i is no unit number. ",
    "c": "A half turn is the product by −1 = i·i, not by 2i. ",
    "d": "The doubling is right, but 2i is no positive real number. ",
}


def check_two_i_prediction(answer):
    """Predict what multiplying every point of the F by 2i does, before it is computed."""
    slip = TWO_I_SLIPS.get(str(answer).strip().lower(), "") if answer is not Ellipsis else ""
    return check_choice(
        answer,
        "b",
        TWO_I_CHOICES,
        slip + "2i = 2 e^{iπ/2}: the angle π/2 turns by 90°, and |2i| = 2 doubles every length, since |ab| = |a||b|. "
        "Only a number with |z| = 1 is a pure turn.",
    )


# --- derive: the real part of three turns -----------------------------------------------------


def angle_symbols():
    """The symbols α, β of the chapter's proof of the addition formula (real angles, radians)."""
    import sympy

    return sympy.symbols("alpha beta", real=True)


def factor_symbols():
    """The symbols c₁, s₁, c₂, s₂, c₃, s₃ of the derive exercise: c_k = cos θ_k, s_k = sin θ_k of three turns."""
    import sympy

    return sympy.symbols("c1 s1 c2 s2 c3 s3", real=True)


def _on_the_circle(rng):
    """A sample of the six symbols with c_k² + s_k² = 1: three unit numbers, as in the exercise."""
    angles = rng.uniform(-np.pi, np.pi, 3)
    c1, s1, c2, s2, c3, s3 = factor_symbols()
    return {c1: np.cos(angles[0]), s1: np.sin(angles[0]), c2: np.cos(angles[1]), s2: np.sin(angles[1]),
            c3: np.cos(angles[2]), s3: np.sin(angles[2])}


def check_real_part_of_product(answer):
    """The real part of (c₁ + i s₁)(c₂ + i s₂)(c₃ + i s₃), a sympy expression in c₁ … s₃.

    The chapter proves cos(α + β) for two factors, and a learner may know that formula by
    heart; for three the working is needed: each term with two sines carries i² = −1, and
    the term with three carries i³ = −i, which is imaginary.
    """
    import sympy

    symbols = factor_symbols()
    c1, s1, c2, s2, c3, s3 = symbols
    right = c1 * c2 * c3 - c1 * s2 * s3 - s1 * c2 * s3 - s1 * s2 * c3
    names = {str(s): s for s in symbols} | {"alpha": sympy.Symbol("alpha"), "beta": sympy.Symbol("beta"), "gamma": sympy.Symbol("gamma")}
    read = _read_quietly(answer, names)
    if read is not None and not read.free_symbols:
        return say(False, "your real part does not depend on the three turns: multiply out the product, term by term, with i² = −1.")
    if read is not None and read.has(sympy.I):
        return say(False, "that still holds i: the real part is what is left without i, once i² = −1 and i³ = −i have been used.")
    if read is not None and read.atoms(sympy.sin, sympy.cos, sympy.tan, sympy.exp):
        return say(False, "that is written in angles: the exercise asks for the product multiplied out in c₁, s₁, c₂, s₂, c₃ and s₃, "
                          "the real and imaginary parts of the three factors; cos(α + β + γ) is what it equals, not the working.")
    return check_expression(
        answer,
        right,
        symbols,
        [
            (c1 * c2 - s1 * s2, "that is the real part of the first two factors, the addition formula: multiply by the third, c₃ + i s₃, too."),
            (c1 * c2 * c3 + c1 * s2 * s3 + s1 * c2 * s3 + s1 * s2 * c3,
             "the sign of the terms with two sines: i s_j · i s_k = i² s_j s_k = −s_j s_k."),
            (c1 * c2 * c3, "the terms with two sines are real too: i s_j · i s_k = i² s_j s_k, and i² = −1 brings them into the real part."),
            (right - s1 * s2 * s3, "the term s₁ s₂ s₃ carries i³ = −i: it is imaginary, not real."),
            (right + s1 * s2 * s3, "the term s₁ s₂ s₃ carries i³ = −i: it is imaginary, not real."),
            (s1 * c2 * c3 + c1 * s2 * c3 + c1 * c2 * s3 - s1 * s2 * s3, "that is the imaginary part; the real part has the terms with no sine or two sines."),
        ],
        what="the real part",
        sample=_on_the_circle,
    )


def _read_quietly(answer, names):
    """The learner's expression, or None when it cannot be read (``check_expression`` then says why)."""
    import sympy

    if answer is Ellipsis or isinstance(answer, (list, tuple)):
        return None
    try:
        read = sympy.sympify(answer, locals=names)
    except (sympy.SympifyError, TypeError, ValueError, SyntaxError):
        return None
    return read if isinstance(read, sympy.Expr) else None


# --- debug: the in-place update ---------------------------------------------------------------


def buggy_rotate_2d(point, angle):
    """Turn a point about the origin, written as it often is: x updated in place, then y from the new x."""
    x, y = point
    x = x * np.cos(angle) - y * np.sin(angle)
    y = x * np.sin(angle) + y * np.cos(angle)
    return np.array([x, y])


def rotate_2d(point, angle):
    """The right turn of ``point`` by ``angle`` (radians) about the origin."""
    x, y = point
    return np.array([x * np.cos(angle) - y * np.sin(angle), x * np.sin(angle) + y * np.cos(angle)])


def _clockwise(point, angle):  # (written out: a slip that called _turn_matrix would read as a ready-made rotation)
    x, y = point
    return np.array([x * np.cos(angle) + y * np.sin(angle), -x * np.sin(angle) + y * np.cos(angle)])


def _degrees(point, angle):
    x, y = point
    c, s = np.cos(np.deg2rad(angle)), np.sin(np.deg2rad(angle))
    return np.array([x * c - y * s, x * s + y * c])


def _y_first(point, angle):
    """The two lines swapped: y updated first, then x from the new y."""
    x, y = point
    y = x * np.sin(angle) + y * np.cos(angle)
    x = x * np.cos(angle) - y * np.sin(angle)
    return np.array([x, y])


def _unchanged(point, angle):
    return np.asarray(point, float)


#: The cases that expose the bugs: x ≠ 0 and a turn that is not 0; and the half turn the chapter names.
ROTATE_2D_CASES = [
    ("(1, 0) by π/2", ([1.0, 0.0], np.pi / 2)),
    ("(0.6, 0.8) by 1 rad", ([0.6, 0.8], 1.0)),
    ("(2, -1) by −π/3", ([2.0, -1.0], -np.pi / 3)),
    ("(0.6, 0.8) by π, the half turn of the chapter", ([0.6, 0.8], np.pi)),
]


def check_rotate_2d_repair(function):
    """The learner's repair of ``buggy_rotate_2d``: its two lines, not a ready-made rotation."""
    used = calls(function, ROTATIONS_READY_MADE) | ({"rotate_2d"} if function is rotate_2d else set())
    if used:
        return say(False, f"your rotate_2d calls {', '.join(sorted(used))}, a ready-made rotation: repair the two lines of buggy_rotate_2d instead.")
    return check_function(
        function,
        rotate_2d,
        ROTATE_2D_CASES,
        [
            (buggy_rotate_2d, "y is computed from the new x, not the old one: keep the old x (or use x, y = ..., ... on one line)."),
            (_clockwise, "that turns clockwise, the transposed matrix: −sin θ belongs in the x line, +sin θ in the y line."),
            (_degrees, "you converted the angle as if it were degrees: it is already in radians."),
            (_y_first, "now x is computed from the new y: the swap moved the bug; both lines must read the old x and y."),
            (_unchanged, "that returns the point unturned: the two lines must compute x' and y' from x and y."),
        ],
        what="your rotate_2d",
    )


DEMOS = {"complex_rotation": Demo(draw_complex_rotation, _complex_rotation_controls, complex_rotation_picture, moving=("angle",))}


def complex_rotation_demo():
    """An angle slider turning the letter F by e^{iθ}."""
    return DEMOS["complex_rotation"].widget()
