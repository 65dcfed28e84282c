"""Interpolation: lerp, nlerp, slerp, squad; against SciPy's Slerp, and the singular cases."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from named_quaternions import IDENTITY, random_quaternions, same_rotation, unit_quaternions
from scipy.spatial.transform import Rotation, Slerp

import quatedu as qe

QUARTER_TURN_Z = qe.from_axis_angle([0, 0, 1], np.pi / 2)
HALF_TURN_Z = np.array([0.0, 0.0, 0.0, 1.0])


def turned_angle(p, q):
    """The angle of the rotation from p to q, in [0, pi]."""
    return qe.to_axis_angle(qe.multiply(q, qe.conjugate(p)))[1]


def test_lerp_leaves_the_sphere_in_the_middle():
    assert np.isclose(qe.norm(qe.lerp(IDENTITY, HALF_TURN_Z, 0.5)), np.cos(np.pi / 4))


def test_nlerp_and_slerp_stay_on_the_sphere(rng):
    q0, q1 = random_quaternions(rng, 100), random_quaternions(rng, 100)
    t = rng.uniform(0, 1, 100)
    assert np.allclose(qe.norm(qe.nlerp(q0, q1, t)), 1)
    assert np.allclose(qe.norm(qe.slerp(q0, q1, t)), 1)


def test_slerp_is_exact_at_the_ends(rng):
    q0, q1 = random_quaternions(rng, 100), random_quaternions(rng, 100)
    q1 = np.where(np.sum(q0 * q1, -1, keepdims=True) < 0, -q1, q1)
    assert np.array_equal(qe.slerp(q0, q1, 0.0), q0)
    assert np.array_equal(qe.slerp(q0, q1, 1.0), q1)
    assert np.array_equal(qe.slerp(q0, q1, 1.0, shortest=False), q1)


def test_slerp_turns_at_constant_speed():
    t = np.linspace(0, 1, 11)
    path = qe.slerp(IDENTITY, qe.from_axis_angle([1, 1, 0], 2.0), t)
    steps = turned_angle(path[:-1], path[1:])
    assert np.allclose(steps, 0.2)


def test_nlerp_is_faster_in_the_middle_by_four_over_pi():
    # a 180° turn: nlerp's speed at t = 1/2 is 4/pi times the mean (Shoemake)
    h = 1e-6
    middle = turned_angle(qe.nlerp(IDENTITY, HALF_TURN_Z, 0.5 - h), qe.nlerp(IDENTITY, HALF_TURN_Z, 0.5 + h))
    assert np.isclose(middle / (2 * h) / np.pi, 4 / np.pi, rtol=1e-6)


def test_slerp_two_forms_agree(rng):
    q0, q1 = random_quaternions(rng, 300), random_quaternions(rng, 300)
    t = rng.uniform(-0.5, 1.5, 300)
    assert np.allclose(qe.slerp(q0, q1, t), qe.slerp_by_powers(q0, q1, t))
    assert np.allclose(qe.slerp(q0, q1, t, shortest=False), qe.slerp_by_powers(q0, q1, t, shortest=False))


def test_slerp_sine_formula(rng):
    q0, q1 = random_quaternions(rng, 300), random_quaternions(rng, 300)
    q1 = np.where(np.sum(q0 * q1, -1, keepdims=True) < 0, -q1, q1)
    t = rng.uniform(0, 1, (300, 1))
    omega = np.arccos(np.sum(q0 * q1, -1, keepdims=True))
    expected = (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)
    assert np.allclose(qe.slerp(q0, q1, t[:, 0]), expected)


def test_slerp_midpoint_is_the_normalised_sum():
    assert np.allclose(qe.slerp(IDENTITY, HALF_TURN_Z, 0.5), [np.sqrt(0.5), 0, 0, np.sqrt(0.5)])


def test_slerp_matches_scipy(rng):
    keys = random_quaternions(rng, 2)
    times = np.linspace(0, 1, 25)
    theirs = Slerp([0, 1], Rotation.from_quat(keys, scalar_first=True))(times).as_quat(scalar_first=True)
    assert same_rotation(qe.slerp(keys[0], keys[1], times), theirs, atol=1e-12)


def test_shortest_path_and_the_long_way():
    step = qe.from_axis_angle([0, 0, 1], np.deg2rad(21))
    # -step is the same rotation; the long way from the identity to it turns 339°
    long_way = qe.slerp(IDENTITY, -step, np.linspace(0, 1, 101), shortest=False)
    short_way = qe.slerp(IDENTITY, -step, np.linspace(0, 1, 101))
    assert np.isclose(np.rad2deg(np.sum(turned_angle(long_way[:-1], long_way[1:]))), 339)
    assert np.isclose(np.rad2deg(np.sum(turned_angle(short_way[:-1], short_way[1:]))), 21)


@given(unit_quaternions, st.floats(0, 1))
def test_nearly_equal_inputs_are_finite_and_right(q, t):
    nearly = qe.normalize(q + 1e-13 * np.array([0.3, -0.2, 0.1, 0.4]))
    result = qe.slerp(q, nearly, t)
    assert np.all(np.isfinite(result))
    assert np.allclose(result, q, atol=1e-12)
    assert np.array_equal(qe.slerp(q, q, t), q) or np.allclose(qe.slerp(q, q, t), q, atol=1e-15)


def test_antipodal_inputs():
    q0 = qe.from_axis_angle([1, 2, 3], 0.4)
    # the shortest path between q and -q: stand still, it is one rotation
    still = qe.slerp(q0, -q0, np.linspace(0, 1, 5))
    assert np.allclose(still, q0)
    # the long way: a full 360° turn about the body's own x axis, at constant speed
    full_turn = qe.slerp(q0, -q0, np.linspace(0, 1, 9), shortest=False)
    assert np.all(np.isfinite(full_turn))
    assert np.allclose(full_turn[-1], -q0)
    assert np.allclose(full_turn[4], qe.multiply(q0, [0, 1, 0, 0]))
    assert np.allclose(turned_angle(full_turn[:-1], full_turn[1:]), np.pi / 4)


def test_nearly_antipodal_long_way_is_accurate():
    q0 = qe.from_axis_angle([0, 1, 0], 0.3)
    q1 = -qe.normalize(q0 + 1e-9 * np.array([0, 0, 0, 1]))
    path = qe.slerp(q0, q1, np.linspace(0, 1, 5), shortest=False)
    assert np.allclose(qe.norm(path), 1, atol=1e-15)
    assert np.allclose(path[-1], q1)


def test_t_broadcasting():
    assert qe.slerp(IDENTITY, QUARTER_TURN_Z, np.linspace(0, 1, 7)).shape == (7, 4)
    batch = np.stack([IDENTITY] * 3)
    assert qe.slerp(batch, batch, 0.5).shape == (3, 4)
    assert qe.slerp(batch, batch, np.linspace(0, 1, 5)[:, None]).shape == (5, 3, 4)


def test_zero_quaternion_cannot_be_interpolated():
    with pytest.raises(ValueError, match="zero quaternion"):
        qe.slerp([0, 0, 0, 0], IDENTITY, 0.5)


# --- squad ------------------------------------------------------------------------------


def keys_about_varied_axes():
    axes = [[0, 0, 1], [1, 0, 0], [0, 1, 1], [1, 1, 0], [0, 0, 1]]
    angles = [0.0, 0.8, 1.7, 2.4, 0.9]
    return qe.from_axis_angle(axes, angles)


def test_squad_passes_through_every_key():
    keys = keys_about_varied_axes()
    assert same_rotation(qe.squad(keys, np.arange(len(keys))), keys, atol=1e-12)


def angular_velocity(path, dt):
    step = qe.multiply(path[1:], qe.conjugate(path[:-1]))
    step = np.where(step[:, :1] < 0, -step, step)
    return 2 * qe.log(step)[:, 1:] / dt


def test_squad_angular_velocity_is_continuous_at_keys_unlike_piecewise_slerp():
    keys = keys_about_varied_axes()
    h = 1e-5
    for key in (1, 2, 3):
        t = np.array([key - 2 * h, key - h, key + h, key + 2 * h])
        squad_path = qe.squad(keys, t)
        omega = angular_velocity(squad_path, h)
        assert np.linalg.norm(omega[0] - omega[2]) < 1e-3
        segment = [qe.slerp(keys[key - 1], keys[key], 1 - 2 * h), qe.slerp(keys[key - 1], keys[key], 1 - h),
                   qe.slerp(keys[key], keys[key + 1], h), qe.slerp(keys[key], keys[key + 1], 2 * h)]
        jump = angular_velocity(np.array(segment), h)
        assert np.linalg.norm(jump[0] - jump[2]) > 0.1


def test_squad_with_two_keys_is_slerp():
    keys = qe.from_axis_angle([[0, 0, 1], [1, 0, 0]], [0.3, 1.2])
    t = np.linspace(0, 1, 9)
    assert np.allclose(qe.squad(keys, t), qe.slerp(keys[0], keys[1], t))


def test_squad_bad_input():
    with pytest.raises(ValueError, match="n >= 2"):
        qe.squad([IDENTITY], 0.0)
    with pytest.raises(ValueError, match=r"t must lie in \[0, 4\]"):
        qe.squad(keys_about_varied_axes(), 4.5)


def test_angular_speed_of_nlerp_for_a_half_turn_matches_shoemake():
    t = np.linspace(0, 1, 100001)
    speed, middle = qe.angular_speed(qe.nlerp(IDENTITY, HALF_TURN_Z, t), t)
    mean = np.pi  # 180° over t in [0, 1]
    assert np.isclose(np.interp(0.5, middle, speed) / mean, 4 / np.pi, rtol=1e-6)
    assert np.isclose(speed[0] / mean, 2 / np.pi, rtol=1e-3)


def test_nlerp_angle_error_for_a_half_turn():
    t = np.linspace(0, 1, 200001)
    slerp_angle = np.degrees(qe.angle_between(IDENTITY, qe.slerp(IDENTITY, HALF_TURN_Z, t)))
    nlerp_angle = np.degrees(qe.angle_between(IDENTITY, qe.nlerp(IDENTITY, HALF_TURN_Z, t)))
    assert np.isclose(nlerp_angle[50000], 36.87, atol=0.01) and np.isclose(slerp_angle[50000], 45)
    error = slerp_angle - nlerp_angle
    worst = np.argmax(error[: len(t) // 2])
    assert np.isclose(error[worst], 8.149, atol=1e-3) and np.isclose(t[worst], 0.239, atol=1e-3)


def test_angle_between_ignores_sign_and_length():
    q = qe.from_axis_angle([1, 2, 3], 0.7)
    assert np.isclose(qe.angle_between(IDENTITY, q), 0.7)
    assert np.isclose(qe.angle_between(-2 * IDENTITY, 3 * q), 0.7)


def test_nlerp_through_zero_is_a_clear_error():
    with pytest.raises(ValueError, match="chord passes through 0"):
        qe.nlerp(IDENTITY, -IDENTITY, 0.5, shortest=False)
    assert np.allclose(qe.nlerp(IDENTITY, -IDENTITY, 0.5), IDENTITY)
