"""Chapter 5, Euler angles: the checkers and the demos of its course module."""

import numpy as np
import pytest
from course_laws import assert_each_slip_named, chapter_laws

import quatedu as qe
from quatedu.course import euler_angles as chapter

D = np.deg2rad

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_zyx_by_hand, qe.from_euler([40, 30, 20], "ZYX", degrees=True), True,
     qe.multiply(qe.from_axis_angle([1, 0, 0], D(20)),
                 qe.multiply(qe.from_axis_angle([0, 1, 0], D(30)), qe.from_axis_angle([0, 0, 1], D(40)))),
     "extrinsic order"),
    (chapter.check_extrinsic_partner_of_zxy, "yxz", False, "zxy", "reverses the order"),
    (chapter.check_tutorial_from_euler, qe.from_euler([20, 10, 30], "ZYX", degrees=True), True,
     qe.from_euler([10, 20, 30], "ZYX", degrees=True), "argument order"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


@pytest.mark.parametrize(
    ("checker", "mistakes"),
    [
        (chapter.check_zyx_by_hand, chapter.ZYX_BY_HAND_MISTAKES),
        (chapter.check_tutorial_from_euler, chapter.TUTORIAL_FROM_EULER_MISTAKES),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message_with_either_sign(checker, mistakes, capsys):
    assert_each_slip_named(checker, mistakes, capsys, either_sign=True)


def test_equivalent_right_answers_are_accepted(capsys):
    from scipy.spatial.transform import Rotation

    assert chapter.check_tutorial_from_euler(qe.from_euler([30, 10, 20], "xyz", degrees=True)) is True
    assert chapter.check_tutorial_from_euler(Rotation.from_euler("ZYX", [20, 10, 30], degrees=True).as_quat(scalar_first=True)) is True
    assert chapter.check_zyx_by_hand(qe.from_euler(D([20, 30, 40]), "xyz")) is True
    for spelling in ("yxz", " yxz ", "'yxz'"):
        assert chapter.check_extrinsic_partner_of_zxy(spelling) is True
    assert chapter.check_extrinsic_partner_of_zxy("YXZ") is False
    assert "uppercase" in capsys.readouterr().out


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


def test_zyx_quaternion_accepts_q_minus_q_and_the_partner_and_names_each_slip(capsys):
    import sympy as sp

    psi, theta, phi = chapter.euler_symbols()
    q = sp.Matrix(qe.from_euler([psi, theta, phi], "ZYX"))
    for right in (q, -q, sp.Matrix(qe.from_euler([phi, theta, psi], "xyz")), list(q)):
        assert chapter.check_zyx_quaternion(right) is True
        assert "✅" in capsys.readouterr().out
    slips = {
        "extrinsic order": sp.Matrix(qe.from_euler([psi, theta, phi], "zyx")),
        "full angles": sp.Matrix(qe.from_euler([2 * psi, 2 * theta, 2 * phi], "ZYX")),
        "angles go with the axes": sp.Matrix(qe.from_euler([phi, theta, psi], "ZYX")),
    }
    for words, wrong in slips.items():
        assert chapter.check_zyx_quaternion(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_zyx_quaternion(...) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_zyx_quaternion(q[:3, 0]) is False
    assert "shape" in capsys.readouterr().out


def test_yaw_pitch_roll_repair_finds_each_bug_and_accepts_every_right_fix(capsys):
    import warnings

    slips = {
        chapter.buggy_to_yaw_pitch_roll: "NaN",
        chapter._normalised_only: "normalising is not enough",
        chapter._clipped_only: "normalise q first",
        chapter._pitch_sign_flipped: "sign of the pitch",
    }
    for buggy, words in slips.items():
        assert chapter.check_yaw_pitch_roll_repair(buggy) is False
        assert words in capsys.readouterr().out

    def fixed(q):
        w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
        return [np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)), np.arcsin(np.clip(2 * (w * y - z * x), -1, 1)), np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))]

    def by_quatedu(q):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return qe.to_euler(qe.normalize(q), "ZYX")

    def by_scipy(q):
        from scipy.spatial.transform import Rotation

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return Rotation.from_quat(q, scalar_first=True).as_euler("ZYX")

    for right in (fixed, by_quatedu, by_scipy):
        assert chapter.check_yaw_pitch_roll_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q): ...

    assert chapter.check_yaw_pitch_roll_repair(untried) is None
    assert chapter.check_yaw_pitch_roll_repair(lambda q: q.missing) is False
    out = capsys.readouterr().out
    assert "AttributeError" in out and "Traceback" not in out


def test_the_debug_cases_expose_the_bug():
    with np.errstate(invalid="ignore"):
        outputs = [chapter.buggy_to_yaw_pitch_roll(*args) for _, args in chapter.YAW_PITCH_ROLL_CASES]
    assert not np.any(np.isnan(outputs[0])) and np.isnan(outputs[1][1]) and np.isnan(outputs[2][1])
