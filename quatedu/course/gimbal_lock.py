"""Chapter 6, gimbal lock: three nested rings, and Euler yaw against a local quaternion turn."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D

from .. import algebra, rotation
from ..euler import GIMBAL_LOCK_TOLERANCE, euler_rate_jacobian, from_euler
from .demo import Demo, moves, panels, slider
from .exercise import (
    X,
    Y,
    Z,
    as_array,
    calls,
    check_choice,
    check_expression,
    check_function,
    library_shortcut,
    reads_no_input,
    say,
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


def _gimbal_into(ax):
    """The three rings, each with a mark so that its own turn shows, and the aircraft, in ``ax``;
    returns a function ``turn(yaw, pitch, roll)`` (radians) that turns them. All of it moves."""
    rings = []
    for colour in GIMBAL_COLOURS:
        ring = moves(ax.plot([], [], [], color=colour, lw=3)[0])
        mark = moves(ax.plot([], [], [], "o", color=colour)[0])
        rings.append((ring, mark))
    body = draw_body(ax, rotation.IDENTITY)
    moves(*body)

    def turn(yaw, pitch, roll):
        orientations = gimbal_ring_orientations(yaw, pitch, roll)
        for (_, normal, radius), q, (ring, mark) in zip(GIMBAL_RINGS, orientations, rings):
            points = _ring_points(q, normal, radius)
            ring.set_data_3d(*points.T)
            mark.set_data_3d(*points[:1].T)
        turn_body(body, orientations[-1])

    return turn


def det_euler_rate_jacobian(pitches):
    """det J of the 'ZYX' Euler rates against pitch (degrees): −cos(pitch), whatever the yaw and roll."""
    pitches = np.asarray(pitches, float)
    angles = np.stack([np.zeros_like(pitches), pitches, np.zeros_like(pitches)], -1)
    return np.linalg.det(euler_rate_jacobian(angles, "ZYX", degrees=True))


def draw_gimbal(yaw, pitch, roll, figure=None):
    """Three nested rings carrying the aircraft (angles in degrees), and det J against pitch.

    At pitch ±90° the roll ring lies in the plane of the yaw ring: their axes coincide,
    and yaw and roll make the same motion.
    """
    return gimbal_picture(figure)(yaw, pitch, roll)


def gimbal_picture(figure=None):
    """``draw_gimbal``'s axes, ring legend and det J curve (which depends on the pitch alone),
    drawn once; returns ``show(yaw, pitch, roll)``, which draws the rings, the aircraft and this
    attitude's point, and returns the figure."""
    fig, (ax, curve) = panels(figure, (11, 4.8), "3d", None)
    bare_3d(ax, "", limit=1.6)
    rings = [Line2D([], [], color=colour, lw=3, marker="o", label=f"{name} ring (dot: its mark)")
             for (name, _, _), colour in zip(GIMBAL_RINGS, GIMBAL_COLOURS)]
    body_axes = tuple(Line2D([], [], color=colour, lw=2) for colour in AXIS_COLOURS)
    ax.legend(handles=[*rings, body_axes], labels=[*(ring.get_label() for ring in rings), BODY_AXES],
              handler_map={tuple: HandlerTuple(ndivide=None)}, loc="upper left", fontsize=9)
    pitches = np.linspace(-90, 90, 181)
    curve.plot(pitches, det_euler_rate_jacobian(pitches), color="0.4")
    curve.axhline(0, color="0.8", lw=1)
    curve.text(0, -0.03, "det J = 0", color="0.5", ha="center", va="top", fontsize=9)  # the grey line, named
    curve.set(xlabel="pitch (°)", ylabel="det J", xlim=(-95, 95))
    fig.subplots_adjust(wspace=0.35)  # the 3-D panel's z label clear of "det J"
    turn = _gimbal_into(ax)
    title = moves(ax.set_title(""))
    point = moves(curve.plot([0], [-1], "o", color="tab:red", ms=10)[0])
    # labelled beside the point (one text: cheaper than a legend)
    label = moves(curve.annotate("this attitude", (0, -1), xytext=(10, 0), textcoords="offset points", color="tab:red", va="center"))
    det_title = moves(curve.set_title(""))

    def show(yaw, pitch, roll):
        turn(*np.deg2rad([yaw, pitch, roll]))
        title.set_text(f"yaw {yaw:g}°, pitch {pitch:g}°, roll {roll:g}°".replace("-", "−"))
        here = float(det_euler_rate_jacobian(pitch))
        point.set_data([pitch], [here])
        side = 1 if pitch <= 0 else -1  # toward the middle
        label.xy = (pitch, here)
        label.set_position((10 * side, 0))
        label.set_horizontalalignment("left" if side > 0 else "right")
        det_title.set_text(f"det J = {round(here, 3) + 0.0:+.3f}  (0: gimbal lock)".replace("-", "−"))
        return fig

    return show


def _nose_paths(pitch, turn, steps=30):
    """Nose directions as the 'turn' grows from 0: Euler yaw angle, and a local yaw."""
    turns = np.linspace(0, turn, steps)
    by_euler = from_euler(np.stack([turns, np.full(steps, pitch), np.zeros(steps)], -1), "ZYX", degrees=True)
    pitched = from_euler([0, pitch, 0], "ZYX", degrees=True)
    by_quaternion = algebra.multiply(pitched, rotation.from_axis_angle([0, 0, 1], np.deg2rad(turns)))
    nose = np.array([1.0, 0, 0])
    return by_euler, by_quaternion, rotation.rotate(by_euler, nose), rotation.rotate(by_quaternion, nose)


def draw_local_turns(pitch, turn, figure=None):
    """Pitched by ``pitch`` degrees (−90 is nose straight up), yaw by ``turn`` degrees, two ways.

    Left: add ``turn`` to the Euler yaw angle (a turn about the world's vertical).
    Right: turn by a quaternion about the aircraft's own vertical axis, q ← q q_z.
    The dotted line is the path of the nose.
    """
    return local_turns_picture(figure=figure)(pitch, turn)


def local_turns_picture(figure=None, size=(10, 4.8), legend_fontsize=10):
    """``draw_local_turns``'s two 3-D axes and the legend under them, drawn once; returns
    ``show(pitch, turn)``, which turns the aircraft, draws the nose's paths, writes the titles
    and returns the figure. Both controls move: nothing but the axes and the legend stays."""
    fig, axes = panels(figure, size, "3d", "3d")
    bodies, paths, titles = [], [], []
    for ax in axes:
        bodies.append(draw_body(ax, rotation.IDENTITY))
        moves(*bodies[-1])
        paths.append(moves(ax.plot([], [], [], ":", color="k", lw=2)[0]))
        bare_3d(ax, "")
        titles.append(moves(ax.set_title("")))
        ax.view_init(elev=20, azim=-50)
    heading = moves(fig.suptitle(""))
    for legend in list(fig.legends):  # a figure drawn into before keeps its last legend
        legend.remove()
    fig.legend(handles=_local_turns_legend(), loc="lower center", ncol=4, fontsize=legend_fontsize)  # one, under both panels

    def show(pitch, turn):
        by_euler, by_quaternion, euler_nose, quaternion_nose = _nose_paths(pitch, turn)
        texts = (f"Euler: yaw angle += {turn:.0f}°".replace("-", "−"), f"quaternion: local yaw {turn:.0f}°".replace("-", "−"))
        for body, path, attitudes, nose, title, text in zip(bodies, paths, (by_euler, by_quaternion),
                                                             (euler_nose, quaternion_nose), titles, texts):
            turn_body(body, attitudes[-1])
            path.set_data_3d(*(1.05 * nose).T)
            title.set_text(text)
        heading.set_text(f"pitch {pitch:.0f}°".replace("-", "−") + " (−90°: nose straight up), then trying to yaw")
        return fig

    return show


def gimbal_lock_frames(pitch=-90, turn=60, frames=16):
    """The animation's figure and its frame function: ``frame(n)`` shows the turn grown to
    ``turn * n / (frames - 1)``. Returns (figure, frame, frames)."""
    fig = plt.figure()
    show = local_turns_picture(fig, size=(9, 5), legend_fontsize=11)  # drawn once; each frame moves what moves
    fig.subplots_adjust(bottom=0.12)

    def frame(n):
        show(pitch, turn * n / (frames - 1))

    return fig, frame, frames


def animate_gimbal_lock(pitch=-90, turn=60, frames=16):
    """An animation of ``draw_local_turns`` as the turn grows: plays without a kernel.

    A legend under the two panels names the dotted nose path and the body's axes.
    Returns the matplotlib FuncAnimation; ``show_animation`` embeds it in a page.
    """
    from matplotlib.animation import FuncAnimation

    fig, frame, frames = gimbal_lock_frames(pitch, turn, frames)
    animation = FuncAnimation(fig, frame, frames=frames, interval=120)
    plt.close(fig)  # shown through the animation only
    return animation


def _local_turns_legend():
    names = ("body x (nose)", "body y (left wing)", "body z (vertical)")
    return [Line2D([], [], ls=":", color="k", lw=2, label="path of the nose")] + [
        Line2D([], [], color=colour, lw=2, label=name) for colour, name in zip(AXIS_COLOURS, names)
    ]


def _gimbal_controls():
    return {
        "yaw": slider(30.0, -180.0, 180.0, 5.0, "yaw (°)"),
        "pitch": slider(-70.0, -90.0, 90.0, 5.0, "pitch (°)"),
        "roll": slider(20.0, -180.0, 180.0, 5.0, "roll (°)"),
    }


def _local_turn_controls():
    return {
        "pitch": slider(-90.0, -90.0, 90.0, 5.0, "pitch (°)"),
        "turn": slider(45.0, 0.0, 180.0, 5.0, "yaw by (°)"),
    }


# --- exercise 1: |det J| of 'ZYX' at an attitude, from the attitude itself ---------------------------


def _nose(q):
    return rotation.rotate(q, X)


def _abs_det_zyx(q):
    """The reference of exercise 1: |det J| of 'ZYX' is |cos(pitch)|, whatever the yaw and roll, and the pitch is the
    nose's elevation: the nose is (cos β cos α, cos β sin α, −sin β), so |cos β| is the length of its horizontal part."""
    nose = _nose(q)
    return float(np.hypot(nose[0], nose[1]))


def _zyx(yaw, pitch, roll):
    return from_euler([yaw, pitch, roll], "ZYX", degrees=True)


#: The cases of exercise 1, attitudes (yaw, pitch and roll in degrees, as the chapter writes them): the question's
#: pitch 60° yawed and rolled, level, nose down at another heading, both locks exactly, near the lock, a generic one.
#: Each is yawed and rolled, so that a test of the body's z (the roll tilts it) or of the nose's x alone (the yaw) is wrong.
ABS_DET_CASES = [
    ("pitch 60°, yaw 25°, roll −40° (the question)", (_zyx(25, 60, -40),)),
    ("level, heading 120°, rolled 30°", (_zyx(120, 0, 30),)),
    ("nose down 35°, heading −70°, rolled 55°", (_zyx(-70, 35, 55),)),
    ("at the lock, nose straight down: pitch 90°, yaw 30°, roll 10°", (_zyx(30, 90, 10),)),
    ("at the other lock, nose straight up: pitch −90°, yaw 170°, roll 40°", (_zyx(170, -90, 40),)),
    ("near the lock: pitch 89.9°, yaw −100°, roll 120°", (_zyx(-100, 89.9, 120),)),
    ("a generic attitude", (algebra.normalize([1.0, 2.0, 3.0, 4.0]),)),
]


def _elevation_degrees(q):
    return np.degrees(np.arcsin(np.clip(-_nose(q)[2], -1.0, 1.0)))


#: The slips of exercise 1, each a function of the attitude q, named on the first case it gets wrong.
ABS_DET_MISTAKES = [
    (lambda q: -_abs_det_zyx(q), "that is det J itself, −cos(pitch), its sign kept: the exercise asks |det J|, which is never negative."),
    (lambda q: abs(_nose(q)[2]), "that is |sin(pitch)|, the nose's height: for a Tait–Bryan sequence det J = ±cos(pitch), and with the "
                                 "nose (cos β cos α, cos β sin α, −sin β) |cos(pitch)| is the length of its horizontal part (sin is for proper Euler ones)."),
    (lambda q: 1.0 - _nose(q)[2] ** 2, "that is cos²(pitch), 1 − (nose height)²: det J of 'ZYX' is −cos(pitch), to the first power (take the square root)."),
    (lambda q: abs(rotation.rotate(q, Z)[2]), "that is the height of the body's z axis, cos(pitch) cos(roll): right only unrolled. The pitch of 'ZYX' "
                                              "is the nose's elevation, and the roll turns about the nose without moving it."),
    (lambda q: abs(_nose(q)[0]), "that is the nose's x component alone, cos(pitch) cos(yaw): right only at heading 0. Its horizontal part has "
                                 "a y component too, cos(pitch) sin(yaw)."),
    (lambda q: abs(np.asarray(q, dtype=float)[0]), "that is |w|, the cosine of half the whole turn of q, not the cosine of the pitch."),
    (lambda q: abs(np.cos(_elevation_degrees(q))), "that looks like the pitch in degrees read as radians by np.cos: use np.deg2rad, or keep the pitch in radians."),
    (lambda q: np.cos(_elevation_degrees(q)), "that looks like the pitch in degrees read as radians by np.cos: use np.deg2rad, or keep the pitch in radians."),
    (lambda q: 1.0, "|det J| = 1 only at pitch 0; it shrinks to 0 as the pitch goes to ±90°."),
    (lambda q: 0.0 if _abs_det_zyx(q) < 0.02 else _abs_det_zyx(q),
     "89.9° is near the lock, not at it: |det J| there is small (about 0.0017), not 0. The lock is exactly ±90°."),
    (lambda q: np.round(_abs_det_zyx(q), 2), "that is rounded: return |det J| itself, not rounded (near the lock it is about 0.0017)."),
    (lambda q: 1.0 - abs(_elevation_degrees(q)) / 90.0, "that is a straight line from 1 at level to 0 at the lock: |det J| falls as cos(pitch), not linearly."),
]


#: Chapter 5's course module's functions that read 'ZYX' angles (or the pitch's sine) back from q: its model repair, the
#: buggy reader and its slips. Read by name, since chapters do not import each other; a learner's own function of one of
#: these names is theirs (``calls(..., library_only=True)``).
CHAPTER_5_ANGLE_READERS = ("_with_the_lock", "buggy_to_yaw_pitch_roll", "_clipped_only", "_normalised_only", "_without_the_lock",
                           "_in_degrees", "_nan_replaced_by_zero", "_pitch_sign_flipped", "_sin_pitch", "_tutorial_in_quatedu")


def _abs_det_readers():
    """What exercise 1's function may not reach, read from its code: the Jacobian helpers (the library's and the notebook's
    euler_rate_jacobian), this module's functions (det_euler_rate_jacobian, the reference), the Jacobians and determinants the
    notebook computed above, and what reads the angles back from q (to_euler, SciPy's as_euler and as_davenport, chapter 5's
    course module's readers, ``CHAPTER_5_ANGLE_READERS``): the exercise
    is to find the pitch's cosine in the attitude itself. qe.rotate, qe.to_matrix and numpy are allowed."""
    from .. import euler, quaternion

    return {**_det_xyz_readers(), "to_euler": (euler.to_euler, quaternion.Quaternion.to_euler), "as_euler": (), "as_davenport": (),
            **dict.fromkeys(CHAPTER_5_ANGLE_READERS, ())}


def _one_per_component(function, args):
    """True when ``function`` returns four numbers for one attitude: a formula of an angle applied to q's components."""
    try:
        with np.errstate(all="ignore"):
            return np.shape(function(*args)) == (4,)
    except Exception:  # noqa: BLE001  (the learner's code: check_function reports the error)
        return False


def check_abs_det_zyx(function):
    """The learner's ``abs_det_zyx_1(q)``: |det J| of the 'ZYX' Euler-rate Jacobian at the attitude q, from q itself."""
    if function is Ellipsis:
        return None
    if callable(function) and not any(function is slip for slip, _ in ABS_DET_MISTAKES):  # a named slip, handed in, is named
        shortcut = library_shortcut(function, {"euler_rate_jacobian"},
                                    "the exercise is |det J| found in the attitude itself, without J and without reading the angles back.")
        if shortcut:
            return say(False, shortcut)
        if getattr(function, "__module__", None) == __name__:
            return say(False, "that is the course module's own function, not a function of yours: write |det J| yourself.")
        used = sorted(calls(function, _abs_det_readers(), library_only=True))
        if used:
            return say(False, f"your function reaches {', '.join(used)}: a Jacobian built for you, or the angles read back from q, hands "
                              "the pitch over. Find cos(pitch) in the attitude itself: where does q send the nose?")
        if reads_no_input(function, ABS_DET_CASES):
            return say(False, "your function gives the same number for every attitude: it reads no input. |det J| changes with the pitch.")
        if _one_per_component(function, ABS_DET_CASES[0][1]):
            return say(False, "your function returns four numbers, one for each of q's components: it reads q as if it were an angle. "
                              "q is the attitude, a quaternion: find cos(pitch) in it, from where q sends the nose.")
    return check_function(function, _abs_det_zyx, ABS_DET_CASES, ABS_DET_MISTAKES, what="your abs_det_zyx_1")


# --- exercise 2: where 'ZXZ' is locked, as a test of an attitude ------------------------------------

#: How close (radians) the middle angle of 'ZXZ' may come to 0 or π and count as locked: the library's threshold, where
#: to_euler warns (SciPy's too). The exercise states it, and its near-lock cases are on both sides of it.
ZXZ_LOCK_TOLERANCE = GIMBAL_LOCK_TOLERANCE


def _tilt_of_body_z(q):
    """The angle between the body's z and the world's z, in [0, π]: the middle angle β of 'ZXZ'. From atan2, which
    keeps its digits near 0 and π, where 1 − cos β ≈ β²/2 loses them."""
    body_z = rotation.rotate(q, Z)
    return float(np.arctan2(np.hypot(body_z[0], body_z[1]), body_z[2]))


def _locked_in_zxz(q):
    """The reference of exercise 2: 'ZXZ' is locked where its first and third axes line up, β = 0 or 180° (within
    ``ZXZ_LOCK_TOLERANCE``), that is where the body's z lies along the world's z, up or down."""
    tilt = _tilt_of_body_z(q)
    return bool(min(tilt, np.pi - tilt) <= ZXZ_LOCK_TOLERANCE)


def _tilted(yaw, pitch, roll):
    """A 'ZYX' attitude with the yaw in degrees and the pitch and roll in radians: a tilt of a few µrad written as it is."""
    return from_euler([np.deg2rad(yaw), pitch, roll], "ZYX")


#: The cases of exercise 2: the 'ZYX' lock first (not locked for 'ZXZ'), then level, upside down (before another heading,
#: so that a repair of level flight only is named as β = 0 only), turned and tilted; then near the lock, on both sides of
#: the tolerance: 3e-8 and 7e-8 rad off (level, so that a tolerance too strict is not taken for β = 0 only) are locked (to_euler warns), 1.3e-7 rad and 3e-7 rad (three times the tolerance) to
#: 1e-3 rad off are not. 7e-8 and 1.3e-7 bracket the tolerance within 30%, so that a tolerance twice too wide (the half angle
#: of the quaternion's components compared with 1e-7) or too strict is refused; 3e-7 comes before 1.3e-7, so that a loose
#: tolerance is named as loose.
ZXZ_LOCK_CASES = [
    ("nose straight up, the lock of 'ZYX'", (from_euler([0, -90, 0], "ZYX", degrees=True),)),
    ("nose straight down", (from_euler([40, 90, 0], "ZYX", degrees=True),)),
    ("level flight", (from_euler([0, 0, 0], "ZYX", degrees=True),)),
    ("upside down: level, rolled 180°", (from_euler([0, 0, 180], "ZYX", degrees=True),)),
    ("level, heading turned 120°", (from_euler([120, 0, 0], "ZYX", degrees=True),)),
    ("upside down, heading 45°", (from_euler([45, 0, 180], "ZYX", degrees=True),)),
    ("on its side: banked 90°", (from_euler([0, 0, 90], "ZYX", degrees=True),)),
    ("climbing at 30°", (from_euler([0, -30, 0], "ZYX", degrees=True),)),
    ("a generic attitude", (algebra.normalize([1.0, 2.0, 3.0, 4.0]),)),
    ("level, heading 30°, pitched 3e-8 rad (within the tolerance: locked)", (_tilted(30, 3e-8, 0.0),)),
    ("level, heading −60°, banked 7e-8 rad (within the tolerance: locked)", (_tilted(-60, 0.0, 7e-8),)),
    ("upside down, rolled 3e-7 rad short of 180° (three times the tolerance)", (_tilted(-60, 0.0, np.pi - 3e-7),)),
    ("level, pitched up 1.3e-7 rad (30% past the tolerance)", (_tilted(0, -1.3e-7, 0.0),)),
    ("level, pitched up 3e-6 rad", (_tilted(0, -3e-6, 0.0),)),
    ("upside down, heading 45°, rolled 1e-4 rad short of 180°", (_tilted(45, 0.0, np.pi - 1e-4),)),
    ("level, heading 120°, banked 1e-3 rad (0.06°)", (_tilted(120, 0.0, 1e-3),)),
]

_TAIT_BRYAN_LOCK = ("that finds the lock of a Tait–Bryan sequence (the nose vertical, the lock of 'ZYX', or β = ±90°): 'ZXZ' is proper "
                    "Euler, its det J is ±sin β, and its lock is where its first and third axes (both z) line up.")


def _nose_tilt(q):
    nose = rotation.rotate(q, X)
    return float(np.arctan2(np.hypot(nose[0], nose[1]), nose[2]))


#: The slips of exercise 2, each a test of an attitude q, right within the stated tolerance but for its named slip.
#: The loose tolerance comes before the tilted body: near the lock both say locked, and the loose one is the slip there;
#: a tolerance about twice the stated one (the half angle) comes before the loose one, which it agrees with at 1.3e-7 rad.
ZXZ_LOCK_MISTAKES = [
    (lambda q: _tilt_of_body_z(q) <= ZXZ_LOCK_TOLERANCE,
     "that finds β = 0 only: sin β = 0 at β = 180° too, upside down, where the body's z points down the world's z and the "
     "first and third axes line up again."),
    (lambda q: bool(abs(rotation.rotate(q, Z)[2]) == 1.0),
     "that misses an attitude within the tolerance: there to_euler warns of the lock, but your test (the body's z exactly "
     "along the world's, or a tolerance tighter than 1e-7 rad) says no; rounding seldom leaves a component exactly ±1. "
     "Locked means within 1e-7 rad (qe.euler.GIMBAL_LOCK_TOLERANCE) of β = 0 or 180°."),
    (lambda q: min(_nose_tilt(q), np.pi - _nose_tilt(q)) <= ZXZ_LOCK_TOLERANCE, _TAIT_BRYAN_LOCK),
    (lambda q: abs(_tilt_of_body_z(q) - np.pi / 2) <= ZXZ_LOCK_TOLERANCE, _TAIT_BRYAN_LOCK),  # β = ±90°
    (lambda q: min(_tilt_of_body_z(q), np.pi - _tilt_of_body_z(q)) <= 2 * ZXZ_LOCK_TOLERANCE,
     "that counts an attitude a little past the tolerance as locked: 1.3e-7 rad off, to_euler does not warn. Within 1e-7 rad means "
     "the tilt β itself at most 1e-7. The quaternion's (x, y) and (w, z) hold sin(β/2), the half angle: compare them with "
     "sin(1e-7 / 2), not with 1e-7. A tolerance on z is cos(1e-7) ≈ 1 − 5e-15 itself (1 − 1e-14 is a tilt of 1.4e-7 rad)."),
    (lambda q: min(_tilt_of_body_z(q), np.pi - _tilt_of_body_z(q)) <= 1e-2,
     "that takes an attitude near the lock for a locked one. Tilted by δ, the body's z component is cos δ ≈ 1 − δ²/2: 1 − 4.5e-14 at "
     "3e-7 rad, 1 − 4.5e-12 at 3e-6 rad, which a tolerance on z such as 1e-9, 1e-3 or np.isclose's default (1e-5, a tilt of 4.5e-3 rad) "
     "counts as 1. "
     "The lock is within 1e-7 rad (qe.euler.GIMBAL_LOCK_TOLERANCE), where to_euler warns: compare the tilt angle with it "
     "(np.arctan2 of the horizontal and vertical parts keeps its digits), or |z| with cos(1e-7)."),
    (lambda q: bool(abs(rotation.rotate(q, Z)[2]) > 0.5),
     "that takes a tilted body for a locked one: climbing at 30° the body's z is 30° from the world's, β = 30°, and sin β is not 0. "
     "The lock is where the two z axes line up, within 1e-7 rad."),
]


def _zxz_lock_readers():
    """What exercise 2's function may not reach: whatever reads Euler angles back (to_euler, SciPy's as_euler and as_davenport,
    which warn at the lock), the lock's warning itself, and this module's own functions."""
    from .. import euler

    return {
        **_course_functions(),
        "to_euler": (euler.to_euler,),
        "as_euler": (),
        "as_davenport": (),
        "GimbalLockWarning": (euler.GimbalLockWarning,),
        "probe_gimbal_lock": (),
    }


def check_locked_in_zxz(function):
    """The learner's ``locked_in_zxz_2(q)``: True when the attitude q is at the gimbal lock of the proper Euler 'ZXZ'."""
    if function is Ellipsis:
        return None
    if callable(function) and not any(function is slip for slip, _ in ZXZ_LOCK_MISTAKES):
        shortcut = library_shortcut(function, {}, "write the test yourself, from the axes that line up.")
        if shortcut:
            return say(False, shortcut)
        readers = _zxz_lock_readers()
        itself = [name for name, things in readers.items() if any(function is thing for thing in things)]
        if itself:
            return say(False, f"that is {itself[0]} itself, handed in: write the test yourself, from the axes that line up.")
        used = sorted(calls(function, readers, library_only=True))
        if used:
            return say(False, f"your function reaches {', '.join(used)}: reading the angles back (and its gimbal-lock warning) "
                              "finds the lock for you. Decide it from the attitude: which of the body's axes must line up with which?")
        if reads_no_input(function, ZXZ_LOCK_CASES):
            return say(False, "your function gives the same answer for every attitude: it reads no input.")
    return check_function(function, _locked_in_zxz, ZXZ_LOCK_CASES, ZXZ_LOCK_MISTAKES, what="your locked_in_zxz_2")


def _wrap(degrees):
    """An angle in degrees, in [−180°, 180°), as to_euler gives the first angle."""
    return (np.asarray(degrees, dtype=float) + 180.0) % 360.0 - 180.0


def _angles_at_lock(yaw, pitch, roll):
    """What ``to_euler(from_euler([yaw, pitch, roll], "ZYX", degrees=True), "ZYX", degrees=True)``
    returns at the lock, pitch ±90°: the third angle 0, the first the defined combination."""
    combined = yaw - roll if pitch > 0 else yaw + roll
    return np.array([float(_wrap(combined)), float(pitch), 0.0])


def _to_euler_at_lock(yaw, pitch, roll):
    """The reference: what to_euler itself returns (its gimbal-lock warning expected, and silenced)."""
    import warnings

    from ..euler import GimbalLockWarning, to_euler

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        return to_euler(from_euler([yaw, pitch, roll], "ZYX", degrees=True), "ZYX", degrees=True)


def _difference_everywhere(yaw, pitch, roll):
    return np.array([float(_wrap(yaw - roll)), pitch, 0.0])


def _sum_everywhere(yaw, pitch, roll):
    return np.array([float(_wrap(yaw + roll)), pitch, 0.0])


def _unwrapped(yaw, pitch, roll):
    return np.array([yaw - roll if pitch > 0 else yaw + roll, pitch, 0.0])


def _roll_minus_yaw(yaw, pitch, roll):
    return np.array([float(_wrap(roll - yaw)) if pitch > 0 else float(_wrap(yaw + roll)), pitch, 0.0])


def _as_given(yaw, pitch, roll):
    return np.array([yaw, pitch, roll], dtype=float)


def _in_radians(yaw, pitch, roll):
    combined = yaw - roll if pitch > 0 else yaw + roll
    return np.deg2rad([float(_wrap(combined)), float(pitch), 0.0])


#: Both locks, and first angles that leave [−180°, 180°] unless wrapped.
ANGLES_AT_LOCK_CASES = [
    ("at (30°, 90°, 10°)", (30.0, 90.0, 10.0)),
    ("at (30°, −90°, 10°)", (30.0, -90.0, 10.0)),
    ("at (170°, −90°, 40°)", (170.0, -90.0, 40.0)),
    ("at (−100°, 90°, 120°)", (-100.0, 90.0, 120.0)),
]
def _first_angle_zero(yaw, pitch, roll):
    """The lock's combination given to the third angle, with the first set to 0: the other split."""
    combined = roll - yaw if pitch > 0 else roll + yaw
    return np.array([0.0, float(pitch), float(_wrap(combined))])


def _angle_readers():
    """What exercise 3's function may not read, by name (``exercise.calls``): the functions whose
    answer it is asked to work out (quatedu's, its Quaternion's, sympy's and SciPy's Euler readers)
    and the checker's own references."""
    import sympy
    from scipy.spatial.transform import Rotation

    from .. import euler, quaternion

    return {
        "to_euler": (euler.to_euler, quaternion.Quaternion.to_euler, sympy.Quaternion.to_euler),
        "as_euler": (Rotation.as_euler,),
        "as_davenport": (Rotation.as_davenport,),
        "_angles_at_lock": (_angles_at_lock,),
        "_to_euler_at_lock": (_to_euler_at_lock,),
        "_with_the_lock": (),  # chapter 5's model repair (ZYX angles, the lock handled), read by name: chapters do not import each other
    }


def check_angles_at_lock(function):
    """The learner's ``angles_at_lock(yaw, pitch, roll)`` for pitch ±90°: what to_euler returns,
    worked out; a function that calls to_euler or SciPy's as_euler (read from its code) is refused."""
    if function is Ellipsis:
        return None
    if callable(function):
        readers = _angle_readers()
        itself = [name for name, things in readers.items() if any(function is thing for thing in things)]
        if itself:
            return say(False, f"that is {itself[0]} itself: the exercise is to work out what to_euler returns.")
        used = calls(function, readers, library_only=True)  # a to_euler of the learner's own, by hand, is theirs
        if used:
            return say(False, f"your function calls {', '.join(sorted(used))}: the exercise is to work out what to_euler returns at the lock, without it.")
        function = _quietly(function)
        outputs = []
        for _, args in ANGLES_AT_LOCK_CASES:
            try:
                outputs.append(function(*args))
            except Exception:  # noqa: BLE001 (check_function reports the learner's errors below)
                break
        numbers = [as_array(output, (3,)) for output in outputs]
        if len(numbers) == len(ANGLES_AT_LOCK_CASES) and all(n is not None for n in numbers) and np.allclose(numbers, numbers[0]):
            return say(False, "your function returns the same angles for every case: they depend on yaw, pitch and roll.")
    return check_function(
        function,
        _to_euler_at_lock,
        ANGLES_AT_LOCK_CASES,
        [
            (_as_given, "to_euler cannot know the split: it sets the third angle to 0 and gives the first the rest."),
            (_first_angle_zero, "the other split: to_euler sets the third angle to 0 and gives the first the combination."),
            (_sum_everywhere, "at pitch +90° only yaw − roll is defined, not yaw + roll: check with from_euler."),
            (_difference_everywhere, "at pitch −90° the defined combination is yaw + roll: check with from_euler."),
            (_roll_minus_yaw, "yaw − roll, not roll − yaw: 30° − 10° = 20°."),
            (_unwrapped, "to_euler gives the first angle in [−180°, 180°]: wrap it."),
            (_in_radians, "those are radians; with degrees=True to_euler returns degrees."),
        ],
        what="your angles_at_lock",
    )


PITCHED_UP = from_euler([0, -90, 0], "ZYX", degrees=True)
#: A generic attitude for exercise 4: no axis of the body lies along one of the world's.
GENERIC_ATTITUDE = algebra.normalize([1.0, 2.0, 3.0, 4.0])


def _local_turn(q, axis, degrees):
    """The reference of exercise 4: a turn by ``degrees`` about the body's own ``axis``, q ← q Δ."""
    return algebra.multiply(q, rotation.from_axis_angle(axis, np.deg2rad(degrees)))


def _delta(axis, degrees, scale=1.0):
    return rotation.from_axis_angle(axis, scale * np.deg2rad(degrees))


#: The cases of exercise 4, (q, axis, degrees): the question's among attitudes and axes where a turn about
#: the world's axis (Δ q) is another rotation than the local one (q Δ), and so is every slip below.
#: Banked first: there every slip is another rotation than every other (pitched up, the world turn by −θ and the
#: local turn about the carried axis R(q) n̂ coincide), so each is named for what it is.
LOCAL_TURN_CASES = [
    ("banked 40°, 25° about the body's y (a local pitch)", (from_euler([10, 0, 40], "ZYX", degrees=True), Y, 25.0)),
    ("pitched up, 30° about the body's vertical z (the question)", (PITCHED_UP, Z, 30.0)),
    ("a generic attitude, −50° about the body's x (a roll)", (GENERIC_ATTITUDE, X, -50.0)),
    ("a generic attitude, 70° about the body's (2, −1, 2)/3", (GENERIC_ATTITUDE, np.array([2.0, -1.0, 2.0]) / 3, 70.0)),
]

#: The slips of exercise 4, each a function of (q, axis, degrees), compared as rotations.
LOCAL_TURN_MISTAKES = [
    (lambda q, axis, degrees: algebra.multiply(_delta(axis, degrees), q),
     "that is Δ q, a turn about the world's axis (as adding to the yaw angle does: pitched up, the world's z is the body's roll axis): "
     "a local turn multiplies on the right, q Δ."),
    (lambda q, axis, degrees: algebra.multiply(q, rotation.from_axis_angle(axis, degrees)),
     "that looks like degrees read as radians: from_axis_angle takes radians, np.deg2rad(degrees)."),
    (lambda q, axis, degrees: algebra.multiply(q, _delta(axis, degrees, 2.0)),
     "you used θ instead of θ/2: (cos θ, sin θ n̂) turns by 2θ (from_axis_angle halves the angle itself)."),
    (lambda q, axis, degrees: algebra.multiply(q, _delta(axis, degrees, -1.0)),
     "that turns by −θ, the other way: a positive turn about an axis is counter-clockwise seen from its tip."),
    (lambda q, axis, degrees: np.asarray(q, dtype=float), "that is the start: the turn is missing."),
    (lambda q, axis, degrees: _delta(axis, degrees), "that is the turn alone: apply it to the attitude q."),
    (lambda q, axis, degrees: algebra.multiply(algebra.conjugate(q), _delta(axis, degrees)),
     "that starts from q*, the inverse of the attitude: the local turn multiplies q itself, on the right."),
    (lambda q, axis, degrees: algebra.multiply(_delta(axis, degrees, -1.0), q),
     "that turns by −θ about the world's axis, on the left: a local turn goes on the right, and by +θ."),
    (lambda q, axis, degrees: algebra.multiply(algebra.multiply(q, _delta(axis, degrees)), algebra.conjugate(q)),
     "that is q Δ q*, the turn Δ carried into world axes, not the new attitude: the attitude after a local turn is q Δ itself."),
    (lambda q, axis, degrees: algebra.multiply(q, _delta(rotation.rotate(q, axis), degrees)),
     "you carried the axis into world axes, R(q) n̂, and then multiplied on the right: on the right the body's own axis n̂ is the one to turn about "
     "(about R(q) n̂ the turn goes on the left, which is the same rotation)."),
]


def _course_functions():
    """This module's own functions, by name and object: a learner's code that reaches one hands the exercise to the course."""
    import inspect

    return {name: (thing,) for name, thing in globals().items() if inspect.isfunction(thing) and thing.__module__ == __name__}


def _local_turn_readers():
    """What exercise 4's function may not reach, read from its code: this module's own functions (yaw_left and the
    references among them), the library's camera, which turns about its own axes for you (Camera.yaw, .pitch,
    .roll), and the attitude integrators, which turn about the body's axes with frame="body"."""
    from .. import camera, kinematics

    return {
        **_course_functions(),
        "Camera": (camera.Camera,),
        "_turn_locally": (camera.Camera._turn_locally,),
        "integrate": (kinematics.integrate,),
        "integrate_signal": (kinematics.integrate_signal,),
    }


def check_local_turn(function):
    """The learner's ``local_turn_4(q, axis, degrees)``: the attitude after a turn about the body's own axis, q Δ."""
    if function is Ellipsis:
        return None
    if callable(function) and not any(function is slip for slip, _ in LOCAL_TURN_MISTAKES):  # a named slip, handed in, is named
        readers = _local_turn_readers()
        itself = [name for name, things in readers.items() if any(function is thing for thing in things)]
        if itself:
            return say(False, f"that is {itself[0]} itself, handed in: write the local turn yourself, with qe.multiply and an axis quaternion.")
        shortcut = library_shortcut(function, {}, "write the local turn yourself, in a function of yours, with qe.multiply and an axis quaternion.")
        if shortcut:
            return say(False, shortcut)
        used = sorted(calls(function, readers, library_only=True))  # a helper of the learner's own is theirs
        if used:
            return say(False, f"your function reaches {', '.join(used)}, which turns the attitude for you (the course's own, or the "
                              "library's camera or integrator): the exercise is to write which side of q the turn goes on.")
        if reads_no_input(function, LOCAL_TURN_CASES):
            return say(False, "your function gives the same quaternion for every case: it must turn the q it is given, about the axis it is given.")
        function = _quietly(function)
    return check_function(
        function,
        _local_turn,
        LOCAL_TURN_CASES,
        LOCAL_TURN_MISTAKES,
        as_rotation=True,
        what="your local_turn_4",
    )


# --- predict: the yaw angle at the lock --------------------------------------------------------

YAW_AT_LOCK_CHOICES = {
    "a": "the nose turns 30° to the left",
    "b": "the aircraft rolls 30° about its nose, and the nose stays pointing up",
    "c": "nothing moves at all",
}


def check_yaw_at_lock_prediction(answer):
    """Predict what adding 30° to the yaw angle does when pitched straight up (pitch −90°)."""
    return check_choice(
        answer,
        "b",
        YAW_AT_LOCK_CHOICES,
        "The yaw angle turns about the world's vertical, and pitched straight up the nose lies along it: "
        "q_z(30°) q = q q_x(30°), a roll about the nose. The nose stays up, the wings go round.",
    )


# --- derive: det J of 'XYZ' ----------------------------------------------------------------------


def pitch_symbol():
    """The middle angle β of the sequence (the pitch), in radians: the symbol of the derive exercise."""
    import sympy

    return sympy.Symbol("beta", real=True)


def _det_jacobian_xyz(alpha, beta, gamma):
    """The reference of exercise 5: det J of intrinsic 'XYZ', its columns in the order of the angles, is cos β."""
    import sympy

    return sympy.cos(beta)


def _det_xyz_mistakes(beta, alpha=None):
    """The slips of exercise 5, each an expression in the angles the learner's function was given (``alpha`` for the
    slips of carrying the axes, which bring in the first angle)."""
    import sympy

    carried = [] if alpha is None else [
        (1 - 2 * sympy.sin(beta / 2) ** 2 * sympy.cos(alpha) ** 2,
         "your third column carries z by q_y(β) q_x(α), the second turn first: an intrinsic sequence carries each axis by the turns "
         "before it in the order they are made, q_x(α) q_y(β) ẑ (the product from_euler composes), so the first turn acts last on ẑ."),
        (sympy.cos(alpha) * sympy.cos(beta),
         "that is cos α cos β: your second column is y itself, not y carried by the first turn, q_x(α) ŷ. In world axes the second "
         "turn is about the y that the first turn has moved."),
    ]
    return [*carried,
        (-sympy.cos(beta), "that is −cos β, det J of 'ZYX', computed above (or the columns of 'XYZ' in another order: swapping two flips the sign). "
                           "Build J for 'XYZ', its columns in the order of its angles α, β, γ."),
        (sympy.Abs(sympy.cos(beta)), "|cos β| is |det J|, stated above for every Tait–Bryan sequence: the exercise asks for the sign too, so compute det J itself."),
        (sympy.sin(beta), "sin β is for proper Euler sequences such as 'ZXZ'; 'XYZ' is Tait–Bryan."),
        (-sympy.sin(beta), "that is det J of 'ZXZ', computed above, and sin β is for proper Euler sequences; 'XYZ' is Tait–Bryan."),
        (sympy.Integer(1), "det J depends on the pitch: that is its value at β = 0 only. (Built from axes, 1 comes from three axes no "
                           "turn carried, or from all three carried by every turn, the final body axes: each is carried by the turns before it only.)"),
        (sympy.Integer(-1), "det J depends on the pitch: that is its value at β = 0 only (and check the sign)."),
        (sympy.Integer(0), "det J = 0 only at the lock; as an expression it depends on β."),
        (sympy.cos(beta) ** 2, "det J is linear in cos β here: check the determinant again."),
    ]


#: What exercise 5's function may not reach, read from its code: the library's euler_rate_jacobian and the
#: notebook's helper of the same name, which build J for any sequence, this module's functions
#: (det_euler_rate_jacobian, the reference), and the Jacobians and determinants the notebook computed above.
#: Building J's columns by hand (the axes of the intrinsic sequence's turns, each carried by the turns before it) and sympy's det
#: are allowed; differentiating q, the notebook cell's way, is not (DET_XYZ_DIFFERENTIATION).
DET_XYZ_NOTEBOOK_NAMES = {"euler_rate_jacobian", "J_zyx", "J_zxz", "J_xyz", "J_at_lock", "det_zyx", "det_zxz"}


#: What exercise 5's function must reach to have built J at all: a determinant, a matrix or a cross product, or the
#: turns whose axes are J's columns. A function that calls none of them writes cos β down: a guess between ±cos β.
DET_XYZ_BUILDERS = {"det", "Determinant", "berkowitz_det", "det_bareiss", "det_LU", "cross", "dot", "Matrix", "ImmutableMatrix",
                    "hstack", "vstack", "from_axis_angle", "rotate", "multiply", "from_euler", "from_rotation_vector", "to_matrix",
                    "rot_axis1", "rot_axis2", "rot_axis3", "rot_ccw_axis1", "rot_ccw_axis2", "rot_ccw_axis3", "Quaternion"}


#: How the notebook's euler_rate_jacobian cell builds J, for any sequence: it differentiates q(α, β, γ) and applies
#: ω = 2 vec(∂q/∂θ q*). Copied, renamed and given 'XYZ', it answers exercise 5 with no thought of 'XYZ' at all, so the
#: exercise asks for J the other way, from the three turns' axes, and a function that differentiates is refused. So is a
#: copy of the library's euler_rate_jacobian, which reads the sequence's letters (parse_sequence) for any sequence.
DET_XYZ_DIFFERENTIATION = {"diff", "Derivative", "jacobian", "idiff", "fdiff", "limit", "series", "as_finite_difference",
                           "differentiate_finite", "parse_sequence", "_axis_turn"}


def _det_xyz_readers():
    course = {name: things for name, things in _course_functions().items() if name != "pitch_symbol"}
    return {**course, "euler_rate_jacobian": (euler_rate_jacobian,), **{name: () for name in DET_XYZ_NOTEBOOK_NAMES - {"euler_rate_jacobian"}}}


def _reads_its_first_angle(function):
    """False when ``function``'s code never reads its first argument, α: J's second and third columns are axes the first turn
    carries, so a J built in the angles given depends on α, though its determinant does not. True when it cannot tell (a partial)."""
    import dis

    code = getattr(function, "__code__", None)
    if code is None or code.co_argcount < 1:
        return True
    name = code.co_varnames[0]
    if name in code.co_cellvars:  # read by a function nested in it
        return True
    return any(i.opname.startswith("LOAD_FAST") and (i.argval == name or (isinstance(i.argval, tuple) and name in i.argval))
               for i in dis.get_instructions(code))


def check_det_xyz(function):
    """The learner's ``det_jacobian_xyz_5(alpha, beta, gamma)``: det J of the intrinsic 'XYZ' Euler-rate Jacobian,
    J's columns in the order of the angles, as a sympy expression in the angles it is given (it is cos β).

    Only the function is taken, never a value: its code is read first, and the Jacobian helpers (the library's, the
    notebook's, this module's) are refused; then it is called with the exercise's symbols and with fresh ones, so an
    expression made elsewhere is refused too.
    """
    import sympy

    if function is Ellipsis:
        return None
    if not callable(function) or isinstance(function, sympy.Basic):
        return say(False, "give the function det_jacobian_xyz_5 itself, not its value: the check calls it with α, β, γ and with other symbols "
                          "and reads its code, and an expression, however it was made, could be a Jacobian helper's answer pasted in.")
    shortcut = library_shortcut(function, {"euler_rate_jacobian"},
                                "the exercise is to build J for 'XYZ' yourself, one column per angle, and take sympy's det.")
    if shortcut:
        return say(False, shortcut)
    if getattr(function, "__module__", None) == __name__:
        return say(False, "that is the course module's own function, not a function of yours: build J yourself.")
    used = sorted(calls(function, _det_xyz_readers()))
    if used:
        return say(False, f"your function reaches {', '.join(used)}: a Jacobian built by the library, the notebook's helper or the course "
                          "(or one computed above for another sequence) hands the determinant over. Build J for 'XYZ' yourself: "
                          "its columns are the axes the three turns are about, in world axes, in the order of the angles.")
    copied = sorted(calls(function, DET_XYZ_DIFFERENTIATION, numpy_too=True))
    if copied:
        how = ("it builds J by differentiating q (or R), as the notebook's euler_rate_jacobian cell does for any sequence: that cell, copied "
               "and given 'XYZ', answers without a thought of which axes turn"
               if set(copied) - {"parse_sequence", "_axis_turn"} else
               "it reads the sequence's letters, as the library's euler_rate_jacobian does for any sequence: its code, copied, answers "
               "without a thought of which axes turn")
        return say(False, f"your function calls {', '.join(copied)}: {how}. Build J from the axes of the three turns in world axes: "
                          "the first turn's axis x, then y carried by the first turn, then z carried by the first two (qe.rotate on the "
                          "symbols), and take sympy's det.")
    alpha, beta, gamma = sympy.Symbol("alpha", real=True), pitch_symbol(), sympy.Symbol("gamma", real=True)
    fresh = sympy.symbols("a_1 b_1 c_1", real=True)
    outputs = []
    for symbols in ((alpha, beta, gamma), fresh):
        try:
            outputs.append(function(*symbols))
        except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
            return say(False, f"called with the symbols {symbols}, your function raised {type(error).__name__}: {error}")
    if any(output is None or output is Ellipsis for output in outputs):
        return None  # its body is still the stub
    answer, other = outputs
    try:
        answer, other = sympy.sympify(answer), sympy.sympify(other)
    except (sympy.SympifyError, TypeError, ValueError, SyntaxError):
        return say(False, f"return det J as one sympy expression in the angles; got {answer!r}")
    if getattr(other, "free_symbols", set()) & {alpha, beta, gamma}:
        return say(False, "called with other symbols, your function still returns an expression in α, β, γ: it hands back an expression "
                          "made elsewhere. Compute det J from the angles it is given.")
    constant = not getattr(answer, "free_symbols", set()) and answer == other
    if constant and not any(answer == wrong for wrong, _ in _det_xyz_mistakes(beta) if not wrong.free_symbols):
        return say(False, f"your function returns {answer} whatever the angles: it reads no input. det J changes with the middle angle.")
    expected = _det_jacobian_xyz(alpha, beta, gamma)
    angles = [alpha, beta, gamma]
    if not _quietly_equal_expression(answer, expected, angles):
        return check_expression(answer, expected, angles, _det_xyz_mistakes(beta, alpha), what="det J")
    if not _quietly_equal_expression(other, _det_jacobian_xyz(*fresh), list(fresh)):
        return say(False, "right for the exercise's β, but called with other symbols your function gives another determinant: "
                          "it must compute from the angles it is given, whatever their names.")
    if not calls(function, DET_XYZ_BUILDERS, numpy_too=True):
        return say(False, "that is the right expression, but your function writes it down without building J: it calls no determinant, "
                          "no Matrix, no axis quaternion or rotation. Knowing it is ±cos β for a Tait–Bryan sequence leaves the sign to a guess; "
                          "build J's three columns and take their determinant, which is the derivation.")
    if not _reads_its_first_angle(function):
        return say(False, "that is the right expression, but your function never reads α, its first argument. In the intrinsic 'XYZ' "
                          "the first turn (by α) carries the second and third axes, so J holds α, though its determinant does not. Columns "
                          "carried by the later turns instead (x by both, z by none) are the extrinsic 'xyz''s J, which has no α; a matrix "
                          "in β alone with the right determinant is cos β written down. Build the intrinsic J's three columns.")
    return say(True, "right: sympy proves it equal to cos β. det J = cos β, + for 'XYZ', whose axes go in cyclic order; zero at the lock, β = ±90°.")


def _quietly_equal_expression(answer, expected, symbols):
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        try:
            return check_expression(answer, expected, symbols) is True
        except Exception:  # noqa: BLE001  (the learner's input: the checker reports it)
            return False


# --- debug: turning left by adding to the yaw angle ----------------------------------------------


def buggy_yaw_left(q, degrees):
    """Turn the aircraft left about its own vertical, as a first flight simulator often does it."""
    import warnings

    from ..euler import GimbalLockWarning, to_euler

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        yaw, pitch, roll = to_euler(q, "ZYX", degrees=True)
    return from_euler([yaw + degrees, pitch, roll], "ZYX", degrees=True)


def yaw_left(q, degrees):
    """The right local turn: q ← q q_z(degrees)."""
    return algebra.multiply(q, rotation.from_axis_angle(Z, np.deg2rad(degrees)))


def _yaw_left_in_radians(q, degrees):
    return algebra.multiply(q, rotation.from_axis_angle(Z, degrees))


def _yaw_right(q, degrees):
    return algebra.multiply(q, rotation.from_axis_angle(Z, -np.deg2rad(degrees)))


def _whole_angle_for_half(q, degrees):
    angle = np.deg2rad(degrees)
    return algebra.multiply(q, [np.cos(angle), 0.0, 0.0, np.sin(angle)])


def _no_turn(q, degrees):
    return np.asarray(q, dtype=float)


def _quietly(function):
    """``function`` with gimbal-lock warnings silenced: the learner's code may call to_euler at the lock."""
    import warnings

    from ..euler import GimbalLockWarning

    def quiet(*args):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", GimbalLockWarning)
            return function(*args)

    return quiet


#: The cases that expose the bug: level (right by luck), banked, and pitched straight up.
YAW_LEFT_CASES = [
    ("level", (np.array([1.0, 0.0, 0.0, 0.0]), 30.0)),
    ("banked 40°", (from_euler([10, 0, 40], "ZYX", degrees=True), 30.0)),
    ("pitched straight up", (PITCHED_UP, 30.0)),
]


def check_yaw_left_repair(function):
    """The learner's repair of ``buggy_yaw_left``: a turn about the body's own vertical axis."""
    if callable(function) and (function is yaw_left or calls(function, {"yaw_left": yaw_left, "_local_turn": _local_turn}, library_only=True)):
        return say(False, "that is the chapter's own yaw_left (or its local turn): write the repair yourself, from buggy_yaw_left.")
    if callable(function):
        function = _quietly(function)
    return check_function(
        function,
        yaw_left,
        YAW_LEFT_CASES,
        [
            (buggy_yaw_left, "adding to the yaw angle turns about the world's vertical (it is q_z q): right only when level. Multiply on the right, q q_z."),
            (_yaw_left_in_radians, "that looks like degrees read as radians: from_axis_angle takes radians, np.deg2rad(degrees)."),
            (_yaw_right, "that turns right: with z up, a positive turn about z takes the nose to the left."),
            (_whole_angle_for_half, "you used θ instead of θ/2: (cos θ, 0, 0, sin θ) turns by 2θ."),
            (_no_turn, "that returns q unturned: the turn is missing."),
        ],
        as_rotation=True,
        what="your yaw_left",
    )


DEMOS = {
    "gimbal": Demo(draw_gimbal, _gimbal_controls, gimbal_picture, moving=("yaw", "pitch", "roll")),
    "local_turns": Demo(draw_local_turns, _local_turn_controls, local_turns_picture, moving=("pitch", "turn")),
}


def gimbal_demo():
    """Yaw, pitch and roll sliders turning three nested rings, with det J."""
    return DEMOS["gimbal"].widget()


def local_turns_demo():
    """Yaw by an Euler angle and by a local quaternion turn, side by side."""
    return DEMOS["local_turns"].widget()
