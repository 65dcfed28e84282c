"""Chapter 5, Euler angles: the aircraft's axes, and an explorer of all 24 conventions."""

import matplotlib.pyplot as plt
import numpy as np

from .. import algebra, euler, rotation
from ..euler import SEQUENCES, from_euler
from ..rotation import IDENTITY
from .demo import Demo, moves, panels, slider
from .exercise import (
    X,
    Y,
    Z,
    calls,
    check_choice,
    check_expression,
    check_function,
    close,
    library_shortcut,
    reads_no_input,
    say,
)
from .kit import (  # noqa: F401  (re-exported for the chapter and its presenter page)
    AXIS_COLOURS,
    bare_3d,
    body_legend,
    draw_body,
    presenter_mode,
    show_animation,
    turn_body,
)

AIRCRAFT_AXES = (
    ("roll: longitudinal x", [1, 0, 0]),
    ("pitch: lateral y", [0, 1, 0]),
    ("yaw: vertical z", [0, 0, 1]),
)


def draw_aircraft_axes():
    """The aircraft with its three axes named: roll about x, pitch about y, yaw about z.

    Each axis is drawn longer than the aircraft and on top of it (so the x axis is not
    hidden inside the body), tipped with its letter; a legend below names all three.
    """
    from matplotlib.lines import Line2D

    fig = plt.figure(figsize=(6, 5.5))
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    draw_body(ax, IDENTITY, axes_length=0.0)  # the body alone: its axes are drawn below, longer
    handles = []
    for (name, axis), colour in zip(AIRCRAFT_AXES, AXIS_COLOURS):
        tip = AXIS_DRAWN_LENGTH * np.asarray(axis, float)
        ax.plot(*np.transpose([np.zeros(3), tip]), color=colour, lw=3, zorder=5)
        ax.text(*(1.12 * tip), name.split()[-1], color=colour, fontsize=14, fontweight="bold", zorder=6)
        handles.append(Line2D([], [], color=colour, lw=3, label=name))
    bare_3d(ax, "the aircraft's own axes", limit=AXIS_DRAWN_LENGTH * 1.15)
    ax.set_xlabel("")
    ax.set_ylabel("")
    ax.set_zlabel("")
    ax.view_init(elev=25, azim=-60)
    fig.legend(handles=handles, loc="lower center", ncol=1, fontsize=12)
    fig.subplots_adjust(bottom=0.18)
    return fig


#: How long the axes of ``draw_aircraft_axes`` are drawn: beyond the nose (at 1.0) and the wing tips (0.8).
AXIS_DRAWN_LENGTH = 1.3


def draw_euler_explorer(seq, first, second, third, figure=None):
    """The aircraft turned by three Euler angles (degrees) in the convention ``seq``.

    The quaternion and the matrix are printed beside it.
    """
    return euler_explorer_picture(seq, figure=figure)(first, second, third)


def euler_explorer_picture(seq, figure=None):
    """``draw_euler_explorer``'s axes, the aircraft before the turn and the legend, drawn once for the
    convention ``seq``; returns ``show(first, second, third)``, which turns the aircraft, writes the
    angles, the quaternion and the matrix, and returns the figure."""
    fig, (ax, text) = panels(figure, (10, 4.5), "3d", None)
    draw_body(ax, IDENTITY, alpha=0.25, label="before the turn")
    body = draw_body(ax, IDENTITY, label=True)  # the aircraft and its axes, turned by show
    moves(*body)
    kind = "extrinsic (world axes)" if seq.islower() else "intrinsic (body axes)"
    bare_3d(ax, "")
    title = moves(ax.set_title(""))
    text.set_axis_off()
    numbers = moves(text.text(0, 0.95, "", va="top", family="monospace"))
    body_legend(ax, text, loc="lower left")

    def show(first, second, third):
        q = euler.from_euler(np.array([first, second, third], float), seq, degrees=True)
        turn_body(body, q)
        title.set_text(f"'{seq}' {kind}: ({first:g}°, {second:g}°, {third:g}°)")
        matrix_rows = "\n".join("  [" + "  ".join(f"{v:+.3f}" for v in row) + "]" for row in rotation.to_matrix(q))
        w, x, y, z = (f"{c:+.4f}" for c in q)
        numbers.set_text(f"q = ({w}, {x},\n     {y}, {z})\n\nR =\n{matrix_rows}")  # two lines: it fits a presenter page's large type
        return fig

    return show


def _euler_explorer_controls():
    import ipywidgets

    return {
        "seq": ipywidgets.Dropdown(options=list(SEQUENCES), value="ZYX", description="convention"),
        "first": slider(30.0, -180.0, 180.0, 5.0, "first (°)"),
        "second": slider(20.0, -90.0, 180.0, 5.0, "second (°)"),
        "third": slider(10.0, -180.0, 180.0, 5.0, "third (°)"),
    }


def _euler_q(angles_degrees, seq):
    return from_euler(angles_degrees, seq, degrees=True)


DEGREES_AS_RADIANS = "that looks like degrees read as radians: quatedu takes radians unless degrees=True; np.deg2rad first."

# --- exercise 1: 'ZYX' composed by hand -------------------------------------------------------------


def _composed_by_hand(first, second, third, halve=1.0, degrees=True, scalar_last=False):
    """A slip of exercise 1 as a function of (yaw, pitch, roll): the three turns in a given order."""
    axes = {"x": X, "y": Y, "z": Z}

    def composed(yaw, pitch, roll):
        angles = {"yaw": yaw, "pitch": pitch, "roll": roll}
        turns = []
        for letter, name in (first, second, third):
            angle = halve * angles[name]
            turns.append(rotation.from_axis_angle(axes[letter], np.deg2rad(angle) if degrees else angle))
        q = algebra.multiply(turns[0], algebra.multiply(turns[1], turns[2]))
        return np.roll(q, -1) if scalar_last else q

    return composed


INTRINSIC_BY_HAND = (("z", "yaw"), ("y", "pitch"), ("x", "roll"))
#: The slips of exercise 1, each a function of (yaw, pitch, roll) in degrees.
ZYX_BY_HAND_MISTAKES = [
    (_composed_by_hand(("x", "roll"), ("y", "pitch"), ("z", "yaw")), "that is qx qy qz, the extrinsic order: for intrinsic 'ZYX' the first turn, about z, stands leftmost."),
    (_composed_by_hand(("z", "roll"), ("y", "pitch"), ("x", "yaw")), "the angles go with the axes in the order given: the yaw about z, the pitch about y, the roll about x."),
    (_composed_by_hand(*INTRINSIC_BY_HAND, degrees=False), DEGREES_AS_RADIANS),
    (_composed_by_hand(*INTRINSIC_BY_HAND, halve=2.0), "each turn is twice too big: an axis quaternion holds half its angle, and qe.from_axis_angle halves it for you."),
    (_composed_by_hand(*INTRINSIC_BY_HAND, halve=0.5), "each turn is half too small: the angle was halved twice (qe.from_axis_angle halves it itself; give it the whole angle)."),
    (_composed_by_hand(*INTRINSIC_BY_HAND, scalar_last=True), "that is scalar last, SciPy's as_quat() order (x, y, z, w): quatedu writes (w, x, y, z) (as_quat(scalar_first=True))."),
]

#: The cases exercise 1 runs on: the chapter's numbers, an attitude with every angle large, and the lock.
ZYX_BY_HAND_CASES = [
    ("(yaw, pitch, roll) = (40°, 30°, 20°)", (40.0, 30.0, 20.0)),
    ("(−120°, 45°, 170°)", (-120.0, 45.0, 170.0)),
    ("pitch exactly 90° (the lock), (10°, 90°, −35°)", (10.0, 90.0, -35.0)),
]


#: What exercise 1 may not call: from_euler (quatedu's, SciPy's, sympy's, the Quaternion class's), SciPy's
#: Davenport angles (Euler angles about any three axes: [z, y, x] intrinsic is 'ZYX'), the tutorial's
#: FromEuler and this module's own ``_euler_q``, each of which hands the composed quaternion over.
ZYX_BY_HAND_SHORTCUTS = {"from_euler", "from_davenport", "FromEuler", "_euler_q"}


def check_zyx_by_hand(function):
    """The learner's ``zyx_by_hand(yaw, pitch, roll)`` (degrees): intrinsic 'ZYX' from three axis quaternions.

    It may not call ``from_euler``, which it rebuilds; it is run on cases that tell each order apart.
    """
    if function is Ellipsis:
        return None
    if callable(function):
        shortcut = library_shortcut(function, ZYX_BY_HAND_SHORTCUTS, "this exercise rebuilds from_euler from three axis quaternions and qe.multiply.")
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, ZYX_BY_HAND_CASES):
            return say(False, "your function gives the same quaternion for every (yaw, pitch, roll): it must build it from its three angles.")
    return check_function(
        function,
        lambda yaw, pitch, roll: _euler_q([yaw, pitch, roll], "ZYX"),
        ZYX_BY_HAND_CASES,
        ZYX_BY_HAND_MISTAKES,
        as_rotation=True,
        what="your quaternion",
    )


# --- exercise 2: the extrinsic partner of any intrinsic name ----------------------------------------

#: The names exercise 2 runs on: the question's 'ZXY' first, then the other eleven intrinsic names,
#: the proper Euler ones (such as 'ZXZ', whose letters reversed are the same letters) among them.
INTRINSIC_NAMES = ("ZXY", *(seq for seq in SEQUENCES if seq.isupper() and seq != "ZXY"))
PARTNER_CASES = [(f"for '{name}'", (name,)) for name in INTRINSIC_NAMES]


def _extrinsic_partner(name):
    """The reference of exercise 2: intrinsic ABC(a, b, c) is extrinsic cba(c, b, a)."""
    return name[::-1].lower()


#: The slips of exercise 2, each a function of the intrinsic name.
PARTNER_MISTAKES = [
    (lambda name: name.lower(), "the same letters in lower case: turning about the fixed axes reverses the order, so the letters go backwards."),
    (lambda name: name[::-1], "reversed, but upper-case names are intrinsic (moving axes): the extrinsic partner is written in lower case."),
    (lambda name: name, "that is the intrinsic name itself: upper case is intrinsic; its extrinsic partner is another name."),
]


def _partner_readers():
    """What exercise 2's function may not reach, read from its code: quatedu.conventions (whose
    as_extrinsic answers it, and whose every helper reads Euler names) and this module's reference."""
    import inspect

    from .. import conventions

    helpers = {name: (thing,) for name, thing in vars(conventions).items()
               if inspect.isfunction(thing) and thing.__module__ == conventions.__name__}
    return {**helpers, "conventions": (conventions,), "_extrinsic_partner": (_extrinsic_partner,)}


#: What else exercise 2's function may not call: composing or reading Euler angles (quatedu's, SciPy's), with which
#: a search over the 24 names (the same rotation with the angles reversed?) finds the partner without the rule.
PARTNER_SEARCHES = {"from_euler": (from_euler,), "to_euler": (euler.to_euler,), "as_euler": (), "from_davenport": (), "as_davenport": ()}


def check_extrinsic_partner(function):
    """The learner's ``extrinsic_partner_2(name)``: the extrinsic sequence that, with the angles in
    reverse order, is the same rotation as the intrinsic ``name``, for every one of the twelve."""
    if function is Ellipsis:
        return None
    if not callable(function):
        return say(False, f"give a function extrinsic_partner_2(name) that returns a string such as 'xyz'; got {function!r}")
    used = sorted(calls(function, _partner_readers(), library_only=True))  # a helper of the learner's own is theirs
    if used:
        return say(False, f"your function reaches {', '.join(used)}: quatedu.conventions and the course's own reference "
                          "know the rule; the exercise is to write it yourself, from the letters of the name.")
    searched = sorted(calls(function, PARTNER_SEARCHES, library_only=True))
    if searched:
        return say(False, f"your function calls {', '.join(searched)}: trying sequences until one gives the same rotation finds the "
                          "partner without the rule. Write the rule itself, from the letters of the name.")
    outputs = []
    for description, (name,) in PARTNER_CASES:
        try:
            outputs.append(function(name))
        except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
            return say(False, f"{description}: your function raised {type(error).__name__}: {error}")
    if all(output is None for output in outputs):
        return None
    for (description, _), output in zip(PARTNER_CASES, outputs):
        if not isinstance(output, str):
            return say(False, f"{description}: your function should return the sequence as a string such as 'xyz'; got {output!r}")
    if len(set(outputs)) == 1:
        return say(False, f"your function gives {outputs[0]!r} for every name: it reads no input. The partner is made from the letters of the name it is given.")
    for (description, (name,)), output in zip(PARTNER_CASES, outputs):
        output = output.strip()
        if output == _extrinsic_partner(name):
            continue
        message = next((message for slip, message in PARTNER_MISTAKES if output == slip(name)),
                       f"{output!r} is not the partner: which axis does the last turn of '{name}' turn about, and are those axes fixed or moving?")
        if outputs[0].strip() == _extrinsic_partner(INTRINSIC_NAMES[0]):
            message += (" Your function is right for the question's 'ZXY' only: the rule is the same for every name, "
                        "so write it from the letters of the name it is given.")
        return say(False, f"{description}: {message}")
    return say(True, "right: intrinsic ABC(a, b, c) is extrinsic cba(c, b, a), for all twelve names (and 'ZXZ' is 'zxz', its letters the same backwards).")


# --- exercise 3: the tutorial's FromEuler, named in quatedu ----------------------------------------

#: The call of exercise 3, FromEuler(pitch, yaw, roll) in degrees; the section before it works FromEuler(10, 20, 30).
TUTORIAL_CALL = {"pitch": -15.0, "yaw": 50.0, "roll": 5.0}


def _tutorial_in_quatedu(pitch, yaw, roll):
    """The reference of exercise 3: the tutorial's FromEuler(pitch, yaw, roll) is intrinsic 'ZYX' (yaw, pitch, roll), degrees."""
    return _euler_q([yaw, pitch, roll], "ZYX")


#: The cases of exercise 3, (pitch, yaw, roll) in degrees: the question's call, then three more, on each of
#: which every named slip gives another rotation (tests/course/test_euler_angles.py checks it).
TUTORIAL_CASES = [
    ("FromEuler(pitch=−15, yaw=50, roll=5)", (TUTORIAL_CALL["pitch"], TUTORIAL_CALL["yaw"], TUTORIAL_CALL["roll"])),
    ("FromEuler(pitch=30, yaw=−120, roll=70)", (30.0, -120.0, 70.0)),
    ("FromEuler(pitch=80, yaw=10, roll=−160)", (80.0, 10.0, -160.0)),
    ("FromEuler(pitch=−45, yaw=135, roll=25)", (-45.0, 135.0, 25.0)),
]

#: The slips of exercise 3, each a function of the tutorial's (pitch, yaw, roll) in degrees.
TUTORIAL_FROM_EULER_MISTAKES = [
    (lambda p, y, r: _euler_q([p, y, r], "ZYX"), "you kept the tutorial's argument order (pitch, yaw, roll): 'ZYX' takes (yaw, pitch, roll)."),
    (lambda p, y, r: from_euler([y, p, r], "ZYX"), "you passed degrees as radians: the tutorial's angles are degrees; add degrees=True."),
    (lambda p, y, r: _euler_q([y, p, r], "zyx"), "that is extrinsic 'zyx' (yaw, pitch, roll), the same rotation as intrinsic 'XYZ' (roll, pitch, yaw): it turns about the axes in the other order. The tutorial's is intrinsic 'ZYX' (yaw, pitch, roll), or extrinsic 'xyz' (roll, pitch, yaw)."),
    (lambda p, y, r: _euler_q([r, p, y], "zyx"), "that is 'zyx' with the angles of 'xyz', (roll, pitch, yaw): the same letters in the other case are not partners. Intrinsic 'ZYX' (yaw, pitch, roll) is extrinsic 'xyz' (roll, pitch, yaw), the letters reversed."),
    (lambda p, y, r: _euler_q([y, p, r], "xyz"), "that is extrinsic 'xyz' with (yaw, pitch, roll), the same rotation as intrinsic 'ZYX' with (roll, pitch, yaw): "
                                                 "each takes the angles in its own order, 'ZYX' (yaw, pitch, roll) and 'xyz' (roll, pitch, yaw)."),
    (lambda p, y, r: _euler_q([y, p, r], "YXZ"), "that reads the yaw about y and the pitch about x, as the tutorial's camera does (OpenGL's y-up axes); "
                                                 "this formula turns the yaw about z and the pitch about y, as the symbolic comparison above found."),
    (lambda p, y, r: _euler_q([y / 2, p / 2, r / 2], "ZYX"), "you halved the angles, as the tutorial's formula does inside: "
                                                           "from_euler halves them itself; give it the whole angles."),
    (lambda p, y, r: np.roll(_euler_q([y, p, r], "ZYX"), -1), "that is scalar last, SciPy's as_quat() order (x, y, z, w): quatedu writes (w, x, y, z) (as_quat(scalar_first=True))."),
]

#: What exercise 3's function may not reach, read from its code: the tutorial's FromEuler (chapter 7's
#: transliteration, its class and its box), the notebook's sympy formula ``tutorial`` and its numbers,
#: and this module's own helpers (the reference and ``_euler_q``). Each gives the quaternion without
#: naming a convention, which is the exercise.
TUTORIAL_FORMULA_NAMES = {"FromEuler", "TutorialQuaternion", "tutorial_box", "tutorial", "tutorial_numbers",
                          "_euler_q", "_tutorial_in_quatedu"}


def check_tutorial_to_quatedu(function):
    """The learner's ``tutorial_to_quatedu_3(pitch, yaw, roll)``: the tutorial's FromEuler(pitch, yaw, roll)
    (degrees) built with qe.from_euler, its convention and the order of its angles named."""
    if function is Ellipsis:
        return None
    if callable(function) and not any(function is slip for slip, _ in TUTORIAL_FROM_EULER_MISTAKES):  # a named slip, handed in, is named
        if any(function is own for own in (_tutorial_in_quatedu, _euler_q)):
            return say(False, "that is the course module's own function, handed in: the exercise is to name the convention yourself, with qe.from_euler.")
        shortcut = library_shortcut(function, {}, "the exercise is to call it, in a function of yours, with the tutorial's convention and its angles in their order.")
        if shortcut:
            return say(False, shortcut)
        used = sorted(calls(function, TUTORIAL_FORMULA_NAMES))  # a FromEuler of the learner's own is a transliteration too
        if used:
            return say(False, f"your function reaches {', '.join(used)}: the tutorial's formula (or the course's own answer) gives the quaternion "
                              "without naming its convention, and naming it is the exercise. Build it with qe.from_euler.")
        if not calls(function, {"from_euler"}):
            return say(False, "your function does not call from_euler: the exercise is to give the same quaternion with qe.from_euler, "
                              "so name the convention and the order of the angles there.")
        if reads_no_input(function, TUTORIAL_CASES):
            return say(False, "your function gives the same quaternion for every call: it must pass its pitch, yaw and roll on to qe.from_euler.")
    return check_function(
        function,
        _tutorial_in_quatedu,
        TUTORIAL_CASES,
        TUTORIAL_FROM_EULER_MISTAKES,
        as_rotation=True,
        what="your quaternion",
    )


# --- predict: where the nose points --------------------------------------------------------------

NOSE_CHOICES = {
    "a": "down, along −z",
    "b": "left, along +y",
    "c": "up, along +z",
    "d": "forward, along +x",
}


def check_nose_prediction(answer):
    """Predict where intrinsic 'ZYX' (yaw 90°, pitch 90°, roll 0°) points the nose (x), before it is computed."""
    return check_choice(
        answer,
        "a",
        NOSE_CHOICES,
        "Intrinsic: the yaw turns the nose left, to +y, and turns the body's y axis with it, to −x; the pitch about "
        "that moved y axis then tips the nose down, to −z. Read extrinsically ('zyx', the same numbers), the pitch is "
        "about the world's y, along which the nose already points: it would stay left, +y.",
    )


# --- derive: 'ZXZ' at its lock ----------------------------------------------------------------


def lock_symbols():
    """The symbols of the derive exercise: α and γ, the outer angles of 'ZXZ', and s = α + γ, in radians."""
    import sympy

    return sympy.symbols("alpha gamma s", real=True)


def _axis_turn(axis, angle, halve=True):
    import sympy

    half = angle / 2 if halve else angle
    return [sympy.cos(half), *(sympy.sin(half) * np.asarray(axis))]


def _zxz_at_the_lock(s):
    """The reference of exercise 5: 'ZXZ' (α, 0, γ) is q_z(α) q_z(γ) = q_z(s), a turn by s = α + γ about z."""
    import sympy

    return sympy.Matrix(_axis_turn(Z, s))


def _zxz_lock_mistakes(s):
    """The slips of exercise 5, each an expression in the symbol ``s`` the learner's function was given."""
    import sympy

    right = _axis_turn(Z, s)
    return [
        (sympy.Matrix(_axis_turn(Z, s, halve=False)), "you used the whole angle: a turn by s about z is (cos s/2, 0, 0, sin s/2); an axis quaternion holds half its angle."),
        (sympy.Matrix(_axis_turn(X, s)), "that turns about x: at β = 0 the middle turn, about x, is the one that vanishes; the outer two are both about z."),
        (sympy.Matrix([0, sympy.cos(s / 2), sympy.sin(s / 2), 0]), "that is the lock at β = π, a half turn about x between the two, where only the difference α − γ is defined: "
                                                                    "at β = 0 the middle turn is no turn, and the outer two add."),
        (sympy.Matrix([1, 0, 0, 0]), "that is the identity: at β = 0 only the middle turn vanishes; the outer two still turn, about the same axis z."),
        (sympy.Matrix(_axis_turn(Z, -s)), "that turns by −s (α − γ or γ − α with the sign of one turn lost?): a positive turn about z has a positive z component, sin(s/2)."),
        (sympy.Matrix([*right[1:], right[0]]), "that is scalar last (x, y, z, w): quatedu writes (w, x, y, z)."),
    ]


#: What exercise 5's function may not reach, read from its code: from_euler (quatedu's, SciPy's, sympy's
#: Quaternion's), SciPy's Davenport angles, the tutorial's FromEuler (chapter 7's class), each of which composes
#: 'ZXZ' for it; and this module's symbolic helpers (``_axis_turn``, ``_euler_q``) and its reference.
#: The product of three axis quaternions, qe.from_axis_angle and qe.multiply on symbols, is the derivation: allowed.
ZXZ_LOCK_SHORTCUTS = {"from_euler", "from_davenport", "FromEuler", "TutorialQuaternion"}
ZXZ_LOCK_COURSE = {"_axis_turn": _axis_turn, "_zxz_at_the_lock": _zxz_at_the_lock, "_euler_q": _euler_q}


def _as_matrix(value):
    """A list, tuple, numpy array, sympy matrix or sympy Quaternion as a sympy column (sympy's own expressions as they are)."""
    import sympy

    if isinstance(value, sympy.Quaternion):  # sympy's a + b i + c j + d k, scalar first as quatedu's
        value = [value.a, value.b, value.c, value.d]
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        value = sympy.Matrix(value)
    if isinstance(value, sympy.MatrixBase):
        value = value.reshape(len(value), 1)
    return value


def check_zxz_at_the_lock(function):
    """The learner's ``zxz_at_the_lock_5(s)``: 'ZXZ' (α, 0, γ), the lock of a proper Euler sequence, as a
    sympy Matrix in the one symbol s = α + γ it is given; −q is right too.

    Only the function is taken, never a value: its code is read first, and from_euler (which composes 'ZXZ'
    for it) and the course's own helpers are refused; then it is called with the exercise's s and with a
    fresh symbol, so an expression made elsewhere is refused too.
    """
    import sympy

    if function is Ellipsis:
        return None
    if not callable(function) or isinstance(function, sympy.Basic):
        return say(False, "give the function zxz_at_the_lock_5 itself, not its value: the check calls it with s and with another symbol "
                          "and reads its code, and a Matrix, however it was made, could be from_euler's answer pasted in.")
    shortcut = library_shortcut(function, ZXZ_LOCK_SHORTCUTS,
                                "the exercise is to compose q_z(α) q_x(0) q_z(γ) yourself, with qe.from_axis_angle and qe.multiply on symbols.")
    if shortcut:
        return say(False, shortcut)
    if getattr(function, "__module__", None) == __name__:
        return say(False, "that is the course module's own function, not a function of yours: write the derivation yourself.")
    used = sorted(calls(function, ZXZ_LOCK_COURSE))
    if used:
        return say(False, f"your function calls the course module's own {', '.join(used)}, which builds the quaternion for you: "
                          "compose q_z(α) q_x(0) q_z(γ) with qe.from_axis_angle and qe.multiply, then write it in s.")
    _, _, s = lock_symbols()
    fresh = sympy.Symbol("sigma", real=True)
    outputs = []
    for symbol in (s, fresh):
        try:
            outputs.append(function(symbol))
        except Exception as error:  # noqa: BLE001  (the learner's code: report, do not crash)
            return say(False, f"called with the symbol {symbol}, your function raised {type(error).__name__}: {error}")
    if any(output is None or output is Ellipsis for output in outputs):
        return None  # its body is still the stub
    try:
        answer, other = (_as_matrix(output) for output in outputs)
    except (TypeError, ValueError) as error:
        return say(False, f"return the quaternion as a sympy Matrix of four entries (w, x, y, z); got {outputs[0]!r} ({error})")
    free = set(getattr(answer, "free_symbols", ()))
    if s in set(getattr(other, "free_symbols", ())):
        return say(False, "called with another symbol, your function still returns an expression in s: it hands back an expression made elsewhere. "
                          "Compute the quaternion from the symbol it is given.")
    if not free and _quietly_equal(answer, other, []):
        if _shape_of(answer) == (4, 1) and (_quietly_equal(answer, sympy.Matrix([1, 0, 0, 0]), []) or _quietly_equal(-answer, sympy.Matrix([1, 0, 0, 0]), [])):
            return say(False, _zxz_lock_mistakes(s)[3][1])
        return say(False, f"your function returns {answer!r} whatever s is: it reads no input. The quaternion at the lock turns with s.")
    extra = free - {s}
    if extra and s not in free and {str(e) for e in extra} & {"alpha", "gamma"}:
        return say(False, "that is the quaternion in α and γ separately, not in the s it is given: the exercise is to show it depends on their sum only. "
                          "Put γ = s − α and simplify, so that α drops out.")
    if extra and {str(e) for e in extra} & {"alpha", "gamma"}:
        by_name = {str(e): e for e in extra}
        alpha = by_name.get("alpha", sympy.Symbol("alpha"))
        if any(all(_quietly_equal(sign * answer.subs(alpha, value), _zxz_at_the_lock(s), [s]) for value in (0, sympy.Rational(7, 10)))
               for sign in (1, -1)):
            return say(False, "α is still in your answer: it is right, but simplify it until α drops out (sympy's simplify, or trigsimp), "
                              "which shows that only the sum s = α + γ is defined at the lock.")
        return say(False, "your answer still holds α or γ, and is not 'ZXZ' at β = 0 even so: compose q_z(α) q_x(0) q_z(γ), put γ = s − α, and simplify.")
    expected = _zxz_at_the_lock(s)
    if _shape_of(answer) == (4, 1) and not extra and _quietly_equal(-answer, expected, [s]):
        message = "right: that is −q, the same rotation as q."
    elif _quietly_equal(answer, expected, [s]):
        message = "right: sympy proves it equal, entry by entry."
    else:
        return check_expression(answer, expected, [s], _zxz_lock_mistakes(s), what="your quaternion")
    # right for the exercise's s: the fresh symbol must give the same quaternion in it
    if not (_quietly_equal(other, _zxz_at_the_lock(fresh), [fresh]) or _quietly_equal(-other, _zxz_at_the_lock(fresh), [fresh])):
        return say(False, "right for the symbol s, but called with another symbol your function gives another quaternion: "
                          "it must compute from the symbol it is given, whatever its name.")
    return say(True, message + " It depends on s = α + γ alone: at the lock only the sum is defined.")


def _shape_of(expression):
    return tuple(expression.shape) if hasattr(expression, "shape") else ()


def _quietly_equal(answer, expected, symbols):
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        try:
            return check_expression(answer, expected, symbols) is True
        except Exception:  # noqa: BLE001  (the learner's input: the checker reports it)
            return False


# --- debug: arcsin just above 1 ---------------------------------------------------------------


def buggy_to_yaw_pitch_roll(q):
    """Quaternion → 'ZYX' (yaw, pitch, roll), as it is often written: no guard on arcsin."""
    w, x, y, z = q
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    pitch = np.arcsin(2 * (w * y - z * x))
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    return np.array([yaw, pitch, roll])


def _clipped_only(q):
    w, x, y, z = q
    return np.array([
        np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)),
        np.arcsin(np.clip(2 * (w * y - z * x), -1, 1)),
        np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
    ])


def _normalised_only(q):
    return buggy_to_yaw_pitch_roll(np.asarray(q, float) / np.linalg.norm(q))


def _without_the_lock(q):  # normalised and clipped, but atan2 of two rounding errors at the lock
    return _clipped_only(np.asarray(q, float) / np.linalg.norm(q))


def _in_degrees(q):
    return np.rad2deg(_with_the_lock(q))


def _nan_replaced_by_zero(q):
    with np.errstate(all="ignore"):
        return np.nan_to_num(buggy_to_yaw_pitch_roll(q))


def _pitch_sign_flipped(q):
    yaw, pitch, roll = _with_the_lock(q)
    return np.array([yaw, -pitch, roll])


#: Within this of 1, |sin pitch| is the lock. sin pitch is 1 to the last digit for every pitch within
#: 1e-8 rad of 90°; the general formulas lose ~1e-16 / cos(pitch) of the attitude, the lock branch up to
#: √2 δ, δ = √(2 (1 − |sin pitch|)) the distance to 90°, here below 4.5e-8 rad: either way the angles name
#: q within 1e-7 rad (tests/course/test_euler_angles.py sweeps it). 1e-12 would allow 2e-6 rad.
LOCK_SINE_TOLERANCE = 1e-15


def _with_the_lock(q):
    """The model repair: normalise, clip, and at the lock give the whole turn to the yaw (roll = 0)."""
    w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
    sin_pitch = np.clip(2 * (w * y - z * x), -1, 1)
    if abs(sin_pitch) > 1 - LOCK_SINE_TOLERANCE:  # q = q_z(yaw) q_y(±90°) with roll = 0
        return np.array([2 * np.arctan2(z, w), np.copysign(np.pi / 2, sin_pitch), 0.0])
    return np.array([
        np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)),
        np.arcsin(sin_pitch),
        np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
    ])


def _as_rotation(function):
    """(yaw, pitch, roll) from ``function`` as the quaternion they name, quietly (NaN stays NaN)."""

    def turned(q):
        with np.errstate(all="ignore"):
            angles = function(q)
            if angles is None:
                return None
            angles = np.asarray(angles, float)
            if angles.shape != (3,):
                return angles  # check_function names the wrong shape
            if not np.all(np.isfinite(angles)):  # from_euler refuses NaN, rightly: the learner's NaN stays NaN
                return np.full(4, np.nan)
            return from_euler(angles, "ZYX")

    return turned


def _unit(q):
    return np.asarray(q, float) / np.linalg.norm(q)


#: The cases that expose the bugs: an ordinary attitude, pitch 89.99° (where a lock branch that takes
#: over too early is wrong), the same with q 1e-6 too long, one a billionth of a radian short of
#: pitch 90° (where 2(wy − zx) of a unit q rounds to just above 1), one 1e-5 rad short (where a lock
#: test looser than 5e-11 takes over too early, by more than the checker's tolerance),
#: and the lock itself, pitch exactly ±90°, where yaw and roll are atan2 of two rounding errors.
YAW_PITCH_ROLL_CASES = [
    ("(yaw, pitch, roll) = (0.3, 0.2, 0.1)", (from_euler([0.3, 0.2, 0.1], "ZYX"),)),
    ("pitch 89.99° (not yet the lock)", (from_euler([0.3, np.deg2rad(89.99), 0.1], "ZYX"),)),
    ("a q of length 1 + 1e-6 at pitch 89.99°", (from_euler([0.3, np.deg2rad(89.99), 0.1], "ZYX") * (1 + 1e-6),)),
    ("pitch 1e-9 short of 90°", (from_euler([3.0, np.pi / 2 - 1e-9, 3.0], "ZYX"),)),
    ("pitch 1e-5 rad short of 90° (not yet the lock)", (from_euler([0.3, np.pi / 2 - 1e-5, 0.1], "ZYX"),)),
    ("pitch exactly 90° (the lock), yaw 1.0 and roll −0.7", (from_euler([1.0, np.pi / 2, -0.7], "ZYX"),)),
    ("pitch exactly −90° (the lock), yaw 1.0 and roll −0.7", (from_euler([1.0, -np.pi / 2, -0.7], "ZYX"),)),
]
LOCKED_CASES = [case for case in YAW_PITCH_ROLL_CASES if "exactly" in case[0]]

LOCK_SLIP = (
    "at the lock (pitch ±90°) 2(wz + xy) and 1 − 2(y² + z²) are both 0 up to rounding, so atan2 of them is no angle: "
    "there only yaw − roll (at +90°) or yaw + roll (at −90°) is defined. Detect the lock and give the whole turn to the yaw, "
    "with roll = 0: then q = q_z(yaw) q_y(±90°), and w and z tell you the yaw."
)


#: What exercise 6 may not call: the library's conversions (quatedu's and SciPy's to_euler and as_euler, SciPy's
#: Davenport angles about [z, y, x]) and this module's model repair.
YAW_PITCH_ROLL_SHORTCUTS = {"to_euler", "as_euler", "as_davenport", "_with_the_lock"}


def check_yaw_pitch_roll_repair(function):
    """The learner's repair of ``buggy_to_yaw_pitch_roll``: its angles must name the rotation of q,
    on every case, the exact lock included (any split of yaw and roll is right there)."""
    if function is Ellipsis:
        return None
    if callable(function):
        shortcut = library_shortcut(function, YAW_PITCH_ROLL_SHORTCUTS, "this exercise repairs the formula by hand, not with the library's conversion.")
        if function is _with_the_lock:
            shortcut = "that is this chapter's own model repair, handed in: this exercise repairs the formula by hand, not with a ready-made conversion."
        if shortcut:
            return say(False, shortcut)
        if reads_no_input(function, YAW_PITCH_ROLL_CASES):
            return say(False, "your function gives the same angles for every q: they must be computed from q.")
        slip = _early_lock(function) or _lock_slip(function)
        if slip:
            return say(False, slip)
        function = _as_rotation(function)
    return check_function(
        function,
        _unit,
        YAW_PITCH_ROLL_CASES,
        [
            (_as_rotation(_normalised_only), "normalising is not enough: rounding still takes 2(wy − zx) just past 1; clip it to [−1, 1] as well."),
            (_as_rotation(buggy_to_yaw_pitch_roll), "arcsin of a number above 1 is NaN: near pitch 90°, 2(wy − zx) passes 1 (by rounding, or because |q| is not exactly 1); normalise q, and clip it to [−1, 1]."),
            (_as_rotation(_clipped_only), "the formulas assume |q| = 1: normalise q first (clipping alone hides the error in the pitch)."),
            (_as_rotation(_pitch_sign_flipped), "the sign of the pitch: with z up, sin(pitch) = 2(wy − zx)."),
            (_as_rotation(_in_degrees), "those look like degrees: return radians, as arcsin and atan2 give them."),
            (_as_rotation(_nan_replaced_by_zero), "a NaN replaced by 0 is not the pitch: near 90°, 2(wy − zx) passes 1; normalise q and clip it to [−1, 1] before arcsin."),
            (_as_rotation(_without_the_lock), LOCK_SLIP),
        ],
        as_rotation=True,
        what="your angles",
    )


def _lock_slip(function):
    """The lock message when every case off the lock is right and a locked one is wrong with pitch ±90°.

    Matching the slip's own output would miss it: atan2 of rounding errors differs with the order
    of the arithmetic, so a learner's unguarded formulas give other wrong angles than ours.
    """
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        off_lock = [case for case in YAW_PITCH_ROLL_CASES if case not in LOCKED_CASES]
        if check_function(_as_rotation(function), _unit, off_lock, as_rotation=True) is not True:
            return None  # a slip off the lock comes first, with its own message
    return _wrong_pitch_at_ninety(function, LOCKED_CASES, f"{{}}: {LOCK_SLIP}")


def _early_lock(function):
    """The message for a lock branch that takes over off the lock, at pitch 89.99°, or None.

    Only unit quaternions off the lock count: for the one 1e-6 too long, clipping alone gives pitch 90°
    too, and a billionth of a radian short of 90°, the lock branch is right.
    """
    off_lock = [case for case in YAW_PITCH_ROLL_CASES if _is_unit(case[1][0]) and abs(_sin_pitch(case[1][0])) < 1 - LOCK_SINE_TOLERANCE]
    return _wrong_pitch_at_ninety(
        function, off_lock,
        "{}: your lock branch takes over too early (your pitch is ±90° exactly): off the lock the general formulas hold, "
        "so test |sin pitch| against 1 far more tightly than np.isclose does.",
    )


def _is_unit(q):
    return np.isclose(np.linalg.norm(q), 1, rtol=0, atol=1e-12)


def _sin_pitch(q):
    w, x, y, z = _unit(q)
    return 2 * (w * y - z * x)


def _wrong_pitch_at_ninety(function, cases, message):
    """``message`` for the first case whose angles have pitch ±90° yet name another rotation than q, or None."""
    for description, (q,) in cases:
        try:
            with np.errstate(all="ignore"):
                angles = np.asarray(function(q), dtype=float)
        except Exception:  # noqa: BLE001  (check_function reports the learner's error)
            return None
        if angles.shape != (3,) or not np.all(np.isfinite(angles)):
            return None
        named = from_euler(angles, "ZYX")
        if not close(named, _unit(q), as_rotation=True) and np.isclose(abs(angles[1]), np.pi / 2, rtol=0, atol=1e-12):
            return message.format(description)
    return None


DEMOS = {"euler_explorer": Demo(draw_euler_explorer, _euler_explorer_controls, euler_explorer_picture,
                                  moving=("first", "second", "third"))}


def euler_explorer_demo():
    """A convention dropdown and three angle sliders driving the aircraft."""
    return DEMOS["euler_explorer"].widget()
