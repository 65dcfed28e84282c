"""Chapter 9, interpolation: lerp, nlerp, slerp and squad, drawn and animated."""

import contextlib
import inspect
import io
import re

import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .. import algebra, interpolate, rotation
from ..interpolate import angular_speed, slerp, squad
from ..quaternion import Quaternion
from ..rotation import IDENTITY, to_matrix_assuming_unit
from .demo import Demo, moves, panels, slider
from .exercise import (
    X,
    Y,
    Z,
    calls,
    check,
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
    AIRCRAFT_FACE_COLOURS,
    aircraft_triangles,
    bare_3d,
    body_legend,
    draw_body,
    presenter_mode,
    show_animation,
    turn_body,
)


def _preset_pairs():
    turn = rotation.from_axis_angle
    tilted = turn([1, 0, 0], np.deg2rad(30))
    return {
        "quarter turn about z": (IDENTITY, turn([0, 0, 1], np.pi / 2)),
        "half turn about z (180°)": (IDENTITY, turn([0, 0, 1], np.pi)),
        "150° about (1, 1, 0), from a tilt": (tilted, algebra.multiply(tilted, turn([1, 1, 0], np.deg2rad(150)))),
        "21° about z, stored as −q": (IDENTITY, -turn([0, 0, 1], np.deg2rad(21))),
    }


#: Named pairs of orientations (q0, q1) for the interpolation demos.
INTERPOLATION_PRESETS = _preset_pairs()


INTERPOLANT_COLOURS = {"lerp": "tab:gray", "nlerp": "tab:orange", "slerp": "tab:blue"}


def _interpolants(q0, q1, t, shortest):
    # lerp has no shortest flag of its own: give it the end the others go to (−q1 when the short way flips q1)
    end = interpolate.slerp(q0, q1, 1.0, shortest=shortest)
    return {
        "lerp": interpolate.lerp(q0, end, t),
        "nlerp": interpolate.nlerp(q0, q1, t, shortest=shortest),
        "slerp": interpolate.slerp(q0, q1, t, shortest=shortest),
    }


def _sphere(ax):
    around = np.linspace(0, 2 * np.pi, 60)
    for n, height in enumerate(np.linspace(-0.8, 0.8, 5)):  # a few circles of latitude, and the equator
        radius = np.sqrt(1 - height**2)
        ax.plot(radius * np.cos(around), radius * np.sin(around), height, color="0.85", lw=0.6,
                label="the unit sphere" if n == 0 else None)


def draw_interpolation(pair, t, shortest=True, figure=None):
    """lerp, nlerp and slerp between a preset pair of orientations, at parameter ``t``.

    Left: the path of the nose tip on the unit sphere, with a dot every 0.1 of t for
    nlerp and slerp (the same path, spaced differently), and the aircraft at t by slerp.
    Middle: the length |q(t)|. Right: the angular speed, with the mean dashed.
    """
    return interpolation_picture(pair, shortest, figure)(t)


def interpolation_picture(pair, shortest=True, figure=None):
    """``draw_interpolation``'s figure, drawn once; returns ``show(t)``, which turns the aircraft
    to slerp's q(t), puts the red lines at t and the title on t, and returns the figure.

    (The live demo draws the aircraft, its axes and the title over the still picture: over the
    sphere's circles too, which a whole redraw draws over the aircraft.)
    """
    q0, q1 = INTERPOLATION_PRESETS[pair]
    samples = np.linspace(0, 1, 201)
    paths = _interpolants(q0, q1, samples, shortest)
    fig, (ax, lengths, speeds) = panels(figure, (12, 4.2), "3d", None, None)
    _sphere(ax)
    nose = np.array([1.0, 0, 0])
    ax.plot(*rotation.rotate(paths["slerp"], nose).T, color="k", lw=1, label="nose tip, slerp")
    tenths = np.linspace(0, 1, 11)
    for name in ("nlerp", "slerp"):
        dots = rotation.rotate(_interpolants(q0, q1, tenths, shortest)[name], nose)
        ax.plot(*dots.T, "o", color=INTERPOLANT_COLOURS[name], ms=5, label=f"{name}, every 0.1")
    bare_3d(ax, "")

    for name, path in paths.items():
        style = "--" if name == "slerp" else "-"  # dashed: nlerp's line at 1 shows through
        lengths.plot(samples, algebra.norm(path), style, color=INTERPOLANT_COLOURS[name], label=name)
    now_lines = [moves(lengths.axvline(0, color="tab:red", lw=1, label="this t"))]
    lengths.set(xlabel="t", ylabel="|q(t)|", title="lerp leaves the sphere", ylim=(0, 1.1))
    lengths.set(xticks=[0, 0.5, 1], yticks=[0, 0.5, np.cos(np.pi / 4), 1], yticklabels=["0", "0.5", "0.707", "1"])
    lengths.legend(loc="lower left")

    total = float(rotation.angle_between(paths["slerp"][0], paths["slerp"][-1])) if shortest else None
    for name in ("nlerp", "slerp"):
        speed, middle = angular_speed(paths[name], samples)
        speeds.plot(middle, np.degrees(speed), color=INTERPOLANT_COLOURS[name], label=name + (" (= lerp)" if name == "nlerp" else ""))
    if total is not None:
        speeds.axhline(np.degrees(total), color="0.6", ls="--", lw=1, label="mean")
    now_lines.append(moves(speeds.axvline(0, color="tab:red", lw=1, label="this t")))
    speeds.set(xlabel="t", ylabel="angular speed (° per unit t)", title="slerp turns at constant speed")
    speeds.set_ylim(bottom=0)
    speeds.set_xticks([0, 0.5, 1])
    speeds.yaxis.set_major_locator(plt.MaxNLocator(4))
    long_way = not shortest and algebra.dot(q0, q1) < 0  # nlerp's speed spikes where its chord passes near 0
    speeds.legend(loc="upper right" if long_way else "lower right", fontsize=9)  # (clear of the curves, at every t)
    fig.subplots_adjust(left=0.02, right=0.98, wspace=0.45, bottom=0.13)  # (the 3-D z label clear of |q(t)|)
    aircraft = draw_body(ax, q0, axes_length=0.6, label=True)
    moves(*aircraft)
    body_legend(ax, loc="upper left", fontsize=9)  # the nose tip, the body's red, green and blue axes, the dots
    title = moves(ax.title)

    def show(t):
        turn_body(aircraft, interpolate.slerp(q0, q1, t, shortest=shortest), axes_length=0.6)
        title.set_text(f"t = {t:.2f}")
        for line in now_lines:
            line.set_xdata([t, t])
        return fig

    return show


def animation_times(frames=17):
    """The values of t the animation shows: ``frames`` evenly spaced from 0 to 1, and t = ½ always.

    The text compares the three at the midpoint, so the animation stops there exactly
    (an even number of evenly spaced frames would step over it; an odd number keeps the
    spacing even).
    """
    return np.union1d(np.linspace(0, 1, frames), [0.5])


def animate_interpolation(pair="half turn about z (180°)", frames=17):
    """lerp (used as if it were unit), nlerp and slerp side by side, as a jshtml-ready animation.

    Its frames are ``animation_times(frames)``: t itself is each frame's value. It plays
    ``interpolation_frames``: its figure, a frame drawn by ``draw_frame(t)``.
    """
    from matplotlib.animation import FuncAnimation

    fig, draw_frame, times = interpolation_frames(pair, frames)
    animation = FuncAnimation(fig, draw_frame, frames=times, interval=150)
    plt.close(fig)
    return animation


def interpolation_frames(pair="half turn about z (180°)", frames=17):
    """The animation's figure, drawn at its first t; ``draw_frame(t)``, which draws it at t; and its times.

    Returns ``(figure, draw_frame, times)``, ``times`` being ``animation_times(frames)``.
    """
    q0, q1 = INTERPOLATION_PRESETS[pair]
    fig = plt.figure(figsize=(10, 3.8))
    axes = [fig.add_subplot(1, 3, n + 1, projection="3d") for n in range(3)]
    triangles = aircraft_triangles()

    def draw_frame(t):
        current = _interpolants(q0, q1, t, True)
        for ax, name in zip(axes, ("lerp", "nlerp", "slerp")):
            ax.clear()
            if name == "lerp":  # what code that assumes unit quaternions makes of it
                shape = triangles @ to_matrix_assuming_unit(current["lerp"]).T
                ax.add_collection3d(Poly3DCollection(shape, facecolors=AIRCRAFT_FACE_COLOURS, edgecolor="k", lw=0.5))
            else:
                draw_body(ax, current[name], axes_length=0.6, label=True)
            if name == "lerp":  # not a rotation: the angle its normalised quaternion stands for is not what is drawn
                bare_3d(ax, f"lerp: t = {t:.2f}, |q| = {float(algebra.norm(current['lerp'])):.2f}")
            else:  # no angle in the title: where nlerp lags slerp is the chapter's prediction, asked after this
                bare_3d(ax, f"{name}: t = {t:.2f}")

    times = animation_times(frames)
    draw_frame(times[0])
    # one entry for the red, green and blue body axes of the nlerp and slerp panels, on the figure: ax.clear() keeps it
    body_legend(axes[1], legend_ax=fig, loc="lower center", fontsize=9)
    return fig, draw_frame, times


#: numpy's transcendental functions, the dear part of an interpolation (a multiplication or an addition is cheap).
TRANSCENDENTALS = ("sqrt", "arctan2", "arccos", "arcsin", "arctan", "sin", "cos", "tan", "exp", "log", "hypot")


def transcendentals_read(function):
    """Which of numpy's ``TRANSCENDENTALS`` the code of a library ``function`` names: read with
    ``exercise.calls``, never run (nothing is timed, nothing is swapped)."""
    return calls(inspect.unwrap(function), TRANSCENDENTALS, numpy_too=True)


def transcendental_lines(function):
    """The lines of a library ``function``'s code that evaluate one of ``TRANSCENDENTALS``, as written."""
    names = "|".join(TRANSCENDENTALS)
    lines = inspect.getsource(inspect.unwrap(function)).splitlines()
    return [line.strip() for line in lines if re.search(rf"\bnp\.({names})\(", line)]


def draw_squad_speed(keys, samples_per_segment=200):
    """Angular speed through a sequence of keys: squad against piecewise slerp."""
    keys = np.asarray(keys, float)
    segments = range(len(keys) - 1)
    # segment i runs over t = i + h, h from 0 to 1, and stops where the next starts (the last one at its end)
    h = [np.linspace(0, 1, samples_per_segment + 1)[: None if i == segments[-1] else -1] for i in segments]
    t = np.concatenate([i + h[i] for i in segments])
    piecewise = np.concatenate([slerp(keys[i], keys[i + 1], h[i]) for i in segments])  # slerp from key to key
    fig, ax = plt.subplots(figsize=(8, 3.8))
    for path, name, colour in ((piecewise, "piecewise slerp", "tab:blue"), (squad(keys, t), "squad", "tab:purple")):
        speed, middle = angular_speed(path, t)
        ax.plot(middle, np.degrees(speed), color=colour, label=name)
    for key in range(len(keys)):
        ax.axvline(key, color="0.85", lw=1, label="a key" if key == 0 else None)
    ax.set(xlabel="t (key index)", ylabel="angular speed (° per unit t)", title="through the keys: a jump at each key, or none")
    ax.set_ylim(bottom=0)
    ax.legend()
    return fig


def _interpolation_controls():
    import ipywidgets

    return {
        "pair": ipywidgets.Dropdown(options=list(INTERPOLATION_PRESETS), value="half turn about z (180°)", description="from → to"),
        "t": slider(0.25, 0.0, 1.0, 0.01, "t"),
        "shortest": ipywidgets.Checkbox(value=True, description="shortest path"),
    }


def _library_slerps():
    """The functions that are slerp already, by the name a learner's code reaches each with.

    An exercise that asks for slerp refuses them; squad and SciPy's RotationSpline are slerp
    itself when given two keys.
    """
    from scipy.spatial import transform

    return {
        "slerp": ("qe.slerp", (interpolate.slerp, Quaternion.slerp)),  # also qe.interpolate.slerp and q.slerp(p, t)
        "slerp_by_powers": ("qe.slerp_by_powers", (interpolate.slerp_by_powers,)),
        "squad": ("qe.squad (through two keys it is slerp)", (interpolate.squad,)),
        "Slerp": ("SciPy's Slerp", (transform.Slerp,)),
        "RotationSpline": ("SciPy's RotationSpline (through two keys it is slerp)", (transform.RotationSpline,)),
    }


def _library_slerp_read(function):
    """``(which, itself)``: the library slerp the learner's ``function`` is or reads, or ``(None, False)``.

    The code is read with ``exercise.calls``, never run: a library slerp read by its name
    (``qe.slerp``, ``qe.interpolate.slerp``, ``q.slerp(p, t)``, ``Slerp``), under another
    name (``s = qe.slerp``, a default argument, a closed-over value, a ``functools.partial``),
    or in a helper the learner wrote beside it (a function of the same notebook) that it calls.
    A helper of the learner's own that goes by a library slerp's name is read in turn, and named.
    """
    library = _library_slerps()
    objects = {name: items for name, (_, items) in library.items()}
    itself = [shown for shown, items in library.values() if any(function is item for item in items)]
    if itself:
        return itself[0], True
    used = calls(function, objects, library_only=True)
    if used:
        return library[min(used)][0], False
    theirs = calls(function, objects)  # only by a name of the library's, bound to a function of the learner's own
    if theirs:
        name = min(theirs)
        return f"{name} (the name of {library[name][0]}: if it is a function of your own, give it another name)", False
    return None, False


def _refusal(function, task):
    """The message refusing a learner's function that is, or calls, a library slerp; None for one that does not."""
    which, itself = _library_slerp_read(function)
    if which is None:
        return None
    if itself:
        return f"that is {which} itself: {task}"
    return f"it calls {which}, which is what the exercise asks you to write yourself: {task}"


#: The course module's own helpers that compute a slerp or a midpoint: a learner's code that
#: calls them hands the exercise to the course.
COURSE_ANSWERS = {"_midpoint", "_sine_formula", "_short_way", "_chord_middle"}


def _course_slips():
    """The functions of this module that are slips the checkers name (a test hands them in as answers)."""
    return [*(slip for slip, _ in SLERP_SLIPS), *(slip for slip, _ in MIDPOINT_MISTAKES),
            _page_slerp, _page_slerp_short_way_only, _page_slerp_equal_keys_only, _page_slerp_identical_keys_only, _first_key]


def _course_own(function):
    """The message for an answer that is this module's own function (not a slip a checker names),
    or that calls one of its helpers that compute the answer; else None."""
    return course_own(function, __name__, _course_slips(), COURSE_ANSWERS)


def _scipy_rotation():
    from scipy.spatial.transform import Rotation

    return Rotation


#: The library calls that hand the rest of a slerp over once the learner has flipped q1: its log
#: and exp (a power of the step, a rotation vector scaled by t) handle Ω = 0 for the learner.
#: Exercises 1 and 5 ask for the sine formula; their slips in the power form are named first.
def _power_forms():
    from .. import kinematics

    return {"power": (algebra.power,), "exp": (algebra.exp,), "log": (algebra.log,),
            "to_rotation_vector": (kinematics.to_rotation_vector,), "from_rotation_vector": (kinematics.from_rotation_vector,),
            "Rotation": (_scipy_rotation(),), "from_quat": ()}


def _by_powers(function, checker, task):
    """Run ``checker(function)``; an answer it accepts that reads a power form is refused instead, so
    that a slip in the power form (the other order) is still named for what it is."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        result = checker(function)
    used = sorted(calls(function, _power_forms(), library_only=True)) if result is True and callable(function) else []
    if used and getattr(function, "__module__", None) != __name__:
        return say(False, f"your function calls {', '.join(used)}: q0 (q0⁻¹q1)ᵗ through the library's log and exp is slerp by powers "
                          f"written out, and they handle Ω = 0 for you. {task}")
    print(out.getvalue(), end="")
    return result


def _short_way_shortcuts():
    from .. import statistics

    return {
        "to_rotation_vector": ("it calls to_rotation_vector, which takes the step with w ≥ 0, the short way, for you", ()),
        "as_rotvec": ("it calls SciPy's as_rotvec, which takes the short way for you", ()),
        "geodesic_mean": ("it calls geodesic_mean: the mean of two rotations is the midpoint of the short arc, found for you", (statistics.geodesic_mean,)),
        "markley_mean": ("it calls markley_mean: the mean of two rotations is the midpoint of the short arc, found for you", (statistics.markley_mean,)),
        "Rotation": ("it builds SciPy Rotations, which forget the sign of q: their composition, power and mean take the short way for you",
                     (_scipy_rotation(),)),
        "from_quat": ("it builds SciPy Rotations, which forget the sign of q: their composition, power and mean take the short way for you", ()),
    }


#: The keys every slerp exercise is run on at its singular cases: equal, 10⁻⁹ rad apart, and q1 = −q0.
EQUAL_KEY = turn(Z, 40)
NEARLY_EQUAL_KEY = algebra.multiply(EQUAL_KEY, rotation.from_axis_angle(Z, 1e-9))
#: A key whose q·q rounds to 1.0000000000000002: without a clip, arccos(q0·q1) is NaN for two equal keys.
ABOVE_ONE_KEY = turn(Z, 5)


def _sine_formula(q0, q1, t, omega):
    """The sine formula, falling back to nlerp where Ω is tiny: each slip below keeps the rest right."""
    if omega < 1e-8:
        chord = (1 - t) * q0 + t * q1
        return chord / np.linalg.norm(chord)
    return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def _short_way(q0, q1):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    return q0, -q1 if q0 @ q1 < 0 else q1


def _omega_before_the_flip(q0, q1, t):
    """Ω taken from q0·q1 before q1 is flipped: the arc of the long way, with the ends of the short one."""
    omega = np.arccos(np.clip(np.dot(q0, q1), -1, 1))
    return _sine_formula(*_short_way(q0, q1), t, omega)


def _abs_without_the_flip(q0, q1, t):
    """Ω from |q0·q1|, the short arc, but q1 itself left unflipped."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    return _sine_formula(q0, q1, t, np.arccos(np.clip(abs(q0 @ q1), -1, 1)))


def _without_the_denominator(q0, q1, t):
    q0, q1 = _short_way(q0, q1)
    omega = np.arccos(np.clip(q0 @ q1, -1, 1))
    return _sine_formula(q0, q1, t, omega) * (np.sin(omega) if omega >= 1e-8 else 1)


def _turn_for_the_arc(q0, q1, t):
    """Ω = 2 arccos(q0·q1): the rotation's angle, where the arc on the 3-sphere belongs."""
    q0, q1 = _short_way(q0, q1)
    return _sine_formula(q0, q1, t, 2 * np.arccos(np.clip(q0 @ q1, -1, 1)))


def _power_turned_after(q0, q1, t):
    """(q0⁻¹q1)ᵗ q0: the turn in q0's own axes, applied after q0 as if in the world's."""
    q0, q1 = _short_way(q0, q1)
    return algebra.multiply(algebra.power(algebra.multiply(algebra.inverse(q0), q1), t), q0)


def _power_in_world_axes_after_q0(q0, q1, t):
    """q0 (q1 q0⁻¹)ᵗ: the turn in the world's axes, applied after q0 as if in q0's own."""
    q0, q1 = _short_way(q0, q1)
    return algebra.multiply(q0, algebra.power(algebra.multiply(q1, algebra.inverse(q0)), t))


#: The first slips of a slerp written by hand, each with what it should be told (Exercises 1 and 5).
SLERP_SLIPS = (
    (_omega_before_the_flip, "Ω was taken from q0·q1 before the flip: after flipping q1, take Ω from the new q0·q1 (it is the short arc)."),
    (_abs_without_the_flip, "Ω is the short arc, but q1 itself was not flipped: when q0·q1 < 0, use −q1 in the formula too."),
    (_without_the_denominator, "its result is not a unit quaternion: the sine weights are divided by sin Ω."),
    (_turn_for_the_arc, "that uses the rotation's angle, 2 arccos(q0·q1), where the arc on the 3-sphere, Ω = arccos(q0·q1), belongs."),
    (_power_turned_after, "that is (q0⁻¹q1)ᵗ q0, the product in the other order: q0⁻¹q1 is the turn in q0's own axes, so it goes after q0, q0 (q0⁻¹q1)ᵗ."),
    (_power_in_world_axes_after_q0, "that is q0 (q1q0⁻¹)ᵗ: q1q0⁻¹ is the turn in the world's axes, so it goes before q0, (q1q0⁻¹)ᵗ q0 (or use q0 (q0⁻¹q1)ᵗ)."),
)


def _slip_named(got, q0, q1, t):
    """The message of the slip among ``SLERP_SLIPS`` that gives ``got`` for (q0, q1, t), or None."""
    for slip, message in SLERP_SLIPS:
        with contextlib.suppress(Exception), np.errstate(all="ignore"):
            wrong = np.asarray(slip(q0, q1, t), dtype=float)
            if not close(wrong, interpolate.slerp(q0, q1, t), as_rotation=False) and close(got, wrong, as_rotation=False):
                return message
    return None


def check_slerp_from_formula(function):
    """Exercise 1: slerp from the sine formula (``_check_slerp_from_formula``); an answer right
    through the library's power, log and exp, or SciPy's Rotation, is refused: that is slerp by powers.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function) if callable(function) else None
    if own:
        return say(False, own)
    return _by_powers(function, _check_slerp_from_formula, "The exercise is the sine formula, with its singular cases handled by you.")


def _check_slerp_from_formula(function):
    """A learner's ``function(q0, q1, t)`` implementing slerp from the sine formula.

    It is run on six random pairs (half of them with q0·q1 < 0, where the short way
    matters), then on the singular cases: two equal keys (Ω = 0, where the formula divides
    0 by 0; and a pair whose q0·q1 rounds above 1, where an unclipped arccos is NaN), two
    keys 10⁻⁹ rad apart (q0·q1 rounds to 1: Ω = 0 again, though q0 ≠ q1) and q1 = −q0
    (the same rotation: the short way stands still). A function that is, or calls,
    quatedu's or SciPy's slerp is refused: its code is read (``exercise.calls``), not run.
    A function that returns None (its body still ``...``) counts as untried.
    """
    if function is Ellipsis:
        return None
    if not callable(function):
        return say(False, f"give a function of (q0, q1, t); got {function!r}")
    refusal = _refusal(function, "the exercise is to write slerp from the sine formula.")
    if refusal:
        return say(False, refusal)
    with contextlib.suppress(Exception), np.errstate(all="ignore"):  # the learner's code: its errors are reported below
        if function([1.0, 0, 0, 0], [1.0, 0, 0, 0], 0.5) is None:
            return None  # the stub, still `...`: not tried yet
    rng = np.random.default_rng(6)
    pairs = rng.normal(size=(6, 2, 4))
    pairs /= np.linalg.norm(pairs, axis=-1, keepdims=True)
    key = EQUAL_KEY
    singular = [(key, key, 0.5), (ABOVE_ONE_KEY, ABOVE_ONE_KEY, 0.5), (key, NEARLY_EQUAL_KEY, 0.5), (key, -key, 0.5)]
    cases = [(q0, q1, t) for q0, q1 in pairs for t in (0.0, 0.3, 0.5, 1.0)] + singular
    for q0, q1, t in cases:
        try:
            with np.errstate(all="ignore"):
                got = np.asarray(function(q0, q1, t), dtype=float)
        except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
            return say(False, f"your function raised {type(error).__name__}: {error}")
        if got.shape != (4,):
            return say(False, f"your function should return one quaternion of shape (4,); got shape {got.shape}")
        if close(got, interpolate.slerp(q0, q1, t), as_rotation=False):
            continue
        shown = np.round(got, 4).tolist()
        if q1 is ABOVE_ONE_KEY and np.all(np.isnan(got)):
            return say(False, f"for two equal keys it returned {shown}: q0·q1 came out 1.0000000000000002 by rounding, "
                              "and arccos of it is NaN; clip q0·q1 to [−1, 1] first.")
        if q1 is key or q1 is ABOVE_ONE_KEY:
            return say(False, f"for two equal keys it returned {shown}: sin Ω = 0 there and the formula divides 0 by 0; "
                              "fall back to nlerp when Ω is tiny.")
        if q1 is NEARLY_EQUAL_KEY:
            return say(False, f"for two keys 10⁻⁹ rad apart it returned {shown}: q0·q1 rounds to 1 there, so Ω = 0 as for equal keys; "
                              "test whether Ω is tiny, not whether q0 == q1.")
        if q0 is key:  # q1 = −q0
            return say(False, f"for q1 = −q0 (the same rotation) it returned {shown}: the short way stands still at q0; "
                              "flip q1 when q0·q1 < 0 first, and then the two keys are equal.")
        if np.isclose(t, 1) and close(got, q0, as_rotation=False):
            return say(False, "at t = 1 it returned q0: the path should end at q1 (or −q1, the short way).")
        if close(got, interpolate.slerp(q0, q1, t, shortest=False), as_rotation=False):
            return say(False, "right formula, but it takes the long way when q0·q1 < 0: flip q1 first.")
        if close(got, -interpolate.slerp(q0, q1, t), as_rotation=False):
            return say(False, "that is −slerp: the same rotations, but the path should start at q0 itself (t = 0 gives q0).")
        if close(got, interpolate.slerp(q0, q1, 1 - t), as_rotation=False):
            return say(False, "the weights are swapped: sin((1−t)Ω) goes with q0 and sin(tΩ) with q1, so that t = 0 gives q0.")
        if close(got, interpolate.nlerp(q0, q1, t), as_rotation=False):
            return say(False, "that is nlerp: slerp weighs q0 and q1 by sin((1−t)Ω)/sin Ω and sin(tΩ)/sin Ω.")
        if close(got, interpolate.lerp(q0, -q1 if q0 @ q1 < 0 else q1, t), as_rotation=False) or close(got, interpolate.lerp(q0, q1, t), as_rotation=False):
            return say(False, "that is lerp: slerp weighs q0 and q1 by sines of the angle, not by 1−t and t.")
        slip = _slip_named(got, q0, q1, t)
        if slip:
            return say(False, f"for t = {t} it returned {shown}: {slip}")
        with contextlib.suppress(Exception), np.errstate(all="ignore"):
            if close(np.asarray(function(q0, q1, 1 - t if t != 0.5 else 0.9), dtype=float), got, as_rotation=False):
                return say(False, f"it returned {shown} at two values of t: slerp moves with t, from q0 at t = 0 to q1 at t = 1.")
        return say(False, f"not slerp: for t = {t} it returned {shown}.")
    return say(True, "right: your slerp matches quatedu.slerp, the short way, equal, nearly equal and opposite keys included.")


#: Exercise 2's question: the identity and a key frame stored as −q_z(21°), minus a 21° turn about z.
MIDPOINT_KEY = -turn(Z, 21)

#: The cases of exercise 2: the question's keys, the same keys with no flip needed, two keys away from
#: the identity (one stored with its sign flipped), two keys whose w < 0 though q0·q1 > 0, and q1 = −q0.
MIDPOINT_CASES = [
    ("the identity and −q_z(21°)", (IDENTITY, MIDPOINT_KEY)),
    ("the identity and q_z(21°), q0·q1 > 0", (IDENTITY, turn(Z, 21))),
    ("q_x(40°) and −q_y(70°)", (turn(X, 40), -turn(Y, 70))),
    ("q_x(300°) and q_x(320°), both w < 0 but q0·q1 > 0", (turn(X, 300), turn(X, 320))),
    ("q_x(170°) and q_x(190°), w of either sign but q0·q1 > 0", (turn(X, 170), turn(X, 190))),
    ("q_y(50°) and −q_y(50°), the same rotation", (turn(Y, 50), -turn(Y, 50))),
]


def _midpoint(q0, q1):
    return interpolate.slerp(q0, q1, 0.5)


def _chord_middle(q0, q1, flip):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    return (q0 + (-q1 if flip(q0, q1) else q1)) / 2


MIDPOINT_MISTAKES = [
    (lambda q0, q1: interpolate.slerp(q0, q1, 0.5, shortest=False),
     "that is the midpoint of the long way round: q1 and −q1 are the same rotation, so flip q1 when q0·q1 < 0 (the short arc)."),
    (lambda q0, q1: np.asarray(q1, float), "that is the key itself, the end of the turn: the midpoint is half of it."),
    (lambda q0, q1: np.asarray(q0, float), "that is the start, q0, where the turn has not begun: the midpoint has turned half of it."),
    (lambda q0, q1: _chord_middle(q0, q1, lambda a, b: a @ b < 0),
     "that is the middle of the chord, inside the sphere (|q| < 1): push it out to the sphere, divide by its length."),
    (lambda q0, q1: _chord_middle(q0, q1, lambda a, b: False),
     "that is the middle of the chord to the key as stored, the long way and inside the sphere: flip q1 when q0·q1 < 0, then normalise."),
    (lambda q0, q1: algebra.normalize(_chord_middle(-np.asarray(q0, float) if q0[0] < 0 else q0, q1, lambda a, b: b[0] < 0)),
     "it turns each key to w ≥ 0 on its own: the short way depends on q0·q1, the angle between the two keys, not on either one's sign."),
    (lambda q0, q1: algebra.normalize(_chord_middle(q0, q1, lambda a, b: b[0] < 0)),
     "it flips q1 when q1's own w < 0: the short way depends on q0·q1, the angle between the two keys, not on either one's sign."),
    (lambda q0, q1: algebra.normalize(_chord_middle(q0, q1, lambda a, b: True)),
     "it flips q1 every time, which is right only when q0·q1 < 0: where q0·q1 > 0, q1 is already the short way."),
    (lambda q0, q1: algebra.conjugate(_midpoint(q0, q1)),
     "that turns the other way: −q is the same rotation as q, not its inverse (that is q*)."),
    (lambda q0, q1: interpolate.slerp(q0, q1, 0.25), "that is a quarter of the way: the midpoint is halfway, t = ½."),
    (lambda q0, q1: np.roll(_midpoint(q0, q1), -1), "that is written scalar last (x, y, z, w); quatedu writes w first."),
    (lambda q0, q1: np.full(4, np.nan) if np.allclose(q0, -np.asarray(q1, float)) else _midpoint(q0, q1),
     "for q1 = −q0, the same rotation, it fails (0/0: q0 + q1 = 0, or sin Ω = 0): flip q1 when q0·q1 < 0 first, "
     "and then the two keys are equal and the midpoint is q0 itself."),
]


def _nlerp_read(function):
    """The message for a learner's function that is, or calls, the library's nlerp, which flips for them."""
    if function is interpolate.nlerp or calls(function, {"nlerp": (interpolate.nlerp,)}, library_only=True):
        return ("it calls qe.nlerp, which flips q1 for you (its shortest=True): the exercise asks you to take the short way yourself. "
                "Your own slerp of Exercise 1 may be used.")
    return None


def check_short_way_midpoint(function):
    """Exercise 2: ``short_way_midpoint_2(q0, q1)``, the attitude halfway along the short turn.

    The code is read before it runs: the library's slerps and nlerp take the short way for
    the learner and are refused; a slerp of the learner's own (Exercise 1's) is theirs.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function) if callable(function) else None
    if own:
        return say(False, own)
    if callable(function) and getattr(function, "__module__", None) != __name__:  # the slips above are not answers
        refusal = _refusal(function, "the exercise is to take the short way yourself (your own slerp of Exercise 1 may be used).")
        refusal = refusal or _nlerp_read(function)
        if not refusal:
            shortcuts = _short_way_shortcuts()
            used = sorted(calls(function, {name: things for name, (_, things) in shortcuts.items()}, library_only=True))
            if used:
                refusal = (f"{shortcuts[used[0]][0]}: the exercise asks you to take the short way yourself, "
                           "flipping q1 when q0·q1 < 0 (your own slerp of Exercise 1 may be used).")
        if refusal:
            return say(False, refusal)
        if reads_no_input(function, MIDPOINT_CASES):
            return say(False, "your function gives the same quaternion for every pair of keys: it reads no input "
                              "(the midpoint of the question's keys fits that pair only).")

        def failing_as_nan(q0, q1):
            """The learner's function, a failure at q1 = −q0 read as NaN, so that the cases before it are compared first."""
            try:
                with np.errstate(all="ignore"):
                    return function(q0, q1)
            except Exception:  # noqa: BLE001  (the learner's code: a 0/0 there is the slip named for that case)
                if q1 is MIDPOINT_CASES[-1][1][1]:
                    return np.full(4, np.nan)
                raise
    else:
        failing_as_nan = function
    return check_function(failing_as_nan, _midpoint, MIDPOINT_CASES, MIDPOINT_MISTAKES, as_rotation=True, what="short_way_midpoint_2")


#: Exercise 3's turn: 120°, an arc Ω = 60° on the 3-sphere (the text works out 180°, whose ratio it prints).
RATIO_TURN_DEGREES = 120


def check_nlerp_midpoint_speed_ratio(answer):
    """nlerp's angular speed at t = 1/2 over its mean speed, for a 120° turn (Ω = π/3)."""
    arc = np.deg2rad(RATIO_TURN_DEGREES) / 2
    ratio = 2 * np.tan(arc / 2) / arc  # = 2√3/π
    return check(
        answer,
        ratio,
        [(1.0, "1 is slerp's ratio, at every t; nlerp is faster in the middle."),
         (4 / np.pi, "4/π is the ratio for the 180° turn worked out above; this turn is 120°, and the ratio depends on the arc."),
         (np.sin(arc) / arc, "that is the ratio at the ends, where nlerp is slowest; the middle is where it is fastest."),
         (1 / ratio, "that is the mean speed over the speed in the middle: the ratio the other way up."),
         (2 * np.tan(arc) / (2 * arc), "that uses the turn, 120°, where the arc on the 3-sphere, 60°, belongs (the arc is half the turn)."),
         (4 * np.tan(arc / 2), "that is the speed in the middle itself, in rad per unit t; divide by the mean speed, 2π/3 rad per unit t."),
         (np.degrees(4 * np.tan(arc / 2)), "that is the speed in the middle itself, in degrees per unit t; divide by the mean speed, 120° per unit t."),
         (2 * np.tan(arc / 2), "that is how fast the quaternion moves on the sphere in the middle; divide by its mean, Ω = π/3 (or double both for the rotation)."),
         (np.tan(arc / 2) / arc, "a factor 2 is missing: the chord's point moves at |q1 − q0| = 2 sin(Ω/2), not sin(Ω/2)."),
         (2 * np.tan(arc / 4) / (arc / 2), "that halves the arc twice: the 120° turn is an arc of 60° on the 3-sphere, and Ω/2 in the formula is 30°."),
         (2 * np.tan(arc / 2) / np.degrees(arc), "that divides by the arc in degrees (60): use radians throughout, Ω = π/3."),
         (2 * np.tan(np.degrees(arc) / 2) / arc, "that looks like degrees fed to numpy's tan, which takes radians: tan(np.deg2rad(30))."),
         (2 * np.tan(np.degrees(arc) / 2) / np.degrees(arc), "that looks like degrees fed to numpy's tan, which takes radians: tan(np.deg2rad(30)), divided by π/3."),
         (round(ratio, 2), "1.1 is rounded too far to be graded (more than one answer rounds to it): give three decimals.")],
        what="the ratio",
    )

DEMOS = {"interpolation": Demo(draw_interpolation, _interpolation_controls, interpolation_picture, moving=("t",))}


def interpolation_demo():
    """lerp, nlerp and slerp between two orientations, with a t slider."""
    return DEMOS["interpolation"].widget()


def check_nlerp_dots(answer):
    """Predict: where nlerp's dots (every 0.1 of t) are closest together, for a half turn."""
    return check_choice(
        answer,
        "a",
        {"a": "near the ends", "b": "in the middle", "c": "evenly spaced"},
        "nlerp turns slowest at the ends (2/π of the mean speed for a half turn) and fastest in the middle (4/π): the demo's speed curve shows it.",
    )


def check_nlerp_midpoint_speed(answer):
    """Derive: nlerp's speed at t = 1/2 over its mean, for an arc Ω, as a sympy expression."""
    import sympy

    omega = sympy.Symbol("Omega", positive=True)
    if isinstance(answer, sympy.Basic):  # an Omega made without positive=True is still the exercise's Ω
        answer = answer.subs({s: omega for s in answer.free_symbols if getattr(s, "name", None) == "Omega"})
    if isinstance(answer, (int, float, sympy.Number)) and not isinstance(answer, bool) and answer not in (1, 4 / sympy.pi):
        return say(False, f"{answer} is a number; the ratio depends on the arc: write it as an expression in Omega.")
    return check_expression(
        answer,
        2 * sympy.tan(omega / 2) / omega,
        [omega],
        [
            (sympy.Integer(1), "1 is slerp's ratio, at every t; nlerp moves faster in the middle."),
            (4 / sympy.pi, "4/π is the ratio for one arc, the 180° turn's (Ω = π/2); the exercise asks for it as a function of Omega."),
            (sympy.tan(omega / 2) / omega, "a factor 2 is missing: the chord's point moves at |q1 − q0| = 2 sin(Ω/2)."),
            (2 * sympy.sin(omega / 2) / omega, "that is the chord's speed; on the sphere divide by the chord's length there, cos(Ω/2)."),
            (sympy.tan(omega) / omega, "that uses the turn (2Ω) where the arc on the sphere (Ω) belongs, or the other way round."),
            (4 * sympy.tan(omega / 2) / omega, "the rotation turns twice as fast as its quaternion, but its mean is twice as large too (a turn by 2Ω): the 2 cancels in the ratio."),
            (2 * sympy.tan(omega / 2), "that is the speed on the sphere in the middle; divide by the mean speed, Ω, for the ratio."),
            (sympy.sin(omega) / omega, "sin Ω / Ω is the ratio at the ends, where nlerp is slowest; the middle is where it is fastest."),
            (omega / (2 * sympy.tan(omega / 2)), "that is the mean speed over the speed in the middle: the ratio the other way up."),
            (4 * sympy.tan(omega / 4) / omega, "that halves the arc twice: Ω is already the arc on the 3-sphere, and the chord's half-angle is Ω/2."),
        ],
        what="the ratio",
        sample=lambda rng: {omega: rng.uniform(0.1, 3.0)},
    )


def _page_slerp(q0, q1, t):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        omega = np.arccos(np.clip(q0 @ q1, -1, 1))
        return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def _page_slerp_short_way_only(q0, q1, t):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    return _page_slerp(q0, -q1 if q0 @ q1 < 0 else q1, t)


def _page_slerp_equal_keys_only(q0, q1, t):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    if np.arccos(np.clip(q0 @ q1, -1, 1)) < 1e-8:
        return (1 - t) * q0 + t * q1
    return _page_slerp(q0, q1, t)


def _page_slerp_identical_keys_only(q0, q1, t):
    """The short way, and a repair of the one case the check names, q0 == q1, not of Ω = 0."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    q1 = -q1 if q0 @ q1 < 0 else q1
    if np.array_equal(q0, q1):
        return q0
    return _page_slerp(q0, q1, t)


def _first_key(q0, q1, t):
    return np.asarray(q0, float)


def check_page_slerp(function):
    """Exercise 5 (``_check_page_slerp``); a repair right through the library's power, log and exp,
    or SciPy's Rotation, is refused: that replaces the formula on the page with slerp by powers.
    """
    if function is Ellipsis:
        return None
    own = _course_own(function) if callable(function) else None
    if own:
        return say(False, own)
    return _by_powers(function, _check_page_slerp, "The exercise is to fix the sine formula on the page.")


def _check_page_slerp(function):
    """Debug: the sine formula as written, fixed for equal keys and for keys stored as −q.

    It runs on the singular cases the text names: two equal keys, two keys 10⁻⁹ rad apart
    (Ω rounds to 0 though q0 ≠ q1) and q1 = −q0, and on a pair whose turns do not commute
    (where a product in the wrong order shows). A function that is, or calls, quatedu's or
    SciPy's slerp is refused: its code is read (``exercise.calls``), not run.
    """
    if function is not Ellipsis and callable(function):
        refusal = _refusal(function, "the exercise is to fix the formula on the page, without calling a library slerp.")
        if refusal:
            return say(False, refusal)
    key = EQUAL_KEY
    cases = [
        ("two equal key frames", (key, key, 0.5)),
        ("a key stored as −q", (IDENTITY, -turn(Z, 21), 0.5)),
        ("an ordinary pair", (IDENTITY, key, 0.25)),
        ("a pair about different axes", (*INTERPOLATION_PRESETS["150° about (1, 1, 0), from a tilt"], 0.3)),
        ("two keys 10⁻⁹ rad apart", (key, NEARLY_EQUAL_KEY, 0.5)),
        ("q1 = −q0, the same rotation", (key, -key, 0.5)),
    ]
    mistakes = [
        # (first: at the nearly equal keys its 0/0 is the short-way-only one's too, but its slip is its own)
        (_page_slerp_identical_keys_only, "q0·q1 rounds to 1 here, so Ω = 0 and the formula divides 0 by 0, though q0 ≠ q1: "
                                          "test whether Ω is tiny, not whether the keys are equal."),
        (_page_slerp_short_way_only, "sin Ω = 0 for equal keys, so the formula divides 0 by 0: fall back to nlerp when Ω is tiny."),
        (_page_slerp_equal_keys_only, "it takes the long way, a 339° turn, when q0·q1 < 0: flip q1 first."),
        (_first_key, "it returned q0 itself, where the turn has not begun: for 0 < t < 1 slerp is part way to q1."),
        (interpolate.nlerp, "that is nlerp everywhere: right at the ends and the middle, but not at constant speed; keep the sine weights, and fall back to nlerp only when Ω is tiny."),
        *SLERP_SLIPS,
    ]

    def reference(q0, q1, t):
        return interpolate.slerp(q0, q1, t)

    with np.errstate(invalid="ignore", divide="ignore"):
        return check_function(function, reference, cases, mistakes, as_rotation=False, what="your slerp")
