"""Chapter 14, dual quaternions: the twisting arm skinned two ways, the screw path, and the checkers."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .. import algebra, dual_quaternion, interpolate, rotation, skinning
from .demo import Demo, moves, panels, slider
from .exercise import (
    X,
    Z,
    as_array,
    calls,
    check,
    check_choice,
    check_expression,
    check_function,
    close,
    say,
    turn,
)
from .kit import LETTER_F, bare_3d, presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)

# --- the arm ---------------------------------------------------------------------------------

#: A light mesh for the demo: an odd number of rings puts one at the joint, x = 1.
DEMO_RINGS, DEMO_SEGMENTS = 13, 16
#: The blend zone around the joint (x from 0.5 to 1.5): wide enough to see the wrapper's neck.
BLEND_WIDTH = 1.0
ARM_POINTS, _ARM_TRIANGLES = skinning.cylinder_mesh(rings=DEMO_RINGS, segments=DEMO_SEGMENTS)
ARM_WEIGHTS = skinning.joint_weights(ARM_POINTS, width=BLEND_WIDTH)
# quads ring by ring: half as many polygons as the triangles, the same surface
_here = np.arange(DEMO_RINGS - 1)[:, None] * DEMO_SEGMENTS + np.arange(DEMO_SEGMENTS)
_next = np.arange(DEMO_RINGS - 1)[:, None] * DEMO_SEGMENTS + (np.arange(DEMO_SEGMENTS) + 1) % DEMO_SEGMENTS
ARM_QUADS = np.stack([_here, _next, _next + DEMO_SEGMENTS, _here + DEMO_SEGMENTS], -1).reshape(-1, 4)
# stripes along the arm (two segments wide), so that a twist shows as a spiral
_STRIPE = (np.arange(DEMO_SEGMENTS) // 2 % 2)[None, :].repeat(DEMO_RINGS - 1, 0).ravel()
_FOREARM_SHARE = ARM_WEIGHTS[:, 1][ARM_QUADS].mean(axis=1)
BONE_COLOURS = ("tab:blue", "tab:orange")
JOINT_COLOUR = "tab:red"


def skinned_arm(twist_degrees):
    """The demo arm's vertices with the forearm twisted by ``twist_degrees``: (LBS, DQS), each (n, 3)."""
    matrices, dqs = skinning.twisted_bones(np.deg2rad(twist_degrees))
    return (
        skinning.linear_blend_skinning(ARM_POINTS, ARM_WEIGHTS, matrices),
        skinning.dual_quaternion_skinning(ARM_POINTS, ARM_WEIGHTS, dqs),
    )


def joint_radius_kept(deformed):
    """The mean radius of the joint ring (x = 1) after skinning, over its radius before."""
    at = skinning.JOINT_X
    return float(skinning.cross_section_radius(deformed, ARM_POINTS, at) / skinning.cross_section_radius(ARM_POINTS, ARM_POINTS, at))


def _face_colours():
    from matplotlib.colors import to_rgb

    upper, fore = (np.array(to_rgb(c)) for c in BONE_COLOURS)
    base = (1 - _FOREARM_SHARE)[:, None] * upper + _FOREARM_SHARE[:, None] * fore
    light = np.where(_STRIPE[:, None] == 1, 0.55 + 0.45 * base, base)  # pale stripes
    return np.clip(light, 0, 1)


_FACE_COLOURS = _face_colours()
_JOINT_RING = np.flatnonzero(np.isclose(ARM_POINTS[:, 0], skinning.JOINT_X))


#: The view of the arm: from this elevation and azimuth (degrees), as matplotlib's 3-D axes name them.
VIEW_ELEVATION, VIEW_AZIMUTH = 20.0, -60.0


def _view(elevation=VIEW_ELEVATION, azimuth=VIEW_AZIMUTH):
    e, a = np.deg2rad([elevation, azimuth])
    towards_eye = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    right = np.array([-np.sin(a), np.cos(a), 0.0])
    return right, np.cross(towards_eye, right), towards_eye


def _skin_on_screen(vertices, view):
    """The skin's quads projected by hand, far first, their colours in that order, and the joint ring's points."""
    right, up, towards_eye = view
    screen = np.stack([vertices @ right, vertices @ up], -1)
    order = np.argsort((vertices @ towards_eye)[ARM_QUADS].mean(axis=1))  # far first
    return screen[ARM_QUADS[order]], _FACE_COLOURS[order], screen[np.r_[_JOINT_RING, _JOINT_RING[:1]]]


def _draw_skin(ax, vertices, view):
    """The skin as flat quads, projected by hand and drawn far to near (a painter's 3-D view on 2-D axes:
    a 3-D axes costs more to build than the whole arm to draw), with the joint ring on top. Returns the
    skin and the ring, which ``_move_skin`` moves."""
    from matplotlib.collections import PolyCollection

    quads, colours, ring = _skin_on_screen(vertices, view)
    skin = ax.add_collection(PolyCollection(quads, facecolors=colours, edgecolors="0.3", linewidths=0.3))
    (ring_line,) = ax.plot(*ring.T, color=JOINT_COLOUR, lw=2.5, marker="o", markersize=3.5)  # on top of the skin; the dots still show when the ring collapses
    return skin, ring_line


def _move_skin(drawn, vertices, view):
    """Move the skin and the ring ``_draw_skin`` drew to ``vertices``, the quads again far to near."""
    skin, ring_line = drawn
    quads, colours, ring = _skin_on_screen(vertices, view)
    skin.set_verts(quads)
    skin.set_facecolor(colours)
    ring_line.set_data(*ring.T)


def _arm_picture(ax):
    """The straight arm's skin in the chapter's view, framed on the arm at rest; returns what ``_move_skin`` moves."""
    right, up, _ = _view()
    drawn = _draw_skin(ax, ARM_POINTS, _view())
    frame = np.array([[0, y, z] for y in (-1, 1) for z in (-1, 1)] + [[2, y, z] for y in (-1, 1) for z in (-1, 1)]) * [1, 0.3, 0.3]
    corners = np.stack([frame @ right, frame @ up], -1)
    ax.set(xlim=(corners[:, 0].min(), corners[:, 0].max()), ylim=(corners[:, 1].min(), corners[:, 1].max()), aspect="equal")
    ax.set_axis_off()
    return drawn


_LEGEND = [
    Patch(facecolor=BONE_COLOURS[0], label="upper arm (bone 0)"),
    Patch(facecolor=BONE_COLOURS[1], label="forearm (bone 1)"),
    Line2D([], [], color=JOINT_COLOUR, lw=2.5, marker="o", markersize=3.5, label="joint ring, x = 1 (weights ½, ½)"),
]


def _skinning_into(fig, axes):
    """The two arms, their frames and the legend drawn into ``fig``'s two ``axes``; returns
    ``show(twist_degrees)``, which twists both skins and states each joint's radius in its title."""
    arms = [_arm_picture(ax) for ax in axes]
    titles = [ax.title for ax in axes]
    for drawn, title in zip(arms, titles):
        moves(*drawn, title)
    for legend in list(fig.legends):  # a redraw's figure keeps the last call's legend
        legend.remove()
    fig.legend(handles=_LEGEND, loc="lower center", ncol=3, fontsize=10)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.12, top=0.85, wspace=0.05)

    def show(twist_degrees):
        for drawn, title, vertices, name in zip(arms, titles, skinned_arm(twist_degrees), ("linear blend (LBS)", "dual quaternion (DQS)")):
            _move_skin(drawn, vertices, _view())
            title.set_text(f"{name}, twist {twist_degrees:.0f}°\njoint keeps {joint_radius_kept(vertices):.0%} of its radius")
        return fig

    return show


def draw_skinning(twist_degrees, figure=None):
    """The two-bone arm with its forearm twisted, skinned by LBS (left) and by DQS (right).

    Stripes run along the untwisted arm, so the twist shows as a spiral; the red line is
    the joint ring, where both bones weigh ½. LBS pinches it to |cos(φ/2)| of its radius
    (the candy wrapper); DQS keeps it.
    """
    return skinning_picture(figure)(twist_degrees)


def skinning_picture(figure=None):
    """``draw_skinning``'s two panels, frames and legend, drawn once; returns ``show(twist_degrees)``,
    which twists both skins, sets the titles, and returns the figure."""
    fig, axes = panels(figure, (9, 3.2), None, None)
    return _skinning_into(fig, axes)


def animate_twist(largest_degrees=180, frames=7):
    """The arm twisting from 0 to ``largest_degrees``, LBS beside DQS: plays without a kernel."""
    from matplotlib.animation import FuncAnimation

    fig = plt.figure(figsize=(9, 3.3))
    show = _skinning_into(fig, fig.subplots(1, 2))

    def frame(n):
        show(largest_degrees * n / (frames - 1))

    animation = FuncAnimation(fig, frame, frames=frames, interval=400)
    plt.close(fig)  # shown through the animation only
    return animation


def _skinning_controls():
    return {"twist_degrees": slider(150.0, 0.0, 360.0, 5.0, "twist (°)")}


# --- the bent elbow ---------------------------------------------------------------------------

#: The bend of the elbow figure, about the vertical (z) hinge through the joint (1, 0, 0).
BEND_DEGREES = 90


def blend_apart(points, weights, dqs):
    r"""Blend the turn and the shift apart: :math:`p' = R(\bar q)\,p + \sum_i w_i t_i`.

    :math:`\bar q` is the nlerp of the bones' rotations (each put on the heaviest bone's
    side first), and the shifts :math:`t_i` are averaged as vectors. It is what one might
    write before meeting dual quaternions; the chapter shows where it goes wrong.
    """
    turns, shifts = dual_quaternion.to_rotation_translation(dqs)
    heaviest = turns[np.argmax(weights, axis=-1)]
    signs = np.where(heaviest @ turns.T < 0, -1.0, 1.0)
    turn = algebra.normalize((weights * signs) @ turns)
    return rotation.rotate(turn, points) + weights @ shifts


def bent_skin(points, weights, bend_degrees):
    """Any mesh of the arm, bent at the elbow by ``bend_degrees``: (LBS, DQS, turn and shift blended apart), each (n, 3)."""
    matrices, dqs = skinning.bent_bones(np.deg2rad(bend_degrees))
    return (
        skinning.linear_blend_skinning(points, weights, matrices),
        skinning.dual_quaternion_skinning(points, weights, dqs),
        blend_apart(points, weights, dqs),
    )


def bent_arm(bend_degrees):
    """The demo arm bent at the elbow by ``bend_degrees``: (LBS, DQS, turn and shift blended apart), each (n, 3)."""
    return bent_skin(ARM_POINTS, ARM_WEIGHTS, bend_degrees)


def bone_segments(bend_degrees):
    """The two bones' axes, bent by ``bend_degrees``: (upper arm (2, 3), forearm (2, 3))."""
    joint = np.array([skinning.JOINT_X, 0.0, 0.0])
    hand = joint + rotation.rotate(rotation.from_axis_angle(Z, np.deg2rad(bend_degrees)), [skinning.ARM_LENGTH - skinning.JOINT_X, 0, 0])
    return np.stack([np.zeros(3), joint]), np.stack([joint, hand])


def _distance_to_segment(points, segment):
    start, end = segment
    along = np.clip((points - start) @ (end - start) / np.dot(end - start, end - start), 0, 1)
    return np.linalg.norm(points - (start + along[:, None] * (end - start)), axis=-1)


def distance_outside_bones(arm, bend_degrees):
    """Each vertex's distance from the nearer bone's axis, less the arm's radius.

    0 where the skin lies on the rigid tube of a bone, above 0 where it bulges out of both
    tubes, below 0 where it caves in towards the bones.
    """
    upper, fore = bone_segments(bend_degrees)
    return np.minimum(_distance_to_segment(arm, upper), _distance_to_segment(arm, fore)) - skinning.ARM_RADIUS


_TOP_VIEW = _view(elevation=90.0, azimuth=-90.0)  # looking down the hinge: x to the right, y up


def draw_bent_arm(bend_degrees=BEND_DEGREES):
    """The elbow bent by ``bend_degrees`` about the vertical hinge through the joint, seen from above:
    LBS, DQS, and the turn and the shift blended apart, over the outline of the bones' tubes (dashed).
    Each panel names how far its skin bulges out of the tubes and caves in, and where its joint ring's centre went."""
    arms = bent_arm(bend_degrees)
    titles = ("linear blend (LBS)", "dual quaternion (DQS)", "turn and shift blended apart")
    upper, fore = bone_segments(bend_degrees)
    joint = upper[1]
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.9))
    reach = np.concatenate(arms)
    low, high = reach[:, :2].min(axis=0) - 0.1, reach[:, :2].max(axis=0) + 0.1
    # the bones' tubes seen from above: where the distance from the nearer bone's axis, in the plane z = 0, is the radius
    grid_x, grid_y = np.meshgrid(np.linspace(low[0], high[0], 400), np.linspace(low[1], high[1], 400))
    plane = np.stack([grid_x, grid_y, np.zeros_like(grid_x)], -1).reshape(-1, 3)
    tubes = distance_outside_bones(plane, bend_degrees).reshape(grid_x.shape)
    along_forearm = (plane - joint) @ (fore[1] - joint) / np.linalg.norm(fore[1] - joint)
    beyond_the_ends = (plane[:, 0] < 0) | (along_forearm > skinning.ARM_LENGTH - skinning.JOINT_X)  # the skin ends flat there
    tubes[beyond_the_ends.reshape(grid_x.shape)] = np.nan
    for ax, arm, title in zip(axes, arms, titles):
        _draw_skin(ax, arm, _TOP_VIEW)
        ax.contour(grid_x, grid_y, tubes, levels=[0], colors="k", linestyles="--", linewidths=1, zorder=3)
        outside = distance_outside_bones(arm, bend_degrees)
        centre = arm[_JOINT_RING].mean(axis=0)
        ax.plot(*np.r_[upper, fore[1:]][:, :2].T, color="k", lw=1.5, marker="o", markersize=3, zorder=4)
        ax.plot(*joint[:2], "+", color="k", markersize=12, mew=2, zorder=5)
        ax.plot(*centre[:2], "x", color=JOINT_COLOUR, markersize=9, mew=2.5, zorder=6)
        ax.set(xlim=(low[0], high[0]), ylim=(low[1], high[1]), aspect="equal")
        ax.set_title(f"{title}\nout {outside.max():.3f}, in {-outside.min():.3f}; ring centre off by {np.linalg.norm(centre - joint):.3f}", fontsize=10)
        ax.set_axis_off()
    fig.legend(handles=[*_LEGEND,
                        Line2D([], [], color="k", lw=1.5, marker="o", markersize=3, label="the bones' axes"),
                        Line2D([], [], color="k", ls="--", lw=1, label=f"the bones' tubes (radius {skinning.ARM_RADIUS:g})"),
                        Line2D([], [], ls="", marker="+", color="k", markersize=12, mew=2, label="the joint (fixed by both bones)"),
                        Line2D([], [], ls="", marker="x", color=JOINT_COLOUR, markersize=9, mew=2.5, label="the joint ring's centre")],
               loc="lower center", ncol=4, fontsize=9)  # fmt: skip
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.2, top=0.8, wspace=0.05)
    fig.suptitle(f"The elbow bent by {bend_degrees:g}° about the vertical hinge through the joint, seen from above", fontsize=11)
    return fig


# --- the screw path --------------------------------------------------------------------------

#: The example motion of the ScLERP figure: a turn about the vertical line through this point, and a slide up it.
SCREW_POINT, SCREW_ANGLE, SCREW_SLIDE = np.array([1.0, 0.0, 0.0]), np.deg2rad(150), 0.5
_F_OUTLINE = 0.5 * np.c_[LETTER_F[:, 0] - 0.3, np.zeros(len(LETTER_F)), LETTER_F[:, 1]]  # an upright F, its foot near the origin


def screw_example():
    """The end pose of the ScLERP figure: 150° about the vertical line through (1, 0, 0), and 0.5 up it."""
    axis = np.array([0.0, 0.0, 1.0])
    return dual_quaternion.from_screw_parameters(axis, np.cross(SCREW_POINT, axis), SCREW_ANGLE, SCREW_SLIDE)


def screw_paths(end, times):
    """The poses from the identity to ``end`` at ``times``: (by ScLERP, by slerp of q and lerp of t), each (n, 8)."""
    start = np.broadcast_to(dual_quaternion.IDENTITY, (len(times), 8))
    by_screw = dual_quaternion.sclerp(start, end, times)
    q, t = dual_quaternion.to_rotation_translation(end)
    turns = interpolate.slerp(rotation.IDENTITY, q, times)
    by_parts = dual_quaternion.from_rotation_translation(turns, times[:, None] * t)
    return by_screw, by_parts


def draw_screw_paths(steps=6):
    """A letter F moved from the identity to ``screw_example()``: by ScLERP (left), by slerp + lerp (right).

    Both turn the F alike at every time; ScLERP carries the F's origin on a helix about the
    screw axis (dashed), slerp + lerp on a straight line.
    """
    times = np.linspace(0, 1, steps)
    fine = np.linspace(0, 1, 61)
    end = screw_example()
    fig = plt.figure(figsize=(10, 3.8))
    titles = ("ScLERP: one screw motion", "slerp the turn, lerp the shift")
    everything = dual_quaternion.transform_point(np.concatenate(screw_paths(end, fine))[:, None], _F_OUTLINE).reshape(-1, 3)
    low, high = everything.min(axis=0) - 0.05, everything.max(axis=0) + 0.05
    low[2], high[2] = min(low[2], -0.2), max(high[2], SCREW_SLIDE + 0.3)
    for n, (poses, path, title) in enumerate(zip(screw_paths(end, times), screw_paths(end, fine), titles)):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d")
        for k, pose in enumerate(poses):
            outline = dual_quaternion.transform_point(pose, _F_OUTLINE)
            ax.plot(*outline.T, color=plt.cm.viridis(k / (steps - 1)), lw=2)
        origins = dual_quaternion.transform_point(path, np.zeros(3))
        ax.plot(*origins.T, color="k", lw=1.5)
        ax.plot(*np.transpose([SCREW_POINT - [0, 0, 0.2], SCREW_POINT + [0, 0, SCREW_SLIDE + 0.3]]), "--", color="tab:red", lw=1.5)
        ax.set(xlim=(low[0], high[0]), ylim=(low[1], high[1]), zlim=(low[2], high[2]), title=title)
        ax.set_box_aspect(high - low, zoom=1.25)  # equal scales: the helix keeps its shape
        ax.set_axis_off()
        ax.view_init(elev=30, azim=-65)
    fig.legend(handles=[Line2D([], [], color=plt.cm.viridis(0.0), lw=2, label="the F at t = 0 (dark) … 1 (yellow)"),
                        Line2D([], [], color="k", lw=1.5, label="path of the F's origin"),
                        Line2D([], [], color="tab:red", ls="--", lw=1.5, label="screw axis")],
               loc="lower center", ncol=3, fontsize=10)  # fmt: skip
    fig.subplots_adjust(left=0, right=1, bottom=0.08, top=0.93, wspace=0)
    return fig


# --- exercises --------------------------------------------------------------------------------

#: The motion of exercise 1: a shift by (2, 0, 1) first, then a quarter turn about z. The shift has a part along
#: the turn's axis: for a shift across the axis alone, q t = t q*, and that slip would pass.
QUARTER_TURN_Z, SHIFT_X = turn(Z, 90), np.array([2.0, 0.0, 1.0])


def _scipy_order(sigma):
    return np.r_[sigma[1:4], sigma[0], sigma[5:8], sigma[4]]


def check_shift_then_turn(answer):
    """The dual quaternion (8 numbers, quatedu's order) of: shift by (2, 0, 1), then turn 90° about z."""
    pure = np.r_[0.0, SHIFT_X]
    in_radians, whole_angle = turn(Z, np.rad2deg(90)), turn(Z, 180)  # from_axis_angle(z, 90): 90 rad
    right = np.r_[QUARTER_TURN_Z, 0.5 * algebra.multiply(QUARTER_TURN_Z, pure)]  # σ_turn σ_shift: the shift acts first
    given = as_array(answer, (8,)) if answer is not Ellipsis else None
    if given is not None and close(given, -right, False) and not close(given, right, False):
        return say(True, "right (−σ is the same motion as σ: both parts change sign).")
    turn_first = dual_quaternion.from_rotation_translation(QUARTER_TURN_Z, SHIFT_X)
    return check(
        answer,
        right,
        [(turn_first, "that is d = ½ t q: it turns first and then shifts (it is from_rotation_translation(q, t), whose t is added after the turn). "
                      "A shift that acts first is carried round by the turn: multiply the shift's σ on the right."),
         (np.r_[QUARTER_TURN_Z, algebra.multiply(QUARTER_TURN_Z, pure)], "that is d = q t: the dual part needs the half, d = ½ q t (the sandwich applies it twice)."),
         (np.r_[QUARTER_TURN_Z, np.zeros(4)], "that has no dual part: it is the turn alone. The shift lives in the dual part, d = ½ (…)."),
         (np.r_[1.0, 0, 0, 0, 0.5 * pure], "that is the shift alone, 1 + ε ½ t: the turn belongs in the real part, and then in the product."),
         (np.r_[QUARTER_TURN_Z, 0.5 * algebra.multiply(QUARTER_TURN_Z, -pure)], "that shifts by −t: the dual part has the wrong sign (d = ½ q t, with t as it is given)."),
         (np.r_[QUARTER_TURN_Z, 0.5 * algebra.multiply(pure, algebra.conjugate(QUARTER_TURN_Z))], "that is d = ½ t q*: no conjugate belongs in d (the conjugate σ̄ comes in only when σ moves a point)."),
         (np.r_[QUARTER_TURN_Z, 0.5 * algebra.multiply(algebra.conjugate(QUARTER_TURN_Z), pure)], "that is d = ½ q* t: no conjugate belongs in d (the conjugate σ̄ comes in only when σ moves a point)."),
         (np.r_[QUARTER_TURN_Z, 0.5 * algebra.multiply(QUARTER_TURN_Z, np.r_[SHIFT_X, 0.0])], "that puts the shift's 2 in the scalar slot: t as a quaternion is pure, (0, t_x, t_y, t_z)."),
         (np.r_[in_radians, 0.5 * algebra.multiply(in_radians, pure)], "that turn is by 90 radians: from_axis_angle takes radians (np.pi / 2)."),
         (np.r_[whole_angle, 0.5 * algebra.multiply(whole_angle, pure)], "that is a half turn: the quaternion of a 90° turn holds cos 45° and sin 45°, the half angle."),
         (_scipy_order(right), "that is SciPy's default order, each part scalar last: quatedu puts each scalar first (SciPy's scalar_first=True).")],
        as_rotation=True,
        what="σ",
    )  # fmt: skip


#: A motion given as 8 numbers, printed in exercise 2: which shift does it hold?
MYSTERY_TURN, MYSTERY_SHIFT = turn(X, 90), np.array([1.0, 2.0, 3.0])
MYSTERY = dual_quaternion.from_rotation_translation(MYSTERY_TURN, MYSTERY_SHIFT)
#: The calls exercise 2 asks the learner to do without: each reads t off σ for them. (``to_matrix`` is
#: the dual quaternion's only: quaternion-level ``qe.to_matrix(r)`` turns, and is the learner's to use.)
SHIFT_READERS = {"to_rotation_translation", "transform_point", "RigidTransform", "from_dual_quat", "screw_parameters"}
#: transform_point's own pieces (``dq.transform_point??`` shows ``multiply(multiply(dq, point), combined_conjugate(dq))``):
#: the sandwich σ σ̄ of the dual quaternion product moves the origin to t, which is transform_point at p = 0 copied out.
SHIFT_SANDWICH = {"combined_conjugate", "dual_conjugate"}
#: What is refused only as the dual quaternion's, since the quaternion's functions go by the same names.
SHIFT_DUAL_ONLY = {"multiply": dual_quaternion.multiply, "to_matrix": dual_quaternion.to_matrix}


def _reaches(function, name, thing):
    """True when the learner's code reads ``name`` as ``thing`` (``dq.multiply``, ``qe.dual_quaternion.to_matrix``,
    a global or an alias bound to it, held as a default, in a closure or a partial), through its own helpers too.

    ``exercise.calls`` reads names, and ``qe.multiply`` and ``dq.multiply`` share one; this follows each read of
    ``name`` to the object it is: a global, or an attribute of a module reached from one.
    """
    import dis
    import functools
    import types

    missing = object()
    if calls(function, {f"{name} as held": (thing,)}):  # the object itself, handed over or held under any name
        return True
    seen, todo = set(), [function]
    while todo:
        current = todo.pop()
        if id(current) in seen:
            continue
        seen.add(id(current))
        if isinstance(current, functools.partial):
            todo += [current.func, *current.args, *current.keywords.values()]
            continue
        code = getattr(current, "__code__", None)
        if code is None:
            continue
        space = getattr(current, "__globals__", {})
        codes = [code]
        while codes:
            code = codes.pop()
            owner = None
            for instruction in dis.get_instructions(code):
                if instruction.opcode not in dis.hasname:
                    owner = None
                    continue
                if instruction.opname in ("LOAD_GLOBAL", "LOAD_NAME"):
                    value = space.get(instruction.argval, missing)
                elif instruction.opname in ("LOAD_ATTR", "LOAD_METHOD") and owner is not None:
                    value = getattr(owner, instruction.argval, missing)
                else:
                    value = missing
                if instruction.argval == name and value is thing:
                    return True
                if callable(value) and getattr(value, "__globals__", None) is space:
                    todo.append(value)  # the learner's own helper: read it too
                owner = value if isinstance(value, types.ModuleType) else None
            codes.extend(constant for constant in code.co_consts if hasattr(constant, "co_names"))
    return False


def shift_of_reference(r, d):
    """t = 2 d r*, its vector part: d = ½ t r, and r r* = 1."""
    return 2 * algebra.multiply(d, algebra.conjugate(r))[1:]


def _shift_cases():
    half_turn = turn([1, 2, 2], 180)  # w = 0
    tilted = turn([1, -1, 2], 130)
    return [
        ("the printed mystery σ", (MYSTERY[:4], MYSTERY[4:])),
        ("a 130° turn, then a shift by (−1, 0.5, 2)", tuple(np.split(dual_quaternion.from_rotation_translation(tilted, [-1, 0.5, 2]), 2))),
        ("a half turn (w = 0), then a shift by (0, 3, −1)", tuple(np.split(dual_quaternion.from_rotation_translation(half_turn, [0, 3, -1]), 2))),
        ("no turn, a shift by (4, 0, 0)", tuple(np.split(dual_quaternion.from_rotation_translation(rotation.IDENTITY, [4, 0, 0]), 2))),
    ]


#: The course's own answer to exercise 2, by name and as the object (handed in as it is, its code names no reader).
SHIFT_READERS_AND_REFERENCE = {**dict.fromkeys(SHIFT_READERS, ()), "shift_of_reference": (shift_of_reference,)}


def _whole_quaternion(function):
    """True when ``shift_of`` gives, on the first case, four numbers whose vector part is t: the pure quaternion (0, t)."""
    r, d = _shift_cases()[0][1]
    try:
        with np.errstate(all="ignore"):
            output = as_array(function(r, d), (4,))
    except Exception:  # noqa: BLE001  (the learner's code: check_function reports it with its case)
        return False
    return output is not None and close(output[1:], shift_of_reference(r, d), as_rotation=False)


def check_shift_of(function):
    """Debug-style: the learner's ``shift_of(r, d)`` returns the shift t of σ = r + εd, written from r and d."""
    if callable(function):
        used = calls(function, SHIFT_READERS_AND_REFERENCE)  # read, never run: aliases, defaults, closures, own helpers
        used |= {name for name, thing in SHIFT_DUAL_ONLY.items() if name == "to_matrix" and _reaches(function, name, thing)}
        if used:
            return say(False, f"that calls {', '.join(sorted(used))}, which reads t off σ for you: write t from r and d, "
                              "starting from d = ½ t r.")  # fmt: skip
        sandwich = calls(function, SHIFT_SANDWICH) | ({"dq.multiply"} if _reaches(function, "multiply", dual_quaternion.multiply) else set())
        if sandwich:
            return say(False, f"that calls {', '.join(sorted(sandwich))}: the dual quaternion sandwich σ σ̄ moves the origin to t, "
                              "which is transform_point(σ, 0) with its body copied out (dq.transform_point?? shows it), and the "
                              "dual product puts r* on the right side for you. Work with the two quaternions r and d, "
                              "starting from d = ½ t r: which factor undoes the r?")  # fmt: skip
        if _whole_quaternion(function):
            return say(False, "the printed mystery σ: that is the whole quaternion, its scalar 0 and all: the shift t is the vector, "
                              "its three last numbers.")  # fmt: skip
    return check_function(
        function,
        shift_of_reference,
        _shift_cases(),
        [(lambda r, d: 2 * algebra.multiply(algebra.conjugate(r), d)[1:], "that is 2 r* d, the wrong order of the product: it gives Rᵀt, the shift seen from the turned body. d = ½ t r has r on the right."),
         (lambda r, d: np.asarray(d, dtype=float)[1:], "that is the vector part of d itself: d = ½ t r, so multiply by r* and double."),
         (lambda r, d: 2 * np.asarray(d, dtype=float)[1:], "that is 2 d without r*: d = ½ t r, so undo the r by multiplying by r* on the right."),
         (lambda r, d: algebra.multiply(d, algebra.conjugate(r))[1:], "that is d r* without the 2: d = ½ t r holds half of t."),
         (lambda r, d: 2 * algebra.multiply(d, r)[1:], "that is 2 d r, the conjugate forgotten: r r = 1 only for no turn; it is r r* that is 1."),
         (lambda r, d: -shift_of_reference(r, d), "that is −t: a sign is off (2 r d* is −t; conjugate r, not d: t = 2 d r*)."),
         (lambda r, d: MYSTERY_SHIFT, "that is the printed mystery's shift, for every σ: the function must read t from the r and d it is given.")],
        what="your shift_of",
    )  # fmt: skip


def lbs_radius_symbols():
    """The symbols the derive exercise uses, w (the forearm's weight) and φ (the twist), both real."""
    import sympy

    return sympy.symbols("w phi", real=True)


def _weights_and_twists(rng):
    w, phi = lbs_radius_symbols()
    return {w: rng.uniform(0, 1), phi: rng.uniform(0, 2 * np.pi)}


def _with_real_symbols(answer, by_name):
    """A string, or symbols made without ``real=True``, read as the exercise's own w and φ."""
    import sympy

    if isinstance(answer, str):
        try:
            return sympy.sympify(answer, locals=by_name)
        except (sympy.SympifyError, TypeError, ValueError, SyntaxError):
            return answer  # check_expression says what is wrong with it
    if isinstance(answer, sympy.Basic):
        return answer.subs({s: by_name[s.name] for s in answer.free_symbols if getattr(s, "name", None) in by_name})
    return answer


def check_lbs_radius(answer):
    """The fraction of its radius a ring keeps under LBS, weights (1 − w, w), twist φ."""
    import sympy

    w, phi = lbs_radius_symbols()
    right = sympy.sqrt(1 - 2 * w * (1 - w) * (1 - sympy.cos(phi)))
    answer = _with_real_symbols(answer, {"w": w, "phi": phi})
    if isinstance(answer, (int, float, sympy.Number)) and not isinstance(answer, bool):
        return say(False, f"{answer} is a number: the radius kept depends on the weight w and the twist φ, so write an expression in w and phi.")
    return check_expression(
        answer,
        right,
        [w, phi],
        [(sympy.Abs(sympy.cos(phi / 2)), "that is the answer for w = ½ only: with weights 1 − w and w the ring keeps |(1 − w) + w e^{iφ}|."),
         ((1 - w) + w * sympy.cos(phi), "that is only the part along the point's own direction, (1 − w) + w cos φ: the length also has w sin φ across it."),
         (sympy.Abs(sympy.cos(w * phi)), "that puts w where the ½ of |cos(φ/2)| was: the half angle came from two equal weights. Redo |(1 − w) + w e^{iφ}| for any w."),
         (sympy.Abs(sympy.cos(phi)), "that is cos φ: the half angle is missing (θ for θ/2)."),
         (sympy.cos(phi / 2), "that is cos(φ/2), the answer for w = ½ only, and without |·| it goes negative past 180°: a radius does not."),
         (1 - 2 * w * (1 - w) * (1 - sympy.cos(phi)), "that is the square of the radius kept, |(1 − w) + w e^{iφ}|²: take its square root."),
         ((1 - w) + w * sympy.exp(sympy.I * phi), "that is the complex number the vertex is multiplied by, (1 − w) + w e^{iφ}: the radius is its modulus, |·|."),
         (sympy.sqrt((1 - w) ** 2 + w**2), "the cross term is missing: |a + b|² = |a|² + |b|² + 2 Re(a b̄), here 2w(1 − w) cos φ."),
         (sympy.sqrt(1 + 2 * w * (1 - w) * (1 - sympy.cos(phi))), "that grows with the twist: a sign is off (at φ = 180°, w = ½ the ring must shrink to a point)."),
         (sympy.cos(phi / 2) ** 2, "that is cos²(φ/2), what the joint's area keeps at w = ½: the radius keeps the square root of that, and w is not ½ in general.")],
        what="the radius kept",
        sample=_weights_and_twists,
    )  # fmt: skip


#: The twist of exercise 4, beyond a half turn.
FLIP_TWIST_DEGREES = 190


def joint_ring_turn_degrees(deformed):
    """How far (degrees, in (−180, 180]) the joint ring's first vertex has turned about the arm's axis."""
    before, after = ARM_POINTS[_JOINT_RING[0]], deformed[_JOINT_RING[0]]
    turned = np.arctan2(after[2], after[1]) - np.arctan2(before[2], before[1])
    return float(np.degrees(np.angle(np.exp(1j * turned))))


def check_flip_prediction(answer):
    """Predict: twisted by 190°, how far does DQS turn the joint ring?"""
    return check_choice(
        answer,
        "b",
        {"a": "+95°, half of the 190° twist",
         "b": "−85°: the blend goes the short way round, half of −170°",
         "c": "it collapses to the axis, as LBS does at 180°"},
        "Past 180° the forearm's real part has r · r_upper = cos 95° < 0, so the blend uses −σ, "
        "the same motion written as a −170° twist, and the joint takes half of that: φ/2 − 180°. "
        "Drag the twist slider past 180°: the DQS joint snaps round.",
    )  # fmt: skip


#: Exercise 5: a ring with this share on the forearm, twisted by this much.
SPEED_WEIGHT, SPEED_TWIST_DEGREES = 0.25, 150


def dqs_turn_degrees(weight, twist_degrees):
    """How far (degrees, in (−180, 180]) DQS turns a vertex with ``weight`` on the forearm, the forearm twisted by ``twist_degrees``."""
    _, dqs = skinning.twisted_bones(np.deg2rad(twist_degrees))
    start = np.array([[skinning.JOINT_X, 0.0, skinning.ARM_RADIUS]])
    moved = skinning.dual_quaternion_skinning(start, [[1 - weight, weight]], dqs)[0]
    turned = np.arctan2(moved[2], moved[1]) - np.arctan2(start[0, 2], start[0, 1])
    return float(np.degrees(np.angle(np.exp(1j * turned))))


def check_speed_prediction(answer):
    """Predict: weight ¼ on a forearm twisted by 150°; does DQS turn the vertex by wφ = 37.5°?"""
    turned = dqs_turn_degrees(SPEED_WEIGHT, SPEED_TWIST_DEGREES)
    return check_choice(
        answer,
        "b",
        {"a": "exactly wφ = 37.5°, a quarter of the twist",
         "b": "less than 37.5°",
         "c": "more than 37.5°"},
        f"DQS turns it by {turned:.1f}°. The blend adds the turns' quaternions and normalises: that is nlerp (chapter 9), "
        "which moves along the chord between the two quaternions and runs slow near its ends, so a weight of ¼ gets less than a quarter of the angle "
        "(and a weight of ¾ more than three quarters). Two bones blended by DQS do not share a twist out evenly along the arm.",
    )  # fmt: skip


def blend_two_reference(a, b, weight):
    return dual_quaternion.blend(np.stack([a, b]), [1 - weight, weight])


def blend_two_unaligned(a, b, weight):
    """The bug: the two are added as given, so −b (the same motion as b) blends differently."""
    blended = (1 - weight) * np.asarray(a) + weight * np.asarray(b)
    return blended / np.linalg.norm(blended[:4])


def blend_two_aligned_backwards(a, b, weight):
    """The sign test the wrong way round: flips b when it is already on a's side."""
    b = -np.asarray(b) if np.dot(a[:4], b[:4]) > 0 else np.asarray(b)
    blended = (1 - weight) * np.asarray(a) + weight * b
    return blended / np.linalg.norm(blended[:4])


def blend_two_always_flipped(a, b, weight):
    """A repair of the shown case only: b is flipped whatever its sign."""
    blended = (1 - weight) * np.asarray(a) - weight * np.asarray(b)
    return blended / np.linalg.norm(blended[:4])


def blend_two_scalar_parts_only(a, b, weight):
    """The sign test on r_w alone: it misses two turns whose scalar parts are both positive but r_a · r_b < 0."""
    b = -np.asarray(b) if a[0] * b[0] < 0 else np.asarray(b)
    blended = (1 - weight) * np.asarray(a) + weight * b
    return blended / np.linalg.norm(blended[:4])


def blend_two_real_part_flipped(a, b, weight):
    """The sign test right, but only the real part of b flipped: that is another motion, not −σ."""
    b = np.asarray(b, dtype=float)
    b = np.r_[-b[:4], b[4:]] if np.dot(a[:4], b[:4]) < 0 else b
    blended = (1 - weight) * np.asarray(a) + weight * b
    return blended / np.linalg.norm(blended[:4])


def blend_two_weights_swapped(a, b, weight):
    """The sign test right, but weight given to a and 1 − weight to b."""
    b = -np.asarray(b) if np.dot(a[:4], b[:4]) < 0 else np.asarray(b)
    blended = weight * np.asarray(a) + (1 - weight) * b
    return blended / np.linalg.norm(blended[:4])


def blend_two_dot_of_all_eight(a, b, weight):
    """The sign test on all eight numbers, a · b: the dual parts' product can outweigh the real parts' and flip its sign."""
    b = -np.asarray(b) if np.dot(a, b) < 0 else np.asarray(b)
    blended = (1 - weight) * np.asarray(a) + weight * b
    return blended / np.linalg.norm(blended[:4])


def _not_normalised(function):
    """The first case where ``function`` returns a finite σ whose real part is not of length 1, as (description, length)."""
    for description, args in BLEND_CASES:
        try:
            with np.errstate(divide="ignore", invalid="ignore"):
                out = np.asarray(function(*args), dtype=float)
        except Exception:  # noqa: BLE001  (check_function reports the learner's error)
            return None
        if out.shape == (8,) and np.all(np.isfinite(out)) and np.any(out[:4]):
            length = float(np.linalg.norm(out[:4]))
            if abs(length - 1) > 1e-6:
                return description, length
    return None


def _as_motion(function):
    """Compare motions, not 8-vectors: a blend is right whichever sign and whichever unit scaling it returns."""

    if not callable(function):
        return function  # check_function says what is wrong with it

    def motion(a, b, weight):
        with np.errstate(divide="ignore", invalid="ignore"):  # σ + (−σ) is 0: the unaligned sum divides by zero
            out = function(a, b, weight)
        if out is None:
            return None
        out = np.asarray(out, dtype=float)
        if out.shape != (8,):
            return out  # the checker reports the shape
        if not np.all(np.isfinite(out)) or not np.any(out[:4]):
            return np.full((4, 4), np.nan)  # no motion at all: compared as such
        return dual_quaternion.to_matrix(out)

    return motion


_TWIST_90 = dual_quaternion.from_rotation_translation(turn(X, 90), [0.0, 0.0, 0.0])
_SHIFT_AND_TURN = dual_quaternion.from_rotation_translation(turn([0, 1, 1], 60), [0.3, -0.2, 0.5])
_TWIST_160 = dual_quaternion.from_rotation_translation(turn(X, 160), [0.0, 0.0, 0.0])
_SHIFT_UP = dual_quaternion.from_rotation_translation(rotation.IDENTITY, [0.0, 0.0, 3.0])
_TURN_150_SHIFT_ACROSS = dual_quaternion.from_rotation_translation(turn(X, 150), [0.0, 3.0, 0.0])
BLEND_CASES = [
    ("the identity and a 90° twist, ½ each", (dual_quaternion.IDENTITY, _TWIST_90, 0.5)),
    ("the identity and that twist written as −σ, ½ each", (dual_quaternion.IDENTITY, -_TWIST_90, 0.5)),
    ("a turn-and-shift given as −σ, weight 0.3", (_SHIFT_AND_TURN, -dual_quaternion.multiply(_TWIST_90, _SHIFT_AND_TURN), 0.3)),
    # both scalar parts positive, yet r_a · r_b = cos 160° < 0: a test on r_w alone misses it
    ("twists by 160° and −160°, ½ each", (_TWIST_160, dual_quaternion.conjugate(_TWIST_160), 0.5)),
    # the antipode exactly: σ and −σ, one motion, whose unaligned sum is zero
    ("a turn-and-shift and itself written as −σ, ½ each", (_SHIFT_AND_TURN, -_SHIFT_AND_TURN, 0.5)),
    # r_a · r_b = −cos 75° < 0, yet the dot of all eight numbers is > 0: the dual parts outweigh the real ones
    ("a shift by 3, and a 150° turn with a shift by 3 across it given as −σ, ½ each", (_SHIFT_UP, -_TURN_150_SHIFT_ACROSS, 0.5)),
]
#: The calls exercise 6 asks the learner to do without: each blends for them (the course's reference too).
BLENDERS = {"blend", "dual_quaternion_skinning", "sclerp", "blend_two_reference"}
#: The calls that take the short way round for the learner: the sign test the exercise is about, done by the library
#: (nlerp of the real parts, or nlerp at t = 1 compared with b, tells which side b is on).
SHORT_WAY = {"nlerp", "slerp", "slerp_by_powers", "_shortest", "Slerp"}


def check_blend_two(function):
    """Debug: a two-bone dual-quaternion blend that forgets σ and −σ are one motion."""
    if callable(function):
        used = calls(function, BLENDERS)  # read, never run: aliases, defaults, closures, own helpers
        if used:
            return say(False, f"that calls {', '.join(sorted(used))}, the library's own blend: repair the two lines of blend_two instead "
                              "(what must happen to b before it is added?).")  # fmt: skip
        short_way = calls(function, SHORT_WAY)
        if short_way:
            return say(False, f"that calls {', '.join(sorted(short_way))}, which takes the short way round for you: the missing line is "
                              "that choice, made by hand from the real parts r_a and r_b.")  # fmt: skip
        unnormalised = _not_normalised(function)
        if unnormalised:
            description, length = unnormalised
            return say(False, f"{description}: the blend's real part has length {length:.4g}, not 1. The sum of two unit dual quaternions "
                              "is not unit: divide it by the length of its real part, |r|, as the stub did.")  # fmt: skip
    return check_function(
        _as_motion(function),
        _as_motion(blend_two_reference),
        BLEND_CASES,
        [  # the sign test on all eight numbers first: on the case that exposes it, it adds b as it comes, as the stub does
         (_as_motion(blend_two_dot_of_all_eight), "the sign test takes the dot of all eight numbers: the dual parts can outweigh the real ones. "
                                                  "Which side a turn is on is told by the real parts alone, r_a · r_b."),
         (_as_motion(blend_two_scalar_parts_only), "the sign test looks at the scalar parts alone: both can be positive while r_a · r_b < 0. Test the whole real part, r_a · r_b."),
         (_as_motion(blend_two_unaligned), "b is still added as it comes: σ and −σ are one motion but not one summand. Use −b when r_a · r_b < 0."),
         (_as_motion(blend_two_always_flipped), "b is flipped here although r_a · r_b > 0: flip it only when r_a · r_b < 0 (flipping every time repairs the −σ case only)."),
         (_as_motion(blend_two_real_part_flipped), "only b's real part is flipped: −σ flips both parts, r and d (flipping r alone is another motion)."),
         (_as_motion(blend_two_weights_swapped), "the weights are swapped: a gets 1 − weight and b gets weight."),
         (_as_motion(blend_two_aligned_backwards), "the sign test is the wrong way round: flip b when r_a · r_b < 0, not > 0.")],
        what="your blend (as a 4×4 motion)",
    )  # fmt: skip


DEMOS = {"skinning": Demo(draw_skinning, _skinning_controls, skinning_picture, moving=("twist_degrees",))}


def skinning_demo():
    """The twisting arm, LBS beside DQS, with a twist slider."""
    return DEMOS["skinning"].widget()
