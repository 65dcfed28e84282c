"""Chapter 11, composition order and a quaternion camera: a fly-through, and yaw when looking up."""


import numpy as np
from matplotlib.collections import LineCollection

from .. import algebra, rotation
from ..camera import Camera
from ..euler import from_euler
from .demo import Demo, moves, panels, slider
from .exercise import (
    TOLERANCE,
    X,
    Y,
    Z,
    as_array,
    as_sympy_column,
    calls,
    check_choice,
    check_expression,
    check_function,
    close,
    course_own,
    made_outside,
    reads_no_input,
    run_watched,
    say,
)
from .kit import presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)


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
    camera = Camera().look_at(**FLY_THROUGH_START)
    camera.yaw(np.deg2rad(yaw)).pitch(np.deg2rad(pitch)).roll(np.deg2rad(roll))
    return camera.move(forward=forward)


def draw_fly_through(yaw, pitch, roll, forward, figure=None):
    """What the camera sees (left) and a map from above (right), for the fly-through demo."""
    return fly_through_picture(figure)(yaw, pitch, roll, forward)


def fly_through_picture(figure=None):
    """``draw_fly_through``'s axes, titles and the scene from above, drawn once; returns
    ``show(yaw, pitch, roll, forward)``, which redraws the camera's view, moves the camera, its
    line of sight and their labels on the map, and returns the figure."""
    fig, (sight, above) = panels(figure, (11, 4.8), None, None)
    view = moves(sight.add_collection(LineCollection([], color="tab:blue", lw=1)))  # (one artist: quick)
    sight.set(xlim=(-1, 1), ylim=(-0.75, 0.75), aspect="equal", xticks=[], yticks=[], title="the camera's view")
    above.add_collection(LineCollection(SCENE_SEGMENTS[..., [0, 2]], color="0.75", lw=0.8))  # the scene seen from above: x, z
    position = moves(above.plot([0], [0], "o", color="tab:red")[0])
    sight_line = moves(above.annotate("", xy=(0, 0), xytext=(0, 0),
                                      arrowprops=dict(arrowstyle="->", color="tab:red", lw=2, shrinkA=0, shrinkB=0)))
    # labelled where they are (two texts: less to redraw than a legend), the camera's behind it, the sight's past the tip
    camera_label = moves(above.text(0, 0, "camera", color="tab:red", va="center", fontsize=9, clip_on=True))
    sight_label = moves(above.text(0, 0, "line of sight", color="tab:red", va="center", fontsize=9, clip_on=True))
    above.set(xlim=(-8, 8), ylim=(10, -10), aspect="equal", xlabel="x", ylabel="z", title="the scene from above (y up, toward you)")

    def show(yaw, pitch, roll, forward):
        camera = fly_through_camera(yaw, pitch, roll, forward)
        view.set_segments(camera.project_segments(SCENE_SEGMENTS))
        x, _, z = camera.position
        f = camera.forward
        position.set_data([x], [z])
        sight_line.xy = (x + 2 * f[0], z + 2 * f[2])  # the arrow's tip; its tail is the annotation's (empty) text
        sight_line.set_position((x, z))
        along = np.array([f[0], f[2]]) / max(np.hypot(f[0], f[2]), 1e-9)
        camera_label.set_position(np.array([x, z]) - 0.8 * along)
        camera_label.set_horizontalalignment("left" if along[0] < 0 else "right")
        sight_label.set_position(np.array([x, z]) + 2.4 * along)
        sight_label.set_horizontalalignment("left" if along[0] >= 0 else "right")
        return fig

    return show


def draw_euler_versus_quaternion_camera(yaw_change, figure=None):
    """Looking straight up, change the yaw by ``yaw_change`` degrees: Euler camera against quaternion camera.

    The Euler camera composes yaw about the world's up with pitch about its own right;
    at pitch 90° its yaw spins the view about the line of sight (a roll).
    """
    return camera_yaw_picture(figure)(yaw_change)


#: The camera's three axes as ``draw_euler_versus_quaternion_camera`` draws them: name, colour.
CAMERA_AXES = (("forward", "tab:red"), ("up", "tab:green"), ("right", "tab:blue"))


def camera_yaw_picture(figure=None):
    """``draw_euler_versus_quaternion_camera``'s two panels and their titles, drawn once; returns
    ``show(yaw_change)``, which turns both cameras' axes (each an arrow, or a dot or a cross where it
    points at the viewer or away, with its label) and sets the figure's title, and returns the figure."""
    fig, axes = panels(figure, (10, 4.2), None, None)
    drawn = []  # per panel, per camera axis: its arrow, its dot, its label
    for ax, title in zip(axes, ("Euler camera: yaw about the world's up", "quaternion camera: yaw about its own up")):
        for _, colour in CAMERA_AXES:
            arrow = ax.annotate("", xy=(0, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color=colour, lw=2, shrinkA=0, shrinkB=0))
            dot = ax.plot([0], [0], "o", color=colour, ms=9, mew=2)[0]
            label = ax.text(0, 0, "", color=colour, fontsize=9)
            moves(arrow, dot, label)
            drawn.append((arrow, dot, label))
        ax.set(xlim=(-2.2, 2.2), ylim=(-1.8, 1.8), aspect="equal", xticks=[], yticks=[], title=title)  # (room for the labels)
    title = moves(fig.suptitle(""))

    def show(yaw_change):
        straight_up = np.deg2rad(90)
        euler = Camera(orientation=algebra.multiply(rotation.from_axis_angle([0, 1, 0], np.deg2rad(yaw_change)),
                                                    rotation.from_axis_angle([1, 0, 0], straight_up)))
        quaternion = Camera().pitch(straight_up).yaw(np.deg2rad(yaw_change))
        vectors = [vector for camera in (euler, quaternion) for vector in (camera.forward, camera.up, camera.right)]
        for (arrow, dot, label), vector, (name, _) in zip(drawn, vectors, CAMERA_AXES * 2):
            across, up_page = vector[0], -vector[2]
            text = f"{name}\n(y = {round(vector[1], 2) + 0.0:+.2f})".replace("-", "−")
            at_the_viewer = np.hypot(across, up_page) < 0.05  # pointing at the viewer (or away): a dot (a cross), its label beside
            arrow.set_visible(not at_the_viewer)
            dot.set_visible(at_the_viewer)
            if at_the_viewer:
                dot.set_marker("o" if vector[1] > 0 else "x")
                label.set_text(text + (",\ntoward you" if vector[1] > 0 else ",\naway"))
                label.set(position=(0.12, 0.0), ha="left", va="center", clip_on=True)
                continue
            arrow.xy = (across, up_page)  # the arrow's tip; its tail, the annotation's (empty) text, stays at 0
            ha = "left" if across > 0.1 else "right" if across < -0.1 else "center"
            va = "center" if ha != "center" else "bottom" if up_page > 0 else "top"
            label.set_text(text)
            label.set(position=(1.25 * across, 1.25 * up_page), ha=ha, va=va, clip_on=False)
        title.set_text(f"looking straight up, then yaw {yaw_change:.0f}°".replace("-", "−") + " (seen from above: x right, −z up the page)")
        return fig

    return show


def _fly_through_controls():
    return {
        "yaw": slider(0.0, -180.0, 180.0, 5.0, "yaw (°)"),
        "pitch": slider(0.0, -89.0, 89.0, 1.0, "pitch (°)"),
        "roll": slider(0.0, -180.0, 180.0, 5.0, "roll (°)"),
        "forward": slider(2.0, -4.0, 10.0, 0.25, "forward"),
    }


def _camera_yaw_controls():
    return {"yaw_change": slider(40.0, -180.0, 180.0, 5.0, "yaw by (°)")}


def _camera_frame(position, orientation, point, turn=lambda R: R.T, move=-1.0):
    """``turn(R) (p + move · c)`` with R = R(o): the reference (Rᵀ (p − c)) and its slips, in one line each."""
    R = rotation.to_matrix(orientation)
    return turn(R) @ (np.asarray(point, float) + move * np.asarray(position, float))


def _to_camera_by_hand(position, orientation, point):
    """The reference of Exercise 1, R(o)ᵀ (p − c), built from its definition, not with the Camera it checks."""
    return _camera_frame(position, orientation, point)


#: The cases of Exercise 1, (position, orientation, point): the question's camera (unturned, 5 from the
#: origin), one turned at the origin (where R and Rᵀ differ and the position cannot show), one looking
#: straight down from above (turned and moved), and one turned about (1, 2, 3) at a point off that axis.
TO_CAMERA_CASES = [
    ("a camera at (0, 0, 5) looking at the origin, y up, and the point (1, 0, 0)",
     ((0.0, 0.0, 5.0), rotation.from_axis_angle([0, 1, 0], 0.0), (1.0, 0.0, 0.0))),
    ("a camera at the origin turned by a yaw of 90° (looking down −x), and the point (−2, 0, 1)",
     ((0.0, 0.0, 0.0), rotation.from_axis_angle([0, 1, 0], np.pi / 2), (-2.0, 0.0, 1.0))),
    ("a camera at (0, 2, 0) pitched 90° down (looking down −y), and the point (1, 0, −1)",
     ((0.0, 2.0, 0.0), rotation.from_axis_angle([1, 0, 0], -np.pi / 2), (1.0, 0.0, -1.0))),
    ("a camera at (3, −1, 2) turned by 0.7 rad about (1, 2, 3), and the point (−1, 0.5, 2)",
     ((3.0, -1.0, 2.0), rotation.from_axis_angle([1, 2, 3], 0.7), (-1.0, 0.5, 2.0))),
]

#: Exercise 1's slips, each a function of (position, orientation, point). The first five are the old
#: value exercise's, named on the question's camera; the others show on a turned camera.
TO_CAMERA_MISTAKES = [
    (lambda c, o, p: np.asarray(p, float),
     "that is the world point itself: in the camera's coordinates it is measured from the camera, "
     "which stands 5 away and looks down its own −z."),
    (lambda c, o, p: _camera_frame(c, o, p) * [1, 1, -1],
     "the camera looks down its −z axis: a point in front of it has a negative z."),
    (lambda c, o, p: _camera_frame(c, o, p) * [-1, 1, 1],
     "x to the right stays x to the right: facing −z with y up, right is +x."),
    (lambda c, o, p: _camera_frame(c, o, np.zeros(3)),
     "that is the origin, the point the camera looks at: (1, 0, 0) is 1 to the right of it."),
    (lambda c, o, p: -_camera_frame(c, o, p),
     "that is the camera's position seen from the point, eye − p: in the camera's coordinates it is p − eye, "
     "measured from the camera."),
    (lambda c, o, p: _camera_frame(c, o, p, move=1.0),
     "it adds the camera's position, p + c: a point is measured from the camera, p − c, before it is turned."),
    (lambda c, o, p: _camera_frame(c, o, p, move=0.0),
     "it turns the point but does not move it: camera coordinates are measured from the camera, so subtract its position first, "
     "R(o)ᵀ (p − c)."),
    (lambda c, o, p: _camera_frame(c, o, p, turn=lambda R: np.eye(3)),
     "it moves to the camera but does not turn: a turned camera measures along its own axes, R(o)ᵀ (p − c)."),
    (lambda c, o, p: _camera_frame(c, o, p, turn=lambda R: R),
     "it turns p − c by R(o), o (p − c) o*, the camera's own turn (camera → world): to the camera's coordinates is the "
     "inverse turn, R(o)ᵀ (p − c) = o* (p − c) o."),
    (lambda c, o, p: _camera_frame(c, o, p, move=0.0) - np.asarray(c, float),
     "it turns p, then subtracts c: c is a world point, so subtract it in world coordinates first, then turn, R(o)ᵀ (p − c)."),
    (lambda c, o, p: _camera_frame(c, o, p, turn=lambda R: R, move=0.0) - np.asarray(c, float),
     "it turns p by R(o), the camera's own turn, then subtracts c: subtract c first, then turn back by R(o)ᵀ, R(o)ᵀ (p − c)."),
]

#: What Exercise 1's function may not read: the Camera's matrices, the inverses of a whole pose that
#: the library or SciPy work out (a dual quaternion's, a Transform's), and the checker's reference.
TO_CAMERA_BARRED = {
    "view_matrix": Camera.view_matrix,
    "view_matrix_gl": Camera.view_matrix_gl,
    "transform_point": (),
    "Transform": (),
    "Translation": (),
    "RigidTransform": (),
    "from_rotation_translation": (),
    "_to_camera_by_hand": _to_camera_by_hand,
}


#: How a refusal names what it read.
_TO_CAMERA_SPELLED = {"view_matrix": "Camera.view_matrix", "view_matrix_gl": "Camera.view_matrix_gl",
                      "transform_point": "dual_quaternion.transform_point (by the inverse of the camera's pose)",
                      "Transform": "transforms.Transform (its inverse)", "Translation": "transforms.Translation (its inverse)",
                      "RigidTransform": "SciPy's RigidTransform (its inverse)",
                      "from_rotation_translation": "dual_quaternion.from_rotation_translation (the camera's pose, to invert)"}


def _point_of(output):
    """A learner's point: three numbers, or a column of three, or the homogeneous (x, y, z, 1)."""
    try:
        entries = np.asarray(output, dtype=float).ravel()
    except (TypeError, ValueError):
        return output
    if entries.shape == (4,) and np.isclose(entries[3], 1.0):
        return entries[:3]  # (x, y, z, 1): the point is its first three entries
    return entries if entries.shape == (3,) else output


def _check_naming_the_slip(function, reference, cases, mistakes, what, as_rotation=False):
    """``check_function``, but a slip the function makes on *every* case is named on the first case that exposes it.

    Slips that give the same answer on the question's case (p + c and a flipped z, say) are told
    apart by the other cases, so each is named for what it is.
    """
    if callable(function):
        try:
            with np.errstate(all="ignore"):
                outputs = [function(*args) for _, args in cases]
        except Exception:  # noqa: BLE001  (the learner's code: check_function reports it with its case)
            outputs = None
        if outputs is not None and not all(output is None for output in outputs):
            for buggy, message in mistakes:
                wrong = [np.asarray(buggy(*args), dtype=float) for _, args in cases]
                got = [as_array(output, w.shape) for output, w in zip(outputs, wrong)]
                if all(g is not None and close(g, w, as_rotation) for g, w in zip(got, wrong)):
                    exposed = next(description for (description, args), w in zip(cases, wrong)
                                   if not close(w, np.asarray(reference(*args), dtype=float), as_rotation))
                    return say(False, f"{exposed}: {message}")
    return check_function(function, reference, cases, mistakes, as_rotation=as_rotation, what=what)


#: The course module's own helpers that compute an answer of Exercises 1, 2 and 5: a learner's code
#: that calls them hands the exercise to the course.
#: (Their references, called, are refused with their own message, as the checker's own reference.)
COURSE_ANSWERS = {"_camera_frame", "_turned", "_forward_after", "_camera_pose"}


def _course_own(function, slips):
    """The message for an answer that is this module's own function (not one of the ``slips`` its checker
    names), or that calls one of its helpers that compute the answer; else None."""
    return course_own(function, __name__, slips, COURSE_ANSWERS)


def _camera_reads(function, barred):
    """Which of ``barred`` the learner's ``function`` reads (``exercise.calls``, library_only): read, never run."""
    return sorted(calls(function, barred, library_only=True))


def check_point_in_camera_coordinates(function):
    """Exercise 1: ``to_camera_1(position, orientation, point)``, the world point in the camera's coordinates, R(o)ᵀ (p − c).

    Run on the question's camera at (0, 0, 5) and on cameras that show each slip: turned (R and
    Rᵀ differ), away from the origin (the position shows), both. The code is read before it runs:
    the Camera's view matrices, and the inverse of a whole pose done by the library, are refused.
    The homogeneous (x, y, z, 1), or a column of three, is right too.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function, [slip for slip, _ in TO_CAMERA_MISTAKES]) if callable(function) else None
    if own:
        return say(False, own)
    learners = callable(function) and getattr(function, "__module__", None) != __name__  # the slips above are not answers
    if learners:
        used = _camera_reads(function, TO_CAMERA_BARRED)
        if "_to_camera_by_hand" in used:
            return say(False, "your function calls the checker's own reference, _to_camera_by_hand: it is barred in this exercise. "
                              "Work the point out from the position and the orientation.")
        if used:
            named = " and ".join(_TO_CAMERA_SPELLED.get(name, name) for name in used)
            return say(False, f"your function calls {named}, which takes the point to the camera for you: it is barred "
                              "in this exercise. Subtract the camera's position, then turn back by the orientation: "
                              "R(o)ᵀ (p − c), or o* (p − c) o.")
        if reads_no_input(function, TO_CAMERA_CASES):
            return say(False, "your function gives the same point for every camera and every point: it reads no input "
                              "(the question's answer fits its camera and its point only).")

        def as_a_point(position, orientation, point):
            return _point_of(function(position, orientation, point))
    else:
        as_a_point = function
    return _check_naming_the_slip(as_a_point, _to_camera_by_hand, TO_CAMERA_CASES, TO_CAMERA_MISTAKES, what="to_camera_1")


def _turned(orientation, roll, yaw, order="local", half=True):
    """The orientation after a roll, then a yaw (radians), composed in ``order``; the reference and its slips."""
    def quaternion(axis, angle):
        if half:
            return rotation.from_axis_angle(axis, angle)
        return np.array([np.cos(angle), *(np.sin(angle) * np.asarray(axis, float))])  # the whole angle: a slip

    o, q_roll, q_yaw = np.asarray(orientation, float), quaternion(Z, roll), quaternion(Y, yaw)
    product = algebra.multiply
    return {
        "local": lambda: product(product(o, q_roll), q_yaw),  # each turn about the camera's own axis, on the right
        "world": lambda: product(q_yaw, product(q_roll, o)),
        "yaw first": lambda: product(product(o, q_yaw), q_roll),
        "yaw about world": lambda: product(q_yaw, product(o, q_roll)),
        "roll about world": lambda: product(product(q_roll, o), q_yaw),
        "from the identity": lambda: product(q_roll, q_yaw),
    }[order]()


def _forward_after(orientation, roll, yaw, order="local", half=True, look=-Z):
    return rotation.rotate(_turned(orientation, roll, yaw, order, half), look)


def _forward_after_by_hand(orientation, roll_degrees, yaw_degrees):
    """The reference of Exercise 2, R(o q_z q_y)(0, 0, −1), from the products, not with the Camera it checks."""
    return _forward_after(orientation, np.deg2rad(roll_degrees), np.deg2rad(yaw_degrees))


#: The cases of Exercise 2, (orientation, roll in degrees, yaw in degrees): the question's, other angles from
#: the identity (where a turn about the world's axes is the same as the two turns in the other order), and
#: two turned starts, where the world and the local, and the two orders, all differ.
FORWARD_AFTER_CASES = [
    ("a new camera, a roll by 90° and a yaw by 90°", (rotation.IDENTITY, 90.0, 90.0)),
    ("a new camera, a roll by 30° and a yaw by 50°", (rotation.IDENTITY, 30.0, 50.0)),
    ("a camera pitched up 40°, a roll by 90° and a yaw by 90°", (rotation.from_axis_angle(X, np.deg2rad(40)), 90.0, 90.0)),
    ("a camera turned by 0.7 rad about (1, 2, 3), a roll by 30° and a yaw by −60°",
     (rotation.from_axis_angle([1, 2, 3], 0.7), 30.0, -60.0)),
]

FORWARD_AFTER_MISTAKES = [
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), np.deg2rad(y), "world"),
     "it turns about the world's axes, each turn on the left, q_y q_z o: the camera's own roll and yaw multiply on the right, "
     "o · q_z(roll) · q_y(yaw)."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), np.deg2rad(y), "yaw first"),
     "that is the yaw before the roll, o · q_y · q_z (or the yaw alone: a roll after it keeps the line of sight): the roll comes "
     "first, so its factor stands next to o, o · q_z(roll) · q_y(yaw), and the yaw turns about where the roll has left the camera's up."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), np.deg2rad(y), "yaw about world"),
     "that is a yaw about the world's up, after the camera's own roll: a yaw about the camera's own up turns about where the "
     "roll has left its up, on the right, o · q_z · q_y."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), np.deg2rad(y), "roll about world"),
     "it rolls about the world's z (on the left): the camera's own roll is about its line of sight, o · q_z(roll), on the right."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), np.deg2rad(y), "from the identity"),
     "it turns from the identity, whatever the start: the camera starts at o, and the turns multiply onto it, o · q_z · q_y."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), np.deg2rad(y), look=Z),
     "that is R(o′)(0, 0, 1), the camera's back: it looks down its own −z, R(o′)(0, 0, −1)."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), -np.deg2rad(y)),
     "that yaws the other way: a positive yaw, right-handed about the camera's own up, looks to its left."),
    (lambda o, r, y: rotation.rotate(algebra.conjugate(_turned(o, np.deg2rad(r), np.deg2rad(y))), -Z),
     "that turns −z by o′*, R(o′)ᵀ: the camera's axes in the world are its own turned by o′, o′ (0, 0, −1) o′*."),
    (lambda o, r, y: _forward_after(o, r, y),
     "it turns by the degrees as radians (a roll and a yaw of 90 rad for 90°): from_axis_angle and Camera's turns take radians, "
     "whatever the tutorial's yaw comment says; 90° is np.pi / 2, np.deg2rad converts."),
    (lambda o, r, y: _forward_after(o, r, np.deg2rad(y)),
     "only the yaw is converted to radians (the tutorial's yaw says 'in degree'): here both angles are degrees, convert each once."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), y),
     "only the roll is converted to radians: here both angles are degrees, convert each once."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), 0.0),
     "that is where the camera looks before the yaw: the roll keeps the line of sight, but the yaw turns it."),
    (lambda o, r, y: _forward_after(o, np.deg2rad(r), np.deg2rad(y), half=False),
     "that turns by twice each angle: the quaternion of a turn by θ about n is (cos θ/2, sin(θ/2) n); from_axis_angle halves it."),
]

#: What Exercise 2's function may not read: a Camera (its roll, yaw, pitch, rotate, forward and view
#: matrix would turn and look for it), the chapter's fly-through camera, and the checker's reference.
#: ``rotate`` is not barred by name: ``qe.rotate(o, v)``, R(o) v, is the learner's to use.
FORWARD_AFTER_BARRED = {
    "Camera": Camera,
    "fly_through_camera": fly_through_camera,
    "roll": Camera.roll,
    "yaw": Camera.yaw,
    "pitch": Camera.pitch,
    "forward": Camera.forward,
    "look_at": Camera.look_at,
    "view_matrix": Camera.view_matrix,
    "view_matrix_gl": Camera.view_matrix_gl,
    "_forward_after_by_hand": _forward_after_by_hand,
}


#: Exercise 2's Euler-angle shortcuts: qe.from_euler and SciPy's from_euler("ZY", …, degrees=True)
#: compose the two turns in the order of the sequence and convert the degrees.
FORWARD_AFTER_EULER = {"from_euler": (from_euler,)}


def check_forward_after_local_yaw(function):
    """Exercise 2: ``forward_after_2(orientation, roll_degrees, yaw_degrees)``, where the camera looks after a roll, then a yaw.

    Both turns are the camera's own, so they multiply on the right, o′ = o q_z(roll) q_y(yaw), and it
    looks along R(o′)(0, 0, −1). Run on the question's new camera (roll and yaw by +90°: it looks
    down, −y), on other angles and on turned starts. The code is read before it runs: a Camera,
    whose turns and forward would do the work, is refused.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function, [slip for slip, _ in FORWARD_AFTER_MISTAKES]) if callable(function) else None
    if own:
        return say(False, own)
    if callable(function) and getattr(function, "__module__", None) != __name__:  # the slips above are not answers
        euler = sorted(calls(function, FORWARD_AFTER_EULER, library_only=True))
        if euler:
            return say(False, f"your function calls {', '.join(euler)}: an Euler-angle sequence composes the two turns in its own "
                              "order, and converts the degrees, for you. Build each turn's quaternion with qe.from_axis_angle "
                              "(in radians) and multiply them onto the orientation yourself.")
        cameras = {name: value for name, value in getattr(function, "__globals__", {}).items() if isinstance(value, Camera)}
        used = _camera_reads(function, {**FORWARD_AFTER_BARRED, **cameras})  # a camera of the notebook's, read, is a Camera too
        if "_forward_after_by_hand" in used:
            return say(False, "your function calls the checker's own reference, _forward_after_by_hand: it is barred in this exercise. "
                              "Multiply the turns onto the orientation yourself.")
        if used:
            named = ", ".join(f"the Camera {name}" if name in cameras else name if name in ("Camera", "fly_through_camera")
                              else f"Camera.{name}" for name in used)
            spelled = "np.roll, or " if "roll" in used else ""
            return say(False, f"your function reads {named}: a Camera's turns and its forward do this exercise for you, so they are "
                              f"barred here (the check reads names: {spelled}a name of your own spelled like one of the Camera's, "
                              "is read as the Camera's; rename it). "
                              "Multiply the roll and the yaw onto the orientation with qe.multiply, then turn (0, 0, −1) by the result.")
        if reads_no_input(function, FORWARD_AFTER_CASES):
            return say(False, "your function gives the same direction for every start and every angle: it reads no input "
                              "(the question's answer fits its camera and its two quarter turns only).")
    return _check_naming_the_slip(function, _forward_after_by_hand, FORWARD_AFTER_CASES, FORWARD_AFTER_MISTAKES,
                                  what="forward_after_2")


def _roll_on_the_right(orientation, angle):
    """The reference of Exercise 3: the tutorial's roll q_(R(o)z)(θ) o, written as the one product o q_z(θ)."""
    return algebra.multiply(orientation, rotation.from_axis_angle(Z, angle))


def _whole_angle_quaternion(axis, angle):
    """(cos θ, sin θ n): the half angle forgotten, a turn by 2θ (a slip)."""
    return np.array([np.cos(angle), *(np.sin(angle) * np.asarray(axis, float))])


#: The cases of Exercise 3, (o, angle in radians): the question's, the identity (where a product on the left
#: and one on the right agree, so both are right there), a yawed camera rolled the other way, a half turn
#: (w = 0) and a generic o rolled far, where the world's z and the camera's own differ.
ROLL_CASES = [
    ("the question's o = q_(1, 2, 3)(0.7), rolled by 0.4", (rotation.from_axis_angle([1, 2, 3], 0.7), 0.4)),
    ("the identity, rolled by 0.4 (there a left and a right product agree)", (rotation.IDENTITY, 0.4)),
    ("a camera yawed by 90°, q_y(π/2), rolled by −0.9", (rotation.from_axis_angle(Y, np.pi / 2), -0.9)),
    ("a half turn about x (w = 0), rolled by 1.2", (rotation.from_axis_angle(X, np.pi), 1.2)),
    ("o = (1, 2, 3, 4)/√30, rolled by 2.5", (algebra.normalize([1.0, 2.0, 3.0, 4.0]), 2.5)),
]

#: o handed to SciPy without ``scalar_first=True``: ``Rotation.from_quat`` reads (w, x, y, z) as (x, y, z, w).
_SCIPY_SCALAR_LAST = ("that reads o scalar last: SciPy's Rotation.from_quat takes (x, y, z, w) unless it is told scalar_first=True, "
                      "and quatedu's o is (w, x, y, z), so SciPy turned by another rotation. Pass scalar_first=True to from_quat, "
                      "and to as_quat for the answer.")

#: Exercise 3's slips, each a function of (o, angle), compared as rotations.
ROLL_MISTAKES = [
    (lambda o, angle: algebra.multiply(rotation.from_axis_angle(Z, angle), o),
     "that is q_z(θ) o, a turn about the world's z, on the left (with the world's z the left product is another roll): "
     "the tutorial's axis is the camera's own z carried into the world, R(o) z, and a turn about the camera's own axis "
     "multiplies on the right, about that axis as the camera has it, before any turning."),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(rotation.rotate(o, Z), angle)),
     "that is o · q_(R(o)z)(θ): the world axis R(o) z, put on the right. On the right the axis is the camera's own, as the "
     "camera has it before any turning (about R(o) z the turn goes on the left: the tutorial's form)."),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(Z, -angle)),
     "that rolls the other way: a roll by +θ about +z is right-handed, o · q_z(+θ)."),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(Z, angle / 2)),
     "that rolls by θ/2, half the angle: from_axis_angle takes the whole angle and halves it itself."),
    (lambda o, angle: algebra.multiply(o, _whole_angle_quaternion(Z, angle)),
     "that rolls by 2θ: (cos θ, sin θ z) is the turn by twice the angle; the quaternion of a turn by θ is (cos θ/2, sin(θ/2) z), "
     "which from_axis_angle builds."),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(Z, np.deg2rad(angle))),
     "that reads the angle as degrees (0.4° for 0.4): the tutorial's roll takes radians (its comment says 'in radian'), "
     "as from_axis_angle does."),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(Z, np.rad2deg(angle))),
     "that turns by the angle converted to degrees (22.9 for 0.4) and handed over as radians: a turn by 22.9 rad. The angle is "
     "in radians already, and from_axis_angle takes radians: pass it as it is (np.deg2rad is for an angle given in degrees)."),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(X, angle)),
     "that turns about the camera's own x, its right: a pitch. A roll turns about the line of sight, and the camera looks down "
     "its own −z, so the roll is about its own z: o · q_z(θ)."),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(Y, angle)),
     "that turns about the camera's own y, its up: a yaw. A roll turns about the line of sight, and the camera looks down "
     "its own −z, so the roll is about its own z: o · q_z(θ)."),
    (lambda o, angle: algebra.multiply(o, [0.0, 0.0, np.sin(angle / 2), np.cos(angle / 2)]),
     "that multiplies by (0, 0, sin θ/2, cos θ/2), the roll written scalar last (SciPy's default order) and read scalar first: "
     "quatedu's quaternions are (w, x, y, z), so the roll about z is (cos θ/2, 0, 0, sin θ/2)."),
    (lambda o, angle: algebra.multiply(np.asarray(o, float)[[3, 0, 1, 2]], rotation.from_axis_angle(Z, angle)),
     _SCIPY_SCALAR_LAST),
    (lambda o, angle: algebra.multiply(np.asarray(o, float)[[3, 0, 1, 2]], rotation.from_axis_angle(Z, angle))[[1, 2, 3, 0]],
     _SCIPY_SCALAR_LAST),
    (lambda o, angle: algebra.multiply(o, rotation.from_axis_angle(Z, 0.4)),
     "that rolls by 0.4, the question's angle, whatever angle it is given: the function answers for every angle, so roll by angle."),
    (lambda o, angle: algebra.multiply(rotation.from_axis_angle([1, 2, 3], 0.7), rotation.from_axis_angle(Z, angle)),
     "that starts from the question's o, q_(1, 2, 3)(0.7), whatever o it is given: the function answers for every orientation, "
     "so start from o."),
    (lambda o, angle: np.asarray(o, float), "that is o before the roll: the roll is a second factor of the product."),
    (lambda o, angle: rotation.from_axis_angle(Z, angle),
     "that is the roll alone, from the identity: the camera starts at o, and the roll comes after it."),
    (lambda o, angle: algebra.multiply(algebra.conjugate(o), rotation.from_axis_angle(Z, angle)),
     "that starts from o*, the inverse of o: the camera's orientation is o itself."),
    (lambda o, angle: algebra.multiply(algebra.multiply(o, rotation.from_axis_angle(Z, angle)), algebra.conjugate(o)),
     "that is o q_z o*, the roll carried into world axes (the tutorial's left factor q_(R(o)z)), not the new orientation: "
     "the orientation is that factor times o, and the exercise asks for that product written as o · q."),
]

#: What Exercise 3's function may not read: a Camera (its roll turns on the right for you, its rotate is the
#: tutorial's left product), the chapter's fly-through camera, and the checker's reference.
ROLL_CAMERA = {
    "Camera": Camera,
    "fly_through_camera": fly_through_camera,
    "roll": Camera.roll,
    "yaw": Camera.yaw,
    "pitch": Camera.pitch,
    "_turn_locally": Camera._turn_locally,
    "look_at": Camera.look_at,
    "_roll_on_the_right": _roll_on_the_right,
}

#: What turns the camera's z into the world's, R(o) z: the tutorial's axis for its product on the left
#: (qe.rotate, Quaternion.rotate and Camera.rotate share the name), or the matrix whose column it is.
ROLL_WORLD_AXIS = {"rotate": (), "to_matrix": (), "to_matrix_assuming_unit": (), "apply": (), "as_matrix": (),
                   "rotate_point": (), "to_rotation_matrix": (), "transform_point": ()}

#: o*, which one product of o and an axis quaternion has no use for: it builds the sandwich o q_z o* that
#: carries the axis into the world (the left product again), or starts from the inverse.
ROLL_CONJUGATE = {"conjugate": (), "inverse": ()}


def _products_run(function, args):
    """Run ``function(*args)`` and watch the quaternion products it computes: its output, and each
    (left, right, result) of quatedu's ``multiply`` (a ``Quaternion``'s ``*`` calls it too), of SciPy's
    ``Rotation`` composition and of sympy's ``Quaternion`` product, as four numbers scalar first (None
    where a factor is not one numeric quaternion).

    The function runs once, watched (``exercise.run_watched``: the caller's profiler, debugger or
    coverage is left as it was, and nothing in the library is replaced)."""
    import inspect

    from scipy.spatial.transform import Rotation
    from sympy.algebras.quaternion import Quaternion as SympyQuaternion

    watched = {inspect.unwrap(algebra.multiply).__code__: ("p", "q"), Rotation.__mul__.__code__: ("self", "other"),
               inspect.unwrap(SympyQuaternion._generic_mul).__code__: ("q1", "q2")}
    products, started = [], {}

    def quaternion(value):
        try:
            if isinstance(value, Rotation):
                value = value.as_quat(scalar_first=True)
            elif isinstance(value, SympyQuaternion):
                value = [value.a, value.b, value.c, value.d]
            array = np.asarray(value, dtype=float)
        except Exception:  # noqa: BLE001  (a symbol, a batch, anything else: not one numeric quaternion)
            return None
        return array if array.shape == (4,) else None

    def watch(frame, event, arg):
        names = watched.get(frame.f_code)
        if names is not None:
            if event == "call":
                started[id(frame)] = [quaternion(frame.f_locals.get(name)) for name in names]
            elif event == "return" and id(frame) in started:
                products.append((*started.pop(id(frame)), quaternion(arg)))

    output = run_watched(function, args, watch, name="quatedu: Exercise 3's products")
    return output, products


def _same_rotation(p, q):
    """p and q turn alike: parallel in four dimensions, whatever their lengths and signs."""
    lengths = np.linalg.norm(p) * np.linalg.norm(q)
    return bool(lengths > 0 and abs(abs(np.dot(p, q)) - lengths) <= TOLERANCE * lengths)


def _tutorial_left_product(function):
    """True when ``function``, right on the question's case, got its answer from a product with o on the
    right, p · o: then p can only be q_(R(o)z)(θ), the camera's z carried into the world, and the product
    is the tutorial's own left form, whatever wrote R(o) z (by hand, from chapter 3's third column, or the
    sandwich o z o* with o* typed by its signs). It has the value of o · q_z(θ) at every unit o, so no
    value tells the two apart; the products the function computes do. A function that also computes
    o · q with the answer's value (the right product, checked against the left one) is not refused."""
    o, angle = ROLL_CASES[0][1]
    try:
        output, products = _products_run(function, (o, angle))
        output = np.asarray(output, dtype=float)
    except Exception:  # noqa: BLE001  (the learner's code: check_function reports it with its case)
        return False
    if output.shape != (4,) or not _same_rotation(output, _roll_on_the_right(o, angle)):
        return False

    def o_and_a_turn(o_side, other_side):  # o on one side of the product, a turn (not the identity) on the other
        return o_side is not None and other_side is not None and _same_rotation(o_side, o) \
            and not _same_rotation(other_side, rotation.IDENTITY)

    made = [(left, right) for left, right, result in products if result is not None and _same_rotation(result, output)]
    # refused only when no product o · q gives the answer too: a right product checked against the left one is right
    return any(o_and_a_turn(right, left) for left, right in made) and not any(o_and_a_turn(left, right) for left, right in made)


def check_tutorial_world_space_roll(function):
    """Exercise 3: ``roll_as_right_product_3(o, angle)``, the tutorial's roll q_(R(o)z)(θ) o as one product, o q_z(θ).

    Run on the question's o and 0.4, on the identity (where left and right agree), on a negative
    angle, a half turn and a generic o. The code is read before it runs: a Camera, the world axis
    R(o) z (rotate, to_matrix, SciPy's apply), o* and the course's reference are refused, so the
    tutorial's left product, or the library's roll, does not pass for the right one. The left product
    with R(o) z worked out by hand has the right value at every unit o; it is refused by watching
    the products the function computes (``_tutorial_left_product``): its answer is a product with o on the right.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function, [slip for slip, _ in ROLL_MISTAKES]) if callable(function) else None
    if own:
        return say(False, own)
    if callable(function) and getattr(function, "__module__", None) != __name__:  # the slips above are not answers
        cameras = {name: value for name, value in getattr(function, "__globals__", {}).items() if isinstance(value, Camera)}
        used = _camera_reads(function, {**ROLL_CAMERA, **cameras})
        if "_roll_on_the_right" in used:
            return say(False, "your function calls the checker's own reference, _roll_on_the_right: it is barred in this exercise. "
                              "Write the product yourself.")
        if used:
            named = ", ".join(f"the Camera {name}" if name in cameras else name if name in ("Camera", "fly_through_camera")
                              else f"Camera.{name}" for name in used)
            spelled = "np.roll, or " if "roll" in used else ""
            return say(False, f"your function reads {named}: a Camera's roll multiplies on the right for you, and its rotate is the "
                              f"tutorial's product on the left, so both are barred here (the check reads names: {spelled}a name of "
                              "your own spelled like one of the Camera's is read as the Camera's; rename it). "
                              "Write the orientation as o times an axis quaternion, with qe.multiply and qe.from_axis_angle.")
        world = _camera_reads(function, ROLL_WORLD_AXIS)
        if world:
            return say(False, f"your function calls {', '.join(world)}: that turns the camera's z into the world's, R(o) z, the axis of "
                              "the tutorial's product on the left, q_(R(o)z)(θ) o. The exercise is to see that the same roll is one product "
                              "o · q, with q about an axis the camera has before any turning: it needs no rotate and no matrix.")
        inverse = _camera_reads(function, ROLL_CONJUGATE)
        if inverse:
            return say(False, f"your function calls {', '.join(inverse)}: one product of o and an axis quaternion has no o* in it "
                              "(the sandwich o q o* carries an axis into the world, the tutorial's left factor; o* q starts from the "
                              "inverse). Multiply o by the roll's quaternion, on the side where the camera's own z is its axis.")
        if reads_no_input(function, ROLL_CASES):
            return say(False, "your function gives the same quaternion for every o and every angle: it reads no input "
                              "(the question's answer fits its o and its 0.4 only).")
        if _tutorial_left_product(function):
            return say(False, "your function's answer is a product p · o, o on the right, with p the turn about R(o) z worked out "
                              "by hand: that is the tutorial's own form, the question typed back. It gives the right orientation "
                              "(the rule above: a turn about the world axis R(o) n on the left of o is the turn about the camera's own "
                              "n on its right), which is why every case agrees. But the exercise asks for the other side of that "
                              "equality, the form a camera's own roll takes: o on the left, times a turn about an axis the camera "
                              "has before any turning. Write it as o · q, with no R(o) z in it.")
    return _check_naming_the_slip(function, _roll_on_the_right, ROLL_CASES, ROLL_MISTAKES, what="roll_as_right_product_3",
                                  as_rotation=True)


DEMOS = {
    "fly_through": Demo(draw_fly_through, _fly_through_controls, fly_through_picture, moving=("yaw", "pitch", "roll", "forward")),
    "camera_yaw": Demo(draw_euler_versus_quaternion_camera, _camera_yaw_controls, camera_yaw_picture, moving=("yaw_change",)),
}


def fly_through_demo():
    """Yaw, pitch, roll and forward sliders flying the camera through a scene."""
    return DEMOS["fly_through"].widget()


def camera_yaw_demo():
    """An Euler camera and a quaternion camera looking straight up, yawing."""
    return DEMOS["camera_yaw"].widget()


#: The opening prediction's options.
YAW_WHEN_PITCHED_CHOICES = {"a": "it turns the view left and right", "b": "it spins the view about the line of sight"}


def check_yaw_when_pitched(answer):
    """Predict: the fly-through camera pitched 80° up, then yawed."""
    return check_choice(
        answer,
        "b",
        YAW_WHEN_PITCHED_CHOICES,
        "The three sliders are angles applied in a fixed order from the start: yaw, then pitch, then roll, each about the camera's "
        "own axis at that moment (Euler angles). The yaw comes before the pitch, so it turns about the start's up, which at pitch 80° "
        "is almost the line of sight: the view mostly spins (the cell after the demo measures it). To look left and right, yaw after "
        "the pitch, as camera.yaw does on a pitched camera.",
    )


def forward_symbols():
    """The symbols of Exercise 4: the components of the orientation o = (w, x, y, z), real."""
    import sympy

    return sympy.symbols("w x y z", real=True)


def _forward_of(w, x, y, z):
    """The reference of Exercise 4: minus the third column of R(o), where a camera with o = (w, x, y, z) looks."""
    return [-2 * (x * z + w * y), -2 * (y * z - w * x), -(1 - 2 * (x**2 + y**2))]



#: What Exercise 4's function may not read: the library's and sympy's rotations of a vector and their
#: matrices (qe.rotate, Quaternion.rotate and Camera.rotate share a name; to_matrix is the library's and
#: the Quaternion's), SciPy's Rotation, a Camera's forward, and the checker's reference.
FORWARD_SHORTCUTS = {
    "rotate": (rotation.rotate,),
    "to_matrix": (rotation.to_matrix,),
    "to_matrix_assuming_unit": (),
    "rotate_point": (),
    "to_rotation_matrix": (),
    "transform_point": (),
    "AngleAxis": (),
    "Rotation": (),
    "from_quat": (),
    "Camera": (Camera,),
    "forward": (Camera.forward,),
    "view_matrix": (Camera.view_matrix,),
    "_forward_of": (_forward_of,),
}

#: How a refusal names what it read.
_FORWARD_SPELLED = {"rotate": "rotate (qe.rotate or a Quaternion's rotate)", "to_matrix": "to_matrix (R(o) itself)",
                    "rotate_point": "sympy's Quaternion.rotate_point", "to_rotation_matrix": "to_rotation_matrix (R(o) itself)",
                    "Rotation": "SciPy's Rotation", "from_quat": "SciPy's Rotation.from_quat", "Camera": "a Camera",
                    "forward": "Camera.forward", "view_matrix": "Camera.view_matrix",
                    "transform_point": "dual_quaternion.transform_point", "AngleAxis": "transforms.AngleAxis"}


def _unit_quaternion_sample(symbols):
    def sample(rng):
        q = rng.normal(size=4)
        return dict(zip(symbols, q / np.linalg.norm(q)))

    return sample


def _same_where_evaluated(first, second, symbols):
    """True when two columns in ``symbols`` agree at a few unit quaternions (or cannot both be evaluated)."""
    import sympy

    sample, rng = _unit_quaternion_sample(symbols), np.random.default_rng(3)
    for _ in range(3):
        point = sample(rng)
        try:
            a = np.array(sympy.N(first.subs(point)), dtype=complex).ravel()
            b = np.array(sympy.N(second.subs(point)), dtype=complex).ravel()
        except (TypeError, ValueError, AttributeError):
            return True  # not numbers there: check_expression says what is wrong
        if a.shape != b.shape or not np.allclose(a, b, atol=1e-9):
            return False
    return True


def check_forward_formula(function):
    """Exercise 4 (derive): ``forward_4(w, x, y, z)``, the camera's line of sight R(o)(0, 0, −1) as three sympy expressions.

    Only the function is taken, never a value: its code is read first, and one that reads the library's
    rotate or to_matrix, sympy's rotate_point or to_rotation_matrix, SciPy's Rotation, a Camera or the
    checker's reference, which turn the vector for it, is refused; the sandwich written with qe.multiply
    and qe.conjugate is the derivation, and is the learner's. It is called with the checker's symbols w, x,
    y, z and with fresh ones, so expressions made elsewhere and pasted in are refused too. Any form equal
    on the unit sphere is right.
    """
    import sympy

    if function is Ellipsis:
        return None
    if not callable(function) or isinstance(function, sympy.Basic):
        return say(False, "give the function forward_4 itself, not its value: the check calls it with w, x, y, z and reads its code, "
                          "and a list of three expressions, however it was made, could be qe.rotate's answer pasted in.")
    own = _course_own(function, ())
    if own:
        return say(False, own)
    module = getattr(function, "__module__", None) or ""
    if module.startswith(("quatedu", "scipy", "sympy")) and not module.startswith("quatedu.course"):
        return say(False, f"that is the library's own {getattr(function, '__name__', 'function')}: write forward_4 yourself, "
                          "as a function of w, x, y, z.")
    used = _camera_reads(function, FORWARD_SHORTCUTS)
    if "_forward_of" in used:
        return say(False, "your function calls the checker's own reference, _forward_of: it is barred in this exercise. "
                          "Derive the line of sight yourself.")
    if used:
        named = ", ".join(_FORWARD_SPELLED.get(name, name) for name in used)
        return say(False, f"your function calls {named}, which turns (0, 0, −1) by o, or builds R(o), for you: that is the answer "
                          "this exercise asks you to derive. Write the sandwich o (0, 0, 0, −1) o* with qe.multiply and qe.conjugate "
                          "on the symbols (or R(o)'s third column from chapter 3), and return its vector part.")
    symbols = forward_symbols()
    try:
        answer = function(*symbols)
    except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
        return say(False, f"your function raised {type(error).__name__}: {error}")
    if answer is Ellipsis or answer is None:
        return None  # its body is still the stub
    fresh = sympy.symbols("o_w o_x o_y o_z", real=True)
    try:
        other = as_sympy_column(function(*fresh))
    except Exception:  # noqa: BLE001  (the call with w, x, y, z decides what to say)
        other = None
    if other is not None and set(getattr(other, "free_symbols", ())) & set(symbols):
        return say(False, "your function returns expressions in w, x, y, z whatever it is given: called with other symbols it still "
                          "gives them. It must compute the line of sight from its own arguments, not hand back expressions made elsewhere.")
    outside = made_outside(function)
    if outside:
        return say(False, f"your function reads {outside} made before it was called, and substitutes its arguments into it: the "
                          "line of sight was worked out where the check cannot read how (by qe.rotate, say). Compute it inside the "
                          "function, from w, x, y, z: the sandwich o (0, 0, 0, −1) o* with qe.multiply and qe.conjugate.")
    given = answer
    try:
        answer = as_sympy_column(answer)
        by_name = {str(s): s for s in symbols}  # the same names without assumptions are welcome: read them as the real ones
        answer = answer.subs({s: by_name[str(s)] for s in getattr(answer, "free_symbols", ()) if str(s) in by_name})
    except (sympy.SympifyError, TypeError, ValueError, SyntaxError, AttributeError):
        return say(False, f"give the three components of forward as a list of sympy expressions in w, x, y, z; got {given!r}")
    if isinstance(answer, sympy.MatrixBase) and isinstance(other, sympy.MatrixBase) and other.shape == answer.shape \
            and not _same_where_evaluated(answer, other.subs(dict(zip(fresh, symbols))), symbols):
        return say(False, "your function gives another line of sight when called with other symbols: it must compute forward from "
                          "its arguments, the same way for any names.")
    w, x, y, z = symbols
    right = _forward_of(w, x, y, z)
    return check_expression(
        answer,
        right,
        [w, x, y, z],
        [
            ([-e for e in right], "that is R(o)(0, 0, 1), the camera's back: an OpenGL camera looks down its own −z."),
            ([-2 * (x * z - w * y), -2 * (y * z + w * x), -(1 - 2 * (x**2 + y**2))],
             "that is minus the third row of R, which belongs to Rᵀ: forward is minus the third column."),
            ([0, 0, -1], "that is where the unturned camera looks: forward depends on o, through R(o)."),
            ([-(x * z + w * y), -(y * z - w * x), -(1 - (x**2 + y**2))],
             "a factor 2 is missing: the entries of R(o) are 2(xz + wy), …, 1 − 2(x² + y²)."),
            ([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x**2 + y**2)],
             "that is the third row of R, which is R(o*)(0, 0, 1): the transpose, and the camera's back. Forward is minus the third column."),
            ([-2 * (x * y - w * z), -(1 - 2 * (x**2 + z**2)), -2 * (y * z + w * x)],
             "that is minus the second column, R(o)(0, −1, 0): the camera's down. Forward is minus the third column."),
        ],
        what="forward",
        sample=_unit_quaternion_sample([w, x, y, z]),
    )


def _view_matrix_turning_by_r(orientation, eye):
    turn = np.eye(4)
    turn[:3, :3] = rotation.to_matrix(orientation)
    move = np.eye(4)
    move[:3, 3] = -np.asarray(eye, float)
    return turn @ move


def _view_matrix_moving_last(orientation, eye):
    turn = np.eye(4)
    turn[:3, :3] = rotation.to_matrix(orientation).T
    move = np.eye(4)
    move[:3, 3] = -np.asarray(eye, float)
    return move @ turn


def _matrix_of(turn, column):
    """The 4×4 matrix with ``turn`` in its 3×3 block and ``column`` in its last column."""
    matrix = np.eye(4)
    matrix[:3, :3] = turn
    matrix[:3, 3] = column
    return matrix


def _view_matrix_by_hand(orientation, eye):
    """The reference, built from its definition (Rᵀ, then −Rᵀ eye), not with the Camera it checks."""
    turn_back = rotation.to_matrix(orientation).T
    return _matrix_of(turn_back, -turn_back @ np.asarray(eye, float))


def _hurried_inverted(orientation, eye):
    """The hurried matrix inverted as a whole: Rᵀ comes out right, the move does not."""
    return np.linalg.inv(_view_matrix_turning_by_r(orientation, eye))


def _hurried_transposed(orientation, eye):
    """The hurried matrix transposed as a whole: Rᵀ comes out right, but the move lands in the bottom row."""
    return _view_matrix_turning_by_r(orientation, eye).T


def _view_matrix_transposed(orientation, eye):
    """The right view matrix transposed as a whole: OpenGL's column-major layout read as rows."""
    turn_back = rotation.to_matrix(orientation).T
    return _matrix_of(turn_back, -turn_back @ np.asarray(eye, float)).T


def _view_matrix_moving_to_plus_eye(orientation, eye):
    turn_back = rotation.to_matrix(orientation).T
    return _matrix_of(turn_back, turn_back @ np.asarray(eye, float))


def _view_matrix_moved_by_r(orientation, eye):
    """Rᵀ for the turn, but −R eye for the translation column."""
    turn = rotation.to_matrix(orientation)
    return _matrix_of(turn.T, -turn @ np.asarray(eye, float))


def _view_matrix_not_moved(orientation, eye):
    return _matrix_of(rotation.to_matrix(orientation).T, np.zeros(3))


def _camera_pose(orientation, eye):
    """Camera → world, T(eye) R: the camera's own pose, which the view matrix inverts."""
    return _matrix_of(rotation.to_matrix(orientation), eye)


#: What the learner's view matrix may not read: the Camera's own matrices, the answer the exercise
#: rebuilds, and the checker's reference.
_BARRED = {"view_matrix": Camera.view_matrix, "view_matrix_gl": Camera.view_matrix_gl, "_view_matrix_by_hand": _view_matrix_by_hand}
BARRED = tuple(_BARRED)


def _barred_reads(function):
    """Which of ``BARRED`` the learner's ``function`` reads: read with ``exercise.calls``, never run.

    Also through what it holds or names beside it: a global alias (``vm = Camera.view_matrix``), a
    bound method, a default argument, a closed-over value, and a helper the learner wrote in the same
    namespace (followed to any depth). A global name bound to a function of the learner's own (one
    named ``view_matrix``, say) is that function, read in its turn, not the Camera's; ``camera.view_matrix``
    is still the Camera's.
    """
    return calls(function, _BARRED, library_only=True)


#: The library's poses, whose inverse is the view matrix (a dual quaternion's, a Transform's, SciPy's).
VIEW_MATRIX_POSES = {"from_rotation_translation": (), "Transform": (), "Translation": (), "RigidTransform": (), "transform_point": ()}


def check_view_matrix_function(function):
    """Debug: a view matrix that turns by R(o) where it needs Rᵀ.

    The learner's code is read before it runs: a function that calls the Camera's own view
    matrix (or the checker's reference) would pass without repairing anything.
    """
    if callable(function):
        used = _barred_reads(function)
        if "_view_matrix_by_hand" in used:
            return say(False, "your function calls the checker's own reference, _view_matrix_by_hand: it is barred in this exercise. "
                              "Build the matrix from the orientation and the eye, as hurried_view_matrix does.")
        if used:
            named = " and ".join(f"Camera.{name}" for name in sorted(used))
            return say(False, f"your function calls {named}, the very matrix you are repairing: it is barred in this exercise. "
                              "Build the matrix from the orientation and the eye, as hurried_view_matrix does.")
        if getattr(function, "__module__", None) != __name__:  # the slips below are not answers
            own = _course_own(function, ())
            inverted = sorted(calls(function, VIEW_MATRIX_POSES, library_only=True))
            if own or inverted:
                return say(False, own or f"your function calls {', '.join(inverted)}, which builds the camera's whole pose and "
                                         "inverts it for you: it is barred in this exercise. Repair hurried_view_matrix: the turn "
                                         "and the move of a view are each the inverse of the camera's own.")
    cases = [
        ("a camera turned by a yaw of 90° at (1, 2, 3)", (rotation.from_axis_angle([0, 1, 0], np.pi / 2), [1.0, 2.0, 3.0])),
        ("a camera turned about (1, 2, 3) at (0, 1.5, 8)", (rotation.from_axis_angle([1, 2, 3], 0.7), [0.0, 1.5, 8.0])),
    ]
    mistakes = [
        (_view_matrix_turning_by_r, "it turns the world by R, the camera's own turn; a view needs the inverse, Rᵀ."),
        (_view_matrix_moving_last, "it moves by −eye after turning; the move to the eye comes first (rightmost): Rᵀ · T(−eye)."),
        (_hurried_inverted, "it inverts the whole hurried matrix, which undoes the move too: it moves by +eye, after turning. "
                            "Keep the move by −eye, first, and invert only the turn."),
        (_hurried_transposed, "it transposes the whole 4×4 matrix: the turn becomes Rᵀ, but the move lands in the bottom row. "
                              "Transpose only the 3×3 turn; the move stays in the last column."),
        (_view_matrix_transposed, "the move sits in the bottom row: that is the view matrix transposed (the layout OpenGL or row "
                                  "vectors read). Transpose only the 3×3 turn; the move stays in the last column."),
        (_view_matrix_moving_to_plus_eye, "it moves the world by +eye: to bring the eye to the origin the world moves by −eye."),
        (_view_matrix_moved_by_r, "the turn is right, but the last column is −R · eye: the move by −eye, turned by Rᵀ, is −Rᵀ · eye."),
        (_view_matrix_not_moved, "it turns the world but does not move it: the eye must come to the origin first, by T(−eye)."),
        (_camera_pose, "that is the camera's own pose, camera → world, T(eye) · R: the view matrix is its inverse, world → camera."),
        (lambda o, eye: np.eye(4), "the identity is the view of the unturned camera at the origin only: the view must depend on the "
                                   "orientation and the eye."),
    ]
    return check_function(function, _view_matrix_by_hand, cases, mistakes, what="your view matrix")
