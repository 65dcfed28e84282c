"""Chapter 12, a mouse-driven trackball: drag the aircraft; ArcBall against Bell and a naive mapping."""

import functools

import matplotlib.pyplot as plt
import numpy as np

from .. import directions, rotation
from ..rotation import IDENTITY
from ..trackball import ArcBall, BellTrackball, NaiveTrackball
from .demo import Blitter, Demo, LatestOnly, keep_full_collections_short, moves, new_figure, panels
from .exercise import (
    as_array,
    calls,
    check_choice,
    check_expression,
    check_function,
    library_shortcut,
    reads_no_input,
    say,
)
from .kit import aircraft_triangles, bare_3d, body_legend, draw_body, presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)

#: The trackball mappings a learner can pick in chapter 12.
TRACKBALLS = {"ArcBall (Shoemake)": ArcBall, "Bell": BellTrackball, "naive": NaiveTrackball}


#: How far the body's own axes reach in the trackball's view (draw_body's default).
BODY_AXES_LENGTH = 1.3


def draw_trackball_view(ax, q):
    """The aircraft turned by q, seen as the trackball sees the screen: x right, y up, z at you."""
    trackball_view(ax)(q)


def trackball_view(ax):
    """``draw_trackball_view``'s still part, drawn once into ``ax``; returns ``show(q)``, which
    turns the aircraft and its axes (the artists it marks as moving) to q."""
    body, body_axes = draw_body(ax, IDENTITY, label=True)
    moves(body, body_axes)
    rim = np.linspace(0, 2 * np.pi, 100)  # the ball's edge, seen from +z: inside it and outside, a drag turns differently
    ax.plot(np.cos(rim), np.sin(rim), np.zeros_like(rim), color="0.5", ls="--", lw=1, label="the ball's rim")
    bare_3d(ax, "drag me")
    ax.set_zlabel("")  # z points at you: its label would sit on its own, away from any axis
    ax.view_init(elev=90, azim=-90)
    body_legend(ax, loc="upper center", bbox_to_anchor=(0.5, 0.05), ncol=2, fontsize=8)  # under the view, off the body
    triangles = aircraft_triangles()

    def show(q):
        body.set_verts(rotation.rotate(q, triangles))
        tips = rotation.rotate(q, np.eye(3) * BODY_AXES_LENGTH)
        body_axes.set_segments([[np.zeros(3), tip] for tip in tips])

    return show


def loop_path(loop_size=60):
    """The mouse path of a closed square loop of ``loop_size`` pixels on a ball centred at (200, 200):
    from the centre through 20 points along each side and back to the centre, shape (80, 2)."""
    corners = [(200, 200), (200 + loop_size, 200), (200 + loop_size, 200 + loop_size), (200, 200 + loop_size), (200, 200)]
    return np.concatenate([np.linspace(a, b, 20) for a, b in zip(corners[:-1], corners[1:])])


@functools.lru_cache(maxsize=16)
def mouse_loop(kind, loop_size=60):
    """The mouse path of a closed square loop of ``loop_size`` pixels, and the rotation it leaves.

    The ball (radius 100 pixels, centred at (200, 200)) is pushed at the centre, moved
    through 20 points along each side and released back at the centre.
    """
    ball = TRACKBALLS[kind]((200, 200), 100)
    path = loop_path(loop_size)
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
    return mouse_loop_picture(loop_size, figure)(kind)


def mouse_loop_picture(loop_size=60, figure=None):
    """``draw_mouse_loop``'s mouse path and trackball view, drawn once for a loop of ``loop_size``
    pixels; returns ``show(kind)``, which turns the aircraft by what that trackball's loop left and
    says by how much in the view's title, and returns the figure."""
    path = loop_path(loop_size)
    fig, (loop_ax, body) = panels(figure, (9, 4.2), None, "3d")
    rim = np.linspace(0, 2 * np.pi, 100)
    loop_ax.plot(200 + 100 * np.cos(rim), 200 + 100 * np.sin(rim), "--", color="0.6", lw=1)
    loop_ax.plot(path[:, 0], path[:, 1], "-o", ms=2)
    loop_ax.plot(*path[0], "*", color="tab:red", ms=12, zorder=3)
    # labelled where they are, not in a legend: two texts are less to draw than a legend's box
    loop_ax.text(200 - 71, 200 - 71, "the ball", color="0.4", ha="right", va="bottom", fontsize=9)
    loop_ax.text(195, 195, "start and end", color="tab:red", ha="right", va="bottom", fontsize=9)
    loop_ax.text(*path[len(path) // 2] + (4, 4), "the mouse's path", color="tab:blue", ha="left", va="top", fontsize=9)
    loop_ax.set(xlim=(90, 330), ylim=(330, 90), aspect="equal", title="the mouse goes round and back", xlabel="x (px)", ylabel="y (px, down)")
    turn = trackball_view(body)
    title = moves(body.title)

    def show(kind):
        _, turned = mouse_loop(kind, loop_size)
        left_over = np.degrees(float(rotation.to_axis_angle(turned)[1]))
        turn(turned)
        title.set_text(f"{kind}:\nturned by {left_over:.2f}° at the end")
        return fig

    return show


def _mouse_loop_controls():
    import ipywidgets

    return {"kind": ipywidgets.Dropdown(options=list(TRACKBALLS), value="naive", description="trackball")}


class TrackballDemo:
    """Drag the aircraft with the mouse (chapter 12). Needs ``%matplotlib widget`` (ipympl).

    Mouse events arrive in figure pixels with y growing upward; the trackballs take
    screen points with y growing downward, so y is flipped here, once. "spin on" turns
    the aircraft on by the angular velocity the last drag left, for one second.

    The view is drawn whole once (and whenever the browser asks the canvas for a whole
    draw); a drag step turns only the aircraft and its axes and draws only them over the
    still pixels (``demo.Blitter``), then sends the picture with ``canvas.blit``. It draws
    on a thread of its own (``demo.LatestOnly``): a fast drag drops the attitudes it had no
    time for, and never waits for a second trip to the browser and back (``draw_idle``'s).
    """

    def __init__(self, kind="ArcBall (Shoemake)"):
        import ipywidgets

        with plt.ioff():
            self.figure = plt.figure(figsize=(5, 5))
        self.axes = self.figure.add_subplot(projection="3d")
        self.axes.disable_mouse_rotation()  # our trackball turns it, not mplot3d's
        # the drag is ours: the toolbar neither pans nor zooms this axes, nor reports the mouse's
        # place over it (a message to the browser on every move)
        self.axes.set_navigate(False)
        self.kind = ipywidgets.Dropdown(options=list(TRACKBALLS), value=kind, description="trackball")
        self.spin_button = ipywidgets.Button(description="spin on")
        self.spin_button.on_click(lambda _: self.spin(1.0))
        self.rotation = IDENTITY
        self.ball = None
        canvas = self.figure.canvas
        if hasattr(canvas, "toolbar_visible"):  # ipympl: no toolbar, header, footer or resize handle
            canvas.toolbar_visible = canvas.header_visible = canvas.footer_visible = canvas.resizable = False
        self.figure.stale_callback = None  # (pyplot's would ask the browser for a whole draw of each step)
        self.turn = trackball_view(self.axes)
        self.turn(self.rotation)
        self.blitter = Blitter(self.figure)
        self.blitter.draw_whole()  # the first picture, now (and the still pixels each step starts from)
        self.renderer = LatestOnly(self._show)
        canvas.mpl_connect("button_press_event", self.press)
        canvas.mpl_connect("motion_notify_event", self.drag)
        canvas.mpl_connect("button_release_event", self.release)
        keep_full_collections_short()

    def _screen_point(self, event):
        return (event.x, self.figure.bbox.height - event.y)

    def press(self, event):
        self.axes.button_pressed = None  # (else mplot3d's own drag handler asks for a whole draw of every move)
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
        """One drag step: the aircraft turned to q, drawn over the still pixels, and sent.

        (A whole draw the browser asked for at the same moment, which only a resize or a
        reload does, could draw the still pixels while the step draws over them; the next
        whole draw mends that.)
        """
        with self.blitter.lock:
            self.turn(q)
            self.blitter.draw_step()
            self.figure.canvas.blit(self.figure.bbox)  # ipympl sends what changed; Agg alone has nothing to send

    def _ipython_display_(self):
        """The controls, then the live figure, each displayed on its own.

        ipympl stores a still image of a canvas that is displayed by itself (not one
        inside a box), and the exported pages of the static site show that image.
        """
        import ipywidgets
        from IPython.display import display

        display(ipywidgets.HBox([self.kind, self.spin_button]), self.figure.canvas)


# --- exercises 1 to 3: the ArcBall's quaternion, the wandering drag, Bell's height -------------


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _lifted(point):
    """A point of the ball's plane (in radii, y up) on the unit sphere, or on its rim outside the ball."""
    x, y = np.asarray(point, dtype=float)
    d2 = x * x + y * y
    return np.array([x, y, 0.0]) / np.sqrt(d2) if d2 > 1 else np.array([x, y, np.sqrt(1 - d2)])


def _ready_made(function, names, task):
    """The message for a learner's function that is, or reads, one of the library's ``names``; None if it reads none.

    A function of this module (a slip a checker names) is never an answer. A name the learner's
    namespace binds to a function of their own (Exercise 5's ``sphere_point``) is theirs.
    """
    for name, things in names.items():
        if any(function is thing for thing in things) and getattr(function, "__module__", None) == __name__:
            return f"that is the course's own {name}: {task}"  # the checker's reference, handed in as it is
    module = getattr(function, "__module__", None) or ""
    if module == __name__:
        return None
    itself = library_shortcut(function, {}, task)  # the library's own function, handed in as it is
    if itself:
        return itself
    used = calls(function, names, library_only=True)
    return f"your function reads {', '.join(sorted(used))}: {task}" if used else None


def _on_copies(function):
    """The learner's function, handed copies of the case's arrays: normalising one in place changes no later case."""
    def run(*args):
        return function(*(np.array(a) if isinstance(a, np.ndarray) else a for a in args))
    return run


def _untried(function, cases):
    """True when the learner's function returns None for every case: its body is still ``...``."""
    try:
        with np.errstate(all="ignore"):
            return all(function(*args) is None for _, args in cases)
    except Exception:  # noqa: BLE001  (the learner's code: check_function reports the error)
        return False


def _nan_where_it_fails(function, singular, shape):
    """The learner's function, warnings silenced, and a failure (an error, None, ±inf) at a ``singular``
    case read as NaN, so that the slip named for that case is found; a failure elsewhere stays theirs."""
    def run(*args):
        try:
            with np.errstate(all="ignore"):
                output = function(*args)
        except Exception:  # noqa: BLE001  (the learner's code: a 0/0 at the singular case is the slip named there)
            if singular(*args):
                return np.full(shape, np.nan)
            raise
        if singular(*args):
            got = as_array(output, shape)
            if output is None or (got is not None and not np.all(np.isfinite(got))):
                return np.full(shape, np.nan)
        return output
    return run


#: Exercise 1's drag: from the centre of the ball, (0, 0, 1), to (0, sin 30°, cos 30°), an arc of 30°.
DRAG_UP_30 = (np.array([0.0, 0.0, 1.0]), np.array([0.0, np.sin(np.pi / 6), np.cos(np.pi / 6)]))


def _arcball_quaternion(p0, p1):
    """(p0·p1, p0 × p1) = p1 p0* of the unit directions: the checker's reference, written out."""
    p0, p1 = _unit(p0), _unit(p1)
    return np.concatenate([[p0 @ p1], np.cross(p0, p1)])


def _arc_and_normal(p0, p1):
    p0, p1 = _unit(p0), _unit(p1)
    cross = np.cross(p0, p1)
    return np.arctan2(np.linalg.norm(cross), p0 @ p1), cross / np.linalg.norm(cross)


def _turn_by(angle_of_arc):
    """The quaternion (cos(θ/2), sin(θ/2) n̂) of a turn about p0 × p1 by θ = ``angle_of_arc(α)``."""
    def turn(p0, p1):
        arc, normal = _arc_and_normal(p0, p1)
        half = angle_of_arc(arc) / 2
        return np.concatenate([[np.cos(half)], np.sin(half) * normal])
    return turn


#: The cases of exercise 1: the question's drag, a drag between two points off the axes, no drag (p1 = p0),
#: a drag of 140° (a turn of 280°, w < 0), directions not of unit length, and rim to opposite rim (p1 = −p0).
ARCBALL_QUATERNION_CASES = [
    ("the question's drag, (0, 0, 1) to (0, sin 30°, cos 30°)", DRAG_UP_30),
    ("a drag from (2, −1, 2)/3 to (−0.3, 0.5, √0.66)", (np.array([2.0, -1.0, 2.0]) / 3, np.array([-0.3, 0.5, np.sqrt(0.66)]))),
    ("no drag, p1 = p0", (np.array([0.36, 0.48, 0.8]), np.array([0.36, 0.48, 0.8]))),
    ("a drag of 140° across the ball (a turn of 280°)",
     (np.array([-np.sin(np.radians(70)), 0.0, np.cos(np.radians(70))]), np.array([np.sin(np.radians(70)), 0.0, np.cos(np.radians(70))]))),
    ("directions not of unit length, (0, 0, 2) to (3, 0, 3)", (np.array([0.0, 0.0, 2.0]), np.array([3.0, 0.0, 3.0]))),
    ("rim to opposite rim, p1 = −p0 (a full turn)", (np.array([0.6, 0.8, 0.0]), np.array([-0.6, -0.8, 0.0]))),
]


def _at_rest_or_antipodal(p0, p1):
    return not np.linalg.norm(np.cross(_unit(p0), _unit(p1))) > 1e-12


ARCBALL_QUATERNION_MISTAKES = [
    (lambda p0, p1: _arcball_quaternion(p1, p0),
     "that is (p0·p1, p1 × p0) = p0 p1*, the turn back: the ArcBall's drag is q = p1 p0* = (p0·p1, p0 × p1), p0 first in the cross product."),
    (_turn_by(lambda arc: arc),
     "that is the shortest arc from p0 to p1, (cos(α/2), sin(α/2) n̂), which turns by the arc α (as directions.shortest_arc does); "
     "the ArcBall's (p0·p1, p0 × p1) = (cos α, sin α n̂) turns by twice the arc, 2α."),
    (lambda p0, p1: np.concatenate([[np.dot(p0, p1)], np.cross(p0, p1)]),
     "here p0 and p1 are not unit vectors, and (p0·p1, p0 × p1) grows with |p0| |p1|: normalise the two directions first "
     "(as the ArcBall puts a point outside the ball on its rim), or normalise q."),
    (lambda p0, p1: np.roll(_arcball_quaternion(p0, p1), -1),
     "that puts the scalar part last, (x, y, z, w), as SciPy's as_quat() does by default; quatedu writes (w, x, y, z), the scalar first."),
    (_turn_by(lambda arc: 4 * arc),
     "that turns by 4α: a quaternion holds half its angle, and (p0·p1, p0 × p1) = (cos α, sin α n̂) already turns by 2α."),
    (_turn_by(lambda arc: np.degrees(2 * arc)),
     "that looks like degrees taken as radians: the turn is 2α = 2 arccos(p0·p1) radians, and np.cos and np.sin take radians."),
    (lambda p0, p1: np.concatenate([[_unit(p0) @ _unit(p1)], _arc_and_normal(p0, p1)[1]]),
     "the vector part is p0 × p1 itself, of length sin α: made a unit vector, it makes q longer than 1."),
    (lambda p0, p1: np.full(4, np.nan) if _at_rest_or_antipodal(p0, p1) else _arcball_quaternion(p0, p1),
     "here p0 × p1 = 0, so an axis (p0 × p1)/|p0 × p1| is 0/0 (and arccos(p0·p1) may be NaN just past ±1): "
     "(p0·p1, p0 × p1) needs no axis and no angle, only a dot and a cross product."),
]

#: What hands exercise 1 over: the library's ArcBall (the class, its step, the table of trackballs),
#: and the shortest arc, which squared is the ArcBall's quaternion.
ARCBALL_READY_MADE = {
    "ArcBall": (ArcBall,),
    "BellTrackball": (BellTrackball,),
    "TRACKBALLS": (TRACKBALLS,),
    "_turn": (ArcBall._turn, BellTrackball._turn),
    "shortest_arc": (directions.shortest_arc,),
    "align_vectors": (),
    "_arcball_quaternion": (_arcball_quaternion,),  # the checker's own reference
}


def check_arcball_quaternion(function):
    """Exercise 1: ``arcball_quaternion_1(p0, p1)``, the ArcBall's q = p1 p0* = (p0·p1, p0 × p1) for a drag from p0 to p1.

    The code is read before it runs: the library's ArcBall (its class or its step ``_turn``) and
    the shortest arc (``shortest_arc``, SciPy's ``align_vectors``), which squared is the answer,
    are refused; qe.multiply and qe.conjugate, to write p1 p0*, may be used.
    It runs on the question's drag, a drag between points off the axes, p1 = p0, a drag of 140°
    (w < 0: −q is right too), directions not of unit length and rim to opposite rim (p1 = −p0:
    w = −1, a full turn, which is the identity as a rotation).
    """
    if function is Ellipsis:
        return None
    if callable(function):
        refusal = _ready_made(function, ARCBALL_READY_MADE,
                              "the exercise is to write the ArcBall's quaternion yourself, from a dot and a cross product "
                              "(the shortest arc, squared, would hand it over too; qe.multiply for p1 p0* may be used).")
        if refusal:
            return say(False, refusal)
        function = _on_copies(function)
        if _untried(function, ARCBALL_QUATERNION_CASES):
            return None
        if reads_no_input(function, ARCBALL_QUATERNION_CASES):
            return say(False, "your function gives the same quaternion for every drag: it reads no input "
                              "(the question's answer fits that drag only). q = (p0·p1, p0 × p1) changes with p0 and p1.")
        function = _nan_where_it_fails(function, _at_rest_or_antipodal, (4,))
    with np.errstate(all="ignore"):  # (the slips' own 0/0 at the singular cases)
        return check_function(function, _arcball_quaternion, ARCBALL_QUATERNION_CASES, ARCBALL_QUATERNION_MISTAKES,
                              as_rotation=True, what="arcball_quaternion_1")


#: Exercise 2: where the question's wandering drag ends, in radii right of the centre (it starts at the centre).
#: Not 0.5: its turn, 2 arcsin 0.5 = 60°, is that of exercise 1's drag.
WANDERING_DRAG_END = 0.6


def wandering_drag(start, end, seed, points=50):
    """A mouse path in radii of the ball (y up): from ``start``, all over the window (outside the ball too), to ``end``."""
    wander = 1.8 * np.random.default_rng(seed).uniform(-1, 1, (points, 2))
    return np.vstack([start, wander, end])


#: The question's drag: from the centre, 50 points all over the window, to 0.6 of a radius right of the centre.
WANDERING_DRAG = wandering_drag((0.0, 0.0), (WANDERING_DRAG_END, 0.0), seed=12)
WANDERING_DRAG.flags.writeable = False

#: The cases of exercise 2: the question's drag, one that starts off the centre, a closed loop, and a drag straight up.
WANDERING_CASES = [
    ("the question's drag, from the centre to (0.6, 0)", (WANDERING_DRAG,)),
    ("a drag from (−0.3, 0.2) that wanders and ends at (0.5, −0.4)", (wandering_drag((-0.3, 0.2), (0.5, -0.4), seed=5),)),
    ("a closed loop, from (0.2, −0.5) back to it", (wandering_drag((0.2, -0.5), (0.2, -0.5), seed=7),)),
    ("a drag straight up, from the centre to (0, 0.8)", (np.array([[0.0, 0.0], [0.0, 0.4], [0.0, 0.8]]),)),
]


def _arc_of_ends(path):
    """The arc (radians) between the drag's two ends, lifted onto the sphere."""
    p0, p1 = _lifted(path[0]), _lifted(path[-1])
    return np.arctan2(np.linalg.norm(np.cross(p0, p1)), p0 @ p1)


def _wandering_angle(path):
    return np.degrees(2 * _arc_of_ends(path))


def _screen_distance(path):
    return np.linalg.norm(np.asarray(path[-1], dtype=float) - path[0])


def _steps_added(path):
    lifted = [_lifted(point) for point in path]
    return np.degrees(sum(2 * np.arccos(np.clip(a @ b, -1, 1)) for a, b in zip(lifted[:-1], lifted[1:])))


WANDERING_MISTAKES = [
    (lambda path: np.degrees(_arc_of_ends(path)), "that is the arc between the drag's two ends; the ArcBall turns by twice the arc."),
    (lambda path: 2 * _arc_of_ends(path), "that looks like radians; the exercise asks for degrees."),
    (_arc_of_ends, "that looks like the arc, in radians: the ArcBall turns by twice the arc, and the exercise asks for degrees."),
    (_steps_added, "that adds up the turns of the steps: turns compose by their product, not by adding angles, and the "
                   "steps' products telescope to p_end p_start*, so only the two ends count."),
    (lambda path: np.degrees(2 * np.arccos(np.clip(_lifted(path[-2]) @ _lifted(path[-1]), -1, 1))),
     "that is the turn of the last step alone: the steps' turns multiply and telescope to p_end p_start*, so the start counts as much as the end."),
    (lambda path: 2 * np.degrees(np.arctan(_screen_distance(path))),
     "that took the arc as arctan of the distance: the points lie on the sphere, where a point d from the centre has x = sin(arc), "
     "so the arc from the centre is arcsin d (and between any two ends, arccos(p0 · p1))."),
    (lambda path: 2 * np.degrees(np.arccos(np.clip(_screen_distance(path), -1, 1))),
     "that took the arc as arccos of the distance: the arc is measured from the centre's (0, 0, 1), so x = sin(arc) and z = cos(arc); "
     "from the centre it is arcsin d (between any two ends, arccos(p0 · p1))."),
    (lambda path: np.degrees(2 * _screen_distance(path)),
     "that is twice the distance on the screen, taken as radians: on the sphere x = sin(arc), so the arc is arcsin d, not d."),
    (lambda path: 2 * np.degrees(np.arcsin(np.clip(np.linalg.norm(path[-1]), -1, 1))),
     "that measures from the centre of the ball, as if every drag began there: lift both ends onto the sphere, "
     "p = (x, y, √(1 − x² − y²)), and take the arc between them, arccos(p0 · p1)."),
    (lambda path: 2 * np.degrees(np.arcsin(np.clip(path[-1][0], -1, 1))),
     "that reads the end's x alone, which fits a drag from the centre that ends on the x axis: lift both ends onto the sphere, "
     "p = (x, y, √(1 − x² − y²)), and take the arc between them, arccos(p0 · p1)."),
    (lambda path: 360.0 - _wandering_angle(path), "that is the same turn the other way round, by 360° minus it; give the smaller angle."),
]

#: What drags the library's ArcBall for the learner in exercise 2 (their own arcball_quaternion_1 is theirs).
WANDERING_READY_MADE = {
    "ArcBall": (ArcBall,),
    "TRACKBALLS": (TRACKBALLS,),
    "_turn": (ArcBall._turn,),
    "sphere_point": (ArcBall.sphere_point,),
    "_map": (),
    "_begin": (),
    "_plane": (),
    "_sphere_point": (),
    # the course's own: the checker's reference and its steps, the lift onto the ball and the ArcBall's quaternion
    "_wandering_angle": (_wandering_angle,),
    "_arc_of_ends": (_arc_of_ends,),
    "_lifted": (_lifted,),
    "_lifted_to_sphere": (),
    "_arcball_quaternion": (_arcball_quaternion,),
}


#: How close (degrees) a learner's angle must come: arccos near 1 keeps only half the digits,
#: 2 arccos(1 − 2⁻⁵³) = 3·10⁻⁸ rad, 2·10⁻⁶°, more than check_function's tolerance; no slip is this close.
WANDERING_TOLERANCE_DEGREES = 1e-4


def _to_arccos_precision(function):
    """The learner's angle, read as the reference's where it is within WANDERING_TOLERANCE_DEGREES of it."""
    def run(path):
        output = function(path)
        got = as_array(output, ())
        if got is not None and abs(got - _wandering_angle(path)) <= WANDERING_TOLERANCE_DEGREES:
            return _wandering_angle(path)
        return output
    return run


def check_wandering_drag_angle(function):
    """Exercise 2: ``wandering_drag_angle_2(path)``, the angle (degrees) the ArcBall has turned after a drag along ``path``.

    ``path`` is the drag's mouse points in radii of the ball from its centre, y up, both ends inside the
    ball. Only the ends count (the steps telescope), and the ArcBall turns by twice the arc between them.
    The code is read before it runs: dragging the library's ArcBall along the path is refused.
    """
    if function is Ellipsis:
        return None
    if isinstance(function, str):
        return say(False, f"give a function of the path; got {function!r}. The ArcBall's turn depends only on where "
                          "the drag starts and ends, so the wandering does not matter.")
    if callable(function):
        refusal = _ready_made(function, WANDERING_READY_MADE,
                              "it drags the library's ArcBall for you (or hands you the course's own lift or answer); the exercise is to say what a drag comes to. "
                              "Lift the two ends onto the sphere yourself (your arcball_quaternion_1 may be used).")
        if refusal:
            return say(False, refusal)
        function = _on_copies(function)
        if _untried(function, WANDERING_CASES):
            return None
        if reads_no_input(function, WANDERING_CASES):
            return say(False, "your function gives the same angle for every drag: it reads no input "
                              "(the question's answer fits that drag only). The angle depends on where the drag starts and ends.")
        function = _to_arccos_precision(_nan_where_it_fails(function, lambda path: False, ()))
    return check_function(function, _wandering_angle, WANDERING_CASES, WANDERING_MISTAKES, what="wandering_drag_angle_2")


def _bell_height(d, r):
    """Bell's surface over a ball of radius r: √(r² − d²) for d² ≤ r²/2, r²/(2d) beyond (both r/√2 at the seam)."""
    return np.sqrt(r * r - d * d) if d * d <= r * r / 2 else r * r / (2 * d)


def _on_the_seam(d, r):
    return bool(np.isclose(d * d, r * r / 2, rtol=1e-12, atol=0))


#: The cases of exercise 3: the question's d = 0.8, a point on the sphere part, the centre, the exact seam
#: d = r/√2, a point beyond the rim, and two balls of other radii (one on each piece).
BELL_HEIGHT_CASES = [
    ("the question's d = 0.8, r = 1", (np.float64(0.8), np.float64(1.0))),
    ("a point of the sphere part, d = 0.6, r = 1", (np.float64(0.6), np.float64(1.0))),
    ("the centre, d = 0, r = 1", (np.float64(0.0), np.float64(1.0))),
    ("the seam, d = r/√2 exactly, r = 1", (np.float64(1 / np.sqrt(2)), np.float64(1.0))),
    ("beyond the rim, d = 1.5, r = 1", (np.float64(1.5), np.float64(1.0))),
    ("a ball of radius 2, d = 1.2, on its sphere part", (np.float64(1.2), np.float64(2.0))),
    ("a ball of radius 100 px, d = 80 px, on its hyperbola", (np.float64(80.0), np.float64(100.0))),
]


def _bell_with(sphere, seam, hyperbola):
    return lambda d, r: sphere(d, r) if d * d <= seam(r) else hyperbola(d, r)


def _sphere(d, r):
    return np.sqrt(r * r - d * d)


def _hyperbola(d, r):
    return r * r / (2 * d)


def _half_r_squared(r):
    return r * r / 2


BELL_HEIGHT_MISTAKES = [
    (_bell_with(_sphere, lambda r: r * r, _hyperbola),
     "√(r² − d²) is the sphere (0.6 at d = 0.8); beyond d² = r²/2, d = r/√2, not at the rim d = r, Bell uses the hyperbola z = r²/(2d)."),
    (_bell_with(_sphere, _half_r_squared, lambda d, r: r / np.sqrt(2)),
     "r/√2 is the height where the sphere and the hyperbola meet, at d² = r²/2; beyond the seam the height goes on falling, "
     "on the hyperbola z = r²/(2d)."),
    (_bell_with(_sphere, _half_r_squared, lambda d, r: r * r / d), "r²/d drops the 2: Bell's hyperbola is z = r²/(2d)."),
    (_bell_with(_sphere, _half_r_squared, lambda d, r: r ** 3 / (2 * d * d)), "that divides by 2d²; Bell's hyperbola is z = r²/(2d), with d itself."),
    (_bell_with(_sphere, lambda r: 0.5, _hyperbola), "the seam is at d² = r²/2, d = r/√2 for a ball of radius r, not at d² = 1/2."),
    (_bell_with(_sphere, lambda r: r * r / 4, _hyperbola),
     "that is the hyperbola r²/(2d), which Bell uses only beyond the seam, d² = r²/2, d = r/√2 ≈ 0.71 r (not d = r/2): "
     "closer to the centre the surface is the sphere, z = √(r² − d²)."),
    (lambda d, r: _bell_height(d, r) if d <= r else 0.0,
     "outside the ball the ArcBall puts the point on the rim, z = 0; Bell's hyperbola z = r²/(2d) never reaches 0."),
    (lambda d, r: np.nan if d == 0 else _bell_height(d, r),
     "at the centre your function gave inf or NaN, or failed: the hyperbola r²/(2d) is 1/0 there, and it is not Bell's "
     "surface there; near the centre that is the sphere, z = √(r² − d²) = r at d = 0."),
    (lambda d, r: np.nan if _on_the_seam(d, r) else _bell_height(d, r),
     "at the seam itself your function gave nothing: two strict tests, d < r/√2 and d > r/√2, leave d = r/√2 out. "
     "Let one of the pieces take it (both give r/√2 there)."),
    (_bell_with(_sphere, _half_r_squared, lambda d, r: 1 / (2 * d)),
     "the hyperbola forgot r: for a ball of radius r it is z = r²/(2d), which is r/√2 at the seam d = r/√2, where the sphere ends."),
    (_bell_with(lambda d, r: np.sqrt(1 - d * d), _half_r_squared, _hyperbola),
     "the sphere forgot r: for a ball of radius r it is z = √(r² − d²), which is r at the centre."),
    (_bell_with(lambda d, r: np.sqrt(1 - (d / r) ** 2), _half_r_squared, lambda d, r: r / (2 * d)),
     "that is the height in radii, on the unit ball: multiply by r, z = √(r² − d²) on the sphere and r²/(2d) on the hyperbola."),
    (_bell_with(lambda d, r: np.sqrt(1 - d * d), lambda r: 0.5, lambda d, r: 1 / (2 * d)),
     "that is the unit ball's surface, whatever r: for a ball of radius r, z = √(r² − d²) for d² ≤ r²/2 and r²/(2d) beyond."),
]

#: What hands exercise 3 over: the library's Bell (and ArcBall) mapping, the class, its method and the steps behind it.
BELL_READY_MADE = {
    "BellTrackball": (BellTrackball,),
    "surface_point": (BellTrackball.surface_point,),
    "ArcBall": (ArcBall,),
    "sphere_point": (ArcBall.sphere_point,),
    "TRACKBALLS": (TRACKBALLS,),
    "_map": (),
    "_plane": (),
    "_sphere_point": (),
    "_bell_height": (_bell_height,),  # the checker's own reference
}


def check_bell_height(function):
    """Exercise 3: ``bell_height_3(d, r)``, the height z of Bell's surface at distance d from the centre of a ball of radius r.

    The code is read before it runs: the library's Bell and ArcBall mappings are refused. It runs on the
    question's d = 0.8, a point of the sphere part, the centre, the exact seam d = r/√2, a point beyond the
    rim and two balls of other radii.
    """
    if function is Ellipsis:
        return None
    if callable(function):
        refusal = _ready_made(function, BELL_READY_MADE,
                              "the exercise is to write Bell's surface yourself, a piece of sphere and a piece of hyperbola, "
                              "without BellTrackball.surface_point.")
        if refusal:
            return say(False, refusal)
        function = _on_copies(function)
        if _untried(function, BELL_HEIGHT_CASES):
            return None
        if reads_no_input(function, BELL_HEIGHT_CASES):
            return say(False, "your function gives the same height for every d and r: it reads no input "
                              "(the question's 0.625 fits d = 0.8 on a ball of radius 1 only).")
        function = _nan_where_it_fails(function, lambda d, r: d == 0 or _on_the_seam(d, r), ())
    with np.errstate(all="ignore"):  # (the slips' own 0/0 at the singular cases)
        return check_function(function, _bell_height, BELL_HEIGHT_CASES, BELL_HEIGHT_MISTAKES, what="bell_height_3")


# --- the source tutorial's Qt trackball, transliterated -----------------------------------------


def _qt_normalized(v):
    """QVector3D::normalize: a zero vector (or one of length 1 already) is left as it is."""
    length = np.linalg.norm(v)
    return v if length == 0 or np.isclose(length, 1.0, rtol=0, atol=1e-12) else v / length


def _qt_lift(point):
    """The excerpt's lift of a point onto the sphere: z = √(1 − x² − y²), or the rim outside the ball."""
    lifted = np.array([point[0], point[1], 0.0])
    sqr_z = 1 - lifted @ lifted
    if sqr_z > 0:
        lifted[2] = np.sqrt(sqr_z)
    else:
        lifted = _qt_normalized(lifted)
    return lifted


def source_tutorial_axis_angle(last_pos, pos):
    """The source tutorial's ``TrackBall::move``, line by line: its ``m_axis`` and ``angle`` for one mouse step.

    ``last_pos`` and ``pos`` are its ``m_lastPos`` and ``p``, taken as they are: already centred,
    in radii of the ball, with y up (the excerpt itself does no centring, scaling or flip).
    ``angle`` is in degrees, as ``QQuaternion::fromAxisAndAngle`` takes it::

        m_axis = QVector3D::crossProduct(lastPos3D, currentPos3D);
        float angle = 180 / PI * asin(sqrt(QVector3D::dotProduct(m_axis, m_axis)));
        m_axis.normalize();
    """
    m_axis = np.cross(_qt_lift(last_pos), _qt_lift(pos))
    angle = 180 / np.pi * np.arcsin(np.sqrt(m_axis @ m_axis))
    return _qt_normalized(m_axis), angle


def source_tutorial_move(last_pos, pos):
    """The turn the source's ``move`` applies for one step, ``QQuaternion::fromAxisAndAngle(m_axis, angle)``, as (w, x, y, z).

    Qt's fromAxisAndAngle takes degrees and normalises the axis it is given; a zero axis
    gives the quaternion (cos(angle/2), 0, 0, 0).
    """
    m_axis, angle = source_tutorial_axis_angle(last_pos, pos)
    half = np.radians(angle) / 2
    return np.concatenate([[np.cos(half)], np.sin(half) * _qt_normalized(m_axis)])


def turn_angle_degrees(q):
    """The angle a unit quaternion (cos(θ/2), sin(θ/2) n) turns by, θ in [0°, 360°], read off as it is (q not made w ≥ 0)."""
    q = np.asarray(q, dtype=float)
    return np.degrees(2 * np.arctan2(np.linalg.norm(q[..., 1:], axis=-1), q[..., 0]))


def step_across_the_ball(arc_degrees):
    """Two points of the ball, in radii with y up, an arc apart on the sphere: symmetric about the centre, along x."""
    half = np.radians(arc_degrees) / 2
    return (-np.sin(half), 0.0), (np.sin(half), 0.0)


def _lifted_to_sphere(point):
    x, y = point
    return np.array([x, y, np.sqrt(max(0.0, 1 - x * x - y * y))])


def draw_step_angles():
    """The turn of one mouse step against the arc it spans: the arc itself, the ArcBall's 2α, the source's arcsin|p0 × p1|."""
    arcs = np.linspace(0.0, 180.0, 361)
    source = [turn_angle_degrees(source_tutorial_move(*step_across_the_ball(arc))) for arc in arcs]
    arcball = [turn_angle_degrees(ArcBall._turn(*map(_lifted_to_sphere, step_across_the_ball(arc)))) for arc in arcs]
    fig = new_figure(dpi=100)  # pyplot never sees it: under %matplotlib widget it would become a live canvas
    fig.set_size_inches(7, 4.2)
    ax = fig.add_subplot()
    ax.plot(arcs, arcs, ":", color="0.3", zorder=3, label="the arc α itself (the point under the mouse stays under it)")
    ax.plot(arcs, arcball, color="tab:blue", label="ArcBall: 2α")
    ax.plot(arcs, source, color="tab:red", label="the source's Qt move: arcsin|p₀ × p₁|")
    marks = [120.0, 180.0]
    ax.plot(marks, [turn_angle_degrees(source_tutorial_move(*step_across_the_ball(a))) for a in marks], "o", color="tab:red", clip_on=False,
            label="the source at 120° and 180°: 60° and 0°")
    ax.set(xlim=(0, 180), ylim=(0, 370), xticks=range(0, 181, 30), yticks=range(0, 361, 60),
           xlabel="arc α from p₀ to p₁ on the sphere (°)", ylabel="turn of the step (°)", title="one mouse step, three ways")
    ax.legend(loc="upper left", fontsize=8)
    return fig


def step_angles_picture():
    """``draw_step_angles`` as a still PNG image, which every backend shows alike."""
    import io

    from IPython.display import Image

    buffer = io.BytesIO()
    draw_step_angles().savefig(buffer, format="png")
    return Image(data=buffer.getvalue(), format="png")


DEMOS = {"mouse_loop": Demo(draw_mouse_loop, _mouse_loop_controls, mouse_loop_picture, moving=("kind",))}


def mouse_loop_demo():
    """What a closed mouse loop leaves behind, for each trackball mapping."""
    return DEMOS["mouse_loop"].widget()


def trackball_demo(kind="ArcBall (Shoemake)"):
    """The aircraft, turned by dragging it with the mouse (needs %matplotlib widget)."""
    return TrackballDemo(kind)


#: The square of the loop demo, in pixels: its side, and the radius of the ball it is dragged on.
LOOP_SIDE, LOOP_BALL_RADIUS = 60, 100


def check_loop_left_over_when_halved(answer):
    """Predict: the naive mapping's turn left over after a closed square loop, when the side is halved."""
    return check_choice(
        answer,
        "c",
        {"a": "the same turn", "b": "half the turn", "c": "about a quarter of the turn", "d": "no turn at all"},
        "What is left over comes only from the steps' turns not commuting, and two small turns by a and b fail to "
        "commute by an amount of order a·b: for a small loop the turn left over grows with its area, about "
        "(side/r)² radians, so half the side leaves about a quarter. The cell after the demo measures both.",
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
         (alpha / 2, "α/2 is the arcsin alone; Bell doubles it."),
         (2 * sympy.asin(2 * sympy.sin(alpha / 2)), "that is 2 arcsin|p₁ − p₀|: Bell halves the distance first, 2 arcsin(|p₁ − p₀|/2)."),
         (sympy.asin(sympy.sin(alpha)), "arcsin(sin α) is α only up to π/2 and folds back beyond (as the source's Qt trackball does); "
                                        "Bell takes arcsin(sin(α/2)), which is α for all 0 ≤ α ≤ π."),
         ],
        what="the angle",
        sample=lambda rng: {alpha: rng.uniform(0.01, np.pi)},
    )


def _sphere_point(point, c, r):
    """The repaired mapping, written out: the checker's reference, which a learner's repair may not call."""
    X, Y = (point[0] - c[0]) / r, (c[1] - point[1]) / r
    d2 = X * X + Y * Y
    if d2 > 1:
        return np.array([X, Y, 0.0]) / np.sqrt(d2)
    return np.array([X, Y, np.sqrt(1 - d2)])


def _sphere_point_unflipped(point, c, r):
    return _sphere_point((point[0], 2 * c[1] - point[1]), c, r)


def _sphere_point_without_rim(point, c, r):
    X, Y = (point[0] - c[0]) / r, (c[1] - point[1]) / r
    with np.errstate(invalid="ignore"):
        return np.array([X, Y, np.sqrt(1 - X * X - Y * Y)])


def _sphere_point_both_flipped(point, c, r):
    return _sphere_point((2 * c[0] - point[0], point[1]), c, r)


def _sphere_point_rim_not_normalised(point, c, r):
    X, Y = (point[0] - c[0]) / r, (c[1] - point[1]) / r
    d2 = X * X + Y * Y
    return np.array([X, Y, 0.0]) if d2 > 1 else np.array([X, Y, np.sqrt(1 - d2)])


#: What exercise 5 asks the learner to write without: the library's mapping (the class, its method,
#: the private steps that do it) and the checker's own reference.
SPHERE_POINT_READY_MADE = {**dict.fromkeys(("ArcBall", "TRACKBALLS", "sphere_point", "_map", "_begin", "_plane"), ()),
                           "_sphere_point": (_sphere_point,),  # the checker's reference: handed in as it is, too
                           "_lifted": (_lifted,), "_lifted_to_sphere": (_lifted_to_sphere,)}  # the course's own lifts onto the ball


def check_sphere_point_function(function):
    """Debug: a mouse-to-sphere mapping with the y flip and the rim forgotten.

    The learner's code is read before it runs: a repair that calls the library's mapping
    (``ArcBall.sphere_point`` or the steps behind it) or the checker's reference is not a repair.
    It runs on the cases that expose each bug, the point exactly on the rim among them.
    """
    if callable(function):
        if getattr(function, "__module__", None) == __name__:  # this module's own: its reference is refused, its slips are named below
            used = {"_sphere_point"} if function is _sphere_point else set()
        else:
            used = calls(function, SPHERE_POINT_READY_MADE, library_only=True)  # the stub and helpers of their own are theirs
        if used:
            return say(False, f"your sphere_point reads {', '.join(sorted(used))}: this exercise asks you to write the mapping "
                              "yourself, without ArcBall.sphere_point. Repair the two lines of the stub instead.")
    cases = [
        ("the mouse above the centre (screen y smaller)", ((200.0, 150.0), (200.0, 200.0), 100.0)),
        ("the mouse outside the ball", ((420.0, 200.0), (200.0, 200.0), 100.0)),
        ("the mouse outside the ball, up and to the left", ((80.0, 40.0), (200.0, 200.0), 100.0)),
        ("the mouse up and to the right, inside", ((260.0, 170.0), (200.0, 200.0), 100.0)),
        ("the mouse exactly on the rim", ((200.0, 300.0), (200.0, 200.0), 100.0)),
        ("the mouse at the centre", ((200.0, 200.0), (200.0, 200.0), 100.0)),
    ]
    mistakes = [
        (_sphere_point_unflipped, "screen y grows downward and the ball's Y upward: Y = (c_y − y)/r."),
        (_sphere_point_both_flipped, "that flips x too: screen x grows to the right, as the ball's X does; only y is flipped."),
        (_sphere_point_without_rim, "outside the ball 1 − X² − Y² < 0 and the square root is NaN: use the nearest point of the rim, (X, Y, 0)/√(X² + Y²)."),
        (_sphere_point_rim_not_normalised, "outside the ball (X, Y, 0) is off the sphere (longer than 1): divide it by √(X² + Y²) to reach the rim."),
    ]
    with np.errstate(invalid="ignore"):
        return check_function(function, _sphere_point, cases, mistakes, what="your sphere_point")
