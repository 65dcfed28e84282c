"""Conventions, fingerprinted: the probes recover simulated libraries, SciPy, sympy, quatedu and the
source tutorial's C++ class (quatedu.course.source_tutorial); the simulated libraries behave as real
ones; a probe says "not offered" or "inconsistent" where it must. (The mystery boxes and the grader are course material: tests/course.)"""

import dataclasses
import itertools
import operator
import warnings

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from named_quaternions import random_quaternions
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu import conventions as cv
from quatedu.course.source_tutorial import tutorial_box

QUATEDU_TRUTH = cv.hidden_truth()
ALGEBRA = {"storage": cv.STORAGES, "product": cv.PRODUCTS, "rotations": cv.SENSES, "matrix": cv.MATRICES}
EULER = {
    "euler_units": cv.UNITS,
    "euler_names": cv.EULER_NAMES,
    "euler_angles": ("as named", "reversed"),
    "euler_sequence": (None, "ZYX", "xyz", "zxz"),
    "gimbal_lock": cv.GIMBAL_CHOICES,
}


def combinations(options):
    return [dict(zip(options, values)) for values in itertools.product(*options.values())]


def expected(**differences):
    return cv.Fingerprint(QUATEDU_TRUTH | differences)


# --- every simulated combination -----------------------------------------------------------


@pytest.mark.parametrize("choices", combinations(ALGEBRA), ids=str)
def test_fingerprint_recovers_every_algebra_and_matrix_choice(choices):
    assert cv.fingerprint(cv.simulated_library(**choices)) == cv.hidden_truth(**choices)


@pytest.mark.parametrize("choices", combinations(EULER), ids=str)
def test_fingerprint_recovers_every_euler_choice(choices):
    assert cv.fingerprint(cv.simulated_library(**choices)) == cv.hidden_truth(**choices)


@settings(max_examples=40, deadline=None)
@given(st.fixed_dictionaries({option: st.sampled_from(values) for option, values in (ALGEBRA | EULER).items()}))
def test_fingerprint_recovers_any_mixture_of_choices(choices):
    assert cv.fingerprint(cv.simulated_library(**choices)) == cv.hidden_truth(**choices)


# --- the simulated libraries behave as real ones -------------------------------------------


def test_a_scalar_last_hamilton_box_behaves_exactly_as_scipy(rng):
    box = cv.simulated_library(storage="scalar last")
    stored_a, stored_b = random_quaternions(rng, 2)  # read as SciPy reads them: (x, y, z, w)
    a, b = Rotation.from_quat(stored_a), Rotation.from_quat(stored_b)
    v = rng.normal(size=3)
    assert np.allclose(box.apply(stored_a, v), a.apply(v))
    assert np.allclose(box.to_matrix(stored_a), a.as_matrix())
    assert cv.probe_storage(box) == "scalar last"
    assert np.allclose(box.apply(box.compose(stored_a, stored_b), v), (a * b).apply(v))
    angles = rng.uniform(-1, 1, 3)
    for name in ("xyz", "XYZ", "zxz", "ZYX"):
        assert np.allclose(box.apply(box.from_euler(angles, name), v), Rotation.from_euler(name, angles).apply(v))
        assert np.allclose(box.to_euler(stored_a, name), a.as_euler(name))


def test_a_jpl_passive_box_uses_trawnys_product_and_matrix(rng):
    # Trawny & Roumeliotis (2005), scalar last: q ⊗ p = (q4 p + p4 q - q × p, q4 p4 - q·p),
    # C(q) = (2 q4² - 1) I - 2 q4 [q×] + 2 q qᵀ, which maps world coordinates to the body's.
    box = cv.simulated_library(storage="scalar last", product="JPL", rotations="passive")
    q, p = random_quaternions(rng, 2)
    vector_part = q[3] * p[:3] + p[3] * q[:3] - np.cross(q[:3], p[:3])
    assert np.allclose(box.multiply_arrays(q, p), [*vector_part, q[3] * p[3] - q[:3] @ p[:3]])
    x, y, z = q[:3]
    cross = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])  # [q×]: cross @ v = q × v
    C = (2 * q[3] ** 2 - 1) * np.eye(3) - 2 * q[3] * cross + 2 * np.outer(q[:3], q[:3])
    v = rng.normal(size=3)
    assert np.allclose(box.apply(q, v), C @ v)
    assert np.allclose(box.to_matrix(q), C)


def test_direct3d_and_opengl_flat_matrices_are_the_same_numbers(rng):
    R = qe.to_matrix(random_quaternions(rng, 1)[0])
    direct3d = R.T.ravel()  # row vectors (v' = v Rᵀ), stored row by row
    opengl = R.ravel(order="F")  # column vectors (v' = R v), stored column by column
    assert np.array_equal(direct3d, opengl)
    for flat in (lambda q: qe.to_matrix(q).T.ravel(), lambda q: qe.to_matrix(q).ravel(order="F")):
        assert cv.probe_matrix(dataclasses.replace(qe_box(), to_matrix=flat)) == "flat column-major"


# --- real libraries --------------------------------------------------------------------------


def camera_directions():
    """quatedu's named directions: its camera's right, up and forward (it looks down −z, as OpenGL)."""
    camera = qe.camera.Camera()
    return camera.right, camera.up, camera.forward


def qe_box():
    return cv.BlackBox("quatedu", from_array=np.asarray, to_matrix=qe.to_matrix, apply=qe.rotate,
                       compose=qe.multiply, from_euler=qe.from_euler, to_euler=qe.to_euler,
                       multiply_arrays=qe.multiply, construct=qe.Quaternion, directions=camera_directions)


def scipy_box():
    return cv.BlackBox(
        "SciPy Rotation",
        from_array=Rotation.from_quat,
        to_matrix=Rotation.as_matrix,
        apply=Rotation.apply,
        compose=operator.mul,
        from_euler=lambda angles, seq: Rotation.from_euler(seq, angles),
        to_euler=Rotation.as_euler,
    )


def test_quatedu_fingerprints_as_its_own_conventions():
    assert cv.fingerprint(qe_box()) == QUATEDU_TRUTH
    assert cv.fingerprint(cv.simulated_library()) == QUATEDU_TRUTH


#: The cells a library without a four-number constructor or named directions has.
NO_CONSTRUCTOR_NOR_DIRECTIONS = {"constructor": cv.NOT_OFFERED, "handedness": cv.NO_DIRECTIONS}


def test_scipy_rotation_is_scalar_last_hamilton_with_a_gimbal_lock_warning():
    # from_quat normalises a non-unit quaternion; SciPy names no right, up or forward
    assert cv.fingerprint(scipy_box()) == expected(storage="scalar last", **NO_CONSTRUCTOR_NOR_DIRECTIONS)


def sympy_box(exact=True):
    """sympy's Quaternion as its documentation describes it: (a, b, c, d) = a + bi + cj + dk."""
    number = (lambda a: sp.nsimplify(a, [sp.pi])) if exact else sp.Float

    def product(p, q):
        pq = sp.Quaternion(*p) * sp.Quaternion(*q)
        return pq.a, pq.b, pq.c, pq.d

    return cv.BlackBox(
        "sympy Quaternion",
        from_array=lambda numbers: sp.Quaternion(*numbers),
        to_matrix=lambda q: q.to_rotation_matrix(),
        # q v q*, in floats: exact trigonometric norms are slow to simplify, and the same turn
        apply=lambda q, v: sp.Quaternion.rotate_point(tuple(v), q.evalf()),
        compose=operator.mul,
        from_euler=lambda angles, seq: sp.Quaternion.from_euler([number(a) for a in angles], seq),
        to_euler=lambda q, seq: q.to_euler(seq),
        multiply_arrays=product,
        construct=sp.Quaternion,
    )


def test_sympy_quaternion_is_scalar_first_hamilton_and_silent_at_gimbal_lock():
    # sympy reads lowercase names as extrinsic and uppercase as intrinsic (its docstrings and
    # code; the error message of its name check says the opposite) and, at an exact gimbal
    # lock, sets the third angle to zero without a warning.
    # (rotate_point normalises q, so a non-unit q turns as q/|q|)
    assert cv.fingerprint(sympy_box()) == expected(**{"gimbal lock": "third angle 0", "handedness": cv.NO_DIRECTIONS})


def test_sympy_does_not_see_gimbal_lock_in_floating_point():
    # its lock test is exact (is_eq(c, 0)): in floats it splits the turn between two angles,
    # which still rebuild the rotation
    assert cv.probe_gimbal_lock(sympy_box(exact=False)) == "neither angle 0"


def test_the_source_tutorials_class_is_scalar_last_with_its_matrix_listed_row_by_row():
    # the class as the tutorial prints it: getMatrix lists R row by row (its comment says
    # column-major, so OpenGL would read Rᵀ), and rotate normalises the vector first
    assert cv.fingerprint(tutorial_box()) == expected(**{
        "storage": "scalar last", "constructor": "scalar last", "matrix": "flat row-major",
        "vector lengths": "normalised", "non-unit q": "scales by |q|²", "handedness": cv.NO_DIRECTIONS,
        "euler units": "degrees",
        "euler xyz": "ignored", "euler XYZ": "ignored",
        "euler angles": "fixed: 'xyz' of (a3, a1, a2)",  # roll about x, then pitch about y, then yaw
        "gimbal lock": "not offered",
    })  # fmt: skip


#: The cells read before "vector lengths", "non-unit q", "handedness" and "constructor" were added:
#: the optional libraries are checked on these (their boxes offer no constructor and no directions).
ALL_BUT_GIMBAL = [cell for cell in cv.PROBES
                  if cell not in ("gimbal lock", "constructor", "vector lengths", "non-unit q", "handedness")]


def test_numpy_quaternion_is_scalar_first_hamilton_with_zyz_euler_angles():
    quaternion = pytest.importorskip("quaternion")
    box = cv.BlackBox(
        "numpy-quaternion",
        from_array=quaternion.from_float_array,
        to_matrix=quaternion.as_rotation_matrix,
        apply=quaternion.rotate_vectors,
        compose=operator.mul,
        from_euler=lambda angles, seq: quaternion.from_euler_angles(angles),  # R_z(α) R_y(β) R_z(γ)
        multiply_arrays=lambda p, q: quaternion.as_float_array(
            quaternion.from_float_array(p) * quaternion.from_float_array(q)
        ),
    )
    found = cv.fingerprint(box)
    truth = expected(**{"euler xyz": "ignored", "euler XYZ": "ignored", "euler angles": "fixed: 'zyz' of (a3, a2, a1)"})
    assert {cell: found[cell] for cell in ALL_BUT_GIMBAL} == {cell: truth[cell] for cell in ALL_BUT_GIMBAL}


def test_pytransform3d_is_scalar_first_hamilton_with_an_extrinsic_flag():
    pr = pytest.importorskip("pytransform3d.rotations")

    def from_euler(angles, seq):  # the library takes axis indices and an extrinsic flag
        return pr.quaternion_from_euler(angles, *("xyz".index(a) for a in seq.lower()), seq.islower())

    box = cv.BlackBox("pytransform3d", from_array=np.asarray, to_matrix=pr.matrix_from_quaternion,
                      apply=pr.q_prod_vector, compose=pr.concatenate_quaternions, from_euler=from_euler,
                      multiply_arrays=pr.concatenate_quaternions)
    found = cv.fingerprint(box)
    assert {cell: found[cell] for cell in ALL_BUT_GIMBAL} == {cell: QUATEDU_TRUTH[cell] for cell in ALL_BUT_GIMBAL}


def test_transforms3d_is_scalar_first_hamilton_with_static_and_rotating_axes():
    quaternions = pytest.importorskip("transforms3d.quaternions")
    euler = pytest.importorskip("transforms3d.euler")

    def from_euler(angles, seq):  # 'sxyz' static (extrinsic), 'rxyz' rotating (intrinsic)
        return euler.euler2quat(*angles, axes=("s" if seq.islower() else "r") + seq.lower())

    box = cv.BlackBox("transforms3d", from_array=np.asarray, to_matrix=quaternions.quat2mat,
                      apply=lambda q, v: quaternions.rotate_vector(v, q), compose=quaternions.qmult,
                      from_euler=from_euler, multiply_arrays=quaternions.qmult)
    found = cv.fingerprint(box)
    assert {cell: found[cell] for cell in ALL_BUT_GIMBAL} == {cell: QUATEDU_TRUTH[cell] for cell in ALL_BUT_GIMBAL}


# --- not offered, refused, inconsistent --------------------------------------------------------


def test_a_box_without_apply_offers_no_witness():
    found = cv.fingerprint(dataclasses.replace(qe_box(), apply=None))
    assert found.pop("handedness") == "right-handed"  # read from the named directions alone
    assert set(found.values()) == {cv.NOT_OFFERED}


@pytest.mark.parametrize(
    ("missing", "cells"),
    [
        ({"to_matrix": None}, {"matrix"}),
        ({"compose": None}, {"composition"}),
        ({"multiply_arrays": None}, set()),  # the product is deduced from compose and apply
        ({"compose": None, "multiply_arrays": None}, {"composition", "product"}),
        ({"to_euler": None}, {"gimbal lock"}),
        ({"from_euler": None}, {"euler units", "euler xyz", "euler XYZ", "euler angles", "gimbal lock"}),
        ({"construct": None}, {"constructor"}),
    ],
)
def test_a_missing_operation_leaves_exactly_its_cells_not_offered(missing, cells):
    found = cv.fingerprint(dataclasses.replace(qe_box(), **missing))
    assert {cell for cell, value in found.items() if value == cv.NOT_OFFERED} == cells
    assert all(found[cell] == QUATEDU_TRUTH[cell] for cell in set(cv.PROBES) - cells)


@pytest.mark.parametrize("choices", combinations({"product": cv.PRODUCTS, "rotations": cv.SENSES}), ids=str)
def test_the_product_is_deduced_from_the_order_of_composition(choices):
    box = dataclasses.replace(cv.simulated_library(**choices), multiply_arrays=None)
    assert cv.probe_product(box) == choices["product"]


def test_a_raw_product_that_contradicts_composition_is_inconsistent():
    jpl_arrays = dataclasses.replace(qe_box(), multiply_arrays=lambda p, q: qe.multiply(q, p))
    assert cv.probe_product(jpl_arrays) == cv.INCONSISTENT
    assert cv.probe_product(dataclasses.replace(jpl_arrays, compose=None)) == "JPL"


def test_behaviour_that_fits_no_choice_is_inconsistent():
    mirrored = dataclasses.replace(qe_box(), apply=lambda q, v: -qe.rotate(q, v))
    assert cv.probe_storage(mirrored) == cv.INCONSISTENT
    assert cv.probe_rotations(mirrored) == cv.INCONSISTENT
    assert cv.probe_matrix(dataclasses.replace(qe_box(), to_matrix=lambda q: np.eye(3))) == cv.INCONSISTENT
    assert cv.probe_matrix(dataclasses.replace(qe_box(), to_matrix=lambda q: [1, 2])) == cv.INCONSISTENT
    left_handed = dataclasses.replace(qe_box(), from_euler=lambda a, s: qe.from_euler(-np.asarray(a), s))
    assert cv.probe_euler_xyz(left_handed) == cv.INCONSISTENT
    assert cv.probe_euler_units(dataclasses.replace(qe_box(), from_euler=lambda a, s: 1 / 0)) == cv.INCONSISTENT


def test_a_name_the_box_raises_on_is_refused():
    def uppercase_only(angles, seq):
        if not seq.isupper():
            raise KeyError(seq)
        return qe.from_euler(angles, seq)

    box = dataclasses.replace(qe_box(), from_euler=uppercase_only)
    found = cv.fingerprint(box)
    assert (found["euler xyz"], found["euler XYZ"], found["euler angles"]) == ("refused", "intrinsic", "as named")
    assert found["gimbal lock"] == "warns, third angle 0"  # probed with 'XYZ'


@pytest.mark.parametrize(
    ("gimbal_lock", "answer"),
    [("warns", "warns, third angle 0"), ("silent", "third angle 0"), ("raises", "raises")],
)
def test_the_gimbal_probe_hears_warnings_and_refusals(gimbal_lock, answer):
    assert cv.probe_gimbal_lock(cv.simulated_library(gimbal_lock=gimbal_lock)) == answer


def test_gimbal_angles_that_do_not_rebuild_the_rotation_are_inconsistent():
    wrong = dataclasses.replace(qe_box(), to_euler=lambda q, seq: np.array([0.0, np.pi / 2, 0.0]))
    assert cv.probe_gimbal_lock(wrong) == cv.INCONSISTENT


def test_a_box_that_gives_the_first_angle_the_zero():
    def first_angle_zero(q, seq):
        a, b, c = qe.to_euler(q, seq)  # at lock (a, b, 0); 'xyz' with b = +90° depends on a - c
        return np.array([0.0, b, -a]) if abs(c) < 1e-12 else np.array([a, b, c])

    box = dataclasses.replace(qe_box(), to_euler=first_angle_zero)
    with pytest.warns(qe.GimbalLockWarning, match="gimbal lock"):
        qe.to_euler(qe.from_euler([0.3, np.pi / 2, 0.2], "xyz"), "xyz")
    assert cv.probe_gimbal_lock(box) == "warns, first angle 0"


@pytest.mark.parametrize("layout", ["nine", "sixteen", "four by four"])
def test_matrices_are_read_flat_or_square_of_either_size(layout):
    def padded(R):
        homogeneous = np.eye(4)
        homogeneous[:3, :3] = R
        return homogeneous

    shape = {"nine": lambda R: R.ravel(), "sixteen": lambda R: padded(R).ravel(), "four by four": padded}[layout]
    box = dataclasses.replace(qe_box(), to_matrix=lambda q: shape(qe.to_matrix(q)))
    assert cv.probe_matrix(box) == ("column vectors" if layout == "four by four" else "flat row-major")


# --- bad input --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("choices", "message"),
    [
        ({"storage": "scalar middle"}, "unknown storage 'scalar middle': accepted are 'scalar first'"),
        ({"matrix": "column-major"}, "unknown matrix"),
        ({"gimbal": "warns"}, "unknown choice 'gimbal'"),
        ({"euler_sequence": "xxy"}, "unknown Euler sequence 'xxy'"),
        ({"composition": "a first"}, "inconsistent: with the Hamilton product and active rotations, a \\* b applies b"),
        ({"product": "JPL", "composition": "b first"}, "inconsistent"),
    ],
)
def test_unknown_or_inconsistent_choices_are_refused(choices, message):
    with pytest.raises(ValueError, match=message):
        cv.simulated_library(**choices)
    with pytest.raises(ValueError, match=message):
        cv.hidden_truth(**choices)


def test_a_black_box_needs_a_name_and_functions():
    with pytest.raises(ValueError, match="name must be a string"):
        cv.BlackBox(3, from_array=np.asarray)
    with pytest.raises(ValueError, match="from_array must be a function; got None"):
        cv.BlackBox("box", from_array=None)
    with pytest.raises(ValueError, match="apply must be a function or None"):
        cv.BlackBox("box", from_array=np.asarray, apply="rotate")
    with pytest.raises(ValueError, match="box must be a BlackBox"):
        cv.fingerprint(Rotation)
    with pytest.raises(ValueError, match="box must be a BlackBox wrapping the library's operations"):
        cv.probe_storage(Rotation.from_quat)


def test_the_simulated_box_checks_its_inputs_as_quatedu_does():
    with pytest.raises(ValueError, match="from_array takes four finite numbers, in the box's order"):
        cv.simulated_library().from_array([1, 0, 0])
    with pytest.raises(ValueError, match="four finite numbers"):
        cv.simulated_library().from_array([np.nan, 0, 0, 1])
    with pytest.raises(ValueError, match="unknown Euler sequence"):
        cv.simulated_library().from_euler([0, 0, 0], "xyw")


def test_a_fingerprint_prints_as_a_table():
    text = repr(cv.fingerprint(qe_box()))
    assert text.startswith("Fingerprint(\nstorage        scalar first\nconstructor    scalar first\n")
    assert text.count("\n") == len(cv.PROBES) + 1


def test_only_a_warning_about_gimbal_lock_counts():
    def chatty(q, seq):
        warnings.warn("to_euler is deprecated", DeprecationWarning, stacklevel=1)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", qe.GimbalLockWarning)
            return qe.to_euler(q, seq)

    assert cv.probe_gimbal_lock(dataclasses.replace(qe_box(), to_euler=chatty)) == "third angle 0"


def test_a_box_that_refuses_every_name_has_no_euler_answers():
    def refuses(angles, seq):
        raise NotImplementedError

    found = cv.fingerprint(dataclasses.replace(qe_box(), from_euler=refuses))
    assert [found[cell] for cell in ("euler units", "euler xyz", "euler angles", "gimbal lock")] == [
        cv.INCONSISTENT, cv.INCONSISTENT, cv.INCONSISTENT, cv.INCONSISTENT]


def test_as_extrinsic_refuses_an_angle_order_it_does_not_know():
    """Only "as named" and "reversed" are read; a misspelling is an error, not silently 'reversed'."""
    with pytest.raises(ValueError, match='"as named" or "reversed"'):
        cv.as_extrinsic("XYZ", "revresed")
    assert cv.as_extrinsic("XYZ", "reversed") == ("zyx", (0, 1, 2))


# --- what the probes cannot tell, and libraries that answer instead of refusing ---------------

LENGTHS = {"storage": cv.STORAGES, "vector_lengths": cv.VECTOR_LENGTHS, "non_unit_q": cv.NON_UNIT,
           "handedness": (None, *cv.HANDEDNESS), "constructor": (None, *cv.STORAGES)}


@pytest.mark.parametrize("choices", combinations(LENGTHS), ids=str)
def test_fingerprint_recovers_every_length_handedness_and_constructor_choice(choices):
    assert cv.fingerprint(cv.simulated_library(**choices)) == cv.hidden_truth(**choices)


def test_the_module_names_as_many_choices_as_there_are_cells_and_its_formulas_have_no_stray_tab():
    assert len(cv.PROBES) == 14 and "about fourteen choices" in cv.__doc__
    for probe in cv.PROBES.values():
        assert "\t" not in probe.__doc__, probe.__name__  # a tab where "\\times" was meant breaks the formula
    assert r"\mathbf u\times v" in cv.probe_non_unit_q.__doc__


def test_several_fitting_choices_are_cannot_tell_never_the_first():
    both = np.array(1.0)
    assert cv._classify(both, {"a": 1.0, "b": 1.0}) == "cannot tell: the behaviour fits a and b"
    assert cv._classify(both, {"a": 1.0, "b": 2.0}) == "a"
    assert cv.is_undecided(cv.LENGTH_HIDDEN) and cv.is_undecided(cv.NO_DIRECTIONS) and not cv.is_undecided("kept")


@pytest.mark.parametrize("non_unit_q", ["normalised", "scales by |q|²"])
@pytest.mark.parametrize("storage", cv.STORAGES)
@pytest.mark.parametrize("rotations", cv.SENSES)
def test_a_silently_normalising_library_says_cannot_tell_and_no_wrong_word(non_unit_q, storage, rotations):
    box = cv.simulated_library(vector_lengths="normalised", non_unit_q=non_unit_q, storage=storage, rotations=rotations)
    identity = cv._stored(storage, [1.0, 0.0, 0.0, 0.0])
    assert np.isclose(np.linalg.norm(box.apply(identity, [2.0, 0.0, 0.0])), 1.0)  # |apply(identity, 2eₓ)| = 1
    found = cv.fingerprint(box)
    assert found["vector lengths"] == "normalised"
    # both choices give the same unit vectors: the cell says so, whichever the library made
    assert found["non-unit q"] == cv.LENGTH_HIDDEN and cv.is_undecided(found["non-unit q"])
    assert "same answer" in found["non-unit q"]
    # every other cell is a direction, which the library keeps: the same as without normalising
    plain = cv.fingerprint(cv.simulated_library(non_unit_q=non_unit_q, storage=storage, rotations=rotations))
    assert {c: v for c, v in found.items() if c not in ("vector lengths", "non-unit q")} == {
        c: v for c, v in plain.items() if c not in ("vector lengths", "non-unit q")}
    assert plain["non-unit q"] == non_unit_q  # where lengths are kept, the same probe decides


def test_a_normalising_library_still_shows_a_formula_that_assumes_unit():
    # (1 − s²) v + s² R v points elsewhere than R v, so even its unit vector tells
    box = cv.simulated_library(vector_lengths="normalised", non_unit_q="assumes unit")
    assert cv.probe_non_unit_q(box) == "assumes unit"


def test_a_library_that_refuses_a_non_unit_quaternion():
    box = cv.simulated_library(non_unit_q="refused")
    with pytest.raises(ValueError, match="unit quaternion"):
        box.from_array([2.0, 0.0, 0.0, 0.0])
    assert cv.fingerprint(box) == cv.hidden_truth(non_unit_q="refused")


def test_the_length_probes_use_several_lengths_and_read_scipy_and_quatedu_as_normalising_q():
    assert cv.probe_vector_lengths(qe_box()) == "kept" == cv.probe_vector_lengths(scipy_box())
    assert np.allclose(qe.rotate(2 * qe.normalize([1.0, 2.0, 3.0, 4.0]), [3.0, 0, 0]),
                       qe.rotate(qe.normalize([1.0, 2.0, 3.0, 4.0]), [3.0, 0, 0]))  # q v q⁻¹: the length of q cancels
    assert cv.probe_non_unit_q(qe_box()) == "normalised" == cv.probe_non_unit_q(scipy_box())


def threejs_like():
    """three.js's Quaternion, Vector3 and Euler as its source has them: (x, y, z, w); Euler(x, y, z, order)
    with the six uppercase orders, R = R_first R_second R_third (intrinsic), the angles by axis; an order
    it does not know gets a console warning and the quaternion (or the angles) left as they were;
    applyQuaternion is v + 2w (u × v) + 2 u × (u × v), which assumes |q| = 1; Matrix4.elements is
    column-major; at gimbal lock setFromRotationMatrix sets the angle of the order's third turn to 0
    (z for 'XYZ', x for 'ZYX'), silently; it looks down −z."""
    return cv.simulated_library("three.js-like", storage="scalar last", matrix="flat column-major",
                                non_unit_q="assumes unit", euler_names="intrinsic", euler_angles=cv.BY_AXIS,
                                euler_known="Tait-Bryan, uppercase", euler_unknown=cv.WARNS_IDENTITY,
                                gimbal_lock="silent")


def test_the_threejs_like_box_behaves_as_threejs(rng):
    box = threejs_like()
    x, y, z = rng.uniform(-1, 1, 3)

    def turn(axis, angle):  # three.js's setFromAxisAngle, scalar last
        return Rotation.from_rotvec(angle * np.eye(3)[axis])

    xyz = turn(0, x) * turn(1, y) * turn(2, z)  # order 'XYZ': the matrix Rx Ry Rz
    zyx = turn(2, z) * turn(1, y) * turn(0, x)  # order 'ZYX' of the same Euler(x, y, z): Rz Ry Rx
    for order, expected_turn in (("XYZ", xyz), ("ZYX", zyx)):
        assert np.isclose(abs(np.dot(box.from_euler([x, y, z], order), expected_turn.as_quat())), 1), order
        assert np.allclose(box.to_euler(box.from_euler([x, y, z], order), order), [x, y, z]), order
    for unknown in ("xyz", "zxz", "XYX"):
        with pytest.warns(UserWarning, match="unknown order"):
            assert np.array_equal(box.from_euler([x, y, z], unknown), [0.0, 0.0, 0.0, 1.0])
    q = 2 * xyz.as_quat()  # not a unit quaternion: the formula for unit ones, used as it is
    v = rng.normal(size=3)
    u, w = q[:3], q[3]
    assert np.allclose(box.apply(q, v), v + 2 * w * np.cross(u, v) + 2 * np.cross(u, np.cross(u, v)))
    assert np.allclose(np.reshape(box.to_matrix(xyz.as_quat()), (4, 4), order="F")[:3, :3], xyz.as_matrix())
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # silent at gimbal lock
        locked = box.to_euler(box.from_euler([0.3, np.pi / 2, 0.2], "XYZ"), "XYZ")
    assert np.isclose(locked[2], 0) and np.isclose(locked[0], 0.3 + 0.2)  # only x + z is defined; z = 0
    a, b = (Rotation.from_quat(q) for q in qe.normalize(rng.normal(size=(2, 4))))  # multiplyQuaternions(a, b)
    assert np.allclose(box.multiply_arrays(a.as_quat(), b.as_quat()), (a * b).as_quat())  # Hamilton's, scalar last


#: three.js's six orders, each with the axis its setFromRotationMatrix zeroes at gimbal lock
#: (read in src/math/Euler.js: the axis of the third turn, the order's last letter) and the axis of
#: its middle turn, whose angle is then ±90°.
THREEJS_LOCK = {"XYZ": ("z", "y"), "YXZ": ("z", "x"), "ZXY": ("y", "x"), "ZYX": ("x", "y"), "YZX": ("x", "z"), "XZY": ("y", "z")}


@pytest.mark.parametrize("order", THREEJS_LOCK)
def test_the_threejs_like_box_zeroes_the_third_turn_at_gimbal_lock_in_every_order(order):
    box = threejs_like()
    zeroed, middle = ("xyz".index(axis) for axis in THREEJS_LOCK[order])
    angles = np.array([0.3, 0.4, 0.2])
    angles[middle] = np.pi / 2
    locked = box.from_euler(angles, order)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # silent, as three.js is
        answer = box.to_euler(locked, order)
    assert np.isclose(answer[zeroed], 0.0), answer  # by axis: the angle about the third turn's axis
    rebuilt, wanted = (Rotation.from_quat(box.from_euler(a, order)) for a in (answer, angles))
    assert np.isclose((rebuilt * wanted.inv()).magnitude(), 0.0, atol=1e-7)  # and the same turn


def test_a_library_that_warns_and_returns_the_identity_is_read_on_the_orders_it_knows():
    found = cv.fingerprint(threejs_like())
    assert found["euler units"] == "radians"  # read from 'XYZ', not from the identity 'xyz' gave
    assert (found["euler xyz"], found["euler XYZ"]) == (cv.WARNS_IDENTITY, "intrinsic")
    assert found["euler angles"] == cv.BY_AXIS  # 'XYZ' as named, 'ZYX' reversed: the angle about x first
    assert found["gimbal lock"] == "third angle 0"
    assert found == expected(**{
        "storage": "scalar last", "constructor": "scalar last", "matrix": "flat column-major",
        "non-unit q": "assumes unit", "euler xyz": cv.WARNS_IDENTITY, "euler angles": cv.BY_AXIS,
        "gimbal lock": "third angle 0"})  # fmt: skip
    assert found == cv.hidden_truth(storage="scalar last", matrix="flat column-major", non_unit_q="assumes unit",
                                    euler_names="intrinsic", euler_angles=cv.BY_AXIS, euler_known="Tait-Bryan, uppercase",
                                    euler_unknown=cv.WARNS_IDENTITY, gimbal_lock="silent")


@pytest.mark.filterwarnings("ignore:from_euler is deprecated")
def test_a_warning_with_a_right_answer_is_read_as_the_answer():
    def deprecated(angles, seq):
        warnings.warn("from_euler is deprecated", DeprecationWarning, stacklevel=1)
        return qe.from_euler(angles, seq)

    found = cv.fingerprint(dataclasses.replace(qe_box(), from_euler=deprecated))
    assert found == QUATEDU_TRUTH


def test_an_identity_without_a_warning_is_still_inconsistent():
    identity = dataclasses.replace(qe_box(), from_euler=lambda angles, seq: np.array([1.0, 0, 0, 0]))
    assert cv.probe_euler_units(identity) == cv.INCONSISTENT


@pytest.mark.parametrize("known", cv.EULER_KNOWN)
@pytest.mark.parametrize("unknown", cv.EULER_UNKNOWN)
@pytest.mark.parametrize("angles", ["as named", "reversed", cv.BY_AXIS])
@pytest.mark.parametrize("names", cv.EULER_NAMES)
def test_fingerprint_recovers_every_choice_of_known_names_and_angle_order(known, unknown, angles, names):
    choices = {"euler_known": known, "euler_unknown": unknown, "euler_angles": angles, "euler_names": names}
    assert cv.fingerprint(cv.simulated_library(**choices)) == cv.hidden_truth(**choices)


@pytest.mark.parametrize("sequence", ["zxy", "ZYX", "xyz"])
def test_a_fixed_sequence_with_angles_by_axis(sequence):
    # Unity's Quaternion.Euler(x, y, z): z first, then x, then y, about fixed axes: 'zxy' of (a3, a1, a2)
    choices = {"euler_sequence": sequence, "euler_angles": cv.BY_AXIS}
    # at gimbal lock quatedu zeroes the third turn, the angle about y for 'zxy': neither a1 nor a3
    assert cv.hidden_truth(**choices)["gimbal lock"] == {"zxy": "warns, neither angle 0", "ZYX": "warns, first angle 0",
                                                          "xyz": "warns, third angle 0"}[sequence]
    assert cv.fingerprint(cv.simulated_library(**choices)) == cv.hidden_truth(**choices)
    assert cv.hidden_truth(euler_sequence="zxy", euler_angles=cv.BY_AXIS)["euler angles"] == "fixed: 'zxy' of (a3, a1, a2)"


def test_left_handed_directions_make_a_left_handed_library_and_its_turns_look_the_same(rng):
    left, right = cv.simulated_library(handedness="left-handed"), cv.simulated_library()
    assert cv.probe_handedness(left) == "left-handed" and cv.probe_handedness(right) == "right-handed"
    # Unity's Vector3.right, .up, .forward and Direct3D's x right, y up, z away from the viewer
    assert np.array_equal(left.directions(), np.eye(3))
    assert np.array_equal(right.directions(), qe_box().directions())  # OpenGL's camera, quatedu's: it looks down −z
    q, v = random_quaternions(rng, 1)[0], rng.normal(size=3)
    assert np.array_equal(left.apply(q, v), right.apply(q, v))  # no turn tells: only the directions do
    assert {c: v for c, v in cv.fingerprint(left).items() if c != "handedness"} == {
        c: v for c, v in QUATEDU_TRUTH.items() if c != "handedness"}
    no_names = cv.simulated_library(handedness=None)
    assert cv.probe_handedness(no_names) == cv.NO_DIRECTIONS and cv.is_undecided(cv.probe_handedness(scipy_box()))
    skewed = dataclasses.replace(right, directions=lambda: [[1, 0, 0], [1, 1, 0], [0, 0, 1]])
    assert cv.probe_handedness(skewed) == cv.INCONSISTENT


def test_an_eigen_like_constructor_takes_w_first_and_stores_it_last():
    # Eigen: Quaternion(w, x, y, z) "the real w coefficient first, while internally the coefficients
    # are stored in the following order: [x, y, z, w]"; Quaternion(const Scalar* data) reads that order
    box = cv.simulated_library("Eigen-like", storage="scalar last", constructor="scalar first", non_unit_q="assumes unit")
    assert np.array_equal(box.construct(4.0, 1.0, 2.0, 3.0), [1.0, 2.0, 3.0, 4.0])  # coeffs(): (x, y, z, w)
    assert np.array_equal(box.from_array([1.0, 2.0, 3.0, 4.0]), [1.0, 2.0, 3.0, 4.0])
    found = cv.fingerprint(box)
    assert (found["storage"], found["constructor"]) == ("scalar last", "scalar first")
    assert found == expected(storage="scalar last", **{"non-unit q": "assumes unit"})
    swapped = cv.simulated_library(storage="scalar first", constructor="scalar last")
    assert cv.probe_constructor(swapped) == "scalar last" and cv.probe_storage(swapped) == "scalar first"
    assert cv.probe_constructor(dataclasses.replace(box, construct=None)) == cv.NOT_OFFERED


@pytest.mark.parametrize(
    ("choices", "message"),
    [({"euler_sequence": "zxz", "euler_angles": cv.BY_AXIS}, "three different axes"),
     ({"euler_sequence": "xyz", "euler_known": "Tait-Bryan, uppercase"}, "euler_known must be 'all'"),
     ({"handedness": "up-handed"}, "unknown handedness"),
     ({"non_unit_q": "clipped"}, "unknown non_unit_q")],
)
def test_new_choices_that_do_not_fit_are_refused(choices, message):
    with pytest.raises(ValueError, match=message):
        cv.simulated_library(**choices)


# --- the contract: names and choices are ValueErrors that name them; a box's own errors are its own ----


@pytest.mark.parametrize("name", ["xyw", "XyZ", "xxy", "", None, 3, ["x", "y", "z"], b"xyz"])
def test_as_extrinsic_refuses_a_sequence_it_cannot_read_by_its_name(name):
    with pytest.raises(ValueError, match=r"unknown Euler sequence .* for name:"):
        cv.as_extrinsic(name, "as named")


@pytest.mark.parametrize("angles", ["revresed", "As named", "", None, 0, ["as named"]])
def test_as_extrinsic_refuses_an_angle_order_by_its_name(angles):
    with pytest.raises(ValueError, match='angles must be "as named" or "reversed"'):
        cv.as_extrinsic("XYZ", angles)


@pytest.mark.parametrize("function", [cv.simulated_library, cv.hidden_truth])
@pytest.mark.parametrize(
    ("choices", "named"),
    [({"storage": "scalar_last"}, "storage"), ({"storage": None}, "storage"), ({"storage": ["scalar last"]}, "storage"),
     ({"product": "jpl"}, "product"), ({"gimbal_lock": {}}, "gimbal_lock"), ({"euler_units": 3}, "euler_units"),
     ({"euler_sequence": "xyw"}, "euler_sequence"), ({"euler_sequence": 3}, "euler_sequence"),
     ({"euler_sequence": ["x", "y", "z"]}, "euler_sequence"), ({"storge": "scalar last"}, "storge")],
)
def test_an_unknown_choice_or_value_is_a_value_error_that_names_it(function, choices, named):
    with pytest.raises(ValueError, match=rf"(?<![a-z_]){named}(?![a-z_])"):
        function(**choices)


def test_a_library_name_that_is_not_a_string_is_refused():
    with pytest.raises(ValueError, match="name must be a string"):
        cv.simulated_library(name=3)


PROBE_FUNCTIONS = [cv.fingerprint, *cv.PROBES.values()]


@pytest.mark.parametrize("probe", PROBE_FUNCTIONS, ids=lambda p: p.__name__)
@pytest.mark.parametrize("box", [None, "quatedu", qe.rotate, {"apply": qe.rotate}], ids=["None", "a string", "a function", "a dict"])
def test_a_probe_given_something_that_is_not_a_box_names_box(probe, box):
    with pytest.raises(ValueError, match="box must be a BlackBox"):
        probe(box)


#: Each operation every library answers (see "A box's own errors" in the module's docstring),
#: and a probe that asks it.
ANSWERED = {"from_array": "storage", "apply": "storage", "construct": "constructor", "compose": "composition",
            "to_matrix": "matrix", "multiply_arrays": "product", "directions": "handedness"}


def _raising(error):
    def operation(*args):
        raise error

    return operation


@pytest.mark.parametrize("error", [KeyError("w"), ValueError("mine"), AttributeError("no such method"), ZeroDivisionError()],
                         ids=lambda e: type(e).__name__)
@pytest.mark.parametrize("operation", sorted(ANSWERED))
def test_an_error_where_every_library_answers_is_the_boxs_own_and_reaches_the_caller(operation, error):
    box = dataclasses.replace(qe_box(), **{operation: _raising(error)})
    for probe in (cv.PROBES[ANSWERED[operation]], cv.fingerprint):
        with pytest.raises(type(error)) as caught:
            probe(box)
        assert caught.value is error  # the very error: not swallowed into a cell, not rewritten


@pytest.mark.parametrize("error", [KeyError("XYZ"), ValueError("mine"), NotImplementedError()], ids=lambda e: type(e).__name__)
def test_an_error_where_a_library_may_refuse_is_read_as_its_refusal(error):
    refuses_names = cv.fingerprint(dataclasses.replace(qe_box(), from_euler=_raising(error)))
    assert refuses_names["euler xyz"] == refuses_names["euler units"] == cv.INCONSISTENT  # every name refused
    assert cv.probe_gimbal_lock(dataclasses.replace(qe_box(), to_euler=_raising(error))) == "raises"

    def unit_only(numbers):
        if not np.isclose(np.linalg.norm(numbers), 1):
            raise error
        return np.asarray(numbers)

    assert cv.probe_non_unit_q(dataclasses.replace(qe_box(), from_array=unit_only)) == "refused"


#: Answers that are not numbers of the shape a cell reads, for the operations whose answers are read as numbers.
NOT_NUMBERS = {"a string": "q", "nan": np.full(3, np.nan), "a 4-vector": np.ones(4), "a ragged list": [[1.0], [2.0, 3.0]],
               "None": None}
#: The cells read from each operation's numbers.
READ_FROM = {"apply": None, "to_matrix": {"matrix"}, "multiply_arrays": {"product"}, "directions": {"handedness"},
             "to_euler": {"gimbal lock"}}


@pytest.mark.parametrize("answer", NOT_NUMBERS, ids=str)
@pytest.mark.parametrize("operation", sorted(READ_FROM))
def test_an_answer_that_is_not_the_numbers_a_cell_reads_is_inconsistent_there_and_nowhere_else(operation, answer):
    box = dataclasses.replace(qe_box(), **{operation: lambda *args: NOT_NUMBERS[answer]})
    found = cv.fingerprint(box)
    cells = READ_FROM[operation] or set(cv.PROBES) - {"handedness"}  # apply is the witness of every turn
    assert {cell for cell, value in found.items() if value != QUATEDU_TRUTH[cell]} == cells
    assert all(found[cell] == cv.INCONSISTENT for cell in cells)


def test_a_rotation_that_is_not_one_is_read_as_inconsistent_not_a_crash():
    # from_euler's and compose's answers are rotations only if the box says so: apply may refuse them
    for operation in ("from_euler", "compose"):
        found = cv.fingerprint(dataclasses.replace(qe_box(), **{operation: lambda *args: "not a rotation"}))
        assert cv.INCONSISTENT in found.values()
        assert all(value in cv.VOCABULARY[cell] or value in (cv.INCONSISTENT, cv.NOT_OFFERED) or cv.is_undecided(value)
                   for cell, value in found.items())
