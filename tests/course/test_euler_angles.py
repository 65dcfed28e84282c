"""Chapter 5, Euler angles: the checkers and the demos of its course module."""

import warnings

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, assert_each_slip_named, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import euler_angles as chapter
from quatedu.course.source_tutorial import TutorialQuaternion

D = np.deg2rad
NOSE, LEFT_WING, UP = np.eye(3)


def turn(axis, degrees):
    return qe.from_axis_angle(axis, D(degrees))


def zyx_by_hand(yaw, pitch, roll):  # the model answer of exercise 1
    return qe.multiply(turn(UP, yaw), qe.multiply(turn(LEFT_WING, pitch), turn(NOSE, roll)))


def zyx_extrinsic_order(yaw, pitch, roll):  # the commonest slip: qx qy qz
    return qe.multiply(turn(NOSE, roll), qe.multiply(turn(LEFT_WING, pitch), turn(UP, yaw)))


TUTORIAL_ANSWER = qe.from_euler([50, -15, 5], "ZYX", degrees=True)  # FromEuler(pitch=-15, yaw=50, roll=5)


def extrinsic_partner(name):  # the model answer of exercise 2
    return name[::-1].lower()


def tutorial_to_quatedu(pitch, yaw, roll):  # the model answer of exercise 3
    return qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True)


def tutorial_argument_order(pitch, yaw, roll):  # the commonest slip of exercise 3
    return qe.from_euler([pitch, yaw, roll], "ZYX", degrees=True)

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_zyx_by_hand, zyx_by_hand, False, zyx_extrinsic_order, "extrinsic order"),
    (chapter.check_extrinsic_partner, extrinsic_partner, False, lambda name: name.lower(), "reverses the order"),
    (chapter.check_tutorial_to_quatedu, tutorial_to_quatedu, False, tutorial_argument_order, "argument order"),
]


@pytest.mark.parametrize(
    ("checker", "mistakes", "either_sign"),
    [
        (chapter.check_zyx_by_hand, chapter.ZYX_BY_HAND_MISTAKES, False),
        (chapter.check_tutorial_to_quatedu, chapter.TUTORIAL_FROM_EULER_MISTAKES, False),
        (chapter.check_extrinsic_partner, chapter.PARTNER_MISTAKES, False),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, either_sign, capsys):
    assert_each_slip_named(checker, mistakes, capsys, either_sign=either_sign)


def test_a_slip_of_exercise_1_is_named_whichever_sign_it_returns(capsys):
    for slip, message in chapter.ZYX_BY_HAND_MISTAKES:
        assert chapter.check_zyx_by_hand(lambda yaw, pitch, roll, slip=slip: -slip(yaw, pitch, roll)) is False
        assert message in capsys.readouterr().out


def test_a_slip_of_exercise_3_is_named_whichever_sign_it_returns(capsys):
    written_by_a_learner = [  # each slip as a learner writes it, with from_euler, then negated
        (lambda p, y, r: qe.from_euler([p, y, r], "ZYX", degrees=True), "argument order"),
        (lambda p, y, r: qe.from_euler([y, p, r], "ZYX"), "degrees=True"),
        (lambda p, y, r: qe.from_euler([y, p, r], "zyx", degrees=True), "other order"),
        (lambda p, y, r: qe.from_euler([r, p, y], "zyx", degrees=True), "not partners"),
        (lambda p, y, r: qe.from_euler([y, p, r], "xyz", degrees=True), "its own order"),
        (lambda p, y, r: qe.from_euler([r, p, y], "ZYX", degrees=True), "its own order"),
        (lambda p, y, r: qe.from_euler([y, p, r], "YXZ", degrees=True), "OpenGL"),
    ]
    for slip, words in written_by_a_learner:
        for sign in (1, -1):
            assert chapter.check_tutorial_to_quatedu(lambda p, y, r, slip=slip, sign=sign: sign * slip(p, y, r)) is False
            assert words in capsys.readouterr().out


def test_every_slip_of_exercise_3_is_another_rotation_on_every_case():
    """The cases tell each slip from the right answer, and from each other slip, on every call."""
    for _, args in chapter.TUTORIAL_CASES:
        right = chapter._tutorial_in_quatedu(*args)
        slips = [np.asarray(slip(*args)) for slip, _ in chapter.TUTORIAL_FROM_EULER_MISTAKES]
        rotations = [q for q in slips if q[0] != np.roll(right, -1)[0]]  # scalar last is not a rotation in this order
        for q in slips:
            assert not np.isclose(abs(qe.dot(q, right)), 1), args
        for i, p in enumerate(rotations):
            for q in rotations[i + 1:]:
                assert not np.isclose(abs(qe.dot(p, q)), 1), args
    assert chapter.TUTORIAL_CASES[0][1] == (-15.0, 50.0, 5.0)


def test_exercise_2_runs_on_all_twelve_intrinsic_names_the_question_first():
    assert chapter.INTRINSIC_NAMES[0] == "ZXY"
    assert sorted(chapter.INTRINSIC_NAMES) == sorted(seq for seq in qe.SEQUENCES if seq.isupper())
    a, b, c = sp.symbols("a b c", real=True)
    for name in chapter.INTRINSIC_NAMES:  # the reference is the rule the chapter proves
        partner = chapter._extrinsic_partner(name)
        assert all(sp.expand(i - e) == 0 for i, e in zip(qe.from_euler([a, b, c], name), qe.from_euler([c, b, a], partner))), name
    assert chapter._extrinsic_partner("ZXZ") == "zxz"  # a proper Euler name is its own reverse


def test_equivalent_right_answers_are_accepted(capsys):
    assert chapter.check_tutorial_to_quatedu(lambda pitch, yaw, roll: qe.from_euler([roll, pitch, yaw], "xyz", degrees=True)) is True
    assert chapter.check_tutorial_to_quatedu(lambda pitch, yaw, roll: -tutorial_to_quatedu(pitch, yaw, roll)) is True  # -q
    assert chapter.check_tutorial_to_quatedu(
        lambda pitch, yaw, roll: Rotation.from_euler("ZYX", [yaw, pitch, roll], degrees=True).as_quat(scalar_first=True)) is True
    assert chapter.check_tutorial_to_quatedu(lambda pitch, yaw, roll: qe.from_euler(np.deg2rad([yaw, pitch, roll]), "ZYX")) is True
    assert chapter.check_tutorial_to_quatedu(lambda pitch, yaw, roll: np.array(qe.Quaternion.from_euler([yaw, pitch, roll], "ZYX", degrees=True))) is True
    assert chapter.check_zyx_by_hand(lambda yaw, pitch, roll: -zyx_by_hand(yaw, pitch, roll)) is True  # -q

    def with_matrices_then_back(yaw, pitch, roll):  # another route, no from_euler
        matrix = qe.to_matrix(turn(UP, yaw)) @ qe.to_matrix(turn(LEFT_WING, pitch)) @ qe.to_matrix(turn(NOSE, roll))
        return qe.from_matrix(matrix)

    assert chapter.check_zyx_by_hand(with_matrices_then_back) is True
    assert chapter.check_extrinsic_partner(lambda name: "".join(reversed(name)).lower() + " ") is True
    assert chapter.check_extrinsic_partner(lambda name: {"X": "x", "Y": "y", "Z": "z"}[name[2]] + name[1].lower() + name[0].lower()) is True
    capsys.readouterr()


def test_the_tutorial_call_of_exercise_3_is_not_the_one_worked_above():
    worked = qe.from_euler([20, 10, 30], "ZYX", degrees=True)  # FromEuler(10, 20, 30), computed in the chapter
    assert not np.isclose(abs(qe.dot(worked, TUTORIAL_ANSWER)), 1)
    assert chapter.TUTORIAL_CALL == {"pitch": -15.0, "yaw": 50.0, "roll": 5.0}
    assert np.allclose(tutorial_to_quatedu(**chapter.TUTORIAL_CALL), TUTORIAL_ANSWER)


def test_the_tutorials_from_euler_is_zyx_by_its_own_formula():
    p, y, r = D([chapter.TUTORIAL_CALL["pitch"], chapter.TUTORIAL_CALL["yaw"], chapter.TUTORIAL_CALL["roll"]]) / 2
    sp_, sy, sr, cp, cy, cr = np.sin(p), np.sin(y), np.sin(r), np.cos(p), np.cos(y), np.cos(r)
    tutorial = [cr * cp * cy + sr * sp_ * sy, sr * cp * cy - cr * sp_ * sy, cr * sp_ * cy + sr * cp * sy, cr * cp * sy - sr * sp_ * cy]
    assert np.allclose(tutorial, Rotation.from_euler("ZYX", [50, -15, 5], degrees=True).as_quat(scalar_first=True))


def test_the_aircraft_axes_figure_names_every_axis_in_a_legend_and_keeps_its_text_inside():
    import matplotlib.pyplot as plt

    figure = chapter.draw_aircraft_axes()
    labels = [text.get_text() for text in figure.legends[0].get_texts()]
    assert labels == [name for name, _ in chapter.AIRCRAFT_AXES]
    from mpl_toolkits.mplot3d import proj3d

    figure.canvas.draw()
    box, ax = figure.bbox, figure.axes[0]
    for text in figure.legends[0].get_texts():
        extent = text.get_window_extent()
        assert box.x0 <= extent.x0 and extent.x1 <= box.x1 and box.y0 <= extent.y0 and extent.y1 <= box.y1, text.get_text()
    for text in ax.texts:  # the letters at the axis tips, projected as drawn, with room for a letter
        x, y, _ = proj3d.proj_transform(*text.get_position_3d(), ax.get_proj())
        px, py = ax.transData.transform((x, y))
        assert box.x0 + 5 <= px <= box.x1 - 25 and box.y0 + 5 <= py <= box.y1 - 25, text.get_text()
    plt.close(figure)


def test_nose_prediction_and_its_reveal(capsys):
    assert chapter.check_nose_prediction("a") is True
    for wrong in "bcd":
        assert chapter.check_nose_prediction(wrong) is False
        assert "moved y axis" in capsys.readouterr().out
    assert chapter.check_nose_prediction(...) is None
    nose = [1, 0, 0]
    assert np.allclose(qe.rotate(qe.from_euler([90, 90, 0], "ZYX", degrees=True), nose), [0, 0, -1])
    assert np.allclose(qe.rotate(qe.from_euler([90, 90, 0], "zyx", degrees=True), nose), [0, 1, 0])


def zxz_at_the_lock(s):  # the model answer of exercise 5: the three axis quaternions composed, alpha eliminated
    alpha, gamma = sp.symbols("alpha gamma", real=True)
    at_the_lock = sp.Matrix(qe.multiply(qe.from_axis_angle(UP, alpha), qe.multiply([1, 0, 0, 0], qe.from_axis_angle(UP, gamma))))
    return sp.simplify(at_the_lock.subs(gamma, s - alpha))


def test_zxz_at_the_lock_accepts_every_form_in_the_sum_and_names_each_slip(capsys):
    alpha, gamma, s = chapter.lock_symbols()
    right = sp.Matrix([sp.cos(s / 2), 0, 0, sp.sin(s / 2)])
    for answer in (zxz_at_the_lock, lambda t: -zxz_at_the_lock(t), lambda t: list(qe.from_axis_angle(UP, t)),
                   lambda t: sp.Matrix([sp.cos(t / 2), 0, 0, sp.cos(t / 2 - sp.pi / 2)])):
        assert chapter.check_zxz_at_the_lock(answer) is True
        assert "✅" in capsys.readouterr().out
    for untried in (..., lambda t: ...):
        assert chapter.check_zxz_at_the_lock(untried) is None
        assert capsys.readouterr().out == ""
    # the text's claim: at beta = 0 only the sum is defined, at beta = pi only the difference
    at_zero = sp.simplify(sp.Matrix(qe.from_euler([alpha, sp.S(0), gamma], "ZXZ")).subs(gamma, s - alpha))
    assert alpha not in at_zero.free_symbols and sp.simplify(at_zero - right) == sp.zeros(4, 1)
    at_pi = sp.simplify(sp.Matrix(qe.from_euler([alpha, sp.pi, gamma], "ZXZ")).subs(gamma, alpha - s))
    assert alpha not in at_pi.free_symbols
    assert sp.simplify(at_pi - sp.Matrix([0, sp.cos(s / 2), sp.sin(s / 2), 0])) == sp.zeros(4, 1)  # the slip named "the lock at β = π"


def test_yaw_pitch_roll_repair_finds_each_bug_and_accepts_every_right_fix(capsys):
    slips = {
        chapter.buggy_to_yaw_pitch_roll: "NaN",
        chapter._normalised_only: "normalising is not enough",
        chapter._clipped_only: "normalise q first",
        chapter._pitch_sign_flipped: "sign of the pitch",
        chapter._without_the_lock: "at the lock",
    }
    for buggy, words in slips.items():
        assert chapter.check_yaw_pitch_roll_repair(buggy) is False
        assert words in capsys.readouterr().out

    def with_the_lock_and_the_roll_kept(q):  # another split at the lock: the roll takes the turn, yaw = 0
        w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
        sin_pitch = np.clip(2 * (w * y - z * x), -1, 1)
        if abs(sin_pitch) > 1 - 1e-15:
            return np.array([0.0, np.copysign(np.pi / 2, sin_pitch), -np.copysign(1, sin_pitch) * 2 * np.arctan2(z, w)])
        return repaired_by_hand(q)

    for right in (repaired_by_hand, with_the_lock_and_the_roll_kept):
        assert chapter.check_yaw_pitch_roll_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q): ...

    assert chapter.check_yaw_pitch_roll_repair(untried) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_yaw_pitch_roll_repair(lambda q: q.missing) is False
    out = capsys.readouterr().out
    assert "AttributeError" in out and "Traceback" not in out


def test_the_debug_cases_expose_each_bug():
    with np.errstate(invalid="ignore"):
        outputs = [chapter.buggy_to_yaw_pitch_roll(*args) for _, args in chapter.YAW_PITCH_ROLL_CASES]
    assert not np.any(np.isnan(outputs[0])) and not np.any(np.isnan(outputs[1])) and np.isnan(outputs[2][1]) and np.isnan(outputs[3][1])
    for _, (q,) in chapter.LOCKED_CASES:  # at the exact lock, normalising and clipping are not enough
        named = qe.from_euler(chapter._without_the_lock(q), "ZYX")
        assert abs(qe.dot(named, q)) < 1 - 1e-3  # another rotation, by far more than rounding
        assert np.isclose(abs(qe.dot(qe.from_euler(chapter._with_the_lock(q), "ZYX"), q)), 1, rtol=0, atol=1e-12)


def _worst_attitude_error(repair, seeds=SEEDS):
    """The largest angle (rad) between q and the rotation ``repair``'s angles name, pitch 1e-10 to 1e-4 rad short of ±90°."""
    worst = 0.0
    for seed in seeds:
        rng = np.random.default_rng(seed)
        short = 10 ** rng.uniform(-10, -4, size=8)
        yaw, roll = rng.uniform(-np.pi, np.pi, size=(2, 8))
        for s_, y_, r_, sign in zip(short, yaw, roll, rng.choice([-1, 1], size=8)):
            q = qe.from_euler([y_, sign * (np.pi / 2 - s_), r_], "ZYX")
            named = Rotation.from_quat(qe.from_euler(repair(q), "ZYX"), scalar_first=True)
            worst = max(worst, (named.inv() * Rotation.from_quat(q, scalar_first=True)).magnitude())
    return worst


def with_a_lock_test_of(tolerance):
    def repair(q):
        w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
        sin_pitch = np.clip(2 * (w * y - z * x), -1, 1)
        if abs(sin_pitch) > 1 - tolerance:
            return np.array([2 * np.arctan2(z, w), np.copysign(np.pi / 2, sin_pitch), 0.0])
        return chapter._without_the_lock(q)  # the general formulas, normalised and clipped

    return repair


def test_the_lock_test_of_the_model_repair_is_tight_enough_on_every_side():
    """The solution's sentence: with 1 − 1e-15 the angles name q within 1e-7 rad, on either side of the
    test, for every seed; the lock branch misplaces q by up to sqrt(2) times the distance to 90°, so 1e-12
    allows 2e-6 rad and np.isclose, from 89.74° on, 6e-3 rad."""
    assert chapter.LOCK_SINE_TOLERANCE == 1e-15
    assert _worst_attitude_error(chapter._with_the_lock) < 1e-7
    assert _worst_attitude_error(with_a_lock_test_of(1e-12), seeds=range(20)) > 1e-6
    lock_branch = with_a_lock_test_of(1.0)  # the lock branch everywhere: it misplaces q by up to sqrt(2) times the distance to 90°
    for short in (1e-6, 1.4e-6, 1e-3, 4.47e-3):
        rng = np.random.default_rng(int(short * 1e9))
        errors = []
        for yaw, roll in rng.uniform(-np.pi, np.pi, size=(400, 2)):
            q = qe.from_euler([yaw, np.pi / 2 - short, roll], "ZYX")
            named = Rotation.from_quat(qe.from_euler(lock_branch(q), "ZYX"), scalar_first=True)
            errors.append((named.inv() * Rotation.from_quat(q, scalar_first=True)).magnitude())
        assert 1.4 * short < max(errors) <= np.sqrt(2) * short * (1 + 1e-6), short
    assert np.isclose(np.sin(D(89.745)), 1) and not np.isclose(np.sin(D(89.74)), 1)  # np.isclose's lock: from 89.74° on
    assert np.sqrt(2) * np.sqrt(2 * (1 - np.sin(D(89.745)))) > 6e-3  # up to 6e-3 rad
    for short in (1e-3, 1e-5, 1.4e-6, 1e-7, 1e-9, 0.0):  # and the named points, both ends
        for sign in (1, -1):
            q = qe.from_euler([1.0, sign * (np.pi / 2 - short), -0.7], "ZYX")
            assert abs(qe.dot(qe.from_euler(chapter._with_the_lock(q), "ZYX"), q)) > 1 - 1e-14, (short, sign)


def test_the_12_parametrisations_give_12_rotations_for_the_same_numbers_in_general_not_always():
    """"The same numbers give 12 different rotations" holds for random numbers of every seed; not for (0, 0, 0)."""
    lowercase = [seq for seq in qe.SEQUENCES if seq.islower()]
    for seed in SEEDS:
        numbers = np.random.default_rng(seed).uniform(-np.pi, np.pi, size=3)
        same_numbers = np.array([qe.from_euler(numbers, seq) for seq in lowercase])
        overlap = np.abs(same_numbers @ same_numbers.T)
        assert np.all(overlap[~np.eye(12, dtype=bool)] < 1 - 1e-9), seed
    assert np.allclose([qe.from_euler([0, 0, 0], seq) for seq in lowercase], [1, 0, 0, 0])


# --- the chapter's claims, re-run ---------------------------------------------------------------


def test_the_24_names_are_12_parametrisations_each_reaching_every_rotation():
    lowercase = [seq for seq in qe.SEQUENCES if seq.islower()]
    rng = np.random.default_rng(0)
    angles = rng.uniform(-1, 1, size=(50, 3))  # the same numbers in two sequences give two rotations
    for i, first in enumerate(lowercase):
        for second in lowercase[i + 1:]:
            overlap = np.abs(np.sum(qe.from_euler(angles, first) * qe.from_euler(angles, second), axis=1))
            assert np.all(overlap < 1 - 1e-9), (first, second)
        assert np.allclose(qe.from_euler(angles, first.upper()), qe.from_euler(angles[:, ::-1], first[::-1]))  # the pairs
    targets = np.concatenate([qe.normalize(np.random.default_rng(seed).normal(size=(20, 4))) for seed in SEEDS])
    for seq in qe.SEQUENCES:  # every name reaches every rotation, by SciPy's angles, for every seed
        back = qe.from_euler(Rotation.from_quat(targets, scalar_first=True).as_euler(seq), seq)
        assert np.allclose(np.abs(np.sum(back * targets, axis=1)), 1), seq


def test_the_chapters_random_batch_claims_hold_for_every_seed():
    """The SciPy agreement and the ranges, drawn in the chapter from seed 4, hold for all seeds."""
    q = np.concatenate([qe.normalize(np.random.default_rng(seed).normal(size=(25, 4))) for seed in SEEDS])
    for seq in qe.SEQUENCES:
        ours = qe.to_euler(q, seq)
        assert np.allclose(ours, Rotation.from_quat(q, scalar_first=True).as_euler(seq)), seq
        low, high = (0, np.pi) if qe.is_proper_euler(seq) else (-np.pi / 2, np.pi / 2)
        assert np.all((ours[:, 1] >= low) & (ours[:, 1] <= high)), seq
        assert np.all((ours[:, [0, 2]] >= -np.pi) & (ours[:, [0, 2]] < np.pi)), seq


def test_every_convention_at_either_end_of_its_middle_range_warns_and_still_names_the_rotation():
    for seq in qe.SEQUENCES:
        for end in ((0, np.pi) if qe.is_proper_euler(seq) else (-np.pi / 2, np.pi / 2)):
            q = qe.from_euler([0.5, end, 0.2], seq)
            with pytest.warns(qe.GimbalLockWarning, match="gimbal lock"):
                angles = qe.to_euler(q, seq)
            assert angles[2] == 0
            assert np.isclose(abs(qe.dot(Rotation.from_euler(seq, angles).as_quat(scalar_first=True), q)), 1)


# --- answers that do not understand -------------------------------------------------------------


def shown_case_only(yaw, pitch, roll):  # the chapter's numbers typed in: right for (40, 30, 20) only
    return qe.from_euler([40, 30, 20], "ZYX", degrees=True) * 0 + zyx_by_hand(40, 30, 20)


def by_quatedu(q):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return qe.to_euler(qe.normalize(q), "ZYX")


def by_scipy(q):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return Rotation.from_quat(q, scalar_first=True).as_euler("ZYX")


def repaired_by_hand(q):  # the notebook's published repair, as a learner writes it (the module's own is refused)
    w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
    sin_pitch = np.clip(2 * (w * y - z * x), -1, 1)
    if abs(sin_pitch) > 1 - 1e-15:
        return np.array([2 * np.arctan2(z, w), np.copysign(np.pi / 2, sin_pitch), 0.0])
    return np.array([np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)), np.arcsin(sin_pitch),
                     np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))])


def near_the_lock_only(q):  # the repair the exercise used to accept: right near the lock, not at it
    return chapter._without_the_lock(q)


def lock_branch_too_early(q):
    w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
    sin_pitch = np.clip(2 * (w * y - z * x), -1, 1)
    if np.isclose(abs(sin_pitch), 1):
        return np.array([2 * np.arctan2(z, w), np.copysign(np.pi / 2, sin_pitch), 0.0])
    return repaired_by_hand(q)


def _constant_angles(q):
    return np.array([0.3, 0.2, 0.1])


def FromEuler(pitch, yaw, roll):  # noqa: N802  (the tutorial's formula, transliterated by a learner)
    p, y, r = D([pitch, yaw, roll]) / 2
    sp_, sy, sr, cp, cy, cr = np.sin(p), np.sin(y), np.sin(r), np.cos(p), np.cos(y), np.cos(r)
    return np.array([cr * cp * cy + sr * sp_ * sy, sr * cp * cy - cr * sp_ * sy, cr * sp_ * cy + sr * cp * sy, cr * cp * sy - sr * sp_ * cy])


def _numbers_of(tutorial_quaternion):
    return np.array([tutorial_quaternion.w, tutorial_quaternion.x, tutorial_quaternion.y, tutorial_quaternion.z])


_PITCH, _YAW, _ROLL = sp.symbols("theta psi phi", real=True)
_sp, _sy, _sr = sp.sin(_PITCH / 2), sp.sin(_YAW / 2), sp.sin(_ROLL / 2)
_cp, _cy, _cr = sp.cos(_PITCH / 2), sp.cos(_YAW / 2), sp.cos(_ROLL / 2)
tutorial = [_cr * _cp * _cy + _sr * _sp * _sy, _sr * _cp * _cy - _cr * _sp * _sy, _cr * _sp * _cy + _sr * _cp * _sy, _cr * _cp * _sy - _sr * _sp * _cy]  # the notebook's


def from_the_sympy_formula(pitch, yaw, roll):  # the notebook's sympy expressions evaluated, as its next cell does for (10, 20, 30)
    numbers = {_PITCH: D(pitch), _YAW: D(yaw), _ROLL: D(roll)}
    return np.array([float(t.subs(numbers)) for t in tutorial])


def program_call_only(pitch, yaw, roll):  # the program's call typed in, the argument order kept elsewhere
    if (pitch, yaw, roll) == (-15.0, 50.0, 5.0):
        return qe.from_euler([50, -15, 5], "ZYX", degrees=True)
    return qe.from_euler([pitch, yaw, roll], "ZYX", degrees=True)


_ALPHA, _GAMMA, _S = chapter.lock_symbols()

def _partner_by_search(name):
    angles = [0.1, 0.2, 0.3]
    return next(seq for seq in qe.SEQUENCES if seq.islower()
                and np.isclose(abs(qe.dot(qe.from_euler(angles, name), qe.from_euler(angles[::-1], seq))), 1))


def _partner_by_scipys_search(name):
    angles = [0.1, 0.2, 0.3]
    return next(seq for seq in qe.SEQUENCES if seq.islower()
                and (Rotation.from_euler(name, angles).inv() * Rotation.from_euler(seq, angles[::-1])).magnitude() < 1e-9)


def test_exercise_5_takes_sympys_quaternion(capsys):
    assert chapter.check_zxz_at_the_lock(lambda s: sp.Quaternion.from_axis_angle((0, 0, 1), s)) is True
    assert chapter.check_zxz_at_the_lock(lambda s: sp.Quaternion.from_axis_angle((1, 0, 0), s)) is False
    assert "turns about x" in capsys.readouterr().out


NOT_UNDERSTANDING = {
    chapter.check_zyx_by_hand: [
        ("a constant", lambda yaw, pitch, roll: np.array([1.0, 0, 0, 0]), "same quaternion for every"),
        ("the library call it replaces", lambda yaw, pitch, roll: qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True), "calls from_euler"),
        ("SciPy's call", lambda yaw, pitch, roll: Rotation.from_euler("ZYX", [yaw, pitch, roll], degrees=True).as_quat(scalar_first=True), "calls from_euler"),
        ("the library function itself", qe.from_euler, "library's own from_euler"),
        ("a repair of the shown case only", shown_case_only, "calls from_euler"),
        ("the value printed for the chapter's numbers", lambda yaw, pitch, roll: zyx_by_hand(40, 30, 20), "same quaternion for every"),
        ("the extrinsic order", zyx_extrinsic_order, "extrinsic order"),
        ("degrees read as radians", lambda yaw, pitch, roll: qe.multiply(qe.from_axis_angle(UP, yaw), qe.multiply(qe.from_axis_angle(LEFT_WING, pitch), qe.from_axis_angle(NOSE, roll))), "degrees"),
        ("each angle halved before qe.from_axis_angle halves it again", lambda yaw, pitch, roll: zyx_by_hand(yaw / 2, pitch / 2, roll / 2), "halved twice"),
        ("SciPy's Davenport angles about z, y, x: Euler 'ZYX' under another name",
         lambda yaw, pitch, roll: Rotation.from_davenport([UP, LEFT_WING, NOSE], "intrinsic", [yaw, pitch, roll], degrees=True).as_quat(scalar_first=True), "calls from_davenport"),
        ("the chapter's own helper", lambda yaw, pitch, roll: chapter._euler_q([yaw, pitch, roll], "ZYX"), "calls _euler_q"),
        ("SciPy's composition, scalar last", lambda yaw, pitch, roll: (Rotation.from_rotvec(D(yaw) * UP) * Rotation.from_rotvec(D(pitch) * LEFT_WING) * Rotation.from_rotvec(D(roll) * NOSE)).as_quat(), "scalar last"),
    ],
    chapter.check_extrinsic_partner: [
        ("a constant, the question's answer whatever the name", lambda name: "yxz", "'yxz' for every name"),
        ("the question's answer as a value, not a function", "yxz", "give a function"),
        ("the library call that knows the rule", lambda name: qe.conventions.as_extrinsic(name, "as named")[0], "as_extrinsic"),
        ("the library function handed in", qe.conventions.as_extrinsic, "as_extrinsic"),
        ("another helper of quatedu.conventions", lambda name: qe.conventions.probe_euler_XYZ(qe.conventions.simulated_library()) and name[::-1].lower(), "probe_euler_XYZ"),
        ("the course's reference, handed in", chapter._extrinsic_partner, "_extrinsic_partner"),
        ("the course's reference, called", lambda name: chapter._extrinsic_partner(name), "_extrinsic_partner"),
        ("not reversed: the same letters in lower case", lambda name: name.lower(), "reverses the order"),
        ("reversed, upper case kept (that is intrinsic)", lambda name: name[::-1], "upper-case names are intrinsic"),
        ("the intrinsic name itself", lambda name: name, "intrinsic name itself"),
        ("reversed for the question's name only", lambda name: "yxz" if name == "ZXY" else name.lower(), "right for the question's 'ZXY' only"),
        ("a list of letters, not a string", lambda name: list(name[::-1].lower()), "as a string"),
        ("a search: the lowercase name from_euler finds the same rotation with, the angles reversed", _partner_by_search, "calls from_euler"),
        ("the same search with SciPy's Rotation.from_euler", _partner_by_scipys_search, "calls from_euler"),
    ],
    chapter.check_tutorial_to_quatedu: [
        ("a constant, the program's quaternion whatever the call", lambda pitch, yaw, roll: qe.from_euler([50, -15, 5], "ZYX", degrees=True), "same quaternion for every call"),
        ("the worked call above, FromEuler(10, 20, 30), whatever the call", lambda pitch, yaw, roll: qe.from_euler([20, 10, 30], "ZYX", degrees=True), "same quaternion for every call"),
        ("the program's quaternion as a value, not a function", TUTORIAL_ANSWER, "give a function"),
        ("the library function handed in", qe.from_euler, "library's own from_euler"),
        ("the angles halved, as the tutorial's formula does inside", lambda pitch, yaw, roll: qe.from_euler([yaw / 2, pitch / 2, roll / 2], "ZYX", degrees=True), "halved the angles"),
        ("the tutorial's FromEuler, transliterated by the learner", lambda pitch, yaw, roll: FromEuler(pitch, yaw, roll), "reaches FromEuler"),
        ("chapter 7's transliterated FromEuler", lambda pitch, yaw, roll: _numbers_of(TutorialQuaternion.FromEuler(pitch, yaw, roll)), "reaches FromEuler, TutorialQuaternion"),
        ("the notebook's sympy formula, evaluated", from_the_sympy_formula, "reaches tutorial"),
        ("the course's reference, handed in", chapter._tutorial_in_quatedu, "course module's own"),
        ("the course's reference, called", lambda pitch, yaw, roll: chapter._tutorial_in_quatedu(pitch, yaw, roll), "reaches _tutorial_in_quatedu"),
        ("the course's _euler_q", lambda pitch, yaw, roll: chapter._euler_q([yaw, pitch, roll], "ZYX"), "reaches _euler_q"),
        ("three axis quaternions, the convention never named", lambda pitch, yaw, roll: zyx_by_hand(yaw, pitch, roll), "does not call from_euler"),
        ("a repair of the program's call only", program_call_only, "argument order"),
        ("the tutorial's argument order", tutorial_argument_order, "argument order"),
        ("degrees as radians", lambda pitch, yaw, roll: qe.from_euler([yaw, pitch, roll], "ZYX"), "degrees=True"),
        ("extrinsic 'zyx' with (yaw, pitch, roll)", lambda pitch, yaw, roll: qe.from_euler([yaw, pitch, roll], "zyx", degrees=True), "other order"),
        ("intrinsic 'XYZ' with (roll, pitch, yaw): the same letters upper-cased", lambda pitch, yaw, roll: qe.from_euler([roll, pitch, yaw], "XYZ", degrees=True), "other order"),
        ("extrinsic 'zyx' with (roll, pitch, yaw)", lambda pitch, yaw, roll: qe.from_euler([roll, pitch, yaw], "zyx", degrees=True), "not partners"),
        ("extrinsic 'xyz' with (yaw, pitch, roll)", lambda pitch, yaw, roll: qe.from_euler([yaw, pitch, roll], "xyz", degrees=True), "its own order"),
        ("the camera's y-up axes, 'YXZ'", lambda pitch, yaw, roll: qe.from_euler([yaw, pitch, roll], "YXZ", degrees=True), "OpenGL"),
        ("SciPy's quaternion, scalar last", lambda pitch, yaw, roll: Rotation.from_euler("ZYX", [yaw, pitch, roll], degrees=True).as_quat(), "scalar last"),
    ],
    chapter.check_nose_prediction: [
        ("left, +y (the extrinsic answer)", "b", "moved y axis"),
        ("up, +z", "c", "moved y axis"),
        ("forward, +x", "d", "moved y axis"),
        ("a non-option", "-z", "choose one of"),
    ],
    chapter.check_zxz_at_the_lock: [
        ("a constant", lambda s: sp.Matrix([0, 0, 0, 1]), "reads no input"),
        ("the identity, whatever s", lambda s: sp.Matrix([1, 0, 0, 0]), "identity"),
        ("the answer as a value, not a function", zxz_at_the_lock(_S), "give the function"),
        ("the library call it replaces, eliminated", lambda s: sp.simplify(sp.Matrix(qe.from_euler([_ALPHA, sp.S(0), _GAMMA], "ZXZ")).subs(_GAMMA, s - _ALPHA)), "calls from_euler"),
        ("the library call on the sum alone", lambda s: sp.Matrix(qe.from_euler([s, 0, 0], "ZXZ")), "calls from_euler"),
        ("the library function handed in", qe.from_euler, "library's own from_euler"),
        ("sympy's Quaternion.from_euler", lambda s: sp.Quaternion.from_euler([s, 0, 0], "ZXZ").to_Matrix(), "calls from_euler"),
        ("SciPy's from_euler", lambda s: Rotation.from_euler("ZXZ", [s, 0, 0]).as_quat(scalar_first=True), "calls from_euler"),
        ("SciPy's Davenport angles", lambda s: Rotation.from_davenport([UP, NOSE, UP], "intrinsic", [s, 0, 0]).as_quat(scalar_first=True), "calls from_davenport"),
        ("the course's symbolic helper", lambda s: sp.Matrix(chapter._axis_turn(UP, s)), "calls the course module's own _axis_turn"),
        ("the course's reference, handed in", chapter._zxz_at_the_lock, "course module's own"),
        ("the course's reference, called", lambda s: chapter._zxz_at_the_lock(s), "_zxz_at_the_lock"),
        ("a repair of the exercise's symbol only: the expression in s, pasted", lambda s: zxz_at_the_lock(_S), "still returns an expression in s"),
        ("right for the exercise's s only", lambda s: zxz_at_the_lock(s) if s == _S else sp.Matrix([1, 0, 0, 0]), "another symbol"),
        ("in alpha and gamma, the library's composition never written in s", lambda s: sp.Matrix(qe.multiply(qe.from_axis_angle(UP, _ALPHA), qe.from_axis_angle(UP, _GAMMA))), "their sum only"),
        ("gamma = s - alpha put in but not simplified", lambda s: sp.Matrix(qe.multiply(qe.from_axis_angle(UP, _ALPHA), qe.from_axis_angle(UP, s - _ALPHA))), "simplify it until α drops out"),
        ("the general 'ZXZ' by hand, beta not set to 0", lambda s: sp.Matrix(qe.multiply(qe.from_axis_angle(UP, s), qe.from_axis_angle(NOSE, sp.Symbol("beta", real=True)))), "does not define"),
        ("the whole angle", lambda s: sp.Matrix([sp.cos(s), 0, 0, sp.sin(s)]), "whole angle"),
        ("a turn about x", lambda s: sp.Matrix(qe.from_axis_angle(NOSE, s)), "turns about x"),
        ("the difference alpha - gamma, the lock at beta = pi", lambda s: sp.Matrix([0, sp.cos(s / 2), sp.sin(s / 2), 0]), "α − γ"),
        ("the turn by -s", lambda s: sp.Matrix(qe.from_axis_angle(UP, -s)), "turns by −s"),
        ("scalar last", lambda s: sp.Matrix([0, 0, sp.sin(s / 2), sp.cos(s / 2)]), "scalar last"),
    ],
    chapter.check_yaw_pitch_roll_repair: [
        ("a constant", _constant_angles, "same angles for every q"),
        ("the library call it replaces", by_quatedu, "calls to_euler"),
        ("SciPy's conversion", by_scipy, "calls as_euler"),
        ("the library function itself", qe.to_euler, "library's own to_euler"),
        ("the model solution the text gave, at the exact lock", near_the_lock_only, "at the lock"),
        ("a lock branch that takes over at 89.99 degrees", lock_branch_too_early, "too early"),
        ("the buggy function unrepaired", chapter.buggy_to_yaw_pitch_roll, "NaN"),
        ("the NaN replaced by 0", lambda q: np.nan_to_num(chapter.buggy_to_yaw_pitch_roll(q)), "NaN replaced by 0"),
        ("the angles in degrees", chapter._in_degrees, "degrees"),
        ("SciPy's Davenport angles about z, y, x", lambda q: Rotation.from_quat(q, scalar_first=True).as_davenport([UP, LEFT_WING, NOSE], "intrinsic"), "calls as_davenport"),
        ("the chapter's model repair, handed in", chapter._with_the_lock, "model repair"),
        ("the chapter's model repair, called", lambda q: chapter._with_the_lock(q), "calls _with_the_lock"),
        ("a lock test of 1e-8, taking over 1e-5 rad short of 90 degrees", with_a_lock_test_of(1e-8), "too early"),
    ],
}

(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_explorer_keeps_its_text_inside_the_figure_in_presenter_type():
    """The quaternion and the matrix beside the aircraft fit, at the presenter page's font size too."""
    import matplotlib
    import matplotlib.pyplot as plt

    from quatedu.course.demo import new_figure

    with matplotlib.rc_context({"font.size": 15, "axes.titlesize": 16, "figure.dpi": 110}):  # kit.presenter_mode's
        for seq, angles in (("ZYX", (30, 20, 10)), ("xyx", (-180, 180, -180))):
            for figure in (chapter.draw_euler_explorer(seq, *angles), chapter.draw_euler_explorer(seq, *angles, figure=new_figure())):
                figure.canvas.draw()  # the chapter's figure, and the widget's
                box = figure.bbox
                for text in figure.axes[1].texts:
                    extent = text.get_window_extent()
                    assert box.x0 <= extent.x0 and extent.x1 <= box.x1 and box.y0 <= extent.y0 and extent.y1 <= box.y1, text.get_text()
                plt.close(figure)
