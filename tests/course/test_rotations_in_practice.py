"""Chapter 10, rotations in practice: the checkers and the demos of its course module."""

import functools
from functools import cache

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy import integrate, stats
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu import directions, statistics
from quatedu.course import rotations_in_practice as chapter

D = np.deg2rad
THETA = sp.Symbol("theta", real=True)
RIGHT_CDF = (THETA - sp.sin(THETA)) / sp.pi
QUARTER_ABOUT_Y = qe.from_axis_angle([0, 1, 0], D(90))
QUARTER_ABOUT_Z = qe.from_axis_angle([0, 0, 1], D(90))

def matrix_distance_by_hand(theta):
    """Exercise 1, as a learner writes it: the chapter's formula."""
    return 2 * np.sqrt(2) * np.sin(theta / 2)


def shortest_arc_by_hand(u, v):
    """Exercise 5, as a learner writes it: (1 + u·v, u × v) normalised, and a half turn about u × e_k for v = −u."""
    q = np.concatenate([[1 + u @ v], np.cross(u, v)])
    if np.linalg.norm(q) < 1e-12:
        perpendicular = np.cross(u, np.eye(3)[np.argmin(np.abs(u))])
        return np.concatenate([[0.0], perpendicular / np.linalg.norm(perpendicular)])
    return q / np.linalg.norm(q)


def naive_shortest_arc(u, v):
    """The chapter's own naive shortest arc, as its cell writes it: 0/0 at v = −u."""
    u, v = u / np.linalg.norm(u), v / np.linalg.norm(v)
    q = np.concatenate([[1 + u @ v], np.cross(u, v)])
    return q / np.linalg.norm(q)


def _repaired_average(qs):
    """Exercise 4's repair, as a learner writes it."""
    qs = np.asarray(qs, dtype=float)
    total = np.sum(np.where((qs @ qs[0] < 0)[:, None], -qs, qs), axis=0)
    return total / np.linalg.norm(total)


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_matrix_distance_from_angle, matrix_distance_by_hand, False, lambda theta: theta, "angle distance"),
    (chapter.check_angle_cdf, RIGHT_CDF, False, (1 - sp.cos(THETA)) / sp.pi, "density itself"),
    (chapter.check_euler_oversampling, "b", False, "a", "1/3 of the samples"),
    (chapter.check_average, _repaired_average, False, chapter.buggy_average, "flipped sign"),
    (chapter.check_shortest_arc_by_hand, shortest_arc_by_hand, False, lambda u, v: shortest_arc_by_hand(v, u), "u × v"),
]


def _repaired_where_they_cancel_only(qs):
    """A repair of the case the text shows, q and −q cancelling to zero, and of no other."""
    total = np.sum(qs, axis=0)
    return np.asarray(qs[0], float) if np.linalg.norm(total) < 1e-9 else total / np.linalg.norm(total)


def _calling_the_checkers_answer(qs):
    return chapter.average_aligned(qs)


def _markleys_sign_then_added(qs):
    """Markley's mean called, here only for its sign: the exercise says not to call it."""
    qs = np.asarray(qs, dtype=float)
    return _added(np.where((qs @ statistics.markley_mean(qs) < 0)[:, None], -qs, qs))


def _added(qs):  # the learner's helper
    total = np.sum(qs, axis=0)
    return total / np.linalg.norm(total)


def _through_a_helper(qs):
    return _geodesic_helper(qs)


def _geodesic_helper(qs):
    return statistics.geodesic_mean(qs)


def _with_opposite(opposite_answer):
    """The right formula, and ``opposite_answer(u)`` at v = −u."""
    def arc(u, v):
        q = np.concatenate([[1 + u @ v], np.cross(u, v)])
        if np.linalg.norm(q) < 1e-12:
            return opposite_answer(u)
        return q / np.linalg.norm(q)
    return arc


_zero_at_opposite = _with_opposite(lambda u: np.zeros(4))
_fixed_fallback_axis = _with_opposite(lambda u: np.concatenate([[0.0], np.cross(u, [1.0, 0, 0]) / np.linalg.norm(np.cross(u, [1.0, 0, 0]))]))
_unnormalised_half_turn = _with_opposite(lambda u: np.concatenate([[0.0], np.cross(u, np.eye(3)[np.argmin(np.abs(u))])]))


def _exact_test_for_opposite(u, v):
    """v = −u tested exactly: at (2, 3, 6)/7, 1 + u·v may be 10⁻¹⁶, and the quaternion normalises to the identity."""
    q = np.concatenate([[1 + u @ v], np.cross(u, v)])
    if not q.any():
        return shortest_arc_by_hand(u, v)
    return q / np.linalg.norm(q)


def _axis_normalised_first(u, v):
    axis = np.cross(u, v)
    if np.allclose(u, -v):
        return shortest_arc_by_hand(u, v)
    theta = np.arccos(np.clip(u @ v, -1, 1))
    return np.concatenate([[np.cos(theta / 2)], np.sin(theta / 2) * axis / np.linalg.norm(axis)])


def _from_axis_angle(u, v):
    if np.allclose(u, -v):
        return shortest_arc_by_hand(u, v)
    return qe.from_axis_angle(np.cross(u, v), np.arccos(np.clip(u @ v, -1, 1)))


def _turned_by(angle_of, from_sine=False):
    """qe.from_axis_angle(u × v, angle_of(θ)), right where u × v = 0; θ from its sine with ``from_sine``."""
    def arc(u, v):
        axis = np.cross(u, v)
        if np.linalg.norm(axis) < 1e-12:
            return shortest_arc_by_hand(u, v)
        theta = np.linalg.norm(axis) if from_sine else np.arccos(np.clip(u @ v, -1, 1))
        return qe.from_axis_angle(axis, angle_of(theta))
    return arc


NOT_UNDERSTANDING = {
    chapter.check_matrix_distance_from_angle: [
        ("the course module's own formula, handed over (its defaults are the answer)", chapter._distance_formula, "course module's own"),
        ("the course module's reference, handed over", chapter._matrix_distance_from_identity, "course module's own"),
        ("the course module's formula, called", lambda theta: chapter._distance_formula(theta), "course module's _distance_formula"),
        ("a plane turn's matrix from transforms.Rotation2D", lambda theta: np.linalg.norm(np.eye(2) - qe.transforms.Rotation2D(theta).matrix()), "calls Rotation2D"),
        ("sympy's rot_axis3", lambda theta: float((sp.eye(3) - sp.rot_axis3(theta)).norm()), "calls rot_axis3"),
        ("a constant: the question's distance, from the solution", lambda theta: 2.0, "reads no input"),
        ("a constant: no distance", lambda theta: 0.0, "reads no input"),
        ("a constant: the half turn's 2√2, the value the text states", lambda theta: 2 * np.sqrt(2), "reads no input"),
        ("a repair of the question's case only", lambda theta: 2.0 if np.isclose(theta, np.pi / 2) else theta, "angle distance"),
        ("the library call it replaces", lambda theta: statistics.matrix_distance(qe.IDENTITY, qe.from_axis_angle([0, 0, 1], theta)),
         "calls matrix_distance"),
        ("the library function itself", statistics.matrix_distance, "library's own matrix_distance"),
        ("the chapter's numpy line, on quatedu's matrices",
         lambda theta: np.linalg.norm(np.eye(3) - qe.to_matrix(qe.from_axis_angle([0, 0, 1], theta))), "calls to_matrix"),
        ("SciPy's matrix", lambda theta: np.linalg.norm(np.eye(3) - Rotation.from_rotvec([0, 0, theta]).as_matrix()), "calls as_matrix"),
        ("sympy's matrix", lambda theta: float((sp.eye(3) - sp.Quaternion.from_axis_angle((0, 0, 1), theta).to_rotation_matrix()).norm()),
         "calls to_rotation_matrix"),
        ("the axes turned by qe.rotate, R's columns",
         lambda theta: np.linalg.norm(np.eye(3) - qe.rotate(qe.from_axis_angle([0, 0, 1], theta), np.eye(3))), "calls rotate"),
        ("SciPy's apply on the axes, R's columns",
         lambda theta: np.linalg.norm(np.eye(3) - Rotation.from_rotvec([0, 0, theta]).apply(np.eye(3))), "calls apply"),
        ("the transforms' AngleAxis matrix", lambda theta: np.linalg.norm(np.eye(3) - qe.transforms.AngleAxis(theta, [0, 0, 1]).matrix()),
         "calls AngleAxis"),
        ("the angle, the distance the text gives first", lambda theta: theta, "angle distance"),
        ("the quaternion chord", lambda theta: 2 * np.sin(theta / 4), "between the quaternions"),
        ("the square, not its root", lambda theta: 8 * np.sin(theta / 2) ** 2, "the square"),
        ("the whole angle: 2√2 sin θ", lambda theta: 2 * np.sqrt(2) * np.sin(theta), "θ/2, half the angle"),
        ("degrees fed to the sine", lambda theta: 2 * np.sqrt(2) * np.sin(np.degrees(theta) / 2), "degrees"),
        ("the quaternion chord's θ/4", lambda theta: 2 * np.sqrt(2) * np.sin(theta / 4), "θ/4"),
        ("the dot product not squared", lambda theta: np.sqrt(8 - 8 * np.cos(theta / 2)), "squares the dot product"),
        ("cos for sin, right at the quarter turn only", lambda theta: 2 * np.sqrt(2) * np.cos(theta / 2), "only at the quarter turn"),
        ("2 sin θ, right at the quarter turn only", lambda theta: 2 * np.sin(theta), "only at the quarter turn"),
    ],
    chapter.check_angle_cdf: [
        ("a constant: the 18 % of the solution", 0.18, "does not depend on θ"),
        ("a constant, as a string", "1", "does not depend on θ"),
        ("the library's density, not its integral", statistics.rotation_angle_density(THETA), "density itself"),
        ("every angle equally likely", THETA / sp.pi, "equally likely"),
        ("the probability of more than θ", 1 - RIGHT_CDF, "P(Θ > θ)"),
    ],
    chapter.check_euler_oversampling: [
        ("the wrong option a", "a", "1/3 of the samples"),
        ("the wrong option c", "c", "1/3 of the samples"),
        ("no option", "pitch", "choose one of"),
    ],
    chapter.check_average: [
        ("the course module's aligned sum, normalised", lambda qs: qe.normalize(chapter._aligned_sum(qs)), "course module's _aligned_sum"),
        ("the course module's aligned mean, normalised", lambda qs: qe.normalize(chapter._aligned_component_mean(qs)), "course module's _aligned_component_mean"),
        ("the buggy function unchanged", chapter.buggy_average, "flipped sign"),
        ("the library call it replaces, the component mean", statistics.naive_mean, "cancel"),
        ("a repair of the shown case only (q and −q cancelling)", _repaired_where_they_cancel_only, "even when it does not cancel"),
        ("a constant: the identity", lambda qs: qe.IDENTITY, "whatever qs holds"),
        ("the middle element", lambda qs: np.asarray(qs)[len(qs) // 2], "the middle one"),
        ("Markley's mean in place of the repair", statistics.markley_mean, "Markley's chordal mean"),
        ("SciPy's Rotation.mean in place of the repair", chapter._scipy_mean, "Markley's chordal mean"),
        ("the geodesic mean in place of the repair", statistics.geodesic_mean, "geodesic mean"),
        ("w made positive, at the exact half turn 180°", chapter._average_with_w_positive, "near a half turn"),
        ("the checker's own answer, called", _calling_the_checkers_answer, "checker's own answer"),
        ("the checker's own answer, handed in", chapter.average_aligned, "checker's own answer"),
        ("Markley's mean called for its sign", _markleys_sign_then_added, "calls markley_mean"),
        ("the geodesic mean, through a helper of the learner's own", _through_a_helper, "calls geodesic_mean"),
        ("every component made positive", chapter._absolute_components, "whole quaternion may change sign"),
        ("the first element", lambda qs: np.asarray(qs)[0], "the first one"),
    ],
    chapter.check_shortest_arc_by_hand: [
        ("the course module's turn about u × v, handed over", chapter._as_turned, "course module's own"),
        ("the course module's turn about u × v, called", lambda u, v: chapter._as_turned(u, v), "course module's _as_turned"),
        ("the course module's slip factory, right everywhere", chapter._at(lambda u, v: False, lambda u: u), "course module's own"),
        ("the course module's (1 + u·v, u × v), normalised", lambda u, v: qe.normalize(chapter._unnormalised(u, v)), "course module's _unnormalised"),
        ("a constant: the question's answer, from the solution", lambda u, v: QUARTER_ABOUT_Y, "reads no input"),
        ("a constant: the identity", lambda u, v: qe.IDENTITY, "reads no input"),
        ("a repair of the question's case only", lambda u, v: QUARTER_ABOUT_Y if np.allclose(u, [0, 0, 1]) else qe.IDENTITY,
         "no turn at all"),
        ("the library call it replaces", lambda u, v: directions.shortest_arc(u, v), "calls shortest_arc"),
        ("the library function itself", directions.shortest_arc, "library's own shortest_arc"),
        ("the library call, partly applied", functools.partial(directions.shortest_arc), "calls shortest_arc"),
        ("SciPy's align_vectors", lambda u, v: Rotation.align_vectors(v[None], u[None])[0].as_quat(scalar_first=True), "calls align_vectors"),
        ("SciPy's align_vectors itself", Rotation.align_vectors, "library's own align_vectors"),
        ("the chapter's naive formula, 0/0 at v = −u", naive_shortest_arc, "NaN"),
        ("the formula with a zero guard: the zero quaternion at v = −u", _zero_at_opposite, "zero quaternion"),
        ("an exact test for v = −u, which rounding slips past", _exact_test_for_opposite, "the identity, which leaves u at u"),
        ("an error at v = −u", lambda u, v: 1 / 0 if np.allclose(u, -v) else shortest_arc_by_hand(u, v), "raises an error"),
        ("a fixed fallback axis, u × x, zero for u = ±x", _fixed_fallback_axis, "NaN"),
        ("the half turn about u itself at v = −u", lambda u, v: np.concatenate([[0.0], u]) if np.allclose(u, -v) else shortest_arc_by_hand(u, v),
         "about u itself"),
        ("a perpendicular half turn, not unit, at v = −u", _unnormalised_half_turn, "not a unit quaternion"),
        ("the axis normalised first: 0/0 at u = v", _axis_normalised_first, "no turn needed"),
        ("from_axis_angle(u × v, θ): a zero axis at u = v", _from_axis_angle, "no turn needed"),
        ("the other order v × u", lambda u, v: shortest_arc_by_hand(v, u), "v × u"),
        ("the whole angle in the half-angle slot", lambda u, v: np.concatenate([[u @ v], np.cross(u, v)]), "half the angle"),
        ("the right numbers written scalar last", lambda u, v: np.roll(shortest_arc_by_hand(u, v), -1), "put w first"),
        ("degrees fed to from_axis_angle", _turned_by(np.degrees), "radians"),
        ("the half angle fed to from_axis_angle", _turned_by(lambda theta: theta / 2), "halves it itself"),
        ("(1 + u·v, u × v) not normalised", lambda u, v: np.concatenate([[1 + u @ v], np.cross(u, v)]), "before normalising"),
        ("(1 + u·v, u × v) divided by 2", lambda u, v: np.concatenate([[1 + u @ v], np.cross(u, v)]) / 2, "its length is 1/√2"),
        ("the angle from arcsin, at most 90°", _turned_by(np.arcsin, from_sine=True), "at most 90°"),
    ],
}

(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_average_checker_exposes_the_exact_half_turn():
    """Its half-turn set holds the half turn itself, 180°, where w = cos 90° is zero up to rounding."""
    near_half = dict(chapter.average_cases())["turns near a half turn"][0]
    assert np.any(np.abs(near_half[:, 0]) < 1e-15)


def test_the_uneven_set_tells_the_three_means_apart():
    """On turns by 0°, 0° and 120° about z: component mean 2 atan(sin 60° / (2 + cos 60°)), Markley 30°, geodesic 40°."""
    qs = dict(chapter.average_cases())["turns by 0°, 0° and 120° about z"][0]
    scipy = Rotation.from_quat(qs, scalar_first=True)
    component = 2 * np.arctan2(np.sin(D(60)), 2 + np.cos(D(60)))
    assert np.isclose(qe.to_axis_angle(chapter.average_aligned(qs))[1], component)
    assert np.isclose(np.degrees(component), 38.2, atol=0.05)
    assert np.isclose(scipy.mean().magnitude(), D(30))
    assert np.isclose(qe.to_axis_angle(statistics.geodesic_mean(qs))[1], D(40))


# --- exercise 1: the matrix distance from the angle ----------------------------------------------


@pytest.mark.parametrize(
    "wrong, words",
    [
        (lambda theta: theta, "angle distance"),
        (lambda theta: 2 * np.sin(theta / 4), "between the quaternions"),
        (lambda theta: 8 * np.sin(theta / 2) ** 2, "the square"),
        (lambda theta: 2 * np.sqrt(2) * np.sin(theta), "θ/2, half the angle"),
        (lambda theta: 2 * np.sqrt(2) * np.sin(np.degrees(theta) / 2), "degrees"),
        (lambda theta: 2 * np.sqrt(2) * np.sin(np.radians(theta) / 2), "already in radians"),
        (lambda theta: 2 * np.sin(theta / 2), "one more factor √2"),
        (lambda theta: np.sqrt(2) * theta, "slope near θ = 0"),
    ],
)
def test_matrix_distance_checker_names_each_slip(wrong, words, capsys):
    assert chapter.check_matrix_distance_from_angle(wrong) is False
    assert words in capsys.readouterr().out


def _by_hand_about_z(theta):
    """The matrix of a turn about z written out, and its distance from I: no library matrix."""
    c, s = np.cos(theta), np.sin(theta)
    return np.linalg.norm(np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) - np.eye(3))


@pytest.mark.parametrize("right", [
    matrix_distance_by_hand,
    lambda theta: np.sqrt(8 - 8 * np.cos(theta / 2) ** 2),  # the identity, 8 − 8 (p·q)²
    lambda theta: np.sqrt(8) * abs(np.sin(theta / 2)),
    lambda theta: float(2 * sp.sqrt(2) * sp.sin(sp.Float(theta) / 2)),  # sympy's sine
    _by_hand_about_z,
])
def test_matrix_distance_checker_accepts_every_right_function(right, capsys):
    assert chapter.check_matrix_distance_from_angle(right) is True


def test_matrix_distance_checker_is_quiet_for_the_stub(capsys):
    def stub(theta):
        ...

    assert chapter.check_matrix_distance_from_angle(stub) is None
    assert chapter.check_matrix_distance_from_angle(...) is None
    assert capsys.readouterr().out == ""


def test_the_matrix_distance_cases_are_the_librarys_and_scipys():
    """The formula is the library's distance at every case, on SciPy's matrices too, whatever the axis;
    the question's quarter turn about z is 2 apart from the identity."""
    for _, (theta,) in chapter.MATRIX_DISTANCE_CASES:
        for axis in ([0, 0, 1], [1, 2, 3]):
            q = qe.from_axis_angle(axis, theta)
            scipy_matrix = Rotation.from_quat(q, scalar_first=True).as_matrix()
            assert np.isclose(statistics.matrix_distance(qe.IDENTITY, q), matrix_distance_by_hand(theta))
            assert np.isclose(np.linalg.norm(np.eye(3) - scipy_matrix), matrix_distance_by_hand(theta))
    assert np.isclose(statistics.matrix_distance(qe.IDENTITY, QUARTER_ABOUT_Z), 2)


def test_each_matrix_distance_slip_is_wrong_where_it_is_named(capsys):
    """Every named slip differs from the right distance on some case (else it could not be named),
    and none matches the right one on the question's quarter turn but the two said to."""
    right_at_the_quarter_turn = []
    for slip, message in chapter.MATRIX_DISTANCE_MISTAKES:
        values = [slip(theta) - matrix_distance_by_hand(theta) for _, (theta,) in chapter.MATRIX_DISTANCE_CASES]
        assert not np.allclose(values, 0), message
        if np.isclose(values[0], 0):
            right_at_the_quarter_turn.append(message)
    assert len(right_at_the_quarter_turn) == 2 and all("only at the quarter turn" in m for m in right_at_the_quarter_turn)


# --- derive: the distribution of the angle -----------------------------------------------------


@pytest.mark.parametrize(
    "right",
    [
        RIGHT_CDF,
        THETA / sp.pi - sp.sin(THETA) / sp.pi,
        "(theta - sin(theta))/pi",
        (sp.Symbol("theta") - sp.sin(sp.Symbol("theta"))) / sp.pi,  # a theta without real=True
        sp.integrate(statistics.rotation_angle_density(sp.Symbol("t", real=True)), (sp.Symbol("t", real=True), 0, THETA)),
        sp.integrate(2 / sp.pi * sp.sin(sp.Symbol("t") / 2) ** 2, (sp.Symbol("t"), 0, THETA)),
    ],
)
def test_angle_cdf_checker_accepts_every_form_of_the_answer(right, capsys):
    assert chapter.check_angle_cdf(right) is True
    assert "✅" in capsys.readouterr().out


@pytest.mark.parametrize(
    "wrong, words",
    [
        (THETA / sp.pi, "equally likely"),
        ((1 - sp.cos(THETA)) / sp.pi, "density itself"),
        (2 / sp.pi * sp.sin(THETA / 2) ** 2, "density itself"),
        ((THETA + sp.sin(THETA)) / sp.pi, "sign slip"),
        ((THETA - sp.sin(THETA)) / (2 * sp.pi), "integrates to 1"),
        (1 - RIGHT_CDF, "P(Θ > θ)"),
        (THETA - sp.sin(THETA), "factor 1/π"),
        (sp.Symbol("phi") / sp.pi, "does not define"),
    ],
)
def test_angle_cdf_checker_names_each_slip(wrong, words, capsys):
    assert chapter.check_angle_cdf(wrong) is False
    assert words in capsys.readouterr().out


# --- the chapter's random claims, re-run over course_laws.SEEDS ---------------------------------

#: The chapter's sample size for random rotations.
SAMPLES = 5000


@cache
def _samples():
    """Per seed, as the chapter draws them: uniform (Shoemake and Gaussian), SciPy's, and the Euler box."""
    uniform = np.stack([statistics.random_rotations(SAMPLES, rng=seed) for seed in SEEDS])
    gaussian = np.stack([statistics.random_rotations(SAMPLES, rng=seed, method="gaussian") for seed in SEEDS])
    scipy = np.stack([Rotation.random(SAMPLES, rng=seed).as_quat(scalar_first=True) for seed in SEEDS])
    box = np.stack([np.random.default_rng(seed).uniform([-np.pi, -np.pi / 2, -np.pi], [np.pi, np.pi / 2, np.pi], size=(SAMPLES, 3))
                    for seed in SEEDS])
    return uniform, gaussian, scipy, box, qe.from_euler(box, "ZYX")


def _angles(q):
    return 2 * np.arccos(np.clip(np.abs(q[..., 0]), 0, 1))  # by hand, not quatedu's to_axis_angle


def _fit_p_values(angles):
    """The chapter's chi-square test of 18 bins, one p-value per seed (row)."""
    edges = np.linspace(0, np.pi, 19)
    expected = SAMPLES * np.array([integrate.quad(lambda t: (1 - np.cos(t)) / np.pi, a, b)[0] for a, b in zip(edges[:-1], edges[1:])])
    bins = np.clip(np.searchsorted(edges, angles, side="right") - 1, 0, 17)
    counts = np.stack([np.bincount(row, minlength=18) for row in bins])
    return stats.chisquare(counts, expected, axis=1).pvalue


def test_every_uniform_sampler_fits_as_a_true_fit_does_and_the_euler_box_never():
    """'Over 200 seeds their p-values spread evenly over (0, 1) … about one in a hundred below 0.01;
    the Euler box's is below 10⁻⁷ for every seed.'"""
    uniform, gaussian, scipy, _, euler_box = _samples()
    fixed = qe.from_axis_angle([3, -1, 2], 2.0)
    for name, q in (("uniform", uniform), ("gaussian", gaussian), ("SciPy", scipy), ("turned", qe.multiply(fixed, uniform))):
        p_values = _fit_p_values(_angles(q))
        assert stats.kstest(p_values, "uniform").pvalue > 0.01, name  # a true fit's p-values are uniform
        assert np.mean(p_values < 0.01) <= 0.03, name
    assert np.max(_fit_p_values(_angles(euler_box))) < 1e-7


def test_a_uniformly_turned_nose_has_a_uniform_height_for_every_seed():
    uniform, *_ = _samples()
    heights = qe.rotate(uniform, [1, 0, 0])[..., 2]
    p_values = np.array([stats.kstest(row, stats.uniform(-1, 2).cdf).pvalue for row in heights])
    assert stats.kstest(p_values, "uniform").pvalue > 0.01 and np.mean(p_values < 0.01) <= 0.03


def test_the_angle_cdf_matches_the_samples_for_every_seed():
    """'within 0.02 of 18 % for every one of 200 seeds of 5000 samples'"""
    uniform, *_ = _samples()
    below = np.mean(_angles(uniform) < np.pi / 2, axis=1)
    assert np.max(np.abs(below - float(RIGHT_CDF.subs(THETA, sp.pi / 2)))) < 0.02


# --- predict: what uniform Euler angles over-sample --------------------------------------------


@pytest.mark.parametrize("answer", ["b", "B", " b "])
def test_euler_oversampling_accepts_b_in_any_case(answer, capsys):
    assert chapter.check_euler_oversampling(answer) is True


@pytest.mark.parametrize("answer", ["a", "c"])
def test_euler_oversampling_reveals_the_numbers_to_a_wrong_prediction(answer, capsys):
    assert chapter.check_euler_oversampling(answer) is False
    out = capsys.readouterr().out
    assert chapter.OVERSAMPLED_CHOICES[answer] in out and "13%" in out


def test_the_euler_box_oversamples_steep_noses_as_revealed_for_every_seed():
    """'1/3 … and 13 %, each within 0.02 for every seed'"""
    uniform, _, _, box, euler_box = _samples()
    steep = np.sin(D(60))
    box_heights = Rotation.from_euler("ZYX", box.reshape(-1, 3)).apply([1, 0, 0])[:, 2].reshape(len(SEEDS), SAMPLES)  # SciPy's
    uniform_heights = qe.rotate(uniform, [1, 0, 0])[..., 2]
    assert np.allclose(qe.rotate(euler_box, [1, 0, 0])[..., 2], box_heights)
    assert np.max(np.abs(np.mean(np.abs(box_heights) > steep, axis=1) - 1 / 3)) < 0.02
    assert np.max(np.abs(np.mean(np.abs(uniform_heights) > steep, axis=1) - (1 - np.sqrt(3) / 2))) < 0.02


def test_the_euler_box_undersamples_rotations_near_the_identity_for_every_seed():
    """'between 0.6 and 0.85 of what the density predicts, for every seed (median 0.72)'"""
    *_, euler_box = _samples()
    ratio = np.mean(_angles(euler_box) < 1.0, axis=1) / float(RIGHT_CDF.subs(THETA, 1.0))
    assert 0.6 < ratio.min() and ratio.max() < 0.85 and 0.7 < np.median(ratio) < 0.74


def _clusters():
    """The chapter's cluster, per seed: 50 turns up to 0.6 rad around a centre, each with a random sign."""
    centre = qe.from_axis_angle([1, 2, 3], 0.7)
    clusters = []
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        scatter = qe.from_axis_angle(rng.normal(size=(50, 3)), rng.uniform(0, 0.6, 50))
        clusters.append(qe.multiply(centre, scatter) * rng.choice([-1.0, 1.0], size=(50, 1)))
    return centre, np.stack(clusters)


def test_markleys_mean_lands_near_the_centre_and_the_component_mean_does_not_for_every_seed():
    """'Markley's mean … a median 0.04 rad from the centre, never more than 0.11 rad; the component mean
    a median 0.45 rad, never less than 0.05 rad, and up to nearly a half turn.'"""
    centre, clusters = _clusters()
    centre_rotation = Rotation.from_quat(centre, scalar_first=True)
    markley = np.array([(Rotation.from_quat(c, scalar_first=True).mean() * centre_rotation.inv()).magnitude() for c in clusters])
    sums = clusters.sum(axis=1)
    component = (Rotation.from_quat(sums / np.linalg.norm(sums, axis=1, keepdims=True), scalar_first=True) * centre_rotation.inv()).magnitude()
    ours = np.array([statistics.angle_distance(statistics.markley_mean(c), centre) for c in clusters])
    assert np.allclose(ours, markley, atol=1e-9)
    assert markley.max() < 0.11 and 0.035 < np.median(markley) < 0.045
    assert component.min() > 0.05 and 0.445 < np.median(component) < 0.455 and component.max() > 3.1  # 0.45, to the digits said


# --- debug: the average of rotations -----------------------------------------------------------


def test_average_checker_accepts_the_aligned_mean_either_sign(capsys):
    def aligned(qs):  # the repair, written by the learner
        qs = np.asarray(qs, dtype=float)
        total = np.sum(np.where((qs @ qs[0] < 0)[:, None], -qs, qs), axis=0)
        return total / np.linalg.norm(total)

    assert chapter.check_average(aligned) is True
    assert chapter.check_average(lambda qs: -aligned(qs)) is True  # −q is the same rotation
    assert chapter.check_average(lambda qs: statistics.naive_mean(np.where((qs @ qs[0] < 0)[:, None], -qs, qs))) is True  # the library's component mean, aligned


def test_average_checker_reads_the_code_and_never_runs_a_refused_call(capsys):
    ran = []

    def calls_markley(qs):
        ran.append(True)
        return statistics.markley_mean(qs)

    assert chapter.check_average(calls_markley) is False
    assert "calls markley_mean" in capsys.readouterr().out and not ran


@pytest.mark.parametrize(
    "function, words",
    [
        (chapter.buggy_average, "q and −q are one rotation"),
        (chapter._average_with_w_positive, "near a half turn"),
        (chapter._aligned_sum, "divide it by its length"),
        (chapter._aligned_component_mean, "dividing by n"),
        (lambda qs: np.asarray(qs)[0], "the first one"),
    ],
)
def test_average_checker_names_each_slip(function, words, capsys):
    assert chapter.check_average(function) is False
    assert words in capsys.readouterr().out


def test_average_checker_is_quiet_for_the_stub_and_reports_a_crash(capsys):
    def stub(qs):
        ...

    assert chapter.check_average(stub) is None
    assert capsys.readouterr().out == ""

    def crashes(qs):
        raise ZeroDivisionError("oops")

    assert chapter.check_average(crashes) is False
    assert "ZeroDivisionError" in capsys.readouterr().out


def test_every_symmetric_average_case_exposes_no_disagreement_between_the_means():
    for description, (qs,) in chapter.average_cases():
        if description == "turns by 0°, 0° and 120° about z":
            continue  # the one set that tells the means apart
        aligned = chapter.average_aligned(qs)
        assert statistics.angle_distance(aligned, statistics.markley_mean(qs)) < 1e-9
        assert statistics.angle_distance(aligned, statistics.geodesic_mean(qs)) < 1e-9


def test_the_bug_is_exposed_by_some_case():
    wrong = [not np.allclose(np.abs(qe.dot(np.nan_to_num(chapter.buggy_average(qs)), chapter.average_aligned(qs))), 1)
             for _, (qs,) in chapter.average_cases()]
    assert any(wrong) and not all(wrong)


# --- exercise 5: the shortest arc ------------------------------------------------------------------


@pytest.mark.parametrize(
    "wrong, words",
    [
        (lambda u, v: shortest_arc_by_hand(v, u), "v × u"),
        (lambda u, v: np.concatenate([[u @ v], np.cross(u, v)]), "half the angle"),
        (lambda u, v: np.concatenate([[1 + u @ v], np.cross(u, v)]), "normalising"),
        (lambda u, v: np.roll(shortest_arc_by_hand(u, v), -1), "bisector"),  # the right answer written scalar last
        (_turned_by(np.degrees), "radians"),
        (_turned_by(np.radians), "already in radians"),
        (_turned_by(lambda theta: theta / 2), "halves it itself"),
        (naive_shortest_arc, "0/0"),
        (_zero_at_opposite, "zero quaternion"),
    ],
)
def test_shortest_arc_checker_names_each_slip(wrong, words, capsys):
    assert chapter.check_shortest_arc_by_hand(wrong) is False
    assert words in capsys.readouterr().out


def _any_perpendicular(rng):
    """A right answer whose half turn at v = −u is about a random axis perpendicular to u, of either sign."""
    def arc(u, v):
        q = np.concatenate([[1 + u @ v], np.cross(u, v)])
        if np.linalg.norm(q) < 1e-12:
            n = np.cross(u, rng.normal(size=3))
            return rng.choice([-1.0, 1.0]) * np.concatenate([[0.0], n / np.linalg.norm(n)])
        return q / np.linalg.norm(q)
    return arc


def _through_the_bisector(u, v):
    """Hamilton's product h û* with the bisector h, as directions' docstring has it; its own care at v = −u."""
    h = u + v
    if np.linalg.norm(h) < 1e-12:
        return shortest_arc_by_hand(u, v)
    h = h / np.linalg.norm(h)
    return qe.multiply(np.concatenate([[0.0], h]), qe.conjugate(np.concatenate([[0.0], u])))


def _shortest_arc(u, v):  # a helper of the learner's own, named like the library's: theirs
    return shortest_arc_by_hand(u, v)


@pytest.mark.parametrize("right", [
    shortest_arc_by_hand,
    lambda u, v: -shortest_arc_by_hand(u, v),  # −q is the same rotation
    _through_the_bisector,
    lambda u, v: _shortest_arc(u, v),
    *[_any_perpendicular(np.random.default_rng(seed)) for seed in range(20)],
])
def test_shortest_arc_checker_accepts_every_half_turn_at_the_antipode(right, capsys):
    assert chapter.check_shortest_arc_by_hand(right) is True
    assert "✅" in capsys.readouterr().out


def test_shortest_arc_checker_is_quiet_for_the_stub_and_reads_without_running(capsys):
    def stub(u, v):
        ...

    ran = []

    def calls_the_library(u, v):
        ran.append(True)
        return directions.shortest_arc(u, v)

    assert chapter.check_shortest_arc_by_hand(stub) is None
    assert chapter.check_shortest_arc_by_hand(...) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_shortest_arc_by_hand(calls_the_library) is False and not ran
    assert "calls shortest_arc" in capsys.readouterr().out


def test_the_shortest_arc_checker_leaves_the_cases_as_they_were(capsys):
    """A learner's function that normalises u and v in place is given copies."""
    before = [tuple(np.array(arg) for arg in args) for _, args in chapter.SHORTEST_ARC_CASES]

    def in_place(u, v):
        u *= 2.0
        v *= 2.0
        return shortest_arc_by_hand(u / 2, v / 2)

    assert chapter.check_shortest_arc_by_hand(in_place) is True
    for (_, args), kept in zip(chapter.SHORTEST_ARC_CASES, before):
        assert all(np.array_equal(a, b) for a, b in zip(args, kept))


def test_the_shortest_arc_cases_are_what_they_say():
    """The library's answer takes u to v at every case and agrees with SciPy's; at v = −u it is one half turn of many,
    the opposite cases include each coordinate axis, and the pairs are 64° and 119° apart."""
    for description, (u, v) in chapter.SHORTEST_ARC_CASES:
        q = directions.shortest_arc(u, v)
        assert np.allclose(qe.rotate(q, u), v), description
        scipy_turn = Rotation.align_vectors(v[None], u[None])[0].as_quat(scalar_first=True)
        assert np.isclose(abs(q @ scipy_turn), 1), description
    assert np.allclose(directions.shortest_arc([0, 0, 1], [1, 0, 0]), QUARTER_ABOUT_Y)
    opposite = [u for _, (u, v) in chapter.SHORTEST_ARC_CASES if np.array_equal(v, -u)]
    assert all(any(np.array_equal(u, e) for u in opposite) for e in np.eye(3)) and len(opposite) == 4
    angles = [np.degrees(np.arccos(u @ v)) for _, (u, v) in chapter.SHORTEST_ARC_CASES[1:3]]
    assert np.allclose(angles, [63.6, 119.3], atol=0.05)


def test_the_bisector_slip_takes_z_to_x_by_a_half_turn():
    bisector_half_turn = np.array([0, np.sqrt(0.5), 0, np.sqrt(0.5)])
    assert np.allclose(qe.rotate(bisector_half_turn, [0, 0, 1]), [1, 0, 0])
    assert np.isclose(statistics.angle_distance(qe.IDENTITY, bisector_half_turn), np.pi)
    assert np.allclose(np.roll(QUARTER_ABOUT_Y, -1), bisector_half_turn)  # the answer, scalar last


def test_every_rotation_that_takes_u_to_minus_u_is_a_perpendicular_half_turn():
    """Why the checker accepts exactly the unit (0, n̂) with n̂ ⊥ u at v = −u: any turn taking u to −u is one."""
    rng = np.random.default_rng(11)
    for u in rng.normal(size=(50, 3)):
        u = u / np.linalg.norm(u)
        some = qe.multiply(directions.shortest_arc(u, -u), qe.from_axis_angle(u, rng.uniform(-np.pi, np.pi)))
        assert np.allclose(qe.rotate(some, u), -u)
        assert np.isclose(some[0], 0) and np.isclose(some[1:] @ u, 0)


def test_the_average_slips_are_not_unit_quaternions():
    (_, (spread,)), *_ = chapter.average_cases()  # the first case, three different turns
    for slip in (chapter._aligned_sum, chapter._aligned_component_mean):
        assert not np.isclose(np.linalg.norm(slip(spread)), 1)


# --- the demos' mathematics --------------------------------------------------------------------


def test_the_twist_limit_keeps_the_nose_and_bounds_the_twist():
    rng = np.random.default_rng(4)
    for q in statistics.random_rotations(200, rng=rng):
        limit = rng.uniform(0, np.pi)
        limited, swing, angle = chapter.limit_twist(q, limit)
        assert np.allclose(qe.rotate(limited, chapter.ARM_AXIS), qe.rotate(q, chapter.ARM_AXIS))
        assert abs(directions.twist_angle(limited, chapter.ARM_AXIS)) <= limit + 1e-12
        assert np.isclose(angle, directions.twist_angle(q, chapter.ARM_AXIS))


def test_the_twist_dial_never_prints_minus_zero():
    assert chapter._signed_degrees(-1e-3) == "+0°"
    assert chapter._signed_degrees(D(-23.6)) == "-24°"
    assert chapter._signed_degrees(np.pi) == "+180°"


def test_the_shortest_arc_demo_target_is_a_unit_vector_at_its_angles():
    assert np.allclose(chapter.target_direction(0, 0), [1, 0, 0])
    assert np.allclose(chapter.target_direction(90, 0), [0, 1, 0])
    assert np.allclose(chapter.target_direction(0, 90), [0, 0, 1])
    assert np.isclose(np.linalg.norm(chapter.target_direction(37, -21)), 1)


def test_the_opening_picture_misses_by_a_half_turn():
    first, second = chapter.trap_quaternions()
    right = qe.from_axis_angle([0, 0, 1], D(np.mean(chapter.TRAP_YAWS_DEGREES)))
    assert np.isclose(statistics.angle_distance(statistics.naive_mean([first, second]), right), 0, atol=1e-12)
    assert np.isclose(statistics.angle_distance(statistics.naive_mean([first, -second]), right), np.pi)
