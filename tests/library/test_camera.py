"""The quaternion camera: local and world turns, look-at equal to gluLookAt, no drift."""

import numpy as np
import pytest

import quatedu as qe
from quatedu import Camera


def glu_look_at(eye, target, up):
    """gluLookAt's matrix as its manual page defines it, built without quaternions."""
    eye, target, up = (np.asarray(v, float) for v in (eye, target, up))
    f = (target - eye) / np.linalg.norm(target - eye)
    s = np.cross(f, up / np.linalg.norm(up))
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    M = np.eye(4)
    M[0, :3], M[1, :3], M[2, :3] = s, u, -f
    T = np.eye(4)
    T[:3, 3] = -eye
    return M @ T


@pytest.mark.parametrize(
    "eye, target, up",
    [((0, 0, 5), (0, 0, 0), (0, 1, 0)), ((3, -2, 7), (1, 1, 1), (0, 0, 1)), ((1, 2, 3), (-4, 0.5, 2), (0.3, 1, 0.2))],
)
def test_look_at_equals_glu_look_at(eye, target, up):
    camera = Camera().look_at(eye, target, up)
    assert np.allclose(camera.view_matrix(), glu_look_at(eye, target, up))
    assert np.allclose(camera.view_matrix_gl(), glu_look_at(eye, target, up).T.ravel())
    assert np.allclose(camera.forward, (np.subtract(target, eye)) / np.linalg.norm(np.subtract(target, eye)))


def test_opengl_convention_looks_down_minus_z_with_y_up():
    camera = Camera()
    assert np.allclose(camera.forward, [0, 0, -1]) and np.allclose(camera.up, [0, 1, 0])
    assert np.allclose(camera.right, [1, 0, 0])


def test_local_turns_are_about_the_cameras_own_axes():
    camera = Camera().look_at((0, 0, 0), (1, 0, 0), (0, 0, 1))  # looking along x, z up
    before_forward, before_up = camera.forward, camera.up
    camera.yaw(np.pi / 2)  # about its own up (world z here): positive looks left
    assert np.allclose(camera.up, before_up)
    assert np.allclose(camera.forward, np.cross(before_up, before_forward))
    camera.pitch(np.pi / 2)  # about its own right: looks up
    assert np.allclose(camera.forward, before_up)
    roll_before = camera.forward
    camera.roll(0.3)
    assert np.allclose(camera.forward, roll_before)  # a roll keeps the line of sight


def test_turning_about_the_local_axis_in_world_space_equals_post_multiplying():
    camera = Camera(orientation=qe.from_axis_angle([1, 2, 3], 0.7))
    o = camera.orientation
    # the source tutorial: turn about (o * UNIT_Z) on the left
    tutorial = qe.multiply(qe.from_axis_angle(qe.rotate(o, [0, 0, 1]), 0.4), o)
    camera.roll(0.4)
    assert np.allclose(np.abs(qe.dot(camera.orientation, tutorial)), 1)


def test_world_turn_multiplies_on_the_left():
    camera = Camera(orientation=qe.from_axis_angle([0, 1, 0], 0.5))
    turn = qe.from_axis_angle([0, 0, 1], 0.3)
    expected = qe.multiply(turn, camera.orientation)
    assert np.allclose(camera.rotate(turn).orientation, expected)


def test_move_goes_along_the_cameras_own_axes():
    camera = Camera(position=(1, 2, 3)).look_at((1, 2, 3), (1, 2, -10))
    camera.move(forward=2, right=1, up=-1)
    assert np.allclose(camera.position, [2, 1, 1])


@pytest.mark.slow
def test_a_million_small_turns_keep_the_orientation_a_unit_quaternion():
    # 10^6 increments, each renormalised: the orientation stays unit to rounding, and
    # it is still the right rotation, the 500 000th power of one yaw-then-pitch step.
    camera = Camera()
    for _ in range(500_000):
        camera.yaw(1e-3)
        camera.pitch(-7e-4)
    assert abs(qe.norm(camera.orientation) - 1) < 1e-15
    step = qe.multiply(qe.from_axis_angle([0, 1, 0], 1e-3), qe.from_axis_angle([1, 0, 0], -7e-4))
    assert qe.angle_between(camera.orientation, qe.power(step, 500_000)) < 1e-10


def test_bad_input():
    with pytest.raises(ValueError, match="different from the eye"):
        Camera().look_at((1, 1, 1), (1, 1, 1))
    with pytest.raises(ValueError, match="up vector"):
        Camera().look_at((0, 0, 0), (0, 1, 0), up=(0, 1, 0))
    with pytest.raises(ValueError, match="zero quaternion"):
        Camera(orientation=(0, 0, 0, 0))
    with pytest.raises(ValueError, match="position"):
        Camera(position=(0, 0))


def test_a_camera_has_one_orientation_and_turns_by_one_angle():
    """An array where one value belongs would make a camera with many orientations, silently."""
    two = [[1, 0, 0, 0], [0, 1, 0, 0]]
    with pytest.raises(ValueError, match=r"orientation must be one quaternion .* shape \(2, 4\)"):
        Camera(orientation=two)
    with pytest.raises(ValueError, match=r"q must be one quaternion .* shape \(2, 4\)"):
        Camera().rotate(two)
    for turn in (Camera.yaw, Camera.pitch, Camera.roll):
        with pytest.raises(ValueError, match=r"angle must be one angle .* shape \(2,\)"):
            turn(Camera(), np.array([0.1, 0.2]))
        with pytest.raises(ValueError, match="angle"):
            turn(Camera(), "a")
        one = turn(Camera(), np.array(0.3)).orientation  # a 0-d array is one angle
        assert one.shape == (4,) and np.allclose(one, turn(Camera(), 0.3).orientation)
