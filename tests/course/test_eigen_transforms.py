"""Chapter 13, Eigen-style transforms: the checkers and the demos of its course module."""

import functools
import re
import shutil
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from course_laws import refusal_laws

from quatedu.course import eigen_transforms as chapter
from quatedu.transforms import AngleAxis, Rotation2D, Scaling, Transform, Translation


def scale_turn_move(scale, angle, move, point):  # Exercise 1, right: the rightmost factor acts first
    return Translation(move) * Rotation2D(angle) * Scaling(scale) * np.asarray(point, float)


def in_order(order, angle_of=lambda angle: angle):  # Exercise 1 with the factors in another order, built with the classes
    def point_after(scale, angle, move, point):
        parts = {"T": Translation(move), "R": Rotation2D(angle_of(angle)), "S": Scaling(scale)}
        product = Transform(dim=2)
        for name in order.split():
            product = product * parts[name]
        return product * np.asarray(point, float)
    return point_after


def normal_after(matrix, normal):  # Exercise 2, right: the inverse transpose, normalised
    moved = np.linalg.inv(matrix).T @ normal
    return moved / np.linalg.norm(moved)


def like_a_point(matrix, normal):
    moved = np.asarray(matrix) @ normal
    return moved / np.linalg.norm(moved)


QUESTION_POINT = np.array([1.0, 2.0])  # where the question sends (1, 0)
QUESTION_NORMAL = np.array([1.0, -2.0]) / np.sqrt(5)  # a unit normal of y = x after Scaling(2, 1)
QUESTION_SCALING = Scaling(2.0, 1.0).matrix()

# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_scale_turn_move, scale_turn_move, False, in_order("S T R"), "rightmost factor"),
    (chapter.check_normal_after, normal_after, False, like_a_point, "inverse transpose"),
    (chapter.check_data_index, lambda row, column, size: row + size * column, False, lambda row, column, size: row * size + column, "row-major"),
    (chapter.check_undo, lambda scale, angle, move: undo(scale, angle, move), False,
     lambda scale, angle, move: undone_in("T R S")(scale, angle, move), "motion's own order"),
]


def undo(scale, angle, move):  # Exercise 4, right: the last step is undone first, so its undoing stands rightmost
    return Scaling(1 / np.asarray(scale, float)) * Rotation2D(-angle) * Translation(-np.asarray(move, float))


def undone_in(order, **replaced):  # Exercise 4's undoings in another order (or one of them replaced), built with the classes
    def undoing(scale, angle, move):
        parts = {"T": lambda: Translation(-np.asarray(move, float)), "R": lambda: Rotation2D(-angle),
                 "S": lambda: Scaling(1 / np.asarray(scale, float)), **{k: functools.partial(v, scale, angle, move) for k, v in replaced.items()}}
        product = Transform(dim=2)
        for name in order.split():
            product = product * parts[name]()
        return product
    return undoing


def _undo_question_only(scale, angle, move):  # the question's undoing typed in, the steps' own order elsewhere
    if np.allclose(scale, [2, 1]) and np.isclose(angle, np.pi / 2) and np.allclose(move, [1, 0]):
        return Scaling(0.5, 1.0) * Rotation2D(-np.pi / 2) * Translation(-1.0, 0.0)
    return undone_in("T R S")(scale, angle, move)


def _undo_by_a_helper(scale, angle, move):  # the library's inverse, reached through a helper of the learner's
    return _turned_back(Translation(move) * Rotation2D(angle) * Scaling(scale))


def _turned_back(transform):
    return transform.inverse()


def _undo_by_solving(scale, angle, move):  # x from y = A x + b, by numpy's solver
    A = (Rotation2D(angle) * Scaling(scale)).linear()
    return Transform(np.block([[np.linalg.solve(A, np.eye(2)), -np.linalg.solve(A, move)[:, None]], [np.zeros((1, 2)), np.ones((1, 1))]]), dim=2)


UNDO_QUESTION = (np.array([2.0, 1.0]), np.pi / 2, np.array([1.0, 0.0]))


def _motion_matrix(scale, angle, move):  # exercise 1's motion as a 3×3 matrix, for the inversions below
    return (Translation(move) * Rotation2D(angle) * Scaling(scale)).matrix()


def _undo_by_sympys_power(scale, angle, move):  # sympy's M ** -1: an operator, no inversion named
    return np.array(sp.Matrix(_motion_matrix(scale, angle, move)) ** -1, dtype=float)


def _undo_by_numpys_matrix_property(scale, angle, move):  # numpy's matrix class inverts in its .I
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PendingDeprecationWarning)  # numpy would rather the class were not used
        return np.asarray(np.matrix(_motion_matrix(scale, angle, move)).I)


def _undo_by_numpys_matrix_power(scale, angle, move):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        return np.asarray(np.matrix(_motion_matrix(scale, angle, move)) ** -1)


def _undo_by_scipys_lu(scale, angle, move):  # SciPy's LU solve of M X = I
    import scipy.linalg

    return scipy.linalg.lu_solve(scipy.linalg.lu_factor(_motion_matrix(scale, angle, move)), np.eye(3))


def _library_direction(matrix, v):  # the call the debug exercise's repair must not be
    return Transform(np.asarray(matrix, float)).apply_to_direction(v)


def _as_transform(matrix):  # a helper of the learner's
    return Transform(np.asarray(matrix, float))


def _through_a_helper(matrix, v):
    return _as_transform(matrix).apply_to_direction(v)


_moves_directions = chapter._direction  # an alias of the checker's reference


def _through_an_alias(matrix, v):
    return _moves_directions(matrix, v)


def _through_a_default(matrix, v, method=Transform.apply_to_direction):
    return method(Transform(np.asarray(matrix, float)), v)


def transform_direction(matrix, v):  # the notebook's stub, named as there: a learner's own function
    return chapter._direction_moved(matrix, v)


def _repair_on_the_stub(matrix, v):  # a right repair that calls the buggy stub and takes the move back off
    return transform_direction(matrix, v) - np.asarray(matrix, float)[:3, 3]


def _question_only_point(scale, angle, move, point):  # a repair of the question's case, and of nothing else
    if np.allclose(scale, [2, 1]) and np.isclose(angle, np.pi / 2) and np.allclose(move, [1, 0]) and np.allclose(point, [1, 0]):
        return QUESTION_POINT
    return np.asarray(point, float)


def _question_only_normal(matrix, normal):
    return QUESTION_NORMAL if np.allclose(matrix, QUESTION_SCALING) else np.asarray(normal, float)


def _library_normal(matrix, normal):  # the call Exercise 2 asks the learner to write
    moved = Transform(np.asarray(matrix, float)).apply_to_normal(normal)
    return moved / np.linalg.norm(moved)


def _normal_by_a_helper(matrix, normal):
    return _unit(_as_transform(matrix).apply_to_normal(normal))


def _unit(v):  # a helper of the learner's
    return v / np.linalg.norm(v)


_right_order = chapter._in_order("T R S")  # the course's own composer, bound to a name of the learner's


def _composed_by_the_course(scale, angle, move, point):
    return _right_order(scale, angle, move, point)


def _the_question_only(row, column, size):
    return 7 if (row, column, size) == (1, 2, 3) else row * size + column


def _by_reading_data(row, column, size):
    marked = np.eye(size)
    marked[row, column] = 5.0  # an entry above the last row, marked
    return int(np.flatnonzero(Transform(marked, size - 1).data() == 5.0)[0])


def _the_notebooks_flat(row, column, size):
    flat = Translation(7.0, 8.0) * Rotation2D(0.2)
    return int(np.flatnonzero(flat.data() == flat.matrix()[row, column])[0]) if size == 3 else row + size * column


def _the_opengl_recipe(row, column, size):
    return int(np.flatnonzero(chapter.opengl_matrix_2d(Translation(0.0, 5.0)) == 5.0)[0]) - 6


def _grid_raveled_in_order_f(row, column, size):
    grid = np.arange(size * size).reshape(size, size)
    return int(np.flatnonzero(grid.ravel(order="F") == grid[row, column])[0])


def _fortran_copy(row, column, size):
    grid = np.asfortranarray(np.arange(size * size).reshape(size, size))
    return int(np.flatnonzero(grid.ravel(order="K") == row * size + column)[0])


NOT_UNDERSTANDING = {
    chapter.check_scale_turn_move: [
        ("a constant: the question's point for every input", lambda scale, angle, move, point: QUESTION_POINT, "reads no input"),
        ("a constant: the origin", lambda scale, angle, move, point: np.zeros(2), "reads no input"),
        ("a repair of the question's case only", _question_only_point, "before any step"),
        ("the steps written left to right, S * R * T", in_order("S R T"), "S * R * T"),
        ("the procedural API called in the steps' order", lambda s, a, m, p: Transform(dim=2).scale(s).rotate(Rotation2D(a)).translate(m) * p,
         "S * R * T"),
        ("S * T * R", in_order("S T R"), "rightmost factor"),
        ("R * T * S", in_order("R T S"), "moved before turning"),
        ("T * S * R, turned before scaling", in_order("T S R"), "turned before scaling"),
        ("R * S * T", in_order("R S T"), "moved first, then scaled"),
        ("not moved", in_order("R S"), "not moved"),
        ("the scaling forgotten", in_order("T R"), "scaling is missing"),
        ("the turn forgotten", in_order("T S"), "turn is missing"),
        ("scaled only", in_order("S"), "scaled only"),
        ("the point as given", lambda scale, angle, move, point: point, "before any step"),
        ("the turn clockwise", in_order("T R S", lambda angle: -angle), "counter-clockwise"),
        ("the angle read as degrees", in_order("T R S", np.deg2rad), "as degrees"),
        ("the angle handed over in degrees", in_order("T R S", np.rad2deg), "takes radians"),
        ("the transform itself", lambda scale, angle, move, point: Translation(move) * Rotation2D(angle) * Scaling(scale), "the transform itself"),
        ("the homogeneous point", lambda s, a, m, p: (Translation(m) * Rotation2D(a) * Scaling(s)).matrix() @ np.r_[p, 1.0], "homogeneous"),
        ("not a function", [1.0, 2.0], "give a function"),
        ("the checker's own reference", lambda scale, angle, move, point: chapter._scale_turn_move(scale, angle, move, point), "reads _scale_turn_move"),
        ("the checker's reference handed in itself", chapter._scale_turn_move, "reads _scale_turn_move"),
        ("the course's composer, in the right order", chapter._in_order("T R S"), "reads _in_order"),
        ("the course's composer, held under another name", _composed_by_the_course, "reads _in_order"),
    ],
    chapter.check_normal_after: [
        ("a constant: the question's normal for every input", lambda matrix, normal: QUESTION_NORMAL, "reads no input"),
        ("a repair of the question's case only", _question_only_normal, "before the map"),
        ("the library call it replaces", _library_normal, "reads apply_to_normal"),
        ("the library's method handed in itself", Transform.apply_to_normal, "reads apply_to_normal"),
        ("the library through a helper of the learner's", _normal_by_a_helper, "reads apply_to_normal"),
        ("the checker's own reference", lambda matrix, normal: chapter._normal_after(matrix, normal), "reads _normal_after"),
        ("the course's inverse transpose of Exercise 5", lambda m, n: _unit(chapter._direction_as_normal(m, n)), "reads _direction_as_normal"),
        ("transformed like a point, M n", like_a_point, "like a point"),
        ("like a point, and its other sign", lambda m, n: -like_a_point(m, n), "like a point"),
        ("the right direction, not normalised", lambda m, n: np.linalg.inv(m).T @ n, "not normalised"),
        ("the transpose without the inverse", lambda m, n: _unit(np.asarray(m).T @ n), "transpose without the inverse"),
        ("the inverse without the transpose", lambda m, n: _unit(np.linalg.inv(m) @ n), "inverse without the transpose"),
        ("the normal left as it was", lambda m, n: n, "before the map"),
        ("the moved tangent", lambda m, n: _unit(m @ [-n[1], n[0]]), "along the moved line"),
        ("not a function", QUESTION_NORMAL, "give a function"),
    ],
    chapter.check_data_index: [
        ("a constant: the question's 7, for every entry", lambda row, column, size: 7, "reads no input"),
        ("a constant: 0", lambda row, column, size: 0, "reads no input"),
        ("a number, not the function: the question's 7", 7, "not a number"),
        ("the question's case repaired only, row by row elsewhere", _the_question_only, "row-major"),
        ("row-major order, row·size + column", lambda row, column, size: row * size + column, "row-major"),
        ("the transposed pair, column + size·row", lambda row, column, size: column + size * row, "transposed entry"),
        ("counting from 1", lambda row, column, size: row + size * column + 1, "counts from 1"),
        ("row by row and counting from 1", lambda row, column, size: row * size + column + 1, "counts from 1"),
        ("a column of 3 always (the 2-D case only)", lambda row, column, size: row + 3 * column, "not always 3"),
        ("a column of 4 always (the 3-D case only)", lambda row, column, size: row + 4 * column, "not always 4"),
        ("a Transform's data() read at a marked entry", _by_reading_data, "a Transform's data()"),
        ("the notebook's flat.data() searched for its y translation", _the_notebooks_flat, "a Transform's data()"),
        ("the course's OpenGL recipe searched", _the_opengl_recipe, "opengl_matrix_2d"),
        ("numpy's ravel_multi_index in order F, the call it replaces", lambda row, column, size: np.ravel_multi_index((row, column), (size, size), order="F"), 'order="F"'),
        ("an index grid reshaped in order F", lambda row, column, size: np.arange(size * size).reshape(size, size, order="F")[row, column], 'order="F"'),
        ("an index grid raveled in order F", _grid_raveled_in_order_f, 'order="F"'),
        ("a Fortran-ordered copy of an index grid", _fortran_copy, "np.asfortranarray"),
        ("numpy's order in lower case, \"f\"", lambda row, column, size: np.ravel_multi_index((row, column), (size, size), order="f"), 'order="f"'),
        ("np.require with the F_CONTIGUOUS flag, its memory read",
         lambda row, column, size: list(np.require(np.arange(size * size).reshape(size, size), requirements=["F_CONTIGUOUS"]).ravel(order="K"))
         .index(row * size + column), "np.require"),
        ("np.require's Fortran copy, its strides read",
         lambda row, column, size: (lambda a: (row * a.strides[0] + column * a.strides[1]) // a.itemsize)(
             np.require(np.zeros((size, size)), requirements="FORTRAN_CONTIGUOUS")), "np.require"),
        ("order \"F\" hidden in a default argument",
         lambda row, column, size, order="F": np.ravel_multi_index((row, column), (size, size), order=order), 'order="F"'),
        ("the checker's reference handed in", chapter._data_index, "course module's own"),
        ("the checker's reference called", lambda row, column, size: chapter._data_index(row, column, size), "calls the course module's _data_index"),
        ("numpy's ravel_multi_index row by row", lambda row, column, size: np.ravel_multi_index((row, column), (size, size)), "row-major"),
    ],
    chapter.check_stretch_direction: [
        ("the F's own axes", "b", "you predicted"),
        ("a non-option", "c", "choose one of"),
    ],
    chapter.check_undo: [
        ("a constant: the question's undoing for every motion", lambda scale, angle, move: undo(*UNDO_QUESTION), "reads no input"),
        ("a constant: the identity", lambda scale, angle, move: Transform(dim=2), "reads no input"),
        ("a value, not the function: the question's undoing", undo(*UNDO_QUESTION), "give the function undo_4 itself"),
        ("a repair of the question's case only", _undo_question_only, "motion's own order"),
        ("the library call it replaces, the whole transform's inverse()", lambda scale, angle, move: (Translation(move) * Rotation2D(angle) * Scaling(scale)).inverse(), "reads inverse"),
        ("the library's inverse through a helper of the learner's", _undo_by_a_helper, "reads inverse"),
        ("each step's inverse() in the right order", lambda scale, angle, move: Scaling(scale).inverse() * Rotation2D(angle).inverse() * Translation(move).inverse(), "reads inverse"),
        ("numpy's inversion of the homogeneous matrix", lambda scale, angle, move: np.linalg.inv((Translation(move) * Rotation2D(angle) * Scaling(scale)).matrix()), "reads inv"),
        ("numpy's solver", _undo_by_solving, "reads solve"),
        ("numpy's matrix power −1", lambda scale, angle, move: np.linalg.matrix_power((Translation(move) * Rotation2D(angle) * Scaling(scale)).matrix(), -1), "reads matrix_power"),
        ("numpy's pseudo-inverse", lambda scale, angle, move: np.linalg.pinv((Translation(move) * Rotation2D(angle) * Scaling(scale)).matrix()), "reads pinv"),
        ("sympy's inversion", lambda scale, angle, move: np.array(sp.Matrix((Translation(move) * Rotation2D(angle) * Scaling(scale)).matrix()).inv(), float), "reads inv"),
        ("sympy's inversion by the operator ** -1", _undo_by_sympys_power, "runs sympy.matrices's inv"),
        ("numpy's matrix class, its .I", _undo_by_numpys_matrix_property, "runs numpy.linalg's inv"),
        ("numpy's matrix class to the power −1", _undo_by_numpys_matrix_power, "runs numpy.linalg's inv"),
        ("SciPy's LU solve of M X = I", _undo_by_scipys_lu, "runs scipy.linalg's lu_solve"),
        ("the checker's reference handed in", chapter._undo, "course module's own"),
        ("the checker's reference called", lambda scale, angle, move: chapter._undo(scale, angle, move), "calls the course module's _undo"),
        ("the undoings in the motion's own order, T⁻¹ R⁻¹ S⁻¹ (its move is −b)", undone_in("T R S"), "motion's own order"),
        ("the turn undone before the move, R⁻¹ S⁻¹ T⁻¹ read the other way", undone_in("S T R"), "undo the last step first"),
        ("T⁻¹ S⁻¹ R⁻¹", undone_in("T S R"), "undo the last step first"),
        ("R⁻¹ T⁻¹ S⁻¹", undone_in("R T S"), "undo the last step first"),
        ("R⁻¹ S⁻¹ T⁻¹, the scaling undone before the turn", undone_in("R S T"), "the move back, then the scaling back, then the turn back"),
        ("the motion itself", lambda scale, angle, move: Translation(move) * Rotation2D(angle) * Scaling(scale), "the motion itself"),
        ("the move not undone", undone_in("S R T", T=lambda scale, angle, move: Translation(move)), "move is not undone"),
        ("the turn not undone", undone_in("S R T", R=lambda scale, angle, move: Rotation2D(angle)), "turn is not undone"),
        ("the scaling not undone", undone_in("S R T", S=lambda scale, angle, move: Scaling(scale)), "scaling is not undone"),
        ("the scaling negated, as a move or a turn is", undone_in("S R T", S=lambda scale, angle, move: Scaling(-np.asarray(scale, float))), "reflects"),
        ("a rigid motion's undoing, the scaling forgotten", undone_in("R T"), "as for a rigid motion"),
        ("the turn back forgotten", undone_in("S T"), "turn is not undone"),
        ("the linear part only, as a 2×2 matrix", lambda scale, angle, move: np.diag(1 / np.asarray(scale, float)) @ Rotation2D(-angle).matrix(), "linear part only"),
    ],
    chapter.check_transform_direction: [
        ("the stub as it is", chapter._direction_moved, "fourth coordinate"),
        ("the library call it replaces", _library_direction, "without Transform.apply_to_direction"),
        ("the checker's own reference", lambda matrix, v: chapter._direction(matrix, v), "without Transform.apply_to_direction"),
        ("the checker's reference handed in itself", chapter._direction, "without Transform.apply_to_direction"),
        ("the library's method handed in itself", Transform.apply_to_direction, "without Transform.apply_to_direction"),
        ("the library through a helper of the learner's", _through_a_helper, "without Transform.apply_to_direction"),
        ("the checker's reference held under another name", _through_an_alias, "without Transform.apply_to_direction"),
        ("the library as a default argument", _through_a_default, "without Transform.apply_to_direction"),
        ("the library in a partial", functools.partial(_library_direction), "without Transform.apply_to_direction"),
        ("a normal's rule, right for turns and moves only", lambda m, v: Transform(np.asarray(m, float)).apply_to_normal(v), "like a normal"),
        ("the rotation inside the linear part only", chapter._direction_rotation_only, "drops the stretch"),
        ("the direction left unturned", chapter._direction_unturned, "not turned"),
        ("the transposed turn", chapter._direction_transposed, "transpose"),
    ],
}
(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_debug_exercise_accepts_every_right_repair_and_leaves_the_library_alone(capsys):
    for repair in (lambda m, v: (m @ np.r_[v, 0.0])[:3], lambda m, v: m[:3, :3] @ v, lambda m, v: (m @ np.r_[v, 1.0])[:3] - m[:3, 3],
                   lambda m, v: Transform(m).linear() @ v, _repair_on_the_stub):
        assert chapter.check_transform_direction(repair) is True
    assert chapter.check_transform_direction(_library_direction) is False  # read, not run: the library is untouched
    assert np.allclose(Transform.of(Translation(5.0, 0.0, 0.0)).apply_to_direction([0.0, 1.0, 0.0]), [0, 1, 0])


def test_data_is_column_major_in_2d_and_3d():
    rng = np.random.default_rng(13)
    for dim in (2, 3):
        matrix = np.eye(dim + 1)
        matrix[:dim] = rng.normal(size=(dim, dim + 1))
        data = Transform(matrix, dim).data()
        n = dim + 1
        assert data.shape == (n * n,)
        assert all(data[i + n * j] == matrix[i, j] for i in range(n) for j in range(n))
    assert int(np.flatnonzero(Transform.of(Translation(0.0, 5.0)).data() == 5.0)[0]) == 7  # Exercise 3's question


def test_the_data_index_exercise_accepts_the_rule_in_its_forms_and_its_cases_tell_the_orders_apart(capsys):
    for right in (lambda row, column, size: row + size * column, lambda row, column, size: float(size * column + row),
                  lambda row, column, size: np.arange(size * size).reshape(size, size).T[row, column],  # column-major is the transpose row by row
                  lambda row, column, size: np.ravel_multi_index((column, row), (size, size))):
        assert chapter.check_data_index(right) is True
    assert chapter.check_data_index(...) is None and chapter.check_data_index(lambda row, column, size: None) is None
    capsys.readouterr()
    for _, (row, column, size) in chapter.DATA_INDEX_CASES:  # every case is an entry of a transform's matrix, read from its data()
        matrix = np.eye(size)
        matrix[:-1] = np.arange(2.0, 2.0 + size * (size - 1)).reshape(size - 1, size)  # every entry above the last row its own
        assert row < size - 1 and Transform(matrix, size - 1).data()[chapter._data_index(row, column, size)] == matrix[row, column]
    off_diagonal = [args for _, args in chapter.DATA_INDEX_CASES if args[0] != args[1]]
    assert any(chapter._data_index(*args) != args[0] * args[2] + args[1] for args in off_diagonal)
    assert {size for _, (_, _, size) in chapter.DATA_INDEX_CASES} == {3, 4}


def test_the_sources_2d_opengl_recipe_embeds_the_plane_in_a_4x4():
    flat = Translation(7.0, 8.0) * Rotation2D(0.2) * Scaling(2.0, 0.5)
    rows = chapter.opengl_matrix_2d(flat).reshape(4, 4).T
    assert np.allclose(rows[:2, :2], flat.linear()) and np.allclose(rows[:2, 3], [7, 8])
    assert np.allclose(rows[2], [0, 0, 1, 0]) and np.allclose(rows[3], [0, 0, 0, 1]) and np.allclose(rows[:2, 2], 0)
    with pytest.raises(ValueError, match="2-D"):
        chapter.opengl_matrix_2d(Transform(dim=3))


EIGEN = Path("/usr/include/eigen3")
EIGEN_PROGRAM = r"""
#include <Eigen/Geometry>
#include <cstdio>
using namespace Eigen;
int main() {
  Affine3f direct(AngleAxisf(0.2f, Vector3f::UnitZ()));
  Affine3f assigned; assigned = AngleAxisf(0.2f, Vector3f::UnitZ());
  Affine3f product = Translation3f(7, 8, 9) * AngleAxisf(0.2f, Vector3f::UnitZ()) * Scaling(2.0f);
  Affine2f flat = Translation2f(7, 8) * Rotation2Df(0.2f);
  Affine3f aux(Affine3f::Identity());
  aux.linear().topLeftCorner<2,2>() = flat.linear();
  aux.translation().head<2>() = flat.translation();
  std::printf("%d\n", direct.isApprox(assigned));
  for (const float* d : {product.data(), flat.data(), aux.data()}) {
    for (int i = 0; i < (d == flat.data() ? 9 : 16); ++i) std::printf("%.7g ", d[i]);
    std::printf("\n");
  }
  Affine2d alone = Affine2d::Identity(); alone.shear(0.5, 0.2);
  Affine2d turned = Affine2d::Identity(); turned.rotate(Rotation2Dd(0.3)).shear(0.5, 0.2);
  for (const double* d : {alone.data(), turned.data()}) { for (int i = 0; i < 9; ++i) std::printf("%.17g ", d[i]); std::printf("\n"); }
}
"""
#: What Eigen 3.4 refuses to compile, one function each, in one translation unit (one parse of the
#: headers, not three): each refusal is told by its own error, at its own line.
EIGEN_REFUSED = r"""#include <Eigen/Geometry>
using namespace Eigen;
int copy_initialised() { Affine3f t = AngleAxisf(0.2f, Vector3f::UnitZ()); return t.data()[0] > 0; }
int eigen2_start() { Affine3f aux(Affine3f::Identity()); aux.translation().start<2>() = Vector2f(7, 8); return 0; }
int preshear() { Affine2d t = Affine2d::Identity(); t.preshear(0.5, 0.2); return t.data()[0] > 0; }
"""


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("g++") is None or not EIGEN.is_dir(), reason="needs g++ and Eigen's headers (libeigen3-dev)")
def test_eigen_refuses_copy_initialisation_and_stores_transforms_as_the_chapter_says(tmp_path):
    def compile_(source, *options):
        (tmp_path / "t.cpp").write_text(source)
        return subprocess.run(["g++", "-std=c++17", f"-I{EIGEN}", *options, str(tmp_path / "t.cpp"), "-o", str(tmp_path / "t")],
                              capture_output=True, text=True)

    refused = compile_(EIGEN_REFUSED, "-fsyntax-only")
    assert refused.returncode != 0
    # copy-initialisation (line 3); Eigen 3.4 spells Eigen 2's start<2>() head<2>() (line 4); Eigen 3.4's preshear (line 5)
    assert re.search(r"t\.cpp:3:\d+: error: conversion from", refused.stderr), refused.stderr
    assert re.search(r"t\.cpp:4:\d+: error: .*no member named ‘start’", refused.stderr), refused.stderr
    assert "THIS_METHOD_IS_ONLY_FOR_VECTORS_OF_A_SPECIFIC_SIZE" in refused.stderr and re.search(r"t\.cpp:5:\d+:\s+required from", refused.stderr), refused.stderr
    built = compile_(EIGEN_PROGRAM)
    assert built.returncode == 0, built.stderr  # direct-initialisation, assignment, and a product already a Transform
    same, product, flat, aux, alone, turned = subprocess.run([str(tmp_path / "t")], capture_output=True, text=True, check=True).stdout.splitlines()
    assert same == "1"
    numbers = [np.array(line.split(), float) for line in (product, flat, aux)]
    turn = AngleAxis(0.2, [0, 0, 1])
    assert np.allclose(numbers[0], (Translation(7.0, 8.0, 9.0) * turn * Scaling(2.0)).data(), atol=1e-6)
    assert np.allclose(numbers[1], (Translation(7.0, 8.0) * Rotation2D(0.2)).data(), atol=1e-6)
    assert np.allclose(numbers[2], chapter.opengl_matrix_2d(Translation(7.0, 8.0) * Rotation2D(0.2)), atol=1e-6)
    alone, turned = (np.array(line.split(), float) for line in (alone, turned))
    assert np.allclose(alone.reshape(3, 3, order="F")[:2, :2], [[1.0, 0.2], [0.5, 1.0]])  # the chapter's ((1, sy), (sx, 1))
    assert np.allclose(turned, Transform(dim=2).rotate(Rotation2D(0.3)).shear(0.5, 0.2).data())  # shear acts first, as quatedu's


def test_stretch_prediction_reveals_the_answer(capsys):
    assert chapter.check_stretch_direction("a") is True
    assert chapter.check_stretch_direction("b") is False
    assert "acts first" in capsys.readouterr().out


def test_undo_accepts_every_right_build(capsys):
    def by_hand(scale, angle, move):  # (A⁻¹, −A⁻¹ b) with A⁻¹ = S⁻¹ Rᵀ, no inversion called
        inverse_linear = np.diag(1 / np.asarray(scale, float)) @ Rotation2D(angle).matrix().T
        return np.block([[inverse_linear, (-inverse_linear @ move)[:, None]], [np.zeros((1, 2)), np.ones((1, 1))]])

    for right in (undo,
                  lambda s, a, m: Transform(dim=2).scale(1 / np.asarray(s)).rotate(Rotation2D(-a)).translate(-np.asarray(m)),  # each call acts first
                  lambda s, a, m: Transform(dim=2).pretranslate(-np.asarray(m)).prerotate(Rotation2D(-a)).prescale(1 / np.asarray(s)),
                  by_hand,
                  lambda s, a, m: Scaling(1 / s[0], 1 / s[1]) * Rotation2D(-a) * Translation(-m[0], -m[1]),  # per-axis factors
                  lambda s, a, m: Scaling(1 / s) * Transform(Rotation2D(a).matrix().T, dim=2) * Translation(-m),  # the turn back as Rᵀ
                  lambda s, a, m: sp.Matrix(by_hand(s, a, m)),  # a sympy matrix, nothing inverted
                  lambda s, a, m: by_hand(s, a, m).tolist()):
        assert chapter.check_undo(right) is True
    assert chapter.check_undo(...) is None

    def untried(scale, angle, move):
        ...

    assert chapter.check_undo(untried) is None
    assert capsys.readouterr().out.count("✅") == 8
    for motion in chapter.UNDO_CASES:  # the reference undoes the motion
        assert np.allclose(chapter._undo(*motion[1]) @ chapter._motion(*motion[1]).matrix(), np.eye(3))


def test_undo_cases_tell_every_slip_apart():
    first = chapter.UNDO_CASES[0][1]
    values = [np.round(slip(*first), 9).tobytes() for slip, _ in chapter.UNDO_MISTAKES] + [np.round(chapter._undo(*first), 9).tobytes()]
    assert len(set(values)) == len(values)


def test_transform_direction_debug_names_the_homogeneous_one(capsys):
    assert chapter.check_transform_direction(chapter._direction_moved) is False
    assert "fourth coordinate" in capsys.readouterr().out
    assert chapter.check_transform_direction(lambda m, v: (m @ np.r_[v, 0.0])[:3]) is True  # (the reference handed in is refused)


def test_scale_turn_move_accepts_every_right_build_and_names_the_shape_slips(capsys):
    for right in (scale_turn_move,  # (the course's own reference handed in is refused: see NOT_UNDERSTANDING)
                  lambda s, a, m, p: Transform(dim=2).translate(m).rotate(Rotation2D(a)).scale(s) * p,  # each call acts first
                  lambda s, a, m, p: Transform(dim=2).prescale(s).prerotate(Rotation2D(a)).pretranslate(m) * p,
                  lambda s, a, m, p: (Translation(m) * Rotation2D(a) * Scaling(s)).apply(p)):
        assert chapter.check_scale_turn_move(right) is True
    assert chapter.check_scale_turn_move(...) is None
    assert chapter.check_scale_turn_move(lambda scale, angle, move, point: None) is None  # the stub: untried
    assert capsys.readouterr().out.count("✅") == 4


def test_scale_turn_move_cases_part_every_order_and_slip():
    (scale, angle, move, point), *_ = (args for _, args in chapter.SCALE_TURN_MOVE_CASES)
    orders = ("T R S", "T S R", "R T S", "R S T", "S T R", "S R T")
    points = [in_order(order)(scale, angle, move, point) for order in orders]
    assert len({tuple(np.round(p, 9)) for p in points}) == 6  # the notebook: six orders, six points
    slips = [np.asarray(slip(scale, angle, move, point)) for slip, _ in chapter.SCALE_TURN_MOVE_MISTAKES]
    everything = [chapter._scale_turn_move(scale, angle, move, point), *slips]
    assert len({tuple(np.round(p, 6)) for p in everything}) == len(everything)  # each slip named on the first case
    question = chapter.SCALE_TURN_MOVE_CASES[1][1]
    assert np.allclose(chapter._scale_turn_move(*question), QUESTION_POINT) and np.allclose(scale_turn_move(*question), QUESTION_POINT)
    uniform = chapter.SCALE_TURN_MOVE_CASES[2][1]
    assert np.allclose(in_order("T S R")(*uniform), scale_turn_move(*uniform))  # a uniform scaling commutes with the turn


def test_scale_turn_move_reference_is_the_classes_product_in_plain_numpy():
    for _, args in chapter.SCALE_TURN_MOVE_CASES:
        assert np.allclose(chapter._scale_turn_move(*args), scale_turn_move(*args))


def test_normal_after_takes_either_sign_and_names_each_slip_in_either_sign(capsys):
    for right in (normal_after, lambda m, n: -normal_after(m, n), lambda m, n: normal_after(m, n) * np.sign(np.linalg.det(m)),
                  lambda m, n: _unit(Transform(m).inverse().linear().T @ n)):
        assert chapter.check_normal_after(right) is True
    capsys.readouterr()
    for slip, message in chapter.NORMAL_MISTAKES:
        for sign in (1.0, -1.0):
            assert chapter.check_normal_after(lambda m, n, slip=slip, sign=sign: sign * np.asarray(slip(m, n))) is False
            assert message in capsys.readouterr().out
    assert chapter.check_normal_after(...) is None
    assert chapter.check_normal_after(lambda matrix, normal: None) is None


def test_normal_after_cases_part_every_slip_and_hold_the_question():
    matrix, normal = chapter.NORMAL_CASES[0][1]  # the shear: every slip another direction
    directions = [chapter._normal_after(matrix, normal), *(np.asarray(slip(matrix, normal)) for slip, _ in chapter.NORMAL_MISTAKES)]
    for i, a in enumerate(directions):
        for b in directions[i + 1:]:
            assert not np.allclose(a, b) and not np.allclose(a, -b)
    question = chapter.NORMAL_CASES[1][1]
    assert np.allclose(chapter._normal_after(*question), QUESTION_NORMAL)
    for _, (matrix, normal) in chapter.NORMAL_CASES:  # perpendicular to the moved line, whose tangent is M t
        tangent = np.array([-normal[1], normal[0]])
        assert np.isclose(chapter._normal_after(matrix, normal) @ (matrix @ tangent), 0)
        assert np.isclose(np.linalg.norm(chapter._normal_after(matrix, normal)), 1)
    turn, (turned, reflected) = chapter.NORMAL_CASES[2][1][0], (chapter.NORMAL_CASES[2][1], chapter.NORMAL_CASES[4][1])
    assert np.allclose(chapter._normal_after(*turned), turn @ turned[1])  # under a turn the normal turns with the line
    assert np.allclose(reflected[0] @ reflected[0], np.eye(2)) and np.isclose(np.linalg.det(reflected[0]), -1)  # a reflection


def test_stretch_reveal_points_to_the_cell_that_checks_it(capsys):
    chapter.check_stretch_direction("A")
    assert "after the demo" in capsys.readouterr().out


def test_operation_counts_match_the_chapter_and_the_formulas_are_right():
    import quatedu as qe

    counts = chapter.operation_counts
    assert counts(chapter.matrix_times_vector, (3, 3), 3) == (9, 6)
    assert counts(chapter.sandwich_as_chapter_3, 4, 3) == (24, 14)
    assert counts(chapter.sandwich_short, 4, 3) == (18, 12)
    assert counts(chapter.hamilton_product, 4, 4) == (16, 12)
    assert counts(chapter.matrix_product, (3, 3), (3, 3)) == (27, 18)
    rng = np.random.default_rng(4)
    p, q, v = qe.normalize(rng.normal(size=4)), qe.normalize(rng.normal(size=4)), rng.normal(size=3)
    assert np.allclose(chapter.sandwich_as_chapter_3(q, v), qe.rotate(q, v))
    assert np.allclose(chapter.sandwich_short(q, v), qe.rotate(q, v))
    assert np.allclose(chapter.hamilton_product(p, q), qe.multiply(p, q))
    A, B = rng.normal(size=(2, 3, 3))
    assert np.allclose(chapter.matrix_product(A, B), A @ B)


@pytest.mark.parametrize("order", chapter.COMPOSITION_ORDERS)
def test_the_f_stays_inside_the_composition_picture_at_every_slider_value(order):
    """The picture's limits are fixed for an order: the F after stays inside them (by at least the
    tenth the limits allow) at the sliders' extremes and at random values, and fills them where it reaches farthest."""
    from quatedu.course.kit import LETTER_F

    x_limit, y_limit = chapter.composition_limits(order)
    ranges = chapter.COMPOSITION_RANGES
    rng = np.random.default_rng(13)
    values = [(a, m, s) for a in np.arange(-180.0, 181.0, 5.0) for m in ranges["move_x"] for s in ranges["scale_x"]]
    values += [tuple(rng.uniform(*ranges[name]) for name in ("angle_degrees", "move_x", "scale_x")) for _ in range(200)]
    reach = np.max([np.abs(chapter.composed(order, *value).apply(LETTER_F)).max(axis=0) for value in values], axis=0)
    assert np.all(1.1 * reach <= np.array([x_limit, y_limit]) + 1e-9)
    assert np.isclose(x_limit / y_limit, 4 / 3.5)  # the same shape for every order
    assert max(1.1 * reach[0] / x_limit, 1.1 * reach[1] / y_limit) > 0.995 or (x_limit, y_limit) == (4.0, 3.5)  # no larger than it needs
    figure = chapter.draw_composition(order, 0.0, 0.0, 1.0)
    assert figure.axes[0].get_xlim() == (-x_limit, x_limit) and figure.axes[0].get_ylim() == (-y_limit, y_limit)
