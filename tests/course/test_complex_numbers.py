"""Chapter 1, complex numbers and 2-D rotation: the checkers and the demos of its course module."""

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, assert_each_slip_named, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import complex_numbers as chapter

D = np.deg2rad
C30 = np.cos(D(30))
S30 = np.sin(D(30))

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_turn_by_sixty, np.exp(1j * np.pi / 3), False, np.exp(-1j * np.pi / 3), "−60°"),
    (chapter.check_composed_angle, 90, False, 2000, "add"),
    (chapter.check_turn_matrix, lambda angle: [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]], False, chapter._turn_matrix_transposed, "transpose"),
]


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
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, capsys):
    assert_each_slip_named(checker, mistakes, capsys)


def test_each_slip_of_the_turn_matrix_is_named_and_right_forms_pass(capsys):
    for buggy, message in chapter.TURN_MATRIX_MISTAKES:
        assert chapter.check_turn_matrix(buggy) is False
        assert message in capsys.readouterr().out
    by_complex = lambda angle: (lambda z: np.array([[z.real, -z.imag], [z.imag, z.real]]))(np.exp(1j * angle))  # noqa: E731
    for right in (lambda angle: [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]], by_complex):
        assert chapter.check_turn_matrix(right) is True
    assert chapter.check_turn_matrix(lambda angle: None) is None
    capsys.readouterr()
    for _, (angle,) in chapter.TURN_MATRIX_CASES:  # the reference is SciPy's turn about z, in the plane
        assert np.allclose(chapter._turn_matrix(angle), Rotation.from_euler("z", angle).as_matrix()[:2, :2])


def test_slips_and_answers_typed_to_the_printed_precision(capsys):
    assert chapter.check_turn_by_sixty(0.5 + 0.866j) is True
    assert chapter.check_turn_by_sixty(complex(0.5, np.sqrt(3) / 2)) is True
    assert chapter.check_turn_by_sixty(0.5 - 0.866j) is False
    assert "−60°" in capsys.readouterr().out
    assert chapter.check_turn_by_sixty(0.866 + 0.5j) is False
    assert "e^{i·30°}" in capsys.readouterr().out
    assert chapter.check_turn_by_sixty(2 * np.exp(1j * np.pi / 3)) is False
    assert "|z| = 2" in capsys.readouterr().out
    assert chapter.check_composed_angle(1.5708) is False
    assert "radians" in capsys.readouterr().out
    assert chapter.check_composed_angle(90.0001) is True
    capsys.readouterr()


def test_two_i_prediction_and_its_reveal(capsys):
    assert chapter.check_two_i_prediction("b") is True
    for wrong in "acd":
        assert chapter.check_two_i_prediction(wrong) is False
        assert "|2i| = 2" in capsys.readouterr().out
    assert chapter.check_two_i_prediction(...) is None
    assert np.isclose(abs(2j), 2) and np.isclose(np.angle(2j), np.pi / 2)


def test_real_part_accepts_every_form_and_names_each_slip(capsys):
    c1, s1, c2, s2, c3, s3 = chapter.factor_symbols()
    product = sp.expand((c1 + sp.I * s1) * (c2 + sp.I * s2) * (c3 + sp.I * s3))
    for right in (sp.re(product), THREE_TURNS_REAL, "c1*c2*c3 - c1*s2*s3 - s1*c2*s3 - s1*s2*c3",
                  c1 * (c2 * c3 - s2 * s3) - s1 * (s2 * c3 + c2 * s3),
                  (c1 * c2 - s1 * s2) * c3 - (s1 * c2 + c1 * s2) * s3):  # the first two, then the third
        assert chapter.check_real_part_of_product(right) is True
        assert "✅" in capsys.readouterr().out
    slips = {
        "the sign of the terms with two sines": c1 * c2 * c3 + c1 * s2 * s3 + s1 * c2 * s3 + s1 * s2 * c3,
        "brings them into the real part": c1 * c2 * c3,
        "that is the imaginary part": sp.im(product),
        "i³ = −i": THREE_TURNS_REAL - s1 * s2 * s3,
    }
    for words, wrong in slips.items():
        assert chapter.check_real_part_of_product(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_real_part_of_product(...) is None
    assert chapter.check_real_part_of_product(sp.Symbol("theta") * c1) is False
    assert "does not define" in capsys.readouterr().out


def test_three_turns_give_back_the_addition_formulas():
    """With c₃ = 1, s₃ = 0 the answer is cos(α + β), and on the circle it is cos(α + β + γ)."""
    c1, s1, c2, s2, c3, s3 = chapter.factor_symbols()
    a, b = chapter.angle_symbols()
    g = sp.Symbol("gamma", real=True)
    no_third = THREE_TURNS_REAL.subs({c3: 1, s3: 0}).subs({c1: sp.cos(a), s1: sp.sin(a), c2: sp.cos(b), s2: sp.sin(b)})
    assert sp.simplify(no_third - sp.cos(a + b)) == 0
    angles = THREE_TURNS_REAL.subs({c1: sp.cos(a), s1: sp.sin(a), c2: sp.cos(b), s2: sp.sin(b), c3: sp.cos(g), s3: sp.sin(g)})
    assert sp.simplify(sp.expand_trig(sp.cos(a + b + g)) - angles) == 0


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

    def fixed(point, angle):
        x, y = point
        return np.array([x * np.cos(angle) - y * np.sin(angle), x * np.sin(angle) + y * np.cos(angle)])

    for right in (fixed, by_complex, by_matrix):
        assert chapter.check_rotate_2d_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(point, angle): ...

    assert chapter.check_rotate_2d_repair(untried) is None
    assert chapter.check_rotate_2d_repair(lambda point, angle: point[2]) is False
    out = capsys.readouterr().out
    assert "IndexError" in out and "Traceback" not in out


A, B = chapter.angle_symbols()
C1, S1, C2, S2, C3, S3 = chapter.factor_symbols()
THREE_TURNS_REAL = C1 * C2 * C3 - C1 * S2 * S3 - S1 * C2 * S3 - S1 * S2 * C3


def _by_scipy(point, angle):
    from scipy.spatial.transform import Rotation

    return Rotation.from_euler("z", angle).apply([*point, 0.0])[:2]


def _by_rotation_2d(point, angle):
    import quatedu as qe

    return qe.transforms.Rotation2D(angle).to_rotation_matrix() @ np.asarray(point)


# the answers that do not understand, each refused with a message that names the slip
NOT_UNDERSTANDING = {
    chapter.check_turn_by_sixty: [
        ("a constant, 1", 1, "turns by 0°, not 60°"),
        ("the angle instead of the number", 60, "60 is the angle"),
        ("the angle in radians", np.pi / 3, "π/3 is the angle"),
        ("the value printed in the figure above, e^{iπ/6}", 0.866 + 0.5j, "the turn of the figure above"),
        ("60 read as radians", np.exp(60j), "60 as radians"),
        ("the conjugate", 0.5 - 0.866j, "−60°"),
        ("a scaled turn", 1 + 1.732j, "|z| = 2"),
        ("the i forgotten in the exponent", np.exp(np.pi / 3), "needs its i"),
        ("rounded to two digits", 0.5 + 0.87j, "rounded"),
        ("the conjugate, rounded", 0.5 - 0.87j, "−60°"),
    ],
    chapter.check_composed_angle: [
        ("a constant, 0", 0, "multiply the two numbers"),
        ("the product of the angles", 2000, "do not multiply"),
        ("their difference", 10, "do not subtract"),
        ("their mean", 45, "mean of the two angles"),
        ("radians, as np.angle prints them", 1.5708, "radians"),
        ("40 and 50 given to np.exp as radians", np.rad2deg(np.angle(np.exp(40j) * np.exp(50j))), "as radians"),
        ("the same, left in radians", np.angle(np.exp(40j) * np.exp(50j)), "as radians"),
    ],
    chapter.check_turn_matrix: [
        ("a constant, the identity", lambda angle: np.eye(2), "same matrix for every angle"),
        ("the question's answer whatever the angle", lambda angle: [[C30, -S30], [S30, C30]], "same matrix for every angle"),
        ("SciPy's turn about z, cut to 2×2", lambda angle: Rotation.from_euler("z", angle).as_matrix()[:2, :2], "ready-made rotation"),
        ("quatedu's Eigen-style Rotation2D, which the chapter names", lambda angle: qe.transforms.Rotation2D(angle).matrix(), "calls Rotation2D"),
        ("quatedu's quaternion turn about z, as a matrix", lambda angle: qe.to_matrix(qe.from_axis_angle([0, 0, 1], angle))[:2, :2], "ready-made rotation"),
        ("sympy's rot_ccw_axis3", lambda angle: np.array(sp.rot_ccw_axis3(angle), dtype=float)[:2, :2], "calls rot_ccw_axis3"),
        ("the chapter module's own matrix, handed in", chapter._turn_matrix, "calls _turn_matrix"),
        ("the chapter module's own rotate_2d, on the two axes", lambda angle: np.column_stack([chapter.rotate_2d([1, 0], angle), chapter.rotate_2d([0, 1], angle)]), "calls rotate_2d"),
        ("the transpose", chapter._turn_matrix_transposed, "transpose"),
        ("the angle converted as if it were degrees", chapter._turn_matrix_in_degrees, "as if it were degrees"),
        ("cos and sin swapped", chapter._turn_matrix_swapped, "swapped"),
        ("a mirror: −cos θ in the corner", lambda angle: [[np.cos(angle), -np.sin(angle)], [np.sin(angle), -np.cos(angle)]], "a mirror"),
    ],
    chapter.check_two_i_prediction: [
        ("option a, a pure quarter turn", "a", "2i is no unit number"),
        ("option c, a half turn", "c", "A half turn is the product by −1"),
        ("option d, a pure doubling", "d", "2i is no positive real"),
        ("not an option", "2i", "choose one of"),
    ],
    chapter.check_real_part_of_product: [
        ("a constant", 1, "does not depend on the three turns"),
        ("the library's expansion of the angle sum the text names", sp.expand_trig(sp.cos(A + B)), "written in angles"),
        ("the library's expansion of three angles", sp.expand_trig(sp.cos(A + B + sp.Symbol("gamma"))), "written in angles"),
        ("the result proved above, as a string", "cos(alpha + beta)", "written in angles"),
        ("the addition formula typed from memory, two factors", C1 * C2 - S1 * S2, "first two factors"),
        ("the sign of i² forgotten", C1 * C2 * C3 + C1 * S2 * S3 + S1 * C2 * S3 + S1 * S2 * C3, "the sign of the terms with two sines"),
        ("the whole product, imaginary part and all", sp.expand((C1 + sp.I * S1) * (C2 + sp.I * S2) * (C3 + sp.I * S3)), "still holds i"),
        ("the i² terms dropped", C1 * C2 * C3, "brings them into the real part"),
        ("i³ counted as real", THREE_TURNS_REAL - S1 * S2 * S3, "i³ = −i"),
        ("the imaginary part", S1 * C2 * C3 + C1 * S2 * C3 + C1 * C2 * S3 - S1 * S2 * S3, "that is the imaginary part"),
    ],
    chapter.check_rotate_2d_repair: [
        ("the chapter module's own rotate_2d", chapter.rotate_2d, "ready-made rotation"),
        ("rotate_2d inside a lambda", lambda point, angle: chapter.rotate_2d(point, angle), "ready-made rotation"),
        ("SciPy's rotation", _by_scipy, "ready-made rotation"),
        ("a constant: the point unturned", lambda point, angle: np.asarray(point), "unturned"),
        ("the bug unrepaired", chapter.buggy_rotate_2d, "new x"),
        ("the two lines swapped, which moves the bug to x", chapter._y_first, "new y"),
        ("clockwise", chapter._clockwise, "clockwise"),
        ("quatedu's Eigen-style Rotation2D, which the chapter names", _by_rotation_2d, "ready-made rotation"),
        ("the chapter module's own matrix", lambda point, angle: chapter._turn_matrix(angle) @ np.asarray(point), "ready-made rotation"),
        ("quatedu's quaternion turn of (x, y, 0) about z", lambda point, angle: qe.rotate(qe.from_axis_angle([0, 0, 1], angle), [point[0], point[1], 0])[:2], "calls from_axis_angle, rotate"),
        ("sympy's rot_ccw_axis3", lambda point, angle: np.array(sp.rot_ccw_axis3(angle), dtype=float)[:2, :2] @ np.asarray(point), "calls rot_ccw_axis3"),
        ("quatedu's AngleAxis about z", lambda point, angle: qe.transforms.AngleAxis(angle, [0, 0, 1]).matrix()[:2, :2] @ np.asarray(point), "calls AngleAxis"),
    ],
}

(
    test_every_checker_lists_the_answers_that_do_not_understand,
    test_checker_refuses_an_answer_that_does_not_understand,
) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_complex_matrix_and_scipy_turns_agree_for_every_seed():
    """The chapter's "three ways" turn 1000 seeded points alike, for each of 200 seeds and a random angle each."""
    from scipy.spatial.transform import Rotation

    points = np.stack([np.random.default_rng(seed).normal(size=(1000, 2)) for seed in SEEDS])
    angles = np.random.default_rng(1).uniform(-np.pi, np.pi, len(SEEDS))
    by_complex = np.exp(1j * angles)[:, None] * (points[..., 0] + 1j * points[..., 1])
    c, s = np.cos(angles)[:, None], np.sin(angles)[:, None]
    by_matrix = np.stack([c * points[..., 0] - s * points[..., 1], s * points[..., 0] + c * points[..., 1]], axis=-1)
    assert np.abs(np.stack([by_complex.real, by_complex.imag], axis=-1) - by_matrix).max() < 1e-12
    flat = np.c_[points.reshape(-1, 2), np.zeros(points.size // 2)]
    by_scipy = Rotation.from_euler("z", np.repeat(angles, 1000)[:, None]).apply(flat)
    assert np.abs(by_scipy[:, :2] - by_matrix.reshape(-1, 2)).max() < 1e-12 and np.abs(by_scipy[:, 2]).max() == 0
    assert np.abs(np.abs(by_complex) - np.linalg.norm(points, axis=-1)).max() < 1e-12
