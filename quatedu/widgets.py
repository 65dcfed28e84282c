"""The interactive demos of the chapters: ipywidgets controls wired to ``plotting``.

Each demo is a ``Demo``: a plain drawing function and the controls that drive it. The
widget calls the function on every change; ``sample_calls`` lists calls with each
control at its default and its extremes, which the tests and benchmarks/widgets.py
make headlessly.

>>> "rotation" in DEMOS and callable(DEMOS["rotation"].draw)
True
"""

from collections.abc import Callable
from dataclasses import dataclass

from . import plotting
from .trackball import ArcBall, BellTrackball, NaiveTrackball

#: The trackball mappings a learner can pick in chapter 8.
TRACKBALLS = {"ArcBall (Shoemake)": ArcBall, "Bell": BellTrackball, "naive": NaiveTrackball}


@dataclass(frozen=True)
class Demo:
    """A drawing function and a factory for the ipywidgets controls that drive it."""

    draw: Callable
    controls: Callable[[], dict]

    def widget(self):
        """The live demo: controls above, the figure below, redrawn on every change.

        Each redraw closes the figure the previous one made, and shows the new one in
        the widget's own output: the inline backend would do that by itself, but with
        ``%matplotlib widget`` (chapter 8) figures left to pyplot pile up, unclosed,
        and appear under whatever cell runs next.
        """
        import ipywidgets
        import matplotlib.pyplot as plt

        shown = []

        def show(**values):
            while shown:
                plt.close(shown.pop())
            shown.append(self.draw(**values))
            if isinstance(shown[0].canvas, ipywidgets.DOMWidget):  # ipympl: the canvas is a widget
                plt.show()  # display it here, inside the output widget, and only here

        return ipywidgets.interactive(show, **self.controls())

    def sample_calls(self):
        """Keyword arguments for draw: all defaults, then each control at its extremes."""
        controls = self.controls()
        defaults = {name: control.value for name, control in controls.items()}
        calls = [defaults]
        for name, control in controls.items():
            for value in _extremes(control):
                calls.append({**defaults, name: value})
        return calls


def _extremes(control):
    if isinstance(control.value, bool):
        return [not control.value]
    if hasattr(control, "min") and hasattr(control, "max"):
        return [control.min, control.max]
    if hasattr(control, "options"):
        options = list(control.options)
        return [o[1] if isinstance(o, tuple) else o for o in (options[0], options[-1])]
    return []


def _slider(value, low, high, step, description):
    import ipywidgets

    return ipywidgets.FloatSlider(
        value=value, min=low, max=high, step=step, description=description, continuous_update=True
    )


def _complex_rotation_controls():
    import numpy as np

    return {"angle": _slider(np.pi / 6, -np.pi, np.pi, np.pi / 36, "θ (rad)")}


def _product_controls():
    import ipywidgets

    return {
        "p_text": ipywidgets.Text(value="i", description="p =", continuous_update=False),
        "q_text": ipywidgets.Text(value="j", description="q =", continuous_update=False),
    }


def _rotation_controls():
    return {
        "axis_x": _slider(1.0, -1.0, 1.0, 0.1, "axis x"),
        "axis_y": _slider(1.0, -1.0, 1.0, 0.1, "axis y"),
        "axis_z": _slider(1.0, -1.0, 1.0, 0.1, "axis z"),
        "angle_degrees": _slider(120.0, -360.0, 360.0, 5.0, "angle (°)"),
    }


def _euler_explorer_controls():
    import ipywidgets

    from .euler import SEQUENCES

    return {
        "seq": ipywidgets.Dropdown(options=list(SEQUENCES), value="ZYX", description="convention"),
        "first": _slider(30.0, -180.0, 180.0, 5.0, "first (°)"),
        "second": _slider(20.0, -90.0, 180.0, 5.0, "second (°)"),
        "third": _slider(10.0, -180.0, 180.0, 5.0, "third (°)"),
    }


def _gimbal_controls():
    return {
        "yaw": _slider(30.0, -180.0, 180.0, 5.0, "yaw (°)"),
        "pitch": _slider(-70.0, -90.0, 90.0, 5.0, "pitch (°)"),
        "roll": _slider(20.0, -180.0, 180.0, 5.0, "roll (°)"),
    }


def _local_turn_controls():
    return {
        "pitch": _slider(-90.0, -90.0, 90.0, 5.0, "pitch (°)"),
        "turn": _slider(45.0, 0.0, 180.0, 5.0, "yaw by (°)"),
    }


def _interpolation_controls():
    import ipywidgets

    return {
        "pair": ipywidgets.Dropdown(options=list(plotting.INTERPOLATION_PRESETS), value="half turn about z (180°)", description="from → to"),
        "t": _slider(0.25, 0.0, 1.0, 0.01, "t"),
        "shortest": ipywidgets.Checkbox(value=True, description="shortest path"),
    }


def _composition_controls():
    import ipywidgets

    return {
        "order": ipywidgets.Dropdown(options=list(plotting.COMPOSITION_ORDERS), value="T R S", description="order"),
        "angle_degrees": _slider(60.0, -180.0, 180.0, 5.0, "R: turn (°)"),
        "move_x": _slider(1.5, -2.0, 2.0, 0.1, "T: move x"),
        "scale_x": _slider(2.0, 0.25, 3.0, 0.05, "S: stretch x"),
    }


def _half_turn_controls():
    import ipywidgets

    return {"angle_degrees": ipywidgets.Dropdown(options=[90.0, 170.0, 179.0, 179.9, 179.99, 179.999, 179.9999, 180.0], value=179.99, description="angle (°)")}


def _fly_through_controls():
    return {
        "yaw": _slider(0.0, -180.0, 180.0, 5.0, "yaw (°)"),
        "pitch": _slider(0.0, -89.0, 89.0, 1.0, "pitch (°)"),
        "roll": _slider(0.0, -180.0, 180.0, 5.0, "roll (°)"),
        "forward": _slider(2.0, -4.0, 10.0, 0.25, "forward"),
    }


def _camera_yaw_controls():
    return {"yaw_change": _slider(40.0, -180.0, 180.0, 5.0, "yaw by (°)")}


def _mouse_loop_controls():
    import ipywidgets

    return {"kind": ipywidgets.Dropdown(options=list(TRACKBALLS), value="naive", description="trackball")}


DEMOS = {
    "complex_rotation": Demo(plotting.draw_complex_rotation, _complex_rotation_controls),
    "product": Demo(plotting.draw_product, _product_controls),
    "rotation": Demo(plotting.draw_rotation, _rotation_controls),
    "euler_explorer": Demo(plotting.draw_euler_explorer, _euler_explorer_controls),
    "gimbal": Demo(plotting.draw_gimbal, _gimbal_controls),
    "local_turns": Demo(plotting.draw_local_turns, _local_turn_controls),
    "interpolation": Demo(plotting.draw_interpolation, _interpolation_controls),
    "fly_through": Demo(plotting.draw_fly_through, _fly_through_controls),
    "camera_yaw": Demo(plotting.draw_euler_versus_quaternion_camera, _camera_yaw_controls),
    "mouse_loop": Demo(plotting.draw_mouse_loop, _mouse_loop_controls),
    "composition": Demo(plotting.draw_composition, _composition_controls),
    "near_half_turn": Demo(plotting.draw_near_half_turn, _half_turn_controls),
}


def complex_rotation():
    """Chapter 1: an angle slider turning the letter F by e^{iθ}."""
    return DEMOS["complex_rotation"].widget()


def product():
    """Chapter 2: type two quaternions, see p q, q p, and the cell of Hamilton's table."""
    return DEMOS["product"].widget()


def rotation():
    """Chapter 3: axis and angle sliders turning the aircraft, by q and by −q."""
    return DEMOS["rotation"].widget()


def euler_explorer():
    """Chapter 4: a convention dropdown and three angle sliders driving the aircraft."""
    return DEMOS["euler_explorer"].widget()


def gimbal():
    """Chapter 5: yaw, pitch and roll sliders turning three nested rings, with det J."""
    return DEMOS["gimbal"].widget()


def local_turns():
    """Chapter 5: yaw by an Euler angle and by a local quaternion turn, side by side."""
    return DEMOS["local_turns"].widget()


def interpolation():
    """Chapter 6: lerp, nlerp and slerp between two orientations, with a t slider."""
    return DEMOS["interpolation"].widget()


def fly_through():
    """Chapter 7: roll, yaw, pitch and forward sliders flying the camera through a scene."""
    return DEMOS["fly_through"].widget()


def camera_yaw():
    """Chapter 7: an Euler camera and a quaternion camera looking straight up, yawing."""
    return DEMOS["camera_yaw"].widget()


def composition():
    """Chapter 9: T, R and S composed in a chosen order, on the letter F."""
    return DEMOS["composition"].widget()


def near_half_turn():
    """Chapter 10: matrix to quaternion near 180°, the naive formula against Shepperd's."""
    return DEMOS["near_half_turn"].widget()


#: Larger type and wider controls for a projector (presenter mode, ``make demo``).
PRESENTER_CSS = """
<style>
  :root {
    --jp-widgets-font-size: 20px;
    --jp-widgets-inline-width: 700px;
    --jp-widgets-inline-label-width: 200px;
    --jp-widgets-inline-height: 40px;
    --jp-content-font-size1: 22px;
  }
  body, .jp-RenderedHTMLCommon, .jp-RenderedMarkdown { font-size: 22px !important; }
  .jp-RenderedHTMLCommon h1 { font-size: 40px !important; }
</style>
"""


def presenter_mode():
    """Big fonts for a projector: larger figure text, and CSS for the page and the controls."""
    import matplotlib
    from IPython.display import HTML

    matplotlib.rcParams.update({"font.size": 15, "axes.titlesize": 16, "figure.dpi": 110})
    return HTML(PRESENTER_CSS)


def mouse_loop():
    """Chapter 8: what a closed mouse loop leaves behind, for each trackball mapping."""
    return DEMOS["mouse_loop"].widget()


class TrackballDemo:
    """Drag the aircraft with the mouse (chapter 8). Needs ``%matplotlib widget`` (ipympl).

    Mouse events arrive in figure pixels with y growing upward; the trackballs take
    screen points with y growing downward, so y is flipped here, once. "spin on" turns
    the aircraft on by the angular velocity the last drag left, for one second.
    """

    def __init__(self, kind="ArcBall (Shoemake)"):
        import ipywidgets
        import matplotlib.pyplot as plt

        with plt.ioff():
            self.figure = plt.figure(figsize=(5, 5))
        self.axes = self.figure.add_subplot(projection="3d")
        self.axes.disable_mouse_rotation()  # our trackball turns it, not mplot3d's
        self.kind = ipywidgets.Dropdown(options=list(TRACKBALLS), value=kind, description="trackball")
        self.spin_button = ipywidgets.Button(description="spin on")
        self.spin_button.on_click(lambda _: self.spin(1.0))
        self.rotation = plotting.IDENTITY_ROTATION
        self.ball = None
        canvas = self.figure.canvas
        if hasattr(canvas, "toolbar_visible"):  # ipympl: the drag is ours, not pan or zoom
            canvas.toolbar_visible = canvas.header_visible = canvas.footer_visible = canvas.resizable = False
        canvas.mpl_connect("button_press_event", self.press)
        canvas.mpl_connect("motion_notify_event", self.drag)
        canvas.mpl_connect("button_release_event", self.release)
        self.redraw()

    def _screen_point(self, event):
        return (event.x, self.figure.bbox.height - event.y)

    def press(self, event):
        width, height = self.figure.bbox.width, self.figure.bbox.height
        self.ball = TRACKBALLS[self.kind.value]((width / 2, height / 2), 0.45 * min(width, height), initial=self.rotation)
        self.ball.push(self._screen_point(event))

    def drag(self, event):
        if self.ball is None or event.button is None:
            return
        self.rotation = self.ball.move(self._screen_point(event))
        self.redraw()

    def release(self, event):
        if self.ball is not None:
            self.rotation = self.ball.release(self._screen_point(event))
            self.redraw()

    def spin(self, seconds):
        if self.ball is not None:
            self.rotation = self.ball.spin(seconds)
            self.redraw()

    def redraw(self):
        plotting.draw_trackball_view(self.axes, self.rotation)
        self.figure.canvas.draw_idle()

    def _ipython_display_(self):
        """The controls, then the live figure, each displayed on its own.

        ipympl stores a still image of a canvas that is displayed by itself (not one
        inside a box), and the exported pages of the static site show that image.
        """
        import ipywidgets
        from IPython.display import display

        display(ipywidgets.HBox([self.kind, self.spin_button]), self.figure.canvas)


def trackball(kind="ArcBall (Shoemake)"):
    """Chapter 8: the aircraft, turned by dragging it with the mouse (needs %matplotlib widget)."""
    return TrackballDemo(kind)
