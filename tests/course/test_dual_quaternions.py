"""Chapter 14, dual quaternions: the checkers, the demo and the figures of its course module."""

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import RigidTransform, Rotation, Slerp

import quatedu as qe
from quatedu import dual_quaternion as dq
from quatedu import skinning
from quatedu.course import dual_quaternions as chapter

QUARTER_TURN_Z = qe.from_axis_angle([0, 0, 1], np.pi / 2)
SHIFT_THEN_TURN = np.r_[QUARTER_TURN_Z, 0.5 * qe.multiply(QUARTER_TURN_Z, [0, 2, 0, 1])]
TURN_THEN_SHIFT = dq.from_rotation_translation(QUARTER_TURN_Z, [2, 0, 1])
SHIFT_AS_QUATERNION = np.array([0.0, 2, 0, 1])


def shift_by_hand(r, d):
    return 2 * qe.multiply(d, qe.conjugate(r))[1:]


# checker, right answer, is it about a motion (then −σ is right too), a common mistake, words its message must hold
CASES = [
    (chapter.check_shift_then_turn, SHIFT_THEN_TURN, True, TURN_THEN_SHIFT, "turns first and then shifts"),
    (chapter.check_shift_of, shift_by_hand, False, lambda r, d: d[1:], "vector part of d itself"),
]


def fixed_blend(a, b, weight):
    b = -b if np.dot(a[:4], b[:4]) < 0 else b
    blended = (1 - weight) * a + weight * b
    return blended / np.linalg.norm(blended[:4])


def only_the_stubs_case(a, b, weight):
    """A repair of the case the text names only: −σ for the identity's partner, taken back to +σ by its scalar part."""
    b = -b if b[0] < 0 and a[0] > 0.99 else b
    blended = (1 - weight) * a + weight * b
    return blended / np.linalg.norm(blended[:4])


READ_T = dq.to_rotation_translation  # an alias, as a learner might write one
DUAL_PRODUCT = dq.multiply  # the dual quaternion product under a name of the learner's


def RIGID(sigma):  # SciPy's RigidTransform, behind a helper of the learner's
    return RigidTransform.from_dual_quat(sigma, scalar_first=True)


def t_of(sigma):
    return dq.to_rotation_translation(sigma)[1]


def shift_through_a_helper(r, d):
    return t_of(np.r_[r, d])


def blend_through_a_helper(a, b, weight):
    return library_blend(np.stack([a, b]), [1 - weight, weight])


def library_blend(dqs, weights):
    return dq.blend(dqs, weights)


def nlerp_decides_the_side(a, b, weight):  # the real part by nlerp (short way), the dual part flipped to follow it
    r = qe.nlerp(a[:4], b[:4], weight)
    b = -b if np.dot(qe.nlerp(a[:4], b[:4], 1.0), b[:4]) < 0 else b
    blended = (1 - weight) * a + weight * b
    return np.r_[r, blended[4:] / np.linalg.norm(blended[:4])]


def nlerp_asked_the_side(a, b, weight):  # the sign test handed to the library: nlerp at t = 1 lands on b or on −b
    b = b if np.allclose(qe.nlerp(a[:4], b[:4], 1.0), b[:4]) else -b
    blended = (1 - weight) * a + weight * b
    return blended / np.linalg.norm(blended[:4])


def unnormalised_blend(a, b, weight):
    b = -b if np.dot(a[:4], b[:4]) < 0 else b
    return (1 - weight) * a + weight * b


W_, PHI_ = chapter.lbs_radius_symbols()
R_SYM = np.array(sp.symbols("r_w r_x r_y r_z", real=True), dtype=object)

# what a learner may give without understanding: (what it is, the answer, words the refusal must hold)
NOT_UNDERSTANDING = {
    chapter.check_shift_then_turn: [
        ("a constant: the identity motion", dq.IDENTITY, "not quite"),
        ("the library call, with the shift taken as after the turn", dq.from_rotation_translation(QUARTER_TURN_Z, [2, 0, 1]), "turns first and then shifts"),
        ("the turn alone, no dual part", np.r_[QUARTER_TURN_Z, np.zeros(4)], "no dual part"),
        ("the shift alone", np.r_[1, 0, 0, 0, 0, 1, 0, 0.5], "the shift alone"),
        ("a conjugate in d, ½ t q* (equal to ½ q t for a shift across the axis only)",
         np.r_[QUARTER_TURN_Z, 0.5 * qe.multiply(SHIFT_AS_QUATERNION, qe.conjugate(QUARTER_TURN_Z))], "no conjugate belongs in d"),
        ("degrees given to from_axis_angle", np.r_[qe.from_axis_angle([0, 0, 1], 90), 0.5 * qe.multiply(qe.from_axis_angle([0, 0, 1], 90), SHIFT_AS_QUATERNION)], "radians"),
        ("the whole angle for the half", np.r_[0, 0, 0, 1, 0.5 * qe.multiply([0, 0, 0, 1], SHIFT_AS_QUATERNION)], "half angle"),
        ("the shift's sign", np.r_[QUARTER_TURN_Z, -0.5 * qe.multiply(QUARTER_TURN_Z, SHIFT_AS_QUATERNION)], "−t"),
        ("t with its 2 in the scalar slot", np.r_[QUARTER_TURN_Z, 0.5 * qe.multiply(QUARTER_TURN_Z, [2, 0, 1, 0])], "scalar slot"),
        ("the printed σ of the chapter's example, a value shown above", dq.from_rotation_translation(qe.normalize(np.random.default_rng(14).normal(size=4)), [0, 0, 0]), "not quite"),
    ],
    chapter.check_shift_of: [
        ("a constant: the printed mystery's shift", lambda r, d: np.array([1.0, 2.0, 3.0]), "printed mystery's shift"),
        ("the library call it replaces", lambda r, d: dq.to_rotation_translation(np.r_[r, d])[1], "reads t off σ"),
        ("SciPy's RigidTransform", lambda r, d: RigidTransform.from_dual_quat(np.r_[r, d], scalar_first=True).translation, "reads t off σ"),
        ("the other order, 2 r* d", lambda r, d: 2 * qe.multiply(qe.conjugate(r), d)[1:], "wrong order"),
        ("without the 2", lambda r, d: qe.multiply(d, qe.conjugate(r))[1:], "without the 2"),
        ("4 numbers, (0, t)", lambda r, d: 2 * qe.multiply(d, qe.conjugate(r)), "its three last numbers"),
        ("4 numbers of the wrong product, (0, Rᵀ t)", lambda r, d: 2 * qe.multiply(qe.conjugate(r), d), "should return"),
        ("the conjugate forgotten, 2 d r", lambda r, d: 2 * qe.multiply(d, r)[1:], "conjugate forgotten"),
        ("d conjugated instead of r, 2 r d* = −t", lambda r, d: 2 * qe.multiply(r, qe.conjugate(d))[1:], "−t"),
        ("the library call inside a helper of the learner's", shift_through_a_helper, "reads t off σ"),
        ("the library call under another name", lambda r, d: READ_T(np.r_[r, d])[1], "reads t off σ"),
        ("the library call as a default argument", lambda r, d, read=dq.to_rotation_translation: read(np.r_[r, d])[1], "reads t off σ"),
        ("the course's own reference", lambda r, d: chapter.shift_of_reference(r, d), "calls shift_of_reference"),
        ("the course's reference handed in itself", chapter.shift_of_reference, "calls shift_of_reference"),
        ("the library's sandwich σ σ̄ at the origin, transform_point's body", lambda r, d: dq.multiply(np.r_[r, d], dq.combined_conjugate(np.r_[r, d]))[5:], "transform_point(σ, 0)"),
        ("transform_point's body copied whole, the point 1 + ε0 kept", lambda r, d: dq.multiply(dq.multiply(np.r_[r, d], dq.IDENTITY), dq.combined_conjugate(np.r_[r, d]))[5:], "transform_point(σ, 0)"),
        ("σ σ̄ with σ̄ built from dual_conjugate and conjugate", lambda r, d: dq.multiply(np.r_[r, d], dq.dual_conjugate(dq.conjugate(np.r_[r, d])))[5:], "dual_conjugate"),
        ("σ σ̄ with σ̄ = r* − εd* typed in, the dual product doing the rest", lambda r, d: dq.multiply(np.r_[r, d], np.r_[qe.conjugate(r), -qe.conjugate(d)])[5:], "dq.multiply"),
        ("the dual product through qe.dual_quaternion", lambda r, d: qe.dual_quaternion.multiply(np.r_[r, d], np.r_[qe.conjugate(r), -qe.conjugate(d)])[5:], "dq.multiply"),
        ("the dual product under another name", lambda r, d: DUAL_PRODUCT(np.r_[r, d], np.r_[qe.conjugate(r), -qe.conjugate(d)])[5:], "dq.multiply"),
        ("SciPy's RigidTransform under another name, the origin moved", lambda r, d: RIGID(np.r_[r, d]).apply(np.zeros(3)), "reads t off σ"),
        ("SciPy's RigidTransform, its matrix's last column", lambda r, d: RigidTransform.from_dual_quat(np.r_[r, d], scalar_first=True).as_matrix()[:3, 3], "reads t off σ"),
        ("the library's matrix through qe.dual_quaternion", lambda r, d: qe.dual_quaternion.to_matrix(np.r_[r, d])[:3, 3], "calls to_matrix"),
        ("the library's matrix as a default argument", lambda r, d, matrix_of=dq.to_matrix: matrix_of(np.r_[r, d])[:3, 3], "calls to_matrix"),
        ("the screw parameters put back together", lambda r, d: (lambda axis, moment, angle, slide: (1 - np.cos(angle)) * np.cross(axis, moment) + np.sin(angle) * moment + slide * axis)(*dq.screw_parameters(np.r_[r, d])), "screw_parameters"),
        ("a repair of the printed case only, 2 d elsewhere", lambda r, d: np.array([1.0, 2.0, 3.0]) if np.allclose(r, chapter.MYSTERY[:4]) else 2 * np.asarray(d)[1:], "2 d without r*"),
    ],
    chapter.check_lbs_radius: [
        ("a number: the value at w = ½, φ = 90°", 0.7071, "is a number"),
        ("a constant: DQS keeps it all", 1, "is a number"),
        ("the chapter's w = ½ case, a repair of the shown case only", sp.Abs(sp.cos(PHI_ / 2)), "w = ½ only"),
        ("the whole angle for the half", sp.Abs(sp.cos(PHI_)), "θ for θ/2"),
        ("the squared radius", 1 - 2 * W_ * (1 - W_) * (1 - sp.cos(PHI_)), "square"),
        ("the complex factor, without its modulus", 1 - W_ + W_ * sp.exp(sp.I * PHI_), "modulus"),
        ("the cross term dropped", sp.sqrt((1 - W_) ** 2 + W_**2), "cross term"),
        ("the area's cos²(φ/2) for the radius", sp.cos(PHI_ / 2) ** 2, "area"),
        ("w where the ½ was", sp.Abs(sp.cos(W_ * PHI_)), "where the ½"),
    ],
    chapter.check_flip_prediction: [
        ("the half of the twist, read off the ½, ½ rule", "a", "−170°"),
        ("the LBS answer", "c", "−170°"),
        ("no option", "−85", "choose one of"),
    ],
    chapter.check_speed_prediction: [
        ("slerp's share, w φ", "a", "nlerp"),
        ("more than the share", "c", "nlerp"),
        ("the number instead of a letter", 37.5, "choose one of"),
    ],
    chapter.check_blend_two: [
        ("the stub as given", chapter.blend_two_unaligned, "σ and −σ are one motion"),
        ("the library call it replaces", lambda a, b, w: dq.blend(np.stack([a, b]), [1 - w, w]), "the library's own blend"),
        ("skinning the points instead", lambda a, b, w: skinning.dual_quaternion_skinning(np.zeros((1, 3)), [[1 - w, w]], np.stack([a, b])), "the library's own blend"),
        ("b flipped every time: the −σ case repaired only", chapter.blend_two_always_flipped, "flip it only when"),
        ("a repair of the identity's case only", only_the_stubs_case, "σ and −σ are one motion"),
        ("the sign test on the scalar parts", chapter.blend_two_scalar_parts_only, "scalar parts alone"),
        ("the sign test on all eight numbers", chapter.blend_two_dot_of_all_eight, "all eight numbers"),
        ("only the real part of b flipped", chapter.blend_two_real_part_flipped, "flips both parts"),
        ("the weights swapped", chapter.blend_two_weights_swapped, "weights are swapped"),
        ("the normalisation forgotten", unnormalised_blend, "not 1"),
        ("the library blend inside a helper of the learner's", blend_through_a_helper, "the library's own blend"),
        ("the course's own reference", lambda a, b, w: chapter.blend_two_reference(a, b, w), "calls blend_two_reference"),
        ("the real parts by the library's nlerp, which takes the short way", nlerp_decides_the_side, "short way round for you"),
        ("the library's nlerp asked which side b is on", nlerp_asked_the_side, "short way round for you"),
    ],
}

(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)  # fmt: skip


def test_shift_then_turn_accepts_minus_sigma_and_the_printed_digits_and_names_scipys_order(capsys):
    assert chapter.check_shift_then_turn(SHIFT_THEN_TURN.round(4)) is True  # typed as printed
    capsys.readouterr()
    assert chapter.check_shift_then_turn(-SHIFT_THEN_TURN) is True
    assert "−σ is the same motion" in capsys.readouterr().out
    assert chapter.check_shift_then_turn(np.r_[QUARTER_TURN_Z, qe.multiply(QUARTER_TURN_Z, SHIFT_AS_QUATERNION)]) is False
    assert "needs the half" in capsys.readouterr().out
    scipy_order = np.r_[SHIFT_THEN_TURN[1:4], SHIFT_THEN_TURN[0], SHIFT_THEN_TURN[5:], SHIFT_THEN_TURN[4]]
    assert chapter.check_shift_then_turn(scipy_order) is False
    assert "scalar last" in capsys.readouterr().out


def test_shift_then_turn_is_the_product_of_the_turn_after_the_shift():
    shift = np.r_[1.0, 0, 0, 0, 0, 1, 0, 0.5]  # 1 + ε ½ (0, 2, 0, 1)
    turn = np.r_[QUARTER_TURN_Z, np.zeros(4)]
    assert np.allclose(dq.multiply(turn, shift), SHIFT_THEN_TURN)
    scipy = (RigidTransform.from_rotation(Rotation.from_rotvec([0, 0, np.pi / 2])) * RigidTransform.from_translation([2, 0, 1]))
    assert np.allclose(scipy.as_matrix(), dq.to_matrix(SHIFT_THEN_TURN))
    # the shift has a part along the axis, so that the slip ½ t q* is not the answer (for a shift across the axis it would be)
    assert not np.allclose(qe.multiply(SHIFT_AS_QUATERNION, qe.conjugate(QUARTER_TURN_Z)), qe.multiply(QUARTER_TURN_Z, SHIFT_AS_QUATERNION))
    across = np.array([0.0, 2, 0, 0])
    assert np.allclose(qe.multiply(across, qe.conjugate(QUARTER_TURN_Z)), qe.multiply(QUARTER_TURN_Z, across))


def test_shift_of_is_refused_for_a_library_call_written_any_way(capsys):
    def nested(r, d):
        def inner():
            return dq.to_matrix(np.r_[r, d])[:3, 3]

        return inner()

    assert chapter.check_shift_of(nested) is False
    assert "to_matrix" in capsys.readouterr().out
    assert chapter.check_shift_of(lambda r, d: dq.transform_point(np.r_[r, d], np.zeros(3))) is False
    assert "transform_point" in capsys.readouterr().out


def test_shift_of_accepts_the_quaternion_level_answers(capsys):
    for right in (lambda r, d: 2 * qe.multiply(d, qe.conjugate(r))[1:],
                  lambda r, d: (qe.multiply(d, qe.conjugate(r)) - qe.multiply(r, qe.conjugate(d)))[1:],  # the chapter's d r* − r d*, at p = 0
                  lambda r, d: qe.to_matrix(r) @ (2 * qe.multiply(qe.conjugate(r), d)[1:]),  # R (Rᵀ t): the quaternion's to_matrix turns
                  lambda r, d: qe.rotate(r, 2 * qe.multiply(qe.conjugate(r), d)[1:]),
                  lambda r, d: 2 * qe.multiply(d, qe.inverse(r))[1:],
                  lambda r, d: 2 * (qe.Quaternion(*d) * qe.Quaternion(*r).conjugate()).components[1:]):
        assert chapter.check_shift_of(right) is True
    assert capsys.readouterr().out.count("✅") == 6


def test_shift_of_cases_include_a_half_turn_and_no_turn():
    names = [name for name, _ in chapter._shift_cases()]
    assert any("w = 0" in n for n in names) and any("no turn" in n for n in names)
    for _, (r, d) in chapter._shift_cases():
        assert np.isclose(np.dot(r, r), 1) and np.isclose(np.dot(r, d), 0)  # each a unit dual quaternion
        t = RigidTransform.from_dual_quat(np.r_[r, d], scalar_first=True).translation
        assert np.allclose(chapter.shift_of_reference(r, d), t)


# --- derive -------------------------------------------------------------------------------------

W, PHI = sp.symbols("w phi", real=True)


@pytest.mark.parametrize(
    "right",
    [
        sp.sqrt(1 - 2 * W * (1 - W) * (1 - sp.cos(PHI))),
        sp.sqrt((1 - W) ** 2 + W**2 + 2 * W * (1 - W) * sp.cos(PHI)),
        sp.Abs(1 - W + W * sp.exp(sp.I * PHI)),
        sp.sqrt((1 - W + W * sp.cos(PHI)) ** 2 + (W * sp.sin(PHI)) ** 2),
        "sqrt(1 - 4*w*(1 - w)*sin(phi/2)**2)",
        sp.sqrt(1 - 2 * sp.Symbol("w") * (1 - sp.Symbol("w")) * (1 - sp.cos(sp.Symbol("phi")))),
    ],
    ids=["chapter", "expanded", "complex", "components", "string", "symbols-not-declared-real"],
)
def test_lbs_radius_accepts_every_equal_form(right, capsys):
    assert chapter.check_lbs_radius(right) is True
    assert "✅" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("wrong", "words"),
    [
        (sp.Abs(sp.cos(PHI / 2)), "w = ½ only"),
        (1 - W + W * sp.cos(PHI), "along the point's own direction"),
        (sp.Abs(sp.cos(W * PHI)), "where the ½"),
        (sp.Abs(sp.cos(PHI)), "θ for θ/2"),
        (sp.cos(PHI / 2), "without |·|"),
        (1 - 2 * W * (1 - W) * (1 - sp.cos(PHI)), "the square of the radius"),
        (sp.cos(PHI / 2) * W, "not equal"),
    ],
)
def test_lbs_radius_names_each_mistake(wrong, words, capsys):
    assert chapter.check_lbs_radius(wrong) is False
    out = capsys.readouterr().out
    assert "❌" in out and words in out, out


def test_lbs_radius_is_quiet_untried_and_refuses_unknown_symbols(capsys):
    assert chapter.check_lbs_radius(...) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_lbs_radius(sp.Symbol("w") + sp.Symbol("theta")) is False
    assert "does not define" in capsys.readouterr().out
    assert chapter.check_lbs_radius("sqrt(") is False


def test_the_derived_radius_is_what_lbs_does_to_a_ring():
    points, _ = skinning.cylinder_mesh(rings=2, segments=8)
    twist, weight = 2.2, 0.3
    matrices, _ = skinning.twisted_bones(twist)
    weights = np.tile([1 - weight, weight], (len(points), 1))
    moved = skinning.linear_blend_skinning(points, weights, matrices)
    ring = np.isclose(points[:, 0], 0)  # the ring at x = 0: twisted about the x axis, centre on it
    kept = np.linalg.norm(moved[ring, 1:], axis=1) / skinning.ARM_RADIUS
    assert np.allclose(kept, np.sqrt(1 - 2 * weight * (1 - weight) * (1 - np.cos(twist))))


# --- predict ------------------------------------------------------------------------------------


def test_flip_prediction_reveals_the_short_way_round_whatever_was_chosen(capsys):
    assert chapter.check_flip_prediction(" B") is True
    assert "short way" in capsys.readouterr().out
    for wrong in ("a", "c"):
        assert chapter.check_flip_prediction(wrong) is False
        assert "−170°" in capsys.readouterr().out
    assert chapter.check_flip_prediction("d") is False
    assert chapter.check_flip_prediction(...) is None
    assert capsys.readouterr().out.count("\n") == 1  # only the "choose one of" line


def test_the_dqs_joint_turns_by_minus_85_degrees_at_a_twist_of_190():
    lbs, dqs = chapter.skinned_arm(chapter.FLIP_TWIST_DEGREES)
    assert np.isclose(chapter.joint_ring_turn_degrees(dqs), -85)
    assert np.isclose(chapter.joint_radius_kept(dqs), 1)
    _, just_below = chapter.skinned_arm(175)
    assert np.isclose(chapter.joint_ring_turn_degrees(just_below), 87.5)


# --- debug --------------------------------------------------------------------------------------


def test_blend_two_accepts_every_right_repair(capsys):
    assert chapter.check_blend_two(fixed_blend) is True
    assert chapter.check_blend_two(lambda a, b, w: fixed_blend(a, -b, w)) is True  # b given either way round
    assert chapter.check_blend_two(lambda a, b, w: -fixed_blend(a, b, w)) is True  # −σ: the same motion
    assert "every case" in capsys.readouterr().out
    assert chapter.check_blend_two(lambda a, b, w: 3 * fixed_blend(a, b, w)) is False  # the same motion, but not normalised
    assert "not 1" in capsys.readouterr().out


def test_blend_two_names_the_missing_and_the_backwards_sign_test(capsys):
    assert chapter.check_blend_two(chapter.blend_two_unaligned) is False
    assert "σ and −σ are one motion" in capsys.readouterr().out
    assert chapter.check_blend_two(chapter.blend_two_aligned_backwards) is False
    assert "flip it only when r_a · r_b < 0" in capsys.readouterr().out

    assert chapter.check_blend_two(chapter.blend_two_scalar_parts_only) is False
    out = capsys.readouterr().out
    assert "160°" in out and "scalar parts alone" in out


def test_blend_two_is_quiet_untried_and_reports_a_crash_in_one_line(capsys):
    def untouched(a, b, weight): ...

    assert chapter.check_blend_two(untouched) is None
    assert chapter.check_blend_two(...) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_blend_two(lambda a, b, w: 1 / 0) is False
    assert "ZeroDivisionError" in capsys.readouterr().out
    assert chapter.check_blend_two(lambda a, b, w: a[:4]) is False
    assert "should return" in capsys.readouterr().out
    assert chapter.check_blend_two("not a function") is False


def test_the_first_blend_case_passes_the_bug_so_the_others_expose_it():
    first, *others = chapter.BLEND_CASES
    right, buggy = chapter._as_motion(chapter.blend_two_reference), chapter._as_motion(chapter.blend_two_unaligned)
    assert np.allclose(right(*first[1]), buggy(*first[1]))
    assert all(not np.allclose(right(*args), buggy(*args)) for _, args in others)


# --- the arm, the screw and the demo --------------------------------------------------------------


def test_the_demo_arm_is_light_and_has_a_ring_at_the_joint():
    assert chapter.ARM_POINTS.shape == (13 * 16, 3) and len(chapter.ARM_QUADS) == 12 * 16
    assert np.isclose(chapter.ARM_POINTS[:, 0], skinning.JOINT_X).sum() == 16
    assert np.allclose(chapter.ARM_WEIGHTS[np.isclose(chapter.ARM_POINTS[:, 0], 1)], 0.5)


@pytest.mark.parametrize("degrees", [0, 60, 90, 150, 180, 270, 360])
def test_lbs_keeps_cos_half_the_twist_of_the_joint_and_dqs_all_of_it(degrees):
    lbs, dqs = chapter.skinned_arm(degrees)
    assert np.isclose(chapter.joint_radius_kept(lbs), abs(np.cos(np.deg2rad(degrees) / 2)), atol=1e-12)
    assert np.isclose(chapter.joint_radius_kept(dqs), 1)


def test_the_two_screw_paths_turn_alike_but_carry_the_origin_apart():
    times = np.linspace(0, 1, 11)
    by_screw, by_parts = chapter.screw_paths(chapter.screw_example(), times)
    assert np.allclose(np.abs(qe.dot(by_screw[:, :4], by_parts[:, :4])), 1)
    assert np.allclose(by_screw[[0, -1]], by_parts[[0, -1]])  # the same ends
    gap = np.linalg.norm(dq.transform_point(by_screw, np.zeros(3)) - dq.transform_point(by_parts, np.zeros(3)), axis=1)
    assert gap.max() > 0.7
    axis, moment, angle, slide = dq.screw_parameters(chapter.screw_example())
    assert np.allclose(axis, [0, 0, 1]) and np.isclose(angle, np.deg2rad(150)) and np.isclose(slide, 0.5)
    assert np.allclose(np.cross(chapter.SCREW_POINT, axis), moment)


def test_screw_figure_draws_its_paths_and_legend():
    figure = chapter.draw_screw_paths()
    assert len(figure.axes) == 2 and all(ax.has_data() for ax in figure.axes)
    assert [t.get_text() for t in figure.legends[0].get_texts()][1] == "path of the F's origin"


def test_animation_has_a_frame_per_step():
    animation = chapter.animate_twist(frames=3)
    html = animation.to_jshtml()
    assert html.count("data:image/png;base64") >= 3


def test_skinning_demo_is_two_panels_whose_titles_state_the_measured_radius():
    figure = chapter.draw_skinning(90)
    assert len(figure.axes) == 2
    titles = [ax.get_title() for ax in figure.axes]
    assert "71%" in titles[0] and "100%" in titles[1]


# --- the random claims of the chapter, for every seed ---------------------------------------------


def random_motions(seed, count):
    rng = np.random.default_rng(seed)
    return dq.from_rotation_translation(qe.normalize(rng.normal(size=(count, 4))), rng.normal(size=(count, 3))), rng


def test_a_motion_moves_a_point_as_scipy_does_and_composes_right_factor_first_for_every_seed():
    for seed in SEEDS:
        (first, then), rng = random_motions(seed, 2)
        p = rng.normal(size=3)
        a, b = RigidTransform.from_dual_quat(first, scalar_first=True), RigidTransform.from_dual_quat(then, scalar_first=True)
        assert np.allclose(dq.transform_point(first, p), a.apply(p))
        assert np.allclose(dq.to_matrix(dq.multiply(then, first)), (b * a).as_matrix())
        assert not np.allclose(dq.to_matrix(dq.multiply(first, then)), (b * a).as_matrix())  # the order matters


def test_sclerp_ignores_the_origin_and_slerp_plus_lerp_does_not_for_every_seed():
    g = dq.from_rotation_translation(qe.IDENTITY, [3.0, -1.0, 2.0])

    def moved(sigma):
        return dq.multiply(dq.multiply(g, sigma), dq.conjugate(g))

    def slerp_and_lerp(a, b, t):
        (qa, ta), (qb, tb) = dq.to_rotation_translation(a), dq.to_rotation_translation(b)
        return dq.from_rotation_translation(qe.slerp(qa, qb, t), (1 - t) * ta + t * tb)

    smallest_difference = np.inf
    for seed in SEEDS:
        (start, end), _ = random_motions(seed, 2)
        there = dq.to_matrix(moved(dq.sclerp(start, end, 0.37)))
        assert np.allclose(there, dq.to_matrix(dq.sclerp(moved(start), moved(end), 0.37)))
        parts = dq.to_matrix(moved(slerp_and_lerp(start, end, 0.37))) - dq.to_matrix(slerp_and_lerp(moved(start), moved(end), 0.37))
        smallest_difference = min(smallest_difference, np.abs(parts).max())
    assert smallest_difference > 1e-6  # "in general another path": for every seed, by far more than rounding


# --- the bent elbow -------------------------------------------------------------------------------


@pytest.mark.parametrize("bend", [30, 60, 90, 120, 150])
def test_blending_turn_and_shift_apart_moves_the_joint_by_one_minus_cos_half_the_bend(bend):
    lbs, dqs, apart = chapter.bent_arm(bend)
    joint = np.array([skinning.JOINT_X, 0, 0])
    ring = np.isclose(chapter.ARM_POINTS[:, 0], skinning.JOINT_X)
    assert np.isclose(np.linalg.norm(apart[ring].mean(axis=0) - joint), skinning.JOINT_X * (1 - np.cos(np.deg2rad(bend) / 2)))
    for arm in (lbs, dqs):
        assert np.allclose(arm[ring].mean(axis=0), joint)


@pytest.mark.parametrize("bend", [30, 60, 90, 120, 150])
def test_dqs_keeps_each_vertex_distance_from_the_hinge_and_bulges_more_than_lbs(bend):
    lbs, dqs, _ = chapter.bent_arm(bend)
    points, joint = chapter.ARM_POINTS, np.array([skinning.JOINT_X, 0, 0])
    assert np.allclose(np.linalg.norm((dqs - joint)[:, :2], axis=1), np.linalg.norm((points - joint)[:, :2], axis=1))
    out_dqs, out_lbs = (chapter.distance_outside_bones(arm, bend).max() for arm in (dqs, lbs))
    assert out_dqs > out_lbs and out_dqs > 0.05 * skinning.ARM_RADIUS


@pytest.mark.parametrize("bend", [30, 60, 90, 120, 150])
def test_dqs_bulges_only_where_a_vertex_was_farther_than_the_radius_from_the_joint(bend):
    """The text's reason for the bulge: DQS keeps each vertex's distance from the joint; the joint ring's is r, its neighbours' more."""
    _, dqs, _ = chapter.bent_arm(bend)
    points, joint = chapter.ARM_POINTS, np.array([skinning.JOINT_X, 0, 0])
    from_joint = np.linalg.norm(points - joint, axis=1)
    assert np.allclose(np.linalg.norm(dqs - joint, axis=1), from_joint)
    stands_out = chapter.distance_outside_bones(dqs, bend) > 1e-12
    ring = np.isclose(points[:, 0], skinning.JOINT_X)
    assert stands_out.any() and not stands_out[ring].any() and np.all(from_joint[stands_out] > skinning.ARM_RADIUS)
    assert np.all(points[stands_out, 1] < 1e-12)  # the outer half of the arm: the bend turns towards +y


def test_the_bulge_on_a_fine_mesh_is_the_one_the_text_states():
    points, _ = skinning.cylinder_mesh(rings=241, segments=256)
    lbs, dqs, _ = chapter.bent_skin(points, skinning.joint_weights(points, width=chapter.BLEND_WIDTH), 90)
    out_lbs, out_dqs = (chapter.distance_outside_bones(arm, 90) for arm in (lbs, dqs))
    assert np.isclose(out_dqs.max(), 0.052, atol=5e-4) and np.isclose(-out_lbs.min(), 0.128, atol=5e-4)
    # SciPy, for the fine mesh too
    matrices, _ = skinning.bent_bones(np.pi / 2)
    bones = RigidTransform.from_matrix(matrices)
    dual = bones.as_dual_quat(scalar_first=True)
    dual[dual[:, :4] @ dual[0, :4] < 0] *= -1
    weights = skinning.joint_weights(points, width=chapter.BLEND_WIDTH)
    assert np.allclose(RigidTransform.from_dual_quat(weights @ dual, scalar_first=True).apply(points), dqs)


def test_blend_apart_is_rigid_where_one_bone_holds_all_the_weight():
    matrices, dqs = skinning.bent_bones(np.deg2rad(70))
    points = np.array([[0.2, 0.1, -0.2], [1.8, -0.2, 0.1]])
    weights = np.array([[1.0, 0.0], [0.0, 1.0]])
    expected = np.stack([points[0], RigidTransform.from_matrix(matrices[1]).apply(points[1])])
    assert np.allclose(chapter.blend_apart(points, weights, dqs), expected)


def test_bent_arm_figure_has_three_panels_and_names_every_mark():
    figure = chapter.draw_bent_arm()
    assert len(figure.axes) == 3
    labels = [t.get_text() for t in figure.legends[0].get_texts()]
    assert {"the bones' axes", "the bones' tubes (radius 0.25)", "the joint (fixed by both bones)", "the joint ring's centre"} <= set(labels)
    assert all(len(ax.collections) >= 2 for ax in figure.axes)  # the skin, and the tubes' outline the "out" and "in" are measured from
    assert "off by 0.293" in figure.axes[2].get_title() and "out 0.045" in figure.axes[1].get_title()


# --- DQS is not constant-speed in the weights -----------------------------------------------------


def test_dqs_gives_a_quarter_weight_less_than_a_quarter_of_a_150_degree_twist(capsys):
    turned = chapter.dqs_turn_degrees(0.25, 150)
    assert np.isclose(turned, 33.0, atol=0.05)
    by_nlerp = Rotation.from_quat(0.75 * np.r_[0, 0, 0, 1] + 0.25 * Rotation.from_rotvec([np.deg2rad(150), 0, 0]).as_quat())
    assert np.isclose(np.rad2deg(by_nlerp.magnitude()), turned)  # SciPy: nlerp of the two turns
    by_slerp = Slerp([0, 1], Rotation.from_rotvec([[0, 0, 0], [np.deg2rad(150), 0, 0]]))(0.25)
    assert np.isclose(np.rad2deg(by_slerp.magnitude()), 37.5)
    assert chapter.check_speed_prediction("b") is True
    assert "33.0°" in capsys.readouterr().out
    for weight in (0.1, 0.25, 0.4):  # less than its share on the upper arm's side, at every twist up to a half turn
        for twist in (30, 90, 150, 179):
            assert chapter.dqs_turn_degrees(weight, twist) < weight * twist
            assert chapter.dqs_turn_degrees(1 - weight, twist) > (1 - weight) * twist  # and more on the forearm's side
    assert np.isclose(chapter.dqs_turn_degrees(0.75, 150), 117.0, atol=0.05)  # the Solutions' "¾ gives 117.0°"
