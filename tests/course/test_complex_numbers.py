"""Chapter 1, complex numbers and 2-D rotation: the checkers and the demos of its course module."""

import numpy as np
import pytest
from course_laws import assert_each_slip_named, chapter_laws

from quatedu.course import complex_numbers as chapter

D = np.deg2rad
C30 = np.cos(D(30))
S30 = np.sin(D(30))

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_turn_by_sixty, np.exp(1j * np.pi / 3), False, np.exp(-1j * np.pi / 3), "−60°"),
    (chapter.check_composed_angle, 90, False, 2000, "add"),
    (chapter.check_rotation_matrix_30, [[C30, -S30], [S30, C30]], False, [[C30, S30], [-S30, C30]], "transpose"),
]


(
    test_checker_accepts_the_right_answer_and_names_the_mistake,
    test_demo_draws_at_defaults_and_extremes,
    test_demo_redraws_into_its_figure_as_if_afresh,
    test_demo_redraws_only_what_moved_and_looks_the_same,
    test_demo_builds_a_widget_with_its_controls,
) = chapter_laws(chapter, CASES)


def test_the_figure_changes_with_the_slider():
    first = chapter.draw_complex_rotation(0.0)
    second = chapter.draw_complex_rotation(1.0)
    first.canvas.draw()
    second.canvas.draw()
    assert first.canvas.buffer_rgba().tobytes() != second.canvas.buffer_rgba().tobytes()


@pytest.mark.parametrize(
    ("checker", "mistakes"),
    [
        (chapter.check_turn_by_sixty, chapter.SIXTY_MISTAKES),
        (chapter.check_composed_angle, chapter.COMPOSED_ANGLE_MISTAKES),
        (chapter.check_rotation_matrix_30, chapter.MATRIX_30_MISTAKES),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, capsys):
    assert_each_slip_named(checker, mistakes, capsys)


def test_slips_and_answers_typed_to_the_printed_precision(capsys):
    assert chapter.check_turn_by_sixty(0.5 + 0.866j) is True
    assert chapter.check_turn_by_sixty(complex(0.5, np.sqrt(3) / 2)) is True
    assert chapter.check_turn_by_sixty(0.5 - 0.866j) is False
    assert "−60°" in capsys.readouterr().out
    assert chapter.check_turn_by_sixty(0.866 + 0.5j) is False
    assert "swapped" in capsys.readouterr().out
    assert chapter.check_turn_by_sixty(2 * np.exp(1j * np.pi / 3)) is False
    assert "|z| = 2" in capsys.readouterr().out
    assert chapter.check_composed_angle(1.5708) is False
    assert "radians" in capsys.readouterr().out
    assert chapter.check_composed_angle(90.0001) is True
    assert chapter.check_rotation_matrix_30([[0.866, -0.5], [0.5, 0.866]]) is True
    capsys.readouterr()


def test_two_i_prediction_and_its_reveal(capsys):
    assert chapter.check_two_i_prediction("b") is True
    for wrong in "acd":
        assert chapter.check_two_i_prediction(wrong) is False
        assert "|2i| = 2" in capsys.readouterr().out
    assert chapter.check_two_i_prediction(...) is None
    assert np.isclose(abs(2j), 2) and np.isclose(np.angle(2j), np.pi / 2)


def test_real_part_accepts_every_form_and_names_each_slip(capsys):
    import sympy as sp

    a, b = chapter.angle_symbols()
    product = sp.expand((sp.cos(a) + sp.I * sp.sin(a)) * (sp.cos(b) + sp.I * sp.sin(b)))
    for right in (sp.cos(a + b), sp.re(product), sp.cos(a) * sp.cos(b) - sp.sin(a) * sp.sin(b), "cos(alpha + beta)", sp.sin(sp.pi / 2 - a - b)):
        assert chapter.check_real_part_of_product(right) is True
        assert "✅" in capsys.readouterr().out
    slips = {
        "the sign of sin α sin β": sp.cos(a - b),
        "brings it into the real part": sp.cos(a) * sp.cos(b),
        "do not multiply": sp.cos(a * b),
        "that is the imaginary part": sp.sin(a + b),
    }
    for words, wrong in slips.items():
        assert chapter.check_real_part_of_product(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_real_part_of_product(...) is None
    assert chapter.check_real_part_of_product(sp.cos(sp.Symbol("theta"))) is False
    assert "does not define" in capsys.readouterr().out


def test_rotate_2d_repair_finds_each_bug_and_accepts_the_fix(capsys):
    for buggy, words in [
        (chapter.buggy_rotate_2d, "new x"),
        (chapter._clockwise, "clockwise"),
        (chapter._degrees, "as if it were degrees"),
    ]:
        assert chapter.check_rotate_2d_repair(buggy) is False
        assert words in capsys.readouterr().out

    def by_complex(point, angle):
        z = np.exp(1j * angle) * complex(*point)
        return [z.real, z.imag]

    def by_matrix(point, angle):
        c, s = np.cos(angle), np.sin(angle)
        return np.array([[c, -s], [s, c]]) @ np.asarray(point)

    for right in (chapter.rotate_2d, by_complex, by_matrix):
        assert chapter.check_rotate_2d_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(point, angle): ...

    assert chapter.check_rotate_2d_repair(untried) is None
    assert chapter.check_rotate_2d_repair(lambda point, angle: point[2]) is False
    out = capsys.readouterr().out
    assert "IndexError" in out and "Traceback" not in out
