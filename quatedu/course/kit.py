"""What many chapters draw: the aircraft, the letter F, 3-D axes, animations, presenter mode.

Drawing only: the mathematics comes from the library. Figure style (sizes, fonts) comes
from ``notebooks/matplotlibrc``.
"""

import numpy as np
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from .. import rotation
from ..rotation import IDENTITY
from .demo import Demo, moves, panels, slider

AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")  # x, y, z, as in most 3-D software
BODY_AXES = "body x, y, z"  # the legend entry of the body's own axes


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
#: The legend entry of the aircraft's faces, in the order of AIRCRAFT_FACE_COLOURS.
AIRCRAFT_FACES = "left wing, right wing, fin"


def setup_3d(ax, title, limit=1.1):
    ax.set(xlim=(-limit, limit), ylim=(-limit, limit), zlim=(-limit, limit), title=title)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")


def bare_3d(ax, title, limit=1.1):
    """A 3-D axes without ticks (faster to draw, easier to read on a projector)."""
    setup_3d(ax, title, limit)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_zticks([])


def draw_body(ax, q, alpha=1.0, axes_length=1.3, label=None):
    """Draw the aircraft and its own axes turned by q into an existing 3-D axes; return what it drew.

    The axes reach past the aircraft and are drawn on top of it (the 3-D axes draws
    in the order of zorder, not by depth). With ``label``, the ghost (alpha < 1) is
    labelled ``label`` and the axes "body x, y, z" for a legend (see ``body_legend``).
    """
    ax.computed_zorder = False
    triangles = rotation.rotate(q, aircraft_triangles())
    colours = AIRCRAFT_FACE_COLOURS if alpha == 1.0 else ["0.8"] * 3
    body = Poly3DCollection(triangles, facecolors=colours, edgecolor="k", lw=0.5, alpha=alpha)
    if alpha != 1.0 and label:
        body.set_label(label)
    ax.add_collection3d(body)
    drawn = [body]
    if alpha == 1.0:
        tips = rotation.rotate(q, np.eye(3) * axes_length)  # where the body's x, y and z axes point
        # (the three axes as one artist, x then y then z: a third of the time of three lines)
        body_axes = Line3DCollection([[np.zeros(3), tip] for tip in tips], colors=AXIS_COLOURS, linewidths=2,
                                     capstyle="projecting", zorder=3, label=BODY_AXES if label else None)
        ax.add_collection3d(body_axes)
        drawn.append(body_axes)
    return drawn


def turn_body(drawn, q, axes_length=1.3):
    """Turn what ``draw_body`` drew (the list it returned) to q, in place: a picture's ``show``
    moves the aircraft and its axes this way instead of drawing them anew. ``axes_length`` is
    the one ``draw_body`` was given."""
    drawn[0].set_verts(rotation.rotate(q, aircraft_triangles()))
    if len(drawn) > 1:
        tips = rotation.rotate(q, np.eye(3) * axes_length)
        drawn[1].set_segments([[np.zeros(3), tip] for tip in tips])


def body_legend(ax, legend_ax=None, **options):
    """A legend of ax's labelled artists, the body's three axes in one entry "body x, y, z",
    followed by one for the aircraft's three faces "left wing, right wing, fin".

    One entry each, not three: a short legend is quicker to make, to draw and to read. The
    samples are three short lines in the axes' colours, and three patches in the faces'.
    """
    from matplotlib.legend_handler import HandlerTuple
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles, labels = ax.get_legend_handles_labels()
    sample = tuple(Line2D([], [], color=colour, lw=2) for colour in AXIS_COLOURS)
    faces = tuple(Patch(facecolor=colour, edgecolor="k", lw=0.5) for colour in AIRCRAFT_FACE_COLOURS)
    axes = [entry for label in labels if label == BODY_AXES for entry in ((sample, label), (faces, AIRCRAFT_FACES))][:2]
    others = [(h, label) for h, label in zip(handles, labels) if label != BODY_AXES]
    entries = others[:1] + axes + others[1:]
    return (legend_ax or ax).legend(*zip(*entries), handler_map={tuple: HandlerTuple(ndivide=None, pad=0)}, **options)


def legend_row(legend, label):
    """The row of ``legend`` that holds the entry ``label``: its sample and its text, in one box.

    Hidden (``row.set_visible(False)``), the row is left out and the legend closes up around it,
    as if it had been made without that entry: a picture's ``show`` hides the entry of an artist
    that is off the picture this way, instead of making a new legend (mark the legend with ``moves``).
    """
    from matplotlib.offsetbox import OffsetBox, TextArea

    (text,) = [text for text in legend.get_texts() if text.get_text() == label]

    def rows(box):
        for child in box.get_children():
            if isinstance(child, TextArea) and text in child.get_children():
                yield box
            elif isinstance(child, OffsetBox):
                yield from rows(child)

    return next(rows(legend))


def signed(c, digits=3):
    """c with its sign, "−" (U+2212) for minus, never "−0.000"."""
    return f"{round(c, digits) + 0.0:+.{digits}f}".replace("-", "−")


def draw_rotation(axis_x, axis_y, axis_z, angle_degrees, figure=None):
    """The aircraft turned by q (left) and by −q (right): one rotation, two quaternions.

    The axis is (axis_x, axis_y, axis_z), the angle in degrees (the slider's unit);
    the grey ghost is the aircraft before the turn.
    """
    return rotation_picture(figure)(axis_x, axis_y, axis_z, angle_degrees)


def rotation_picture(figure=None):
    """``draw_rotation``'s two 3-D axes, ghosts, aircraft, axes, legend and titles, drawn once; returns
    ``show(axis_x, axis_y, axis_z, angle_degrees)``, which turns the aircraft and returns the figure.

    The aircraft, its axes, the rotation axis and the titles are what ``show`` moves
    (every control moves them, so the picture takes none).
    """
    fig, axes = panels(figure, (10, 5), "3d", "3d")
    bodies, rotation_axes, titles = [], [], []
    for ax in axes:
        draw_body(ax, IDENTITY, alpha=0.25, label="before the turn")
        body = draw_body(ax, IDENTITY, label=True)
        moves(*body)
        bodies.append(body)
        rotation_axes.append(moves(ax.plot([0, 0], [0, 0], [0, 0], color="k", ls="--", lw=1, label="rotation axis")[0]))
        bare_3d(ax, "")
        titles.append(moves(ax.title))
    body_legend(axes[1], loc="upper left", bbox_to_anchor=(0.95, 1.0), fontsize="small")
    suptitle = moves(fig.suptitle(""))
    fig.subplots_adjust(left=0.0, right=0.85, wspace=0.1)

    def show(axis_x, axis_y, axis_z, angle_degrees):
        axis = np.array([axis_x, axis_y, axis_z], float)
        if not np.any(axis):
            axis = np.array([0.0, 0.0, 1.0])  # a zero axis has no direction: show the z axis
        q = rotation.from_axis_angle(axis, np.deg2rad(angle_degrees))
        direction = axis / np.linalg.norm(axis)
        for body, line, title, quaternion, name in zip(bodies, rotation_axes, titles, (q, -q), ("q", "−q")):
            turn_body(body, quaternion)
            line.set_data_3d(*np.transpose([-1.1 * direction, 1.1 * direction]))
            title.set_text(f"{name} = ({', '.join(signed(c) for c in quaternion)})")
        suptitle.set_text(
            f"{angle_degrees:.0f}° about ({axis_x:g}, {axis_y:g}, {axis_z:g}): q and −q turn it alike".replace("-", "−")
        )
        return fig

    return show


def show_animation(animation):
    """The animation as self-contained HTML and JavaScript (controls included, no kernel needed)."""
    from IPython.display import HTML

    return HTML(animation.to_jshtml())


def rotation_controls():
    return {
        "axis_x": slider(1.0, -1.0, 1.0, 0.1, "axis x"),
        "axis_y": slider(1.0, -1.0, 1.0, 0.1, "axis y"),
        "axis_z": slider(1.0, -1.0, 1.0, 0.1, "axis z"),
        "angle_degrees": slider(120.0, -360.0, 360.0, 5.0, "angle (°)"),
    }


#: Larger type and wider controls for a projector (presenter mode, ``make demo``).
PRESENTER_CSS = """
<style>
  :root {
    --jp-widgets-font-size: 20px;
    --jp-widgets-inline-width: 700px;
    --jp-widgets-inline-label-width: 200px;
    --jp-widgets-inline-height: 40px;
    --jp-content-font-size1: 22px;
  }
  body, .jp-RenderedHTMLCommon, .jp-RenderedMarkdown { font-size: 22px !important; }
  .jp-RenderedHTMLCommon h1 { font-size: 40px !important; }
</style>
"""


def presenter_mode():
    """Big fonts for a projector: larger figure text, and CSS for the page and the controls."""
    import matplotlib
    from IPython.display import HTML

    matplotlib.rcParams.update({"font.size": 15, "axes.titlesize": 16, "figure.dpi": 110})
    return HTML(PRESENTER_CSS)

#: The aircraft turned by q and by −q, about any axis (chapters 0 and 3).
ROTATION_DEMO = Demo(draw_rotation, rotation_controls, rotation_picture, moving=("axis_x", "axis_y", "axis_z", "angle_degrees"))
