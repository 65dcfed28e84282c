"""Chapter 13, Eigen-style transforms: composition order on the letter F, and normals."""

import functools

import matplotlib.pyplot as plt
import numpy as np

from ..transforms import AngleAxis, Rotation2D, Scaling, Transform, Translation
from .demo import Demo, moves, panels, slider
from .exercise import (
    as_array,
    calls,
    check_choice,
    check_function,
    close,
    course_own,
    reads_no_input,
    run_watched,
    say,
)
from .kit import LETTER_F, presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)

#: The orders in which the composition demo can combine T, R and S.
COMPOSITION_ORDERS = ("T R S", "T S R", "R T S", "R S T", "S T R", "S R T")


def composed(order, angle_degrees, move_x, scale_x):
    parts = {"T": Translation(move_x, 0.0), "R": Rotation2D(np.deg2rad(angle_degrees)), "S": Scaling(scale_x, 1.0)}
    transform = Transform(dim=2)
    for name in order.split():
        transform = transform * parts[name]
    return transform


def draw_composition(order, angle_degrees, move_x, scale_x, figure=None):
    """The letter F under T·R·S multiplied in the chosen order (the right-hand factor acts first).

    T moves by (move_x, 0), R turns by angle_degrees, S stretches x by scale_x.
    """
    return composition_picture(order, figure)(angle_degrees, move_x, scale_x)


#: The composition demo's sliders: each one's (least, greatest) value.
COMPOSITION_RANGES = {"angle_degrees": (-180.0, 180.0), "move_x": (-2.0, 2.0), "scale_x": (0.25, 3.0)}


@functools.lru_cache(maxsize=len(COMPOSITION_ORDERS))
def composition_limits(order):
    """The composition demo's (x, y) half-widths for ``order``: the F stays inside at every value of
    the sliders, with a margin of a tenth. Fixed for an order, so that the picture keeps its axes
    while the sliders move (and the same shape for every order: an F made larger shows as larger).

    Each coordinate of a point of the F after the product is c + a cos θ + b sin θ (R turns by θ
    once, T and S do not depend on it), so over the slider's whole turn its greatest size is
    |c| + √(a² + b²), read from θ = 0°, 90° and 180°; a move and a stretch carry the point along
    a line, so its farthest place is at one end of their ranges.
    """
    reach = np.zeros(2)
    for move_x in COMPOSITION_RANGES["move_x"]:
        for scale_x in COMPOSITION_RANGES["scale_x"]:
            at_0, at_90, at_180 = (composed(order, angle, move_x, scale_x).apply(LETTER_F) for angle in (0.0, 90.0, 180.0))
            middle = (at_0 + at_180) / 2
            reach = np.maximum(reach, (np.abs(middle) + np.hypot(at_0 - middle, at_90 - middle)).max(axis=0))
    # the 4 × 3.5 box of old, grown as a whole until it holds the F (the axes keep their shape for every order)
    grown = max(1.0, 1.1 * float(reach[0]) / 4.0, 1.1 * float(reach[1]) / 3.5)
    return 4.0 * grown, 3.5 * grown


def composition_picture(order, figure=None):
    """``draw_composition``'s F before, origin, limits, title and legend for one order, drawn once;
    returns ``show(angle_degrees, move_x, scale_x)``, which moves the F after and returns the figure.

    (The live demo draws the F after over the still picture: over the legend too, where it passes.)
    """
    fig, ax = panels(figure, (6, 5), None)
    ax.fill(*LETTER_F.T, color="0.8", label="before")
    (after,) = ax.fill(*LETTER_F.T, color="tab:blue", alpha=0.8, label=f"after {' · '.join(order.split())}")
    moves(after)
    ax.plot(0, 0, "k+", ms=12, label="origin")
    x_limit, y_limit = composition_limits(order)
    ax.set(xlim=(-x_limit, x_limit), ylim=(-y_limit, y_limit), aspect="equal",
           title=f"{' · '.join(order.split())}: {order.split()[-1]} acts first")
    ax.legend(loc="upper left")

    def show(angle_degrees, move_x, scale_x):
        after.set_xy(composed(order, angle_degrees, move_x, scale_x).apply(LETTER_F))
        return fig

    return show


def draw_normals(scale_x=3.0, scale_y=1.0, turn_degrees=20.0):
    """A hexagon with its edge normals, after a non-uniform scaling and a turn.

    Red: the normals transformed like directions (wrong: no longer perpendicular).
    Green: transformed by the inverse transpose (right).
    """
    transform = Rotation2D(np.deg2rad(turn_degrees)) * Scaling(scale_x, scale_y)
    corners = np.column_stack([np.cos(np.arange(7) * np.pi / 3), np.sin(np.arange(7) * np.pi / 3)])
    midpoints = (corners[:-1] + corners[1:]) / 2
    normals = midpoints / np.linalg.norm(midpoints, axis=1, keepdims=True)
    moved_corners, moved_midpoints = transform.apply(corners), transform.apply(midpoints)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.fill(*moved_corners.T, color="0.88", label="the hexagon, scaled and turned")
    for normals_moved, colour, name, zorder in (
        (transform.apply_to_direction(normals), "tab:red", "as directions (wrong)", 2),
        (transform.apply_to_normal(normals), "tab:green", "inverse transpose (right)", 3),  # (green over red)
    ):
        unit = normals_moved / np.linalg.norm(normals_moved, axis=1, keepdims=True)
        ax.quiver(*moved_midpoints.T, *unit.T, color=colour, angles="xy", scale_units="xy", scale=1.6, label=name, zorder=zorder)
    title = f"normals after scaling ({scale_x:g}, {scale_y:g}) and a {turn_degrees:g}° turn".replace("-", "−")
    ax.set(aspect="equal", xlim=(-3.6, 3.6), ylim=(-3.2, 2.2), title=title)  # (room below for the legend)
    ax.legend(loc="lower center", ncol=2, fontsize=9)
    return fig


def _composition_controls():
    import ipywidgets

    return {
        "order": ipywidgets.Dropdown(options=list(COMPOSITION_ORDERS), value="T R S", description="order"),
        "angle_degrees": slider(60.0, *COMPOSITION_RANGES["angle_degrees"], 5.0, "R: turn (°)"),
        "move_x": slider(1.5, *COMPOSITION_RANGES["move_x"], 0.1, "T: move x"),
        "scale_x": slider(2.0, *COMPOSITION_RANGES["scale_x"], 0.05, "S: stretch x"),
    }


def _scale_turn_move(scale, angle, move, point):
    """The reference, in plain numpy: scale each axis, turn by angle (radians), then move."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]]) @ (np.asarray(scale, float) * np.asarray(point, float)) + np.asarray(move, float)


def _in_order(order, turn_by=lambda angle: angle):
    """The point under the product of T (move), R (turn) and S (scale) written in ``order``: a slip of Exercise 1."""
    def composed_point(scale, angle, move, point):
        parts = {"T": Translation(move), "R": Rotation2D(turn_by(angle)), "S": Scaling(scale)}
        transform = Transform(dim=2)
        for name in order.split():
            transform = transform * parts[name]
        return transform * np.asarray(point, float)
    return composed_point


def _vector(*entries):
    return np.array(entries, float)


#: Exercise 1's cases, (scale, angle in radians, move, point). On the first the six orders of T, R and S, and every
#: slip below, give different points; the uniform scaling commutes with the turn, so there T S R is right too.
SCALE_TURN_MOVE_CASES = [
    ("(1, 1): scale (3, 0.5) → turn π/6 → move (−1, 2)", (_vector(3, 0.5), np.pi / 6, _vector(-1, 2), _vector(1, 1))),
    ("the question's (1, 0): scale (2, 1) → turn π/2 → move (1, 0)", (_vector(2, 1), np.pi / 2, _vector(1, 0), _vector(1, 0))),
    ("(1, −1): a uniform scale (2, 2) → turn 2π/3 → move (0.5, −1)", (_vector(2, 2), 2 * np.pi / 3, _vector(0.5, -1), _vector(1, -1))),
    ("(−1, 2): scale (0.5, 3) → turn −π/4 → move (2, 1)", (_vector(0.5, 3), -np.pi / 4, _vector(2, 1), _vector(-1, 2))),
]

SCALE_TURN_MOVE_MISTAKES = [
    (_in_order("S T R"), "that turned first, then moved, and scaled last (S * T * R): the rightmost factor acts first, "
                         "so scale, then turn, then move is Translation * Rotation2D * Scaling."),
    (_in_order("R T S"), "that moved before turning (R * T * S): the move comes last, so it stands leftmost."),
    (_in_order("T S R"), "that turned before scaling (T * S * R): the scaling comes first, so it stands rightmost, next to the point."),
    (_in_order("R S T"), "that moved first, then scaled, then turned (R * S * T): the move comes last, so it stands leftmost."),
    (_in_order("S R T"), "that moved first, then turned, and scaled last (S * R * T, the steps written left to right): the rightmost "
                         "factor acts first. (Transform(dim=2).scale(…).rotate(…).translate(…) builds S * R * T too: each call "
                         "adds a factor on the right.)"),
    (_in_order("R S"), "that is the point scaled and turned but not moved: the move comes last, leftmost."),
    (_in_order("T R"), "the scaling is missing: it comes first, rightmost, next to the point."),
    (_in_order("T S"), "the turn is missing: it comes between the scaling and the move."),
    (_in_order("S"), "that is the point scaled only: the turn and the move come after, to its left."),
    (lambda scale, angle, move, point: np.asarray(point, float), "that is the point before any step: apply the transform to it."),
    (_in_order("T R S", lambda angle: -angle), "that turns the other way, by −angle: a positive angle turns counter-clockwise, (1, 0) towards (0, 1)."),
    (_in_order("T R S", np.deg2rad), "that reads the angle as degrees (np.deg2rad): it is given in radians, as Rotation2D takes it."),
    (_in_order("T R S", np.rad2deg), "that hands Rotation2D the angle in degrees (np.rad2deg): it takes radians, as the angle is given."),
]


def _point_slip(function):
    """The message for a function that returns the transform, or the point in homogeneous coordinates; else None."""
    args = SCALE_TURN_MOVE_CASES[0][1]
    try:
        output = function(*args)
    except Exception:  # noqa: BLE001  (the learner's code: check_function reports it with its case)
        return None
    if isinstance(output, (Transform, Translation, Rotation2D, Scaling, AngleAxis)):
        return "your function returns the transform itself; return the point: apply it, transform * np.asarray(point)."
    homogeneous = as_array(output, (3,))
    if homogeneous is not None and close(homogeneous, np.r_[_scale_turn_move(*args), 1.0], False):
        return "that is the right point in homogeneous coordinates (x, y, 1); return its two coordinates x, y."
    return None


#: What Exercise 1 asks the learner to write: the course's own reference, and its composer of the factors in an order
#: (``_in_order("T R S")`` builds a ``composed_point``: found by that name when a learner's function holds one).
SCALE_TURN_MOVE_READY_MADE = {"_scale_turn_move": (_scale_turn_move,), "_in_order": (_in_order,), "composed_point": ()}


def check_scale_turn_move(function):
    """Exercise 1: ``scale_turn_move_1(scale, angle, move, point)``, the point scaled, then turned, then moved.

    Built with the chapter's classes, as the exercise asks: what it tests is the order of the
    factors. Run on a case where every order of the three gives a different point, the question's
    case, a uniform scaling (which commutes with the turn) and a negative turn; a function that
    gives one point for every input (the question's, say) reads no input and is refused. The code
    is read first (``exercise.calls``): the course module's own reference, and its ``_in_order``,
    put the factors in order for the learner, and are refused.
    """
    if function is Ellipsis:
        return None
    if callable(function):
        used = calls(function, SCALE_TURN_MOVE_READY_MADE, library_only=True)
        if getattr(function, "__module__", None) == __name__ and getattr(function, "__qualname__", "").startswith(("_in_order.", "_scale_turn_move")):
            used.add(function.__qualname__.split(".")[0])  # handed in as it is
        used = {"_in_order" if name == "composed_point" else name for name in used}
        if used:
            return say(False, f"your scale_turn_move_1 reads {', '.join(sorted(used))}, the course's own composition, which puts the "
                              "factors in order for you: write the product of Translation, Rotation2D and Scaling yourself.")
        if reads_no_input(function, SCALE_TURN_MOVE_CASES):
            return say(False, "your function gives the same point for every scale, turn, move and point: it reads no input "
                              "(a point worked out for one case fits that case only).")
        slip = _point_slip(function)
        if slip:
            return say(False, slip)
    return check_function(function, _scale_turn_move, SCALE_TURN_MOVE_CASES, SCALE_TURN_MOVE_MISTAKES, what="scale_turn_move_1")


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _normal_after(matrix, normal):
    """The reference: the unit normal after the linear map ``matrix``, by the inverse transpose."""
    return _unit(np.linalg.inv(np.asarray(matrix, float)).T @ normal)


def _reflection(line_degrees):
    """The reflection in the line through 0 at ``line_degrees`` to x."""
    c, s = np.cos(np.deg2rad(2 * line_degrees)), np.sin(np.deg2rad(2 * line_degrees))
    return np.array([[c, s], [s, -c]])


#: The normal (1, −1)/√2 of the line y = x, the question's.
DIAGONAL_NORMAL = _unit([1.0, -1.0])

#: Exercise 2's cases, (matrix, unit normal). On the first, a shear, every slip below gives another direction.
NORMAL_CASES = [
    ("a shear x ↦ x + y/2 of the line y = x", (np.array([[1.0, 0.5], [0.0, 1.0]]), DIAGONAL_NORMAL)),
    ("the question's Scaling(2, 1) of y = x", (Scaling(2.0, 1.0).matrix(), DIAGONAL_NORMAL)),
    ("a 40° turn of the x-axis", (Rotation2D(np.deg2rad(40)).matrix(), _vector(0, 1))),
    ("Scaling(1, 3) of y = 2x", (Scaling(1.0, 3.0).matrix(), _unit([2.0, -1.0]))),
    ("a reflection of the x-axis in the line at 30°", (_reflection(30), _vector(0, 1))),
]

_LIKE_A_POINT = ("that transforms the normal like a point, M n: it is no longer perpendicular to the moved line. "
                 "A normal takes the inverse transpose, (M⁻¹)ᵀ n, then normalising.")

NORMAL_MISTAKES = [
    (lambda matrix, normal: _unit(np.asarray(matrix, float) @ normal), _LIKE_A_POINT),
    (lambda matrix, normal: np.asarray(matrix, float) @ normal, _LIKE_A_POINT),
    (lambda matrix, normal: _unit(np.asarray(matrix, float).T @ normal),
     "that is Mᵀ n, the transpose without the inverse: a normal takes (M⁻¹)ᵀ n."),
    (lambda matrix, normal: _unit(np.linalg.inv(np.asarray(matrix, float)) @ normal),
     "that is M⁻¹ n, the inverse without the transpose: a normal takes (M⁻¹)ᵀ n."),
    (lambda matrix, normal: np.linalg.inv(np.asarray(matrix, float)).T @ normal,
     "that is (M⁻¹)ᵀ n, the right direction, but not normalised: divide it by its length."),
    (lambda matrix, normal: np.asarray(normal, float), "that is the normal before the map: the line moves, and its normal with it."),
    (lambda matrix, normal: _unit(np.asarray(matrix, float) @ [-normal[1], normal[0]]),
     "that runs along the moved line (the moved tangent M t), not across it."),
]

#: What Exercise 2 asks the learner to write: the library's normal rule, and the course's own copies of it.
NORMAL_READY_MADE = {"apply_to_normal": (Transform.apply_to_normal,), "_normal_after": (_normal_after,),
                     "_direction_as_normal": ()}


def check_normal_after(function):
    """Exercise 2: ``normal_after_2(matrix, normal)``, the unit normal after a linear map, by the inverse transpose.

    The code is read before it runs (``exercise.calls``): ``Transform.apply_to_normal``, and the
    course module's own inverse transposes, hand the rule over and are refused; numpy's ``inv`` and
    ``.T`` are the rule written out, and are the learner's. A line has two unit normals, n and −n:
    either is right on every case (and either sign of a slip is still that slip).
    """
    if function is Ellipsis:
        return None
    if callable(function):
        used = calls(function, NORMAL_READY_MADE, library_only=True)
        if used:
            return say(False, f"your normal_after_2 reads {', '.join(sorted(used))}, which applies the inverse transpose for you: "
                              "write it yourself (np.linalg.inv and .T are fine), then normalise.")
        if reads_no_input(function, NORMAL_CASES):
            return say(False, "your function gives the same normal for every map and every line: it reads no input "
                              "(a normal worked out for one case fits that case only).")

        def either_sign(matrix, normal):
            """n and −n are both unit normals of a line: an output whose negative is the right one (or a slip) is read as that."""
            output = function(matrix, normal)
            got = as_array(output, (2,))
            if got is None:
                return output
            known = [_normal_after(matrix, normal)] + [np.asarray(slip(matrix, normal), float) for slip, _ in NORMAL_MISTAKES]
            if not any(close(got, value, False) for value in known) and any(close(-got, value, False) for value in known):
                return -got
            return output
    else:
        either_sign = function
    return check_function(either_sign, _normal_after, NORMAL_CASES, NORMAL_MISTAKES, what="normal_after_2")


def opengl_matrix_2d(transform):
    """The source's OpenGL recipe for a 2-D transform, line by line: the 16 numbers ``glLoadMatrixf`` reads.

    ``glLoadMatrixf`` always reads a 4×4 matrix, so the 2-D transform is put into a 3-D one
    (Eigen 3 spells the source's ``start<2>()`` as ``head<2>()``)::

        Affine3f aux(Affine3f::Identity());
        aux.linear().topLeftCorner<2,2>() = t.linear();
        aux.translation().start<2>() = t.translation();
        glLoadMatrixf(aux.data());
    """
    if transform.dim != 2:
        raise ValueError(f"opengl_matrix_2d takes a 2-D Transform; got a {transform.dim}-D one")
    aux = np.eye(4)
    aux[:2, :2] = transform.linear()
    aux[:2, 3] = transform.translation()
    return Transform(aux).data()


def _data_index(row, column, size):
    """Column-major, from 0: ``column`` whole columns of ``size`` numbers come first, then ``row``."""
    return row + size * column


#: The cases of exercise 3: the question's y translation of a 2-D transform, the x one, the
#: translation of a 3-D transform (size 4), the diagonal (where both orders agree), and pairs
#: off it, where row by row and column by column differ, in a 3×3 and a 4×4.
DATA_INDEX_CASES = [
    ("the question's y translation of a 2-D transform (row 1, column 2, size 3)", (1, 2, 3)),
    ("the x translation of a 2-D transform (row 0, column 2, size 3)", (0, 2, 3)),
    ("the x translation of a 3-D transform (row 0, column 3, size 4)", (0, 3, 4)),
    ("the y translation of a 3-D transform (row 1, column 3, size 4)", (1, 3, 4)),
    ("the z translation of a 3-D transform (row 2, column 3, size 4)", (2, 3, 4)),
    ("the first entry (row 0, column 0, size 3)", (0, 0, 3)),
    ("a diagonal entry (row 2, column 2, size 4)", (2, 2, 4)),
    ("entry (1, 0) of a 3×3, below the diagonal", (1, 0, 3)),
    ("entry (0, 1) of a 3×3, above it", (0, 1, 3)),
    ("entry (2, 1) of a 4×4", (2, 1, 4)),
    ("entry (1, 2) of a 4×4", (1, 2, 4)),
]

_ROW_MAJOR = ("that is row-major order, row·size + column, as numpy's ravel() reads a matrix row by row "
              "(and the column-major index of the transposed entry (column, row)); data() goes column by column: "
              "whole columns of size numbers come before the entry's own, then its row.")

DATA_INDEX_MISTAKES = [
    (lambda row, column, size: row * size + column, _ROW_MAJOR),
    (lambda row, column, size: row + size * column + 1, "that counts from 1; count from 0, as numpy, C and data() do: the first entry is number 0."),
    (lambda row, column, size: row * size + column + 1, "that is row by row and counts from 1: data() goes column by column, counting from 0."),
    (lambda row, column, size: row + 3 * column, "a column is size numbers long, not always 3: a 3-D transform's matrix is 4×4."),
    (lambda row, column, size: row + 4 * column, "a column is size numbers long, not always 4: a 2-D transform's matrix is 3×3, 9 numbers."),
]
DATA_INDEX_SLIPS = [slip for slip, _ in DATA_INDEX_MISTAKES]

#: What looks the index up in a layout someone else made: a Transform's data() (and the course's
#: OpenGL recipe, which returns it), numpy's order "F" (column-major, spelled as the string "F":
#: a reshape, ravel or ravel_multi_index of an index grid) and a Fortran-ordered copy. With any of
#: them the function is right whether or not its author knows which way column-major runs.
DATA_INDEX_READY_MADE = {"data": (Transform.data,), "opengl_matrix_2d": (opengl_matrix_2d,), "F": (), "f": (),
                         "asfortranarray": (np.asfortranarray,), "require": (np.require,), "F_CONTIGUOUS": (),
                         "FORTRAN": (), "FORTRAN_CONTIGUOUS": ()}
_DATA_INDEX_SPELLED = {"data": "a Transform's data()", "opengl_matrix_2d": "the course's opengl_matrix_2d (a data())",
                       "F": 'numpy\'s order="F"', "f": 'numpy\'s order="f"', "asfortranarray": "np.asfortranarray",
                       "require": "np.require (a Fortran-ordered copy)", "F_CONTIGUOUS": 'the flag "F_CONTIGUOUS"',
                       "FORTRAN": 'the flag "FORTRAN"', "FORTRAN_CONTIGUOUS": 'the flag "FORTRAN_CONTIGUOUS"'}


def _strings_held(function):
    """The strings a function holds as defaults (``order="F"`` as a default argument), through a partial too."""
    import functools

    inner = function.func if isinstance(function, functools.partial) else function
    held = [*(getattr(inner, "__defaults__", None) or ()), *(getattr(inner, "__kwdefaults__", None) or {}).values()]
    if isinstance(function, functools.partial):
        held += [*function.args, *function.keywords.values()]
    return {value for value in held if isinstance(value, str)}


def check_data_index(function):
    """Exercise 3: ``data_index_3(row, column, size)``, the index in ``data()`` (column-major, from 0)
    of entry (row, column) of a size×size matrix: row + size·column.

    Only a function is taken: the question's 7 is one case among eleven. Its code is read first:
    a Transform's ``data()`` and numpy's order ``"F"`` look the index up in the layout the
    exercise asks about, and are refused. The transposed grid (``np.arange(n * n).reshape(n, n).T``)
    is accepted: it says that column-major is the row-major order of the transpose.
    """
    if function is Ellipsis:
        return None
    if not callable(function):
        return say(False, f"give the function data_index_3 itself, not a number ({function!r}): the check runs it on the question's "
                          "y translation and on other entries of 3×3 and 4×4 matrices.")
    own = course_own(function, __name__, DATA_INDEX_SLIPS, {"_data_index"})
    if own:
        return say(False, own)
    used = sorted(calls(function, DATA_INDEX_READY_MADE, numpy_too=True) | (_strings_held(function) & set(DATA_INDEX_READY_MADE)))
    if used:
        spelled = ", ".join(_DATA_INDEX_SPELLED[name] for name in used)
        return say(False, f"your function reads {spelled}, which lays the matrix out column by column for you and hands the index over: "
                          "it would be right without knowing which way column-major runs. Count it yourself: how many numbers "
                          "come before entry (row, column) when whole columns are stored one after another?")
    if reads_no_input(function, DATA_INDEX_CASES):
        return say(False, "your function gives the same index for every entry: it reads no input "
                          "(the question's 7 is the answer for one entry only).")
    return check_function(function, _data_index, DATA_INDEX_CASES, DATA_INDEX_MISTAKES, what="data_index_3")


DEMOS = {"composition": Demo(draw_composition, _composition_controls, composition_picture,
                             moving=("angle_degrees", "move_x", "scale_x"))}


def composition_demo():
    """T, R and S composed in a chosen order, on the letter F."""
    return DEMOS["composition"].widget()


def check_stretch_direction(answer):
    """Predict: in "S R T" with stretch 2, along which x the F gets wider."""
    return check_choice(
        answer,
        "a",
        {"a": "along the screen's x", "b": "along the F's own turned x"},
        "The right-hand factor acts first: in S R T the move acts first, then the turn, and the stretch last, along the "
        "screen's axes whatever the turn (the cell after the demo checks A Aᵀ = S²). In T R S the stretch acts first, along the F's own axes.",
    )


def _motion(scale, angle, move):
    """Exercise 1's motion, whose undoing exercise 4 asks for: scale, then turn, then move."""
    return Translation(move) * Rotation2D(angle) * Scaling(scale)


def _undo(scale, angle, move):
    """The reference, in plain numpy: (A⁻¹, −A⁻¹ b) with A⁻¹ = S⁻¹ Rᵀ, as a 3×3 homogeneous matrix."""
    c, s = np.cos(angle), np.sin(angle)
    linear = np.diag(1 / np.asarray(scale, float)) @ np.array([[c, s], [-s, c]])
    matrix = np.eye(3)
    matrix[:2, :2], matrix[:2, 2] = linear, -linear @ np.asarray(move, float)
    return matrix


#: The three undoings, by letter: the move back, the turn back and the scaling back.
_UNDOINGS = {"T": ("the move back", lambda scale, angle, move: Translation(-np.asarray(move, float))),
             "R": ("the turn back", lambda scale, angle, move: Rotation2D(-angle)),
             "S": ("the scaling back", lambda scale, angle, move: Scaling(1 / np.asarray(scale, float)))}
_SPELLED = {"T": "Translation(−move)", "R": "Rotation2D(−angle)", "S": "Scaling(1/scale)"}


def _undone_in_order(order, **replaced):
    """The product of the undoings written in ``order`` (``replaced`` swaps one for a slip): a slip of exercise 4."""
    parts = {**{name: make for name, (_, make) in _UNDOINGS.items()}, **replaced}

    def undoing(scale, angle, move):
        product = Transform(dim=2)
        for name in order.split():
            product = product * parts[name](scale, angle, move)
        return product.matrix()
    return undoing


#: Exercise 4's cases, (scale, angle in radians, move). On the first every order of the three
#: undoings, and every slip below, gives a different transform; on the rigid motion and the
#: uniform scaling the turn back and the scaling back commute.
UNDO_CASES = [
    ("scale (3, 0.5), turn π/6, move (−1, 2)", (_vector(3, 0.5), np.pi / 6, _vector(-1, 2))),
    ("the question's: scale (2, 1), turn π/2, move (1, 0)", (_vector(2, 1), np.pi / 2, _vector(1, 0))),
    ("a rigid motion: scale (1, 1), turn 2π/3, move (0.5, −1)", (_vector(1, 1), 2 * np.pi / 3, _vector(0.5, -1))),
    ("a uniform scaling: scale (2, 2), turn −π/4, move (2, 1)", (_vector(2, 2), -np.pi / 4, _vector(2, 1))),
    ("no turn: scale (0.5, 4), turn 0, move (3, −2)", (_vector(0.5, 4), 0.0, _vector(3, -2))),
]


def _order_message(order):
    acting = [_UNDOINGS[name][0] for name in reversed(order.split())]
    return (f"that is {' * '.join(_SPELLED[name] for name in order.split())}: the rightmost factor acts first, so it does "
            f"{', then '.join(acting)}. The motion scaled, then turned, then moved: to take a point back, undo the last step first.")


UNDO_MISTAKES = [
    (_undone_in_order("T R S"), "that is Translation(−move) * Rotation2D(−angle) * Scaling(1/scale): every step undone, but in the "
                                "motion's own order, so the scaling is undone first, though the point was scaled first and moved last. "
                                "Undo the last step first: the inverse of a product is the product of the inverses the other way round."),
    *[(_undone_in_order(order), _order_message(order)) for order in ("T S R", "R T S", "R S T", "S T R")],
    (lambda scale, angle, move: _motion(scale, angle, move).matrix(),
     "that is the motion itself: the exercise asks for what takes each moved point back where it was."),
    (_undone_in_order("S R T", T=lambda scale, angle, move: Translation(move)),
     "the move is not undone: Translation(move) moves on again; its undoing is the move by −move."),
    (_undone_in_order("S R T", R=lambda scale, angle, move: Rotation2D(angle)),
     "the turn is not undone: Rotation2D(angle) turns on again; its undoing is the turn by −angle."),
    (_undone_in_order("S R T", S=lambda scale, angle, move: Scaling(scale)),
     "the scaling is not undone: Scaling(scale) stretches again; its undoing is the scaling by 1/sx, 1/sy."),
    (_undone_in_order("S R T", S=lambda scale, angle, move: Scaling(-np.asarray(scale, float))),
     "Scaling(−scale) reflects, it does not undo a scaling: a minus undoes a move or a turn, a scaling is undone by 1/sx, 1/sy."),
    (_undone_in_order("R T"), "that undoes the move and the turn only, as for a rigid motion: the scaling must be undone too, last."),
    (_undone_in_order("S T"), "the turn is not undone: between the move back and the scaling back comes the turn back."),
    (_undone_in_order("S R"), "the move is not undone: it was done last, so its undoing comes first, rightmost."),
]

#: What exercise 4 asks the learner to write: every inverse made for them (a whole transform's, one
#: step's, numpy's, SciPy's and sympy's matrix inversions; the course's own reference is refused by course_own).
UNDO_READY_MADE = {"inverse": (Transform.inverse, Rotation2D.inverse, Translation.inverse, Scaling.inverse, AngleAxis.inverse),
                   "inv": (np.linalg.inv,), "pinv": (np.linalg.pinv,), "solve": (np.linalg.solve,), "lstsq": (np.linalg.lstsq,),
                   "tensorinv": (np.linalg.tensorinv,), "tensorsolve": (np.linalg.tensorsolve,),
                   "matrix_power": (np.linalg.matrix_power,), "inverse_ADJ": (), "inverse_GE": (), "inverse_LU": (),
                   "LUsolve": (), "adjugate": (), "inv_den": ()}


#: The inversions that run inside numpy, SciPy, sympy and quatedu, by the name of their Python function:
#: what exercise 4's function may not reach however it is spelled (sympy's ``M ** -1`` runs its ``inv``,
#: numpy's ``np.matrix(M).I`` and ``** -1`` run ``numpy.linalg``'s ``inv``, SciPy's ``lu_solve`` solves).
UNDO_INVERTING = {"inv", "pinv", "solve", "lstsq", "tensorinv", "tensorsolve", "lu_solve", "cho_solve", "solve_triangular",
                  "solve_banded", "inverse", "inverse_ADJ", "inverse_GE", "inverse_LU", "inverse_CH", "inverse_LDL",
                  "inverse_QR", "inverse_BLOCK", "LUsolve", "adjugate", "inv_den"}


def _inversions_run(function, args):
    """The first inversion (``UNDO_INVERTING``) that numpy, SciPy, sympy or quatedu runs while ``function(*args)``
    runs, as ["module's name"], or [] (also when the function raises: check_function reports it).

    The code is read first (``calls``); this sees what reading cannot, an inversion reached by an operator
    or a property (``exercise.run_watched``: the caller's profiler or debugger is left as it was, and nothing
    is replaced)."""
    seen = []

    def watch(frame, event, arg):
        if event == "call" and frame.f_code.co_name in UNDO_INVERTING:
            module = frame.f_globals.get("__name__", "")
            if module.split(".")[0] in ("numpy", "scipy", "sympy", "quatedu") and not module.startswith("quatedu.course"):
                seen.append(f"{'.'.join(part for part in module.split('.')[:2] if not part.startswith('_'))}'s {frame.f_code.co_name}")

    try:
        run_watched(function, args, watch, name="quatedu: exercise 4's inversions")
    except Exception:  # noqa: BLE001  (the learner's code: check_function reports the error)
        pass
    return seen[:1]  # the outermost: the one the learner's code reached (sympy's inv runs inv_den in its turn)


def _as_homogeneous(output):
    """A learner's transform as its 3×3 homogeneous matrix (arrays pass as they are)."""
    if isinstance(output, (Transform, Translation, Rotation2D, Scaling)):
        try:
            return Transform.of(output, dim=2).matrix()
        except (TypeError, ValueError):
            return output
    return output


def check_undo(function):
    """Exercise 4: ``undo_4(scale, angle, move)``, the transform that undoes exercise 1's motion,
    ``Translation(move) * Rotation2D(angle) * Scaling(scale)``: ``Scaling(1/scale) * Rotation2D(−angle) * Translation(−move)``.

    A Transform (or any of the chapter's classes, or a 3×3 homogeneous matrix) is taken. The code is
    read first: every ``inverse()`` and numpy's inversions invert for the learner, and the course's
    reference is the answer, so each is refused; then it runs once, watched, and an inversion of
    numpy's, SciPy's, sympy's or quatedu's that ran however it was reached (``** -1``, ``.I``) is refused. Run on a case where every order of the three
    undoings differs, the question's, a rigid motion, a uniform scaling and no turn.
    """
    if function is Ellipsis:
        return None
    if not callable(function):
        return say(False, f"give the function undo_4 itself, not a value ({function!r:.60}): the check runs it on several motions.")
    own = course_own(function, __name__, [slip for slip, _ in UNDO_MISTAKES], {"_undo", "_undone_in_order", "undoing"})
    if own:
        return say(False, own)
    used = sorted(calls(function, UNDO_READY_MADE, library_only=True, numpy_too=True))
    if used:
        return say(False, f"your undo_4 reads {', '.join(used)}, which inverts for you: build the undoing yourself from "
                          "Translation, Rotation2D and Scaling, each given the numbers that undo its step.")

    ran = _inversions_run(function, UNDO_CASES[0][1])
    if ran:
        return say(False, f"your undo_4 runs {', '.join(ran)}, which inverts for you (an operator such as ** -1, or a property "
                          "such as .I, calls it too): build the undoing yourself from Translation, Rotation2D and Scaling, "
                          "each given the numbers that undo its step.")

    def as_matrix(scale, angle, move):
        return _as_homogeneous(function(scale, angle, move))

    if reads_no_input(as_matrix, UNDO_CASES):
        return say(False, "your function gives the same transform for every motion: it reads no input "
                          "(the undoing of one motion fits that motion only).")
    try:
        first = as_array(as_matrix(*UNDO_CASES[0][1]), (2, 2))
    except Exception:  # noqa: BLE001  (the learner's code: check_function reports it with its case)
        first = None
    if first is not None:
        return say(False, "that is a 2×2 matrix, a linear part only: the undoing must move the point back too; "
                          "return a Transform (a product of Translation, Rotation2D and Scaling).")
    return check_function(as_matrix, _undo, UNDO_CASES, UNDO_MISTAKES, what="your undo_4")


def _direction_moved(matrix, v):
    return (np.asarray(matrix, float) @ np.r_[v, 1.0])[:3]


def _direction(matrix, v):
    return (np.asarray(matrix, float) @ np.r_[v, 0.0])[:3]


#: What exercise 5 asks the learner to repair without: the library's own method, and the checker's reference.
DIRECTION_READY_MADE = {"apply_to_direction": (Transform.apply_to_direction,), "_direction": (_direction,)}  # (the objects: handed in as they are, too)


def check_transform_direction(function):
    """Debug: a direction transformed with a homogeneous 1, so the move wrongly applies to it.

    The learner's code is read before it runs (``exercise.calls``): a repair that calls
    ``Transform.apply_to_direction`` or the checker's reference is not a repair. The cases are a
    turn and a move, a move alone, and a stretch and a move (where the rules for normals and for directions part).
    """
    if callable(function):
        used = calls(function, DIRECTION_READY_MADE, library_only=True)  # the stub and helpers of their own are theirs
        if used:
            return say(False, f"your transform_direction reads {', '.join(sorted(used))}: this exercise asks you to repair the "
                              "helper yourself, without Transform.apply_to_direction. Change the one line of the stub instead.")
    turned = np.eye(4)
    turned[:3, :3] = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    moved = turned.copy()
    moved[:3, 3] = [1.0, -2.0, 3.0]
    cases = [
        ("a turn and a move by (1, −2, 3)", (moved, np.array([1.0, 0.0, 0.0]))),
        ("a move alone, by (5, 0, 0)", (Transform.of(Translation(5.0, 0.0, 0.0)).matrix(), np.array([0.0, 1.0, 0.0]))),
        ("a stretch by (2, 1, 1) and a move by (0, 0, 4)", ((Translation(0.0, 0.0, 4.0) * Scaling(2.0, 1.0, 1.0)).matrix(), np.array([1.0, 1.0, 0.0]))),
    ]
    mistakes = [
        (_direction_moved, "the direction was moved too: a direction carries a 0 in its fourth coordinate, a point a 1."),
        (_direction_as_normal, "that transforms it like a normal, by the inverse transpose: a direction (an edge, a velocity) takes the linear part itself."),
        (_direction_rotation_only, "that turns it but drops the stretch: a direction takes the whole linear part, not only the rotation inside it."),
        (_direction_unturned, "the direction was not turned: only the move must leave it alone; the linear part still acts."),
        (_direction_transposed, "that turns by the transpose, the turn back: use the matrix as it is, its upper-left 3×3 times v."),
    ]
    return check_function(function, _direction, cases, mistakes, what="transform_direction")


def _direction_unturned(matrix, v):
    return np.asarray(v, float)


def _direction_transposed(matrix, v):
    return np.asarray(matrix, float)[:3, :3].T @ v


def _direction_as_normal(matrix, v):
    return np.linalg.inv(np.asarray(matrix, float)[:3, :3]).T @ v


def _direction_rotation_only(matrix, v):
    u, _, vt = np.linalg.svd(np.asarray(matrix, float)[:3, :3])  # the rotation in the polar decomposition A = R S
    return u @ vt @ v


# --- counting the arithmetic of "matrix or quaternion?" --------------------------------------


class _Counted:
    """A number that counts the multiplications and the additions (subtractions too) done with it."""

    def __init__(self, value, counts):
        self.value, self.counts = value, counts

    def _other(self, other):
        return other.value if isinstance(other, _Counted) else other

    def _count(self, kind, value):
        self.counts[kind] += 1
        return _Counted(value, self.counts)

    def __mul__(self, other):
        return self._count("multiplications", self.value * self._other(other))

    __rmul__ = __mul__

    def __add__(self, other):
        return self._count("additions", self.value + self._other(other))

    __radd__ = __add__

    def __sub__(self, other):
        return self._count("additions", self.value - self._other(other))

    def __rsub__(self, other):
        return self._count("additions", self._other(other) - self.value)

    def __neg__(self):
        return _Counted(-self.value, self.counts)  # a sign flip is free


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def matrix_times_vector(R, v):
    """R v written out: three rows, each a dot product."""
    return [_dot(row, v) for row in R]


def sandwich_as_chapter_3(q, v):
    """The vector part of q v q* in chapter 3's expanded form (w² − u·u) v + 2(u·v) u + 2w (u×v), q = (w, u)."""
    w, u = q[0], q[1:]
    a, b, c = w * w - _dot(u, u), 2 * _dot(u, v), 2 * w
    uxv = _cross(u, v)
    return [a * v[i] + b * u[i] + c * uxv[i] for i in range(3)]


def sandwich_short(q, v):
    """The same turn in its shortest common form: t = 2 u×v, v' = v + w t + u×t."""
    w, u = q[0], q[1:]
    t = [2 * entry for entry in _cross(u, v)]
    uxt = _cross(u, t)
    return [v[i] + w * t[i] + uxt[i] for i in range(3)]


def hamilton_product(p, q):
    """pq written out, component by component."""
    pw, pu, qw, qu = p[0], p[1:], q[0], q[1:]
    pxq = _cross(pu, qu)
    return [pw * qw - _dot(pu, qu)] + [pw * qu[i] + qw * pu[i] + pxq[i] for i in range(3)]


def matrix_product(A, B):
    """A B for 3×3 matrices, written out: nine dot products."""
    return [[_dot(A[i], [B[0][j], B[1][j], B[2][j]]) for j in range(3)] for i in range(3)]


def operation_counts(function, *shapes):
    """(multiplications, additions) that ``function`` does on arguments of these shapes (4, 3 or (3, 3))."""
    counts = {"multiplications": 0, "additions": 0}
    rng = np.random.default_rng(0)
    arguments = [np.vectorize(lambda x: _Counted(x, counts), otypes=[object])(rng.normal(size=shape)).tolist() for shape in shapes]
    function(*arguments)
    return counts["multiplications"], counts["additions"]
