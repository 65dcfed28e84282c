"""Each checker accepts the right answer (and −q for rotations), names the common mistake,
and is quiet when the exercise has not been tried."""

import numpy as np
import pytest

import quatedu as qe
from quatedu import checks, drift

D = np.deg2rad
QX, QZ = qe.from_axis_angle([1, 0, 0], D(90)), qe.from_axis_angle([0, 0, 1], D(90))
Q45Z = qe.from_axis_angle([0, 0, 1], D(45))
RX, RZ = qe.to_matrix(QX), qe.to_matrix(QZ)
C30, S30 = np.cos(D(30)), np.sin(D(30))

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (checks.scalar_first, Q45Z, True, np.roll(Q45Z, -1), "scalar-last"),
    (checks.first_x_then_z, qe.multiply(QZ, QX), True, qe.multiply(QX, QZ), "applies qz first"),
    (checks.thirty_degrees_about_y, qe.from_axis_angle([0, 1, 0], D(30)), True, qe.from_axis_angle([0, 1, 0], 30), "as radians"),
    (checks.turn_by_sixty, np.exp(1j * np.pi / 3), False, np.exp(-1j * np.pi / 3), "−60°"),
    (checks.composed_angle, 90, False, 2000, "add"),
    (checks.rotation_matrix_30, [[C30, -S30], [S30, C30]], False, [[C30, S30], [-S30, C30]], "transpose"),
    (checks.product_by_hand, [-60, 12, 30, 24], False, [-60, 20, 14, 32], "q p"),
    (checks.inverse_of_one_plus_i_j_k, [0.25, -0.25, -0.25, -0.25], False, [1, -1, -1, -1], "conjugate"),
    (checks.norm_of_1234, np.sqrt(30), False, 30, "squared norm"),
    (checks.quarter_turn_about_y, qe.from_axis_angle([0, 1, 0], D(90)), True, [0, 0, 1, 0], "θ/2"),
    (checks.x_turned_by_third_turn, [0, 1, 0], False, [0, 0, 1], "other way"),
    (checks.length_is_kept, [0, 3, 0], False, [0, 1, 0], "normalised"),
    (checks.first_x_then_z_matrix, RZ @ RX, False, RX @ RZ, "applies Rz first"),
    (checks.zyx_by_hand, qe.from_euler([40, 30, 20], "ZYX", degrees=True), True,
     qe.multiply(qe.from_axis_angle([1, 0, 0], D(20)),
                 qe.multiply(qe.from_axis_angle([0, 1, 0], D(30)), qe.from_axis_angle([0, 0, 1], D(40)))),
     "extrinsic order"),
    (checks.extrinsic_partner_of_zxy, "yxz", False, "zxy", "reverses the order"),
    (checks.tutorial_from_euler, qe.from_euler([20, 10, 30], "ZYX", degrees=True), True,
     qe.from_euler([10, 20, 30], "ZYX", degrees=True), "argument order"),
    (checks.det_at_pitch_60, -0.5, False, np.sin(D(60)), "cos(pitch)"),
    (checks.locked_pitches, [90, -90], False, [0], "as far from gimbal lock"),
    (checks.angles_at_lock, [20, 90, 0], False, [40, 90, 0], "yaw − roll"),
    (checks.local_yaw_when_pitched_up,
     qe.multiply(qe.from_euler([0, -90, 0], "ZYX", degrees=True), qe.from_axis_angle([0, 0, 1], D(30))), True,
     qe.multiply(qe.from_axis_angle([0, 0, 1], D(30)), qe.from_euler([0, -90, 0], "ZYX", degrees=True)), "roll axis"),
    (checks.short_way_midpoint, qe.from_axis_angle([0, 0, 1], D(10.5)), True,
     qe.slerp([1, 0, 0, 0], -qe.from_axis_angle([0, 0, 1], D(21)), 0.5, shortest=False), "long way"),
    (checks.nlerp_midpoint_speed_ratio, 4 / np.pi, False, 1.0, "slerp's ratio"),
    (checks.scale_turn_move, [1, 2], False, [2, 1], "applied right to left"),
    (checks.normal_after_scaling, np.array([0.5, -1]) / np.linalg.norm([0.5, -1]), False,
     np.array([2, -1]) / np.linalg.norm([2, -1]), "inverse transpose"),
    (checks.opengl_translation_index, 12, False, 3, "column-major"),
    (checks.renormalised, qe.normalize([1.001, 0.002, 0.003, 0.004]), True,
     np.array([1.001, 0.002, 0.003, 0.004]) / np.sum(np.square([1.001, 0.002, 0.003, 0.004])), "|q|²"),
    (checks.nearest_rotation_of_drifted, drift.nearest_rotation(checks.drifted_matrix()), False,
     drift.gram_schmidt(checks.drifted_matrix()), "Gram–Schmidt"),
    (checks.half_turn_about_z, [0, 0, 0, 1], True, [np.nan] * 4, "naive trace formula"),
    (checks.point_in_camera_coordinates, [1, 0, -5], False, [1, 0, 5], "negative z"),
    (checks.forward_after_local_yaw, [-1, 0, 0], False, [1, 0, 0], "to the left"),
    (checks.tutorial_world_space_roll,
     qe.multiply(qe.from_axis_angle([1, 2, 3], 0.7), qe.from_axis_angle([0, 0, 1], 0.4)), True,
     qe.multiply(qe.from_axis_angle([0, 0, 1], 0.4), qe.from_axis_angle([1, 2, 3], 0.7)), "world's z"),
    (checks.arcball_drag_up_30, qe.from_axis_angle([-1, 0, 0], D(60)), True, qe.from_axis_angle([1, 0, 0], D(60)), "p1 p0*"),
    (checks.bell_height, 0.625, False, 0.6, "hyperbola"),
]
IDS = [case[0].__name__ for case in CASES]


@pytest.mark.parametrize("checker, right, about_rotation, wrong, words", CASES, ids=IDS)
def test_checker_accepts_the_right_answer(checker, right, about_rotation, wrong, words, capsys):
    assert checker(right) is True
    assert "✅" in capsys.readouterr().out


@pytest.mark.parametrize("checker, right, about_rotation, wrong, words", CASES, ids=IDS)
def test_rotation_checkers_accept_minus_q(checker, right, about_rotation, wrong, words):
    if about_rotation:
        assert checker(-np.asarray(right)) is True


@pytest.mark.parametrize("checker, right, about_rotation, wrong, words", CASES, ids=IDS)
def test_checker_names_the_common_mistake(checker, right, about_rotation, wrong, words, capsys):
    assert checker(wrong) is False
    out = capsys.readouterr().out
    assert "❌" in out and words in out


@pytest.mark.parametrize("checker, right, about_rotation, wrong, words", CASES, ids=IDS)
def test_checker_is_quiet_when_untried(checker, right, about_rotation, wrong, words, capsys):
    assert checker(...) is None
    assert capsys.readouterr().out == ""


@pytest.mark.parametrize("checker, right, about_rotation, wrong, words", CASES, ids=IDS)
def test_checker_rejects_nonsense_without_crashing(checker, right, about_rotation, wrong, words, capsys):
    assert checker("not a number") is False
    assert "❌" in capsys.readouterr().out


def test_slerp_checker_accepts_a_correct_slerp_and_names_the_usual_mistakes(capsys):
    def long_way(q0, q1, t):
        return qe.slerp(q0, q1, t, shortest=False)

    assert checks.slerp_from_formula(qe.slerp) is True
    assert checks.slerp_from_formula(long_way) is False
    assert "long way" in capsys.readouterr().out
    assert checks.slerp_from_formula(qe.nlerp) is False
    assert "that is nlerp" in capsys.readouterr().out
    assert checks.slerp_from_formula(lambda q0, q1, t: 1 / 0) is False
    assert "ZeroDivisionError" in capsys.readouterr().out
    assert checks.slerp_from_formula(...) is None

    def stub(q0, q1, t): ...

    assert checks.slerp_from_formula(stub) is None
    assert capsys.readouterr().out == ""
