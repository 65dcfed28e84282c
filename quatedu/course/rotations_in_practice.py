"""Chapter 10, rotations in practice: distances, means, swing–twist, shortest arc, random rotations.

The figures, demos and checkers of the chapter, in the order it uses them. The
mathematics is the library's (``quatedu.statistics`` and ``quatedu.directions``);
this module only draws it and checks the exercises.
"""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from scipy.spatial.transform import Rotation

from .. import algebra, rotation, transforms
from ..directions import shortest_arc, swing_twist, twist_angle
from ..euler import from_euler
from ..interpolate import slerp
from ..quaternion import Quaternion
from ..statistics import (
    geodesic_mean,
    markley_mean,
    matrix_distance,
    naive_mean,
    rotation_angle_density,
)
from .demo import Demo, moves, panels, slider
from .exercise import (
    TOLERANCE,
    X,
    Y,
    Z,
    as_array,
    calls,
    check_choice,
    check_expression,
    check_function,
    close,
    course_own,
    reads_no_input,
    say,
    turn,
)
from .kit import (  # noqa: F401  (re-exported for the chapter and its presenter page)
    AXIS_COLOURS,
    BODY_AXES,
    bare_3d,
    draw_body,
    presenter_mode,
    show_animation,
    turn_body,
)


def _body_axes_entry():
    """The legend entry of the coloured aircraft's own red, green and blue axes: a handle and its label."""
    return tuple(Line2D([], [], color=colour, lw=2) for colour in AXIS_COLOURS), BODY_AXES

# --- picture first: the component mean and the sign of a quaternion ---------------------------

#: The two yaw turns of the opening picture, in degrees about z.
TRAP_YAWS_DEGREES = (20.0, 80.0)


def trap_quaternions():
    """The opening picture's two turns about z (20° and 80°), as unit quaternions with w > 0."""
    return turn(Z, TRAP_YAWS_DEGREES[0]), turn(Z, TRAP_YAWS_DEGREES[1])


def show_naive_mean_trap():
    """Two turns about z, averaged by components: as q₁, q₂ (left) and as q₁, −q₂ (right).

    Grey ghosts are the two rotations; the coloured aircraft is the normalised
    component mean. Flipping the sign of q₂ does not change the rotations, but moves
    the component mean by a half turn.
    """
    first, second = trap_quaternions()
    fig = plt.figure(figsize=(9, 4.4))
    for n, (pair, name) in enumerate((((first, second), "q₁, q₂"), ((first, -second), "q₁, −q₂"))):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d")
        for q in pair:
            draw_body(ax, q, alpha=0.25)
        mean = naive_mean(pair)
        draw_body(ax, mean)
        yaw = np.degrees(2 * np.arctan2(mean[3], mean[0])) % 360
        bare_3d(ax, f"component mean of {name}:\na turn by {yaw:.0f}° about z")
        ax.view_init(elev=90, azim=-90)  # from above: a turn about z shows as a heading
    axes_handle, axes_label = _body_axes_entry()
    fig.legend(
        handles=[Patch(color="0.8"),
                 (Patch(color="tab:orange"), Patch(color="tab:cyan")), axes_handle],
        labels=[f"the two rotations: {TRAP_YAWS_DEGREES[0]:.0f}° and {TRAP_YAWS_DEGREES[1]:.0f}° about z",
                "their normalised component mean", f"the mean's {axes_label}"],
        handler_map={tuple: HandlerTuple(ndivide=None)},
        loc="lower center", ncol=3, fontsize="small",
    )
    return fig


# --- distances ---------------------------------------------------------------------------------


def show_distances(angles, angle, chord, matrix):
    """The three distances against the angle θ between two rotations: curves and samples.

    ``angles`` and the three distance arrays are the samples the chapter computed
    (random pairs); the curves are θ, 2 sin(θ/4) and 2√2 sin(θ/2).
    """
    theta = np.linspace(0, np.pi, 200)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for curve, samples, colour, label in (
        (theta, angle, "tab:blue", "angle  θ"),
        (2 * np.sin(theta / 4), chord, "tab:green", "chordal on quaternions  2 sin(θ/4)"),
        (2 * np.sqrt(2) * np.sin(theta / 2), matrix, "tab:red", "chordal on matrices  2√2 sin(θ/2)"),
    ):
        ax.plot(theta, curve, color=colour, label=label)
        ax.plot(angles, samples, ".", color=colour, ms=3, alpha=0.5)
    ax.set(xlabel="θ, the angle of the rotation from p to q (rad)", ylabel="distance",
           title="three distances, one order (dots: random pairs)", xlim=(0, np.pi))
    ax.legend(loc="upper left")
    return fig


# --- swing and twist: a joint with a twist limit ----------------------------------------------

#: The arm's own axis: the aircraft's nose, +x.
ARM_AXIS = X


def limit_twist(q, limit):
    """q with its twist about the arm's axis clamped to [−limit, limit] (radians).

    Returns (limited, swing, twist angle of q). The swing is kept, so the arm's axis
    points where q points it.
    """
    swing, _ = swing_twist(q, ARM_AXIS)
    angle = float(twist_angle(q, ARM_AXIS))
    clamped = float(np.clip(angle, -limit, limit))
    return algebra.multiply(swing, rotation.from_axis_angle(ARM_AXIS, clamped)), swing, angle


def draw_twist_limit(yaw, pitch, roll, limit, figure=None):
    """A requested attitude ('ZYX' angles, degrees) and the same with its twist limited.

    Left: the requested attitude (grey) and the allowed one (coloured), whose nose, the
    arm's axis, points the same way. Right: the twist about the nose on a dial, with
    the allowed range shaded.
    """
    return twist_limit_picture(limit, figure)(yaw, pitch, roll)


def twist_limit_picture(limit, figure=None):
    """``draw_twist_limit``'s figure for one limit, drawn once; returns ``show(yaw, pitch, roll)``,
    which turns the two attitudes, points the arm's axis and the twists and sets the titles, and
    returns the figure.

    (The live demo draws the attitudes, the arm's axis and the twists over the still picture.)
    """
    fig, (ax, dial) = panels(figure, (10.5, 4.6), "3d", "polar")
    fig.subplots_adjust(wspace=0.3)
    allowed = np.linspace(-np.radians(limit), np.radians(limit), 60)
    dial.fill_between(allowed, 0, 1, color="tab:green", alpha=0.2, label="allowed range")
    dial.set_rticks([])
    ticks = np.arange(0, 360, 45)
    dial.set_xticks(np.radians(ticks), [f"{t if t <= 180 else t - 360}°" for t in ticks])  # signed twist angles
    dial.set_xlim(0, 2 * np.pi)  # the whole dial, as a new polar axes has it (a redraw's are autoscaled)
    dial.set_ylim(0, 1)
    bare_3d(ax, "")
    axes_handle, axes_label = _body_axes_entry()
    ax.legend(handles=[Patch(color="0.8"), (Patch(color="tab:orange"), Patch(color="tab:cyan")), axes_handle,
                       plt.Line2D([], [], color="k", ls="--")],
              labels=["requested", "twist limited", f"its {axes_label}", "the arm's axis (nose)"],
              handler_map={tuple: HandlerTuple(ndivide=None)}, loc="upper left", fontsize="small")
    requested = moves(*draw_body(ax, rotation.IDENTITY, alpha=0.25))
    allowed_body = draw_body(ax, rotation.IDENTITY)
    moves(*allowed_body)
    nose = moves(ax.plot([0, 0], [0, 0], [0, 0], color="k", ls="--", lw=1)[0])
    title = moves(ax.title)
    twist_requested = moves(dial.plot([0, 0], [0, 1], color="0.5", ls="--", lw=2, label="twist requested")[0])
    twist_allowed = moves(dial.plot([0, 0], [0, 0.9], color="tab:red", lw=3, label="twist allowed")[0])
    dial_title = moves(dial.title)
    dial.legend(loc="upper center", bbox_to_anchor=(0.5, -0.06), ncol=2, fontsize="small")

    def show(yaw, pitch, roll):
        q = from_euler([yaw, pitch, roll], "ZYX", degrees=True)
        limited, swing, angle = limit_twist(q, np.radians(limit))
        clamped = float(np.clip(angle, -np.radians(limit), np.radians(limit)))
        turn_body([requested], q)
        turn_body(allowed_body, limited)
        nose.set_data_3d(*np.transpose([[0, 0, 0], 1.1 * rotation.rotate(swing, ARM_AXIS)]))
        title.set_text(f"yaw {yaw:.0f}°, pitch {pitch:.0f}°, roll {roll:.0f}° requested")
        twist_requested.set_xdata([angle, angle])
        twist_allowed.set_xdata([clamped, clamped])
        dial_title.set_text(f"twist about the nose: requested {_signed_degrees(angle)},\n"
                            f"allowed {_signed_degrees(clamped)} (limit ±{limit:.0f}°)")  # (the legend names, the title counts)
        return fig

    return show


def _signed_degrees(radians):
    """An angle as signed whole degrees, '+0°' rather than '-0°' for a small negative one."""
    return f"{int(round(float(np.degrees(radians)))):+d}°"


def _twist_limit_controls():
    return {
        "yaw": slider(60.0, -180.0, 180.0, 5.0, "yaw (°)"),
        "pitch": slider(-30.0, -85.0, 85.0, 5.0, "pitch (°)"),
        "roll": slider(120.0, -180.0, 180.0, 5.0, "roll (°)"),
        "limit": slider(45.0, 0.0, 180.0, 5.0, "limit (°)"),
    }


# --- shortest arc: drag a target ---------------------------------------------------------------

#: The vector the shortest arc turns: the aircraft's nose.
NOSE = X


def target_direction(azimuth, elevation):
    """The unit vector at ``azimuth`` about z from +x and ``elevation`` above the x–y plane (degrees)."""
    a, e = np.radians(azimuth), np.radians(elevation)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def draw_shortest_arc(azimuth, elevation, figure=None):
    """The shortest turn taking the nose (+x) to a target direction, and the path the nose takes."""
    return shortest_arc_picture(figure)(azimuth, elevation)


def shortest_arc_picture(figure=None):
    """``draw_shortest_arc``'s horizon, aircraft before the turn, view and legend, drawn once; returns
    ``show(azimuth, elevation)``, which turns the aircraft, draws the target, the nose's path and the
    axis of the turn, sets the title, and returns the figure.

    (The live demo draws the turned aircraft, the target, the path and the axis over the still
    picture: over the horizon too.)
    """
    fig, ax = panels(figure, (6.4, 5.2), "3d")
    circle = np.linspace(0, 2 * np.pi, 90)
    ax.plot(np.cos(circle), np.sin(circle), 0 * circle, color="0.85", lw=1, label="the horizon (elevation 0°)")  # for depth
    draw_body(ax, rotation.IDENTITY, alpha=0.25)
    body = draw_body(ax, rotation.IDENTITY, axes_length=0.6)
    moves(*body)
    nowhere = np.zeros((3, 2))
    target = moves(ax.plot(*nowhere, color="k", lw=2.5, marker="o", markevery=[1], label="target v")[0])
    path = moves(ax.plot(*nowhere, color="tab:purple", lw=2.5, label="path of the nose u")[0])
    axis_line = moves(ax.plot(*nowhere, color="tab:purple", ls=":", lw=1.5, label="axis of the turn")[0])
    bare_3d(ax, "", limit=1.3)
    title = moves(ax.title)
    ax.view_init(elev=30, azim=-50)
    handles, _ = ax.get_legend_handles_labels()
    axes_handle, axes_label = _body_axes_entry()
    ax.legend(handles=handles + [Patch(color="0.8", label="the aircraft before the turn"),
                                 (Patch(color="tab:orange"), Patch(color="tab:cyan")), axes_handle],
              labels=[h.get_label() for h in handles] + ["the aircraft before the turn", "after the turn", f"its {axes_label}"],
              handler_map={tuple: HandlerTuple(ndivide=None)}, loc="upper left", fontsize="small")

    def show(azimuth, elevation):
        v = target_direction(azimuth, elevation)
        q = shortest_arc(NOSE, v)
        axis, angle = rotation.to_axis_angle(q)
        turn_body(body, q, axes_length=0.6)
        target.set_data_3d(*np.transpose([[0, 0, 0], 1.3 * v]))
        path.set_data_3d(*(1.05 * rotation.rotate(slerp(rotation.IDENTITY, q, np.linspace(0, 1, 40)), NOSE)).T)
        axis_line.set_data_3d(*np.transpose([-1.2 * axis, 1.2 * axis]))
        note = "\n(opposite: one of many half turns)" if np.isclose(angle, np.pi) else ""
        title.set_text(f"shortest arc: {np.degrees(angle):.0f}° about ({axis[0]:+.2f}, {axis[1]:+.2f}, {axis[2]:+.2f}){note}")
        return fig

    return show


def _shortest_arc_controls():
    return {
        "azimuth": slider(70.0, -180.0, 180.0, 5.0, "azimuth (°)"),
        "elevation": slider(30.0, -90.0, 90.0, 5.0, "elevation (°)"),
    }


# --- random rotations --------------------------------------------------------------------------


def show_angle_histograms(uniform_angles, euler_angles, bins=18):
    """Histograms of the rotation angle: uniform rotations, uniform Euler angles, and the density."""
    theta = np.linspace(0, np.pi, 200)
    edges = np.linspace(0, np.pi, bins + 1)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.hist(uniform_angles, edges, density=True, color="tab:blue", alpha=0.45, label="uniform rotations (Shoemake)")
    ax.hist(euler_angles, edges, density=True, histtype="step", color="tab:red", lw=2, label="uniform 'ZYX' Euler angles")
    ax.plot(theta, rotation_angle_density(theta), color="k", lw=2, label="(1 − cos θ)/π")
    ax.set(xlabel="rotation angle θ (rad)", ylabel="density", xlim=(0, np.pi),
           title=f"angles of {len(uniform_angles)} random rotations, two ways")
    ax.legend(loc="upper left")
    return fig


# --- exercises ---------------------------------------------------------------------------------


def _library_read(function, shortcuts, task):
    """The message refusing a learner's function that is, or calls, one of the library's ``shortcuts``; None otherwise.

    Read with ``exercise.calls``, never run; ``library_only``: a helper of the learner's own by one of
    those names (their ``to_matrix``, written by hand) is theirs, and read in its turn.
    """
    module = getattr(function, "__module__", None) or ""
    if module.startswith(("quatedu", "scipy")) and not module.startswith("quatedu.course"):
        return f"that is the library's own {getattr(function, '__name__', 'function')}: {task}"
    used = sorted(calls(function, shortcuts, library_only=True))
    if used:
        return f"your function calls {', '.join(used)}: {task}"
    return None


#: The course module's own helpers that compute an answer of Exercises 1, 4 and 5: a learner's code
#: that calls them hands the exercise to the course.
COURSE_ANSWERS = {"_matrix_distance_from_identity", "_distance_formula", "_aligned_sum", "_aligned_component_mean",
                  "_as_turned", "_at", "_unnormalised"}


def _course_own(function, slips):
    """The message for an answer that is this module's own function (not one of the ``slips`` its checker
    names), or that calls one of its helpers that compute the answer; else None."""
    return course_own(function, __name__, slips, COURSE_ANSWERS)


#: The library calls that hand Exercise 1's distance over, or build R(q) for a norm: the exercise uses the formula.
MATRIX_DISTANCE_SHORTCUTS = {
    "matrix_distance": (matrix_distance,),
    "to_matrix": (rotation.to_matrix, Quaternion.to_matrix),
    "to_matrix_assuming_unit": (rotation.to_matrix_assuming_unit,),
    "AngleAxis": (transforms.AngleAxis,),  # its .matrix()
    "rotate": (rotation.rotate, Quaternion.rotate),  # the turned axes are R's columns
    "as_matrix": (),  # SciPy's Rotation
    "apply": (),  # SciPy's Rotation, on the axes
    "to_rotation_matrix": (),  # sympy's Quaternion
    "Rotation2D": (transforms.Rotation2D,),  # its .matrix(): ‖I − R‖_F is the same in the plane
    "rot_axis1": (), "rot_axis2": (), "rot_axis3": (),  # sympy's matrices of a turn about an axis
    "rot_ccw_axis1": (), "rot_ccw_axis2": (), "rot_ccw_axis3": (),
}

#: The cases of Exercise 1, turns by θ (radians): the question's quarter turn, no turn, a small turn,
#: the half turn, where the distance is largest, and a turn past the quarter, where sin θ and sin(θ/2) part.
MATRIX_DISTANCE_CASES = [
    ("θ = π/2 (the question's quarter turn)", (np.pi / 2,)),
    ("θ = 0 (no turn)", (0.0,)),
    ("θ = 0.01 rad (a small turn)", (0.01,)),
    ("θ = π (the half turn)", (np.pi,)),
    ("θ = 3π/4 (135°)", (3 * np.pi / 4,)),
]

#: A tilted axis for the reference: the distance from the identity does not depend on the axis.
_SOME_AXIS = np.array([2.0, -1.0, 2.0]) / 3


def _matrix_distance_from_identity(theta):
    return float(matrix_distance(rotation.IDENTITY, rotation.from_axis_angle(_SOME_AXIS, theta)))


#: The matrix distance's factor, in ‖R(p) − R(q)‖_F = 2√2 sin(θ/2).
TWO_ROOT_TWO = 2 * np.sqrt(2)


def _distance_formula(theta, half=lambda theta: theta / 2, factor=TWO_ROOT_TWO, sine=np.sin):
    """2√2 sin(θ/2) with one part swapped: the slips below."""
    return factor * sine(half(theta))


MATRIX_DISTANCE_MISTAKES = [
    (lambda theta: theta, "that is the angle distance θ; the matrix distance is 2√2 sin(θ/2)."),
    (lambda theta: _distance_formula(theta, lambda t: t / 4, 2.0),
     "that is the chordal distance between the quaternions, 2 sin(θ/4); this one is between the matrices."),
    (lambda theta: _distance_formula(theta) ** 2, "that is the square, 8 sin²(θ/2): take its root."),
    (lambda theta: _distance_formula(theta, lambda t: t), "that is 2√2 sin θ: the formula has θ/2, half the angle."),
    (lambda theta: _distance_formula(theta, factor=2.0), "that is 2 sin(θ/2): the matrix distance has one more factor √2, 2√2 sin(θ/2)."),
    (lambda theta: _distance_formula(theta, lambda t: t / 4),
     "that is 2√2 sin(θ/4): θ/4 belongs to the chord between quaternions; the matrix distance has θ/2."),
    (lambda theta: np.sqrt(8 - 8 * np.cos(theta / 2)),
     "that is √(8 − 8 p·q), with p·q = cos(θ/2): the identity squares the dot product, 8 − 8 (p·q)²."),
    (lambda theta: _distance_formula(theta, sine=np.cos),
     "that is 2√2 cos(θ/2), which is 2√2 sin(θ/2) only at the quarter turn: with no turn the distance must be 0."),
    (lambda theta: 2 * np.sin(theta),
     "that is 2 sin θ, which is 2√2 sin(θ/2) only at the quarter turn: the formula has θ/2, half the angle, and a factor 2√2."),
    (lambda theta: np.sqrt(2) * theta, "that is √2 θ, the distance's slope near θ = 0: far from the identity it is 2√2 sin(θ/2)."),
    (lambda theta: _distance_formula(theta, lambda t: np.degrees(t) / 2),
     "that looks like degrees fed to a sine that takes radians: θ is already in radians."),
    (lambda theta: _distance_formula(theta, lambda t: np.radians(t) / 2),
     "that converts θ to radians again: θ is already in radians (np.radians is for degrees)."),
]


def check_matrix_distance_from_angle(function):
    """Exercise 1: ``matrix_distance_1(theta)``, ‖R(1) − R(q)‖_F for a turn q by θ, from the formula 2√2 sin(θ/2).

    The code is read before it runs: the library's ``matrix_distance``, and the matrices of
    quatedu, SciPy and sympy (or the turned axes, which are R's columns) hand the distance over.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function, [slip for slip, _ in MATRIX_DISTANCE_MISTAKES]) if callable(function) else None
    if own:
        return say(False, own)
    if callable(function) and getattr(function, "__module__", None) != __name__:  # the slips above are not answers
        refusal = _library_read(function, MATRIX_DISTANCE_SHORTCUTS,
                                "the exercise asks for the distance from θ by the formula the chapter derives, not from R(q) itself.")
        if refusal:
            return say(False, refusal)
        if reads_no_input(function, MATRIX_DISTANCE_CASES):
            return say(False, "your function gives the same distance for every θ: it reads no input (a number fits one turn only). "
                              "The distance grows with θ, from 0 with no turn.")
    return check_function(function, _matrix_distance_from_identity, MATRIX_DISTANCE_CASES, MATRIX_DISTANCE_MISTAKES,
                          what="matrix_distance_1")


def _theta():
    import sympy

    return sympy.Symbol("theta", real=True)


def check_angle_cdf(answer):
    """P(Θ ≤ θ) for the angle Θ of a uniformly random rotation, a sympy expression in theta."""
    import sympy

    theta = _theta()
    if isinstance(answer, str):
        try:
            answer = sympy.sympify(answer)
        except (sympy.SympifyError, TypeError, ValueError, SyntaxError):
            pass  # check_expression reports it in one line
    if isinstance(answer, sympy.Basic):
        # a theta made without real=True is the same theta to the learner
        answer = answer.xreplace({s: theta for s in answer.free_symbols if s.name == "theta"})
    constant = isinstance(answer, (int, float)) and not isinstance(answer, bool)
    if constant or (isinstance(answer, sympy.Expr) and not answer.free_symbols):
        # a number, such as the 18 % of the solution: one value of the answer, not the answer
        return say(False, f"{answer} does not depend on θ: P(Θ ≤ θ) is a function of θ, "
                          "0 at θ = 0 and 1 at θ = π. Integrate the density from 0 to θ.")
    return check_expression(
        answer,
        (theta - sympy.sin(theta)) / sympy.pi,
        [theta],
        [(theta / sympy.pi, "that is the answer if every angle were equally likely; integrate the density (1 − cos θ)/π instead."),
         ((1 - sympy.cos(theta)) / sympy.pi, "that is the density itself; the probability is its integral from 0 to θ."),
         ((theta + sympy.sin(theta)) / sympy.pi, "a sign slip: the integral of −cos t is −sin t."),
         ((theta - sympy.sin(theta)) / (2 * sympy.pi), "that reaches only ½ at θ = π: the density already integrates to 1 over [0, π]."),
         (1 - (theta - sympy.sin(theta)) / sympy.pi, "that is P(Θ > θ), the chance of turning by more than θ: it is 1 at θ = 0, where P(Θ ≤ θ) must be 0."),
         (theta - sympy.sin(theta), "the density has a factor 1/π, and so has its integral: at θ = π the probability must be 1.")],
        what="P(Θ ≤ θ)",
        sample=lambda rng: {theta: rng.uniform(0, np.pi)},
    )


#: The predict exercise's options: which attitudes uniform Euler angles draw too often.
OVERSAMPLED_CHOICES = {
    "a": "rotations near the identity",
    "b": "attitudes with the nose near straight up or down (pitch near ±90°)",
    "c": "none: uniform Euler angles are uniform rotations",
}


def check_euler_oversampling(answer):
    """Predict: which attitudes do uniformly drawn 'ZYX' Euler angles over-sample?"""
    return check_choice(
        answer,
        "b",
        OVERSAMPLED_CHOICES,
        "A uniform pitch puts 1/3 of the samples at |pitch| > 60°, where uniform rotations put only "
        "1 − √3/2 ≈ 13%: near pitch ±90° whole circles of yaw and roll make nearly one attitude.",
    )


def buggy_average(qs):
    """The classic: average the components and normalise."""
    total = np.sum(qs, axis=0)
    with np.errstate(all="ignore"):  # q and -q cancel to zero: 0/0
        return total / np.linalg.norm(total)


def _average_with_w_positive(qs):
    """A tempting repair: make every w ≥ 0 first. Wrong near a half turn, where w ≈ 0."""
    qs = np.asarray(qs, dtype=float)
    qs = np.where(qs[:, :1] < 0, -qs, qs)
    total = np.sum(qs, axis=0)
    return total / np.linalg.norm(total)


def average_aligned(qs):
    """The repair: flip each quaternion to the side of the first (q · q₀ ≥ 0), then average."""
    qs = np.asarray(qs, dtype=float)
    signs = np.where(qs @ qs[0] < 0, -1.0, 1.0)
    total = np.sum(signs[:, None] * qs, axis=0)
    return total / np.linalg.norm(total)


def _aligned_sum(qs):
    """The aligned sum without the normalisation: a slip."""
    qs = np.asarray(qs, dtype=float)
    return np.sum(np.where((qs @ qs[0] < 0)[:, None], -qs, qs), axis=0)


def _aligned_component_mean(qs):
    """The aligned components averaged (divided by n), not normalised: a slip."""
    return _aligned_sum(qs) / len(qs)


def _absolute_components(qs):
    """Every component made positive: not a sign of the quaternion, a change of the rotation."""
    total = np.sum(np.abs(np.asarray(qs, dtype=float)), axis=0)
    return total / np.linalg.norm(total)


def _first_element(qs):
    """Not an average at all: the first quaternion."""
    return np.asarray(qs, dtype=float)[0]


def _middle_element(qs):
    """Not an average at all: the middle quaternion, right on any set symmetric about its middle."""
    return np.asarray(qs, dtype=float)[len(qs) // 2]


def _identity_whatever_the_set(qs):
    """A constant: the identity, whatever the set."""
    return rotation.IDENTITY


def _scipy_mean(qs):
    """SciPy's ``Rotation.mean``: Markley's mean again."""
    return Rotation.from_quat(qs, scalar_first=True).mean().as_quat(scalar_first=True)


#: The turns about z (degrees) of the one set that is not symmetric about its middle: there the
#: component mean (38.2°), Markley's chordal mean (30°) and the geodesic mean (40°) all differ.
UNEVEN_TURNS_DEGREES = (0.0, 0.0, 120.0)


def average_cases():
    """Sets on which a repaired average must give the sign-aligned component mean.

    All but the last lie symmetrically about their middle rotation along one axis, so that
    there the component mean, Markley's mean and the geodesic mean agree, and the bug alone
    decides. The last, turns by 0°, 0° and 120° about z, tells the means apart (and the
    middle element from an average): the exercise repairs the component mean, it does not
    swap it for another mean.
    """
    about_z = turn(Z, np.array([10.0, 20.0, 30.0]))
    axis = np.array([1.0, 2.0, 3.0])
    about_axis = turn(axis, np.array([40.0, 50.0, 60.0]))
    near_half = turn(Z, np.array([170.0, 180.0, 190.0]))
    q = turn(axis, 70.0)
    return [
        ("signs that agree", (about_z,)),
        ("one sign flipped", (about_z * np.array([1.0, 1.0, -1.0])[:, None],)),
        ("the first with w < 0", (about_axis * np.array([-1.0, 1.0, 1.0])[:, None],)),
        ("q and −q", (np.array([q, -q]),)),
        ("turns near a half turn", (near_half,)),
        ("turns by 0°, 0° and 120° about z", (turn(Z, np.array(UNEVEN_TURNS_DEGREES)),)),
    ]


#: What the learner's average may not call: it would swap the component mean for another mean.
FORBIDDEN_MEANS = "statistics.markley_mean, statistics.geodesic_mean or SciPy's Rotation.mean"
#: What the learner's code may not read, by name (SciPy's ``Rotation.mean`` is refused by what it returns:
#: its name, ``mean``, is also numpy's): the other means, and the checker's own answer.
_AVERAGE_READERS = {"markley_mean": markley_mean, "geodesic_mean": geodesic_mean, "average_aligned": average_aligned}


def _means_read(function):
    """Which of the other means (and the checker's answer) the learner's ``function`` reads: read with
    ``exercise.calls``, never run (a mean of the learner's own by that name is theirs, read in turn).

    Markley's or the geodesic mean handed in itself is named by what the checker's run returns.
    """
    if function is markley_mean or function is geodesic_mean:
        return set()
    return calls(function, _AVERAGE_READERS, library_only=True)


def check_average(function):
    """Debug: the learner's repaired average of rotations, run on the cases that expose the bug.

    Its code is read first: an average that calls Markley's or the geodesic mean, or the checker's
    own ``average_aligned``, is not a repair of the component mean.
    """
    if callable(function):
        used = _means_read(function)
        if "average_aligned" in used:
            return say(False, "your function calls rotations_in_practice.average_aligned, the checker's own answer: "
                              "repair the two lines of average_rotations instead (what must happen to a quaternion before it is added?).")
        if used:
            return say(False, f"your function calls {' and '.join(sorted(used))}, which computes another mean: the exercise repairs the "
                              "component mean, which keeps adding the quaternions. Align their signs first.")
        own = _course_own(function, [buggy_average, _average_with_w_positive, _aligned_sum, _aligned_component_mean,
                                     _absolute_components, _middle_element, _first_element, _identity_whatever_the_set, _scipy_mean])
        if own:
            return say(False, own)
    return check_function(
        function,
        average_aligned,
        average_cases(),
        [(buggy_average, "q and −q are one rotation, yet a flipped sign pulls the sum elsewhere, even when it does not cancel "
                         "to zero: flip each quaternion to agree in sign with the first (q · q₀ ≥ 0) before adding."),
         (_average_with_w_positive, "making every w ≥ 0 splits rotations near a half turn (w ≈ 0) onto opposite sides: align each with the first, q · q₀ ≥ 0, instead."),
         (_aligned_sum, "the signs are right, but the sum is not a unit quaternion: divide it by its length, as the original did."),
         (_aligned_component_mean, "the signs are right, but dividing by n does not make a unit quaternion: divide by the length of the sum."),
         (_absolute_components, "that makes every component positive, which changes the rotations themselves ((cos 95°, 0, 0, sin 95°) "
                                "becomes a turn by 170°, not 190°): only the whole quaternion may change sign, q → −q."),
         (_middle_element, "that returns one of the quaternions, the middle one, which is right only on sets symmetric about their middle: "
                           "add the sign-aligned quaternions instead."),
         (_first_element, "that returns one of the quaternions, the first one: an average adds them all, sign-aligned."),
         (_identity_whatever_the_set, "it returns the same rotation whatever qs holds: an average must depend on the quaternions averaged."),
         (markley_mean, "that is Markley's chordal mean, 30° here (SciPy's Rotation.mean too); the exercise repairs the "
                        f"component mean, which keeps adding the quaternions, without {FORBIDDEN_MEANS}: align their signs first."),
         (geodesic_mean, "that is the geodesic mean, 40° here; the exercise repairs the component mean, which keeps adding "
                         "the quaternions: align their signs first.")],
        as_rotation=True,
        what="your average",
    )


#: The library calls that hand Exercise 5's turn over: quatedu's shortest arc and SciPy's ``Rotation.align_vectors``.
SHORTEST_ARC_SHORTCUTS = {"shortest_arc": (shortest_arc,), "align_vectors": ()}

#: Exercise 5's vectors: a general unit vector and its partners, 64° and 119° from it.
GENERAL_U = np.array([2.0, 3.0, 6.0]) / 7
_TILTED_U, _TILTED_V = np.array([1.0, 2.0, 2.0]) / 3, np.array([2.0, -1.0, 2.0]) / 3
_OBTUSE_V = np.array([-6.0, 2.0, -3.0]) / 7

#: The cases of Exercise 5: the question (+z to +x), a pair at a general angle, a pair more than 90° apart
#: (u·v < 0), u = v (no turn), and the exact antipodes v = −u, where (1 + u·v, u × v) is (0, 0) and any half
#: turn about an axis perpendicular to u is shortest: along each coordinate axis (u × e for a fixed e is zero
#: for one of them), and along a general u, where 1 + u·v may round to 10⁻¹⁶ rather than 0.
SHORTEST_ARC_CASES = [
    ("+z to +x (the question)", (Z, X)),
    ("(1, 2, 2)/3 to (2, −1, 2)/3 (64° apart)", (_TILTED_U, _TILTED_V)),
    ("(2, 3, 6)/7 to (−6, 2, −3)/7 (119° apart)", (GENERAL_U, _OBTUSE_V)),
    ("u = v = (2, 3, 6)/7 (no turn)", (GENERAL_U, GENERAL_U)),
    ("+x to −x (opposite)", (X, -X)),
    ("+y to −y (opposite)", (Y, -Y)),
    ("+z to −z (opposite)", (Z, -Z)),
    ("(2, 3, 6)/7 to its opposite", (GENERAL_U, -GENERAL_U)),
]


def _opposite(u, v):
    return bool(np.array_equal(np.asarray(v, float), -np.asarray(u, float)))


def _same(u, v):
    return bool(np.array_equal(np.asarray(v, float), np.asarray(u, float)))


def _as_turned(u, v, angle_of=lambda theta: theta, axis_sign=1.0):
    """A turn about ±u × v by ``angle_of(θ)``, θ the angle between u and v: the reference with one slip.

    Where u × v is zero (u = ±v) it is the reference, so that the slip is named where it shows."""
    u, v = np.asarray(u, float), np.asarray(v, float)
    axis = np.cross(u, v)
    if not np.any(axis):
        return shortest_arc(u, v)
    theta = np.arctan2(np.linalg.norm(axis), u @ v)
    return rotation.from_axis_angle(axis_sign * axis, angle_of(theta))


def _unnormalised(u, v, divided_by=1.0):
    u, v = np.asarray(u, float), np.asarray(v, float)
    return np.concatenate([[1 + u @ v], np.cross(u, v)]) / divided_by


def _whole_angle(u, v):
    """(u·v, u × v) = (cos θ, sin θ n̂) = v u*: the turn from u to v taken twice."""
    u, v = np.asarray(u, float), np.asarray(v, float)
    return np.concatenate([[u @ v], np.cross(u, v)])


def _at(where, value):
    """A slip at one singular case only (``where(u, v)``), where it returns ``value(u)``; right elsewhere."""
    return lambda u, v: value(np.asarray(u, float)) if where(u, v) else shortest_arc(u, v)


#: What a learner's answer at v = −u is read as, when it is not a unit half turn about an axis perpendicular to u:
#: each reading's stand-in value, which the slip of that name returns there (so that ``check_function`` names it).
_OPPOSITE_READINGS = {
    "nan": lambda u: np.full(4, np.nan),
    "zero": lambda u: np.zeros(4),
    "identity": lambda u: rotation.IDENTITY,
    "about u": lambda u: np.concatenate([[0.0], u]),
    "not unit": lambda u: 2 * shortest_arc(u, -u),
    "misses": lambda u: 3 * shortest_arc(u, -u),
}

_TRY_A_PERPENDICULAR = ("Any half turn (0, n̂) about a unit axis n̂ perpendicular to u takes u to −u by π, the shortest there is: "
                        "find one such n̂ (u × e for an axis e not along u).")


def _read_at_opposite(got, u):
    """Which of ``_OPPOSITE_READINGS`` a learner's answer ``got`` at v = −u is, or "right"."""
    if got is None or np.isnan(got).any():
        return "nan"
    length = np.linalg.norm(got)
    if length < TOLERANCE:
        return "zero"
    if close(got, rotation.IDENTITY, as_rotation=True):
        return "identity"
    if close(got, np.concatenate([[0.0], u]), as_rotation=True):
        return "about u"
    half_turn_perpendicular = abs(got[0]) <= TOLERANCE * length and abs(got[1:] @ u) <= TOLERANCE * length
    if half_turn_perpendicular:
        return "right" if abs(length - 1) <= TOLERANCE else "not unit"
    return "misses"


SHORTEST_ARC_MISTAKES = [
    (_at(_opposite, _OPPOSITE_READINGS["nan"]),
     "there (1 + u·v, u × v) is (0, 0), and your function gives NaN or raises an error: normalising it is 0/0. " + _TRY_A_PERPENDICULAR),
    (_at(_opposite, _OPPOSITE_READINGS["zero"]),
     "that is the zero quaternion, which is no rotation: there (1 + u·v, u × v) is (0, 0). " + _TRY_A_PERPENDICULAR),
    (_at(_opposite, _OPPOSITE_READINGS["identity"]),
     "that is the identity, which leaves u at u: there 1 + u·v and u × v are both 0 up to rounding, and normalising "
     "what rounding leaves gives no turn: test for v = −u with a tolerance. " + _TRY_A_PERPENDICULAR),
    (_at(_opposite, _OPPOSITE_READINGS["about u"]),
     "that is the half turn about u itself, which leaves u where it is: the axis must be perpendicular to u."),
    (_at(_opposite, _OPPOSITE_READINGS["not unit"]),
     "that is a half turn about an axis perpendicular to u, but not a unit quaternion: divide the axis by its length."),
    (_at(_opposite, _OPPOSITE_READINGS["misses"]),
     "that does not take u to −u. " + _TRY_A_PERPENDICULAR),
    (_at(_same, lambda u: np.full(4, np.nan)),
     "with no turn needed your function gives NaN or fails: u × v = 0 has no direction, but (1 + u·v, u × v) = (2, 0) needs none. "
     "Normalise the quaternion, not the axis."),
    (lambda u, v: rotation.IDENTITY, "that is the identity, no turn at all: it leaves u at u. Turn about u × v by the angle between them."),
    (lambda u, v: _as_turned(u, v, axis_sign=-1.0),
     "that turns about v × u, the other way: it takes v to u. The axis is u × v, in that order."),
    (_unnormalised, "that is (1 + u·v, u × v) before normalising: divide it by its length."),
    (lambda u, v: _unnormalised(u, v, 2.0),
     "that is (1 + u·v, u × v) divided by 2, which is not a unit quaternion (for +z to +x its length is 1/√2): divide by its own length."),
    (_whole_angle, "that is (u·v, u × v) = (cos θ, sin θ n̂), a turn by 2θ: the quaternion holds half the angle, (cos(θ/2), sin(θ/2) n̂), "
                   "and 1 + u·v in place of u·v halves it."),
    (lambda u, v: _as_turned(u, v, lambda theta: theta / 2),
     "that turns by θ/2, half the angle: from_axis_angle takes the whole angle θ and halves it itself."),
    (lambda u, v: np.roll(shortest_arc(u, v), -1),
     "read scalar first, (w, x, y, z), that is another rotation (for +z to +x the half turn about the bisector (x + z)/√2, "
     "which takes z to x too, but by 180°). If you wrote (x, y, z, w), put w first."),
    (lambda u, v: _as_turned(u, v, np.degrees), "that is a turn by θ in degrees, read as radians: from_axis_angle takes radians."),
    (lambda u, v: _as_turned(u, v, np.radians),
     "that turns by np.radians(θ), a tiny turn: θ is already in radians, and from_axis_angle takes radians."),
    (lambda u, v: _as_turned(u, v, lambda theta: np.arcsin(np.sin(theta))),
     "that takes θ = arcsin|u × v|, which is at most 90°: past a quarter turn (u·v < 0) the angle is arccos(u·v), "
     "or atan2(|u × v|, u·v)."),
]


def check_shortest_arc_by_hand(function):
    """Exercise 5: ``shortest_arc_5(u, v)``, the unit quaternion of the shortest turn taking unit u to unit v.

    The code is read before it runs: ``directions.shortest_arc`` and SciPy's ``align_vectors``
    hand the turn over. At v = −u every half turn about an axis perpendicular to u is right,
    not only the library's choice; NaN, zero, the identity or an error there is named.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function, [slip for slip, _ in SHORTEST_ARC_MISTAKES]) if callable(function) else None
    if own:
        return say(False, own)
    if callable(function) and getattr(function, "__module__", None) != __name__:  # the slips above are not answers
        refusal = _library_read(function, SHORTEST_ARC_SHORTCUTS,
                                "the exercise asks for the turn from (1 + u·v, u × v), with v = −u handled yourself.")
        if refusal:
            return say(False, refusal)

        def answered(u, v):
            """The learner's answer, on copies of u and v; at v = −u a right half turn is read as the library's, a slip as its stand-in."""
            singular = _opposite(u, v) or _same(u, v)
            try:
                with np.errstate(all="ignore"):
                    output = function(np.array(u), np.array(v))
            except Exception:  # noqa: BLE001  (the learner's code: at u = ±v the failure is that case's slip)
                if not singular:
                    raise
                return np.full(4, np.nan)
            if output is None or not singular:
                return output
            got = as_array(output, (4,))
            if got is None:
                return output
            if _same(u, v):
                return np.full(4, np.nan) if np.isnan(got).any() else output
            reading = _read_at_opposite(got, np.asarray(u, float))
            return shortest_arc(u, v) if reading == "right" else _OPPOSITE_READINGS[reading](np.asarray(u, float))

        if reads_no_input(lambda u, v: function(np.array(u), np.array(v)), SHORTEST_ARC_CASES):
            return say(False, "your function gives the same quaternion for every u and v: it reads no input "
                              "(one quaternion fits one pair of directions only).")
    else:
        answered = function
    return check_function(answered, shortest_arc, SHORTEST_ARC_CASES, SHORTEST_ARC_MISTAKES, as_rotation=True,
                          what="shortest_arc_5")


DEMOS = {
    "twist_limit": Demo(draw_twist_limit, _twist_limit_controls, twist_limit_picture, moving=("yaw", "pitch", "roll")),
    "shortest_arc": Demo(draw_shortest_arc, _shortest_arc_controls, shortest_arc_picture, moving=("azimuth", "elevation")),
}


def twist_limit_demo():
    """Request an attitude with yaw, pitch and roll; the joint limits its twist about the nose."""
    return DEMOS["twist_limit"].widget()


def shortest_arc_demo():
    """Drag a target direction; the shortest turn takes the nose to it."""
    return DEMOS["shortest_arc"].widget()
