"""Chapter 7, conventions fingerprinted: the table of choices, real libraries wrapped as black
boxes, what their documentation says, eight mystery boxes, the grader, the "which convention
is this?" demo and the exercises' checkers, in the order the chapter uses them.

The probes and ``fingerprint`` live in the library (``quatedu.conventions``); this module only
wraps libraries, hides choices and grades.
"""

import operator
import re
from collections.abc import Mapping

import numpy as np
import sympy as sp
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from scipy.spatial.transform import Rotation

from .. import algebra, euler, rotation
from .. import conventions as cv
from ..camera import Camera
from ..quaternion import Quaternion
from .demo import Demo, moves, panels
from .exercise import calls, check_choice, check_expression, check_function, say
from .kit import AIRCRAFT_FACE_COLOURS, aircraft_triangles, bare_3d, presenter_mode  # noqa: F401  (re-exported for the presenter page)
from .source_tutorial import TutorialQuaternion, tutorial_box  # noqa: F401  (the chapter shows the class)

# --- the choices, in one table ---------------------------------------------------------------

#: Each cell of a fingerprint: the question its probe answers. The answers are ``cv.VOCABULARY``.
CHOICES = {
    "storage": "where the scalar w sits among the four numbers the library takes",
    "constructor": "the order its four-number constructor takes them in, which may not be the storage order (Eigen)",
    "product": "the product of quaternions: ij = k (Hamilton) or ij = −k (JPL)",
    "rotations": "active (the vector turns) or passive (the frame turns; the same vector's new coordinates)",
    "composition": "in the library's a * b, which rotation acts first",
    "matrix": "v′ = A v (column vectors) or v′ᵀ = vᵀ Aᵀ (row vectors); a flat list read row by row or column by column",
    "vector lengths": "whether apply keeps a vector's length, or silently normalises",
    "non-unit q": "what apply makes of a quaternion that is not a unit: normalised, scaled, or a formula that assumes |q| = 1",
    "handedness": "whether the forward the library names is right × up (left-handed) or its opposite (right-handed)",
    "euler units": "radians or degrees",
    "euler xyz": "what a lowercase name such as 'xyz' means: fixed axes (extrinsic) or moving ones (intrinsic)",
    "euler XYZ": "what an uppercase name means",
    "euler angles": "which angle of the call turns about which axis of the name",
    "gimbal lock": "what to_euler answers where only the sum or difference of two angles is defined",
}


def _markdown(headers, rows):
    from IPython.display import Markdown

    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(str(value).replace("|", "\\|") for value in row) + " |" for row in rows]
    return Markdown("\n".join(lines))


def show_choices():
    """The table of choices: each cell, the question its probe answers, and the possible answers."""
    return _markdown(
        ["cell", "the choice", "answers", "the probe, and how it decides"],
        [(f"`{cell}`", question, "; ".join(f"`{a}`" for a in cv.VOCABULARY[cell]),
          f"`{cv.PROBES[cell].__name__}`: {_plain(cv.PROBES[cell].__doc__.splitlines()[0])}")
         for cell, question in CHOICES.items()],
    )


def _plain(text):
    """Text shown as words in a markdown table, not as markup."""
    return re.sub(r"([*$_\\])", r"\\\1", text.replace("`", ""))


def show_fingerprints(fingerprints):
    """Several fingerprints side by side: ``{library name: Fingerprint}`` as one table."""
    names = list(fingerprints)
    return _markdown(["cell", *names], [(f"`{cell}`", *(fingerprints[n][cell] for n in names)) for cell in cv.PROBES])


# --- real libraries as black boxes -------------------------------------------------------------


def scipy_box():
    """SciPy's ``Rotation``: from_quat as it is called by default (scalar last)."""
    return cv.BlackBox(
        "SciPy Rotation",
        from_array=Rotation.from_quat,
        to_matrix=Rotation.as_matrix,
        apply=Rotation.apply,
        compose=operator.mul,
        from_euler=lambda angles, seq: Rotation.from_euler(seq, angles),
        to_euler=Rotation.as_euler,
    )


def camera_directions():
    """quatedu's named directions: its camera's right, up and forward (it looks down −z, as OpenGL)."""
    camera = Camera()
    return camera.right, camera.up, camera.forward


def quatedu_box():
    """quatedu itself: arrays (w, x, y, z) are its rotations; ``Quaternion(w, x, y, z)`` its constructor."""
    return cv.BlackBox("quatedu", from_array=np.asarray, to_matrix=rotation.to_matrix, apply=rotation.rotate,
                       compose=algebra.multiply, from_euler=euler.from_euler, to_euler=euler.to_euler,
                       multiply_arrays=algebra.multiply, construct=Quaternion, directions=camera_directions)


def _exact(angle):
    return sp.nsimplify(angle, [sp.pi])  # exact angles, so that sympy sees an exact gimbal lock


def _sympy_product(p, q):
    pq = sp.Quaternion(*p) * sp.Quaternion(*q)
    return pq.a, pq.b, pq.c, pq.d


def sympy_box():
    """sympy's ``Quaternion(a, b, c, d)`` = a + bi + cj + dk, with exact Euler angles."""
    return cv.BlackBox(
        "sympy Quaternion",
        from_array=lambda numbers: sp.Quaternion(*numbers),
        to_matrix=lambda q: q.to_rotation_matrix(),
        apply=lambda q, v: sp.Quaternion.rotate_point(tuple(v), q.evalf()),  # floats: the same turn, faster
        compose=operator.mul,
        from_euler=lambda angles, seq: sp.Quaternion.from_euler([_exact(a) for a in angles], seq),
        to_euler=lambda q, seq: q.to_euler(seq),
        multiply_arrays=_sympy_product,
        construct=sp.Quaternion,
    )


def optional_boxes():
    """Boxes for numpy-quaternion, pytransform3d and transforms3d, where installed: ``{name: box or None}``."""
    import importlib

    def load(name):
        try:
            return importlib.import_module(name)
        except ImportError:
            return None

    boxes = {}
    quaternion = load("quaternion")
    boxes["numpy-quaternion"] = quaternion and cv.BlackBox(
        "numpy-quaternion", from_array=quaternion.from_float_array, to_matrix=quaternion.as_rotation_matrix,
        apply=quaternion.rotate_vectors, compose=operator.mul,
        from_euler=lambda angles, seq: quaternion.from_euler_angles(angles),  # one fixed sequence
        multiply_arrays=lambda p, q: quaternion.as_float_array(quaternion.from_float_array(p) * quaternion.from_float_array(q)),
    )
    pr = load("pytransform3d.rotations")
    boxes["pytransform3d"] = pr and cv.BlackBox(
        "pytransform3d", from_array=np.asarray, to_matrix=pr.matrix_from_quaternion, apply=pr.q_prod_vector,
        compose=pr.concatenate_quaternions, multiply_arrays=pr.concatenate_quaternions,
        from_euler=lambda angles, seq: pr.quaternion_from_euler(angles, *("xyz".index(a) for a in seq.lower()), seq.islower()),
    )
    quaternions, t3d_euler = load("transforms3d.quaternions"), load("transforms3d.euler")
    boxes["transforms3d"] = quaternions and t3d_euler and cv.BlackBox(
        "transforms3d", from_array=np.asarray, to_matrix=quaternions.quat2mat,
        apply=lambda q, v: quaternions.rotate_vector(v, q), compose=quaternions.qmult, multiply_arrays=quaternions.qmult,
        from_euler=lambda angles, seq: t3d_euler.euler2quat(*angles, axes=("s" if seq.islower() else "r") + seq.lower()),
    )
    return boxes


# --- libraries that cannot run here, simulated as their source and documentation describe them ----

#: The choices of three.js (its src/math/Quaternion.js, Euler.js, Vector3.js and Matrix4.js; the
#: warning is in recent releases, older ones leave the quaternion as it was without a word):
#: Quaternion(x, y, z, w); multiplyQuaternions is Hamilton's product; Euler(x, y, z, order) with the
#: six uppercase orders, intrinsic, the angles by axis; an unknown order gets a console warning and
#: the quaternion left as it was (a new one: the identity); applyQuaternion turns the vector
#: (active) by a formula that assumes |q| = 1; Matrix4.elements is column-major; at gimbal lock
#: setFromRotationMatrix sets the angle of the order's third turn to 0 (z for 'XYZ', x for 'ZYX'),
#: silently; its camera looks down −z. One difference is left: three.js calls a turn locked when
#: the matrix entry it takes the middle angle's sine from is 0.9999999 or more in size (within about
#: 4.5e-4 rad of the lock), quatedu, and so this box, only within 1e-7 rad; the fingerprint reads
#: the exact lock, where the two agree.
THREEJS = {"storage": "scalar last", "matrix": "flat column-major", "non_unit_q": "assumes unit",
           "euler_names": "intrinsic", "euler_angles": cv.BY_AXIS, "euler_known": "Tait-Bryan, uppercase",
           "euler_unknown": cv.WARNS_IDENTITY, "gimbal_lock": "silent"}
#: Eigen's Quaternion (Eigen/src/Geometry/Quaternion.h): the constructor Quaternion(w, x, y, z),
#: stored and coeffs() (x, y, z, w); operator* Hamilton's product; q * v (_transformVector) turns the
#: vector (active) and, with toRotationMatrix (column vectors), assumes a unit q ("undefined
#: behavior if the quaternion is not normalized"). Eigen names no right, up or forward, and its
#: Euler functions (eulerAngles) are not simulated: the box leaves both out.
EIGEN = {"storage": "scalar last", "constructor": "scalar first", "non_unit_q": "assumes unit"}
#: What Unity's documentation says: Quaternion(x, y, z, w); "Unity uses a left-handed coordinate
#: system" (the manual's "Rotation and orientation in Unity"), x right, y up, z forward
#: (Vector3.forward is "Shorthand for writing Vector3(0, 0, 1)"); Quaternion.Euler(x, y, z) takes
#: degrees and "rotates z degrees around the z axis, x degrees around the x axis, and y degrees
#: around the y axis; applied in that order", about fixed axes: Unity.Mathematics' RotationOrder.Default
#: is "Unity default rotation order. Extrinsic Rotation around the z axis, then around the x axis
#: and finally around the y axis". Its Quaternion.cs (UnityCsReference): the indexer [0]…[3] is x,
#: y, z, w; Hamilton's product; Quaternion * Vector3 turns the point by the matrix formula for a
#: unit q; Matrix4x4.Rotate is that matrix, read m[row, column] and multiplying column vectors.
#: Its to_euler (eulerAngles) is left out: the C# source only wraps the angles into [0°, 360°)
#: around a native Internal_ToEulerRad, so what it answers at gimbal lock is not in the source.
UNITY = {"storage": "scalar last", "handedness": "left-handed", "non_unit_q": "assumes unit",
         "euler_units": "degrees", "euler_sequence": "zxy", "euler_angles": cv.BY_AXIS}
#: A library that normalises its answer silently: |apply(identity, 2eₓ)| = 1.
NORMALISING = {"vector_lengths": "normalised"}
SIMULATED = {"three.js-like": THREEJS, "Eigen-like": EIGEN, "Unity-like": UNITY, "silently normalising": NORMALISING}


def simulated_boxes():
    """``{name: (box, hidden truth)}`` for the libraries of ``SIMULATED``."""
    import dataclasses

    boxes = {}
    for name, choices in SIMULATED.items():
        box, truth = cv.simulated_library(name, **choices), cv.hidden_truth(**choices)
        if name == "Unity-like":  # eulerAngles' lock is computed in native code: no to_euler, no gimbal-lock cell
            box, truth = dataclasses.replace(box, to_euler=None), cv.Fingerprint(truth | {"gimbal lock": cv.NOT_OFFERED})
        if name == "Eigen-like":  # what Eigen does not name, or the box does not simulate, is left out
            box = dataclasses.replace(box, directions=None, from_euler=None, to_euler=None)
            euler_cells = ("euler units", "euler xyz", "euler XYZ", "euler angles", "gimbal lock")
            truth = cv.Fingerprint(truth | {"handedness": cv.NO_DIRECTIONS} | dict.fromkeys(euler_cells, cv.NOT_OFFERED))
        boxes[name] = (box, truth)
    return boxes


# --- what each library's documentation says --------------------------------------------------

#: For the installed libraries, each documented cell: (value, the documented object, a phrase of
#: its docstring that says so). The chapter checks the phrase in the installed docstring and the
#: value against the fingerprint.
DOCUMENTED = {
    "SciPy Rotation": {
        "storage": ("scalar last", Rotation.from_quat, "By default, it is False and the scalar-last order is assumed."),
        "non-unit q": ("normalised", Rotation.from_quat, "Each quaternion will be normalized to unit norm."),
        "rotations": ("active", Rotation.from_quat, "quaternion representing an active rotation"),
        "composition": ("b first", Rotation.__mul__, "the composition of 'q followed by p' is equivalent to `p * q`"),
        "matrix": ("column vectors", Rotation.apply, "this application is the same as ``self.as_matrix() @ vectors``"),
        "euler units": ("radians", Rotation.from_euler, "Euler angles specified in radians (`degrees` is False)"),
        "euler xyz": ("extrinsic", Rotation.from_euler, "or {'x', 'y', 'z'} for extrinsic rotations"),
        "euler XYZ": ("intrinsic", Rotation.from_euler, "belonging to the set {'X', 'Y', 'Z'} for intrinsic rotations"),
        "euler angles": ("as named", Rotation.from_euler, "Each character in `seq` defines one axis around which `angles` turns."),
        "gimbal lock": ("warns, third angle 0", Rotation.as_euler, "a warning is raised (unless the ``suppress_warnings`` option is used), and the third angle is set to zero"),
    },
    "sympy Quaternion": {
        "storage": ("scalar first", sp.Quaternion, "``Quaternion(a, b, c, d)`` as in $q = a + bi + cj + dk$"),
        "constructor": ("scalar first", sp.Quaternion, "``Quaternion(a, b, c, d)`` as in $q = a + bi + cj + dk$"),
        "product": ("Hamilton", sp.Quaternion.mul, "(-60) + 12*i + 30*j + 24*k"),  # (1+2i+3j+4k)(5+6i+7j+8k), Hamilton's
        "rotations": ("active", sp.Quaternion.rotate_point, "Returns the coordinates of the point pin (a 3 tuple) after rotation."),
        "matrix": ("column vectors", sp.Quaternion.to_rotation_matrix, "[cos(x), -sin(x), 0], [sin(x), cos(x), 0]"),
        "euler units": ("radians", sp.Quaternion.from_euler, "The Euler angles (in radians)."),
        "euler xyz": ("extrinsic", sp.Quaternion.from_euler, "For extrinsic rotations, seq must be all lowercase"),
        "euler XYZ": ("intrinsic", sp.Quaternion.from_euler, "For intrinsic rotations, seq must be all uppercase"),
        "gimbal lock": ("third angle 0", sp.Quaternion.to_euler, "For degenerate cases (gymbal lock cases), the third angle is set to zero."),
    },
}
#: What sympy's docstring example computes, (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k): Hamilton's product.
SYMPY_EXAMPLE = ([1, 2, 3, 4], [5, 6, 7, 8], [-60, 12, 30, 24])


def docstring(documented):
    """The installed docstring of ``documented``, its white space and line breaks made single spaces."""
    return " ".join((documented.__doc__ or "").split())


def documentation_rows(library, found):
    """Rows (cell, fingerprint, documentation, where) for the cells the library documents."""
    rows = []
    for cell, (value, documented, phrase) in DOCUMENTED[library].items():
        where = getattr(documented, "__qualname__", str(documented))
        rows.append((f"`{cell}`", found[cell], value, f"`{where}`: “{_plain(phrase)}”"))
    return rows


def show_documentation(library, found):
    return _markdown(["cell", "fingerprint", "documented", "where the installed docstring says so"],
                     documentation_rows(library, found))


# --- mystery boxes and the grader ------------------------------------------------------------

#: The choices behind ``mystery_boxes``, by label (the labels give the answers away: the boxes
#: are named "box 1" … "box 8").
MYSTERIES = {
    "JPL and scalar-last": {"storage": "scalar last", "product": "JPL", "rotations": "passive"},
    "passive rotations": {"rotations": "passive", "gimbal_lock": "raises"},
    "row vectors": {"matrix": "row vectors"},
    "extrinsic Euler in degrees": {"euler_names": "extrinsic", "euler_units": "degrees", "gimbal_lock": "silent"},
    "scalar-last Hamilton like SciPy": {"storage": "scalar last"},
    "column-major flat matrix like OpenGL": {"matrix": "flat column-major"},
    "intrinsic ZYX with (roll, pitch, yaw) argument order": {"euler_sequence": "ZYX", "euler_angles": "reversed"},
    "everything quatedu": {},
}
BOX_NAMES = tuple(f"box {n}" for n in range(1, len(MYSTERIES) + 1))


def mystery_boxes():
    """Eight ready-made mystery boxes: ``{label: (box, hidden truth)}``; each box is named "box N"."""
    return {
        label: (cv.simulated_library(name, **choices), cv.hidden_truth(**choices))
        for name, (label, choices) in zip(BOX_NAMES, MYSTERIES.items())
    }


def mystery_box(name):
    """The mystery box called ``name`` ("box 1" … "box 8"), without its label or its truth."""
    if name not in BOX_NAMES:
        raise ValueError(f"there is no mystery box {name!r}: the boxes are {', '.join(BOX_NAMES)}")
    return cv.simulated_library(name, **MYSTERIES[list(MYSTERIES)[BOX_NAMES.index(name)]])


_FIXED = re.compile(r"fixed:\s*'?([xyz]{3})'?\s*of\s*\(\s*a([123])\s*,\s*a([123])\s*,\s*a([123])\s*\)", re.IGNORECASE)


def _canonical(value):
    """A cell's answer in one spelling: case and spaces aside, a fixed sequence written extrinsic."""
    text = " ".join(str(value).split())
    if cv.is_undecided(text.lower()):
        return cv.CANNOT_TELL  # the reason is the probe's to give; the word is the answer
    fixed = _FIXED.fullmatch(text)
    if fixed and len(set(fixed.groups()[1:])) == 3:
        name, order = fixed.group(1), tuple(int(k) - 1 for k in fixed.groups()[1:])
        if not name.islower():  # intrinsic ABC of (ai, aj, ak) is extrinsic cba of (ak, aj, ai)
            name, order = name.lower()[::-1], order[::-1]
        return f"fixed: '{name}' of ({', '.join(f'a{k + 1}' for k in order)})"
    return text.lower()


def grade(table, hidden_truth):
    """Compare a learner's filled table with the hidden truth, cell by cell; say what to probe.

    ``table`` is a dict ``{cell: answer}`` (cells still ``...`` are not graded). Each wrong
    cell gets one line naming the probe that would have told, with its reasoning. Case and
    spacing do not matter, and a fixed Euler sequence may be written intrinsic or extrinsic.
    Returns True when every cell is right, False when one is wrong, None when none is filled
    or some are still to fill.

    >>> box, truth = mystery_boxes()["row vectors"]
    >>> grade({"storage": "scalar first", "matrix": "column vectors"}, truth)
    ❌ matrix: not 'column vectors'. probe_matrix(box) would have told you: Column or row vectors, and a flat list's layout: compare to_matrix with apply.
    False
    """
    if not isinstance(hidden_truth, Mapping) or set(hidden_truth) != set(cv.PROBES):
        raise ValueError(f"hidden_truth must be a fingerprint with the cells {', '.join(cv.PROBES)}")
    if not isinstance(table, Mapping):
        print(f"❌ the table should be a dict {{cell: answer}} with the cells {', '.join(cv.PROBES)}")
        return False
    right = True
    for cell in table:
        if cell not in cv.PROBES:
            print(f"❌ there is no cell {cell!r}: the cells are {', '.join(cv.PROBES)}.")
            right = False
    filled = {cell: table[cell] for cell in cv.PROBES if table.get(cell, ...) is not ...}
    for cell, answer in filled.items():
        if _canonical(answer) == _canonical(hidden_truth[cell]):
            continue
        probe = cv.PROBES[cell]
        known = (*cv.VOCABULARY[cell], cv.NOT_OFFERED, cv.INCONSISTENT, cv.CANNOT_TELL)
        in_vocabulary = cell == "euler angles" or _canonical(answer) in map(_canonical, known)
        words = "" if in_vocabulary else f" (the answers here are: {', '.join(known)})"
        print(f"❌ {cell}: not {answer!r}{words}. {probe.__name__}(box) would have told you: "
              f"{probe.__doc__.splitlines()[0]}")
        right = False
    if not right:
        return False
    if not filled:
        return None
    missing = [cell for cell in cv.PROBES if cell not in filled]
    if missing:
        print(f"✅ the {len(filled)} cells you filled are right; still to fill: {', '.join(missing)}.")
        return None
    print(f"✅ all {len(cv.PROBES)} cells right.")
    return True


# --- try it: which convention is this? ---------------------------------------------------------

_HALF = np.sqrt(0.5)
#: What the demo asks a box to do: a label, and the call as a function of the box.
EXPERIMENTS = {
    "from_array([cos 45°, 0, 0, sin 45°])": lambda box: box.from_array([_HALF, 0.0, 0.0, _HALF]),
    "from_euler([π/2, π/2, 0], 'XYZ')": lambda box: box.from_euler(np.array([np.pi / 2, np.pi / 2, 0.0]), "XYZ"),
    "from_euler([π/2, π/2, 0], 'xyz')": lambda box: box.from_euler(np.array([np.pi / 2, np.pi / 2, 0.0]), "xyz"),
    "compose(from_array(x quarter), from_array(y quarter))": lambda box: box.compose(
        box.from_array([_HALF, _HALF, 0.0, 0.0]), box.from_array([_HALF, 0.0, _HALF, 0.0])),
}
#: What the demo does with the rotation: turn with apply, or multiply by to_matrix's matrix.
READINGS = ("apply(rotation, v)", "to_matrix(rotation) @ v")


def _turned_by(box, experiment, reading):
    """The function v ↦ the box's answer, or None where the box refuses."""
    try:
        made = EXPERIMENTS[experiment](box)
        if reading == READINGS[0]:
            return lambda v: np.asarray(box.apply(made, v), dtype=float)
        given = np.asarray(box.to_matrix(made), dtype=float)
        size = 4 if given.size == 16 else 3
        matrix = given.reshape(size, size)[:3, :3]  # a flat list read row by row, as numpy would
        return lambda v: matrix @ np.asarray(v, dtype=float)
    except Exception:  # noqa: BLE001 (a box refuses in its own way)
        return None


#: The legend's first entry: the red line of each panel.
E_X_LINE = dict(color="tab:red", lw=3, label="where $e_x$ goes (×1.4)")
#: The aircraft's faces, named in the legend: the left wing shows where e_y goes, the fin where e_z goes.
AIRCRAFT_FACES = ("left wing (towards $+y$ unturned)", "right wing", "fin (up, $+z$, unturned)")


def _draw_world_axes(ax):
    """The world's x, y and z as dotted grey lines, named; returns what it drew. Their zorder,
    2.01, is just above the red line's 2: drawn first, they still go over it where they meet."""
    drawn = []
    for axis, name in zip(np.eye(3), "xyz"):
        drawn.extend(ax.plot(*np.transpose([[0, 0, 0], 1.05 * axis]), color="0.6", lw=1, ls=":", zorder=2.01))
        drawn.append(ax.text(*(1.12 * axis), name, color="0.4"))
    return drawn


def _coordinate(c):
    """A coordinate as a title shows it: 0, +1, −0.71 (two decimals at most, no "-0.00")."""
    rounded = round(float(c), 2) + 0.0
    return "0" if rounded == 0 else f"{rounded:+.2f}".rstrip("0").rstrip(".").replace("-", "−")


def _turned_into(ax):
    """The aircraft, where e_x goes and "the box refuses" in ``ax`` (with its world axes); returns
    ``show(turn, title)``, which turns them by ``turn`` (v ↦ the turned v) or, where ``turn`` is
    None, shows only that the box refuses. All of it moves (what a refusing box shows is hidden)."""
    world = _draw_world_axes(ax)
    aircraft = Poly3DCollection(aircraft_triangles(), facecolors=AIRCRAFT_FACE_COLOURS, edgecolor="k", lw=0.5)
    ax.add_collection3d(aircraft)
    e_x = ax.plot([], [], [], **E_X_LINE)[0]
    refuses = ax.text2D(0.5, 0.5, "the box refuses", transform=ax.transAxes, ha="center", fontsize=14)
    title = ax.set_title("")
    moves(*world, aircraft, e_x, refuses, title)

    def show(turn, name):
        for artist in (*world, aircraft, e_x):
            artist.set_visible(turn is not None)
        refuses.set_visible(turn is None)
        if turn is None:
            title.set_text(name)
            return
        aircraft.set_verts(np.array([[turn(vertex) for vertex in triangle] for triangle in aircraft_triangles()]))
        e_x.set_data_3d(*np.transpose([[0, 0, 0], 1.4 * turn([1.0, 0.0, 0.0])]))
        e_x_image, e_y_image = (", ".join(map(_coordinate, turn(e))) for e in ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]))
        title.set_text(f"{name}: eₓ → ({e_x_image})\ne_y → ({e_y_image})")  # (plain text: no mathtext to parse anew)

    return show


def draw_which_convention(box_name, experiment, reading, figure=None):
    """The aircraft as a mystery box turns it (left) and as quatedu turns it (right), for one call.

    ``experiment`` names the call (``EXPERIMENTS``); ``reading`` says whether the box's own
    ``apply`` turns the aircraft or its ``to_matrix`` multiplies column vectors. The red line
    is where e_x goes; the dotted grey lines are the world axes.
    """
    return which_convention_picture(figure)(box_name, experiment, reading)


def which_convention_picture(figure=None):
    """``draw_which_convention``'s two 3-D axes, their world axes and the legend, drawn once;
    returns ``show(box_name, experiment, reading)``, which turns the aircraft in each panel
    (or says the box refuses) and returns the figure."""
    fig, axes = panels(figure, (9, 4.6), "3d", "3d")
    fig.subplots_adjust(top=0.8, bottom=0.2)  # room for two-line titles under the call, and the legend
    turned = []
    for ax in axes:
        bare_3d(ax, "")
        turned.append(_turned_into(ax))
        ax.view_init(elev=22, azim=-58)
    for legend in list(fig.legends):  # a figure drawn into before keeps its last legend
        legend.remove()
    faces = [Patch(facecolor=colour, edgecolor="k", lw=0.5, label=label) for colour, label in zip(AIRCRAFT_FACE_COLOURS, AIRCRAFT_FACES)]
    fig.legend(handles=[Line2D([], [], **E_X_LINE), *faces], loc="lower center", ncols=2, fontsize=10)
    heading = moves(fig.suptitle("", fontsize=12))

    def show(box_name, experiment, reading):
        for show_turn, box, name in zip(turned, (mystery_box(box_name), quatedu_box()), (box_name, "quatedu")):
            show_turn(_turned_by(box, experiment, reading), name)
        heading.set_text(f"{experiment}, then {reading}")
        return fig

    return show


def _which_controls():
    import ipywidgets

    return {
        "box_name": ipywidgets.Dropdown(options=BOX_NAMES, value="box 1", description="box"),
        "experiment": ipywidgets.Dropdown(options=list(EXPERIMENTS), value=list(EXPERIMENTS)[0], description="call",
                                          layout=ipywidgets.Layout(width="34em")),
        "reading": ipywidgets.Dropdown(options=READINGS, value=READINGS[0], description="then"),
    }


# --- exercises ---------------------------------------------------------------------------------


def check_scipy_reading(answer):
    """Predict: which rotation is SciPy's ``Rotation.from_quat([1, 0, 0, 0])``?"""
    return check_choice(
        answer, "b",
        {"a": "the identity", "b": "a half turn about x", "c": "a quarter turn about x", "d": "nothing: SciPy refuses it"},
        "SciPy reads the four numbers as (x, y, z, w): w = cos(θ/2) = 0 and the axis is x, so θ = 180°. "
        "For quatedu's identity (1, 0, 0, 0), SciPy needs scalar_first=True (scalar last, it is [0, 0, 0, 1]).",
    )


#: The cells exercise 2's ``my_table(box)`` fills: those the chapter's rules decide without an Euler search.
TABLE_CELLS = ("storage", "product", "rotations", "composition", "matrix")

#: What exercise 2's function may not read: the probes and ``fingerprint`` it is asked to write,
#: and what holds the answers (the hidden truths, the boxes by name, the grader).
_TABLE_FORBIDDEN = ("fingerprint", "hidden_truth", "PROBES", *(probe.__name__ for probe in cv.PROBES.values()))
_TABLE_FORBIDDEN_HERE = ("mystery_box", "mystery_boxes", "grade", "MYSTERIES", "_table_boxes")
#: What reads a function's insides instead of calling it: a simulated box keeps its hidden choices
#: in its functions' closure, and a table read from there is read, not measured.
_INSIDES = ("__closure__", "cell_contents", "__code__", "__globals__", "__defaults__", "__kwdefaults__",
            "co_consts", "co_freevars", "getclosurevars", "getsource")


def _table_boxes():
    """The boxes exercise 2 is graded on, each ``(what the message calls it, box, hidden truth)``:
    the eight mystery boxes and four more libraries, all renamed, so that no name gives a truth away."""
    import dataclasses

    more = [
        ("a JPL library that turns actively, with row vectors", {"product": "JPL", "matrix": "row vectors"}),
        ("a scalar-first JPL library that turns passively, flat column-major",
         {"product": "JPL", "rotations": "passive", "matrix": "flat column-major"}),
        ("a scalar-last passive Hamilton library, flat row-major",
         {"storage": "scalar last", "rotations": "passive", "matrix": "flat row-major"}),
    ]
    boxes = [(f"mystery {name}", dataclasses.replace(cv.simulated_library(name, **choices), name="a library"), cv.hidden_truth(**choices))
             for name, choices in zip(BOX_NAMES, MYSTERIES.values())]
    boxes += [(what, cv.simulated_library("a library", **choices), cv.hidden_truth(**choices)) for what, choices in more]
    tutorial = dataclasses.replace(tutorial_box(), name="a library")  # its five cells are these, whatever its Euler angles
    return [*boxes, ("the C++ tutorial's class", tutorial, cv.hidden_truth(storage="scalar last", matrix="flat row-major"))]


def _table_forbidden():
    import sys

    here = sys.modules[__name__]
    return {name: getattr(cv, name) for name in _TABLE_FORBIDDEN} | {name: getattr(here, name) for name in _TABLE_FORBIDDEN_HERE}


#: The other answer of a cell, for a test read the wrong way round.
_PARTNERS = {"Hamilton": "JPL", "JPL": "Hamilton", "active": "passive", "passive": "active", "b first": "a first",
             "a first": "b first", "column vectors": "row vectors", "row vectors": "column vectors",
             "flat row-major": "flat column-major", "flat column-major": "flat row-major"}


def _wrong_cell(cell, graded):
    """One message for the first wrong cell, naming the slip where the pattern of wrong boxes shows it.

    ``graded`` is ``[(what, table, truth)]`` for every box; returns None when the cell is right on all.
    """
    wrong = [(what, table, truth) for what, table, truth in graded if _canonical(table[cell]) != _canonical(truth[cell])]
    if not wrong:
        return None
    what, table, truth = wrong[0]
    probe = cv.PROBES[cell]
    told = f"{probe.__name__}(box) would have told you: {probe.__doc__.splitlines()[0]}"
    head = f"on {what}, {cell}: not {table[cell]!r}."
    if len(wrong) == len(graded) and all(_canonical(t[cell]) == _canonical(_PARTNERS.get(truth[cell], "")) for _, t, truth in wrong):
        return (f"{head} On every box your {cell} is the other answer: your test tells the choices apart, "
                f"but gives each the other's name (or compares the wrong way round: a transposed matrix, the other order). {told}")
    last = [what for what, _, truth in graded if truth["storage"] == "scalar last"]
    if cell != "storage" and all(truth["storage"] == "scalar last" for _, _, truth in wrong):
        return (f"{head} Your {cell} is wrong only on boxes that keep the scalar last ({len(wrong)} of the {len(last)}): "
                f"the quaternions your test builds must be written in the box's own order, as my_probe_rotations does. {told}")
    return f"{head} {told}"


def check_mystery_table(function):
    """Exercise 2: the learner's ``my_table(box)``, a dict of the ``TABLE_CELLS`` of any box,
    run on every box of ``_table_boxes``. Its code is read first: a function that reads quatedu's
    probes, ``fingerprint`` or the truths (``_TABLE_FORBIDDEN``, directly, by an alias or in a
    function of its own), or a function's insides (``_INSIDES``: a simulated box's closure holds
    its choices), is refused without being run."""
    if function is Ellipsis:
        return None
    if isinstance(function, Mapping):
        return say(False, "give the function my_table(box), not a table: it is run on several boxes, each with its own answers.")
    if not callable(function):
        return say(False, f"give a function my_table(box) that returns a dict {{cell: answer}}; got {function!r}")
    forbidden = _table_forbidden()
    given = next((name for name, thing in forbidden.items() if thing is function), None)
    if given is not None:  # the library's own function, passed as it is
        return say(False, f"that is the library's {given}: the table must come from your own probes, "
                          "which are what this exercise asks you to write.")
    used = min(calls(function, forbidden), default=None)  # read, never run: aliases, "probe_" + cell, own helpers
    if used is not None:
        return say(False, f"my_table reads {used}: the table must come from your own probes, "
                          "which are what this exercise asks you to write.")
    insides = min(calls(function, _INSIDES), default=None)
    if insides is not None:
        return say(False, f"my_table reads the box's insides ({insides}): a real library's code is not at hand, "
                          "and what a box keeps inside is not what it does. Call its operations (from_array, apply, "
                          "compose, multiply_arrays, to_matrix) and read the table from their answers.")
    tables = []
    for what, box, truth in _table_boxes():
        try:
            table = function(box)
        except Exception as error:  # noqa: BLE001 (the learner's code: report, do not crash)
            return say(False, f"on {what}: my_table raised {type(error).__name__}: {error}")
        tables.append((what, table, truth))
    if all(table is None for _, table, _ in tables):
        return None
    for what, table, _ in tables:
        if not isinstance(table, Mapping):
            return say(False, f"on {what}: my_table should return a dict {{cell: answer}}; got {table!r}")
        missing = [cell for cell in TABLE_CELLS if table.get(cell, ...) is ...]
        if missing:
            return say(False, f"on {what}: my_table leaves out {', '.join(missing)}; fill each of {', '.join(TABLE_CELLS)}.")
    for cell in TABLE_CELLS:
        message = _wrong_cell(cell, tables)
        if message is not None:
            return say(False, message)
    return say(True, f"right: my_table reads all {len(TABLE_CELLS)} cells of every box ({len(tables)} libraries) from what each box does.")


def buggy_turn_with_scipy(q, v):
    """Turn v by quatedu's quaternion q = (w, x, y, z), with SciPy: the classic mistake."""
    return Rotation.from_quat(q).apply(v)


def _reversed_turn_with_scipy(q, v):
    return Rotation.from_quat(np.asarray(q)[::-1]).apply(v)


def _inverse_turn_with_scipy(q, v):
    return Rotation.from_quat(q, scalar_first=True).apply(v, inverse=True)


#: Cases that expose the bug: quatedu's identity read scalar last is a half turn about x.
SCIPY_CASES = [
    ("the identity (1, 0, 0, 0) on e_y", ([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0])),
    ("the quarter turn about x on e_y", ([_HALF, _HALF, 0.0, 0.0], [0.0, 1.0, 0.0])),
    ("a turn about (2, 3, 4) on (0.3, −1, 2)", (np.array([1.0, 2.0, 3.0, 4.0]) / np.sqrt(30), [0.3, -1.0, 2.0])),
]


def _no_turn(q, v):
    return np.asarray(v, dtype=float)


def _rolled_the_wrong_way(q, v):
    return Rotation.from_quat(np.roll(q, 1)).apply(v)


#: What exercise 3's function may not read: quatedu's own turns (the exercise is about SciPy's reading).
_QUATEDU_TURNS = ("rotate", "to_matrix", "to_matrix_assuming_unit", "multiply", "Quaternion")
#: Other turns that are not SciPy's, read by name: quatedu's boxes (a simulated library, this module's quatedu
#: and sympy boxes), its Eigen-style AngleAxis and Transform, its dual quaternions, sympy's rotate_point and the
#: tutorial's class, each of which turns v for the learner without SciPy reading q at all.
_OTHER_TURNS = ("simulated_library", "BlackBox", "quatedu_box", "sympy_box", "AngleAxis", "Transform",
                "transform_point", "rotate_point", "TutorialQuaternion", "tutorial_box", "simulated_boxes",
                "mystery_box", "mystery_boxes", "optional_boxes")


def _box_read(function):
    """The name of a box (a ``BlackBox`` the notebook holds, such as ``box_1`` or a quatedu box, alone
    or in a dict, list or tuple such as the chapter's ``simulated`` and ``boxes``) whose ``apply`` is
    not SciPy's, read by ``function`` as a global, a default or from its closure, or None."""
    held = {}
    code = getattr(function, "__code__", None)
    if code is not None:
        codes, space = [code], getattr(function, "__globals__", {})
        while codes:
            current = codes.pop()
            held |= {name: space[name] for name in current.co_names if name in space}
            codes.extend(c for c in current.co_consts if hasattr(c, "co_names"))
        held |= {f"default {n}": value for n, value in enumerate(function.__defaults__ or ())}
        for n, cell in enumerate(function.__closure__ or ()):
            try:
                held[code.co_freevars[n]] = cell.cell_contents
            except ValueError:  # a cell not filled yet
                pass
    def boxes_in(value, depth=2):  # a box, or the boxes a dict, list or tuple holds (the chapter's `simulated`, `boxes`)
        if isinstance(value, cv.BlackBox):
            yield value
        elif depth and isinstance(value, (dict, list, tuple)):
            for item in value.values() if isinstance(value, dict) else value:
                yield from boxes_in(item, depth - 1)

    for name, value in held.items():
        for box in boxes_in(value):
            if box.apply is not Rotation.apply:
                return f"{name}.apply (the box {box.name!r})" if box is value else f"the apply of a box that {name} holds"
    return None


def check_turn_with_scipy(function):
    """Debug: the learner's repair of ``buggy_turn_with_scipy``, run on ``SCIPY_CASES``. Its code
    is read first: a function that reads quatedu's own turns (``_QUATEDU_TURNS``, directly, by an
    alias or in a function of its own) is refused without being run."""
    if function is Ellipsis:
        return None
    if callable(function):
        import quatedu

        forbidden = {name: getattr(quatedu, name) for name in _QUATEDU_TURNS}
        given = next((name for name, thing in forbidden.items() if thing is function), None)
        used = given or min(calls(function, forbidden), default=None)
        if used == "Quaternion" and not given and "rotate_point" in calls(function, {"rotate_point"}):
            used = None  # sympy's Quaternion, turning with rotate_point: named below as what it is
        if used is not None:
            return say(False, f"{'that is' if given else 'your function turns with'} quatedu's {used}: "
                              "the exercise is to make SciPy read a quatedu quaternion right, so the turn must be SciPy's.")
        other = min(calls(function, dict.fromkeys(_OTHER_TURNS, ())), default=None) or _box_read(function)
        if other is not None:
            return say(False, f"your function turns with {other}, not with SciPy: the exercise is to make SciPy read a "
                              "quatedu quaternion right, so the turn must be SciPy's Rotation.")
    return check_function(
        function, rotation.rotate, SCIPY_CASES,
        [(buggy_turn_with_scipy, "SciPy read your (w, x, y, z) as (x, y, z, w): it is scalar last by default. "
                                 "Pass scalar_first=True (or move w to the end with np.roll(q, -1))."),
         (_reversed_turn_with_scipy, "q[::-1] gives (z, y, x, w): only w should move; use np.roll(q, -1) or scalar_first=True."),
         (_rolled_the_wrong_way, "np.roll(q, 1) moves z to the front, (z, w, x, y): the roll that sends w to the end goes the other way."),
         (_inverse_turn_with_scipy, "that is the opposite turn: apply(v, inverse=True) turns the frame, not the vector."),
         (_no_turn, "that returns v unturned: right only for the identity.")],
        what="your function",
    )


QW, QX, QY, QZ, PW, PX, PY, PZ = sp.symbols("q_w q_x q_y q_z p_w p_x p_y p_z", real=True)
JPL_SYMBOLS = (QW, QX, QY, QZ, PW, PX, PY, PZ)


def jpl_product_of_symbols():
    """The JPL product q ⊗ p (Trawny & Roumeliotis 2005, "Indirect Kalman filter for 3D attitude estimation"), written scalar first.

    Scalar part q_w p_w − q·p; vector part q_w p + p_w q − q × p.
    """
    qv, pv = sp.Matrix([QX, QY, QZ]), sp.Matrix([PX, PY, PZ])
    vector = QW * pv + PW * qv - qv.cross(pv)
    return sp.Matrix([QW * PW - qv.dot(pv), *vector])


def _as_factor(factor):
    """A factor of exercise 4 as a sympy column of four, or None."""
    if isinstance(factor, sp.Quaternion):
        factor = [factor.a, factor.b, factor.c, factor.d]
    try:
        column = sp.Matrix(list(factor)) if not isinstance(factor, sp.MatrixBase) else sp.Matrix(factor).reshape(len(factor), 1)
    except (TypeError, ValueError, sp.SympifyError):
        return None
    return column if column.shape == (4, 1) else None


def _factors():
    """Each quaternion a factor may be (q, p, their conjugates, and the negatives), by name."""
    q, p = sp.Matrix([QW, QX, QY, QZ]), sp.Matrix([PW, PX, PY, PZ])
    star = sp.diag(1, -1, -1, -1)
    named = {"q": q, "p": p, "q*": star * q, "p*": star * p}
    return named | {f"−{name}": -value for name, value in named.items()}


def check_jpl_product(answer):
    """Derive: which Hamilton product is the JPL product q ⊗ p? ``answer`` is the pair of factors
    ``(first, second)``, each one of q, p or their conjugates (``q_sym``, ``p_sym``, as lists,
    arrays, sympy columns or ``Quaternion``s), so that q ⊗ p = first · second.

    The product is checked with sympy, so that any pair giving q ⊗ p counts.
    """
    if answer is Ellipsis:
        return None
    if isinstance(answer, (str, sp.MatrixBase, sp.Quaternion)) or not isinstance(answer, (list, tuple)) or len(answer) != 2:
        return say(False, "give the two factors as a pair, (first, second), so that q ⊗ p = first · second: "
                          "each factor is q_sym or p_sym, or a conjugate (a formula typed out is not a product).")
    factors = [_as_factor(factor) for factor in answer]
    named = _factors()
    names = [next((name for name, value in named.items() if factor is not None and (factor - value).expand() == sp.zeros(4, 1)), None)
             for factor in factors]
    if None in names:
        return say(False, "each factor should be q_sym or p_sym (or its conjugate): the exercise asks which "
                          "Hamilton product of the two quaternions the JPL product is.")
    first, second = (list(factor) for factor in factors)
    q, p = [QW, QX, QY, QZ], [PW, PX, PY, PZ]
    return check_expression(
        sp.Matrix(list(algebra.multiply(first, second))), jpl_product_of_symbols(), JPL_SYMBOLS,
        [(sp.Matrix(list(algebra.multiply(q, p))), "that is Hamilton's q p: its vector part has + q × p, where the JPL formula has − q × p. "
                                                  "Which Hamilton product of the two has − q × p, and the other terms unchanged?"),
         (sp.Matrix(list(algebra.multiply(algebra.conjugate(q), algebra.conjugate(p)))),
          "that is q* p*: its scalar part is right, but every term of its vector part has the other sign. Conjugating a factor is not what the JPL formula does."),
         (sp.Matrix(list(algebra.multiply(algebra.conjugate(p), algebra.conjugate(q)))),
          "that is p* q*: its q_w p + p_w q terms come out with the wrong sign, because conjugating a factor flips them. Compare with the JPL formula term by term."),
         (-sp.Matrix(list(algebra.multiply(p, q))), "a sign too many: negating one factor negates the whole product: the same rotation, but not the same product.")],
        what=f"{names[0]} · {names[1]}",
    )


DEMOS = {"which_convention": Demo(draw_which_convention, _which_controls, which_convention_picture,
                                    moving=("box_name", "experiment", "reading"))}


def which_convention_demo():
    """Pick a mystery box and a call: the aircraft as the box turns it, beside quatedu's."""
    return DEMOS["which_convention"].widget()
