"""Chapter 6, gimbal lock: the checkers and the demos of its course module."""

import functools

import numpy as np
import pytest
import sympy as sp
from course_laws import SEEDS, assert_each_slip_named, refusal_laws
from scipy.spatial.transform import Rotation

import quatedu as qe
from quatedu.course import euler_angles
from quatedu.course import gimbal_lock as chapter

D = np.deg2rad
TOLERANCE = qe.euler.GIMBAL_LOCK_TOLERANCE  # exercise 2's stated lock: within 1e-7 rad, where to_euler warns


def nose_of(q):
    return qe.rotate(q, [1, 0, 0])


def abs_det_by_the_nose(q):  # the model answer of exercise 1: the nose's horizontal part is |cos(pitch)|
    nose = nose_of(q)
    return np.hypot(nose[0], nose[1])


def locked_by_the_tilt(q):  # the model answer of exercise 2: the body's z within the tolerance of the world's z, up or down
    body_z = qe.rotate(q, [0, 0, 1])
    tilt = np.arctan2(np.hypot(body_z[0], body_z[1]), body_z[2])
    return bool(min(tilt, np.pi - tilt) <= TOLERANCE)


def local_turn(q, axis, degrees):  # the model answer of exercise 4
    return qe.multiply(q, qe.from_axis_angle(axis, D(degrees)))


def learners_angles_at_lock(yaw, pitch, roll):
    """Exercise 3 answered in another form than the module's: atan2 wraps the angle."""
    combined = np.radians(yaw - roll if pitch > 0 else yaw + roll)
    return [np.degrees(np.arctan2(np.sin(combined), np.cos(combined))), pitch, 0.0]


# checker, right answer, is it about a rotation, a common mistake, words its message must hold
CASES = [
    (chapter.check_abs_det_zyx, abs_det_by_the_nose, False, lambda q: abs(nose_of(q)[2]), "cos(pitch)"),
    (chapter.check_locked_in_zxz, locked_by_the_tilt, False, lambda q: abs(nose_of(q)[2]) > 1 - 1e-9, "Tait–Bryan"),
    (chapter.check_angles_at_lock, learners_angles_at_lock, False, chapter._sum_everywhere, "yaw − roll"),
    (chapter.check_local_turn, lambda q, axis, degrees: local_turn(q, axis, degrees), False,
     lambda q, axis, degrees: qe.multiply(qe.from_axis_angle(axis, D(degrees)), q), "roll axis"),
]


@pytest.mark.parametrize(
    ("checker", "mistakes", "about_rotation"),
    [
        (chapter.check_local_turn, chapter.LOCAL_TURN_MISTAKES, False),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_each_named_slip_gets_its_own_message(checker, mistakes, about_rotation, capsys):
    assert_each_slip_named(checker, mistakes, capsys, either_sign=about_rotation)


def test_a_slip_of_exercise_4_is_named_whichever_sign_it_returns(capsys):
    delta = lambda axis, degrees: qe.from_axis_angle(axis, D(degrees))  # noqa: E731
    written_by_a_learner = [  # the slips as a learner writes them, then negated
        (lambda q, axis, degrees: qe.multiply(delta(axis, degrees), q), "Δ q, a turn about the world's axis"),
        (lambda q, axis, degrees: qe.multiply(q, qe.from_axis_angle(axis, degrees)), "degrees read as radians"),
        (lambda q, axis, degrees: qe.multiply(q, delta(axis, -degrees)), "other way"),
        (lambda q, axis, degrees: qe.multiply(qe.conjugate(q), delta(axis, degrees)), "starts from q*"),
        (lambda q, axis, degrees: qe.multiply(delta(axis, -degrees), q), "on the left"),
        (lambda q, axis, degrees: qe.multiply(qe.multiply(q, delta(axis, degrees)), qe.conjugate(q)), "q Δ q*"),
        (lambda q, axis, degrees: qe.multiply(q, delta(qe.rotate(q, axis), degrees)), "carried the axis into world axes"),
    ]
    for slip, words in written_by_a_learner:
        for sign in (1, -1):
            assert chapter.check_local_turn(lambda q, axis, degrees, slip=slip, sign=sign: sign * slip(q, axis, degrees)) is False
            assert words in capsys.readouterr().out


def test_the_cases_of_exercise_4_tell_every_slip_apart_where_it_is_named():
    """On every case each slip is another rotation than the right one; on the first, than each other."""
    for index, (_, args) in enumerate(chapter.LOCAL_TURN_CASES):
        right = chapter._local_turn(*args)
        slips = [np.asarray(slip(*args), float) for slip, _ in chapter.LOCAL_TURN_MISTAKES]
        for q in slips:
            assert not np.isclose(abs(qe.dot(q, right)), 1), args
        if index == 0:
            for i, p in enumerate(slips):
                for q in slips[i + 1:]:
                    assert not np.isclose(abs(qe.dot(p, q)), 1)
    question = [args for description, args in chapter.LOCAL_TURN_CASES if "the question" in description]
    assert len(question) == 1 and np.allclose(question[0][0], qe.from_euler([0, -90, 0], "ZYX", degrees=True))
    assert np.allclose(question[0][1], [0, 0, 1]) and question[0][2] == 30


def test_local_turn_accepts_every_right_form(capsys):
    def by_the_world_axis(q, axis, degrees):  # about R(q) n on the left: q Δ q* q = q Δ
        return qe.multiply(qe.from_axis_angle(qe.rotate(q, axis), D(degrees)), q)

    def by_scipy(q, axis, degrees):
        turned = Rotation.from_quat(q, scalar_first=True) * Rotation.from_rotvec(D(degrees) * np.asarray(axis, float))
        return turned.as_quat(scalar_first=True)

    def by_the_quaternion_class(q, axis, degrees):
        return np.array(qe.Quaternion(*q) * qe.Quaternion.from_axis_angle(axis, D(degrees)))

    for right in (local_turn, by_the_world_axis, by_scipy, by_the_quaternion_class, lambda q, axis, degrees: -local_turn(q, axis, degrees)):
        assert chapter.check_local_turn(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q, axis, degrees): ...

    assert chapter.check_local_turn(untried) is None
    assert chapter.check_local_turn(lambda q, axis, degrees: q["w"]) is False
    out = capsys.readouterr().out
    assert "Traceback" not in out


@pytest.mark.parametrize(("checker", "mistakes"), [(chapter.check_abs_det_zyx, chapter.ABS_DET_MISTAKES),
                                                    (chapter.check_locked_in_zxz, chapter.ZXZ_LOCK_MISTAKES)],
                         ids=["abs_det_zyx", "locked_in_zxz"])
def test_each_slip_of_exercises_1_and_2_handed_in_gets_its_message(checker, mistakes, capsys):
    for slip, message in mistakes:
        assert checker(slip) is False
        assert message in capsys.readouterr().out


def abs_det_from_columns_by_hand(q):  # a right answer: J's columns for 'ZYX' from the pitch found in R, then numpy's det
    beta = np.arcsin(np.clip(-qe.to_matrix(q)[2, 0], -1, 1))  # R[2, 0] = −sin(pitch)
    return abs(np.linalg.det(np.column_stack([[0, 0, 1], [0, 1, 0], [np.cos(beta), 0, -np.sin(beta)]])))


def test_abs_det_accepts_every_right_form_and_is_the_library_s_det(capsys):
    import warnings

    for right in (abs_det_by_the_nose, abs_det_from_columns_by_hand,
                  lambda q: np.sqrt(max(0.0, 1 - nose_of(q)[2] ** 2)),  # 1 − sin², the nose's height squared
                  lambda q: np.linalg.norm(Rotation.from_quat(q, scalar_first=True).apply([1, 0, 0])[:2]),  # SciPy's nose
                  lambda q: abs(np.cos(np.arcsin(np.clip(-nose_of(q)[2], -1, 1)))),  # the pitch itself, in radians
                  lambda q: np.float32(abs_det_by_the_nose(q))):
        assert chapter.check_abs_det_zyx(right) is True
        assert "✅" in capsys.readouterr().out
    for _, (q,) in chapter.ABS_DET_CASES:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the locks: SciPy's angles are still right
            angles = Rotation.from_quat(q, scalar_first=True).as_euler("ZYX")
        assert np.isclose(chapter._abs_det_zyx(q), abs(np.linalg.det(qe.euler_rate_jacobian(angles, "ZYX"))), atol=1e-12)
        assert np.isclose(chapter._abs_det_zyx(q), abs(np.cos(angles[1])), atol=1e-12)
    near = [q for description, (q,) in chapter.ABS_DET_CASES if "near the lock" in description]
    assert len(near) == 1 and 1e-3 < chapter._abs_det_zyx(near[0]) < 2e-3  # near the lock is not at it: about 0.0017


def test_the_cases_of_exercise_1_are_yawed_and_rolled_so_the_body_z_and_the_nose_x_slips_show():
    """Each case is yawed and rolled: on the first, the body's z (cos β cos γ) and the nose's x (cos β cos α) are not |cos β|."""
    first = chapter.ABS_DET_CASES[0][1][0]
    assert "the question" in chapter.ABS_DET_CASES[0][0]
    right = chapter._abs_det_zyx(first)
    assert np.isclose(right, 0.5)
    assert not np.isclose(abs(qe.rotate(first, [0, 0, 1])[2]), right) and not np.isclose(abs(nose_of(first)[0]), right)
    values = [np.round(float(np.asarray(slip(first))), 6) for slip, _ in chapter.ABS_DET_MISTAKES]
    assert right not in values


def test_each_zxz_case_is_locked_exactly_where_to_euler_and_scipy_warn():
    import warnings
    for _, (q,) in chapter.ZXZ_LOCK_CASES:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            middle = qe.to_euler(q, "ZXZ")[1]
            Rotation.from_quat(q, scalar_first=True).as_euler("ZXZ")
        warned = [w for w in caught if "gimbal lock" in str(w.message).lower()]
        assert chapter._locked_in_zxz(q) == (min(middle, np.pi - middle) <= TOLERANCE) == (len(warned) == 2), q
    locked = [description for description, (q,) in chapter.ZXZ_LOCK_CASES if chapter._locked_in_zxz(q)]
    assert len(locked) == 6 and any("upside down" in d for d in locked) and not any("nose" in d for d in locked)
    assert any("within the tolerance" in d for d in locked)


def test_the_near_lock_cases_of_exercise_2_are_a_few_micro_to_a_milliradian_off_and_catch_a_loose_tolerance():
    """Seven cases from 3e-8 to 1e-3 rad off the lock: the two inside the tolerance are locked, the others are not, and on them
    the body's z component is so close to ±1 that a tolerance on it of 1e-9, 1e-3 or np.isclose's default counts them locked.
    7e-8 and 1.3e-7 rad bracket the tolerance within 30%, so a tolerance twice too wide (the half angle) or too strict shows."""
    near = [(description, q) for description, (q,) in chapter.ZXZ_LOCK_CASES if "rad" in description]
    assert len(near) == 7
    offs = []
    for description, q in near:
        z = qe.rotate(q, [0, 0, 1])[2]
        off = np.arccos(np.clip(abs(z), -1, 1)) if abs(z) < 1 - 1e-12 else np.hypot(*qe.rotate(q, [0, 0, 1])[:2])
        offs.append(off)
        assert chapter._locked_in_zxz(q) == (off <= TOLERANCE), description
        if not chapter._locked_in_zxz(q):
            assert abs(z) > 1 - 1e-6 and np.isclose(abs(z), 1)  # a loose test on z calls it locked
    inside, outside = sorted(o for o in offs if o <= TOLERANCE), sorted(o for o in offs if o > TOLERANCE)
    assert len(inside) == 2 and inside[0] < TOLERANCE / 3 and inside[1] >= 0.7 * TOLERANCE * (1 - 1e-6)
    assert outside[0] <= 1.3 * TOLERANCE * (1 + 1e-6) and 3 * TOLERANCE * (1 - 1e-6) <= outside[1] and np.isclose(max(offs), 1e-3, rtol=1e-3)
    question_order = [description for description, _ in near]
    assert question_order.index(next(d for d in question_order if "3e-7" in d)) < question_order.index(next(d for d in question_order if "1.3e-7" in d))


def test_locked_in_zxz_accepts_other_right_forms(capsys):
    def by_the_matrix(q):
        return bool(abs(qe.to_matrix(q)[2, 2]) >= np.cos(TOLERANCE))  # R_zz = cos beta, compared with the tolerance's cosine

    def by_scipy(q):
        body_z = Rotation.from_quat(q, scalar_first=True).apply([0, 0, 1])
        return np.hypot(body_z[0], body_z[1]) <= np.sin(TOLERANCE)  # the horizontal part is sin beta, at both ends

    def by_the_quaternion(q):  # 'ZXZ''s beta/2 = atan2(|(x, y)|, |(w, z)|): x = y = 0 at beta = 0, w = z = 0 at 180°
        w, x, y, z = q
        return min(np.hypot(x, y), np.hypot(w, z)) <= np.sin(TOLERANCE / 2)

    def by_arccos(q):
        return np.degrees(np.arccos(min(1.0, abs(qe.rotate(q, [0, 0, 1])[2])))) <= np.degrees(TOLERANCE)

    for right in (locked_by_the_tilt, by_the_matrix, by_scipy, by_the_quaternion, by_arccos):
        assert chapter.check_locked_in_zxz(right) is True, right
        assert "✅" in capsys.readouterr().out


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


X_AXIS, Y_AXIS, Z_AXIS = np.eye(3, dtype=int).tolist()


def body_axes_jacobian(seq):
    """J's columns by hand for an intrinsic ``seq``: each angle's axis, carried by the turns before it, in world axes."""
    axes = {"X": X_AXIS, "Y": Y_AXIS, "Z": Z_AXIS}

    def det(alpha, beta, gamma):
        carried, columns = [1, 0, 0, 0], []
        for letter, angle in zip(seq, (alpha, beta, gamma)):
            columns.append(sp.Matrix(qe.rotate(carried, axes[letter])))
            carried = qe.multiply(carried, qe.from_axis_angle(axes[letter], angle))
        return sp.simplify(sp.Matrix.hstack(*columns).det())

    return det


det_jacobian_xyz = body_axes_jacobian("XYZ")  # the model answer of exercise 5


def det_from_the_rates(alpha, beta, gamma):  # the notebook's cell, omega = 2 vec(q' q*), inlined and given 'XYZ': refused
    angles = [alpha, beta, gamma]
    q = qe.from_euler(angles, "XYZ")
    columns = [sp.Matrix([2 * c for c in qe.multiply([sp.diff(w, angle) for w in q], qe.conjugate(q))[1:]]) for angle in angles]
    return sp.simplify(sp.Matrix.hstack(*columns).det())


def euler_rate_jacobian(seq):  # the notebook's helper, as its cell "The rule" defines it: J for any sequence
    angles = sp.symbols("alpha beta gamma", real=True)
    q = qe.from_euler(list(angles), seq)
    columns = [sp.Matrix([2 * c for c in qe.multiply([sp.diff(w, angle) for w in q], qe.conjugate(q))[1:]]) for angle in angles]
    return angles, sp.simplify(sp.Matrix.hstack(*columns))


def copied_cell(seq):  # the notebook's euler_rate_jacobian cell, pasted under another name
    angles = sp.symbols("alpha beta gamma", real=True)
    q = qe.from_euler(list(angles), seq)
    columns = []
    for angle in angles:
        derivative = [sp.diff(component, angle) for component in q]
        columns.append(sp.Matrix([2 * c for c in qe.multiply(derivative, qe.conjugate(q))[1:]]))
    return angles, sp.simplify(sp.Matrix.hstack(*columns))


def library_code_copied(alpha, beta, gamma):  # quatedu's euler_rate_jacobian, its lines copied and made symbolic
    axes, extrinsic = qe.euler.parse_sequence("XYZ")
    unit = sp.eye(3)
    turns = [qe.from_axis_angle(list(unit[:, axis]), angle) for axis, angle in zip(axes, (alpha, beta, gamma))]
    columns = [unit[:, axes[0]], sp.Matrix(qe.rotate(turns[0], list(unit[:, axes[1]]))),
               sp.Matrix(qe.rotate(qe.multiply(turns[0], turns[1]), list(unit[:, axes[2]])))]
    return sp.simplify(sp.Matrix.hstack(*columns).det())


def rate_matrix_of_xyz(alpha, beta, gamma):  # ω from the skew matrix R' R^T, differentiating R: the cell's way with matrices
    angles = [alpha, beta, gamma]
    R = sp.rot_ccw_axis1(alpha) * sp.rot_ccw_axis2(beta) * sp.rot_ccw_axis3(gamma)
    columns = []
    for angle in angles:
        W = sp.simplify(R.diff(angle) * R.T)
        columns.append(sp.Matrix([W[2, 1], W[0, 2], W[1, 0]]))
    return sp.simplify(sp.Matrix.hstack(*columns).det())


def carried_in_the_other_order(alpha, beta, gamma):  # the third column carried by q_y(β) q_x(α): the second turn first
    first = qe.from_axis_angle(X_AXIS, alpha)
    columns = [X_AXIS, qe.rotate(first, Y_AXIS), qe.rotate(qe.multiply(qe.from_axis_angle(Y_AXIS, beta), first), Z_AXIS)]
    return sp.simplify(sp.Matrix.hstack(*(sp.Matrix(column) for column in columns)).det())


def extrinsic_columns(alpha, beta, gamma):  # the extrinsic 'xyz': each axis carried by the turns after it; +cos β too, and no α
    third = qe.from_axis_angle(Z_AXIS, gamma)
    columns = [qe.rotate(qe.multiply(third, qe.from_axis_angle(Y_AXIS, beta)), X_AXIS), qe.rotate(third, Y_AXIS), Z_AXIS]
    return sp.simplify(sp.Matrix.hstack(*(sp.Matrix(column) for column in columns)).det())


def second_axis_not_carried(alpha, beta, gamma):  # y as it is, z carried by both: cos α cos β
    both = qe.multiply(qe.from_axis_angle(X_AXIS, alpha), qe.from_axis_angle(Y_AXIS, beta))
    columns = [X_AXIS, Y_AXIS, qe.rotate(both, Z_AXIS)]
    return sp.simplify(sp.Matrix.hstack(*(sp.Matrix(column) for column in columns)).det())


J_zyx = sp.Matrix([[0, 0, 1], [0, 1, 0], [1, 0, 0]])  # a stand-in for the notebook's J of 'ZYX': refused by its name, never computed


def test_det_xyz_accepts_every_form_and_names_each_slip(capsys):
    for right in (det_jacobian_xyz, lambda a, b, c: det_jacobian_xyz(a, b, c).rewrite(sp.sin),
                  lambda a, b, c: det_jacobian_xyz(a, b, c) * (sp.sin(a) ** 2 + sp.cos(a) ** 2)):  # any form sympy proves equal
        assert chapter.check_det_xyz(right) is True
        assert "✅" in capsys.readouterr().out
    for wrong, words in [
        (body_axes_jacobian("ZYX"), "det J of 'ZYX'"),
        (lambda a, b, c: sp.Abs(det_jacobian_xyz(a, b, c)), "|det J|"),
        (lambda a, b, c: sp.sin(b), "proper Euler"),
        (lambda a, b, c: -sp.sin(b), "'ZXZ'"),
        (lambda a, b, c: 1, "value at β = 0"),
        (lambda a, b, c: sp.cos(b) ** 2, "linear in cos β"),
        (lambda a, b, c: -sp.sin(b - sp.pi / 2), "without building J"),  # right, but written down: a guess of the sign
        (lambda a, b, c: sp.cos(-b) * (sp.sin(a) ** 2 + sp.cos(a) ** 2), "without building J"),
    ]:
        assert chapter.check_det_xyz(wrong) is False
        assert words in capsys.readouterr().out
    for untried in (..., lambda a, b, c: ...):
        assert chapter.check_det_xyz(untried) is None
        assert capsys.readouterr().out == ""


def test_det_xyz_refuses_a_copy_of_the_notebooks_cell_however_it_is_named(capsys):
    """The notebook's euler_rate_jacobian cell, pasted under another name (or inlined) and given 'XYZ', gives the right
    determinant: it differentiates q, for any sequence. The checker refuses it for that, and says to build J from the axes."""
    namespace = {"sp": sp, "qe": qe}
    exec(  # noqa: S102  (a notebook's cell: the chapter's helper copied under another name, then the exercise's function)
        "def my_jacobian(seq):\n"
        "    angles = sp.symbols('alpha beta gamma', real=True)\n"
        "    q = qe.from_euler(list(angles), seq)\n"
        "    columns = []\n"
        "    for angle in angles:\n"
        "        derivative = [sp.diff(component, angle) for component in q]\n"
        "        columns.append(sp.Matrix([2 * c for c in qe.multiply(derivative, qe.conjugate(q))[1:]]))\n"
        "    return angles, sp.simplify(sp.Matrix.hstack(*columns))\n\n"
        "def det_jacobian_xyz_5(alpha, beta, gamma):\n"
        "    (a, b, c), J = my_jacobian('XYZ')\n"
        "    return sp.simplify(J.det()).subs({a: alpha, b: beta, c: gamma})\n\n"
        "def by_the_axes(alpha, beta, gamma):\n"
        "    first = qe.from_axis_angle([1, 0, 0], alpha)\n"
        "    both = qe.multiply(first, qe.from_axis_angle([0, 1, 0], beta))\n"
        "    columns = [sp.Matrix([1, 0, 0]), sp.Matrix(qe.rotate(first, [0, 1, 0])), sp.Matrix(qe.rotate(both, [0, 0, 1]))]\n"
        "    return sp.simplify(sp.Matrix.hstack(*columns).det())\n",
        namespace,
    )
    copied = namespace["det_jacobian_xyz_5"]
    beta = chapter.pitch_symbol()
    assert sp.simplify(copied(sp.Symbol("alpha", real=True), beta, sp.Symbol("gamma", real=True)) - sp.cos(beta)) == 0  # it is right
    for answer in (copied, det_from_the_rates, functools.partial(det_from_the_rates)):
        assert chapter.check_det_xyz(answer) is False
        out = capsys.readouterr().out
        assert "calls diff" in out and "differentiating q" in out and "axes of the three turns" in out, out
    assert chapter.check_det_xyz(namespace["by_the_axes"]) is True  # the axes, the exercise's way, in the same namespace
    capsys.readouterr()


def test_det_xyz_slips_are_the_determinants_they_name():
    beta = chapter.pitch_symbol()
    angles = sp.Symbol("alpha", real=True), beta, sp.Symbol("gamma", real=True)
    assert sp.simplify(body_axes_jacobian("ZYX")(*angles) + sp.cos(beta)) == 0
    assert sp.simplify(body_axes_jacobian("ZXZ")(*angles) + sp.sin(beta)) == 0
    assert sp.simplify(det_jacobian_xyz(*angles) - sp.cos(beta)) == 0


def test_det_xyz_expected_value_is_the_determinant_of_the_library_jacobian():
    for pitch in (-1.2, 0.0, 0.4, 1.5):
        assert np.isclose(np.linalg.det(qe.euler_rate_jacobian([0.3, pitch, -0.7], "XYZ")), np.cos(pitch))
        assert np.isclose(np.linalg.det(qe.euler_rate_jacobian([0.3, pitch, -0.7], "ZYX")), -np.cos(pitch))


def test_det_xyz_expected_value_agrees_with_a_jacobian_built_from_scipy():
    """An independent witness: ω from finite differences of SciPy's intrinsic 'XYZ', ω = 2 vec(q̇ q*)."""
    from scipy.spatial.transform import Rotation

    h = 1e-6
    for angles in ([0.3, 0.4, -0.7], [1.0, -1.2, 0.2]):
        R = Rotation.from_euler("XYZ", angles)
        columns = []
        for n in range(3):
            step = np.zeros(3)
            step[n] = h
            # the small world turn from the angles to the stepped ones, divided by the step
            columns.append((Rotation.from_euler("XYZ", np.add(angles, step)) * R.inv()).as_rotvec() / h)
        assert np.isclose(np.linalg.det(np.array(columns).T), np.cos(angles[1]), atol=1e-5)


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
    for right in (lambda q, degrees: qe.multiply(q, qe.from_axis_angle([0, 0, 1], D(degrees))),
                  lambda q, degrees: -qe.multiply(q, qe.from_axis_angle([0, 0, 1], D(degrees))),
                  lambda q, degrees: qe.multiply(q, qe.from_euler([degrees, 0, 0], "ZYX", degrees=True))):
        assert chapter.check_yaw_left_repair(right) is True
        assert "✅" in capsys.readouterr().out

    def untried(q, degrees): ...

    assert chapter.check_yaw_left_repair(untried) is None
    assert chapter.check_yaw_left_repair(lambda q, degrees: q["w"]) is False
    out = capsys.readouterr().out
    assert "IndexError" in out and "Traceback" not in out


def test_the_animation_names_the_nose_path_and_the_body_axes():
    import matplotlib.pyplot as plt
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    figure, frame, _ = chapter.gimbal_lock_frames(frames=2)  # the animation's own figure and frames
    frame(1)
    labels = [text.get_text() for text in figure.legends[0].get_texts()]
    assert labels[0] == "path of the nose" and len(labels) == 4
    FigureCanvasAgg(figure).draw()
    extent = figure.legends[0].get_window_extent(figure.canvas.get_renderer())
    box = figure.bbox
    assert box.x0 <= extent.x0 and extent.x1 <= box.x1 and box.y0 <= extent.y0 and extent.y1 <= box.y1
    plt.close(figure)
    assert 'class="anim-controls"' in chapter.animate_gimbal_lock(frames=2).to_jshtml()  # and it plays


def test_the_gimbal_pictures_det_curve_is_the_libraries_det_at_any_yaw_and_roll():
    """The picture draws det J against pitch once, at yaw = roll = 0: right only because det J
    depends on the pitch alone (for the yaw and roll of every seed)."""
    pitches = np.linspace(-90, 90, 37)
    yaw_roll = np.array([np.random.default_rng(seed).uniform(-180, 180, 2) for seed in SEEDS])
    angles = np.stack(np.broadcast_arrays(yaw_roll[:, None, :1], pitches[None, :, None], yaw_roll[:, None, 1:]), -1)[..., 0, :]
    det = np.linalg.det(qe.euler_rate_jacobian(angles, "ZYX", degrees=True))
    assert np.allclose(det, chapter.det_euler_rate_jacobian(pitches), atol=1e-12)
    assert np.allclose(chapter.det_euler_rate_jacobian(pitches), -np.cos(np.radians(pitches)))


def test_every_sequences_det_is_cos_or_sin_of_the_middle_angle_for_every_seed():
    """The chapter's claim on 200 random angles (seed 5), re-run on 100 angles for every seed."""
    angles = np.concatenate([np.random.default_rng(seed).uniform(-3, 3, size=(100, 3)) for seed in SEEDS])
    for seq in qe.SEQUENCES:
        det = np.linalg.det(qe.euler_rate_jacobian(angles, seq))
        expected = np.sin(angles[:, 1]) if qe.is_proper_euler(seq) else np.cos(angles[:, 1])
        assert np.allclose(np.abs(det), np.abs(expected)), seq


def test_the_sign_of_a_tait_bryan_det_is_the_parity_of_its_axis_order_for_every_seed():
    """The solution of exercise 5: + cos β for a cyclic order ('XYZ', 'yzx', …), − cos β for the reverse."""
    angles = np.concatenate([np.random.default_rng(seed).uniform(-3, 3, size=(20, 3)) for seed in SEEDS])
    for seq in qe.SEQUENCES:
        if qe.is_proper_euler(seq):
            continue
        sign = 1 if seq.lower() in ("xyz", "yzx", "zxy") else -1
        assert np.allclose(np.linalg.det(qe.euler_rate_jacobian(angles, seq)), sign * np.cos(angles[:, 1])), seq


def test_omega_is_twice_the_vector_part_of_q_dot_q_star_for_every_seed():
    """The chapter's definition, ω = 2 vec(q̇ q*), checked on a turn about a random axis at a random
    rate, applied to a random attitude, for every seed, against SciPy's rotation vector."""
    from scipy.spatial.transform import Rotation

    h = 1e-6
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        axis, rate, start = rng.normal(size=3), rng.uniform(0.1, 3), qe.normalize(rng.normal(size=4))
        axis /= np.linalg.norm(axis)

        def q_at(time, axis=axis, rate=rate, start=start):
            return qe.multiply(qe.from_axis_angle(axis, rate * time), start)

        q_dot = (q_at(h) - q_at(-h)) / (2 * h)
        omega = 2 * qe.multiply(q_dot, qe.conjugate(q_at(0)))
        step = Rotation.from_quat(q_at(h), scalar_first=True) * Rotation.from_quat(q_at(0), scalar_first=True).inv()
        assert np.allclose(omega, [0, *(step.as_rotvec() / h)], atol=1e-5), seed


def test_the_euler_nose_moves_on_a_cone_less_than_the_local_turn():
    """The sentence after the local-turns demo: at pitch p a yaw-angle turn t moves the nose by
    arccos(cos²p cos t + sin²p), 41.4° for p = −45°, t = 60°; the local turn moves it by t."""
    from scipy.spatial.transform import Rotation

    for pitch in (-80, -45, -10, 0):
        for turn in (10, 60, 120):
            nose = Rotation.from_euler("ZYX", [[0, pitch, 0], [turn, pitch, 0]], degrees=True).apply([1, 0, 0])
            p, t = np.radians(pitch), np.radians(turn)
            assert np.isclose(nose[0] @ nose[1], np.cos(p) ** 2 * np.cos(t) + np.sin(p) ** 2)
            local = qe.rotate(qe.multiply(qe.from_euler([0, pitch, 0], "ZYX", degrees=True), qe.from_axis_angle([0, 0, 1], t)), [1, 0, 0])
            assert np.isclose(qe.rotate(qe.from_euler([0, pitch, 0], "ZYX", degrees=True), [1, 0, 0]) @ local, np.cos(t))


def test_the_angles_at_lock_reference_is_what_to_euler_and_scipy_return(capsys):
    import warnings

    from scipy.spatial.transform import Rotation

    for _, (yaw, pitch, roll) in chapter.ANGLES_AT_LOCK_CASES:
        q = qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            theirs = Rotation.from_quat(q, scalar_first=True).as_euler("ZYX", degrees=True)
        assert np.allclose(chapter._to_euler_at_lock(yaw, pitch, roll), theirs)
        assert np.allclose(chapter._angles_at_lock(yaw, pitch, roll), theirs)


def test_the_lock_checker_reads_the_learners_code_and_switches_nothing_off(capsys):
    """A function that calls to_euler is refused without being run; a right one runs, and quatedu's
    to_euler and SciPy's as_euler are the same objects after the check (nothing another thread sees
    is changed). The right answer spells no Euler reader: its code is read, and a name there counts."""
    real = vars(qe)["to_euler"], vars(qe.euler)["to_euler"], vars(Rotation)["as_euler"]
    runs = []

    def calls_to_euler(yaw, pitch, roll):
        runs.append((yaw, pitch, roll))
        return qe.to_euler(qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True), "ZYX", degrees=True)

    assert chapter.check_angles_at_lock(calls_to_euler) is False
    assert "calls to_euler" in capsys.readouterr().out and runs == []

    def right_and_counted(yaw, pitch, roll):
        runs.append((yaw, pitch, roll))
        return learners_angles_at_lock(yaw, pitch, roll)

    assert chapter.check_angles_at_lock(right_and_counted) is True
    assert runs  # it ran
    assert (vars(qe)["to_euler"], vars(qe.euler)["to_euler"], vars(Rotation)["as_euler"]) == real
    assert all(now is then for now, then in zip((qe.to_euler, qe.euler.to_euler, Rotation.as_euler), real))
    assert not hasattr(chapter, "_forbidding")


def test_the_lock_checker_accepts_a_helper_of_the_learners_own(capsys):
    def wrapped(angle):
        return (angle + 180) % 360 - 180

    def by_hand(yaw, pitch, roll):
        return [wrapped(yaw - roll if pitch > 0 else yaw + roll), pitch, 0.0]

    assert chapter.check_angles_at_lock(by_hand) is True
    assert chapter.check_angles_at_lock(functools.partial(by_hand)) is True


def test_the_lock_checker_leaves_a_to_euler_of_the_learners_own_to_them(capsys):
    """A learner's own to_euler, written by hand, is theirs: read in turn and run, not refused by its name."""
    namespace = {"np": np, "qe": qe}
    exec(  # noqa: S102  (a notebook's cell)
        "def to_euler(yaw, pitch, roll):\n"
        "    combined = yaw - roll if pitch > 0 else yaw + roll\n"
        "    return [(combined + 180) % 360 - 180, pitch, 0.0]\n\n"
        "def angles_at_lock(yaw, pitch, roll):\n    return to_euler(yaw, pitch, roll)\n\n"
        "def cheating(yaw, pitch, roll):\n"
        "    return to_euler(yaw, pitch, roll) and qe.to_euler(qe.from_euler([yaw, pitch, roll], 'ZYX', degrees=True), 'ZYX', degrees=True)\n",
        namespace,
    )
    assert chapter.check_angles_at_lock(namespace["angles_at_lock"]) is True
    assert chapter.check_angles_at_lock(namespace["cheating"]) is False
    assert "calls to_euler" in capsys.readouterr().out


def test_the_angles_at_lock_model_is_what_scipy_returns_at_both_locks_for_every_seed():
    """Exercise 3's model answer, and the rings' 'only yaw − roll (at +90°) or yaw + roll (at −90°)
    matters', on random yaw and roll for every seed, against SciPy."""
    import warnings

    for seed in SEEDS:
        yaw, roll, d = np.random.default_rng(seed).uniform(-180, 180, 3)
        for pitch, sign in ((90.0, 1), (-90.0, -1)):
            locked = Rotation.from_euler("ZYX", [yaw, pitch, roll], degrees=True)
            moved = Rotation.from_euler("ZYX", [yaw + d, pitch, roll + sign * d], degrees=True)
            assert np.isclose((locked * moved.inv()).magnitude(), 0, atol=1e-9), seed
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                theirs = locked.as_euler("ZYX", degrees=True)
            assert np.allclose(chapter._angles_at_lock(yaw, pitch, roll), theirs, atol=1e-7), seed


def camera_turned(q, axis, degrees):  # the library's camera turns about its own axes: a local turn handed over
    camera = qe.Camera(orientation=q)
    camera._turn_locally(axis, D(degrees))
    return camera.orientation


def _question_only(q, axis, degrees):  # the question's case typed in, the world turn elsewhere
    if np.isclose(abs(qe.dot(q, chapter.PITCHED_UP)), 1):
        return qe.multiply(chapter.PITCHED_UP, qe.from_axis_angle([0, 0, 1], D(30)))
    return qe.multiply(qe.from_axis_angle(axis, D(degrees)), q)


def _local_yaw_only_at_the_lock(q, degrees):
    """A repair of the shown case only: right when pitched straight up, the old bug elsewhere."""
    if np.isclose(abs(qe.dot(q, chapter.PITCHED_UP)), 1):
        return qe.multiply(q, qe.from_axis_angle([0, 0, 1], D(degrees)))
    return chapter.buggy_yaw_left(q, degrees)


_alias_of_to_euler = qe.to_euler


def _to_euler_by_alias(yaw, pitch, roll):
    return _alias_of_to_euler(qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True), "ZYX", degrees=True)


def _read_back(q):
    return qe.to_euler(q, "ZYX", degrees=True)


def _to_euler_in_a_helper(yaw, pitch, roll):
    return _read_back(qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True))


def _to_euler_as_a_default(yaw, pitch, roll, read=qe.to_euler):
    return read(qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True), "ZYX", degrees=True)


def _to_euler_with_the_sequence(yaw, pitch, roll, seq):
    return _alias_of_to_euler(qe.from_euler([yaw, pitch, roll], seq, degrees=True), seq, degrees=True)


def _world_turn(q, degrees):
    return qe.multiply(qe.from_axis_angle([0, 0, 1], D(degrees)), q)


def _warns_at_the_zxz_lock(q):
    import warnings
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        qe.to_euler(q, "ZXZ")
    return any(issubclass(w.category, qe.GimbalLockWarning) for w in caught)


NOT_UNDERSTANDING = {
    chapter.check_abs_det_zyx: [
        ("the old value answer, 0.5", 0.5, "give a function"),
        ("a constant: the question's answer for every attitude", lambda q: 0.5, "reads no input"),
        ("a constant 1, the level value", lambda q: 1, "reads no input"),
        ("the old exercise's answer, a formula in the pitch in degrees, given q", lambda p: abs(np.cos(np.deg2rad(p))), "four numbers"),
        ("a repair of the question's case only", lambda q: 0.5 if np.isclose(abs(nose_of(q)[2]), np.sin(D(60))) else 1.0, "only at pitch 0"),
        ("the library's Jacobian at the angles read back", lambda q: abs(np.linalg.det(qe.euler_rate_jacobian(qe.to_euler(q, "ZYX"), "ZYX"))), "calls euler_rate_jacobian"),
        ("the library's Jacobian, handed in", qe.euler_rate_jacobian, "library's own euler_rate_jacobian"),
        ("the pitch read back by to_euler", lambda q: abs(np.cos(qe.to_euler(q, "ZYX")[1])), "reaches to_euler"),
        ("the pitch read back by SciPy's as_euler", lambda q: abs(np.cos(Rotation.from_quat(q, scalar_first=True).as_euler("ZYX")[1])), "reaches as_euler"),
        ("the pitch read back by the Quaternion class", lambda q: abs(np.cos(qe.Quaternion(*q).to_euler("ZYX")[1])), "reaches to_euler"),
        ("chapter 5's model repair, its pitch", lambda q: abs(np.cos(euler_angles._with_the_lock(q)[1])), "reaches _with_the_lock"),
        ("chapter 5's buggy reader, its pitch, clipped", lambda q: abs(np.cos(np.nan_to_num(euler_angles.buggy_to_yaw_pitch_roll(q))[1])), "reaches buggy_to_yaw_pitch_roll"),
        ("chapter 5's clipped reader, its pitch", lambda q: abs(np.cos(euler_angles._clipped_only(q)[1])), "reaches _clipped_only"),
        ("rounded to the digits printed", lambda q: round(float(abs_det_by_the_nose(q)), 4), "0.819152"),
        ("the pitch read back by SciPy's as_davenport", lambda q: abs(np.cos(Rotation.from_quat(q, scalar_first=True).as_davenport(np.eye(3)[::-1], "intrinsic")[1])), "reaches as_davenport"),
        ("the notebook's helper, at the pitch", lambda q: abs(float(euler_rate_jacobian("ZYX")[1].det().subs(sp.Symbol("beta", real=True), np.arcsin(-nose_of(q)[2])))), "calls euler_rate_jacobian"),
        ("the module's det_euler_rate_jacobian", lambda q: abs(chapter.det_euler_rate_jacobian(np.degrees(np.arcsin(-nose_of(q)[2])))), "reaches det_euler_rate_jacobian"),
        ("the course's reference, handed in", chapter._abs_det_zyx, "course module's own"),
        ("the course's reference, called", lambda q: chapter._abs_det_zyx(q), "reaches _abs_det_zyx"),
        ("the ZYX Jacobian computed above", lambda q: abs(float(J_zyx.det())) * abs_det_by_the_nose(q), "reaches J_zyx"),
        ("det J itself, the sign kept: −cos", lambda q: -abs_det_by_the_nose(q), "sign kept"),
        ("sin, the nose's height", lambda q: abs(nose_of(q)[2]), "the nose's height"),
        ("the body's z axis, tilted by the roll too", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]), "right only unrolled"),
        ("the nose's x alone, turned by the yaw too", lambda q: abs(nose_of(q)[0]), "right only at heading 0"),
        ("|w|, half the whole turn", lambda q: abs(q[0]), "half the whole turn"),
        ("degrees read as radians", lambda q: abs(np.cos(np.degrees(np.arcsin(-nose_of(q)[2])))), "degrees read as radians"),
        ("cos squared: 1 − height²", lambda q: 1 - nose_of(q)[2] ** 2, "cos²"),
        ("near the lock taken for the lock", lambda q: 0.0 if abs(nose_of(q)[2]) > 0.9999 else abs_det_by_the_nose(q), "near the lock, not at it"),
        ("0 exactly at the lock, 1 elsewhere", lambda q: 0.0 if abs_det_by_the_nose(q) < 1e-9 else 1.0, "only at pitch 0"),
        ("rounded", lambda q: round(abs_det_by_the_nose(q), 2), "rounded"),
    ],
    chapter.check_locked_in_zxz: [
        ("a constant True", lambda q: True, "reads no input"),
        ("a constant False", lambda q: False, "reads no input"),
        ("a value, not a function", True, "give a function"),
        ("to_euler's middle angle", lambda q: np.isclose(np.sin(qe.to_euler(q, "ZXZ")[1]), 0), "reaches to_euler"),
        ("SciPy's as_euler", lambda q: np.isclose(np.sin(Rotation.from_quat(q, scalar_first=True).as_euler("ZXZ")[1]), 0), "reaches as_euler"),
        ("the lock's warning, caught", _warns_at_the_zxz_lock, "reaches GimbalLockWarning"),
        ("the course's reference, handed in", chapter._locked_in_zxz, "_locked_in_zxz itself"),
        ("the course's reference, called", lambda q: chapter._locked_in_zxz(q), "reaches _locked_in_zxz"),
        ("the Tait–Bryan answer: the nose vertical", lambda q: abs(qe.rotate(q, [1, 0, 0])[2]) > 1 - 1e-9, "Tait–Bryan"),
        ("the Tait–Bryan answer: beta = ±90°", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) < 1e-9, "Tait–Bryan"),
        ("only beta = 0", lambda q: qe.rotate(q, [0, 0, 1])[2] > 1 - 1e-9, "β = 0 only"),
        ("a repair of level flight only", lambda q: bool(np.allclose(np.abs(q), [1, 0, 0, 0])), "β = 0 only"),
        ("a tolerance so wide a tilt counts", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) > 0.5, "tilted body"),
        ("the old solution: a tolerance of 1e-9 on z, a tilt of 4.5e-5 rad", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) > 1 - 1e-9, "near the lock for a locked one"),
        ("np.isclose's default tolerance on z", lambda q: np.isclose(abs(qe.rotate(q, [0, 0, 1])[2]), 1), "np.isclose's default"),
        ("a tolerance of 1e-3 on z", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) > 1 - 1e-3, "near the lock for a locked one"),
        ("a loose test: |z| > 0.9", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) > 0.9, "near the lock for a locked one"),
        ("a tilt angle within 1e-3 rad", lambda q: np.arccos(min(1.0, abs(qe.rotate(q, [0, 0, 1])[2]))) < 1e-3, "near the lock for a locked one"),
        ("the matrix's R_zz, np.isclose to ±1", lambda q: np.isclose(abs(qe.to_matrix(q)[2, 2]), 1), "compare the tilt angle"),
        ("x = y = 0 or w = z = 0 by np.isclose, whose atol 1e-8 on sin(β/2) is a tilt of 2e-8 rad: too strict",
         lambda q: bool(np.isclose(np.hypot(q[1], q[2]), 0) or np.isclose(np.hypot(q[0], q[3]), 0)), "tighter than 1e-7 rad"),
        ("exactly ±1, no tolerance", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) == 1, "within the tolerance"),
        ("the quaternion's (x, y) or (w, z) compared with 1e-7: sin(β/2), the half angle, so a tolerance of 2e-7 rad",
         lambda q: bool(min(np.hypot(q[1], q[2]), np.hypot(q[0], q[3])) <= TOLERANCE), "the half angle"),
        ("a tolerance on z of 1e-14, a tilt of 1.4e-7 rad", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) > 1 - 1e-14, "1.4e-7 rad"),
        ("a tilt within 2e-7 rad, twice the tolerance", lambda q: bool(np.arccos(min(1.0, abs(qe.rotate(q, [0, 0, 1])[2]))) < 2e-7), "a little past the tolerance"),
        ("a tolerance on z of 1e-15, a tilt of 4.5e-8 rad: too strict", lambda q: abs(qe.rotate(q, [0, 0, 1])[2]) > 1 - 1e-15, "tighter than 1e-7 rad"),
        ("a tilt within 5e-8 rad, half the tolerance", lambda q: bool(np.arccos(min(1.0, abs(qe.rotate(q, [0, 0, 1])[2]))) < 5e-8), "tighter than 1e-7 rad"),
    ],
    chapter.check_angles_at_lock: [
        ("the library call it replaces", lambda yaw, pitch, roll: qe.to_euler(qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True), "ZYX", degrees=True), "without it"),
        ("SciPy's as_euler in its place", lambda yaw, pitch, roll: Rotation.from_euler("ZYX", [yaw, pitch, roll], degrees=True).as_euler("ZYX", degrees=True), "without it"),
        ("to_euler passed as it is", qe.to_euler, "to_euler itself"),
        ("SciPy's as_euler passed as it is", Rotation.as_euler, "as_euler itself"),
        ("to_euler under another name", _to_euler_by_alias, "calls to_euler"),
        ("to_euler in a helper of the learner's", _to_euler_in_a_helper, "calls to_euler"),
        ("to_euler as a default argument", _to_euler_as_a_default, "calls to_euler"),
        ("to_euler in a functools.partial of a helper", functools.partial(_to_euler_with_the_sequence, seq="ZYX"), "calls to_euler"),
        ("the Quaternion class's to_euler", lambda yaw, pitch, roll: qe.Quaternion.from_euler([yaw, pitch, roll], "ZYX", degrees=True).to_euler("ZYX", degrees=True), "calls to_euler"),
        ("SciPy's as_davenport, as_euler for any axes", lambda yaw, pitch, roll: Rotation.from_euler("ZYX", [yaw, pitch, roll], degrees=True).as_davenport(np.eye(3)[::-1], "intrinsic", degrees=True), "calls as_davenport"),
        ("the checker's own reference", lambda yaw, pitch, roll: chapter._angles_at_lock(yaw, pitch, roll), "calls _angles_at_lock"),
        ("the other split: the first angle 0", chapter._first_angle_zero, "the other split"),
        ("a constant: the old exercise's (20°, 90°, 0°)", lambda yaw, pitch, roll: [20.0, 90.0, 0.0], "same angles for every case"),
        ("the angles as given", chapter._as_given, "cannot know the split"),
        ("yaw + roll at both locks", chapter._sum_everywhere, "yaw − roll"),
        ("a repair of the +90° case only: yaw − roll at both locks", chapter._difference_everywhere, "yaw + roll"),
        ("the right combination, not wrapped", chapter._unwrapped, "wrap it"),
        ("roll − yaw", chapter._roll_minus_yaw, "not roll − yaw"),
        ("radians", chapter._in_radians, "radians"),
        ("chapter 5's model repair, the lock handled, wrapped into degrees",
         lambda yaw, pitch, roll: (lambda a: [(a[0] + 180) % 360 - 180, a[1], a[2]])(np.rad2deg(euler_angles._with_the_lock(qe.from_euler([yaw, pitch, roll], "ZYX", degrees=True)))),
         "calls _with_the_lock"),
    ],
    chapter.check_local_turn: [
        ("a constant: the question's answer whatever the case", lambda q, axis, degrees: local_turn(chapter.PITCHED_UP, [0, 0, 1], 30), "same quaternion for every case"),
        ("a constant: the identity", lambda q, axis, degrees: np.array([1.0, 0, 0, 0]), "same quaternion for every case"),
        ("the question's answer as a value, not a function", local_turn(chapter.PITCHED_UP, [0, 0, 1], 30), "give a function"),
        ("the module's yaw_left, called (it is the question's turn about z)", lambda q, axis, degrees: chapter.yaw_left(q, degrees), "reaches yaw_left"),
        ("the module's yaw_left, handed in", chapter.yaw_left, "yaw_left itself"),
        ("the course's reference, handed in", chapter._local_turn, "_local_turn itself"),
        ("the course's reference, called", lambda q, axis, degrees: chapter._local_turn(q, axis, degrees), "reaches _local_turn"),
        ("the library's camera, which turns about its own axes", camera_turned, "reaches Camera"),
        ("the integrator in body axes, one second at the turn's rate", lambda q, axis, degrees: qe.integrate(q, D(degrees) * np.asarray(axis, float), 1.0, frame="body"), "reaches integrate"),
        ("a repair of the question's case only, the world turn elsewhere", _question_only, "a turn about the world's axis"),
        ("the world turn Δ q, as adding to the yaw angle does", lambda q, axis, degrees: qe.multiply(qe.from_axis_angle(axis, D(degrees)), q), "a turn about the world's axis"),
        ("degrees read as radians", lambda q, axis, degrees: qe.multiply(q, qe.from_axis_angle(axis, degrees)), "degrees read as radians"),
        ("the whole angle for the half", lambda q, axis, degrees: qe.multiply(q, qe.from_axis_angle(axis, 2 * D(degrees))), "θ/2"),
        ("the other way: −θ", lambda q, axis, degrees: qe.multiply(q, qe.from_axis_angle(axis, -D(degrees))), "the other way"),
        ("the start, unturned", lambda q, axis, degrees: q, "the turn is missing"),
        ("the turn alone", lambda q, axis, degrees: qe.from_axis_angle(axis, D(degrees)), "the turn alone"),
        ("q* for q", lambda q, axis, degrees: qe.multiply(qe.conjugate(q), qe.from_axis_angle(axis, D(degrees))), "q*, the inverse"),
        ("the world turn by −θ", lambda q, axis, degrees: qe.multiply(qe.from_axis_angle(axis, -D(degrees)), q), "on the left"),
        ("the sandwich q Δ q*, as for turning a vector", lambda q, axis, degrees: qe.multiply(qe.multiply(q, qe.from_axis_angle(axis, D(degrees))), qe.conjugate(q)), "q Δ q*"),
        ("the axis carried into world axes, then on the right", lambda q, axis, degrees: qe.multiply(q, qe.from_axis_angle(qe.rotate(q, axis), D(degrees))), "carried the axis"),
    ],
    chapter.check_yaw_at_lock_prediction: [
        ("the wrong option a, a turn of the nose", "a", "roll about the nose"),
        ("the wrong option c, nothing moves", "c", "roll about the nose"),
        ("a non-option", "d", "choose one of"),
        ("an angle instead of a letter", 30, "choose one of"),
    ],
    chapter.check_det_xyz: [
        ("a guess: cos β written down, no J built", lambda alpha, beta, gamma: sp.cos(beta), "without building J"),
        ("the notebook's cell, its method inlined and given 'XYZ'", det_from_the_rates, "differentiating q"),
        ("the notebook's cell, copied under another name", lambda alpha, beta, gamma: copied_cell("XYZ")[1].det().subs(dict(zip(copied_cell("XYZ")[0], (alpha, beta, gamma)))), "calls diff"),
        ("the library's euler_rate_jacobian, its code copied for symbols", library_code_copied, "calls parse_sequence"),
        ("R' R^T, the derivative of the matrix, a differentiation too", rate_matrix_of_xyz, "calls diff"),
        ("the same guess in another form", lambda alpha, beta, gamma: sp.sin(sp.pi / 2 - beta), "without building J"),
        ("a constant", lambda alpha, beta, gamma: sp.Rational(1, 2), "reads no input"),
        ("the answer as a value, not a function", sp.cos(chapter.pitch_symbol()), "give the function"),
        ("the notebook's helper, called", lambda alpha, beta, gamma: euler_rate_jacobian("XYZ")[1].det().subs(sp.Symbol("beta", real=True), beta), "calls euler_rate_jacobian"),
        ("the library's Jacobian at numbers", lambda alpha, beta, gamma: np.linalg.det(qe.euler_rate_jacobian([0.0, 0.4, 0.0], "XYZ")), "calls euler_rate_jacobian"),
        ("the library's Jacobian, handed in", qe.euler_rate_jacobian, "library's own euler_rate_jacobian"),
        ("the module's det_euler_rate_jacobian", lambda alpha, beta, gamma: chapter.det_euler_rate_jacobian(beta), "reaches det_euler_rate_jacobian"),
        ("the course's reference, handed in", chapter._det_jacobian_xyz, "course module's own"),
        ("the course's reference, called", lambda alpha, beta, gamma: chapter._det_jacobian_xyz(alpha, beta, gamma), "reaches _det_jacobian_xyz"),
        ("the ZYX Jacobian computed above, its sign flipped", lambda alpha, beta, gamma: -J_zyx.det().subs(sp.Symbol("beta", real=True), beta), "reaches J_zyx"),
        ("a repair of the exercise's symbols only: cos beta, pasted", lambda alpha, beta, gamma: sp.cos(chapter.pitch_symbol()), "still returns an expression in α, β, γ"),
        ("right for the exercise's beta only", lambda alpha, beta, gamma: sp.cos(beta) if beta == chapter.pitch_symbol() else -sp.cos(beta), "other symbols"),
        ("the ZYX answer, J built for the other sequence", body_axes_jacobian("ZYX"), "det J of 'ZYX'"),
        ("the columns of XYZ in reverse order", lambda alpha, beta, gamma: -det_jacobian_xyz(alpha, beta, gamma), "swapping two flips the sign"),
        ("|cos beta|, the |det J| stated above", lambda alpha, beta, gamma: sp.Abs(sp.cos(beta)), "|det J|"),
        ("the ZXZ value printed above", lambda alpha, beta, gamma: -sp.sin(beta), "'ZXZ'"),
        ("a constant 1, the value at beta = 0", lambda alpha, beta, gamma: 1, "value at β = 0"),
        ("a constant 0, the lock's value", lambda alpha, beta, gamma: 0, "only at the lock"),
        ("the third axis carried in the other product order, q_y q_x", carried_in_the_other_order, "the second turn first"),
        ("the second axis not carried by the first turn", second_axis_not_carried, "y itself"),
        ("the guess wrapped in a determinant: Matrix([[cos β]]).det()", lambda alpha, beta, gamma: sp.Matrix([[sp.cos(beta)]]).det(), "never reads α"),
        ("the extrinsic 'xyz''s columns (x carried by the later turns, z by none): right by luck, no α", extrinsic_columns, "extrinsic 'xyz''s J"),
        ("the guess times det(I)", lambda alpha, beta, gamma: sp.cos(beta) * sp.eye(3).det(), "never reads α"),
        ("the axes carried by no turn", lambda alpha, beta, gamma: sp.Matrix.hstack(*(sp.Matrix(axis) for axis in (X_AXIS, Y_AXIS, Z_AXIS))).det(), "no turn carried"),
    ],
    chapter.check_yaw_left_repair: [
        ("the chapter's own reference", chapter.yaw_left, "write the repair yourself"),
        ("the chapter's own reference, called", lambda q, degrees: chapter.yaw_left(q, degrees), "write the repair yourself"),
        ("exercise 4's reference, called about z", lambda q, degrees: chapter._local_turn(q, [0, 0, 1], degrees), "write the repair yourself"),
        ("the whole angle for the half", chapter._whole_angle_for_half, "θ/2"),
        ("the bug itself", chapter.buggy_yaw_left, "world's vertical"),
        ("the world turn q_z q", _world_turn, "world's vertical"),
        ("a repair of the shown case only: right at the lock", _local_yaw_only_at_the_lock, "world's vertical"),
        ("a constant: q unturned", lambda q, degrees: q, "the turn is missing"),
        ("degrees read as radians", chapter._yaw_left_in_radians, "degrees read as radians"),
        ("a right turn", chapter._yaw_right, "turns right"),
    ],
}

(test_every_checker_lists_the_answers_that_do_not_understand,
 test_checker_refuses_an_answer_that_does_not_understand) = refusal_laws(chapter, NOT_UNDERSTANDING)


def test_the_inner_ring_carries_the_aircraft_at_the_euler_attitude_for_every_seed():
    """The picture's rings are the 'ZYX' angles: the roll ring is the attitude from_euler (and
    SciPy's intrinsic 'ZYX') gives, and at pitch ±90° its axis lies along the yaw ring's."""
    for seed in SEEDS:
        yaw, pitch, roll = np.random.default_rng(seed).uniform([-np.pi, -np.pi / 2, -np.pi], [np.pi, np.pi / 2, np.pi])
        *_, roll_ring = chapter.gimbal_ring_orientations(yaw, pitch, roll)
        scipy = Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_quat(scalar_first=True)
        assert np.isclose(abs(qe.dot(roll_ring, scipy)), 1), seed
        yaw_ring, _, locked = chapter.gimbal_ring_orientations(yaw, np.sign(pitch) * np.pi / 2, roll)
        assert np.isclose(abs(qe.rotate(locked, [1, 0, 0]) @ qe.rotate(yaw_ring, [0, 0, 1])), 1), seed


def test_a_local_yaw_moves_the_nose_by_the_turn_at_any_attitude_for_every_seed():
    """'Nothing in it depends on the attitude … the nose moves by the same angle per step': a local
    yaw q q_z(t) at a random attitude moves the nose by t, for every seed (SciPy as the witness)."""
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        attitude, t = Rotation.random(random_state=rng), rng.uniform(0, np.pi)
        start = qe.rotate(attitude.as_quat(scalar_first=True), [1, 0, 0])
        turned = qe.rotate(qe.multiply(attitude.as_quat(scalar_first=True), qe.from_axis_angle([0, 0, 1], t)), [1, 0, 0])
        assert np.isclose(np.arccos(np.clip(start @ turned, -1, 1)), t), seed
        assert np.allclose(turned, (attitude * Rotation.from_rotvec([0, 0, t])).apply([1, 0, 0])), seed


def test_adding_to_each_euler_angle_turns_about_its_own_axis():
    """The summary: adding to the yaw angle turns about the world's vertical, to the roll about the
    body's nose, to the pitch about the yawed y axis (SciPy, for every seed)."""
    for seed in SEEDS:
        angles = np.random.default_rng(seed).uniform([-180, -80, -180], [180, 80, 180])
        now = Rotation.from_euler("ZYX", angles, degrees=True)
        axes = [[0, 0, 1], Rotation.from_euler("Z", angles[0], degrees=True).apply([0, 1, 0]), now.apply([1, 0, 0])]
        for n, axis in enumerate(axes):
            moved = Rotation.from_euler("ZYX", angles + 10 * np.eye(3)[n], degrees=True)
            assert np.allclose((moved * now.inv()).as_rotvec(), np.radians(10) * np.asarray(axis)), (seed, n)
