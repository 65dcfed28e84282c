"""Every figure the chapters draw. Drawing only: the mathematics comes from quatedu.

Each ``draw_*`` function is a plain function of its arguments that makes a new figure
and returns it, so the widgets call it on every slider move, a test calls it
headlessly, and a chapter calls it once for a static picture. Style (sizes, fonts)
comes from ``notebooks/matplotlibrc``.
"""

import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from . import algebra, rotation
from .quaternion import Quaternion

IDENTITY_ROTATION = rotation.IDENTITY

AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")  # x, y, z, as in most 3-D software

# A letter F: it has no symmetry, so every rotation or reflection of it shows.
LETTER_F = np.array(
    [[0, 0], [0.25, 0], [0.25, 0.45], [0.6, 0.45], [0.6, 0.65], [0.25, 0.65],
     [0.25, 0.8], [0.75, 0.8], [0.75, 1.0], [0, 1.0], [0, 0]]
)


def aircraft_triangles():
    """A small paper aircraft as triangles, shape (n, 3, 3): nose +x, left wing +y, up +z.

    Its own axes are the aircraft axes: longitudinal x (roll), lateral y (pitch),
    vertical z (yaw), right-handed with z up. So a positive yaw turns the nose to the
    left, a positive pitch turns it *down*, and a positive roll lifts the left wing.
    """
    nose, tail = [1.0, 0, 0], [-0.7, 0, 0]
    left_wing, right_wing = [-0.5, 0.8, 0], [-0.5, -0.8, 0]
    fin_top, fin_root = [-0.7, 0, 0.45], [-0.3, 0, 0]
    return np.array(
        [
            [nose, left_wing, tail],
            [nose, tail, right_wing],
            [tail, fin_root, fin_top],
        ]
    )


AIRCRAFT_FACE_COLOURS = ("tab:orange", "tab:cyan", "tab:gray")


def draw_complex_rotation(angle):
    """The letter F turned by multiplying every point by e^{iθ} (θ = ``angle``, radians)."""
    turn = np.exp(1j * angle)
    points = LETTER_F[:, 0] + 1j * LETTER_F[:, 1]
    turned = turn * points
    fig, ax = plt.subplots(figsize=(5, 5))
    circle = np.exp(1j * np.linspace(0, 2 * np.pi, 200))
    ax.plot(circle.real, circle.imag, color="0.85", lw=1)
    ax.fill(points.real, points.imag, color="0.8", label="z")
    ax.fill(turned.real, turned.imag, color="tab:blue", alpha=0.8, label=r"$e^{i\theta} z$")
    arc = np.exp(1j * np.linspace(0, angle, 50)) * 0.3
    ax.plot(arc.real, arc.imag, color="tab:red")
    ax.plot([0, turn.real], [0, turn.imag], color="tab:red", lw=1.5)
    ax.set(
        xlim=(-1.3, 1.3), ylim=(-1.3, 1.3), aspect="equal", xlabel="real", ylabel="imaginary",
        title=rf"$\theta$ = {np.rad2deg(angle):.0f}°,  $e^{{i\theta}}$ = {turn.real:.3f} {turn.imag:+.3f}i",
    )
    ax.axhline(0, color="0.6", lw=0.5)
    ax.axvline(0, color="0.6", lw=0.5)
    ax.legend(loc="lower left")
    return fig


UNIT_NAMES = ("1", "i", "j", "k")


def draw_product(p_text, q_text):
    """The product p q of two typed quaternions, and where it sits in Hamilton's table.

    ``p_text`` and ``q_text`` are written like ``"i"``, ``"-k"`` or ``"1 + 2i - 3j + 0.5k"``.
    When both are ±1, ±i, ±j or ±k, the table cell of the product is highlighted.
    """
    fig, (table_ax, text_ax) = plt.subplots(1, 2, figsize=(9, 4), width_ratios=(1.2, 1))
    units = np.eye(4)
    table_ax.set_axis_off()
    cells = [[str(Quaternion.from_array(algebra.multiply(a, b))) for b in units] for a in units]
    table = table_ax.table(
        cellText=cells, rowLabels=UNIT_NAMES, colLabels=UNIT_NAMES, loc="center", cellLoc="center"
    )
    table.scale(1, 2)
    table_ax.set_title("row × column")
    text_ax.set_axis_off()
    try:
        p, q = Quaternion.parse(p_text), Quaternion.parse(q_text)
    except ValueError as error:
        text_ax.text(0, 0.5, str(error), wrap=True, color="tab:red")
        return fig
    row, column = _unit_index(p), _unit_index(q)
    if row is not None and column is not None:
        table[row + 1, column].set_facecolor("gold")
    lines = [
        f"p = {p}",
        f"q = {q}",
        "",
        f"p q = {p * q}",
        f"q p = {q * p}",
        "",
        f"|p| |q| = {float(p.norm() * q.norm()):.4g},  |p q| = {float((p * q).norm()):.4g}",
    ]
    text_ax.text(0, 0.9, "\n".join(lines), va="top", family="monospace")
    return fig


def _unit_index(q):
    """0-3 when q is ±1, ±i, ±j or ±k (the sign ignored), else None."""
    components = np.asarray(q.components, float)
    nonzero = np.flatnonzero(components)
    if len(nonzero) == 1 and abs(components[nonzero[0]]) == 1:
        return int(nonzero[0])
    return None


def _setup_3d(ax, title, limit=1.1):
    ax.set(xlim=(-limit, limit), ylim=(-limit, limit), zlim=(-limit, limit), title=title)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")


def draw_body(ax, q, alpha=1.0, axes_length=0.9):
    """Draw the aircraft and its own axes turned by q into an existing 3-D axes."""
    triangles = rotation.rotate(q, aircraft_triangles())
    colours = AIRCRAFT_FACE_COLOURS if alpha == 1.0 else ["0.8"] * 3
    ax.add_collection3d(Poly3DCollection(triangles, facecolors=colours, edgecolor="k", lw=0.5, alpha=alpha))
    if alpha == 1.0:
        for axis, colour in zip(np.eye(3), AXIS_COLOURS):
            tip = rotation.rotate(q, axis * axes_length)
            ax.plot(*np.transpose([[0, 0, 0], tip]), color=colour, lw=2)


def draw_rotation(axis_x, axis_y, axis_z, angle_degrees):
    """The aircraft turned by q (left) and by −q (right): one rotation, two quaternions.

    The axis is (axis_x, axis_y, axis_z), the angle in degrees (the slider's unit);
    the grey ghost is the aircraft before the turn.
    """
    axis = np.array([axis_x, axis_y, axis_z], float)
    if not np.any(axis):
        axis = np.array([0.0, 0.0, 1.0])  # a zero axis has no direction: show the z axis
    q = rotation.from_axis_angle(axis, np.deg2rad(angle_degrees))
    fig = plt.figure(figsize=(10, 5))
    direction = axis / np.linalg.norm(axis)
    for n, (quaternion, name) in enumerate(((q, "q"), (-q, "−q"))):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d")
        draw_body(ax, IDENTITY_ROTATION, alpha=0.25)
        draw_body(ax, quaternion)
        ax.plot(*np.transpose([-1.1 * direction, 1.1 * direction]), color="k", ls="--", lw=1)
        written = ", ".join(f"{c:+.3f}" for c in quaternion)
        _bare_3d(ax, f"{name} = ({written})")
    fig.suptitle(f"{angle_degrees:.0f}° about ({axis_x:g}, {axis_y:g}, {axis_z:g}): q and −q turn it alike")
    return fig


# --- chapter 4: Euler angles ----------------------------------------------------------------

AIRCRAFT_AXES = (
    ("roll: longitudinal x", [1, 0, 0]),
    ("pitch: lateral y", [0, 1, 0]),
    ("yaw: vertical z", [0, 0, 1]),
)


def _bare_3d(ax, title, limit=1.1):
    """A 3-D axes without ticks (faster to draw, easier to read on a projector)."""
    _setup_3d(ax, title, limit)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_zticks([])


def draw_aircraft_axes():
    """The aircraft with its three axes named: roll about x, pitch about y, yaw about z."""
    fig = plt.figure(figsize=(6, 5))
    ax = fig.add_subplot(projection="3d")
    draw_body(ax, IDENTITY_ROTATION, axes_length=1.0)
    for (name, axis), colour in zip(AIRCRAFT_AXES, AXIS_COLOURS):
        ax.text(*(1.08 * np.asarray(axis, float)), name, color=colour)
    _bare_3d(ax, "the aircraft's own axes")
    ax.view_init(elev=25, azim=-60)
    return fig


def draw_euler_explorer(seq, first, second, third):
    """The aircraft turned by three Euler angles (degrees) in the convention ``seq``.

    The quaternion and the matrix are printed beside it.
    """
    from . import euler

    angles = np.array([first, second, third], float)
    q = euler.from_euler(angles, seq, degrees=True)
    R = rotation.to_matrix(q)
    fig = plt.figure(figsize=(10, 4.5))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    draw_body(ax, IDENTITY_ROTATION, alpha=0.25)
    draw_body(ax, q)
    kind = "extrinsic (world axes)" if seq.islower() else "intrinsic (body axes)"
    _bare_3d(ax, f"'{seq}' {kind}: ({first:g}°, {second:g}°, {third:g}°)")
    text = fig.add_subplot(1, 2, 2)
    text.set_axis_off()
    matrix_rows = "\n".join("  [" + "  ".join(f"{v:+.3f}" for v in row) + "]" for row in R)
    text.text(
        0,
        0.95,
        f"q = ({', '.join(f'{c:+.4f}' for c in q)})\n\nR =\n{matrix_rows}",
        va="top",
        family="monospace",
    )
    return fig


# --- chapter 5: gimbal lock -------------------------------------------------------------------

#: The rings of the gimbal: (name, local normal axis, radius); outer to inner, for 'ZYX'.
GIMBAL_RINGS = (("yaw", 2, 1.55), ("pitch", 1, 1.35), ("roll", 0, 1.15))
GIMBAL_COLOURS = ("tab:blue", "tab:green", "tab:red")


def gimbal_ring_orientations(yaw, pitch, roll):
    """The orientation of each ring of a 'ZYX' gimbal (radians), outer to inner.

    The yaw ring turns about the world z axis; the pitch ring inside it about the
    yawed y axis; the roll ring inside that, carrying the aircraft, about its own x.
    """
    yaw_turn, pitch_turn, roll_turn = (
        rotation.from_axis_angle(axis, angle) for axis, angle in zip(np.eye(3)[::-1], (yaw, pitch, roll))
    )
    pitch_ring = algebra.multiply(yaw_turn, pitch_turn)
    return yaw_turn, pitch_ring, algebra.multiply(pitch_ring, roll_turn)


def _ring_points(q, normal_axis, radius, count=80):
    angle = np.linspace(0, 2 * np.pi, count)
    others = [a for a in range(3) if a != normal_axis]
    circle = np.zeros((count, 3))
    circle[:, others[0]] = radius * np.cos(angle)
    circle[:, others[1]] = radius * np.sin(angle)
    return rotation.rotate(q, circle)


def _draw_gimbal_into(ax, yaw, pitch, roll):
    orientations = gimbal_ring_orientations(yaw, pitch, roll)
    for (name, normal, radius), q, colour in zip(GIMBAL_RINGS, orientations, GIMBAL_COLOURS):
        ring = _ring_points(q, normal, radius)
        ax.plot(*ring.T, color=colour, lw=3, label=f"{name} ring")
        ax.plot(*ring[0], "o", color=colour)  # a mark, so the ring's own turn shows
    draw_body(ax, orientations[-1])


def draw_gimbal(yaw, pitch, roll):
    """Three nested rings carrying the aircraft (angles in degrees), and det J against pitch.

    At pitch ±90° the roll ring lies in the plane of the yaw ring: their axes coincide,
    and yaw and roll make the same motion.
    """
    from .euler import euler_rate_jacobian

    fig = plt.figure(figsize=(11, 4.8))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    _draw_gimbal_into(ax, *np.deg2rad([yaw, pitch, roll]))
    _bare_3d(ax, f"yaw {yaw:g}°, pitch {pitch:g}°, roll {roll:g}°", limit=1.6)
    ax.legend(loc="upper left", fontsize=9)
    curve = fig.add_subplot(1, 2, 2)
    pitches = np.linspace(-90, 90, 181)
    dets = np.linalg.det(euler_rate_jacobian(np.stack([np.full(181, yaw), pitches, np.full(181, roll)], -1), "ZYX", degrees=True))
    here = float(np.linalg.det(euler_rate_jacobian([yaw, pitch, roll], "ZYX", degrees=True)))
    curve.plot(pitches, dets, color="0.4")
    curve.plot([pitch], [here], "o", color="tab:red", ms=10)
    curve.axhline(0, color="0.8", lw=1)
    curve.set(xlabel="pitch (°)", ylabel="det J", title=f"det J = {here:+.3f}  (0: gimbal lock)", xlim=(-95, 95))
    return fig


def _nose_paths(pitch, turn, steps=30):
    """Nose directions as the 'turn' grows from 0: Euler yaw angle, and a local yaw."""
    from .euler import from_euler

    turns = np.linspace(0, turn, steps)
    by_euler = from_euler(np.stack([turns, np.full(steps, pitch), np.zeros(steps)], -1), "ZYX", degrees=True)
    pitched = from_euler([0, pitch, 0], "ZYX", degrees=True)
    by_quaternion = algebra.multiply(pitched, rotation.from_axis_angle([0, 0, 1], np.deg2rad(turns)))
    nose = np.array([1.0, 0, 0])
    return by_euler, by_quaternion, rotation.rotate(by_euler, nose), rotation.rotate(by_quaternion, nose)


def draw_local_turns(pitch, turn):
    """Pitched by ``pitch`` degrees (−90 is nose straight up), yaw by ``turn`` degrees, two ways.

    Left: add ``turn`` to the Euler yaw angle (a turn about the world's vertical).
    Right: turn by a quaternion about the aircraft's own vertical axis, q ← q q_z.
    The dotted line is the path of the nose.
    """
    fig = plt.figure(figsize=(10, 4.8))
    _draw_local_turns_into(fig, pitch, turn)
    return fig


def _draw_local_turns_into(fig, pitch, turn):
    by_euler, by_quaternion, euler_nose, quaternion_nose = _nose_paths(pitch, turn)
    titles = (f"Euler: yaw angle += {turn:.0f}°", f"quaternion: local yaw {turn:.0f}°")
    for n, (path, nose, title) in enumerate(zip((by_euler, by_quaternion), (euler_nose, quaternion_nose), titles)):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d")
        draw_body(ax, path[-1])
        ax.plot(*(1.05 * nose).T, ":", color="k", lw=2)
        _bare_3d(ax, title)
        ax.view_init(elev=20, azim=-50)
    fig.suptitle(f"pitch {pitch:.0f}° (−90°: nose straight up), then trying to yaw")


def animate_gimbal_lock(pitch=-90, turn=60, frames=16):
    """An animation of ``draw_local_turns`` as the turn grows: plays without a kernel.

    Returns the matplotlib FuncAnimation; ``show_animation`` embeds it in a page.
    """
    from matplotlib.animation import FuncAnimation

    fig = plt.figure(figsize=(8, 4))

    def frame(n):
        fig.clear()
        _draw_local_turns_into(fig, pitch, turn * n / (frames - 1))

    animation = FuncAnimation(fig, frame, frames=frames, interval=120)
    plt.close(fig)  # shown through the animation only
    return animation


def show_animation(animation):
    """The animation as self-contained HTML and JavaScript (controls included, no kernel needed)."""
    from IPython.display import HTML

    return HTML(animation.to_jshtml())


# --- chapter 6: interpolation -----------------------------------------------------------------


def _preset_pairs():
    turn = rotation.from_axis_angle
    tilted = turn([1, 0, 0], np.deg2rad(30))
    return {
        "quarter turn about z": (IDENTITY_ROTATION, turn([0, 0, 1], np.pi / 2)),
        "half turn about z (180°)": (IDENTITY_ROTATION, turn([0, 0, 1], np.pi)),
        "150° about (1, 1, 0), from a tilt": (tilted, algebra.multiply(tilted, turn([1, 1, 0], np.deg2rad(150)))),
        "21° about z, stored as −q": (IDENTITY_ROTATION, -turn([0, 0, 1], np.deg2rad(21))),
    }


#: Named pairs of orientations (q0, q1) for the interpolation demos.
INTERPOLATION_PRESETS = _preset_pairs()
INTERPOLANT_COLOURS = {"lerp": "tab:gray", "nlerp": "tab:orange", "slerp": "tab:blue"}


def _interpolants(q0, q1, t, shortest):
    from . import interpolate

    if shortest and algebra.dot(q0, q1) < 0:
        q1 = -q1  # lerp has no shortest flag of its own: give it the same end as the others
    return {
        "lerp": interpolate.lerp(q0, q1, t),
        "nlerp": interpolate.nlerp(q0, q1, t, shortest=shortest),
        "slerp": interpolate.slerp(q0, q1, t, shortest=shortest),
    }


def _sphere(ax):
    around = np.linspace(0, 2 * np.pi, 60)
    for height in np.linspace(-0.8, 0.8, 5):  # a few circles of latitude, and the equator
        radius = np.sqrt(1 - height**2)
        ax.plot(radius * np.cos(around), radius * np.sin(around), height, color="0.85", lw=0.6)


def draw_interpolation(pair, t, shortest=True):
    """lerp, nlerp and slerp between a preset pair of orientations, at parameter ``t``.

    Left: the path of the nose tip on the unit sphere, with a dot every 0.1 of t for
    nlerp and slerp (the same path, spaced differently), and the aircraft at t by slerp.
    Middle: the length |q(t)|. Right: the angular speed, with the mean dashed.
    """
    from .interpolate import angular_speed

    q0, q1 = INTERPOLATION_PRESETS[pair]
    samples = np.linspace(0, 1, 201)
    paths = _interpolants(q0, q1, samples, shortest)
    now = _interpolants(q0, q1, t, shortest)
    fig = plt.figure(figsize=(12, 4.2))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    _sphere(ax)
    nose = np.array([1.0, 0, 0])
    ax.plot(*rotation.rotate(paths["slerp"], nose).T, color="k", lw=1)
    tenths = np.linspace(0, 1, 11)
    for name in ("nlerp", "slerp"):
        dots = rotation.rotate(_interpolants(q0, q1, tenths, shortest)[name], nose)
        ax.plot(*dots.T, "o", color=INTERPOLANT_COLOURS[name], ms=5, label=f"{name}, every 0.1")
    draw_body(ax, now["slerp"], axes_length=0.6)
    _bare_3d(ax, f"t = {t:.2f}")
    ax.legend(loc="upper left", fontsize=9)

    lengths = fig.add_subplot(1, 3, 2)
    for name, path in paths.items():
        lengths.plot(samples, algebra.norm(path), color=INTERPOLANT_COLOURS[name], label=name)
    lengths.axvline(t, color="tab:red", lw=1)
    lengths.set(xlabel="t", ylabel="|q(t)|", title="lerp leaves the sphere", ylim=(0, 1.1))
    lengths.set(xticks=[0, 0.5, 1], yticks=[0, 0.5, np.cos(np.pi / 4), 1], yticklabels=["0", "0.5", "0.707", "1"])
    lengths.legend(loc="lower left")

    speeds = fig.add_subplot(1, 3, 3)
    total = float(rotation.angle_between(paths["slerp"][0], paths["slerp"][-1])) if shortest else None
    for name in ("nlerp", "slerp"):
        speed, middle = angular_speed(paths[name], samples)
        speeds.plot(middle, np.degrees(speed), color=INTERPOLANT_COLOURS[name], label=name + (" (= lerp)" if name == "nlerp" else ""))
    if total is not None:
        speeds.axhline(np.degrees(total), color="0.6", ls="--", lw=1, label="mean")
    speeds.axvline(t, color="tab:red", lw=1)
    speeds.set(xlabel="t", ylabel="angular speed (° per unit t)", title="slerp turns at constant speed")
    speeds.set_ylim(bottom=0)
    speeds.set_xticks([0, 0.5, 1])
    speeds.yaxis.set_major_locator(plt.MaxNLocator(4))
    speeds.legend(loc="lower center", fontsize=9)
    fig.subplots_adjust(left=0.02, right=0.98, wspace=0.3, bottom=0.13)
    return fig


def unit_formula_matrix(q):
    """The matrix formula that assumes |q| = 1 (1 − 2(y² + z²), …), applied to any q as it is.

    This is what code without normalisation does (the source tutorial's ``getMatrix``
    among it): for a non-unit q, such as a lerp, the result is not a rotation.
    """
    w, x, y, z = np.moveaxis(np.asarray(q, float), -1, 0)
    return np.moveaxis(
        np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
            ]
        ),
        (0, 1),
        (-2, -1),
    )


def animate_interpolation(pair="half turn about z (180°)", frames=16):
    """lerp (used as if it were unit), nlerp and slerp side by side, as a jshtml-ready animation."""
    from matplotlib.animation import FuncAnimation

    q0, q1 = INTERPOLATION_PRESETS[pair]
    fig = plt.figure(figsize=(10, 3.8))
    axes = [fig.add_subplot(1, 3, n + 1, projection="3d") for n in range(3)]
    triangles = aircraft_triangles()

    def frame(n):
        t = n / (frames - 1)
        current = _interpolants(q0, q1, t, True)
        for ax, name in zip(axes, ("lerp", "nlerp", "slerp")):
            ax.clear()
            if name == "lerp":  # what code that assumes unit quaternions makes of it
                shape = triangles @ unit_formula_matrix(current["lerp"]).T
                ax.add_collection3d(Poly3DCollection(shape, facecolors=AIRCRAFT_FACE_COLOURS, edgecolor="k", lw=0.5))
            else:
                draw_body(ax, current[name], axes_length=0.6)
            turned = np.degrees(float(rotation.angle_between(q0, current[name])))
            _bare_3d(ax, f"{name}: t = {t:.2f}, {turned:.0f}°")

    animation = FuncAnimation(fig, frame, frames=frames, interval=150)
    plt.close(fig)
    return animation


def draw_squad_speed(keys, samples_per_segment=200):
    """Angular speed through a sequence of keys: squad against piecewise slerp."""
    from .interpolate import angular_speed, slerp, squad

    keys = np.asarray(keys, float)
    t = np.linspace(0, len(keys) - 1, samples_per_segment * (len(keys) - 1) + 1)
    segment = np.minimum(np.floor(t).astype(int), len(keys) - 2)
    piecewise = slerp(keys[segment], keys[segment + 1], t - segment)
    fig, ax = plt.subplots(figsize=(8, 3.8))
    for path, name, colour in ((piecewise, "piecewise slerp", "tab:blue"), (squad(keys, t), "squad", "tab:purple")):
        speed, middle = angular_speed(path, t)
        ax.plot(middle, np.degrees(speed), color=colour, label=name)
    for key in range(len(keys)):
        ax.axvline(key, color="0.85", lw=1)
    ax.set(xlabel="t (key index)", ylabel="angular speed (° per unit t)", title="through the keys: a jump at each key, or none")
    ax.set_ylim(bottom=0)
    ax.legend()
    return fig


# --- chapter 9: transforms ------------------------------------------------------------------

#: The orders in which the composition demo can combine T, R and S.
COMPOSITION_ORDERS = ("T R S", "T S R", "R T S", "R S T", "S T R", "S R T")


def _composed(order, angle_degrees, move_x, scale_x):
    from .transforms import Rotation2D, Scaling, Transform, Translation

    parts = {"T": Translation(move_x, 0.0), "R": Rotation2D(np.deg2rad(angle_degrees)), "S": Scaling(scale_x, 1.0)}
    transform = Transform(dim=2)
    for name in order.split():
        transform = transform * parts[name]
    return transform


def draw_composition(order, angle_degrees, move_x, scale_x):
    """The letter F under T·R·S multiplied in the chosen order (the right-hand factor acts first).

    T moves by (move_x, 0), R turns by angle_degrees, S stretches x by scale_x.
    """
    transform = _composed(order, angle_degrees, move_x, scale_x)
    moved = transform.apply(LETTER_F)
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.fill(*LETTER_F.T, color="0.8", label="before")
    ax.fill(*moved.T, color="tab:blue", alpha=0.8, label=f"after {' · '.join(order.split())}")
    ax.plot(0, 0, "k+", ms=12)
    ax.set(xlim=(-4, 4), ylim=(-3.5, 3.5), aspect="equal", title=f"{' · '.join(order.split())}: {order.split()[-1]} acts first")
    ax.legend(loc="lower left")
    return fig


def draw_normals(scale_x=3.0, scale_y=1.0, turn_degrees=20.0):
    """A hexagon with its edge normals, after a non-uniform scaling and a turn.

    Red: the normals transformed like directions (wrong: no longer perpendicular).
    Green: transformed by the inverse transpose (right).
    """
    from .transforms import Rotation2D, Scaling

    transform = Rotation2D(np.deg2rad(turn_degrees)) * Scaling(scale_x, scale_y)
    corners = np.column_stack([np.cos(np.arange(7) * np.pi / 3), np.sin(np.arange(7) * np.pi / 3)])
    midpoints = (corners[:-1] + corners[1:]) / 2
    normals = midpoints / np.linalg.norm(midpoints, axis=1, keepdims=True)
    moved_corners, moved_midpoints = transform.apply(corners), transform.apply(midpoints)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.fill(*moved_corners.T, color="0.88")
    for normals_moved, colour, name in (
        (transform.apply_to_direction(normals), "tab:red", "as directions (wrong)"),
        (transform.apply_to_normal(normals), "tab:green", "inverse transpose (right)"),
    ):
        unit = normals_moved / np.linalg.norm(normals_moved, axis=1, keepdims=True)
        ax.quiver(*moved_midpoints.T, *unit.T, color=colour, angles="xy", scale_units="xy", scale=1.6, label=name)
    ax.set(aspect="equal", xlim=(-3.6, 3.6), ylim=(-2.2, 2.2), title=f"normals after scaling ({scale_x:g}, {scale_y:g}) and a {turn_degrees:g}° turn")
    ax.legend(loc="lower left")
    return fig


# --- chapter 10: numerical drift --------------------------------------------------------------


def draw_errors(curves, xlabel, ylabel, title):
    """Error curves on log–log axes: ``curves`` maps a label to (x, error)."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, (x, error) in curves.items():
        ax.loglog(x, np.maximum(np.abs(error), 1e-18), label=label)
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
    ax.legend()
    return fig


def half_turn_errors(angles_degrees):
    """|q − q_true| for the naive trace formula and for Shepperd's, at turns about (1, 2, 2)/3."""
    from .drift import naive_from_matrix

    axis = np.array([1.0, 2.0, 2.0]) / 3
    truth = rotation.from_axis_angle(axis, np.deg2rad(np.asarray(angles_degrees, float)))
    matrices = rotation.to_matrix(truth)
    naive = naive_from_matrix(matrices)
    shepperd = rotation.from_matrix(matrices)
    return (np.linalg.norm(naive - truth, axis=-1), np.linalg.norm(shepperd - truth, axis=-1))


def draw_near_half_turn(angle_degrees):
    """Matrix → quaternion error against the turn angle, naive formula versus Shepperd's."""
    angles = 180 - np.logspace(-8, 2, 300)
    naive, shepperd = half_turn_errors(angles)
    naive_here, shepperd_here = half_turn_errors(np.array([angle_degrees]))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.loglog(180 - angles, np.maximum(naive, 1e-17), color="tab:red", label="naive: w = ½√(1 + tr R)")
    ax.loglog(180 - angles, np.maximum(shepperd, 1e-17), color="tab:blue", label="Shepperd: the largest of 4w², 4x², 4y², 4z²")
    ax.plot([max(180 - angle_degrees, 1e-8)], [max(naive_here[0], 1e-17)], "o", color="tab:red")
    ax.plot([max(180 - angle_degrees, 1e-8)], [max(shepperd_here[0], 1e-17)], "o", color="tab:blue")
    ax.invert_xaxis()
    ax.set(xlabel="180° − angle (degrees)", ylabel="|q − q_true|", title=f"{angle_degrees:.6g}°: naive {naive_here[0]:.1e}, Shepperd {shepperd_here[0]:.1e}")
    ax.legend(loc="upper left")
    return fig


# --- chapter 7: the camera --------------------------------------------------------------------


def _box_edges(center, size):
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float) * size / 2 + center
    pairs = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]
    return np.array([[corners[a], corners[b]] for a, b in pairs])


def _scene_segments():
    """A small scene as line segments: three boxes and a ground grid (y is up, as in OpenGL)."""
    boxes = [_box_edges(np.array(c, float), s) for c, s in (((0, 0.5, 0), 1.0), ((3, 1, -4), 2.0), ((-3, 0.75, -2), 1.5))]
    grid = [[[x, 0, -8], [x, 0, 4]] for x in range(-6, 7, 2)] + [[[-6, 0, z], [6, 0, z]] for z in range(-8, 5, 2)]
    return np.concatenate(boxes + [np.array(grid, float)])


SCENE_SEGMENTS = _scene_segments()
FLY_THROUGH_START = dict(eye=(0.0, 1.5, 8.0), target=(0.0, 1.0, 0.0))


def fly_through_camera(yaw, pitch, roll, forward):
    """The chapter's camera: from the start, local yaw, pitch, roll (degrees), then forward."""
    from .camera import Camera

    camera = Camera().look_at(**FLY_THROUGH_START)
    camera.yaw(np.deg2rad(yaw)).pitch(np.deg2rad(pitch)).roll(np.deg2rad(roll))
    return camera.move(forward=forward)


def draw_fly_through(yaw, pitch, roll, forward):
    """What the camera sees (left) and a map from above (right), for the fly-through demo."""
    camera = fly_through_camera(yaw, pitch, roll, forward)
    view = camera.view_matrix()
    points = SCENE_SEGMENTS.reshape(-1, 3)
    in_camera = (np.c_[points, np.ones(len(points))] @ view.T)[:, :3].reshape(-1, 2, 3)
    fig, (sight, above) = plt.subplots(1, 2, figsize=(11, 4.8))
    near = 0.1
    for a, b in in_camera:
        if a[2] > -near and b[2] > -near:
            continue  # behind the camera
        if a[2] > -near or b[2] > -near:  # clip the part behind the near plane
            behind, front = (a, b) if a[2] > -near else (b, a)
            behind = front + (behind - front) * (front[2] + near) / (front[2] - behind[2])
            a, b = front, behind
        sight.plot([a[0] / -a[2], b[0] / -b[2]], [a[1] / -a[2], b[1] / -b[2]], color="tab:blue", lw=1)
    sight.set(xlim=(-1, 1), ylim=(-0.75, 0.75), aspect="equal", xticks=[], yticks=[], title="the camera's view")
    for a, b in SCENE_SEGMENTS:
        above.plot([a[0], b[0]], [a[2], b[2]], color="0.75", lw=0.8)
    x, _, z = camera.position
    f = camera.forward
    above.plot([x], [z], "o", color="tab:red")
    above.annotate("", xy=(x + 2 * f[0], z + 2 * f[2]), xytext=(x, z), arrowprops=dict(arrowstyle="->", color="tab:red", lw=2))
    above.set(xlim=(-8, 8), ylim=(10, -10), aspect="equal", xlabel="x", ylabel="z", title="from above (y up, toward you)")
    return fig


def draw_euler_versus_quaternion_camera(yaw_change):
    """Looking straight up, change the yaw by ``yaw_change`` degrees: Euler camera against quaternion camera.

    The Euler camera composes yaw about the world's up with pitch about its own right;
    at pitch 90° its yaw spins the view about the line of sight (a roll).
    """
    from .camera import Camera

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    straight_up = np.deg2rad(90)
    euler = Camera(orientation=algebra.multiply(rotation.from_axis_angle([0, 1, 0], np.deg2rad(yaw_change)),
                                                rotation.from_axis_angle([1, 0, 0], straight_up)))
    quaternion = Camera().pitch(straight_up).yaw(np.deg2rad(yaw_change))
    for ax, camera, title in ((axes[0], euler, "Euler camera: yaw about the world's up"),
                              (axes[1], quaternion, "quaternion camera: yaw about its own up")):
        for name, vector, colour in (("forward", camera.forward, "tab:red"), ("up", camera.up, "tab:green"), ("right", camera.right, "tab:blue")):
            ax.annotate("", xy=(vector[0], -vector[2]), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color=colour, lw=2))
            ax.text(1.1 * vector[0], -1.1 * vector[2], f"{name} (y = {vector[1]:+.2f})", color=colour, ha="center")
        ax.set(xlim=(-1.4, 1.4), ylim=(-1.4, 1.4), aspect="equal", xticks=[], yticks=[], title=title)
    fig.suptitle(f"looking straight up, then yaw {yaw_change:.0f}° (seen from above: x right, −z up the page)")
    return fig


# --- chapter 8: the trackball -----------------------------------------------------------------


def draw_trackball_view(ax, q):
    """The aircraft turned by q, seen as the trackball sees the screen: x right, y up, z at you."""
    ax.clear()
    draw_body(ax, q)
    _bare_3d(ax, "drag me")
    ax.view_init(elev=90, azim=-90)


def draw_mouse_loop(kind, loop_size=60):
    """The rotation left after a closed square mouse loop, for ArcBall, Bell and naive mappings.

    ``kind`` names one of ``quatedu.widgets.TRACKBALLS``; the loop starts and ends at the
    centre of a ball of radius 100 pixels.
    """
    from .widgets import TRACKBALLS

    ball = TRACKBALLS[kind]((200, 200), 100)
    corners = [(200, 200), (200 + loop_size, 200), (200 + loop_size, 200 + loop_size), (200, 200 + loop_size), (200, 200)]
    path = np.concatenate([np.linspace(a, b, 20) for a, b in zip(corners[:-1], corners[1:])])
    ball.push(path[0])
    for point in path[1:]:
        ball.move(point)
    left_over = np.degrees(float(rotation.to_axis_angle(ball.release(path[-1]))[1]))
    fig = plt.figure(figsize=(9, 4.2))
    loop_ax = fig.add_subplot(1, 2, 1)
    loop_ax.plot(path[:, 0], path[:, 1], "-o", ms=2)
    loop_ax.set(xlim=(130, 330), ylim=(330, 130), aspect="equal", title="the mouse goes round and back", xlabel="x (px)", ylabel="y (px, down)")
    body = fig.add_subplot(1, 2, 2, projection="3d")
    draw_trackball_view(body, ball.rotation)
    body.set_title(f"{kind}: turned by {left_over:.2f}° at the end")
    return fig
