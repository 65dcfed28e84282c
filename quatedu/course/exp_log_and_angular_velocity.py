"""Chapter 8, exp, log and angular velocity: the coning picture, the log's branch, the gyroscope lab."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import NullFormatter

from .. import algebra, directions, dual_quaternion, kinematics, rotation
from ..euler import from_euler
from ..rotation import IDENTITY
from .demo import Demo, moves, panels, slider
from .exercise import (
    Z,
    as_array,
    calls,
    check_choice,
    check_expression,
    check_function,
    close,
    course_own,
    library_shortcut,
    made_outside,
    reads_no_input,
    say,
)
from .kit import bare_3d, body_legend, draw_body, presenter_mode, show_animation  # noqa: F401  (re-exported for the chapter and its presenter page)

# --- the motions of the lab ------------------------------------------------------------------

#: The coning motion of the lab: the body's z axis sweeps a cone of this half-angle (rad) ...
CONING_HALF_ANGLE = 0.5
#: ... once every 2π / this angular frequency (rad/s): a period of π s.
CONING_FREQUENCY = 2.0
#: The constant body-frame angular velocity (rad/s) of the lab's first motion.
CONSTANT_OMEGA = np.array([0.3, -1.2, 0.8])
#: How long the lab integrates (s): 5 s is 1.59 coning periods, not a whole number of them,
#: because over whole periods Euler's first-order error cancels and would hide its order.
DURATION = 5.0
#: The lab's steps (s): DURATION / 10, / 20, …, / 160.
LAB_STEPS = DURATION / np.array([10, 20, 40, 80, 160])
MOTIONS = ("coning", "constant ω")
METHOD_NAMES = {"Euler": "euler", "RK4": "rk4", "exponential map": "exponential"}
METHOD_COLOURS = {"euler": "tab:red", "exponential": "tab:blue", "rk4": "tab:green"}
#: The name each method goes by in the chapter's text, legends and demo.
METHOD_LABELS = {key: name for name, key in METHOD_NAMES.items()}
#: Errors below this (rad) are rounding; a log axis cannot show 0, so they are drawn here.
ROUNDING_FLOOR = 1e-16


def gyroscope_motion(motion):
    """``(omega_of_t, exact_of_t)``: the body-frame rate a gyroscope reads and the exact attitude.

    ``"coning"`` is ``kinematics.coning_motion`` with the lab's half-angle and frequency;
    ``"constant ω"`` turns from the identity at ``CONSTANT_OMEGA``, so q(t) = exp(t ω / 2).
    """
    if motion == "coning":
        return (
            lambda t: kinematics.coning_motion(t, CONING_HALF_ANGLE, CONING_FREQUENCY)[0],
            lambda t: kinematics.coning_motion(t, CONING_HALF_ANGLE, CONING_FREQUENCY)[1],
        )
    if motion == "constant ω":
        return (
            lambda t: np.broadcast_to(CONSTANT_OMEGA, np.shape(t) + (3,)),
            lambda t: kinematics.from_rotation_vector(np.multiply.outer(t, CONSTANT_OMEGA)),
        )
    raise ValueError(f"motion must be one of {', '.join(map(repr, MOTIONS))}; got {motion!r}")


def integrate_motion(motion, method, step, renormalize=True, duration=DURATION):
    """Integrate the gyroscope's body-frame readings from the exact start, over ``duration``.

    The step is ``duration / n`` for the whole number n nearest ``duration / step``, so the
    last time is exactly ``duration``. Returns ``(t, path, exact)``: the times and the
    integrated and exact attitudes there.
    """
    omega_of_t, exact_of_t = gyroscope_motion(motion)
    t = np.linspace(0.0, duration, max(1, round(duration / step)) + 1)
    path = kinematics.integrate_signal(exact_of_t(0.0), omega_of_t, t, method=method, frame="body", renormalize=renormalize)
    return t, path, exact_of_t(t)


# --- picture first: coning -------------------------------------------------------------------


def _draw_coning_into(fig, t):
    omega, q = kinematics.coning_motion(t, CONING_HALF_ANGLE, CONING_FREQUENCY)
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    draw_body(ax, q, label=True)
    around = np.linspace(0, 2 * np.pi, 60)
    radius, height = np.sin(CONING_HALF_ANGLE), np.cos(CONING_HALF_ANGLE)
    ax.plot(0.9 * radius * np.cos(around - np.pi / 2), 0.9 * radius * np.sin(around - np.pi / 2), np.full(60, 0.9 * height),
            ":", color="tab:blue", lw=1.5, label="path of the body's z axis")
    ax.plot([0, 0], [0, 0], [0, 1.1], "--", color="k", lw=1, label="world z")
    bare_3d(ax, "a cone swept once every π s")
    ax.view_init(elev=25, azim=-55)
    body_legend(ax, loc="upper left", fontsize=9)
    readings = fig.add_subplot(1, 2, 2)
    period = 2 * np.pi / CONING_FREQUENCY
    times = np.linspace(0, period, 100)
    history = kinematics.coning_motion(times, CONING_HALF_ANGLE, CONING_FREQUENCY)[0]
    for n, (name, colour) in enumerate(zip("xyz", ("tab:red", "tab:green", "tab:blue"))):
        readings.plot(times, history[:, n], color=colour, label=f"gyro {name}")
        readings.plot([t], [omega[n]], "o", color=colour)
    readings.axhline(0, color="0.8", lw=1)
    readings.set(xlabel="time (s)", ylabel="body angular velocity (rad/s)", title=f"what the gyroscopes read (dots: t = {t:.2f} s)",
                 ylim=(-1.2, 1.45))
    readings.legend(loc="upper center", ncol=3, fontsize=9)
    fig.subplots_adjust(left=0.02, right=0.98, wspace=0.25)


def animate_coning(frames=12):
    """One period of the coning motion: the aircraft (left), the gyroscopes' readings (right)."""
    from matplotlib.animation import FuncAnimation

    fig = plt.figure(figsize=(10, 4.2))
    period = 2 * np.pi / CONING_FREQUENCY

    def frame(n):
        fig.clear()
        _draw_coning_into(fig, period * n / frames)

    animation = FuncAnimation(fig, frame, frames=frames, interval=150)
    plt.close(fig)  # shown through the animation only
    return animation


#: The margins of the two-panel demos, fixed (as tight_layout chose them) so that a redraw
#: need not measure every label again to lay the figure out.
LOG_BRANCH_MARGINS = dict(left=0.08, right=0.98, bottom=0.15, top=0.91, wspace=0.17)
GYROSCOPE_MARGINS = dict(left=0.08, right=0.98, bottom=0.15, top=0.77, wspace=0.28)
#: The gyroscope's error axis, fixed: from the rounding floor to beyond the largest error any
#: method makes (0.89 rad), so that switching method or step shows the error rise or fall.
ERROR_LIMITS = (ROUNDING_FLOOR / 10, 3.0)


# --- the logarithm's branch ----------------------------------------------------------------


def draw_log_branch(angle_degrees, figure=None):
    """The turn by ``angle_degrees`` about z: q on its circle (left), its rotation vector (right).

    Left: the circle of the quaternions (cos φ, 0, 0, sin φ) in the plane of 1 and k, with q,
    −q, and the arc log q measures from 1 (at most π). Right: the z component of the rotation
    vector, 2 vec(log q) for the sign with w ≥ 0, against the angle turned, beside 2 vec(log q)
    of q as given.
    """
    return log_branch_picture(figure=figure)(angle_degrees)


def log_branch_picture(figure=None):
    """``draw_log_branch``'s circle, curves, axes and legends, drawn once; returns
    ``show(angle_degrees)``, which moves the arc, q, −q and the point on the curves, writes
    both titles and returns the figure."""
    fig, (circle, curve) = panels(figure, (10, 4.4), None, None)
    around = np.linspace(0, 2 * np.pi, 121)
    circle.fill_between([0, 1.25], -1.25, 1.25, color="tab:blue", alpha=0.08, label="w ≥ 0: the sign kept")
    circle.plot(np.cos(around), np.sin(around), color="0.6", lw=1)
    # labelled above the circle, where q never goes (a sixth legend row would cover −q at some θ)
    circle.text(-1.2, 1.13, "grey circle: the turns about z, (cos φ, 0, 0, sin φ)", fontsize=8, va="center")
    arc = moves(circle.plot([], [], color="tab:orange", lw=4, label="log q: the arc from 1 (≤ π)")[0])
    q_point = moves(circle.plot([1], [0], "o", color="k", ms=10, label="q")[0])
    minus_q_point = moves(circle.plot([-1], [0], "o", mfc="white", mec="k", ms=10, label="−q (same rotation)")[0])
    circle.set(xlim=(-1.25, 1.25), ylim=(-1.25, 1.25), xlabel="w", ylabel="z", aspect="equal")
    circle_title = moves(circle.set_title(""))
    circle.legend(loc="lower left", fontsize=8)
    angles = np.linspace(0, 720, 145)
    turns = rotation.from_axis_angle(Z, np.deg2rad(angles))
    curve.plot(angles, kinematics.to_rotation_vector(turns)[:, 2], color="tab:blue", lw=2, label="rotation vector (w ≥ 0)")
    curve.plot(angles, 2 * algebra.log(turns)[:, 3], "--", color="tab:orange", label="2 vec(log q), q as given")
    here = moves(curve.plot([0], [0], "o", color="tab:blue", ms=10, label="at the slider's θ")[0])
    curve.axhline(0, color="0.8", lw=1)
    curve.set(xlabel="angle turned θ (°)", ylabel="z component (rad)", xlim=(-36, 756),  # 0° to 720°, and 5% on each side
              ylim=(-2 * np.pi - 0.3, 2 * np.pi + 0.3), xticks=range(0, 721, 180))
    curve_title = moves(curve.set_title(""))
    curve.legend(loc="lower left", fontsize=8)
    fig.subplots_adjust(**LOG_BRANCH_MARGINS)

    def show(angle_degrees):
        theta = np.deg2rad(angle_degrees)
        q = rotation.from_axis_angle(Z, theta)
        half = np.arctan2(q[3], q[0])  # the signed arc from 1 to q; log q = half · k (for q = −1, log picks the axis i)
        along = np.linspace(0, half, 40)
        arc.set_data(np.cos(along), np.sin(along))
        q_point.set_data([q[0]], [q[3]])
        minus_q_point.set_data([-q[0]], [-q[3]])
        circle_title.set_text(f"q = exp(θ k / 2), θ = {angle_degrees:.0f}°: |log q| = {abs(half):.2f} rad")
        rotvec = kinematics.to_rotation_vector(q)
        here.set_data([angle_degrees], [rotvec[2]])
        curve_title.set_text(f"rotation vector: {round(float(np.degrees(rotvec[2]))) + 0:+d}° about z")  # (+ 0: no "-0")
        return fig

    return show


def _log_branch_controls():
    return {"angle_degrees": slider(250.0, 0.0, 720.0, 5.0, "θ (°)")}


# --- the gyroscope lab -----------------------------------------------------------------------


def draw_gyroscope(step, method, motion, renormalize=True, figure=None):
    """Integrate the gyroscope with one method and one step; compare with the exact attitude.

    Left: where the body's z axis points, seen from above, exact and integrated. Right: the
    attitude error (the angle of the turn from the exact attitude to the integrated one)
    against time, and, unrenormalised, how far |q| is from 1.
    """
    return gyroscope_picture(method, motion, renormalize, figure=figure)(step)


def gyroscope_picture(method, motion, renormalize=True, figure=None):
    """``draw_gyroscope``'s axes, the exact path and the legends for one method and motion, drawn
    once; returns ``show(step)``, which integrates with that step, moves the integrated path,
    its end and the error curves, writes the error's title and returns the figure."""
    key = METHOD_NAMES.get(method, method)
    colour = METHOD_COLOURS[key]
    fig, (top, errors) = panels(figure, (10, 4.4), None, None)
    fine = np.linspace(0, DURATION, 200)
    exact_tip = rotation.rotate(gyroscope_motion(motion)[1](fine), Z)
    top.plot(exact_tip[:, 0], exact_tip[:, 1], "--", color="0.5", lw=2, label="exact")
    tip_path = moves(top.plot([], [], ".-", color=colour, ms=4, label=method)[0])
    top.plot(*exact_tip[-1, :2], "o", color="0.5", ms=9)
    tip_end = moves(top.plot([], [], "o", color=colour, ms=9)[0])
    top.set(xlim=(-1.05, 1.05), ylim=(-1.05, 1.05), aspect="equal", xlabel="x", ylabel="y",
            title="body z axis, seen from above (dots: the end)")
    top.legend(loc="upper right", fontsize=9)
    error_curve = moves(errors.semilogy([], [], color=colour, label="attitude error (rad)")[0])
    if not renormalize:
        length_curve = moves(errors.semilogy([], [], ":", color="k", lw=2, label="| |q| − 1 |, not renormalised")[0])
    errors.set(xlabel="time (s)", ylabel="attitude error (rad)", xlim=(0, DURATION), ylim=ERROR_LIMITS)
    error_title = moves(errors.set_title(""))
    if not renormalize:
        errors.legend(loc="lower right", fontsize=9)  # (the errors run above: the floor is 1e-16)
    fig.suptitle(f"{motion}: the gyroscope integrated in body axes")
    fig.subplots_adjust(**GYROSCOPE_MARGINS)

    def show(step):
        t, path, exact = integrate_motion(motion, key, step, renormalize)
        tip = rotation.rotate(path, Z)
        tip_path.set_data(tip[:, 0], tip[:, 1])
        tip_end.set_data(tip[-1:, 0], tip[-1:, 1])
        error = np.maximum(rotation.angle_between(exact, path), ROUNDING_FLOOR)
        error_curve.set_data(t[1:], error[1:])
        if not renormalize:
            length_curve.set_data(t[1:], np.maximum(np.abs(algebra.norm(path[1:]) - 1), ROUNDING_FLOOR))
        error_title.set_text(f"{method}, step {t[1]:.3f} s\nerror at {DURATION:g} s: {error[-1]:.1e} rad")
        return fig

    return show


def _gyroscope_controls():
    import ipywidgets

    return {
        "step": slider(0.1, 0.02, 0.5, 0.01, "step (s)"),
        "method": ipywidgets.Dropdown(options=list(METHOD_NAMES), value="Euler", description="method"),
        "motion": ipywidgets.Dropdown(options=list(MOTIONS), value="coning", description="motion"),
        "renormalize": ipywidgets.Checkbox(value=True, description="renormalise each step"),
    }


def plot_convergence(steps, errors):
    """Attitude error at the end against the step, log–log, one panel per motion.

    ``errors`` maps ``(motion, method)`` to the errors at ``steps``; the legend gives each
    line's fitted slope (the order), and errors at rounding level are drawn at the floor.
    """
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.4), sharey=True)
    for ax, motion in zip(axes, MOTIONS):
        for method, colour in METHOD_COLOURS.items():
            error = np.asarray(errors[motion, method])
            if np.all(error < 1e-12):
                label = f"{METHOD_LABELS[method]}: rounding (< 1e-12)"
            else:
                label = f"{METHOD_LABELS[method]}: slope {np.polyfit(np.log(steps), np.log(error), 1)[0]:.2f}"
            ax.loglog(steps, np.maximum(error, ROUNDING_FLOOR), "o-", color=colour, label=label)
        ax.set(xlabel="step (s)", title=f"{motion}, error at t = {DURATION:g} s", ylim=(1e-17, 3))
        ax.set_xticks(steps, labels=[f"{step:g}" for step in steps], fontsize=9)
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.legend(loc="lower left", bbox_to_anchor=(0.0, 0.2), fontsize=9)
    axes[0].set_ylabel("attitude error (rad)")
    fig.tight_layout()
    return fig


def plot_norm_drift(t, norms):
    """|q| against time for unrenormalised integrators; ``norms`` maps a method's name to |q| at t.

    Each method keeps its colour from the convergence plot and the demo (Euler red, RK4 green,
    the exponential map blue).
    """
    fig, ax = plt.subplots(figsize=(7, 3.8))
    for label, norm in norms.items():
        ax.plot(t, norm, color=METHOD_COLOURS[METHOD_NAMES.get(label, label)], lw=2, label=label)
    ax.axhline(1, color="0.7", lw=1, ls="--", label="|q| = 1")
    ax.set(xlabel="time (s)", ylabel="|q|", title="the norm, without renormalisation")
    ax.legend(loc="upper left", fontsize=9)
    fig.tight_layout()
    return fig


# --- a sampled gyroscope -----------------------------------------------------------------------

#: What each rule of a sampled gyroscope does with the two samples ω(tₙ), ω(tₙ₊₁) at a step's ends.
SAMPLED_RULES = {
    "start": "exponential map on ω(tₙ)",
    "mean": "exponential map on the mean of the two samples",
    "coning": "the mean + coning correction (h²/12) ω(tₙ) × ω(tₙ₊₁)",
    "rk4": "RK4 on ω interpolated linearly",
}
SAMPLED_COLOURS = {"start": "tab:red", "mean": "tab:blue", "coning": "tab:purple", "rk4": "tab:green"}


def integrate_samples(q0, samples, t, rule):
    """Integrate body-frame gyroscope samples ``samples[n]`` = ω(t[n]), read only at the times t.

    Each step sees the two samples at its ends, nothing between them. ``rule`` is one of
    ``SAMPLED_RULES``: the exponential map on the first sample (``"start"``), on their mean
    (``"mean"``), on the mean plus the two-sample coning correction (``"coning"``), or RK4 on the
    straight line between them (``"rk4"``, the only reading it has at the step's middle).
    Returns the attitudes at every time of t, renormalised.
    """
    samples, t = np.asarray(samples, float), np.asarray(t, float)
    if rule == "rk4":
        def interpolated(s):  # what a sampled gyroscope can say about ω between its samples
            return np.array([np.interp(s, t, samples[:, axis]) for axis in range(3)])

        return kinematics.integrate_signal(q0, interpolated, t, method="rk4", frame="body")
    h = np.diff(t)[:, None]
    first, second = samples[:-1], samples[1:]
    if rule == "start":
        turns = h * first
    elif rule == "mean":
        turns = h * (first + second) / 2
    elif rule == "coning":  # the cross terms ½ a × b of the turns within the step, for a straight-line ω
        turns = h * (first + second) / 2 + h**2 / 12 * np.cross(first, second)
    else:
        raise ValueError(f"rule must be one of {', '.join(map(repr, SAMPLED_RULES))}; got {rule!r}")
    path = [np.asarray(q0, float)]
    for turn in kinematics.from_rotation_vector(turns):
        path.append(algebra.normalize(algebra.multiply(path[-1], turn)))  # body axes: on the right
    return np.stack(path)


def sampled_final_errors(steps, motion="coning", duration=DURATION):
    """The attitude error at ``duration`` of each sampled rule, at each step: ``{rule: errors}``."""
    omega_of_t, exact_of_t = gyroscope_motion(motion)
    errors = {rule: [] for rule in SAMPLED_RULES}
    for step in steps:
        t = np.linspace(0.0, duration, max(1, round(duration / step)) + 1)
        for rule in SAMPLED_RULES:
            path = integrate_samples(exact_of_t(0.0), omega_of_t(t), t, rule)
            errors[rule].append(rotation.angle_between(exact_of_t(duration), path[-1]))
    return {rule: np.array(error) for rule, error in errors.items()}


def plot_sampled_convergence(steps, errors, between=None):
    """Attitude error at the end against the step, log–log, for a gyroscope sampled at the step ends.

    ``errors`` maps each rule of ``SAMPLED_RULES`` to its errors at ``steps``; ``between``, if
    given, is the exponential map that reads ω at the middle of each step, drawn dashed for
    comparison. The legend gives each line's fitted slope (the order).
    """
    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    for rule, error in errors.items():
        slope = np.polyfit(np.log(steps), np.log(error), 1)[0]
        wide = dict(lw=6, ms=11, alpha=0.45) if rule == "coning" else {}  # wide: RK4's line runs on top of it
        ax.loglog(steps, error, "o-", color=SAMPLED_COLOURS[rule], label=f"{SAMPLED_RULES[rule]}: slope {slope:.2f}", **wide)
    if between is not None:
        slope = np.polyfit(np.log(steps), np.log(between), 1)[0]
        ax.loglog(steps, between, "--", color="0.4", label=f"exponential map on ω(tₙ + h/2), not sampled: slope {slope:.2f}")
    ax.set(xlabel="step h (s)", ylabel="attitude error (rad)", title=f"coning, from samples at the step ends: error at t = {DURATION:g} s")
    ax.set_xticks(steps, labels=[f"{step:g}" for step in steps], fontsize=9)
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    return fig


def sampled_convergence_figure():
    """The presenter's figure: the sampled rules on coning, beside the exponential map read between samples."""
    between = []
    for step in LAB_STEPS:
        _, path, exact = integrate_motion("coning", "exponential", step)
        between.append(rotation.angle_between(exact[-1], path[-1]))
    return plot_sampled_convergence(LAB_STEPS, sampled_final_errors(LAB_STEPS), between=np.array(between))


# --- exercises -------------------------------------------------------------------------------

#: Exercise 1: the rotation that cycles x → y → z → x.
CYCLE = np.array([0.5, 0.5, 0.5, 0.5])

#: The library calls that hand a rotation vector (or a logarithm) over: exercise 1 works it out.
ROTATION_VECTOR_SHORTCUTS = {
    "to_rotation_vector": (kinematics.to_rotation_vector,),
    "log": (algebra.log,),
    "to_axis_angle": (rotation.to_axis_angle,),
    "as_rotvec": (),
    "angle_between": (),
    "angular_velocity": (kinematics.angular_velocity,),  # from the identity to q in 1 s: the rotation vector
    "magnitude": (),  # SciPy's Rotation.magnitude: the angle the exercise finds with atan2
    "as_mrp": (),  # SciPy's modified Rodrigues parameters, n̂ tan(θ/4), the short way: the axis and the angle, 4 atan |p|
    "screw_parameters": (dual_quaternion.screw_parameters,),  # of the motion (q, no shift): the unit axis and 2 atan2(|v|, w), flipped
    "twist_angle": (directions.twist_angle,),  # the angle about an axis given: about v/|v| it is θ
    "swing_twist": (directions.swing_twist,),
}

#: The course module's own helpers that compute the answers (the checkers' references):
#: a learner's code that calls them hands the exercise to the course.
COURSE_ANSWERS = {"_rotvec_by", "_rate", "_gyro_step", "_rate_matrix"}


def _course_own(function, slips):
    """The message for an answer that is this module's own function (the reference, not one of
    the ``slips`` a checker names) or calls one of its helpers that compute the answer; else None."""
    return course_own(function, __name__, slips, COURSE_ANSWERS, library_only=False)

#: The cases of exercise 1: the cycle, the identity (|v| = 0, the axis is 0/0), −q (w < 0),
#: a half turn (w = 0) and a small turn whose w and axis all differ.
ROTATION_VECTOR_CASES = [
    ("q = (½, ½, ½, ½)", (CYCLE,)),
    ("the identity (|v| = 0)", (np.array([1.0, 0.0, 0.0, 0.0]),)),
    ("−q = (−½, −½, −½, −½), w < 0", (-CYCLE,)),
    ("a half turn about x (w = 0)", (np.array([0.0, 1.0, 0.0, 0.0]),)),
    ("a 20° turn about (2, −1, 2)/3", (rotation.from_axis_angle(np.array([2.0, -1.0, 2.0]) / 3, np.deg2rad(20)),)),
]


def _rotvec_by(scale, unit_axis=True, short_way=True, angle_of=lambda w, s: 2 * np.arctan2(s, w)):
    """A hand-written rotation vector with one slip: ``scale`` on the angle, the axis not unit, no flip."""
    def rotvec(q):
        q = np.asarray(q, float)
        if short_way and q[0] < 0:
            q = -q
        s = np.linalg.norm(q[1:])
        if s == 0:
            return np.zeros(3)
        axis = q[1:] / s if unit_axis else q[1:]
        return scale * angle_of(q[0], s) * axis
    return rotvec


def _rotvec_flipped_by_sign(q):
    """The flip written q ← sign(w) q: at a half turn, w = 0, np.sign(0) = 0 makes q zero."""
    q = np.sign(np.asarray(q, float)[0]) * np.asarray(q, float)
    s = np.linalg.norm(q[1:])
    return 2 * np.arctan2(s, q[0]) * q[1:] / s if s > 0 else np.zeros(3)


def _rotvec_scalar_last(q):
    """q read as (x, y, z, w), SciPy's default order: 'w' is quatedu's z."""
    return _rotvec_by(1.0)(np.asarray(q, float)[[1, 2, 3, 0]])


def _rotvec_nan_at_identity(q):
    q = np.asarray(q, float)
    q = -q if q[0] < 0 else q
    s = np.linalg.norm(q[1:])
    with np.errstate(invalid="ignore", divide="ignore"):
        return 2 * np.arctan2(s, q[0]) * q[1:] / s


ROTATION_VECTOR_MISTAKES = [
    (lambda q: np.asarray(q, float)[1:], "that is vec(q) = sin(θ/2) n̂: the rotation vector is θ n̂; find θ/2 from w = cos(θ/2) and |v| = sin(θ/2)."),
    (lambda q: 2 * np.asarray(q, float)[1:], "that is 2 vec(q) = 2 sin(θ/2) n̂: the rotation vector is twice the vector part of log q, not of q; the angle comes from atan2(|v|, w)."),
    (_rotvec_by(0.5), "that is vec(log q) = (θ/2) n̂: the rotation vector is twice it, θ n̂."),
    (_rotvec_by(np.degrees(1.0)), "that looks like degrees: a rotation vector's length is the angle in radians."),
    (_rotvec_by(1.0, angle_of=lambda w, s: 1.0), "that is the axis n̂ alone: multiply it by the angle θ."),
    (_rotvec_by(1.0, unit_axis=False), "the axis is v itself, of length sin(θ/2): divide it by |v| to make it a unit vector."),
    (_rotvec_by(1.0, short_way=False), "for −q (w < 0) that is the long way round, by more than 180°: q and −q are the same rotation, "
                                      "and the rotation vector takes the sign with w ≥ 0, the short way (|θ| ≤ π)."),
    (_rotvec_by(-1.0), "that turns the other way: check the sign of the vector part."),
    (_rotvec_flipped_by_sign, "at w = 0 your flip makes q zero: np.sign(0) is 0, so sign(w) q turns a half turn into no turn. "
                              "Flip only where w < 0 (at w = 0 both signs have w ≥ 0 and either is right)."),
    (_rotvec_scalar_last, "that reads q scalar last, (x, y, z, w), as SciPy's default stores it: quatedu's q is (w, x, y, z), "
                          "scalar first, so w = q[0] and v = q[1:]."),
]


def check_rotation_vector_by_hand(function):
    """Exercise 1: ``rotation_vector(q)`` written by hand, 2 atan2(|v|, w) v/|v| with w ≥ 0.

    The code is read before it runs: a function that calls the library's log, rotation
    vector, axis and angle or SciPy's ``as_rotvec`` hands over the logarithm it asks for.
    """
    if function is Ellipsis:
        return None
    if callable(function):
        shortcut = (_course_own(function, [m for m, _ in ROTATION_VECTOR_MISTAKES] + [_rotvec_nan_at_identity])
                    or library_shortcut(function, ROTATION_VECTOR_SHORTCUTS,
                                        "work the logarithm out from w and v = vec(q) with np.arctan2, as the exercise asks."))
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, ROTATION_VECTOR_CASES):
            return say(False, "your function gives the same three numbers for every q: it reads no input. "
                              "The angle comes from w and |v|, the axis from v/|v|.")
        try:
            with np.errstate(all="ignore"):
                at_rest = function(ROTATION_VECTOR_CASES[1][1][0])
            if at_rest is not None and np.isnan(np.asarray(at_rest, dtype=float)).any():
                return say(False, "at the identity your function makes NaN: |v| = 0, so v/|v| is 0/0 there. "
                                  "No turn is the zero vector, whatever the axis: handle |v| = 0.")
        except Exception:  # noqa: BLE001  (the learner's code: check_function reports it with its case)
            pass

        def either_half_turn(q):
            """A half turn (w = 0) has two rotation vectors, ±π n̂: either is right."""
            output = function(q)
            right = kinematics.to_rotation_vector(q)
            got = as_array(output, (3,))
            if np.asarray(q, float)[0] == 0 and got is not None and close(got, -right, False):
                return right
            return output
    else:
        either_half_turn = function
    return check_function(
        either_half_turn,
        kinematics.to_rotation_vector,
        ROTATION_VECTOR_CASES,
        ROTATION_VECTOR_MISTAKES,
        what="your rotation_vector_1",
    )


def _rate_symbols():
    import sympy

    return sympy.symbols("omega_x omega_y omega_z", real=True)


def _rate_matrix(frame, symbols=None):
    """The 4×4 matrix Ω with q̇ = ½ Ω q, for ω in the given frame, from kinematics.derivative."""
    import sympy

    q = sympy.symbols("w x y z", real=True)
    rate = kinematics.derivative(list(q), list(symbols or _rate_symbols()), frame=frame)
    return 2 * sympy.Matrix(list(rate)).jacobian(q)


#: The library calls that hand q̇ (and so Ω) over: exercise 2 expands q (0, ω) itself.
#: ``qe.multiply`` on symbols stays allowed: Hamilton's product is the derivation.
RATE_MATRIX_SHORTCUTS = {
    "derivative": (kinematics.derivative,),
    "_derivative": (kinematics._derivative,),
    "integrate": (kinematics.integrate,),
    "integrate_signal": (kinematics.integrate_signal,),
    "_step": (kinematics._step,),
    "product_matrix_right": (),  # sympy's Quaternion(0, ω).product_matrix_right is Ω itself
    "product_matrix_left": (),  # and its left one the world-frame matrix
}


def _product_matrix(product, symbols=None):
    """The 4×4 matrix of a linear map of q, ``product(q, ω)`` (a product with ω as a pure quaternion), read off with a Jacobian."""
    import sympy

    q = sympy.symbols("w x y z", real=True)
    omega = list(symbols or _rate_symbols())
    return sympy.Matrix([sympy.expand(c) for c in product(list(q), omega)]).jacobian(q)


#: (w, x, y, z) → (x, y, z, w): the scalar-last order of SciPy's default and Eigen's coeffs().
_TO_SCALAR_LAST = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, 0, 0, 0]])


def _body_rate_slips():
    """Exercise 2's slips, each the matrix it gives at ω_x, ω_y, ω_z, with the message that names it.

    The learner's function is run on those symbols, so a slip is recognised by the wrong matrix it makes."""
    import sympy

    body, world = _rate_matrix("body"), _rate_matrix("world")
    last = sympy.Matrix(_TO_SCALAR_LAST)
    star = lambda q: [q[0], -q[1], -q[2], -q[3]]  # noqa: E731
    scalar_last = ("the matrix for q stored scalar last, (x, y, z, w), as SciPy's default and Eigen's coeffs() store it: "
                   "quatedu's q is (w, x, y, z), scalar first, and Ω acts on that column; its first row, the rate of w, "
                   "is (0, −ω_x, −ω_y, −ω_z), because the scalar part of q ω is −v·ω.")
    return [
        (sympy.zeros(4, 4), "that is the zero matrix: q would never move. Each entry of Ω is ± one component of ω, or 0."),
        (world, "that is the world-frame matrix (q̇ = ½ ω q): a gyroscope's body ω multiplies from the right, q̇ = ½ q ω."),
        (body.T, "that is the transpose, −Ω: it turns the body backwards (check the sign of one entry)."),
        (body / 2, "that already holds the ½: give Ω, with q̇ = ½ Ω q."),
        (2 * body, "that is twice Ω: the half angle is already in q̇ = ½ Ω q."),
        (_product_matrix(lambda q, w: algebra.multiply(star(q), [0, *w])),
         "that is the matrix of q* ω, with the conjugate q* where q belongs. ω = 2 q* q̇ gives ω from q̇; solved for q̇ "
         "(multiply both sides by q on the left: q q* = 1) it is q̇ = ½ q ω, and Ω multiplies q itself, (w, x, y, z)."),
        (_product_matrix(lambda q, w: algebra.multiply([0, *w], star(q))),
         "that is the matrix of ω q*: two slips, the conjugate q* where q belongs and ω on the left (world axes). "
         "ω = 2 q* q̇ solved for q̇ is q̇ = ½ q ω: q itself, with a body ω on the right."),
        (_product_matrix(lambda q, w: algebra.conjugate(algebra.multiply(q, [0, *w]))),
         "that is the matrix of (q ω)*, the conjugate of the product, which is ω* q* = −ω q*: q̇ is ½ q ω itself, not its conjugate."),
        (_product_matrix(lambda q, w: algebra.multiply(q, [*w, 0])),
         "that is q times (ω_x, ω_y, ω_z, 0): ω written as a pure quaternion scalar last and read scalar first, so ω_x became its "
         "scalar part (the diagonal). In (w, x, y, z) order the pure quaternion of ω is (0, ω_x, ω_y, ω_z)."),
        (last * body * last.T, f"that is {scalar_last}"),
        (last * world * last.T, f"that is the world-frame matrix (ω on the left), and {scalar_last}"),
        (last * body, "its rows are in scalar-last order, (ẋ, ẏ, ż, ẇ), and its columns scalar first, (w, x, y, z): order both "
                      "scalar first, as quatedu's q is. The first row, the rate of w, is (0, −ω_x, −ω_y, −ω_z)."),
        (body * last.T, "its columns are in scalar-last order, (x, y, z, w), and its rows scalar first, (ẇ, ẋ, ẏ, ż): order both "
                        "scalar first, as quatedu's q is. The first column, what w contributes, is (0, ω_x, ω_y, ω_z)."),
    ]


def _as_matrix(output, symbols):
    """The learner's output as a sympy Matrix, its symbols named like ``symbols`` read as them."""
    import sympy

    if isinstance(output, np.ndarray):
        output = output.tolist()
    matrix = sympy.Matrix(output) if isinstance(output, (list, tuple)) else output
    if isinstance(matrix, sympy.MatrixBase):  # the same names without real=True are welcome
        by_name = {str(s): s for s in symbols}
        matrix = matrix.subs({s: by_name[str(s)] for s in matrix.free_symbols if str(s) in by_name})
    return matrix


def check_body_rate_matrix(function):
    """Exercise 2 (derive): ``omega_matrix_2(omega_x, omega_y, omega_z)``, the 4×4 matrix Ω(ω)
    with q̇ = ½ Ω(ω) q for ω in body axes (a gyroscope's), as a sympy Matrix.

    Only the function is taken, never a value: its code is read first, and one that reads
    ``kinematics.derivative`` (which hands q̇ over, a Jacobian away from Ω), the integrators, or the
    course module's reference is refused. It is called with the exercise's symbols and with
    fresh ones, so a matrix made elsewhere and handed back is refused too.
    """
    import sympy

    if function is Ellipsis:
        return None
    if not callable(function) or isinstance(function, sympy.Basic):
        return say(False, "give the function omega_matrix_2 itself, not its value: the check calls it with ω_x, ω_y, ω_z and with other "
                          "symbols, and reads its code; a matrix, however it was made, could be `kinematics.derivative`'s answer pasted in.")
    own = _course_own(function, ())
    if own:
        return say(False, own)
    used = calls(function, RATE_MATRIX_SHORTCUTS, library_only=True)
    if used & {"product_matrix_right", "product_matrix_left"}:
        return say(False, f"your function calls sympy's Quaternion.{', '.join(sorted(used & {'product_matrix_right', 'product_matrix_left'}))}, "
                          "the matrix of a product, which hands Ω over: Ω is the matrix of multiplying by (0, ω), and finding it is "
                          "the exercise. Expand q (0, ω) yourself and read off the coefficients of w, x, y, z.")
    if used:
        return say(False, f"your function calls qe.kinematics.{', '.join(sorted(used))}, which computes q̇ for you: "
                          "Ω is a Jacobian away from it, and finding q̇ is the exercise. Expand q (0, ω) yourself "
                          "(with qe.multiply on the symbols w, x, y, z if you like) and read off the coefficients.")
    symbols = _rate_symbols()
    fresh = sympy.symbols("u_1 u_2 u_3", real=True)
    try:
        output = function(*symbols)
        if output is None or output is Ellipsis:
            return None  # its body is still the stub
        answer = _as_matrix(output, symbols)
        other = _as_matrix(function(*fresh), fresh)
    except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
        return say(False, f"your function raised {type(error).__name__}: {error}")
    if not isinstance(answer, sympy.MatrixBase):
        return say(False, f"give a 4×4 sp.Matrix (or a list of four rows) in ω_x, ω_y, ω_z; got {output!r}")
    if answer.shape == (3, 3):
        return say(False, "that is 3×3, like the cross-product matrix [ω]× that acts on 3-D vectors; "
                          "Ω acts on the four numbers (w, x, y, z) of q.")
    if answer.shape in ((4, 1), (1, 4)):
        return say(False, "that is a column of four numbers, like q̇ or q (0, ω) itself: Ω is the 4×4 matrix that gives it when it "
                          "multiplies (w, x, y, z). Read off the coefficients of w, x, y, z (sp.Matrix.jacobian does).")
    names = {str(s) for s in symbols}
    if {str(s) for s in getattr(other, "free_symbols", ())} & names:
        return say(False, "your function returns a matrix in ω_x, ω_y, ω_z whatever it is given: called with other symbols it still "
                          "gives that one. Build Ω from its own arguments, not from symbols made elsewhere.")
    if answer.shape == (4, 4) and not answer.free_symbols & set(symbols) and answer != sympy.zeros(4, 4):
        return say(False, "your matrix holds none of ω_x, ω_y, ω_z: it reads no input, and q̇ = ½ Ω q must grow with the rate. "
                          "Each entry of Ω is ± one component of ω, or 0.")
    body = _rate_matrix("body")
    if answer.shape == (4, 4) and sympy.simplify(answer - body) == sympy.zeros(4, 4) and not (
            isinstance(other, sympy.MatrixBase) and other.shape == (4, 4)
            and sympy.simplify(other - _rate_matrix("body", fresh)) == sympy.zeros(4, 4)):
        return say(False, "your function gives Ω for ω_x, ω_y, ω_z only: called with other symbols (u_1, u_2, u_3) it does not give Ω(u). "
                          "Build Ω from the function's own arguments.")
    outside = made_outside(function)
    if outside:
        return say(False, f"your function reads {outside} made before it was called, and substitutes its arguments into it: the matrix "
                          "was built where the check cannot read how (by kinematics.derivative, say). Build Ω inside the function, "
                          "from its arguments: expand q (0, ω) (with qe.multiply on the symbols w, x, y, z if you like).")
    missing = set(symbols) - answer.free_symbols
    if answer.shape == (4, 4) and answer.free_symbols & set(symbols) and missing:
        return say(False, f"your matrix has no {', '.join(sorted(str(s).replace('omega', 'ω') for s in missing))}: every row of Ω holds all three components "
                          "of ω, each entry ± one of them, or 0.")
    return check_expression(
        answer,
        body,
        symbols,
        _body_rate_slips(),
        what="your Ω",
    )


#: The choices of the prediction exercise.
RK4_NORM_CHOICES = {
    "a": "|q| grows above 1, as with Euler",
    "b": "|q| shrinks below 1",
    "c": "|q| stays exactly 1",
}


def check_rk4_norm_prediction(answer):
    """Predict: unrenormalised RK4 at constant ω, many steps: where does |q| go?"""
    return check_choice(
        answer,
        "b",
        RK4_NORM_CHOICES,
        "For constant ω an RK4 step multiplies q by the Taylor polynomial of degree 4 of exp(a ω̂), a = |ω|h/2; "
        "its squared length is 1 − a⁶/72 + a⁸/576, just below 1: the norm decays, far more slowly than Euler's grows.",
    )


def buggy_gyro_step(q, omega_body, dt):
    """One step of a strapdown integrator, as often written: two bugs (see the exercise)."""
    rotvec = np.asarray(omega_body, float) * dt
    angle = np.linalg.norm(rotvec)
    axis = rotvec / angle if angle > 0 else np.array([1.0, 0.0, 0.0])
    turn = np.concatenate([[np.cos(angle)], np.sin(angle) * axis])
    return algebra.multiply(turn, q)


def _gyro_step(q, omega_body, dt, angle_factor=0.5, body=True):
    turn = kinematics.from_rotation_vector(np.asarray(omega_body, float) * dt * 2 * angle_factor)
    return algebra.multiply(q, turn) if body else algebra.multiply(turn, q)


#: The cases that expose the bugs: from the identity, the frame cannot show; pitched up, it does.
GYRO_STEP_CASES = [
    ("a quarter turn about z in 1 s from the identity", (IDENTITY, [0.0, 0.0, np.pi / 2], 1.0)),
    ("a roll at 1 rad/s for 0.5 s with the nose straight up", (from_euler([0, -90, 0], "ZYX", degrees=True), [1.0, 0.0, 0.0], 0.5)),
    ("at rest for 0.1 s", (from_euler([0, -90, 0], "ZYX", degrees=True), [0.0, 0.0, 0.0], 0.1)),
]


#: The library's integrators, which the debug exercise asks the learner to do without.
LIBRARY_INTEGRATORS = {"integrate", "integrate_signal"}


def _turned_backwards(q, omega, dt):
    return _gyro_step(q, -np.asarray(omega, float), dt)


def _in_degrees(q, omega, dt):
    return _gyro_step(q, np.degrees(np.asarray(omega, float)), dt)


def _axis_not_unit(q, omega, dt):
    """The repair with ``axis = rotvec``: the axis keeps its length |ω| dt, so the turn is not unit."""
    rotvec = np.asarray(omega, float) * dt
    angle = np.linalg.norm(rotvec)
    turn = np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * rotvec])
    return algebra.multiply(q, turn)


def _euler_step(q, omega, dt):
    return np.asarray(q, float) + dt / 2 * algebra.multiply(q, [0.0, *np.asarray(omega, float)])


#: The slips of the debug exercise, each with its message.
GYRO_STEP_MISTAKES = [
    (lambda q, omega, dt: q, "the attitude does not move: the step must turn q by the reading ω dt."),
    (lambda q, omega, dt: _gyro_step(q, omega, dt, angle_factor=1.0), "the turn uses the whole angle θ = |ω| dt where a quaternion holds θ/2; then check which side the turn multiplies on."),
    (lambda q, omega, dt: _gyro_step(q, omega, dt, angle_factor=0.25), "the half is taken twice: from_rotation_vector(ω dt) already halves the angle."),
    (lambda q, omega, dt: _gyro_step(q, omega, dt, body=False), "the wrong frame: multiply(turn, q) turns about world axes, and a gyroscope reads body axes. Which side does a body-axes turn go on?"),
    (_turned_backwards, "it turns the other way, by −ω dt: check the sign of the turn's vector part (a conjugate too many?)."),
    (_in_degrees, "that looks like degrees: the gyroscope reads rad/s, and cos and sin take radians."),
    (_axis_not_unit, "the turn is not a unit quaternion: its axis must be the unit vector ω/|ω|, not ω dt itself."),
    (_euler_step, "that is an Euler step, q + (dt/2) q ω: first order, and off the unit sphere. The exercise repairs the exact turn for a constant reading."),
    (lambda q, omega, dt: algebra.normalize(_euler_step(q, omega, dt)), "that is an Euler step, renormalised: first order in dt. The exercise repairs the exact turn for a constant reading."),
]
GYRO_STEP_SLIPS = [slip for slip, _ in GYRO_STEP_MISTAKES]


def check_gyro_step(function):
    """Debug: repair ``buggy_gyro_step``, one body-frame step of the exponential integrator.

    The learner's code is read before it runs: a step that calls ``qe.kinematics.integrate``
    or ``integrate_signal``, the step the exercise asks for, is not a repair.
    """
    if callable(function):
        own = _course_own(function, [buggy_gyro_step, *GYRO_STEP_SLIPS])
        if own:
            return say(False, own)
    # read with exercise.calls, never run: an alias, a partial, a default, a helper of the learner's own
    used = calls(function, {name: getattr(kinematics, name) for name in LIBRARY_INTEGRATORS}) if callable(function) else set()
    if used:
        return say(False, f"gyro_step calls qe.kinematics.{', '.join(sorted(used))}, the step this exercise asks you to write: "
                          "repair gyro_step itself (the turn's angle, and the side it multiplies on).")
    if callable(function):
        resting = GYRO_STEP_CASES[2][1]
        try:
            output = function(*resting)
            at_rest = output is not None and np.isnan(np.asarray(output, dtype=float)).any()
        except Exception as error:  # noqa: BLE001  (the learner's code: check_function reports the rest)
            at_rest = "nan" in str(error).lower()  # a NaN quaternion, refused by quatedu further on
        if at_rest:
            return say(False, "at rest (ω = 0) your step makes NaN: the axis ω/|ω| is 0/0 there. "
                              "No reading is no turn, whatever the axis: handle the angle 0.")
    return check_function(
        function,
        lambda q, omega, dt: kinematics.integrate(q, omega, dt, frame="body"),
        GYRO_STEP_CASES,
        GYRO_STEP_MISTAKES,
        as_rotation=True,
        what="gyro_step",
    )


#: Exercise 5: two attitudes 0.1 s apart.
TWO_ATTITUDES_DT = 0.1


#: The attitudes of exercise 5, written out as numbers so that no line shows the rate that links them.
_TWO_ATTITUDES = (
    [0.9515485246437885, 0.03813457647485015, 0.189307857412, 0.2392983377447303],
    [0.9392924452616145, 0.06895129329326223, 0.18239103691991873, 0.2823277015790697],
)


def two_attitudes():
    """(q0, q1): an attitude, and the attitude 0.1 s later, turned at a constant body rate."""
    return tuple(np.array(q) for q in _TWO_ATTITUDES)


#: The library call exercise 5 asks the learner to write.
BODY_RATE_SHORTCUTS = {"angular_velocity": (kinematics.angular_velocity,)}

_NOSE_UP = from_euler([0, -90, 0], "ZYX", degrees=True)

#: The cases of exercise 5: the two attitudes, a turn from the identity (where no frame shows),
#: a roll with the nose straight up (where it does), no turn at all, and q1 stored as −q1.
BODY_RATE_CASES = [
    ("the two attitudes, 0.1 s apart", (*two_attitudes(), TWO_ATTITUDES_DT)),
    ("a quarter turn about z in 1 s from the identity", (IDENTITY, rotation.from_axis_angle(Z, np.pi / 2), 1.0)),
    ("a roll of 0.5 rad in 0.5 s with the nose straight up",
     (_NOSE_UP, algebra.multiply(_NOSE_UP, kinematics.from_rotation_vector([0.5, 0.0, 0.0])), 0.5)),
    ("no turn at all: q1 = q0", (_NOSE_UP, _NOSE_UP, 0.1)),
    ("the same two attitudes with q1 stored as −q1 (q0·q1 < 0)", (two_attitudes()[0], -two_attitudes()[1], TWO_ATTITUDES_DT)),
]


def _rate(q0, q1, dt, world=False, scale=1.0, canonical=True):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    step = algebra.multiply(q1, algebra.conjugate(q0)) if world else algebra.multiply(algebra.conjugate(q0), q1)
    if canonical:
        return scale * kinematics.to_rotation_vector(step) / dt
    s = np.linalg.norm(step[1:])  # no flip to w ≥ 0: the long way when w < 0
    return scale * (2 * np.arctan2(s, step[0]) * step[1:] / s if s > 0 else np.zeros(3)) / dt


BODY_RATE_MISTAKES = [
    (lambda q0, q1, dt: np.zeros(3), "that is no turn at all: q0 and q1 differ, so the body turned."),
    (lambda q0, q1, dt: _rate(q0, q1, dt, world=True),
     "that is ω in world axes, from q1 q0*: a gyroscope reads body axes, where the turn from q0 to q1 comes after q0, on the right: q0* q1."),
    (lambda q0, q1, dt: -_rate(q0, q1, dt), "that is −ω, the turn from q1 back to q0 (q1* q0): the step is q0* q1."),
    (lambda q0, q1, dt: -_rate(q0, q1, dt, world=True), "that is −ω in world axes, from q0 q1*: the body step is q0* q1."),
    (lambda q0, q1, dt: kinematics.to_rotation_vector(q1) / dt, "that is the turn from the identity to q1, not from q0 to q1."),
    (lambda q0, q1, dt: _rate(q0, q1, dt, scale=np.degrees(1.0)), "that looks like degrees per second: the API and the exercise use rad/s."),
    (lambda q0, q1, dt: _rate(q0, q1, dt, scale=0.5), "that is half the rate: vec(log) of a turn is half its rotation vector."),
    (lambda q0, q1, dt: _rate(q0, q1, dt) * dt, "that is the rotation vector of the step; divide it by dt for a rate."),
    (lambda q0, q1, dt: _rate(q0, q1, dt, canonical=False),
     "with q1 stored as −q1 that is the long way round, by more than 180°: q1 and −q1 are the same attitude, "
     "so take the step with w ≥ 0 (qe.to_rotation_vector does), the short way."),
    (lambda q0, q1, dt: 2 * algebra.multiply(algebra.conjugate(q0), (np.asarray(q1, float) - q0) / dt)[1:],
     "that is 2 q0* (q1 − q0)/dt, ω = 2 q* q̇ with q̇ as a difference quotient: first order in dt. "
     "The rate is constant, so the step q0* q1 is exactly a turn by ω dt: use the turn's rotation vector, not its vector part."),
]


def check_body_rate_from_two_attitudes(function):
    """Exercise 5: ``body_rate(q0, q1, dt)``, the constant body-frame rate (rad/s) that takes q0 to q1.

    The code is read before it runs: ``angular_velocity``, the library call the exercise
    asks the learner to write, is refused; ``to_rotation_vector`` (exercise 1) may be used.
    """
    if function is Ellipsis:
        return None
    if callable(function):
        shortcut = _course_own(function, [m for m, _ in BODY_RATE_MISTAKES]) or library_shortcut(function, BODY_RATE_SHORTCUTS,
                                    "that is the call this exercise asks you to write: find the step from q0 to q1 in body axes, then its rotation vector.")
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, BODY_RATE_CASES):
            return say(False, "your function gives the same ω for every pair of attitudes: it reads no input "
                              "(a number copied from a solution fits one pair only).")
    return check_function(
        function,
        lambda q0, q1, dt: kinematics.angular_velocity(q0, q1, dt, frame="body"),
        BODY_RATE_CASES,
        BODY_RATE_MISTAKES,
        what="body_rate",
    )


DEMOS = {
    "log_branch": Demo(draw_log_branch, _log_branch_controls, log_branch_picture, moving=("angle_degrees",)),
    "gyroscope": Demo(draw_gyroscope, _gyroscope_controls, gyroscope_picture, moving=("step",)),
}


def log_branch_demo():
    """A turn about z from 0° to 720°: q on its circle, and the branch of its rotation vector."""
    return DEMOS["log_branch"].widget()


def gyroscope_demo():
    """The gyroscope lab: pick the step, the method, the motion, and whether to renormalise."""
    return DEMOS["gyroscope"].widget()
