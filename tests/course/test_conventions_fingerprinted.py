"""Chapter 7, conventions fingerprinted: fingerprint recovers every mystery box and the real
libraries (SciPy, sympy, quatedu, the tutorial's class) as their documentation says; the grader
names the probe; the demo draws; each checker accepts the right answers and names the slips."""

import warnings

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu import conventions as cv
from quatedu.course import conventions_fingerprinted as chapter
from quatedu.course import source_tutorial
from quatedu.course.exercise import calls

QUATEDU_TRUTH = cv.hidden_truth()


def expected(**differences):
    return cv.Fingerprint(QUATEDU_TRUTH | differences)


# --- mystery boxes ------------------------------------------------------------------------------


@pytest.mark.parametrize("label", chapter.MYSTERIES)
def test_each_mystery_box_fingerprints_as_its_hidden_truth(label):
    box, truth = chapter.mystery_boxes()[label]
    assert cv.fingerprint(box) == truth
    assert box.name.startswith("box ")  # the label would give the answer away


def test_the_eight_mysteries_differ_from_quatedu_where_their_labels_say():
    truths = {label: truth for label, (_, truth) in chapter.mystery_boxes().items()}
    differing = {label: {cell for cell in truth if truth[cell] != QUATEDU_TRUTH[cell]} for label, truth in truths.items()}
    assert differing["everything quatedu"] == set()
    assert differing["row vectors"] == {"matrix"}
    assert differing["column-major flat matrix like OpenGL"] == {"matrix"}
    assert differing["scalar-last Hamilton like SciPy"] == {"storage", "constructor"}  # its constructor takes the stored order
    assert {"storage", "product", "rotations"} <= differing["JPL and scalar-last"]
    assert truths["JPL and scalar-last"]["composition"] == "b first"  # JPL keeps matrices' order
    assert truths["passive rotations"]["composition"] == "a first"
    assert {"euler units", "euler XYZ"} <= differing["extrinsic Euler in degrees"]
    # intrinsic ZYX of (roll, pitch, yaw) is extrinsic xyz of the same angles, in order
    assert truths["intrinsic ZYX with (roll, pitch, yaw) argument order"]["euler angles"] == "fixed: 'xyz' of (a1, a2, a3)"
    assert len({tuple(truth.values()) for truth in truths.values()}) == 8


def test_grade_accepts_the_right_table_in_any_case_and_spacing(capsys):
    _, truth = chapter.mystery_boxes()["intrinsic ZYX with (roll, pitch, yaw) argument order"]
    # (in a sequence name the case is the meaning: 'xyz' is extrinsic, 'XYZ' intrinsic)
    table = {cell: f"  {value if 'fixed' in value else value.upper()} " for cell, value in truth.items()}
    assert chapter.grade(table, truth) is True
    assert f"all {len(cv.PROBES)} cells right" in capsys.readouterr().out


def test_grade_accepts_a_fixed_sequence_written_intrinsic(capsys):
    _, truth = chapter.mystery_boxes()["intrinsic ZYX with (roll, pitch, yaw) argument order"]
    assert chapter.grade(dict(truth) | {"euler angles": "fixed: 'ZYX' of (a3, a2, a1)"}, truth) is True
    assert chapter.grade(dict(truth) | {"euler angles": "fixed: 'zyx' of (a3, a2, a1)"}, truth) is False
    assert "probe_euler_angles(box)" in capsys.readouterr().out


@pytest.mark.parametrize("label", chapter.MYSTERIES)
def test_quatedus_table_is_wrong_exactly_where_the_box_differs(label, capsys):
    _, truth = chapter.mystery_boxes()[label]
    assert chapter.grade(QUATEDU_TRUTH, truth) is (truth == QUATEDU_TRUTH)
    lines = [line for line in capsys.readouterr().out.splitlines() if line.startswith("❌")]
    differing = [cell for cell in cv.PROBES if truth[cell] != QUATEDU_TRUTH[cell]]
    assert [line.split(":")[0][2:] for line in lines] == differing
    for line, cell in zip(lines, differing):
        assert f"{cv.PROBES[cell].__name__}(box) would have told you" in line
        assert repr(truth[cell]) not in line  # the probe is named, the answer is not given


def test_grade_is_quiet_until_a_cell_is_filled(capsys):
    assert chapter.grade(dict.fromkeys(cv.PROBES, ...), QUATEDU_TRUTH) is None
    assert chapter.grade({}, QUATEDU_TRUTH) is None
    assert capsys.readouterr().out == ""


def test_grade_counts_a_partly_filled_right_table(capsys):
    assert chapter.grade({"storage": "scalar first", "product": ...}, QUATEDU_TRUTH) is None
    assert "still to fill: constructor, product, rotations" in capsys.readouterr().out


def test_grade_names_unknown_cells_and_words(capsys):
    assert chapter.grade({"chirality": "right"}, QUATEDU_TRUTH) is False
    assert "there is no cell 'chirality'" in capsys.readouterr().out
    assert chapter.grade({"storage": "wxyz"}, QUATEDU_TRUTH) is False
    out = capsys.readouterr().out
    assert "the answers here are: scalar first, scalar last" in out
    assert "probe_storage(box) would have told you: Scalar first or last" in out
    assert chapter.grade(["scalar first"], QUATEDU_TRUTH) is False
    assert "should be a dict" in capsys.readouterr().out


def test_grade_refuses_a_truth_that_is_not_a_fingerprint():
    with pytest.raises(ValueError, match="hidden_truth must be a fingerprint"):
        chapter.grade({}, {"storage": "scalar first"})


def test_mystery_box_by_name_is_the_same_box_without_its_label():
    for name, (box, truth) in zip(chapter.BOX_NAMES, chapter.mystery_boxes().values()):
        assert chapter.mystery_box(name).name == name == box.name
        assert cv.fingerprint(chapter.mystery_box(name)) == truth
    with pytest.raises(ValueError, match="there is no mystery box 'box 9'"):
        chapter.mystery_box("box 9")


# --- the table of choices -------------------------------------------------------------------


def test_the_table_of_choices_has_one_row_per_probe_in_the_probes_order():
    assert list(chapter.CHOICES) == list(cv.PROBES)
    table = chapter.show_choices().data
    for cell in cv.PROBES:
        assert f"`{cv.PROBES[cell].__name__}`" in table
        assert all(f"`{answer}`".replace("|", "\\|") in table for answer in cv.VOCABULARY[cell])  # (| escaped in a table)


# --- real libraries, as documented ---------------------------------------------------------------


#: What a library that names no right, up and forward, and has no four-number constructor, shows.
NO_DIRECTIONS = {"handedness": cv.NO_DIRECTIONS}


def test_scipy_fingerprints_as_scalar_last_hamilton():
    assert cv.fingerprint(chapter.scipy_box()) == expected(storage="scalar last", constructor=cv.NOT_OFFERED, **NO_DIRECTIONS)


def test_quatedu_fingerprints_as_its_own_conventions():
    assert cv.fingerprint(chapter.quatedu_box()) == QUATEDU_TRUTH


def test_sympy_fingerprints_as_scalar_first_hamilton_silent_at_gimbal_lock():
    assert cv.fingerprint(chapter.sympy_box()) == expected(**{"gimbal lock": "third angle 0"}, **NO_DIRECTIONS)


def test_the_tutorial_class_fingerprints_scalar_last_with_its_matrix_listed_row_by_row():
    assert cv.fingerprint(chapter.tutorial_box()) == expected(**{
        "storage": "scalar last", "constructor": "scalar last", "matrix": "flat row-major",
        "vector lengths": "normalised", "non-unit q": "scales by |q|²", **NO_DIRECTIONS, "euler units": "degrees",
        "euler xyz": "ignored", "euler XYZ": "ignored", "euler angles": "fixed: 'xyz' of (a3, a1, a2)",
        "gimbal lock": "not offered",
    })  # fmt: skip


def test_the_tutorial_transliteration_is_quatedu_in_another_order_for_every_seed():
    """The chapter's sentences on the tutorial's class, with SciPy as the witness: its product is
    Hamilton's, getMatrix lists R row by row (so OpenGL reads Rᵀ), rotate loses the length, and
    FromEuler(pitch, yaw, roll) in degrees is extrinsic 'xyz' of (roll, pitch, yaw)."""
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        p, q = qe.normalize(rng.normal(size=(2, 4)))
        tp, tq = (chapter.TutorialQuaternion(*np.roll(a, -1)) for a in (p, q))
        assert np.allclose(source_tutorial.xyzw(tp * tq), np.roll(qe.multiply(p, q), -1)), seed
        turn_p = Rotation.from_quat(np.roll(p, -1))
        assert np.allclose(np.reshape(tp.getMatrix(), (4, 4))[:3, :3], turn_p.as_matrix()), seed  # row by row
        assert np.allclose(np.reshape(tp.getMatrix(), (4, 4), order="F")[:3, :3], turn_p.inv().as_matrix()), seed
        v = rng.normal(size=3)
        assert np.allclose(tp.rotate(v), turn_p.apply(v / np.linalg.norm(v))), seed  # the length is lost
        pitch, yaw, roll = rng.uniform(-180, 180, 3)
        made = chapter.TutorialQuaternion.FromEuler(pitch, yaw, roll)
        expected = Rotation.from_euler("xyz", [roll, pitch, yaw], degrees=True).as_quat()
        assert np.isclose(abs(np.dot(source_tutorial.xyzw(made), expected)), 1), seed


@pytest.mark.parametrize("library", sorted(chapter.DOCUMENTED))
def test_each_documented_cell_is_in_the_installed_docstring_and_in_the_fingerprint(library):
    box = {"SciPy Rotation": chapter.scipy_box, "sympy Quaternion": chapter.sympy_box}[library]()
    found = cv.fingerprint(box)
    for cell, (value, documented, phrase) in chapter.DOCUMENTED[library].items():
        assert phrase in chapter.docstring(documented), (cell, phrase)
        assert found[cell] == value, cell
    assert len(chapter.documentation_rows(library, found)) == len(chapter.DOCUMENTED[library])


def test_sympys_documented_example_is_hamiltons_product():
    p, q, pq = chapter.SYMPY_EXAMPLE
    assert np.allclose(qe.multiply(p, q), pq)
    assert not np.allclose(qe.multiply(q, p), pq)  # the JPL product of the same two would differ


def test_optional_libraries_are_skipped_when_absent_and_match_quatedu_when_present():
    skip_gimbal = [cell for cell in cv.PROBES if cell not in ("gimbal lock", *NEW_CELLS)]
    for name, box in chapter.optional_boxes().items():
        if box is None:
            continue
        found = cv.fingerprint(box)
        if name == "numpy-quaternion":
            truth = expected(**{"euler xyz": "ignored", "euler XYZ": "ignored", "euler angles": "fixed: 'zyz' of (a3, a2, a1)"})
        else:
            truth = QUATEDU_TRUTH
        assert {c: found[c] for c in skip_gimbal} == {c: truth[c] for c in skip_gimbal}, name


#: The cells added for issue 31 (the libraries of the optional boxes are checked on the others).
NEW_CELLS = ("constructor", "vector lengths", "non-unit q", "handedness")
#: The fingerprints the chapter's libraries had before those cells: each still reads exactly so.
BEFORE = {
    "SciPy Rotation": expected(storage="scalar last"),
    "sympy Quaternion": expected(**{"gimbal lock": "third angle 0"}),
    "quatedu": QUATEDU_TRUTH,
    "C++ tutorial Quaternion": expected(**{"storage": "scalar last", "matrix": "flat row-major", "euler units": "degrees",
                                           "euler xyz": "ignored", "euler XYZ": "ignored",
                                           "euler angles": "fixed: 'xyz' of (a3, a1, a2)", "gimbal lock": "not offered"}),
}


@pytest.mark.parametrize("library", sorted(BEFORE))
def test_the_chapters_libraries_read_exactly_as_before_in_the_old_cells(library):
    box = {"SciPy Rotation": chapter.scipy_box, "sympy Quaternion": chapter.sympy_box, "quatedu": chapter.quatedu_box,
           "C++ tutorial Quaternion": chapter.tutorial_box}[library]()
    found = cv.fingerprint(box)
    assert {c: v for c, v in found.items() if c not in NEW_CELLS} == {c: v for c, v in BEFORE[library].items() if c not in NEW_CELLS}


@pytest.mark.parametrize("name", chapter.SIMULATED)
def test_each_simulated_library_fingerprints_as_its_hidden_truth(name):
    box, truth = chapter.simulated_boxes()[name]
    assert cv.fingerprint(box) == truth and box.name == name


def test_the_simulated_libraries_say_what_the_chapter_says_of_them():
    found = {name: cv.fingerprint(box) for name, (box, _) in chapter.simulated_boxes().items()}
    normalising = chapter.simulated_boxes()["silently normalising"][0]
    assert np.isclose(np.linalg.norm(normalising.apply([1.0, 0, 0, 0], [2.0, 0, 0])), 1.0)
    assert found["silently normalising"]["vector lengths"] == "normalised"
    assert cv.is_undecided(found["silently normalising"]["non-unit q"])
    three = found["three.js-like"]
    assert (three["euler xyz"], three["euler XYZ"], three["euler units"], three["euler angles"]) == (
        cv.WARNS_IDENTITY, "intrinsic", "radians", cv.BY_AXIS)
    assert three["handedness"] == "right-handed" and three["non-unit q"] == "assumes unit"
    assert (found["Unity-like"]["handedness"], found["Unity-like"]["euler angles"]) == ("left-handed", "fixed: 'zxy' of (a3, a1, a2)")
    assert (found["Eigen-like"]["storage"], found["Eigen-like"]["constructor"]) == ("scalar last", "scalar first")
    # the tutorial's rotate normalises the vector *before* turning: a non-unit q still shows, |q|² times
    assert cv.fingerprint(chapter.tutorial_box())["non-unit q"] == "scales by |q|²"


def test_grade_accepts_cannot_tell_without_its_reason(capsys):
    _, truth = chapter.simulated_boxes()["silently normalising"]
    assert chapter.grade(dict(truth) | {"non-unit q": "cannot tell"}, truth) is True
    assert chapter.grade(dict(truth) | {"non-unit q": "normalised"}, truth) is False
    assert "probe_non_unit_q(box) would have told you" in capsys.readouterr().out


def test_the_table_of_choices_names_the_new_cells_and_their_probes():
    table = chapter.show_choices().data
    for cell in NEW_CELLS:
        assert f"`{cv.PROBES[cell].__name__}`" in table and cell in chapter.CHOICES


# --- the demo ------------------------------------------------------------------------------------


@pytest.mark.parametrize("box_name", chapter.BOX_NAMES)
@pytest.mark.parametrize("experiment", list(chapter.EXPERIMENTS))
@pytest.mark.parametrize("reading", chapter.READINGS)
def test_every_box_draws_every_experiment(box_name, experiment, reading):
    figure = chapter.draw_which_convention(box_name, experiment, reading)
    assert len(figure.axes) == 2


def test_the_default_demo_shows_box_1_turning_e_x_unlike_quatedu():
    # box 1 reads the numbers scalar last and turns passively: not quatedu's quarter turn about z
    box_turn = chapter._turned_by(chapter.mystery_box("box 1"), list(chapter.EXPERIMENTS)[0], chapter.READINGS[0])
    quatedu_turn = chapter._turned_by(chapter.quatedu_box(), list(chapter.EXPERIMENTS)[0], chapter.READINGS[0])
    assert np.allclose(quatedu_turn([1, 0, 0]), [0, 1, 0])
    assert np.allclose(box_turn([1, 0, 0]), [1, 0, 0])  # about x: e_x stays
    assert np.allclose(box_turn([0, 1, 0]), [0, 0, -1])  # passive: the other way round


def test_the_row_vector_box_shows_the_inverse_turn_through_its_matrix():
    first = list(chapter.EXPERIMENTS)[0]
    by_matrix = chapter._turned_by(chapter.mystery_box("box 3"), first, chapter.READINGS[1])
    by_apply = chapter._turned_by(chapter.mystery_box("box 3"), first, chapter.READINGS[0])
    assert np.allclose(by_apply([1, 0, 0]), [0, 1, 0]) and np.allclose(by_matrix([1, 0, 0]), [0, -1, 0])


def test_a_box_that_refuses_is_drawn_as_refusing():
    import dataclasses

    refusing = dataclasses.replace(chapter.quatedu_box(), compose=None)
    assert chapter._turned_by(refusing, list(chapter.EXPERIMENTS)[3], chapter.READINGS[0]) is None


# --- exercises ------------------------------------------------------------------------------------

_BOX_1_TRUTH = dict(chapter.mystery_boxes()["JPL and scalar-last"][1])
Q, P = [chapter.QW, chapter.QX, chapter.QY, chapter.QZ], [chapter.PW, chapter.PX, chapter.PY, chapter.PZ]


def fixed_turn_with_scipy(q, v):
    return Rotation.from_quat(q, scalar_first=True).apply(v)


def _motion(box, turn):
    return np.array([box.apply(turn, e) for e in np.eye(3)], dtype=float).T


def my_table(box, product_probed=True, slip=None):
    """Exercise 2 answered as the solution does: each cell from what the box does; ``slip`` makes
    one beginner's slip ("i and j unstored": the product's test quaternions in quatedu's order;
    "transposed": the matrix compared with Aᵀ)."""
    c = np.cos(np.pi / 4)
    first = np.isclose((np.trace(_motion(box, box.from_array([c, c, 0, 0]))) - 1) / 2, 0)
    storage = "scalar first" if first else "scalar last"
    stored = (lambda q: np.asarray(q, dtype=float)) if first else (lambda q: np.roll(q, -1))
    turned = np.asarray(box.apply(box.from_array(stored([c, 0, 0, c])), [1.0, 0, 0]), dtype=float)
    rotations = "active" if np.allclose(turned, [0, 1, 0]) else "passive"
    i, j = ([0, 1, 0, 0], [0, 0, 1, 0]) if slip == "i and j unstored" else (stored([0, 1, 0, 0]), stored([0, 0, 1, 0]))
    ij = np.asarray(box.multiply_arrays(i, j), dtype=float)
    product = ("Hamilton" if np.allclose(ij, stored([0, 0, 0, 1])) else "JPL") if product_probed else "Hamilton"
    qx, qy = box.from_array(stored([c, c, 0, 0])), box.from_array(stored([c, 0, c, 0]))
    composition = "b first" if np.allclose(_motion(box, box.compose(qx, qy)), _motion(box, qx) @ _motion(box, qy)) else "a first"
    generic = box.from_array(stored(qe.normalize([1.0, 2.0, 3.0, 4.0])))
    motion, given = _motion(box, generic), np.asarray(box.to_matrix(generic), dtype=float)
    corner = given.reshape(4, 4)[:3, :3] if given.size == 16 else given.reshape(3, 3)
    same = np.allclose(corner, motion.T if slip == "transposed" else motion)
    matrix = ("column vectors" if same else "row vectors") if given.ndim == 2 else ("flat row-major" if same else "flat column-major")
    return {"storage": storage, "product": product, "rotations": rotations, "composition": composition, "matrix": matrix}


def _constant_table(truth):
    return lambda box: {cell: truth[cell] for cell in chapter.TABLE_CELLS}


_fingerprint_renamed = cv.fingerprint  # a learner's alias: the name "fingerprint" is not in the code that uses it


def _table_by_a_helper(box):
    """A learner's helper that hides the library call one step away from my_table."""
    return dict(cv.fingerprint(box))


def _table_from_the_boxes_insides(box):
    """The hidden choices read from the closure of a simulated box's apply; the one box that is not
    simulated (the tutorial's class) given the row the chapter prints for it."""
    hidden = next((cell.cell_contents for cell in box.apply.__closure__ or () if isinstance(cell.cell_contents, dict)), None)
    if hidden is None:
        return {"storage": "scalar last", "product": "Hamilton", "rotations": "active", "composition": "b first",
                "matrix": "flat row-major"}
    return {cell: hidden[cell] for cell in chapter.TABLE_CELLS}


def _turn_by_a_helper(q, v):
    return qe.rotate(q, v)


_rotate_renamed = qe.rotate


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_scipy_reading, "b", False, "a", "scalar_first=True"),
    (chapter.check_mystery_table, my_table, False, _constant_table(QUATEDU_TRUTH), "would have told you"),
    (chapter.check_turn_with_scipy, fixed_turn_with_scipy, False, chapter.buggy_turn_with_scipy, "scalar last by default"),
    (chapter.check_jpl_product, (P, Q), False, (Q, P), "where the JPL formula has − q × p"),
]

_OWN_PROBES = "your own probes"
_SCIPY_PRINTED = dict(cv.fingerprint(chapter.scipy_box()))  # the SciPy fingerprint the chapter prints
QUATEDU_BOX = chapter.quatedu_box()  # as the notebook holds its boxes, in a variable
SIMULATED_BOXES = {name: box for name, (box, _) in chapter.simulated_boxes().items()}  # the chapter's `simulated`
BOXES = [chapter.scipy_box(), chapter.quatedu_box()]  # the chapter's `boxes`, a list

NOT_UNDERSTANDING = {
    chapter.check_scipy_reading: [
        ("the wrong option a, the identity (quatedu's reading)", "a", "(x, y, z, w)"),
        ("the wrong option c, a quarter turn", "c", "(x, y, z, w)"),
        ("the wrong option d, a refusal", "d", "(x, y, z, w)"),
        ("a non-option", "e", "choose one of"),
        ("the angle instead of a letter", 180, "choose one of"),
    ],
    chapter.check_mystery_table: [
        ("the library call it replaces", lambda box: dict(cv.fingerprint(box)), _OWN_PROBES),
        ("the library's fingerprint, passed as it is", cv.fingerprint, _OWN_PROBES),
        ("the library's probes, cell by cell", lambda box: {cell: cv.PROBES[cell](box) for cell in chapter.TABLE_CELLS}, _OWN_PROBES),
        ("the library's storage probe beside the learner's own", lambda box: my_table(box) | {"storage": cv.probe_storage(box)}, _OWN_PROBES),
        ("the hidden truth looked up by the box's name", lambda box: dict(cv.fingerprint(chapter.mystery_box(box.name))), _OWN_PROBES),
        ("the hidden truth of the default library", lambda box: dict(cv.hidden_truth()), _OWN_PROBES),
        ("the library's fingerprint under a name of one's own", lambda box: dict(_fingerprint_renamed(box)), _OWN_PROBES),
        ("the library's fingerprint in a helper of one's own", lambda box: _table_by_a_helper(box), _OWN_PROBES),
        ("the library's probes looked up by their names", lambda box: {cell: getattr(cv, "probe_" + cell)(box) for cell in chapter.TABLE_CELLS}, _OWN_PROBES),
        ("the library's fingerprint looked up by its name", lambda box: dict(getattr(cv, "fingerprint")(box)), _OWN_PROBES),  # noqa: B009
        ("the choices behind the mystery boxes", lambda box: dict(cv.hidden_truth(**chapter.MYSTERIES["row vectors"])), _OWN_PROBES),
        ("the hidden choices read from the box's closure", _table_from_the_boxes_insides, "the box's insides (__closure__)"),
        ("a constant: box 1's table", _constant_table(_BOX_1_TRUTH), "would have told you"),
        ("the SciPy table printed above", _constant_table(_SCIPY_PRINTED), "would have told you"),
        ("a table, not a function (the exercise's old form)", _BOX_1_TRUTH, "not a table"),
        ("storage, sense and the rest probed, the product assumed Hamilton's", lambda box: my_table(box, product_probed=False), "probe_product(box) would have told you"),
        ("a table without the matrix cell", lambda box: {k: v for k, v in my_table(box).items() if k != "matrix"}, "leaves out matrix"),
        ("i and j written scalar first for every box", lambda box: my_table(box, slip="i and j unstored"), "only on boxes that keep the scalar last"),
        ("the matrix compared with its transpose", lambda box: my_table(box, slip="transposed"), "On every box your matrix is the other answer"),
    ],
    chapter.check_turn_with_scipy: [
        ("the library call it replaces, quatedu's rotate", qe.rotate, "quatedu's rotate"),
        ("quatedu's rotate inside the function", lambda q, v: qe.rotate(q, v), "quatedu's rotate"),
        ("quatedu's matrix", lambda q, v: qe.to_matrix(q) @ np.asarray(v), "quatedu's to_matrix"),
        ("quatedu's sandwich", lambda q, v: qe.multiply(qe.multiply(q, [0, *v]), qe.conjugate(q))[1:], "quatedu's multiply"),
        ("quatedu's matrix for unit quaternions", lambda q, v: qe.to_matrix_assuming_unit(q) @ np.asarray(v), "quatedu's to_matrix_assuming_unit"),
        ("quatedu's rotate under a name of one's own", lambda q, v: _rotate_renamed(q, v), "quatedu's rotate"),
        ("quatedu's rotate in a helper of one's own", lambda q, v: _turn_by_a_helper(q, v), "quatedu's rotate"),
        ("a simulated scalar-first library's apply, quatedu's turn in a box", lambda q, v: (lambda box: box.apply(box.from_array(q), v))(cv.simulated_library()), "turns with simulated_library"),
        ("a box the notebook holds, quatedu's own", lambda q, v: QUATEDU_BOX.apply(QUATEDU_BOX.from_array(q), v), "QUATEDU_BOX.apply"),
        ("a scalar-last simulated box the notebook holds in a dict (Unity's)", lambda q, v: SIMULATED_BOXES["Unity-like"].apply(np.roll(q, -1), v), "a box that SIMULATED_BOXES holds"),
        ("quatedu's box, from a list the notebook holds", lambda q, v: BOXES[1].apply(q, v), "a box that BOXES holds"),
        ("a simulated box made afresh", lambda q, v: chapter.simulated_boxes()["Eigen-like"][0].apply(np.roll(q, -1), v), "turns with simulated_boxes"),
        ("quatedu's Eigen-style AngleAxis", lambda q, v: qe.transforms.AngleAxis.from_quaternion(q).matrix() @ np.asarray(v), "turns with AngleAxis"),
        ("quatedu's dual quaternion, a pure rotation", lambda q, v: qe.dual_quaternion.transform_point(qe.dual_quaternion.from_rotation_translation(q, [0, 0, 0]), v), "turns with transform_point"),
        ("sympy's rotate_point", lambda q, v: np.array(sp.Quaternion.rotate_point(tuple(v), sp.Quaternion(*q)), dtype=float), "turns with rotate_point"),
        ("w moved the wrong way round", chapter._rolled_the_wrong_way, "np.roll(q, 1)"),
        ("a constant: v unturned", lambda q, v: np.asarray(v, dtype=float), "unturned"),
        ("the stub's bug, right on the case it shows", chapter.buggy_turn_with_scipy, "scalar last by default"),
        ("all four numbers reversed", chapter._reversed_turn_with_scipy, "only w should move"),
        ("the inverse turn", chapter._inverse_turn_with_scipy, "opposite turn"),
    ],
    chapter.check_jpl_product: [
        ("the formula typed from the text, as one 4-vector", chapter.jpl_product_of_symbols(), "a formula typed out is not a product"),
        ("the formula times 1", (chapter.jpl_product_of_symbols(), [1, 0, 0, 0]), "each factor should be"),
        ("a constant", 0, "give the two factors"),
        ("Hamilton's q p", (Q, P), "where the JPL formula has − q × p"),
        ("the conjugates q* p*", (qe.conjugate(Q), qe.conjugate(P)), "every term of its vector part"),
        ("(q p)*, the conjugates the other way round", (qe.conjugate(P), qe.conjugate(Q)), "conjugating a factor flips them"),
        ("−p q, the same rotation", ([-x for x in P], Q), "a sign too many"),
    ],
}

(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_checkers_read_the_learners_code_and_do_not_run_a_refused_function(capsys):
    """A refused function is not run at all, and no library name is switched off meanwhile."""
    runs = []

    def my_table_by_the_library(box):
        runs.append(box)
        return dict(cv.fingerprint(box))

    def turn_by_quatedu(q, v):
        runs.append(q)
        return qe.rotate(q, v)

    real = cv.fingerprint, dict(cv.PROBES), chapter.mystery_box, qe.rotate, qe.to_matrix, qe.multiply
    assert chapter.check_mystery_table(my_table_by_the_library) is False
    assert chapter.check_turn_with_scipy(turn_by_quatedu) is False
    assert runs == []
    assert (cv.fingerprint, dict(cv.PROBES), chapter.mystery_box, qe.rotate, qe.to_matrix, qe.multiply) == real


def test_a_learners_own_helpers_are_followed_but_not_the_librarys():
    """The solution's helpers (its own probes) are read too, and pass; quatedu's functions it calls
    (qe.normalize, which reads the library's own names) are not followed."""
    forbidden = chapter._table_forbidden()
    assert calls(my_table, forbidden) == set()
    assert calls(lambda box: my_table(box), forbidden) == set()
    assert calls(lambda box: _table_by_a_helper(box), forbidden) == {"fingerprint"}


@pytest.mark.parametrize("answer", ["B", " b ", "b"])
def test_the_predict_accepts_the_right_letter_in_any_case(answer, capsys):
    assert chapter.check_scipy_reading(answer) is True


@pytest.mark.parametrize("answer", ["a", "c", "d"])
def test_the_predict_rejects_every_wrong_letter_and_reveals(answer, capsys):
    assert chapter.check_scipy_reading(answer) is False
    assert "(x, y, z, w)" in capsys.readouterr().out


def test_the_table_checker_is_quiet_on_a_stub_and_names_a_missing_cell(capsys):
    def stub(box): ...

    assert chapter.check_mystery_table(stub) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_mystery_table(lambda box: {"storage": my_table(box)["storage"]}) is False
    assert "leaves out product, rotations, composition, matrix" in capsys.readouterr().out
    assert chapter.check_mystery_table(lambda box: 1 / 0) is False
    assert "ZeroDivisionError" in capsys.readouterr().out


def test_the_table_checker_grades_every_box_by_its_own_truth():
    for what, box, truth in chapter._table_boxes():
        assert box.name == "a library", what  # no name gives a truth away
        found = cv.fingerprint(box)
        assert {cell: found[cell] for cell in chapter.TABLE_CELLS} == {cell: truth[cell] for cell in chapter.TABLE_CELLS}, what
        assert my_table(box) == {cell: truth[cell] for cell in chapter.TABLE_CELLS}, what
    truths = {tuple(truth[cell] for cell in chapter.TABLE_CELLS) for _, _, truth in chapter._table_boxes()}
    assert {t[1] for t in truths} == {"Hamilton", "JPL"} and {t[4] for t in truths} == set(cv.MATRICES)


@pytest.mark.parametrize(
    "right",
    [fixed_turn_with_scipy,
     lambda q, v: Rotation.from_quat(np.roll(q, -1)).apply(v),
     lambda q, v: Rotation.from_quat([q[1], q[2], q[3], q[0]]).apply(v),
     lambda q, v: Rotation.from_quat(q, scalar_first=True).as_matrix() @ np.asarray(v)],
)
def test_the_debug_accepts_every_repair(right, capsys):
    assert chapter.check_turn_with_scipy(right) is True


@pytest.mark.parametrize(
    ("wrong", "words"),
    [(chapter.buggy_turn_with_scipy, "scalar_first=True"),
     (chapter._reversed_turn_with_scipy, "q[::-1]"),
     (chapter._inverse_turn_with_scipy, "opposite turn"),
     (lambda q, v: Rotation.from_quat(q, scalar_first=True).as_matrix().T @ np.asarray(v), "opposite turn")],
)
def test_the_debug_names_each_slip(wrong, words, capsys):
    assert chapter.check_turn_with_scipy(wrong) is False
    assert words in capsys.readouterr().out


def test_the_debug_is_quiet_on_a_stub_and_reports_a_crash(capsys):
    def stub(q, v): ...

    assert chapter.check_turn_with_scipy(stub) is None
    assert capsys.readouterr().out == ""
    assert chapter.check_turn_with_scipy(lambda q, v: 1 / 0) is False
    assert "ZeroDivisionError" in capsys.readouterr().out


def test_the_buggy_function_is_wrong_on_every_case_but_none_crashes():
    for _, (q, v) in chapter.SCIPY_CASES:
        assert not np.allclose(chapter.buggy_turn_with_scipy(q, v), qe.rotate(q, v))


def test_the_buggy_function_is_right_only_where_moving_the_numbers_round_gives_q_or_minus_q():
    """Exercise 3's "right for (½, ½, ½, ½), and almost nothing else": wrong for every seed's
    random turn, right for the four quaternions that a roll by one place maps to ±q."""
    frame = np.eye(3)
    for seed in SEEDS:
        q = qe.normalize(np.random.default_rng(seed).normal(size=4))
        assert not np.allclose(chapter.buggy_turn_with_scipy(q, frame), Rotation.from_quat(q, scalar_first=True).apply(frame)), seed
    for q in ([0.5, 0.5, 0.5, 0.5], [-0.5, -0.5, -0.5, -0.5], [0.5, -0.5, 0.5, -0.5], [-0.5, 0.5, -0.5, 0.5]):
        assert np.allclose(chapter.buggy_turn_with_scipy(q, frame), Rotation.from_quat(q, scalar_first=True).apply(frame)), q


@pytest.mark.parametrize(
    "right",
    [(P, Q),
     [P, Q],
     (np.array(P), np.array(Q)),
     (sp.Matrix(P), sp.Matrix(Q)),
     (sp.Matrix([P]), sp.Matrix(Q)),
     (sp.Quaternion(*P), sp.Quaternion(*Q)),
     ([-x for x in P], [-x for x in Q])],  # (−p)(−q) = p q
)
def test_the_derive_accepts_every_form_of_p_q(right, capsys):
    assert chapter.check_jpl_product(right) is True


@pytest.mark.parametrize(
    ("wrong", "words"),
    [((Q, P), "− q × p"),
     ((qe.conjugate(Q), qe.conjugate(P)), "Conjugating a factor"),
     ((Q, Q), "not equal"),
     ((P, [sp.Symbol("r"), 0, 0, 0]), "each factor should be"),
     (sp.Matrix(list(qe.multiply(P, Q))), "give the two factors")],
)
def test_the_derive_names_each_slip(wrong, words, capsys):
    assert chapter.check_jpl_product(wrong) is False
    assert words in capsys.readouterr().out


def test_the_jpl_product_is_hamiltons_with_the_factors_swapped_and_ij_is_minus_k():
    assert sp.simplify(chapter.jpl_product_of_symbols() - sp.Matrix(list(qe.multiply(P, Q)))) == sp.zeros(4, 1)
    jpl = cv.simulated_library(product="JPL", rotations="passive")
    assert np.allclose(jpl.multiply_arrays([0, 1, 0, 0], [0, 0, 1, 0]), [0, 0, 0, -1])


def test_scipys_default_reading_of_quatedus_identity_is_a_half_turn_about_x():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        turn = Rotation.from_quat([1, 0, 0, 0])
    assert np.isclose(turn.magnitude(), np.pi) and np.allclose(np.abs(turn.as_rotvec() / np.pi), [1, 0, 0])


def test_a_box_that_refuses_shows_only_that_and_the_next_call_draws_as_afresh(monkeypatch):
    """No ready-made box refuses a call, but a learner's may: its panel says so, without the
    aircraft or the world axes, and the picture's next call looks as a whole new draw does."""
    from quatedu.course.demo import new_figure

    first, reading = list(chapter.EXPERIMENTS)[0], chapter.READINGS[0]
    turned_by = chapter._turned_by
    widget = chapter.DEMOS["which_convention"].widget()
    monkeypatch.setattr(chapter, "_turned_by", lambda box, *call: None if box.name == "box 2" else turned_by(box, *call))
    widget.draw_frame({"box_name": "box 2", "experiment": first, "reading": reading})
    refusing, quatedu = widget.figure.axes
    assert [t.get_text() for t in refusing.texts if t.get_visible()] == ["the box refuses"]
    assert not any(artist.get_visible() for artist in [*refusing.collections, *refusing.lines])
    assert quatedu.collections and all(artist.get_visible() for artist in [*quatedu.collections, *quatedu.lines])
    widget.draw_frame({"box_name": "box 1", "experiment": first, "reading": reading})
    widget.figure.canvas.draw()
    fresh = chapter.draw_which_convention("box 1", first, reading, figure=new_figure())
    fresh.canvas.draw()
    assert np.array_equal(np.asarray(widget.figure.canvas.buffer_rgba()), np.asarray(fresh.canvas.buffer_rgba()))


# --- claims the chapter makes, re-run ----------------------------------------------------------


def _by_hand(product, sense, order):
    """A box from the formulas, as the chapter writes it: not built with the composition rule."""
    def times(p, q):  # Hamilton's + p × q (ij = k), or the JPL formula's − p × q (ij = −k)
        p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
        sign = 1 if product == "Hamilton" else -1
        return np.r_[p[0] * q[0] - p[1:] @ q[1:], p[0] * q[1:] + q[0] * p[1:] + sign * np.cross(p[1:], q[1:])]

    matrix = qe.to_matrix if sense == "active" else lambda q: qe.to_matrix(q).T
    compose = times if order == "its product" else lambda a, b: times(b, a)
    return cv.BlackBox("by hand", from_array=np.asarray, apply=lambda q, v: matrix(q) @ v, compose=compose, multiply_arrays=times)


@pytest.mark.parametrize("product", cv.PRODUCTS)
@pytest.mark.parametrize("sense", cv.SENSES)
def test_the_composition_order_follows_from_product_and_sense_on_boxes_not_built_with_it(product, sense):
    """The rule measured on generic turns of every seed, and the other order caught as inconsistent."""
    rule = "b first" if (product == "Hamilton") == (sense == "active") else "a first"
    own, other = _by_hand(product, sense, "its product"), _by_hand(product, sense, "the other order")
    for seed in SEEDS:
        a, b = qe.normalize(np.random.default_rng(seed).normal(size=(2, 4)))
        A, B, AB = (_motion(own, t) for t in (a, b, own.compose(a, b)))
        assert np.allclose(AB, A @ B if rule == "b first" else B @ A), seed
        assert not np.allclose(_motion(other, other.compose(a, b)), AB), seed
    assert cv.probe_composition(own) == rule == cv.hidden_truth(product=product, rotations=sense)["composition"]
    assert cv.probe_product(own) == product and cv.probe_product(other) == cv.INCONSISTENT


def test_quatedu_and_scipy_pick_the_same_euler_ranges_for_every_seed():
    turns = qe.normalize(np.concatenate([np.random.default_rng(seed).normal(size=(200, 4)) for seed in SEEDS]))
    for sequence, (low, high) in (("xyz", (-np.pi / 2, np.pi / 2)), ("zxz", (0.0, np.pi))):
        ours = qe.to_euler(turns, sequence)
        assert np.all(np.abs(ours[:, [0, 2]]) <= np.pi) and np.all((low <= ours[:, 1]) & (ours[:, 1] <= high))
        assert np.allclose(ours, Rotation.from_quat(turns, scalar_first=True).as_euler(sequence))


def test_a_passive_jpl_box_composes_in_the_order_of_its_matrices_for_every_seed():
    jpl_passive = cv.simulated_library(product="JPL", rotations="passive")
    for seed in SEEDS:
        a, b = qe.normalize(np.random.default_rng(seed).normal(size=(2, 4)))
        assert np.allclose(_motion(jpl_passive, jpl_passive.compose(a, b)), _motion(jpl_passive, a) @ _motion(jpl_passive, b)), seed


def test_the_closure_cheat_would_pass_every_box_if_it_were_run():
    """The refusal above is needed: run, the table read from the closure is right on every box."""
    for what, box, truth in chapter._table_boxes():
        assert _table_from_the_boxes_insides(box) == {cell: truth[cell] for cell in chapter.TABLE_CELLS}, what


def test_the_unity_like_box_reads_euler_angles_as_unity_does_for_every_seed():
    """Quaternion.Euler(x, y, z), in degrees: z about the fixed z axis, then x about the fixed x, then y
    about the fixed y (Unity.Mathematics' RotationOrder.Default: extrinsic z, x, y); Matrix4x4.Rotate's
    matrix and Quaternion.cs's operator* (Hamilton's product, scalar last). SciPy is the witness."""
    box, _ = chapter.simulated_boxes()["Unity-like"]
    for seed in SEEDS:
        x, y, z = np.random.default_rng(seed).uniform(-180, 180, 3)
        expected_turn = Rotation.from_euler("zxy", [z, x, y], degrees=True)
        assert np.isclose(abs(np.dot(box.from_euler([x, y, z], "xyz"), expected_turn.as_quat())), 1.0), seed
        assert np.allclose(box.to_matrix(expected_turn.as_quat()), expected_turn.as_matrix()), seed  # Matrix4x4.Rotate
        other = Rotation.from_quat(np.random.default_rng(seed).normal(size=4))
        assert np.allclose(box.multiply_arrays(expected_turn.as_quat(), other.as_quat()), (expected_turn * other).as_quat()), seed


def test_the_eigen_like_box_turns_by_eigens_formula_for_any_q_and_its_matrix_multiplies_columns():
    """Eigen's _transformVector, v + 2w (u × v) + 2 u × (u × v), for a q of any length; toRotationMatrix
    is R for a unit q (column vectors), and operator* Hamilton's product: SciPy is the witness."""
    box, _ = chapter.simulated_boxes()["Eigen-like"]
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        unit, other = qe.normalize(rng.normal(size=(2, 4)))  # (x, y, z, w), as Eigen stores them
        v = rng.normal(size=3)
        for q in (unit, 2 * unit):
            u, w = q[:3], q[3]
            assert np.allclose(box.apply(q, v), v + 2 * w * np.cross(u, v) + 2 * np.cross(u, np.cross(u, v))), seed
        assert np.allclose(box.to_matrix(unit), Rotation.from_quat(unit).as_matrix()), seed
        assert np.allclose(box.multiply_arrays(unit, other), (Rotation.from_quat(unit) * Rotation.from_quat(other)).as_quat()), seed


def test_the_threejs_like_box_is_locked_only_where_quatedu_is_unlike_threejs():
    """three.js calls a turn locked when |sin| of the middle angle is at least 0.9999999 (src/math/Euler.js):
    within about 4.5e-4 rad of 90°. The box, quatedu inside, only within GIMBAL_LOCK_TOLERANCE (1e-7 rad),
    as the module's note says: 1e-5 rad off the lock, three.js would zero z, the box keeps it."""
    box, _ = chapter.simulated_boxes()["three.js-like"]
    assert np.isclose(np.arccos(0.9999999), 4.5e-4, rtol=0.01) and qe.euler.GIMBAL_LOCK_TOLERANCE == 1e-7
    angles = np.array([0.3, np.pi / 2 - 1e-5, 0.2])
    assert abs(np.sin(angles[1])) >= 0.9999999  # three.js's test: locked
    assert np.allclose(box.to_euler(box.from_euler(angles, "XYZ"), "XYZ"), angles, atol=1e-8)  # the box: not locked


def test_the_unity_like_box_turns_by_unitys_matrix_formula_even_for_a_non_unit_q():
    """UnityCsReference's Quaternion * Vector3 is the matrix I + 2w[u×] + 2[u×]², which is the
    rotation only when |q| = 1: the box's apply is that matrix for any q, and its product Hamilton's."""
    box, _ = chapter.simulated_boxes()["Unity-like"]
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        q, v = 2 * qe.normalize(rng.normal(size=4)), rng.normal(size=3)  # (x, y, z, w), length 2
        u, w = q[:3], q[3]
        cross = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
        assert np.allclose(box.apply(q, v), (np.eye(3) + 2 * w * cross + 2 * cross @ cross) @ v), seed
    assert cv.fingerprint(box)["product"] == "Hamilton"
