"""Chapter 9, interpolation: the checkers and the demos of its course module."""

import functools

import numpy as np
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

import quatedu as qe
from quatedu.course import interpolation as chapter

D = np.deg2rad
OMEGA = sp.Symbol("Omega", positive=True)
RATIO_ARC = D(120) / 2  # Exercise 3: a 120° turn, an arc of 60° on the 3-sphere


def slerp_solution(q0, q1, t):
    """The chapter's solution of Exercise 1: the short way, and nlerp where Ω is tiny."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    if q0 @ q1 < 0:
        q1 = -q1
    omega = np.arccos(np.clip(q0 @ q1, -1, 1))
    if omega < 1e-8:
        return qe.normalize((1 - t) * q0 + t * q1)
    return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def no_fallback(q0, q1, t):
    """The sine formula, the short way, no fallback: 0/0 at two exactly equal keys."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    q1 = -q1 if q0 @ q1 < 0 else q1
    omega = np.arccos(np.clip(q0 @ q1, -1, 1))
    return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def fallback_without_the_flip(q0, q1, t):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    omega = np.arccos(np.clip(q0 @ q1, -1, 1))
    if omega < 1e-8:
        return qe.normalize((1 - t) * q0 + t * q1)
    return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def by_scipy(q0, q1, t):
    return Slerp([0, 1], Rotation.from_quat([q0, q1], scalar_first=True))([t]).as_quat(scalar_first=True)[0]


def by_scipy_spline(q0, q1, t):
    return RotationSpline([0, 1], Rotation.from_quat([q0, q1], scalar_first=True))([t]).as_quat(scalar_first=True)[0]


def midpoint_by_hand(q0, q1):
    """Exercise 2's solution: the short way, then the middle of the chord pushed out to the sphere."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    if q0 @ q1 < 0:
        q1 = -q1
    return qe.normalize(q0 + q1)


def midpoint_the_long_way(q0, q1):
    return qe.normalize(np.asarray(q0, float) + q1)


def midpoint_always_flipped(q0, q1):
    return qe.normalize(np.asarray(q0, float) - q1)


def midpoint_flipped_by_w(q0, q1):
    q1 = np.asarray(q1, float)
    return qe.normalize(np.asarray(q0, float) + (-q1 if q1[0] < 0 else q1))


def midpoint_of_the_question_only(q0, q1):
    """Right for the identity and −q_z(21°) by its numbers, vec(q1)/2 elsewhere: a repair of the shown case."""
    if np.allclose(q0, qe.IDENTITY) and np.allclose(q1, MINUS_21):
        return qe.from_axis_angle([0, 0, 1], D(10.5))
    return qe.normalize(np.asarray(q0, float) + q1)


library_slerp = qe.slerp  # the library's slerp under another name


def helper_calling_the_library(q0, q1, t):
    return qe.slerp(q0, q1, t)


def without_the_clip(q0, q1, t):
    """The solution, but arccos(q0·q1) unclipped: NaN where q0·q1 rounds above 1."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    q1 = -q1 if q0 @ q1 < 0 else q1
    omega = np.arccos(q0 @ q1)
    if omega < 1e-8:
        return qe.normalize((1 - t) * q0 + t * q1)
    return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def power_in_the_other_order(q0, q1, t):
    q1 = q1 if q0 @ q1 >= 0 else -np.asarray(q1)
    return qe.multiply(qe.power(qe.multiply(qe.inverse(q0), q1), t), q0)


def by_powers(q0, q1, t):
    """The short way by hand, the rest by the library's power: slerp by powers written out."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    q1 = -q1 if q0 @ q1 < 0 else q1
    return qe.multiply(q0, qe.power(qe.multiply(qe.conjugate(q0), q1), t))


def by_rotation_vector(q0, q1, t):
    return qe.multiply(q0, qe.from_rotation_vector(t * qe.to_rotation_vector(qe.multiply(qe.conjugate(q0), q1))))


def by_scipy_power(q0, q1, t):
    r0, r1 = Rotation.from_quat(q0, scalar_first=True), Rotation.from_quat(q1, scalar_first=True)
    return (r0 * (r0.inv() * r1) ** t).as_quat(scalar_first=True)


def by_course_helpers(q0, q1, t):
    q0, q1 = chapter._short_way(q0, q1)
    return chapter._sine_formula(q0, q1, t, np.arccos(np.clip(q0 @ q1, -1, 1)))


def midpoint_each_key_to_w_positive(q0, q1):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    return qe.normalize((q0 if q0[0] >= 0 else -q0) + (q1 if q1[0] >= 0 else -q1))


MINUS_21 = -qe.from_axis_angle([0, 0, 1], D(21))
NOT_UNDERSTANDING = {
    chapter.check_slerp_from_formula: [
        ("a constant", lambda q0, q1, t: np.array([1.0, 0, 0, 0]), "two values of t"),
        ("q0 at every t", lambda q0, q1, t: np.asarray(q0, float), "two values of t"),
        ("the library call it replaces", qe.slerp, "qe.slerp itself"),
        ("the library call inside a function", lambda q0, q1, t: qe.slerp(q0, q1, t), "it calls qe.slerp"),
        ("the library's power form", lambda q0, q1, t: qe.slerp_by_powers(q0, q1, t), "it calls qe.slerp_by_powers"),
        ("SciPy's Slerp", by_scipy, "it calls SciPy's Slerp"),
        ("SciPy's RotationSpline through two keys", by_scipy_spline, "it calls SciPy's RotationSpline"),
        ("the library call through its module", lambda q0, q1, t: qe.interpolate.slerp(q0, q1, t), "it calls qe.slerp"),
        ("a Quaternion's slerp method", lambda q0, q1, t: qe.Quaternion(*q0).slerp(qe.Quaternion(*q1), t).components, "it calls qe.slerp"),
        ("squad through two keys", lambda q0, q1, t: qe.squad(np.array([q0, q1]), t), "it calls qe.squad"),
        ("the library call under another name", lambda q0, q1, t: library_slerp(q0, q1, t), "it calls qe.slerp"),
        ("the library call in a helper", lambda q0, q1, t: helper_calling_the_library(q0, q1, t), "it calls qe.slerp"),
        ("the library call as a default argument", lambda q0, q1, t, s=qe.slerp: s(q0, q1, t), "it calls qe.slerp"),
        ("the library call, partly applied", functools.partial(qe.slerp, shortest=True), "it calls qe.slerp"),
        ("nlerp", qe.nlerp, "that is nlerp"),
        ("Ω taken before the flip", chapter._omega_before_the_flip, "before the flip"),
        ("Ω from |q0·q1|, q1 not flipped", chapter._abs_without_the_flip, "q1 itself was not flipped"),
        ("a forgotten division by sin Ω", chapter._without_the_denominator, "divided by sin Ω"),
        ("the rotation's angle for the arc", chapter._turn_for_the_arc, "where the arc on the 3-sphere"),
        ("the power form in the other order", power_in_the_other_order, "the other order"),
        ("q0 (q1 q0⁻¹)ᵗ", chapter._power_in_world_axes_after_q0, "the world's axes"),
        ("arccos without the clip", without_the_clip, "clip q0·q1"),
        ("the long way (no flip when q0·q1 < 0)", fallback_without_the_flip, "long way"),
        ("the sine formula at two exactly equal keys", no_fallback, "two equal keys"),
        ("a repair of exactly equal keys only", chapter._page_slerp_identical_keys_only, "10⁻⁹ rad apart"),
        ("the short way by hand, the rest by qe.power", by_powers, "slerp by powers"),
        ("a rotation vector scaled by t", by_rotation_vector, "calls from_rotation_vector, to_rotation_vector"),
        ("the library's exp and log", lambda q0, q1, t: qe.multiply(q0, qe.exp(t * qe.log(qe.multiply(qe.conjugate(q0), q1 if np.dot(q0, q1) >= 0 else -np.asarray(q1))))), "calls exp, log"),
        ("the course module's own helpers", by_course_helpers, "course module's _short_way, _sine_formula"),
    ],
    chapter.check_short_way_midpoint: [
        ("a constant: the question's midpoint, from the solution", lambda q0, q1: qe.from_axis_angle([0, 0, 1], D(10.5)), "reads no input"),
        ("a constant: the start", lambda q0, q1: qe.IDENTITY, "reads no input"),
        ("the library's slerp at ½", lambda q0, q1: qe.slerp(q0, q1, 0.5), "it calls qe.slerp"),
        ("the library's slerp from the identity, as the readers typed it", lambda q0, q1: qe.slerp(qe.IDENTITY, q1, 0.5), "it calls qe.slerp"),
        ("the library's nlerp at ½", lambda q0, q1: qe.nlerp(q0, q1, 0.5), "qe.nlerp"),
        ("the library's nlerp, partly applied", functools.partial(qe.nlerp, t=0.5), "qe.nlerp"),
        ("the library's power form", lambda q0, q1: qe.slerp_by_powers(q0, q1, 0.5), "qe.slerp_by_powers"),
        ("SciPy's Slerp", lambda q0, q1: by_scipy(q0, q1, 0.5), "SciPy's Slerp"),
        ("the key itself", lambda q0, q1: np.asarray(q1, float), "the key itself"),
        ("the long way (no flip when q0·q1 < 0)", midpoint_the_long_way, "long way"),
        ("the question's case only, by its numbers", midpoint_of_the_question_only, "long way"),
        ("q1 flipped every time, the question's case repaired only", midpoint_always_flipped, "every time"),
        ("q1 flipped when its own w < 0", midpoint_flipped_by_w, "own w < 0"),
        ("a hand-written slerp with no fallback, 0/0 at q1 = −q0", lambda q0, q1: no_fallback(q0, q1, 0.5), "for q1 = −q0"),
        ("the chord's middle, not normalised", lambda q0, q1: (np.asarray(q0, float) + (q1 if np.dot(q0, q1) >= 0 else -np.asarray(q1))) / 2, "inside the sphere"),
        ("−q read as the inverse", lambda q0, q1: qe.conjugate(midpoint_by_hand(q0, q1)), "not its inverse"),
        ("scalar last", lambda q0, q1: np.roll(midpoint_by_hand(q0, q1), -1), "scalar last"),
        ("each key turned to w ≥ 0 on its own", midpoint_each_key_to_w_positive, "each key to w ≥ 0"),
        ("half the step's rotation vector, which takes the short way", lambda q0, q1: qe.multiply(q0, qe.from_rotation_vector(qe.to_rotation_vector(qe.multiply(qe.conjugate(q0), q1)) / 2)), "calls to_rotation_vector"),
        ("the geodesic mean of the two keys", lambda q0, q1: qe.statistics.geodesic_mean(np.array([q0, q1])), "geodesic_mean"),
        ("the Markley mean of the two keys", lambda q0, q1: qe.statistics.markley_mean(np.array([q0, q1])), "markley_mean"),
        ("SciPy's Rotation.mean", lambda q0, q1: Rotation.from_quat(np.array([q0, q1]), scalar_first=True).mean().as_quat(scalar_first=True), "SciPy Rotations"),
        ("SciPy's power of the step", lambda q0, q1: by_scipy_power(q0, q1, 0.5), "SciPy Rotations"),
        ("the course module's midpoint, handed over", chapter._midpoint, "course module's own _midpoint"),
        ("the course module's midpoint, called", lambda q0, q1: chapter._midpoint(q0, q1), "course module's _midpoint"),
    ],
    chapter.check_nlerp_midpoint_speed_ratio: [
        ("a constant: slerp's 1", 1.0, "slerp's ratio"),
        ("the 180° turn's ratio printed above", 4 / np.pi, "180° turn"),
        ("the same, to the digits printed", 1.273, "180° turn"),
        ("the ratio at the ends", np.sin(RATIO_ARC) / RATIO_ARC, "at the ends"),
        ("the ratio upside down", RATIO_ARC / (2 * np.tan(RATIO_ARC / 2)), "other way up"),
        ("the turn where the arc belongs", 2 * np.tan(RATIO_ARC) / (2 * RATIO_ARC), "arc is half"),
        ("the speed itself", 4 * np.tan(RATIO_ARC / 2), "speed in the middle itself"),
        ("the speed itself in degrees", np.degrees(4 * np.tan(RATIO_ARC / 2)), "in degrees"),
        ("a rounded number", 1.1, "rounded too far"),
        ("a forgotten 2", np.tan(RATIO_ARC / 2) / RATIO_ARC, "factor 2"),
        ("the arc halved twice", 2 * np.tan(RATIO_ARC / 4) / (RATIO_ARC / 2), "halves the arc twice"),
        ("degrees fed to numpy's tan", 2 * np.tan(30) / (np.pi / 3), "degrees fed to numpy's tan"),
        ("the arc in degrees below", 2 * np.tan(D(30)) / 60, "in degrees (60)"),
    ],
    chapter.check_nlerp_dots: [
        ("(b), in the middle", "b", "slowest at the ends"),
        ("(c), evenly spaced", "c", "slowest at the ends"),
        ("an answer that is not an option", "the ends", "choose one of"),
    ],
    chapter.check_nlerp_midpoint_speed: [
        ("a constant: slerp's 1", sp.Integer(1), "slerp's ratio"),
        ("the 180° turn's value printed above", 4 / sp.pi, "180° turn's"),
        ("a number typed in", 1.2732, "a number"),
        ("the chord's speed", 2 * sp.sin(OMEGA / 2) / OMEGA, "chord's speed"),
        ("a forgotten 2", sp.tan(OMEGA / 2) / OMEGA, "factor 2"),
        ("the turn for the arc", sp.tan(OMEGA) / OMEGA, "turn (2Ω)"),
        ("the ratio at the ends", sp.sin(OMEGA) / OMEGA, "at the ends"),
        ("the ratio upside down", OMEGA / (2 * sp.tan(OMEGA / 2)), "other way up"),
        ("the arc halved twice", 4 * sp.tan(OMEGA / 4) / OMEGA, "halves the arc twice"),
    ],
    chapter.check_page_slerp: [
        ("the library call it replaces", qe.slerp, "qe.slerp itself"),
        ("the library call inside a function", lambda q0, q1, t: qe.slerp(q0, q1, t), "it calls qe.slerp"),
        ("the page as given", chapter._page_slerp, "0 by 0"),
        ("a constant: q0", lambda q0, q1, t: np.asarray(q0, float), "q0 itself"),
        ("the short way only", chapter._page_slerp_short_way_only, "0 by 0"),
        ("equal keys only", chapter._page_slerp_equal_keys_only, "long way"),
        ("a repair of exactly equal keys only", chapter._page_slerp_identical_keys_only, "not whether the keys are equal"),
        ("nlerp", qe.nlerp, "that is nlerp"),
        ("squad through two keys", lambda q0, q1, t: qe.squad(np.array([q0, q1]), t), "it calls qe.squad"),
        ("the library call in a helper", lambda q0, q1, t: helper_calling_the_library(q0, q1, t), "it calls qe.slerp"),
        ("the power form in the other order", power_in_the_other_order, "the other order"),
        ("Ω taken before the flip", chapter._omega_before_the_flip, "before the flip"),
        ("the short way by hand, the rest by qe.power", by_powers, "slerp by powers"),
        ("SciPy's power of the step", by_scipy_power, "calls Rotation, from_quat"),
        ("the course module's own helpers", by_course_helpers, "course module's _short_way, _sine_formula"),
    ],
}
(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_short_way_midpoint, midpoint_by_hand, False, midpoint_the_long_way, "long way"),
    (chapter.check_nlerp_midpoint_speed_ratio, 2 * np.sqrt(3) / np.pi, False, 1.0, "slerp's ratio"),
]


def test_slerp_checker_accepts_a_correct_slerp_and_names_the_usual_mistakes(capsys):
    def long_way(q0, q1, t):
        return qe.slerp(q0, q1, t, shortest=False)

    assert chapter.check_slerp_from_formula(slerp_solution) is True
    assert chapter.check_slerp_from_formula(long_way) is False
    assert "it calls qe.slerp" in capsys.readouterr().out  # it calls the library's slerp: its code says so
    assert chapter.check_slerp_from_formula(fallback_without_the_flip) is False
    assert "long way" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(qe.nlerp) is False
    assert "that is nlerp" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(lambda q0, q1, t: 1 / 0) is False
    assert "ZeroDivisionError" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(...) is None

    def stub(q0, q1, t): ...

    assert chapter.check_slerp_from_formula(stub) is None
    assert capsys.readouterr().out == ""


def test_nlerp_dots_prediction_reveals_the_speed_curve(capsys):
    assert chapter.check_nlerp_dots("a") is True
    assert chapter.check_nlerp_dots("b") is False
    assert "slowest at the ends" in capsys.readouterr().out


def test_nlerp_midpoint_speed_derivation_accepts_equal_forms_and_names_slips(capsys):
    import sympy as sp

    omega = sp.Symbol("Omega", positive=True)
    assert chapter.check_nlerp_midpoint_speed(2 * sp.tan(omega / 2) / omega) is True
    assert chapter.check_nlerp_midpoint_speed(2 * sp.sin(omega) / (omega * (1 + sp.cos(omega)))) is True
    for wrong, words in ((sp.Integer(1), "slerp's ratio"), (sp.tan(omega / 2) / omega, "factor 2"),
                         (2 * sp.sin(omega / 2) / omega, "chord's speed"), (sp.tan(omega) / omega, "turn (2Ω)")):
        assert chapter.check_nlerp_midpoint_speed(wrong) is False
        assert words in capsys.readouterr().out


def test_page_slerp_debug_names_each_of_its_two_bugs(capsys):
    assert chapter.check_page_slerp(chapter._page_slerp) is False
    assert "0 by 0" in capsys.readouterr().out
    assert chapter.check_page_slerp(chapter._page_slerp_short_way_only) is False
    assert "0 by 0" in capsys.readouterr().out
    assert chapter.check_page_slerp(chapter._page_slerp_equal_keys_only) is False
    assert "long way" in capsys.readouterr().out
    assert chapter.check_page_slerp(slerp_solution) is True
    assert chapter.check_page_slerp(lambda q0, q1, t: None) is None


def test_slerp_checker_runs_two_equal_keys_and_names_swapped_weights_and_minus_slerp(capsys):
    assert chapter.check_slerp_from_formula(no_fallback) is False
    out = capsys.readouterr()
    assert "two equal keys" in out.out and "Warning" not in out.err  # no RuntimeWarning for the learner
    assert chapter.check_slerp_from_formula(lambda q0, q1, t: slerp_solution(q0, q1, 1 - t)) is False
    assert "swapped" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(lambda q0, q1, t: -slerp_solution(q0, q1, t)) is False
    assert "−slerp" in capsys.readouterr().out
    power_form = lambda q0, q1, t: qe.multiply(q0, qe.power(qe.multiply(qe.inverse(q0), q1 if q0 @ q1 >= 0 else -q1), t))  # noqa: E731
    # slerp by powers written out: the learner flips, and qe.power's log and exp handle Ω = 0 for them
    assert chapter.check_slerp_from_formula(power_form) is False
    assert "slerp by powers" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(power_in_the_other_order) is False  # its slip is still named first
    assert "the other order" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(qe.slerp_by_powers) is False  # the library's own power form is not
    assert "qe.slerp_by_powers itself" in capsys.readouterr().out


def test_short_way_midpoint_accepts_minus_q_and_a_slerp_of_ones_own(capsys):
    """−q is the same midpoint; a slerp written by hand (Exercise 1's my_slerp) is the learner's own."""
    assert chapter.check_short_way_midpoint(lambda q0, q1: -midpoint_by_hand(q0, q1)) is True
    assert chapter.check_short_way_midpoint(lambda q0, q1: slerp_solution(q0, q1, 0.5)) is True
    namespace = {"np": np, "slerp_solution": slerp_solution}
    exec("def my_slerp(q0, q1, t):\n    return slerp_solution(q0, q1, t)\n\ndef midpoint(q0, q1):\n    return my_slerp(q0, q1, 0.5)", namespace)
    assert chapter.check_short_way_midpoint(namespace["midpoint"]) is True
    assert chapter.check_short_way_midpoint(...) is None
    assert chapter.check_short_way_midpoint(lambda q0, q1: None) is None
    assert np.allclose(midpoint_by_hand(qe.IDENTITY, MINUS_21), qe.from_axis_angle([0, 0, 1], D(10.5)))
    capsys.readouterr()


def test_nlerp_ratio_is_asked_for_a_turn_the_text_does_not_work_out(capsys):
    """The text works out the 180° turn (4/π); Exercise 3 asks for 120°, whose ratio is 2√3/π."""
    assert np.isclose(2 * np.tan(RATIO_ARC / 2) / RATIO_ARC, 2 * np.sqrt(3) / np.pi)
    assert chapter.check_nlerp_midpoint_speed_ratio(1.103) is True  # to the digits printed
    assert chapter.check_nlerp_midpoint_speed_ratio(4 / np.pi) is False
    assert "180° turn" in capsys.readouterr().out


def test_nlerp_speed_derivation_names_the_doubled_ratio_and_accepts_a_plain_omega(capsys):
    import sympy as sp

    omega = sp.Symbol("Omega", positive=True)
    for wrong, words in ((4 * sp.tan(omega / 2) / omega, "the 2 cancels"), (2 * sp.tan(omega / 2), "divide by the mean"),
                         (sp.sin(omega) / omega, "at the ends")):
        assert chapter.check_nlerp_midpoint_speed(wrong) is False
        assert words in capsys.readouterr().out
    plain = sp.Symbol("Omega")  # made without positive=True: still the exercise's Ω
    assert chapter.check_nlerp_midpoint_speed(2 * sp.tan(plain / 2) / plain) is True


def test_page_slerp_debug_names_nlerp(capsys):
    assert chapter.check_page_slerp(qe.nlerp) is False
    assert "that is nlerp" in capsys.readouterr().out


def test_the_lerp_panel_of_the_animation_gives_its_length_not_an_angle_it_is_not_drawn_at():
    figure, draw_frame, _ = chapter.interpolation_frames(frames=3)
    draw_frame(0.5)  # the frame at t = 0.5 (a frame is its t)
    titles = [ax.get_title() for ax in figure.axes]
    assert "|q| = 0.71" in titles[0] and "°" not in titles[0]
    assert titles[1:] == ["nlerp: t = 0.50", "slerp: t = 0.50"]  # no angles: where nlerp lags is predicted later


def test_the_red_lines_and_the_title_stand_at_t():
    from matplotlib.colors import to_rgba

    figure = chapter.draw_interpolation("half turn about z (180°)", 0.7)
    ax, lengths, speeds = figure.axes
    assert ax.get_title() == "t = 0.70"
    for panel in (lengths, speeds):
        (red,) = [line for line in panel.lines if to_rgba(line.get_color()) == to_rgba("tab:red")]
        assert list(red.get_xdata()) == [0.7, 0.7]


def test_the_animation_has_a_frame_at_the_midpoint_the_text_discusses():
    for frames in (2, 5, 16, 17):
        assert 0.5 in chapter.animation_times(frames)
    _, _, times = chapter.interpolation_frames()
    assert 0.5 in times and np.allclose(np.diff(times), 1 / 16)  # evenly spaced, through t = ½ exactly


def test_the_animation_plays_the_frames_it_draws():
    import re

    page = chapter.animate_interpolation(frames=3).to_jshtml()  # what the chapter shows, rendered
    assert len(re.findall(r"frames\[\d+\] = ", page)) == len(chapter.interpolation_frames(frames=3)[2]) == 3


def test_the_body_axes_have_a_legend_entry_in_the_demo_and_the_animation():
    from quatedu.course.kit import AIRCRAFT_FACES, BODY_AXES

    figure = chapter.draw_interpolation("half turn about z (180°)", 0.25)
    labels = [text.get_text() for text in figure.axes[0].get_legend().get_texts()]
    assert BODY_AXES in labels and "nose tip, slerp" in labels
    for panel in figure.axes[1:]:  # the red line at t is in each 2-D panel's legend
        assert "this t" in [text.get_text() for text in panel.get_legend().get_texts()]
    animation_figure, _, _ = chapter.interpolation_frames(frames=3)
    assert [text.get_text() for legend in animation_figure.legends for text in legend.get_texts()] == [BODY_AXES, AIRCRAFT_FACES]


def test_slerp_agrees_with_its_sine_and_power_forms_and_scipy_to_machine_precision_for_every_seed():
    """The chapter's cell, re-run over SEEDS: every difference is below 1e-15 (8 ε is what the cell asserts)."""
    q0s, q1s, ts, firsts = [], [], [], []
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        q0, q1 = qe.normalize(rng.normal(size=(2, 500, 4)))
        q0s.append(q0)
        q1s.append(q1)
        ts.append(rng.uniform(0, 1, 500))
    q0s, q1s, ts = np.concatenate(q0s), np.concatenate(q1s), np.concatenate(ts)[:, None]
    q1s = np.where(np.sum(q0s * q1s, axis=1, keepdims=True) < 0, -q1s, q1s)
    omegas = np.arccos(np.sum(q0s * q1s, axis=1, keepdims=True))
    sine_formula = (np.sin((1 - ts) * omegas) * q0s + np.sin(ts * omegas) * q1s) / np.sin(omegas)
    power_form = qe.multiply(q0s, qe.power(qe.multiply(qe.inverse(q0s), q1s), ts[:, 0]))
    reference = qe.slerp(q0s, q1s, ts[:, 0])
    assert np.abs(sine_formula - reference).max() < 1e-15 and np.abs(power_form - reference).max() < 1e-15
    times = np.linspace(0, 1, 11)
    for first in range(0, len(q0s), 500):  # each seed's first pair, as the cell takes it, through SciPy
        pair = Rotation.from_quat([q0s[first], q1s[first]], scalar_first=True)
        by_scipy = Slerp([0, 1], pair)(times).as_quat(scalar_first=True)
        ours = qe.slerp(q0s[first], q1s[first], times)
        same_sign = np.sign(np.sum(by_scipy * ours, axis=1, keepdims=True))  # component by component, up to the sign
        firsts.append(np.abs(same_sign * by_scipy - ours).max())
    assert max(firsts) < 1e-15


def test_the_cost_is_read_off_the_code_not_timed():
    """nlerp names one square root, slerp a square root, an atan2, a cosine and a sine, each on one line,
    and the helpers slerp calls name none but _unit's square root (taken only for an input that is not unit)."""
    import inspect

    from quatedu import arrays, interpolate
    from quatedu.course.exercise import calls

    assert chapter.transcendentals_read(qe.nlerp) == {"sqrt"}
    assert chapter.transcendentals_read(qe.slerp) == {"sqrt", "arctan2", "cos", "sin"}
    assert chapter.transcendental_lines(qe.nlerp) == ["length = np.sqrt(dot(chord, chord))"]
    assert [line.split(" = ")[0] for line in chapter.transcendental_lines(qe.slerp)] == ["sine", "angle", "result"]
    for interpolant in (qe.nlerp, qe.slerp):
        assert calls(interpolant, chapter.TRANSCENDENTALS) == set()  # nor does the validating wrapper around it
        body = inspect.unwrap(interpolant)
        space = body.__globals__
        helpers = [space[name] for name in calls(body, set(space)) if inspect.isfunction(space[name])]
        assert interpolate._unit in helpers and arrays.dot in helpers
        for helper in helpers:
            assert chapter.transcendentals_read(helper) == ({"sqrt"} if helper is interpolate._unit else set()), helper.__name__
    assert "return q\n" in inspect.getsource(interpolate._unit)  # unit inputs return before its square root


def test_a_checker_reads_the_learner_code_and_never_runs_a_library_call(capsys):
    runs = []

    def calls_the_library(q0, q1, t):
        runs.append(t)
        return qe.slerp(q0, q1, t)

    for checker in (chapter.check_slerp_from_formula, chapter.check_page_slerp):
        assert checker(calls_the_library) is False
        assert "it calls qe.slerp" in capsys.readouterr().out
    assert runs == []  # refused from its code: it never ran
    assert qe.slerp is qe.interpolate.slerp  # and nothing in the library was swapped


def test_a_learner_function_named_slerp_is_read_and_told_to_take_another_name(capsys):
    namespace = {"np": np, "qe": qe}
    exec("def slerp(q0, q1, t):\n    return qe.nlerp(q0, q1, t)\n\ndef my_slerp(q0, q1, t):\n    return slerp(q0, q1, t)\n", namespace)  # noqa: S102
    assert chapter.check_slerp_from_formula(namespace["my_slerp"]) is False
    assert "give it another name" in capsys.readouterr().out
    assert chapter.check_slerp_from_formula(namespace["slerp"]) is False  # its own code calls no library slerp
    assert "that is nlerp" in capsys.readouterr().out
