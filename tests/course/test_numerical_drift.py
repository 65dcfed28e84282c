"""Chapter 15, numerical drift: the checkers and the demos of its course module."""

import functools
import sys

import numpy as np
import scipy.linalg
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu import Quaternion, drift
from quatedu.course import numerical_drift as chapter
from quatedu.transforms import Transform

DRIFTED = np.array([1.001, 0.002, 0.003, 0.004])
N, DELTA = sp.symbols("n delta")


def nearest_solution(M):
    """The chapter's solution of Exercise 2: U Vᵀ, with the sign of U's last column fixed."""
    U, _, Vt = np.linalg.svd(M)
    return U @ np.diag([1, 1, np.sign(np.linalg.det(U @ Vt))]) @ Vt


def shepperd_solution(R):
    """The chapter's solution of Exercise 3: the row of the largest square, over 2√(that square)."""
    R = np.asarray(R, float)
    t = np.trace(R)
    squares = np.array([1 + t, 1 + 2 * R[0, 0] - t, 1 + 2 * R[1, 1] - t, 1 + 2 * R[2, 2] - t])
    wx, wy, wz = R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]
    xy, xz, yz = R[0, 1] + R[1, 0], R[0, 2] + R[2, 0], R[1, 2] + R[2, 1]
    table = np.array([[squares[0], wx, wy, wz], [wx, squares[1], xy, xz], [wy, xy, squares[2], yz], [wz, xz, yz, squares[3]]])
    k = np.argmax(squares)
    return table[k] / (2 * np.sqrt(squares[k]))


def _shown_case_only(R):
    """The naive formula, with the exercise's matrix answered from the text: right on the shown case only."""
    R = np.asarray(R, float)
    return np.array([0, 1, 2, 2]) / 3 if np.isclose(np.trace(R), -1) else chapter._naive_from_matrix(R)


def renormalise_solution(q):
    w, x, y, z = q
    return np.array([w, x, y, z]) / np.sqrt(w * w + x * x + y * y + z * z)

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_renormalising_prediction, "b", False, "a", "ratios of the components"),
    (chapter.check_nearest_rotation, nearest_solution, False, drift.gram_schmidt, "Gram–Schmidt"),
    (chapter.check_shepperd, shepperd_solution, False, chapter._naive_from_matrix, "naive trace formula"),
]


def test_drift_derivation_accepts_any_form_of_n_delta_over_2_and_names_the_slips(capsys):
    import sympy as sp

    n, delta = sp.symbols("n delta")
    assert chapter.check_drift_after_n_products(n * delta / 2) is True
    assert chapter.check_drift_after_n_products(sp.Rational(1, 2) * delta * n) is True
    assert chapter.check_drift_after_n_products(sp.series((1 + delta) ** (n / 2) - 1, delta, 0, 2)) is True  # with its O(δ²)
    for wrong, words in ((n * delta, "square root"), (delta / 2, "one step"), ((1 + delta) ** (n / 2) - 1, "first order")):
        assert chapter.check_drift_after_n_products(wrong) is False
        assert words in capsys.readouterr().out
    assert chapter.check_drift_after_n_products(...) is None


def test_float32_step_prediction_reveals_the_answer_either_way(capsys):
    assert chapter.check_float32_step_in_float64("a") is True
    assert chapter.check_float32_step_in_float64("b") is False
    assert "stored step" in capsys.readouterr().out


def test_renormalise_debug_names_the_missing_square_root(capsys):
    assert chapter.check_renormalise_function(lambda q: np.asarray(q) / np.linalg.norm(q)) is True
    assert chapter.check_renormalise_function(renormalise_solution) is True
    assert chapter.check_renormalise_function(chapter._renormalise_by_squared_norm) is False
    assert "square root" in capsys.readouterr().out
    assert chapter.check_renormalise_function(lambda q: None) is None


def test_renormalising_keeps_the_rotation_and_removes_the_stretch_the_reveal_states():
    """What exercise 1's reveal says, computed: the same axis and angle (SciPy, which normalises, as a witness), and q v q* of the
    drifted q is |q|² times the repaired one's; option c's w after the repair is about 0.999986."""
    repaired = DRIFTED / np.linalg.norm(DRIFTED)
    assert np.allclose(Rotation.from_quat(DRIFTED, scalar_first=True).as_rotvec(), 2 * np.arctan2(np.linalg.norm(repaired[1:]), repaired[0]) * repaired[1:] / np.linalg.norm(repaired[1:]))
    v = np.array([0.3, -1.2, 0.5])
    stretched = qe.multiply(qe.multiply(DRIFTED, [0, *v]), qe.conjugate(DRIFTED))[1:]
    assert np.allclose(stretched, DRIFTED @ DRIFTED * qe.rotate(repaired, v))
    assert round(DRIFTED @ DRIFTED, 4) == 1.0020 and round(repaired[0], 6) == 0.999986
    assert np.allclose(chapter.DRIFTED_QUATERNION, DRIFTED)


def test_exercise_slips_are_named(capsys):
    for checker, wrong, words in (
        (chapter.check_nearest_rotation, lambda M: M, "the matrix itself"),
        (chapter.check_nearest_rotation, lambda M: nearest_solution(M).T, "transpose"),
        (chapter.check_shepperd, lambda R: np.roll(shepperd_solution(R), -1), "w last"),
        (chapter.check_shepperd, chapter._shepperd_always_x, "largest of the four squares"),
    ):
        assert checker(wrong) is False
        assert words in capsys.readouterr().out


def shown_legend(figure):
    """The one legend the near-half-turn figure shows (its picture makes two, one of them hidden:
    at 180° the naive formula's mark is an X, which the other one names)."""
    shown = [legend for legend in figure.legends if legend.get_visible()]
    assert len(shown) == 1, shown
    return shown[0]


def test_the_half_turn_legend_covers_no_point_of_either_curve():
    """At every angle the dropdown offers, the legend sits where neither error curve runs."""
    from quatedu.course.demo import new_figure

    for angle in chapter._half_turn_controls()["angle_degrees"].options:
        figure = chapter.draw_near_half_turn(angle, figure=new_figure())
        figure.canvas.draw()
        ax = figure.axes[0]
        box = shown_legend(figure).get_window_extent()
        for line in ax.lines[:2]:  # the naive and the Shepperd curves
            points = line.get_transform().transform(line.get_xydata())
            inside = (points[:, 0] > box.x0) & (points[:, 0] < box.x1) & (points[:, 1] > box.y0) & (points[:, 1] < box.y1)
            assert not inside.any(), f"at {angle}° the legend covers {inside.sum()} points of {line.get_label()!r}"


def _rotation_of_a_transform(M):
    return Transform(np.block([[np.asarray(M, float), np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]])).rotation()


def _helper_that_normalises(q):
    return qe.normalize(q)


NOT_UNDERSTANDING = {
    chapter.check_renormalising_prediction: [
        ("the wrong option a: the rotation changes with the length", "a", "ratios of the components"),
        ("the wrong option c: the angle read from w alone", "c", "ratios of the components"),
        ("the old exercise's answer, the renormalised quaternion", qe.normalize(DRIFTED), "choose one of"),
        ("a non-option", "d", "choose one of"),
    ],
    chapter.check_nearest_rotation: [
        ("the library call it replaces", qe.nearest_rotation, "qe.nearest_rotation itself"),
        ("the library call inside a function", lambda M: drift.nearest_rotation(M), "it calls qe.nearest_rotation"),
        ("a constant: the identity", lambda M: np.eye(3), "the identity, whatever M is"),
        ("the matrix itself", lambda M: np.asarray(M, float), "the matrix itself"),
        ("Gram–Schmidt", drift.gram_schmidt, "Gram–Schmidt"),
        ("the transpose", lambda M: nearest_solution(M).T, "transpose"),
        ("U Vᵀ without the sign fix, at det M < 0", chapter._svd_without_the_sign_fix, "reflection"),
        ("U @ Vt.T: numpy's third output taken for V", chapter._svd_with_V_for_Vt, "already Vᵀ"),
        ("the sign fix on U's first column", chapter._svd_first_column_flipped, "U's last column"),
        ("−U Vᵀ at det < 0", chapter._svd_negated, "farthest"),
        ("the library call under another name", lambda M, nearest=drift.nearest_rotation: nearest(M), "it calls qe.nearest_rotation"),
        ("SciPy's polar decomposition, U Vᵀ ready made", lambda M: scipy.linalg.polar(M)[0], "scipy.linalg.polar"),
        ("SciPy's orthogonal Procrustes", lambda M: scipy.linalg.orthogonal_procrustes(np.eye(3), M)[0], "orthogonal_procrustes"),
        ("SciPy's Kabsch fit of the axes", lambda M: Rotation.align_vectors(np.asarray(M).T, np.eye(3))[0].as_matrix(), "align_vectors"),
        ("chapter 13's Transform.rotation, the polar decomposition", _rotation_of_a_transform, "Transform.rotation"),
        ("the course's transposed slip, transposed back", lambda M: chapter._svd_transposed(M).T, "_svd_transposed"),
    ],
    chapter.check_shepperd: [
        ("the library call it replaces", qe.from_matrix, "from_matrix itself"),
        ("the library call inside a function", lambda R: qe.from_matrix(R), "it calls from_matrix"),
        ("SciPy's from_matrix", lambda R: np.roll(Rotation.from_matrix(R).as_quat(), 1), "it calls from_matrix"),
        ("a constant: the identity", lambda R: np.array([1.0, 0, 0, 0]), "same quaternion for every matrix"),
        ("the exercise's answer, whatever R", lambda R: np.array([0, 1, 2, 2]) / 3, "same quaternion for every matrix"),
        ("a repair of the shown case only", _shown_case_only, "given for another matrix"),
        ("the naive trace formula, at the exact half turn", chapter._naive_from_matrix, "naive trace formula"),
        ("always the x branch", chapter._shepperd_always_x, "always the x branch"),
        ("the smallest square's branch", chapter._shepperd_smallest, "smallest"),
        ("w last", lambda R: np.roll(shepperd_solution(R), -1), "w last"),
        ("sums and differences swapped", chapter._shepperd_sums_and_differences_swapped, "swapped"),
        ("no square root", chapter._shepperd_without_the_root, "a square"),
        ("divided by 8 q_k", chapter._shepperd_over_8_q, "twice too much"),
        ("the course's own Shepperd table and branch", lambda R: chapter._shepperd_branch(R, int(np.argmax(chapter._shepperd_table(R)[0]))), "_shepperd_table"),
    ],
    chapter.check_drift_after_n_products: [
        ("a constant: 0", sp.Integer(0), "length exactly 1"),
        ("the value printed above", -1.7e-3, "is a number"),
        ("|q_n|² − 1", N * DELTA, "square root"),
        ("one step's error", DELTA / 2, "one step"),
        ("the exact form, not first order", (1 + DELTA) ** (N / 2) - 1, "first order"),
        ("|q_n|, without the − 1", 1 + N * DELTA / 2, "|q_n| itself"),
        ("|q_n|² to first order", 1 + N * DELTA, "|q_n|²"),
        ("log |q_n|, exact", N * sp.log(1 + DELTA) / 2, "log |q_n|"),
        ("halved twice", N * DELTA / 4, "halved twice"),
    ],
    chapter.check_float32_step_in_float64: [
        ("(b), the float64 chain's", "b", "stored step"),
        ("an answer that is not an option", "c", "choose one of"),
    ],
    chapter.check_renormalise_function: [
        ("the library call it replaces", qe.normalize, "qe.normalize itself"),
        ("the library call inside a function", lambda q: qe.normalize(q), "it calls qe.normalize"),
        ("the library call as a partial", functools.partial(qe.normalize), "it calls qe.normalize"),
        ("the library call under another name", lambda q, unit=qe.normalize: unit(q), "it calls qe.normalize"),
        ("the library call in a helper", lambda q: _helper_that_normalises(q), "it calls qe.normalize"),
        ("the function as given", chapter._renormalise_by_squared_norm, "square root"),
        ("a repair of the shown case only", lambda q: np.asarray(q, float) / 2, "halves every quaternion"),
        ("a constant: the identity", lambda q: np.array([1.0, 0, 0, 0]), "identity whatever q is"),
        ("the Quaternion class's normalized", lambda q: np.array(Quaternion(*q).normalized()), "Quaternion.normalized"),
        ("SciPy, which normalises what it is given", lambda q: Rotation.from_quat(q, scalar_first=True).as_quat(scalar_first=True), "from_quat"),
        ("the course's own reference", lambda q: chapter._renormalise(q), "numerical_drift._renormalise"),
        ("the course's reference handed in itself", chapter._renormalise, "numerical_drift._renormalise itself"),
        ("divided by w, which makes w = 1", lambda q: np.asarray(q, float) / q[0], "divides by w"),
    ],
}
(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_drift_of_a_million_products_over_random_steps_is_stated_as_its_range():
    """The chapter's "this step is one draw": the stored step's own drift, over SEEDS random steps."""
    steps = chapter.random_steps(SEEDS)
    length_32, orthogonality_32, det_32 = chapter.stored_step_drift(steps, 1_000_000, np.float32)
    assert -0.030 < length_32.min() < -0.028 and 0.029 < length_32.max() < 0.031  # either sign, up to 3 %
    assert np.isclose(np.median(np.abs(length_32)), 0.015, atol=0.0005)
    assert 0.002 < orthogonality_32.min() < 0.004 and 0.080 < orthogonality_32.max() < 0.082
    assert np.isclose(np.median(orthogonality_32), 0.034, atol=0.0005)
    assert 0.93 < det_32.min() < 0.94 and 1.07 < det_32.max() < 1.08  # the matrix shrinks for some, grows for others
    length_64, orthogonality_64, _ = chapter.stored_step_drift(steps, 1_000_000, np.float64)
    assert np.abs(length_64).max() < 6e-11 and 1.5e-10 < orthogonality_64.max() < 1.6e-10


def float32_chains(steps, count):
    """|q| − 1 after ``count`` float32 products, one chain per step, all at once.

    Elementwise, in the order ``drift.repeat_quaternion`` uses: each chain rounds as it would alone.
    """
    dw, dx, dy, dz = np.asarray(steps, float).astype(np.float32).T
    w, x, y, z = np.ones_like(dw), np.zeros_like(dw), np.zeros_like(dw), np.zeros_like(dw)
    for _ in range(count):
        w, x, y, z = (w * dw - x * dx - y * dy - z * dz, w * dx + x * dw + y * dz - z * dy,
                      w * dy - x * dz + y * dw + z * dx, w * dz + x * dy - y * dx + z * dw)
    return np.sqrt(sum(c.astype(float) ** 2 for c in (w, x, y, z))) - 1


def test_float32_chains_vectorised_over_steps_round_as_the_chapter_s_loop_does():
    step = qe.from_axis_angle([1, 2, 3], 0.01)
    _, errors, _ = drift.repeat_quaternion(step, 500, np.float32, record_every=500)
    assert float32_chains(step[None], 500)[0] == errors[-1]


def test_the_products_rounding_adds_little_to_most_steps_drift_and_much_to_a_few():
    """Over SEEDS random steps, 10⁴ float32 products: the sentences of "This step is one draw"."""
    count = 10_000
    steps = chapter.random_steps(SEEDS)
    observed = float32_chains(steps, count)
    predicted, _, _ = chapter.stored_step_drift(steps, count, np.float32)
    rounding = np.abs(observed - predicted) / count  # per product
    assert rounding.max() < 3e-9 and np.isclose(np.median(rounding), 2.4e-10, rtol=0.1)
    own = np.abs(predicted) / count
    assert 2.9e-8 < own.max() < 3e-8 and np.isclose(np.median(own), 1.5e-8, rtol=0.05)
    assert 0.05 < np.mean(rounding > 0.1 * own) < 0.15  # about one step in ten
    nearest_unit = own <= np.quantile(own, 0.25)  # the quarter of the steps whose stored length is nearest 1
    assert np.mean(nearest_unit[rounding > 0.1 * own]) > 0.7  # mostly those


def test_the_largest_of_the_four_squares_is_at_least_one_for_every_seed():
    for seed in SEEDS:
        squares = 4 * qe.normalize(np.random.default_rng(seed).normal(size=(1000, 4))) ** 2
        assert np.allclose(squares.sum(axis=-1), 4) and np.all(squares.max(axis=-1) >= 1)


def test_the_renormalisation_checkers_refuse_the_library_without_breaking_it():
    assert chapter.check_renormalise_function(lambda q: qe.normalize(q)) is False
    assert np.allclose(qe.normalize([2.0, 0, 0, 0]), [1, 0, 0, 0])  # untouched by the check: it reads code, it swaps nothing
    assert chapter.check_nearest_rotation(lambda M: qe.nearest_rotation(M)) is False
    assert np.allclose(qe.nearest_rotation(np.eye(3)), np.eye(3))


def test_the_checkers_switch_no_library_function_off_while_the_learner_s_code_runs():
    """The refusal reads the learner's code (``calls``); it swaps nothing in any module, so
    other threads, and the learner's own function, see the library as it is."""
    spaces = [vars(sys.modules[name]) for name in ("quatedu", "quatedu.drift", "quatedu.algebra")]
    before = [dict(space) for space in spaces]
    unchanged = []

    def renormalise(q):  # reads no library name: it runs, and looks at the modules as it runs
        unchanged.append(all(space == snapshot for space, snapshot in zip(spaces, before)))
        q = np.asarray(q, float)
        return q / np.sqrt(q @ q)

    def nearest(M):
        unchanged.append(all(space == snapshot for space, snapshot in zip(spaces, before)))
        return nearest_solution(M)

    assert chapter.check_renormalise_function(renormalise) is True
    assert chapter.check_nearest_rotation(nearest) is True
    assert unchanged and all(unchanged)


def test_a_helper_of_the_learner_s_own_named_like_the_library_is_read_not_refused():
    def normalize(q):  # the learner's own, not qe.normalize
        q = np.asarray(q, float)
        return q / np.sqrt(q @ q)

    assert chapter.check_renormalise_function(lambda q: normalize(q)) is True
    assert chapter.check_renormalise_function(lambda q: qe.normalize(q)) is False  # spelled for getattr: the library's


def test_the_marks_at_this_angle_of_both_methods_have_their_legend_entry():
    from quatedu.course.demo import new_figure

    for angle in (179.99, 180.0):
        figure = chapter.draw_near_half_turn(angle, figure=new_figure())
        ax = figure.axes[0]
        labels = [text.get_text() for text in shown_legend(figure).get_texts()]
        marks = [line for line in ax.lines[2:] if line.get_marker() == "o"]
        assert "this angle" in labels and {line.get_color() for line in marks} >= {"tab:blue"}
        assert all(line.get_label().startswith("_") for line in marks)  # drawn through the one tuple entry, not twice


def test_a_float64_matrix_s_drift_is_decided_by_its_last_bits_not_only_by_its_rotation():
    """The chapter's "depends on how the matrix was computed": the same 200 rotations' matrices,
    built by SciPy instead of ``qe.to_matrix``, a few units apart in the last place, drift
    several times more over a million products (the stored step alone, in 40-digit mpmath)."""
    import mpmath
    from scipy.spatial.transform import Rotation

    steps = chapter.random_steps(SEEDS)
    ours = qe.to_matrix(steps)
    theirs = Rotation.from_quat(np.roll(steps, -1, axis=-1)).as_matrix()  # SciPy's order is (x, y, z, w)
    assert 0 < np.max(np.abs(theirs - ours) / np.spacing(np.abs(ours))) <= 8  # a few units in the last place
    drift_ours = chapter.stored_step_drift(steps, 1_000_000, np.float64)[1]
    drift_theirs = []
    with mpmath.workdps(40):
        for matrix in theirs:
            power = mpmath.matrix(matrix.tolist()) ** 1_000_000
            drift_theirs.append(float(mpmath.mnorm(power.T * power - mpmath.eye(3), "f")))
    drift_theirs = np.array(drift_theirs)
    assert 1.5e-10 < drift_ours.max() < 1.6e-10 and 0.12 < np.mean(drift_ours > 1e-10) < 0.22  # about one in six
    assert 6.6e-10 < drift_theirs.max() < 6.8e-10 and 0.68 < np.mean(drift_theirs > 1e-10) < 0.8  # about three in four


def test_the_tolerance_test_holds_every_step_at_about_half_its_tolerance_and_repairs_as_often_as_it_drifts():
    """"How often?": renormalising when ||q|² − 1| > 10⁻⁵ keeps every one of SEEDS random float32
    steps within about 5·10⁻⁶ (half the tolerance, to float32's rounding), and a step that drifts
    less is repaired less often. Elementwise, in the order of ``drift.repeat_quaternion``."""
    steps = chapter.random_steps(SEEDS)
    dw, dx, dy, dz = steps.astype(np.float32).T
    w, x, y, z = np.ones_like(dw), np.zeros_like(dw), np.zeros_like(dw), np.zeros_like(dw)
    worst, repairs = np.zeros(len(steps)), np.zeros(len(steps), int)
    for _ in range(20_000):
        w, x, y, z = (w * dw - x * dx - y * dy - z * dz, w * dx + x * dw + y * dz - z * dy,
                      w * dy - x * dz + y * dw + z * dx, w * dz + x * dy - y * dx + z * dw)
        length2 = w * w + x * x + y * y + z * z
        due = np.abs(length2 - np.float32(1)) > 1e-5
        length = np.sqrt(length2).astype(np.float32)
        w, x, y, z = (np.where(due, c / length, c) for c in (w, x, y, z))
        repairs += due
        worst = np.maximum(worst, np.abs(np.sqrt(sum(c.astype(float) ** 2 for c in (w, x, y, z))) - 1))
    reached = repairs > 0
    assert reached.mean() > 0.9 and np.all(worst < 5.05e-6) and np.all(worst[reached] > 4.8e-6)
    own = np.abs(chapter.stored_step_drift(steps, 1, np.float32)[0])  # each step's drift per product
    assert np.corrcoef(np.log(repairs[reached]), np.log(own[reached]))[0, 1] > 0.9
    step = qe.from_axis_angle([1, 2, 3], 0.01)  # and the chapter's own loop agrees with this one
    _, errors, count = drift.repeat_quaternion(step, 5_000, np.float32, record_every=1, renormalise=1e-5)
    assert count > 0 and np.abs(errors).max() < 5.05e-6


def test_the_shepperd_check_takes_minus_q_too(capsys):
    assert chapter.check_shepperd(lambda R: -shepperd_solution(R)) is True


def test_the_shepperd_exercise_s_hand_case_is_the_chapter_s_and_every_case_needs_its_branch():
    """Exercise 3's first case works by hand in ninths; each of its cases fails one wrong branch choice."""
    R = chapter.half_turn_matrix()
    assert np.allclose(R, 2 * np.outer([1, 2, 2], [1, 2, 2]) / 9 - np.eye(3)) and np.isclose(np.trace(R), -1)  # a half turn about (1, 2, 2)/3
    assert np.allclose(Rotation.from_matrix(R).as_quat(), [1 / 3, 2 / 3, 2 / 3, 0]) or np.allclose(Rotation.from_matrix(R).as_quat(), [-1 / 3, -2 / 3, -2 / 3, 0])
    assert np.allclose(shepperd_solution(R), [0, 1 / 3, 2 / 3, 2 / 3])
    assert np.all(np.isnan(chapter._naive_from_matrix(R)[1:]))  # the naive formula: 0 / 0
    for description, (matrix,) in chapter._shepperd_cases():  # SciPy agrees with the reference on every case
        scipy_q = np.roll(Rotation.from_matrix(matrix).as_quat(), 1)
        assert min(np.abs(scipy_q - qe.from_matrix(matrix)).max(), np.abs(scipy_q + qe.from_matrix(matrix)).max()) < 1e-12, description
    near = chapter._shepperd_cases()[3][1][0]
    assert np.abs(np.abs(chapter._naive_from_matrix(near)) - np.abs(qe.from_matrix(near))).max() > 1e-6  # naive fails the check at 179.9999° too
