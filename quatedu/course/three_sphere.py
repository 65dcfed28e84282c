"""Chapter 4, the three-sphere: stereographic projection dimension by dimension, the path of
one rotation as a line through the origin, left multiplication, the rotation ball and the
belt trick.

The projection is the library's (``quatedu.stereographic``), the ribbon is the library's
(``quatedu.belt``), rotation vectors are ``quatedu.kinematics``'; this module only draws
them and checks the exercises.
"""

import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .. import algebra, belt, interpolate, rotation, stereographic
from ..kinematics import to_rotation_vector
from .demo import Demo, moves, panels, slider
from .exercise import (
    as_sympy_column,
    calls,
    check_choice,
    check_expression,
    check_function,
    library_shortcut,
    reads_no_input,
    say,
)
from .kit import (  # noqa: F401  (presenter_mode and show_animation are re-exported for the chapter and its presenter page)
    AIRCRAFT_FACE_COLOURS,
    AXIS_COLOURS,
    aircraft_triangles,
    bare_3d,
    draw_body,
    legend_row,
    presenter_mode,
    show_animation,
)

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
MINUS_ONE = -IDENTITY
#: Half the width of the drawn piece of space: shadows farther out are off the picture.
LIMIT = 2.5
#: Shadows farther than this are cut from drawn curves (3-D axes do not clip), so a line
#: through infinity leaves the picture and comes back from the other side.
CLIP = LIMIT
#: Sample counts: enough for smooth curves, few enough for a quick redraw.
CURVE_SAMPLES = 121
#: Animations are many PNGs in one page: a little below the figures' dpi keeps the page and the run light.
ANIMATION_DPI = 85
#: A point this close to −1 (the light) is −1 up to rounding: its shadow is "at infinity".
FAR_TOLERANCE = 1e-9
RIBBON_SAMPLES = 25

QUATERNION_COLOURS = ("k", *AXIS_COLOURS)  # w, x, y, z


def _clipped(points):
    """Shadows with those beyond ``CLIP`` (and the point at infinity) replaced by NaN: a gap."""
    points = np.array(points, dtype=float)
    far = ~(np.linalg.norm(np.where(np.isfinite(points), points, CLIP + 1), axis=-1) <= CLIP)
    points[far] = np.nan
    return points


def _where_it_lands(point):
    """A shadow in words: its coordinates, or where it went when it is off the picture."""
    point = np.asarray(point, float)
    if not np.all(np.isfinite(point)):
        return "at infinity"
    if np.linalg.norm(point) > 1 / FAR_TOLERANCE:
        return "at infinity (−1 up to rounding)"
    if np.linalg.norm(point) > LIMIT:
        return f"off the picture, |p| = {np.linalg.norm(point):.2f}"
    return "(" + ", ".join(f"{c:+.2f}" for c in np.round(point, 2) + 0.0) + ")"


# --- 1. the circle onto a line, the 2-sphere onto a plane --------------------------------------


def sphere_point(angle, azimuth=0.0):
    """The point at ``angle`` from 1 along the great circle toward (0, cos azimuth, sin azimuth).

    In (w, x, y): (cos angle, sin angle cos azimuth, sin angle sin azimuth). Radians.
    """
    return np.array([np.cos(angle), np.sin(angle) * np.cos(azimuth), np.sin(angle) * np.sin(azimuth)])


def draw_shadows(angle_degrees=120.0, azimuth_degrees=30.0, figure=None):
    """The light at −1: a point of the circle casts its shadow on a line, one of the 2-sphere on a plane.

    Left: the unit circle of (w, x), w drawn upward, its point at ``angle_degrees`` from 1,
    and its shadow on the line w = 0 at tan(angle/2). Right: the unit sphere of (w, x, y),
    w drawn upward, its point at ``angle_degrees`` from 1 toward the azimuth, and its
    shadow on the plane w = 0.
    """
    return shadows_picture(figure)(angle_degrees, azimuth_degrees)


def shadows_picture(figure=None):
    """``draw_shadows``'s circle, sphere, line, plane and light, drawn once; returns
    ``show(angle_degrees, azimuth_degrees)``, which draws the point, its ray and its shadow."""
    fig, (flat, space) = panels(figure, (10, 4.6), None, "3d")

    around = np.linspace(0, 2 * np.pi, CURVE_SAMPLES)
    flat.plot(np.sin(around), np.cos(around), color="0.5", label="unit circle (w, x)")
    flat.axhline(0, color="tab:blue", lw=1.5, label="the line w = 0")
    flat.plot([0], [-1], "*", color="gold", ms=16, mec="k", label="light at −1")
    flat.text(0.05, 1.08, "1", fontsize=12)
    flat.set(xlim=(-LIMIT, LIMIT), ylim=(-1.4, 1.4), aspect="equal", xlabel="x", ylabel="w")

    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 17), np.linspace(0, np.pi, 9))
    space.plot_wireframe(np.sin(v) * np.cos(u), np.sin(v) * np.sin(u), np.cos(v), color="0.8", lw=0.5)
    space.plot([], [], color="0.6", lw=1.2, label="unit sphere (w, x, y)")  # the wireframe's own lines are too faint for a legend
    grid = np.linspace(-LIMIT, LIMIT, 2)
    gx, gy = np.meshgrid(grid, grid)
    space.plot_surface(gx, gy, 0 * gx, color="tab:blue", alpha=0.12)
    space.plot([], [], "s", color="tab:blue", alpha=0.25, ms=8, label="the plane w = 0")
    space.plot([0], [0], [-1], "*", color="gold", ms=14, mec="k", label="light at −1")
    space.plot([0, 0], [0, 0], [-1.4, 1.4], color="0.3", lw=0.8, ls="--", label="the w axis, up (1 at its top)")  # 3-D hides its z label here
    bare_3d(space, "", limit=LIMIT)
    space.set_zlim(-1.5, 1.5)
    space.set_box_aspect((1, 1, 0.6), zoom=0.92)
    space.set_zlabel("w")
    space.view_init(elev=18, azim=-60)

    # what show moves: each panel's point, ray and shadow (hidden while off the picture), and its title
    flat_ray = moves(flat.plot([], [], color="gold", lw=1.5, label="ray from −1")[0])
    flat_shadow = moves(flat.plot([], [], "o", color="tab:blue", ms=9, label="shadow on w = 0")[0])  # (its value is in the title)
    flat_point = moves(flat.plot([], [], "o", color="tab:red", ms=9, label="the point")[0])
    flat_title = moves(flat.set_title("", fontsize=11))
    flat_legend = moves(flat.legend(loc="lower left", fontsize=8))  # (it names the ray and the shadow only while they are drawn)
    flat_rows = legend_row(flat_legend, "ray from −1"), legend_row(flat_legend, "shadow on w = 0")
    space_point = moves(space.plot([], [], [], "o", color="tab:red", ms=8, label="the point")[0])
    space_ray = moves(space.plot([], [], [], color="gold", lw=1.5, label="ray from −1")[0])
    space_shadow = moves(space.plot([], [], [], "o", color="tab:blue", ms=8, label="shadow on w = 0")[0])
    space_title = moves(space.set_title("", fontsize=11))
    space_legend = moves(space.legend(loc="upper left", fontsize=8))
    space_rows = legend_row(space_legend, "ray from −1"), legend_row(space_legend, "shadow on w = 0")

    def show(angle_degrees, azimuth_degrees):
        angle, azimuth = np.deg2rad([angle_degrees, azimuth_degrees])
        on_circle = np.array([np.cos(angle), np.sin(angle)])
        shadow = stereographic.project(on_circle)[0]
        flat_ray.set_visible(bool(abs(shadow) < 1 / FAR_TOLERANCE))  # no ray from the light to itself
        if flat_ray.get_visible():
            far = np.clip(shadow, -LIMIT, LIMIT)
            fraction = (far - 0) / shadow if shadow else 1.0  # how far along the ray to draw
            flat_ray.set_data([0, far], [-1, -1 + fraction])
        flat_shadow.set_visible(bool(abs(shadow) <= LIMIT))
        if flat_shadow.get_visible():
            flat_shadow.set_data([shadow], [0])
        flat_point.set_data([on_circle[1]], [on_circle[0]])
        for row, line in zip(flat_rows, (flat_ray, flat_shadow)):
            row.set_visible(line.get_visible())
        flat_title.set_text(f"circle → line: {angle_degrees:g}° lands {_where_it_lands([shadow])}")

        point = sphere_point(angle, azimuth)
        shadow = stereographic.project(point)
        space_point.set_data_3d([point[1]], [point[2]], [point[0]])
        on_the_picture = bool(np.all(np.isfinite(shadow)) and np.linalg.norm(shadow) <= LIMIT)
        for artist in (space_ray, space_shadow, *space_rows):
            artist.set_visible(on_the_picture)
        if on_the_picture:
            space_ray.set_data_3d([0, shadow[0]], [0, shadow[1]], [-1, 0])
            space_shadow.set_data_3d([shadow[0]], [shadow[1]], [0])
        space_title.set_text(f"sphere → plane: lands {_where_it_lands(shadow)}")
        return fig

    return show


def _shadow_controls():
    return {
        "angle_degrees": slider(120.0, 0.0, 360.0, 5.0, "angle from 1 (°)"),
        "azimuth_degrees": slider(30.0, -180.0, 180.0, 5.0, "azimuth (°)"),
    }


# --- 2. the 3-sphere in space -----------------------------------------------------------------

AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0), "(1, 1, 1)": (1.0, 1.0, 1.0)}
_BASIS = np.eye(4)
#: The great circles drawn as the picture's skeleton: (name, p, q, colour). The first three
#: pass through ±1 (the turns about x, y, z); the last three lie in w = 0 (half turns).
SKELETON = (
    ("1–i circle: turns about x", _BASIS[0], _BASIS[1], AXIS_COLOURS[0]),
    ("1–j circle: turns about y", _BASIS[0], _BASIS[2], AXIS_COLOURS[1]),
    ("1–k circle: turns about z", _BASIS[0], _BASIS[3], AXIS_COLOURS[2]),
    ("i–j, j–k, k–i circles: half turns", _BASIS[1], _BASIS[2], "tab:purple"),
    (None, _BASIS[2], _BASIS[3], "tab:purple"),
    (None, _BASIS[3], _BASIS[1], "tab:purple"),
)


def skeleton_circles(left=IDENTITY, samples=CURVE_SAMPLES):
    """The skeleton's great circles of S³, each left-multiplied by ``left``: shape (6, samples, 4)."""
    around = np.linspace(0, 2 * np.pi, samples)
    circles = np.array([stereographic.great_circle(p, q, around) for _, p, q, _ in SKELETON])
    return algebra.multiply(left, circles)


def _skeleton_labels(left=IDENTITY):
    """The legend's names of the skeleton's circles, once moved by ``left`` (None: the circle is not named)."""
    moved = not np.allclose(left, IDENTITY)  # then a curve is a q, no longer the turns its name says
    return [name if not moved or name is None else name.split(":")[0] + ", moved by a" for name, *_ in SKELETON]


def _draw_skeleton(ax, left=IDENTITY, ghost=False):
    """The skeleton's shadows, left-multiplied by ``left``: dotted grey ("before") as a ghost, else in
    their colours; returns their lines, which ``_move_skeleton`` moves."""
    lines = []
    for (name, _, _, colour), label, circle in zip(SKELETON, _skeleton_labels(left), skeleton_circles(left)):
        shadow = _clipped(stereographic.project(circle))
        if ghost:
            lines += ax.plot(*shadow.T, color="0.75", lw=1, ls=":", label="before" if name == SKELETON[0][0] else None)
        else:
            lines += ax.plot(*shadow.T, color=colour, lw=1.8, label=label)
    return lines


def _move_skeleton(lines, left):
    """Move the lines ``_draw_skeleton`` drew to the skeleton left-multiplied by ``left``."""
    for line, circle in zip(lines, skeleton_circles(left)):
        line.set_data_3d(*_clipped(stereographic.project(circle)).T)


def rotation_path_points(axis, angles_degrees):
    """q(t) = cos(t/2) + sin(t/2) n̂ and its shadow tan(t/4) n̂, for t in degrees."""
    return stereographic.rotation_path(axis, np.deg2rad(angles_degrees))


def _axis(axis_x, axis_y, axis_z):
    axis = np.array([axis_x, axis_y, axis_z], float)
    return axis if np.any(axis) else np.array([0.0, 0.0, 1.0])  # a zero axis has no direction: use z


def _marker(ax, point, **style):
    """A 3-D marker whose position ``_place`` can change; hidden while off the picture."""
    (marker,) = ax.plot([0.0], [0.0], [0.0], "o", **style)
    _place(marker, point)
    return marker


def _place(marker, point):
    shown = bool(np.all(np.isfinite(point)) and np.linalg.norm(point) <= LIMIT)
    if shown:
        marker.set_data_3d([point[0]], [point[1]], [point[2]])
    marker.set_visible(shown)


def _path_picture(space, body, axis):
    """The projected 3-sphere and the aircraft, drawn once; returns ``show(angle_degrees)``.

    The animation (and the live demo) calls ``show`` for each frame and only the point of q,
    the point of −q, the aircraft, its axes and the titles change (marked with ``moves``); ``show``
    returns the figure. Moving, the aircraft and its axes are drawn over everything that stays: over
    the grey ghost, as in a whole draw, and over the dashed turn axis too, which a whole draw puts in
    front of the aircraft.
    """
    direction = axis / np.linalg.norm(axis)
    _draw_skeleton(space)
    space.plot(*np.transpose([-LIMIT * direction, LIMIT * direction]), color="k", ls="--", lw=1.2, label="path of q(t): the line along n̂")
    space.plot([0], [0], [0], "s", color="k", ms=6, label="1 (identity) at the origin")
    q_marker = moves(_marker(space, np.zeros(3), color="tab:orange", ms=10, mec="k", label="q"))
    minus_q_marker = moves(_marker(space, np.zeros(3), color="white", ms=9, mec="tab:orange", mew=2, label="−q"))
    bare_3d(space, "", limit=LIMIT)
    space_title = moves(space.set_title("", fontsize=10))
    space.legend(loc="upper left", fontsize=7, bbox_to_anchor=(-0.15, 1.02))
    space.view_init(elev=20, azim=-55)

    draw_body(body, IDENTITY, alpha=0.25)
    aircraft = moves(Poly3DCollection(aircraft_triangles(), facecolors=AIRCRAFT_FACE_COLOURS, edgecolor="k", lw=0.5))
    body.add_collection3d(aircraft)
    body_axes = [moves(body.plot([0, 0], [0, 0], [0, 0], color=colour, lw=2, label=f"its {name} axis")[0]) for colour, name in zip(AXIS_COLOURS, "xyz")]
    body.plot(*np.transpose([-1.1 * direction, 1.1 * direction]), color="k", ls="--", lw=1, label="the turn axis n̂")
    body.plot([], [], "s", color="0.8", mec="k", ms=8, label="before the turn (q = 1)")  # the grey ghost, for the legend
    bare_3d(body, "")
    body_title = moves(body.set_title("", fontsize=10))
    body.legend(loc="upper left", fontsize=7, bbox_to_anchor=(-0.1, 1.02))
    for panel in (space, body):
        panel.set_box_aspect((1, 1, 1), zoom=0.88)  # room inside the panel for its axis labels

    def show(angle_degrees):
        q, shadow = rotation_path_points(axis, angle_degrees)
        minus_shadow = stereographic.project(-q)
        _place(q_marker, shadow)
        _place(minus_q_marker, minus_shadow)
        space_title.set_text(f"t = {angle_degrees:g}°: q lands {_where_it_lands(shadow)},\n−q lands {_where_it_lands(minus_shadow)}")
        aircraft.set_verts(rotation.rotate(q, aircraft_triangles()))
        for line, tip in zip(body_axes, rotation.rotate(q, 0.9 * np.eye(3))):
            line.set_data_3d([0, tip[0]], [0, tip[1]], [0, tip[2]])
        written = ", ".join(f"{c:+.2f}" for c in np.round(q, 2) + 0.0)
        body_title.set_text(f"aircraft turned by q = ({written})\n(−q turns it the same)")
        return space.get_figure()

    return show


def draw_three_sphere(axis_x=1.0, axis_y=1.0, axis_z=1.0, angle_degrees=150.0, figure=None):
    """Left: the 3-sphere projected from −1, with q(t) about the axis and −q. Right: the aircraft turned by q.

    The coloured lines are the great circles through ±1 in the 1–i, 1–j, 1–k planes; the
    purple circles are the great circles of the half turns (w = 0), which lie on the unit
    sphere. q(t) = cos(t/2) + sin(t/2) n̂ lands at tan(t/4) n̂ on the dashed line.
    """
    return three_sphere_picture(axis_x, axis_y, axis_z, figure)(angle_degrees)


def three_sphere_picture(axis_x=1.0, axis_y=1.0, axis_z=1.0, figure=None):
    """``draw_three_sphere``'s picture for one axis; returns ``show(angle_degrees)``, which returns the figure."""
    _, (space, body) = panels(figure, (10, 4.8), "3d", "3d")
    return _path_picture(space, body, _axis(axis_x, axis_y, axis_z))


#: The animation's times: every 45° from 0 to 720°, so 0, 180, 360, 540 and 720 are frames.
PATH_FRAMES_DEGREES = np.arange(0.0, 721.0, 45.0)


def animate_rotation_path(axis=(1.0, 1.0, 1.0), angles_degrees=PATH_FRAMES_DEGREES):
    """``draw_three_sphere`` as t runs from 0 to 720°: the point runs once along its line."""
    from matplotlib.animation import FuncAnimation

    fig, (space, body) = panels(plt.figure(dpi=ANIMATION_DPI), (9, 4.4), "3d", "3d")
    show = _path_picture(space, body, np.asarray(axis, float))

    def frame(n):
        show(angles_degrees[n])

    animation = FuncAnimation(fig, frame, frames=len(angles_degrees), interval=350)
    plt.close(fig)  # shown through the animation only
    return animation


def _three_sphere_controls():
    return {
        "angle_degrees": slider(150.0, 0.0, 720.0, 5.0, "angle t (°)"),
        "axis_x": slider(1.0, -1.0, 1.0, 0.1, "axis x"),
        "axis_y": slider(1.0, -1.0, 1.0, 0.1, "axis y"),
        "axis_z": slider(1.0, -1.0, 1.0, 0.1, "axis z"),
    }


# --- 3. left multiplication moves S³ rigidly ---------------------------------------------------


def draw_left_multiplication(angle_degrees=90.0, axis="(1, 1, 1)", figure=None):
    """The skeleton before (dotted) and after every point q of S³ is replaced by a q.

    a is the turn by ``angle_degrees`` about ``axis`` (a name in ``AXES``). The identity
    moves to a; circles stay circles (or lines, when they pass through −1 after the move).
    """
    return left_multiplication_picture(axis, figure)(angle_degrees)


def left_multiplication_picture(axis="(1, 1, 1)", figure=None):
    """``draw_left_multiplication``'s dotted skeleton and legend for one axis, drawn once; returns
    ``show(angle_degrees)``, which moves the coloured skeleton and the point 1 by a, names them and
    writes the title, and returns the figure."""
    fig, space = panels(figure, (6.4, 5.4), "3d")
    _draw_skeleton(space, ghost=True)
    skeleton = [moves(line) for line in _draw_skeleton(space)]
    moved_identity = moves(space.plot([0.0], [0.0], [0.0], "s", color="k", ms=7, label="where 1 went: a·1 = a")[0])
    bare_3d(space, "", limit=LIMIT)
    title = moves(space.set_title("", fontsize=10))
    legend = moves(space.legend(loc="upper left", fontsize=7, bbox_to_anchor=(-0.1, 1.0)))
    names = legend.get_texts()[1:]  # after "before": the skeleton's named circles, whose names say whether they moved
    identity_row = legend_row(legend, "where 1 went: a·1 = a")  # named only while it is on the picture
    space.view_init(elev=20, azim=-55)

    def show(angle_degrees):
        a = rotation.from_axis_angle(AXES[axis], np.deg2rad(angle_degrees))
        _move_skeleton(skeleton, a)
        for text, name in zip(names, [name for name in _skeleton_labels(a) if name]):
            text.set_text(name)
        _place(moved_identity, stereographic.project(a))  # hidden while off the picture
        identity_row.set_visible(moved_identity.get_visible())
        written = ", ".join(f"{c:+.2f}" for c in np.round(a, 2) + 0.0)
        title.set_text(f"q ↦ a q, a = ({written}): {angle_degrees:g}° about {axis}\n1 lands {_where_it_lands(stereographic.project(a))}")
        return fig

    return show


def _left_multiplication_controls():
    import ipywidgets

    return {
        "angle_degrees": slider(90.0, 0.0, 720.0, 5.0, "angle of a (°)"),
        "axis": ipywidgets.Dropdown(options=list(AXES), value="(1, 1, 1)", description="axis of a"),
    }


# --- 4. the rotation ball --------------------------------------------------------------------

BALL_RADIUS = np.pi
#: The ball path's times (radians), 0 to 720°, fine enough that its steps are small.
BALL_TIMES = np.linspace(0, 4 * np.pi, 289)


def ball_path(times, tilt):
    """A continuous path of quaternions: the turn by t about an axis that circles the z axis.

    n̂(t) = (sin c cos(t/2), sin c sin(t/2), cos c) with c = ``tilt``, q(t) = cos(t/2) + sin(t/2) n̂(t), the turn by t.
    Both the axis and the angle move continuously, so q(t) does; at t = 4π it is back at 1.
    """
    times = np.asarray(times, float)
    axis = np.stack([np.sin(tilt) * np.cos(times / 2), np.sin(tilt) * np.sin(times / 2), np.full_like(times, np.cos(tilt))], -1)
    return rotation.from_axis_angle(axis, times)


def ball_points(q):
    """The rotation vectors θ n̂, |θ| ≤ π, of quaternions: points of the rotation ball."""
    return to_rotation_vector(q)


def _with_gaps(points, jump=BALL_RADIUS):
    """A polyline with NaN rows inserted where consecutive points are farther apart than ``jump``."""
    points = np.asarray(points, float)
    gaps = np.flatnonzero(np.linalg.norm(np.diff(points, axis=0), axis=-1) > jump) + 1  # before these rows
    return np.insert(points, gaps, np.nan, axis=0)


def draw_rotation_ball(angle_degrees=150.0, tilt_degrees=30.0, figure=None):
    """Left: the path's rotation vectors in the ball of radius π. Right: its quaternion components.

    The path is ``ball_path`` from 0 to ``angle_degrees``. Where the rotation angle passes
    180° the ball's point leaves through the boundary and comes back at the opposite
    point (the same rotation); the quaternion's components move on without a jump.
    The default stops before 180°, so the still figure under the chapter's question does
    not answer it.
    """
    return rotation_ball_picture(tilt_degrees, figure)(angle_degrees)


def rotation_ball_picture(tilt_degrees=30.0, figure=None):
    """``draw_rotation_ball``'s ball and whole path for one tilt; returns ``show(angle_degrees)``,
    which draws the path as far as ``angle_degrees`` and returns the figure."""
    tilt = np.deg2rad(tilt_degrees)
    fig, (ball, curves) = panels(figure, (10, 4.6), "3d", None)
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 17), np.linspace(0, np.pi, 9))
    ball.plot_wireframe(BALL_RADIUS * np.sin(v) * np.cos(u), BALL_RADIUS * np.sin(v) * np.sin(u), BALL_RADIUS * np.cos(v), color="0.85", lw=0.5)
    ball.plot([], [], color="0.6", lw=1.2, label="boundary |θ| = π")  # the wireframe's own lines are too faint for a legend
    path = moves(ball.plot([], [], [], color="tab:orange", lw=2, label="rotation vector θ n̂")[0])
    now = moves(ball.plot([], [], [], "o", color="tab:orange", mec="k", ms=9, label="now")[0])
    jumps_at = moves(ball.plot([], [], [], "D", color="tab:purple", ms=7, label="leaves / re-enters (one rotation)")[0])
    bare_3d(ball, "", limit=BALL_RADIUS)
    ball.view_init(elev=20, azim=-55)
    ball.set_zlabel("")  # it would sit on the curves' axis label
    ball_title = moves(ball.set_title("", fontsize=11))
    ball_legend = moves(ball.legend(loc="upper left", fontsize=7, bbox_to_anchor=(-0.1, 1.0)))
    # the jumps are named only once there are some: the figure at the default, before the first,
    # must not answer the chapter's question
    jumps_row = legend_row(ball_legend, "leaves / re-enters (one rotation)")

    all_q = ball_path(BALL_TIMES, tilt)
    components = []
    for component, name, colour in zip(range(4), "wxyz", QUATERNION_COLOURS):
        curves.plot(np.degrees(BALL_TIMES), all_q[:, component], color=colour, alpha=0.25)
        components.append(moves(curves.plot([], [], color=colour, lw=2, label=name)[0]))
    curves.plot([], [], color="0.5", alpha=0.35, lw=2, label="faint: the rest, to 720°")
    at = moves(curves.axvline(0.0, color="0.5", lw=1, label="t now"))
    curves.set(xlabel="t (°)", ylabel="component of q(t)", xlim=(0, 720), ylim=(-1.1, 1.1), xticks=np.arange(0, 721, 180))
    curves.set_title("the quaternion's four components", fontsize=11)  # what they do is the question
    curves.legend(loc="lower left", fontsize=8, ncol=3)

    def show(angle_degrees):
        times = BALL_TIMES[BALL_TIMES <= np.deg2rad(angle_degrees) + 1e-12]
        q = all_q[: len(times)]
        points = ball_points(q)
        path.set_data_3d(*_with_gaps(points).T)
        now.set_data_3d(*points[-1:].T)
        jumps = np.flatnonzero(np.linalg.norm(np.diff(points, axis=0), axis=-1) > BALL_RADIUS)
        jumps_at.set_data_3d(*points[np.sort(np.concatenate([jumps, jumps + 1]))].T)  # where it leaves, and re-enters
        ball_title.set_text(f"the rotation ball: {len(jumps)} jump(s) through the boundary")
        jumps_row.set_visible(len(jumps) > 0)
        for line, component in zip(components, range(4)):
            line.set_data(np.degrees(times), q[:, component])
        at.set_xdata([angle_degrees, angle_degrees])
        return fig

    return show


def _ball_controls():
    return {
        "angle_degrees": slider(150.0, 0.0, 720.0, 5.0, "t (°)"),
        "tilt_degrees": slider(30.0, 0.0, 90.0, 5.0, "axis tilt (°)"),
    }


# --- 5. the belt trick -----------------------------------------------------------------------

BELT_LENGTH = 2.0
BELT_WIDTH = 0.35
AIRCRAFT_SIZE = 0.45
_TAIL = aircraft_triangles()[0, 2]  # (-0.7, 0, 0): where the ribbon is glued


def belt_state(turn_degrees, untwist=0.0):
    """The ribbon from the wall to the aircraft, after the aircraft turned by ``turn_degrees`` about x.

    Returns a dict: ``frames`` (the ribbon's unit quaternions along its length, q(0) = 1
    at the wall), ``centre`` (its centre line, from the origin to (BELT_LENGTH, 0, 0)),
    ``edges`` (for drawing), ``body`` (the aircraft's quaternion), ``aircraft`` (its
    triangles, placed so that its tail is the ribbon's far end) and ``untwist``.
    ``untwist`` > 0 needs a multiple of 720°: ``quatedu.belt`` refuses the rest.
    """
    s = np.linspace(0, 1, RIBBON_SAMPLES)
    phi = np.deg2rad(turn_degrees)
    frames = belt.ribbon_frames(phi, s, untwist)
    centre = belt.ribbon_centre_line(s, untwist, length=BELT_LENGTH)
    body = rotation.from_axis_angle(belt.TWIST_AXIS, phi)
    offset = centre[-1] - rotation.rotate(body, AIRCRAFT_SIZE * _TAIL)  # the tail sits on the ribbon's end
    return {
        "frames": frames,
        "centre": centre,
        "edges": belt.ribbon_surface(frames, centre, BELT_WIDTH),
        "body": body,
        "aircraft": rotation.rotate(body, AIRCRAFT_SIZE * aircraft_triangles()) + offset,
        "tail": rotation.rotate(body, AIRCRAFT_SIZE * _TAIL) + offset,
        "untwist": untwist,
    }


def belt_schedule(frames=20):
    """The animation's (turn in degrees, untwist) pairs: turn to 720°, then untwist, aircraft still.

    The turning frames are an odd number, evenly spaced, so that 360° (the middle one), the
    turn the chapter contrasts with 720°, is always one of them.
    """
    turning = frames // 2 | 1  # odd: 0, …, 360, …, 720
    turns = np.linspace(0, 720, turning)
    untwists = np.linspace(0, 1, frames - turning + 1)[1:]
    return [(float(t), 0.0) for t in turns] + [(720.0, float(u)) for u in untwists]


def _ribbon_quads(edges):
    return [[edges[n, 0], edges[n + 1, 0], edges[n + 1, 1], edges[n, 1]] for n in range(len(edges) - 1)]


def _belt_picture(space, sphere):
    """The wall, ribbon and aircraft, and the ribbon's frames projected, drawn once; returns ``show``,
    which moves the ribbon, its edge, the aircraft, the projected frames and their end, and writes the titles.
    Moving, the ribbon and the aircraft are drawn over the wall, which stands behind them in this view."""
    wall = np.array([[0, -0.6, -0.6], [0, 0.6, -0.6], [0, 0.6, 0.6], [0, -0.6, 0.6]])
    space.add_collection3d(Poly3DCollection([wall], facecolors="0.85", edgecolor="0.5"))
    start = belt_state(0.0)
    ribbon = moves(Poly3DCollection(_ribbon_quads(start["edges"]), facecolors="khaki", edgecolor="0.4", lw=0.4))
    space.add_collection3d(ribbon)
    space.plot([], [], "s", color="khaki", mec="0.4", ms=8, label="the ribbon")  # a Poly3DCollection has no legend sample
    edge = moves(space.plot(*start["edges"][:, 0].T, color="tab:brown", lw=2.5, label="one edge of the ribbon")[0])
    space.plot([], [], color="0.6", lw=6, label="the wall (fixed)")
    aircraft = moves(Poly3DCollection(start["aircraft"], facecolors=AIRCRAFT_FACE_COLOURS, edgecolor="k", lw=0.5))
    space.add_collection3d(aircraft)
    space.plot([], [], "s", color=AIRCRAFT_FACE_COLOURS[0], mec="k", ms=8, label="the aircraft (its tail on the ribbon)")
    bare_3d(space, "", limit=1.3)
    space.set_xlim(-0.2, BELT_LENGTH + 0.6)
    space.set_box_aspect((2.8, 2.6, 2.6))
    space_title = moves(space.set_title("", fontsize=11))
    space.legend(loc="upper left", fontsize=7)
    space.view_init(elev=22, azim=-62)

    sphere.plot(*np.transpose([[-LIMIT, 0, 0], [LIMIT, 0, 0]]), color=AXIS_COLOURS[0], lw=1, ls=":", label="x axis: turns about x")
    projected = moves(sphere.plot([0, 0], [0, 0], [0, 0], color="tab:brown", lw=2.5, label="frames q(s), wall to aircraft, projected")[0])
    sphere.plot([0], [0], [0], "s", color="k", ms=6, label="wall: q(0) = 1")
    end_marker = moves(_marker(sphere, np.zeros(3), color="tab:orange", mec="k", ms=8, label="aircraft end q(1)"))
    bare_3d(sphere, "", limit=LIMIT)
    sphere_title = moves(sphere.set_title("", fontsize=10))
    sphere.legend(loc="upper left", fontsize=7)
    sphere.view_init(elev=25, azim=-50)

    def show(turn_degrees, untwist):
        state = belt_state(turn_degrees, untwist)
        ribbon.set_verts(_ribbon_quads(state["edges"]))
        edge.set_data_3d(*state["edges"][:, 0].T)
        aircraft.set_verts(state["aircraft"])
        phase = f"aircraft turned by {turn_degrees:.0f}° about x" if untwist == 0 else f"untwisting {untwist:.0%}, aircraft held still"
        space_title.set_text(phase)
        fine_frames = belt.ribbon_frames(np.deg2rad(turn_degrees), np.linspace(0, 1, CURVE_SAMPLES), untwist)
        projected.set_data_3d(*_clipped(stereographic.project(fine_frames)).T)
        _place(end_marker, stereographic.project(state["frames"][-1]))  # hidden at infinity (q(1) = −1)
        end = state["frames"][-1]
        written = ", ".join(f"{c:+.2f}" for c in np.round(end, 2) + 0.0)
        sphere_title.set_text(f"the ribbon's end: q(1) = ({written})\nlands {_where_it_lands(stereographic.project(end))}")

    return show


def draw_belt(turn_degrees=360.0, untwist=0.0, figure=None):
    """The ribbon from the wall to the aircraft, and its frames on the 3-sphere, projected.

    ``untwist`` is used only at 0° and 720°, where both ends can stay put while the ribbon
    untwists; at other turns the title says so and the twisted ribbon is drawn.
    """
    return belt_picture(figure)(turn_degrees, untwist)


def belt_picture(figure=None):
    """``draw_belt``'s wall, ribbon and aircraft, drawn once; returns ``show(turn_degrees, untwist)``,
    which moves them and returns the figure."""
    fig, (space, sphere) = panels(figure, (10, 4.6), "3d", "3d")
    show_frames = _belt_picture(space, sphere)

    def show(turn_degrees, untwist):
        turns = turn_degrees / 720.0
        can_untwist = abs(turns - round(turns)) < 1e-9
        show_frames(turn_degrees, untwist if can_untwist else 0.0)
        if untwist and not can_untwist:
            space.title.set_text(f"aircraft turned by {turn_degrees:g}°: no untwisting with\nboth ends held exists (it needs 720°)")
        return fig

    return show


def animate_belt(frames=20):
    """The aircraft turns by 720° about the ribbon, then the ribbon untwists with both ends held."""
    from matplotlib.animation import FuncAnimation

    schedule = belt_schedule(frames)
    fig, (space, sphere) = panels(plt.figure(dpi=ANIMATION_DPI), (9, 4.2), "3d", "3d")
    show = _belt_picture(space, sphere)

    def frame(n):
        show(*schedule[n])

    animation = FuncAnimation(fig, frame, frames=len(schedule), interval=300)
    plt.close(fig)  # shown through the animation only
    return animation


def _belt_controls():
    return {
        "turn_degrees": slider(360.0, 0.0, 720.0, 15.0, "aircraft turn (°)"),
        "untwist": slider(0.0, 0.0, 1.0, 0.05, "untwist"),
    }


# --- exercises -------------------------------------------------------------------------------


def inverse_symbols():
    """The symbols of the derive exercise: the shadow p = (x, y, z), real."""
    import sympy

    return sympy.symbols("x y z", real=True)



def check_inverse_projection(answer):
    """The point (w, x', y', z') of S³ whose shadow is p = (x, y, z): the learner's function
    ``point_of_shadow(x, y, z)`` returns it as four sympy expressions.

    Only the function is taken, never a value: its code is read, not switched off, and one that
    reads ``stereographic.unproject``, the inverse the exercise asks for, is refused. A list of
    four expressions (``list(unproject(...))`` pasted, or typed from the summary) could hide
    that call, so it is refused too.
    """
    import sympy

    if answer is Ellipsis:
        return None
    symbols = inverse_symbols()
    if not callable(answer) or isinstance(answer, sympy.Basic):
        return say(False, "give the function point_of_shadow itself, not its value: the check calls it with x, y, z and reads its code, "
                          "and a list of four expressions, however it was made, could be `stereographic.unproject`'s answer pasted in.")
    if calls(answer, {"unproject": stereographic.unproject}):
        return say(False, "your function calls quatedu's `stereographic.unproject`, the inverse this exercise asks you to derive. "
                          "Solve for the point yourself (where does the ray from −1 through (0, p) meet the sphere again?) and return it.")
    function = answer
    try:
        answer = function(*symbols)
    except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
        return say(False, f"your function raised {type(error).__name__}: {error}")
    if answer is Ellipsis or answer is None:
        return None  # its body is still the stub
    if _ignores_its_arguments(function, symbols):
        return say(False, "your function returns expressions in x, y, z whatever it is given: called with other symbols it still gives them. "
                          "It must compute the point from its own arguments, not hand back expressions made elsewhere.")
    given = answer  # as the learner's function returned it, for the messages
    try:
        answer = as_sympy_column(answer)
        # the same names without assumptions are welcome: read them as the real ones
        by_name = {str(s): s for s in symbols}
        answer = answer.subs({s: by_name[str(s)] for s in getattr(answer, "free_symbols", ()) if str(s) in by_name})
    except (sympy.SympifyError, TypeError, ValueError, SyntaxError, AttributeError):
        return say(False, f"give the four components (w, x', y', z') as a list of sympy expressions in x, y, z; got {answer!r}")
    x, y, z = symbols
    p = sympy.Matrix([x, y, z])
    r2 = x**2 + y**2 + z**2
    expected = sympy.Matrix([(1 - r2) / (1 + r2), *(2 * p / (1 + r2))])
    mistakes = [
        (sympy.Matrix([(1 - r2) / (1 + r2), *(p / (1 + r2))]), "the vector part is off by a factor 2: the point on the ray from −1 is −1 + λ(1, p) with λ = 2/(1 + |p|²), so v = 2p/(1 + |p|²). Check that your point has length 1."),
        (sympy.Matrix([(r2 - 1) / (1 + r2), *(2 * p / (1 + r2))]), "that is the inverse of the projection from +1: with the light at −1 the origin must come back as the identity, w = 1."),
        (sympy.Matrix([1 / sympy.sqrt(1 + r2), *(p / sympy.sqrt(1 + r2))]), "that is (1, p) normalised: the central projection from the centre, not the stereographic one from −1."),
    ]
    if not isinstance(answer, sympy.MatrixBase) or answer.shape != (4, 1):
        count = f"{len(answer)} components" if isinstance(answer, sympy.MatrixBase) else type(given).__name__
        return say(False, f"give four components (w, x', y', z'), a list of four sympy expressions; got {count}: {given!r}")
    slip = _inverse_slip(answer, symbols)
    if slip:  # named mistakes first: they teach more than the general diagnosis
        mistakes = [*mistakes, (answer, slip)]
    return check_expression(answer, expected, symbols, mistakes, what="your point")


def _ignores_its_arguments(function, symbols):
    """True when ``function``, called with fresh symbols, still returns expressions in ``symbols``:
    it hands back a value made elsewhere (``list(unproject(...))`` pasted in) instead of computing."""
    import sympy

    fresh = sympy.symbols("u_1 u_2 u_3", real=True)
    try:
        other = as_sympy_column(function(*fresh))
    except Exception:  # noqa: BLE001  (the learner's code: the call with x, y, z decides what to say)
        return False
    return bool(set(getattr(other, "free_symbols", ())) & set(symbols))


#: Shadows at which ``_inverse_slip`` tests a wrong point: the origin, a unit one, a far one.
_SLIP_POINTS = ((0.0, 0.0, 0.0), (0.6, -0.8, 0.0), (0.3, 0.5, -0.4), (2.0, -1.0, 3.0))


def _inverse_slip(answer, symbols):
    """What is wrong with a point that is not the inverse, in general terms: off the 3-sphere, or
    on it with another shadow. None when it is right at every test point (sympy decides then)."""
    for values in _SLIP_POINTS:
        try:
            point = np.array(answer.subs(dict(zip(symbols, values))).evalf(), dtype=float).ravel()
        except (TypeError, ValueError):
            return None  # not a number there: check_expression says so
        if not np.isclose(point @ point, 1.0, atol=1e-9):
            return (f"your point is not on the unit 3-sphere: at p = {values} it has w² + x'² + y'² + z'² = {point @ point:.4g}, not 1. "
                    "The point you want is where the ray from −1 meets the sphere again.")
        if np.isclose(point[0], -1.0, atol=1e-9):
            return (f"at p = {values} your point is −1, the light, whose shadow is at infinity, not p. "
                    "The point you want is the ray's second meeting with the sphere, not its start.")
        if not np.allclose(point[1:] / (1.0 + point[0]), values, atol=1e-9):
            return (f"your point is on the 3-sphere, but its shadow v/(1 + w) is not p: at p = {values} it is the shadow of another point. "
                    "It has to lie on the ray from −1 through (0, p).")
    return None


HALF_TURN_CHOICES = {
    "a": "(0, 0, 1) only",
    "b": "two points, (0, 0, 1) and (0, 0, −1): one for k, one for −k",
    "c": "infinity, where −1 lands",
    "d": "(0, 0, π): its angle times its axis, π ẑ",
}


def check_half_turn_landing(answer):
    """Where do the quaternions of the half turn about z land under the projection from −1?"""
    return check_choice(
        answer,
        "b",
        HALF_TURN_CHOICES,
        "The half turn about z has two quaternions, k = (0, 0, 0, 1) and −k. Both have w = 0, so p = v/(1 + 0) = v: "
        "k lands at (0, 0, 1) and −k at (0, 0, −1), both on the unit sphere of half turns. (q = −1 is the full turn, "
        "360°, and π ẑ, the angle times the axis, is the half turn's point in the rotation ball of a later section, another picture.)",
    )


def continuous_path_reference(quaternions):
    """Each quaternion's sign chosen to agree with the previous one's: the lift, without jumps."""
    path = [np.asarray(quaternions[0], float)]
    for q in np.asarray(quaternions, float)[1:]:
        path.append(-q if np.dot(q, path[-1]) < 0 else q)
    return np.array(path)


def lift_from_one(quaternions):
    """The continuous lift from +1 of paths of rotations, given by quaternions of any signs.

    ``quaternions`` (..., samples, 4), one path per leading index, each sample's sign as a
    converter hands it over; the path starts at a quaternion of the identity. Each sign is
    chosen to follow the one before, as in ``continuous_path_reference``, for many paths at
    once, and the first is +1. (Exercise 3 asks for this by hand: its checker refuses a repair
    that calls it.)
    """
    quaternions = np.asarray(quaternions, float)
    steps = np.sign(np.sum(quaternions[..., 1:, :] * quaternions[..., :-1, :], axis=-1))
    signs = np.concatenate([np.ones(steps.shape[:-1] + (1,)), np.cumprod(steps, axis=-1)], axis=-1)
    return (signs * np.sign(quaternions[..., :1, 0]))[..., None] * quaternions


def continuous_path_buggy(quaternions):
    """The common bug: make w ≥ 0 at every frame, which jumps where w changes sign."""
    path = []
    for q in np.asarray(quaternions, float):
        path.append(-q if q[0] < 0 else q)
    return np.array(path)


def continuous_path_from_first(quaternions):
    """A second slip: compare each sign with the first quaternion, not with the previous one."""
    first = np.asarray(quaternions[0], float)
    return np.array([-q if np.dot(q, first) < 0 else q for q in np.asarray(quaternions, float)])


def continuous_path_from_input(quaternions):
    """A third slip: compare each sign with the previous quaternion as given, not as repaired."""
    quaternions = np.asarray(quaternions, float)
    return np.array([quaternions[0], *(-q if np.dot(q, before) < 0 else q for before, q in zip(quaternions[:-1], quaternions[1:]))])


def continuous_path_cases():
    """Quaternion paths as a matrix-to-quaternion converter hands them over: each with w ≥ 0."""
    def from_matrices(axis, degrees, count):
        q = rotation.from_axis_angle(axis, np.deg2rad(np.linspace(0, degrees, count)))
        return rotation.from_matrix(rotation.to_matrix(q))  # Shepperd: the sign is lost, w >= 0

    start = rotation.from_axis_angle([0, 1, 0], np.deg2rad(150))
    wandering = algebra.multiply(ball_path(np.linspace(0, 4 * np.pi, 49), 0.5), start)
    return [
        ("the ball's path (tilted axis, 0 to 720°) after a 150° turn about y", (rotation.from_matrix(rotation.to_matrix(wandering)),)),
        ("a 720° turn about z in 30° steps", (from_matrices([0, 0, 1], 720, 25),)),
        ("a 360° turn about (1, 1, 0) in 20° steps", (from_matrices([1, 1, 0], 360, 19),)),
    ]


def continuous_path_toggle_at_zero(quaternions):
    """A repair of the exact case only: toggle the sign after each sample where w is exactly 0.

    It passes the two fixed-axis cases, whose samples land on the half turns, and hands back
    the ball's path, which crosses w = 0 between samples, as the bug did."""
    path, sign = [], 1.0
    for q in np.asarray(quaternions, float):
        path.append(sign * q)
        if abs(q[0]) < 1e-9:  # the true w changes sign here, so every later sign flips
            sign = -sign
    return np.array(path)


#: What the debug exercise's repair may not call: the lifts this module (and the library) already has.
_READY_MADE_LIFTS = {
    "lift_from_one": lift_from_one,
    "continuous_path_reference": continuous_path_reference,
    "_consistent_keys": interpolate._consistent_keys,  # squad's own sign alignment
}


def check_continuous_path(function):
    """A repair of ``continuous_path_buggy``: the path of quaternions must never jump.

    A path that is not made of the input's rotations (a constant, a normalisation forgotten,
    a component changed) is refused first, with that said: a repair may only change signs.
    A repair that calls a ready-made lift (this module's ``lift_from_one`` or its reference,
    which the chapter uses above the exercise) is refused: its code is read, not run.
    """
    if callable(function):
        used = calls(function, _READY_MADE_LIFTS)  # read, never run: aliases, partials, defaults, own helpers
        if used:
            return say(False, f"your repair calls {', '.join(f'`{name}`' for name in sorted(used))}, a ready-made lift that does the repair for you. "
                              "Write the sign choice yourself: compare each quaternion with the one before it in your path.")
        for description, (quaternions,) in continuous_path_cases():
            try:
                output = np.asarray(function(quaternions.copy()), dtype=float)
            except Exception:  # noqa: BLE001  (the learner's code: check_function reports it)
                break
            if output.shape != quaternions.shape:
                break  # check_function names the shape
            dots = np.abs(np.sum(output * quaternions, axis=-1))
            if not np.allclose(dots, 1.0, atol=1e-6):
                first = int(np.argmax(~np.isclose(dots, 1.0, atol=1e-6)))
                return say(False, f"{description}: at frame {first} your path is not the quaternion handed over nor its negative. "
                                  "A repair may only choose each quaternion's sign, q or −q (the same rotation): it must not change the rotations.")
    return check_function(
        function,
        continuous_path_reference,
        continuous_path_cases(),
        [
            (continuous_path_buggy, "your path keeps w ≥ 0 at every frame, as the converter handed it over: it jumps from q to −q wherever the true w changes sign. The sign has to follow the path, not a fixed rule about w."),
            (continuous_path_from_input, "you compared each quaternion with the previous one as it came in, not with the previous one of your repaired path: once a sign has been flipped, the next comparison must be with the flipped quaternion."),
            (continuous_path_from_first, "you compared each quaternion with the first one: once the path has turned more than 180° from its start, that comparison flips signs that were right."),
        ],
        as_rotation=True,
        what="your path",
    )


#: Where exercise 4 runs the learner's ``shadow_distance(t)``: the 90° turn of the old question, the
#: identity, a half turn (both partners on the unit sphere), turns past the half turn, where the
#: quaternion with w ≥ 0 is −q(t), and the full turn, whose quaternion with w ≥ 0 is 1 itself.
SHADOW_DISTANCE_CASES = [
    ("t = 90°", (np.pi / 2,)),
    ("t = 0, the identity", (0.0,)),
    ("t = 30°", (np.pi / 6,)),
    ("t = 180°, a half turn", (np.pi,)),
    ("t = 270°", (1.5 * np.pi,)),
    ("t = 330°", (11 * np.pi / 6,)),
    ("t = 360°, the full turn", (2 * np.pi,)),
]


def shadow_distance_reference(t):
    """|p| of the quaternion with w ≥ 0 of the turn by t ∈ [0, 2π]: tan(t/4) up to the half turn,
    then its partner −q(t) = q(t − 2π), at tan((2π − t)/4)."""
    return np.tan(min(t, 2 * np.pi - t) / 4)


def _tan_quarter_always(t):
    return np.tan(t / 4)


#: The slips of exercise 4, as functions of t: each is wrong on some case.
SHADOW_DISTANCE_MISTAKES = [
    (_tan_quarter_always, "past the half turn cos(t/2) < 0: the quaternion with w ≥ 0 is then −q(t) = q(t − 360°), the partner, which lands at tan((360° − t)/4), inside the unit sphere."),
    (lambda t: 1 / np.tan(t / 4) if t else np.inf, "that is where −q(t) lands, at cot(t/4): up to the half turn the quaternion with w ≥ 0 is q(t) itself."),
    (lambda t: np.tan(min(t, 2 * np.pi - t) / 2), "that is tan(t/2): the quaternion holds half the angle, and the projection halves it again, tan(t/4)."),
    (lambda t: np.tan(t / 2), "that is tan(t/2): the quaternion holds half the angle, and the projection halves it again, tan(t/4)."),
    (lambda t: min(t, 2 * np.pi - t), "that is the angle itself, the length of the rotation vector: the ball's picture, not the projection."),
    (lambda t: abs(np.sin(t / 2)), "that is |v| = |sin(t/2)|, the length of the vector part: the shadow is v/(1 + w), so divide by 1 + w."),
    (lambda t: 1 / (1 + abs(np.cos(t / 2))), "that is 1/(1 + w) alone: the shadow is v/(1 + w), and |v| = |sin(t/2)| is not 1."),
    (lambda t: np.tan(min(np.deg2rad(t), 2 * np.pi - np.deg2rad(t)) / 4), "you converted t as if it were degrees: it is already in radians."),
]

#: What exercise 4 rebuilds, so its function may not call it: the projection and the quaternion of the turn.
#: A converter run on a matrix written by hand (``from_matrix``) hands over the quaternion with w ≥ 0, the
#: sign the exercise is about; the other builders, this module's path points and its reference hand over q.
READY_MADE_SHADOWS = {"project", "shadow", "rotation_path", "rotation_path_points", "from_axis_angle", "from_rotation_vector",
                      "from_matrix", "from_euler", "slerp", "slerp_by_powers", "nlerp", "AngleAxis", "Rotation",
                      "shadow_distance_reference", "exp", "power"}  # quatedu's exp and power of k (numpy's are not read as these)


def check_shadow_distance(function):
    """The learner's ``shadow_distance(t)``: how far from the origin the quaternion with w ≥ 0 of the
    turn by t (radians, 0 ≤ t ≤ 2π) about a unit axis lands, written from cos(t/2), sin(t/2) and
    v/(1 + w), without calling the projection or building q with the library."""
    if function is Ellipsis:
        return None
    if callable(function):
        shortcut = library_shortcut(function, READY_MADE_SHADOWS, "write w and |v| of the quaternion with w ≥ 0 from t yourself, and its shadow's length |v|/(1 + w).")
        if function is shadow_distance_reference:
            shortcut = "that is this chapter's own reference answer, handed in: write w and |v| of the quaternion with w ≥ 0 from t yourself, and its shadow's length |v|/(1 + w)."
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, SHADOW_DISTANCE_CASES):
            return say(False, "your function gives the same distance for every t: a number copied from one turn answers that turn only.")
    with np.errstate(divide="ignore", invalid="ignore"):  # v/(1 + w) at the full turn is the learner's own inf, named below
        return check_function(function, shadow_distance_reference, SHADOW_DISTANCE_CASES, SHADOW_DISTANCE_MISTAKES, what="your distance")


def _ball_either_half_turn(function):
    """The learner's function, with a half turn's point taken as the reference's: ±π n̂ are one rotation."""
    def read(axis, angle):
        point = np.asarray(function(axis, angle), dtype=float)
        if point.shape == (3,) and np.isclose(abs(np.remainder(angle, 2 * np.pi) - np.pi), 0) and np.allclose(point, -np.pi * np.asarray(axis)):
            return -point
        return point
    return read


def ball_point_reference(axis, angle):
    """θ n̂ with θ = angle brought into (−π, π] by whole turns: the point of the rotation ball."""
    theta = np.pi - np.remainder(np.pi - angle, 2 * np.pi)  # π stays π
    return theta * np.asarray(axis, dtype=float)


#: Where exercise 5 runs ``ball_point(axis, angle)``: the 270° of the old question, an ordinary
#: turn, turns that one subtraction of 360° does not bring into the ball (630°, −270°), a half
#: turn (on the boundary: ±π n̂ alike), the identity and the full turn (the centre).
BALL_POINT_CASES = [
    ("270° about z", ([0.0, 0.0, 1.0], 1.5 * np.pi)),
    ("90° about x", ([1.0, 0.0, 0.0], np.pi / 2)),
    ("5 rad about (0.6, 0, 0.8)", ([0.6, 0.0, 0.8], 5.0)),
    ("630° about z", ([0.0, 0.0, 1.0], 3.5 * np.pi)),
    ("−270° about y", ([0.0, 1.0, 0.0], -1.5 * np.pi)),
    ("180° about y, a half turn", ([0.0, 1.0, 0.0], np.pi)),
    ("0, the identity", ([1.0, 0.0, 0.0], 0.0)),
    ("360° about x, the full turn", ([1.0, 0.0, 0.0], 2 * np.pi)),
]

BALL_POINT_MISTAKES = [
    (lambda axis, angle: angle * np.asarray(axis, float), "that is angle × axis as given: a point of the ball has |θ| ≤ π, so bring the angle into (−180°, 180°] by whole turns (270° about z is 90° about −z)."),
    (lambda axis, angle: (angle - 2 * np.pi if angle > np.pi else angle) * np.asarray(axis, float), "one subtraction of 360° is not enough for every angle (630°), and a negative angle (−270°) needs 360° added: bring it into (−180°, 180°] by whole turns."),
    (lambda axis, angle: ball_point_reference(axis, angle) / 2, "that is half the angle, as a quaternion holds it: a rotation vector holds the whole angle θ."),
    (lambda axis, angle: -ball_point_reference(axis, angle), "that is the opposite turn: θ n̂ with θ brought into the ball keeps its sign (270° about z is −90° about z)."),
    (lambda axis, angle: np.rad2deg(ball_point_reference(axis, angle)), "that looks like degrees: rotation vectors are in radians."),
]

#: What exercise 5 rebuilds, so its function may not call it: the rotation vector, from any library.
#: ``twist_angle`` (the signed twist about the axis), ``angular_velocity`` over one second and ``AngleAxis`` read
#: back from a quaternion each hand the angle over already brought into (−π, π]; so does this module's reference.
READY_MADE_BALL_POINTS = {"to_rotation_vector", "to_axis_angle", "log", "Rotation", "as_rotvec", "ball_points", "from_matrix",
                          "twist_angle", "swing_twist", "angular_velocity", "AngleAxis", "ball_point_reference"}


def check_ball_point(function):
    """The learner's ``ball_point(axis, angle)``: the point of the rotation ball (|θ| ≤ π) of the turn
    by ``angle`` (radians, any value) about the unit ``axis``, without the library's rotation vector."""
    if function is Ellipsis:
        return None
    if callable(function):
        shortcut = library_shortcut(function, READY_MADE_BALL_POINTS, "bring the angle into (−π, π] yourself and multiply the axis by it.")
        if function is ball_point_reference:
            shortcut = "that is this chapter's own reference answer, handed in: bring the angle into (−π, π] yourself and multiply the axis by it."
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, BALL_POINT_CASES):
            return say(False, "your function gives the same point for every turn: a point copied from one turn answers that turn only.")
        try:
            untried = all(function(*args) is None for _, args in BALL_POINT_CASES)
        except Exception:  # noqa: BLE001  (check_function reports the learner's error)
            untried = False
        if not untried:
            function = _ball_either_half_turn(function)
    return check_function(function, ball_point_reference, BALL_POINT_CASES, BALL_POINT_MISTAKES, what="your point")


DEMOS = {
    "shadows": Demo(draw_shadows, _shadow_controls, shadows_picture, moving=("angle_degrees", "azimuth_degrees")),
    "three_sphere": Demo(draw_three_sphere, _three_sphere_controls, three_sphere_picture, moving=("angle_degrees",)),
    "left_multiplication": Demo(draw_left_multiplication, _left_multiplication_controls, left_multiplication_picture, moving=("angle_degrees",)),
    "rotation_ball": Demo(draw_rotation_ball, _ball_controls, rotation_ball_picture, moving=("angle_degrees",)),
    "belt": Demo(draw_belt, _belt_controls, belt_picture, moving=("turn_degrees", "untwist")),
}


def shadows_demo():
    """An angle (and an azimuth) moving a point of the circle and of the 2-sphere, with their shadows."""
    return DEMOS["shadows"].widget()


def three_sphere_demo():
    """Axis and angle (0 to 720°): the point of q in the projected 3-sphere, and the aircraft turned by q."""
    return DEMOS["three_sphere"].widget()


def left_multiplication_demo():
    """Left-multiply all of S³ by a turn a: the projected picture moves, circles stay circles."""
    return DEMOS["left_multiplication"].widget()


def rotation_ball_demo():
    """A continuous path of rotations in the rotation ball, and its quaternion components beside."""
    return DEMOS["rotation_ball"].widget()


def belt_demo():
    """The belt trick by sliders: the aircraft's turn, and the untwisting (only at 0° and 720°)."""
    return DEMOS["belt"].widget()
