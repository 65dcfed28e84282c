"""Chapter 12, a mouse-driven trackball: drag the aircraft; ArcBall against Bell and a naive mapping."""

import functools
import threading

import matplotlib.pyplot as plt
import numpy as np

from .. import rotation
from ..rotation import IDENTITY
from ..trackball import ArcBall, BellTrackball, NaiveTrackball
from .demo import Demo, LatestOnly, Layers, empty, keep_full_collections_short, panels
from .exercise import check, check_choice, check_expression, check_function
from .kit import bare_3d, body_legend, draw_body, presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)

#: The trackball mappings a learner can pick in chapter 12.
TRACKBALLS = {"ArcBall (Shoemake)": ArcBall, "Bell": BellTrackball, "naive": NaiveTrackball}


def draw_trackball_view(ax, q):
    """The aircraft turned by q, seen as the trackball sees the screen: x right, y up, z at you."""
    empty(ax)  # (not ax.clear(), which builds its ticks anew: a third of a drag step)
    draw_body(ax, q, label=True)
    rim = np.linspace(0, 2 * np.pi, 100)  # the ball's edge, seen from +z: inside it and outside, a drag turns differently
    ax.plot(np.cos(rim), np.sin(rim), np.zeros_like(rim), color="0.5", ls="--", lw=1, label="the ball's rim")
    bare_3d(ax, "drag me")
    ax.set_zlabel("")  # z points at you: its label would sit on its own, away from any axis
    ax.view_init(elev=90, azim=-90)
    body_legend(ax, loc="upper center", bbox_to_anchor=(0.5, 0.05), ncol=2, fontsize=8)  # under the view, off the body


@functools.lru_cache(maxsize=16)
def mouse_loop(kind, loop_size=60):
    """The mouse path of a closed square loop of ``loop_size`` pixels, and the rotation it leaves.

    The ball (radius 100 pixels, centred at (200, 200)) is pushed at the centre, moved
    through 20 points along each side and released back at the centre.
    """
    ball = TRACKBALLS[kind]((200, 200), 100)
    corners = [(200, 200), (200 + loop_size, 200), (200 + loop_size, 200 + loop_size), (200, 200 + loop_size), (200, 200)]
    path = np.concatenate([np.linspace(a, b, 20) for a, b in zip(corners[:-1], corners[1:])])
    ball.push(path[0])
    for point in path[1:]:
        ball.move(point)
    turned = ball.release(path[-1])
    path.flags.writeable = turned.flags.writeable = False  # (shared by every call with these arguments)
    return path, turned


def draw_mouse_loop(kind, loop_size=60, figure=None):
    """The rotation left after a closed square mouse loop, for ArcBall, Bell and naive mappings.

    ``kind`` names one of ``quatedu.widgets.TRACKBALLS``; the loop starts and ends at the
    centre of a ball of radius 100 pixels.
    """
    path, turned = mouse_loop(kind, loop_size)
    left_over = np.degrees(float(rotation.to_axis_angle(turned)[1]))
    fig, (loop_ax, body) = panels(figure, (9, 4.2), None, "3d")
    rim = np.linspace(0, 2 * np.pi, 100)
    loop_ax.plot(200 + 100 * np.cos(rim), 200 + 100 * np.sin(rim), "--", color="0.6", lw=1)
    loop_ax.plot(path[:, 0], path[:, 1], "-o", ms=2)
    loop_ax.plot(*path[0], "*", color="tab:red", ms=12, zorder=3)
    # labelled where they are, not in a legend: two texts are less to draw on every redraw than a legend's box
    loop_ax.text(200 - 71, 200 - 71, "the ball", color="0.4", ha="right", va="bottom", fontsize=9)
    loop_ax.text(195, 195, "start and end", color="tab:red", ha="right", va="bottom", fontsize=9)
    loop_ax.set(xlim=(90, 330), ylim=(330, 90), aspect="equal", title="the mouse goes round and back", xlabel="x (px)", ylabel="y (px, down)")
    draw_trackball_view(body, turned)
    body.set_title(f"{kind}:\nturned by {left_over:.2f}° at the end")
    return fig


def _mouse_loop_controls():
    import ipywidgets

    return {"kind": ipywidgets.Dropdown(options=list(TRACKBALLS), value="naive", description="trackball")}


class TrackballDemo:
    """Drag the aircraft with the mouse (chapter 12). Needs ``%matplotlib widget`` (ipympl).

    Mouse events arrive in figure pixels with y growing upward; the trackballs take
    screen points with y growing downward, so y is flipped here, once. "spin on" turns
    the aircraft on by the angular velocity the last drag left, for one second.

    A drag step draws on a thread of its own (``demo.LatestOnly``) and sends the picture
    at once: a fast drag drops the attitudes it had no time for, and never waits for a
    second trip to the browser and back (``draw_idle``'s).
    """

    def __init__(self, kind="ArcBall (Shoemake)"):
        import ipywidgets

        with plt.ioff():
            self.figure = plt.figure(figsize=(5, 5))
        self.axes = self.figure.add_subplot(projection="3d")
        self.axes.disable_mouse_rotation()  # our trackball turns it, not mplot3d's
        self.kind = ipywidgets.Dropdown(options=list(TRACKBALLS), value=kind, description="trackball")
        self.spin_button = ipywidgets.Button(description="spin on")
        self.spin_button.on_click(lambda _: self.spin(1.0))
        self.rotation = IDENTITY
        self.ball = None
        canvas = self.figure.canvas
        if hasattr(canvas, "toolbar_visible"):  # ipympl: the drag is ours, not pan or zoom
            canvas.toolbar_visible = canvas.header_visible = canvas.footer_visible = canvas.resizable = False
        if hasattr(canvas.toolbar, "_id_drag"):  # its x, y, z readout goes to the hidden footer: a message a move
            canvas.mpl_disconnect(canvas.toolbar._id_drag)
        self.layers = Layers(self.figure)
        self._drawing = threading.Lock()  # one draw at a time: the drag's thread, or the browser's ask
        canvas.draw = self._draw_in_layers
        self.figure.stale_callback = None  # (pyplot's would ask the browser for a second draw of each step)
        self.renderer = LatestOnly(self._show)
        canvas.mpl_connect("button_press_event", self.press)
        canvas.mpl_connect("motion_notify_event", self.drag)
        canvas.mpl_connect("button_release_event", self.release)
        draw_trackball_view(self.axes, self.rotation)  # the first picture, now (the canvas draws it when shown)
        keep_full_collections_short()

    def _screen_point(self, event):
        return (event.x, self.figure.bbox.height - event.y)

    def press(self, event):
        self.axes.button_pressed = None  # (else mplot3d's own drag handler asks for a draw of every move)
        width, height = self.figure.bbox.width, self.figure.bbox.height
        self.ball = TRACKBALLS[self.kind.value]((width / 2, height / 2), 0.45 * min(width, height), initial=self.rotation)
        self.ball.push(self._screen_point(event))

    def drag(self, event):
        if self.ball is None or event.button is None:
            return
        self.rotation = self.ball.move(self._screen_point(event))
        self.redraw()

    def release(self, event):
        if self.ball is not None:
            self.rotation = self.ball.release(self._screen_point(event))
            self.redraw()

    def spin(self, seconds):
        if self.ball is not None:
            self.rotation = self.ball.spin(seconds)
            self.redraw()

    def redraw(self):
        self.renderer.submit(self.rotation)

    def _show(self, q):
        with self._drawing:
            draw_trackball_view(self.axes, q)
        self.figure.canvas.draw()

    def _draw_in_layers(self):
        """The canvas's draw, keeping as pixels what did not move: a drag step redraws only the aircraft.

        What ipympl's draw does (Agg renders, then the changed pixels go to the browser),
        with ``demo.Layers`` doing the render.
        """
        canvas = self.figure.canvas
        with self._drawing:
            canvas._png_is_old = True  # (webagg's flag: there are new pixels to send)
            try:
                self.layers.render()
            finally:
                if hasattr(getattr(canvas, "manager", None), "refresh_all"):
                    canvas.manager.refresh_all()

    def _ipython_display_(self):
        """The controls, then the live figure, each displayed on its own.

        ipympl stores a still image of a canvas that is displayed by itself (not one
        inside a box), and the exported pages of the static site show that image.
        """
        import ipywidgets
        from IPython.display import display

        display(ipywidgets.HBox([self.kind, self.spin_button]), self.figure.canvas)


def check_arcball_drag_up_30(answer):
    """The ArcBall quaternion for a drag from the ball's centre (0, 0, 1) to (0, sin 30°, cos 30°)."""
    half = np.pi / 6
    right = [np.cos(half), -np.sin(half), 0.0, 0.0]
    return check(
        answer,
        right,
        [([np.cos(half), np.sin(half), 0.0, 0.0], "that is p0 p1*, the turn back: the ArcBall's drag is q = p1 p0*."),
         (rotation.from_axis_angle([-1, 0, 0], half), "that turns by the arc, 30°; the ArcBall turns by twice the arc, 60°.")],
        as_rotation=True,
    )


def check_closed_loop_angle(answer):
    """The angle (degrees) the ArcBall is turned by after a closed mouse loop.

    A full turn, ±360°, is the same rotation as none: right too, with a note.
    """
    try:
        full_turn = np.ndim(answer) == 0 and answer is not None and np.isclose(abs(float(answer)), 360.0, rtol=0, atol=0.2)
    except (TypeError, ValueError):
        full_turn = False
    if full_turn:
        print("✅ right: a full turn leaves the aircraft as it was. (The quaternion is p p* = 1 exactly, an angle of 0°, not −1.)")
        return True
    return check(answer, 0.0, [], what="the angle")


def check_bell_height(answer):
    """The height z of Bell's surface at distance d = 0.8 from the centre (radius 1)."""
    return check(
        answer,
        0.625,
        [(0.6, "√(1 − d²) = 0.6 is the sphere; beyond d² = 1/2 Bell uses the hyperbola z = 1/(2d).")],
        what="z",
    )

DEMOS = {"mouse_loop": Demo(draw_mouse_loop, _mouse_loop_controls)}


def mouse_loop_demo():
    """What a closed mouse loop leaves behind, for each trackball mapping."""
    return DEMOS["mouse_loop"].widget()


def trackball_demo(kind="ArcBall (Shoemake)"):
    """The aircraft, turned by dragging it with the mouse (needs %matplotlib widget)."""
    return TrackballDemo(kind)


def check_most_turned_after_a_loop(answer):
    """Predict: which trackball leaves the aircraft turned the most after a closed square loop."""
    return check_choice(
        answer,
        "b",
        {"a": "the ArcBall", "b": "Bell's trackball", "c": "the naive mapping"},
        "The ArcBall's steps telescope, so it comes back to where it started; Bell's and the naive mapping's do not: "
        "the cell after the demo measures all three.",
    )


def check_bell_step_angle(answer):
    """Derive: Bell's step angle 2 arcsin(|p1 − p0|/2) for points an arc α apart on its sphere part."""
    import sympy

    alpha = sympy.Symbol("alpha", positive=True)
    return check_expression(
        answer,
        alpha,
        [alpha],
        [(2 * alpha, "2α is the ArcBall's turn; Bell's 2 arcsin(sin(α/2)) is α itself."),
         (alpha / 2, "α/2 is the arcsin alone; Bell doubles it.")],
        what="the angle",
        sample=lambda rng: {alpha: rng.uniform(0.01, np.pi)},
    )


def _sphere_point(point, c, r):
    ball = ArcBall(c, r)
    return ball.sphere_point(point)


def _sphere_point_unflipped(point, c, r):
    return _sphere_point((point[0], 2 * c[1] - point[1]), c, r)


def _sphere_point_without_rim(point, c, r):
    X, Y = (point[0] - c[0]) / r, (c[1] - point[1]) / r
    with np.errstate(invalid="ignore"):
        return np.array([X, Y, np.sqrt(1 - X * X - Y * Y)])


def check_sphere_point_function(function):
    """Debug: a mouse-to-sphere mapping with the y flip and the rim forgotten."""
    cases = [
        ("the mouse above the centre (screen y smaller)", ((200.0, 150.0), (200.0, 200.0), 100.0)),
        ("the mouse outside the ball", ((420.0, 200.0), (200.0, 200.0), 100.0)),
        ("the mouse up and to the right, inside", ((260.0, 170.0), (200.0, 200.0), 100.0)),
    ]
    mistakes = [
        (_sphere_point_unflipped, "screen y grows downward and the ball's Y upward: Y = (c_y − y)/r."),
        (_sphere_point_without_rim, "outside the ball 1 − X² − Y² < 0 and the square root is NaN: use the nearest point of the rim, (X, Y, 0)/√(X² + Y²)."),
    ]
    with np.errstate(invalid="ignore"):
        return check_function(function, _sphere_point, cases, mistakes, what="your sphere_point")
