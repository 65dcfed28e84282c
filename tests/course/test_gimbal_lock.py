"""Chapter 6, gimbal lock: the checkers and the demos of its course module."""

import numpy as np
import pytest
from course_laws import assert_each_slip_named, chapter_laws

import quatedu as qe
from quatedu.course import gimbal_lock as chapter

D = np.deg2rad

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_det_at_pitch_60, -0.5, False, np.sin(D(60)), "cos(pitch)"),
    (chapter.check_locked_pitches, [90, -90], False, [0], "as far from gimbal lock"),
    (chapter.check_angles_at_lock, [20, 90, 0], False, [40, 90, 0], "yaw − roll"),
    (chapter.check_local_yaw_when_pitched_up,
     qe.multiply(qe.from_euler([0, -90, 0], "ZYX", degrees=True), qe.from_axis_angle([0, 0, 1], D(30))), True,
     qe.multiply(qe.from_axis_angle([0, 0, 1], D(30)), qe.from_euler([0, -90, 0], "ZYX", degrees=True)), "roll axis"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


@pytest.mark.parametrize(
    ("checker", "mistakes", "about_rotation"),
    [
        (chapter.check_det_at_pitch_60, chapter.DET_MISTAKES, False),
        (chapter.check_angles_at_lock, chapter.ANGLES_AT_LOCK_MISTAKES, False),
        (chapter.check_local_yaw_when_pitched_up, chapter.LOCAL_YAW_MISTAKES, True),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, about_rotation, capsys):
    assert_each_slip_named(checker, mistakes, capsys, either_sign=about_rotation)


def test_locked_pitches_names_radians_and_zero_and_accepts_any_order(capsys):
    for right in ([90, -90], (-90.0, 90.0), np.array([90, -90])):
        assert chapter.check_locked_pitches(right) is True
    for wrong, words in [([-np.pi / 2, np.pi / 2], "radians"), ([-1.5708, 1.5708], "radians"), ([-90, 0, 90], "not 0"), (90, "other side")]:
        assert chapter.check_locked_pitches(wrong) is False
        assert words in capsys.readouterr().out


def test_det_accepts_the_printed_precision_and_either_sign(capsys):
    for right in (0.5, -0.5, 0.50004, np.linalg.det(qe.euler_rate_jacobian([0, 60, 0], "ZYX", degrees=True))):
        assert chapter.check_det_at_pitch_60(right) is True
    capsys.readouterr()


def test_yaw_at_lock_prediction_and_its_reveal(capsys):
    assert chapter.check_yaw_at_lock_prediction("b") is True
    for wrong in "ac":
        assert chapter.check_yaw_at_lock_prediction(wrong) is False
        assert "roll about the nose" in capsys.readouterr().out
    assert chapter.check_yaw_at_lock_prediction(...) is None
    pitched_up = chapter.PITCHED_UP
    yawed = qe.from_euler([30, -90, 0], "ZYX", degrees=True)
    assert np.isclose(abs(qe.dot(yawed, qe.multiply(pitched_up, qe.from_axis_angle([1, 0, 0], D(30))))), 1)
    assert np.allclose(qe.rotate(yawed, [1, 0, 0]), [0, 0, 1])


def test_det_zyx_accepts_every_form_and_names_each_slip(capsys):
    import sympy as sp

    beta = chapter.pitch_symbol()
    for right in (-sp.cos(beta), sp.sin(beta - sp.pi / 2), "-cos(beta)", -sp.cos(-beta)):
        assert chapter.check_det_zyx(right) is True
        assert "✅" in capsys.readouterr().out
    for wrong, words in [
        (sp.cos(beta), "the sign"),
        (sp.sin(beta), "proper Euler"),
        (-sp.sin(beta), "proper Euler"),
        (-1, "value at β = 0"),
        (sp.cos(beta) ** 2, "linear in cos β"),
    ]:
        assert chapter.check_det_zyx(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_det_zyx(...) is None


def test_det_zyx_expected_value_is_the_determinant_of_the_library_jacobian():
    for pitch in (-1.2, 0.0, 0.4, 1.5):
        assert np.isclose(np.linalg.det(qe.euler_rate_jacobian([0.3, pitch, -0.7], "ZYX")), -np.cos(pitch))


def test_yaw_left_repair_finds_each_bug_and_accepts_the_fix(capsys):
    import warnings

    for buggy, words in [
        (chapter.buggy_yaw_left, "world's vertical"),
        (lambda q, degrees: qe.multiply(qe.from_axis_angle([0, 0, 1], D(degrees)), q), "world's vertical"),
        (chapter._yaw_left_in_radians, "degrees read as radians"),
        (chapter._yaw_right, "turns right"),
    ]:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # the checker must keep gimbal-lock warnings from the page
            assert chapter.check_yaw_left_repair(buggy) is False
        assert words in capsys.readouterr().out
    for right in (chapter.yaw_left, lambda q, degrees: -chapter.yaw_left(q, degrees), lambda q, degrees: qe.multiply(q, qe.from_euler([degrees, 0, 0], "ZYX", degrees=True))):
        assert chapter.check_yaw_left_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q, degrees): ...

    assert chapter.check_yaw_left_repair(untried) is None
    assert chapter.check_yaw_left_repair(lambda q, degrees: q["w"]) is False
    out = capsys.readouterr().out
    assert "IndexError" in out and "Traceback" not in out


def test_the_animation_names_the_nose_path_and_the_body_axes():
    import matplotlib.pyplot as plt

    animation = chapter.animate_gimbal_lock(frames=2)
    animation._func(1)
    figure = animation._fig
    labels = [text.get_text() for text in figure.legends[0].get_texts()]
    assert labels[0] == "path of the nose" and len(labels) == 4
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(figure).draw()  # the animation closed its figure: give it a canvas to lay it out
    extent = figure.legends[0].get_window_extent(figure.canvas.get_renderer())
    box = figure.bbox
    assert box.x0 <= extent.x0 and extent.x1 <= box.x1 and box.y0 <= extent.y0 and extent.y1 <= box.y1
    animation._draw_was_started = True  # it was drawn by hand: no "deleted without rendering" warning
    plt.close(figure)


def test_the_gimbal_pictures_det_curve_is_the_libraries_det_at_any_yaw_and_roll():
    """The picture draws det J against pitch once, at yaw = roll = 0: right only because det J
    depends on the pitch alone."""
    rng = np.random.default_rng(6)
    pitches = np.linspace(-90, 90, 37)
    for yaw, roll in rng.uniform(-180, 180, (5, 2)):
        angles = np.stack([np.full(37, yaw), pitches, np.full(37, roll)], -1)
        det = np.linalg.det(qe.euler_rate_jacobian(angles, "ZYX", degrees=True))
        assert np.allclose(chapter.det_euler_rate_jacobian(pitches), det, atol=1e-12)
    assert np.allclose(chapter.det_euler_rate_jacobian(pitches), -np.cos(np.radians(pitches)))
