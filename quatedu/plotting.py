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

AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")  # x, y, z, as in most 3-D software

# A letter F: it has no symmetry, so every rotation or reflection of it shows.
LETTER_F = np.array(
    [[0, 0], [0.25, 0], [0.25, 0.45], [0.6, 0.45], [0.6, 0.65], [0.25, 0.65],
     [0.25, 0.8], [0.75, 0.8], [0.75, 1.0], [0, 1.0], [0, 0]]
)


def aircraft_triangles():
    """A small paper aircraft as triangles, shape (n, 3, 3), nose along +x, up along +z.

    Its own axes are the aircraft axes: longitudinal x (roll), lateral y (pitch),
    vertical z (yaw).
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
        draw_body(ax, rotation.from_axis_angle([0, 0, 1], 0.0), alpha=0.25)
        draw_body(ax, quaternion)
        ax.plot(*np.transpose([-1.1 * direction, 1.1 * direction]), color="k", ls="--", lw=1)
        written = ", ".join(f"{c:+.3f}" for c in quaternion)
        _setup_3d(ax, f"{name} = ({written})")
    fig.suptitle(f"{angle_degrees:.0f}° about ({axis_x:g}, {axis_y:g}, {axis_z:g}): q and −q turn it alike")
    return fig
