"""Every demo's drawing function draws, headlessly, at its defaults and at the extremes."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from quatedu import plotting, widgets


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


@pytest.mark.parametrize("name", sorted(widgets.DEMOS))
def test_demo_draws_at_defaults_and_extremes(name):
    demo = widgets.DEMOS[name]
    for values in demo.sample_calls():
        figure = demo.draw(**values)
        assert figure.axes and any(ax.has_data() or ax.texts or ax.tables for ax in figure.axes)
        plt.close(figure)


@pytest.mark.parametrize("name", sorted(widgets.DEMOS))
def test_demo_builds_a_widget_with_its_controls(name):
    widget = getattr(widgets, name)()
    assert len(widget.children) == len(widgets.DEMOS[name].controls()) + 1  # controls + output


def test_each_redraw_closes_the_figure_before_it():
    # the inline backend closes figures itself; with %matplotlib widget nothing else would
    widget = widgets.mouse_loop()
    for kind in list(widgets.TRACKBALLS) * 3:
        widget.children[0].value = kind
    assert len(plt.get_fignums()) == 1


def test_the_figure_changes_with_the_slider():
    first = plotting.draw_complex_rotation(0.0)
    second = plotting.draw_complex_rotation(1.0)
    first.canvas.draw()
    second.canvas.draw()
    assert first.canvas.buffer_rgba().tobytes() != second.canvas.buffer_rgba().tobytes()


def test_product_highlights_the_table_cell_and_reports_typos():
    figure = plotting.draw_product("i", "j")
    table = figure.axes[0].tables[0]
    assert table[2, 2].get_facecolor()[:3] != (1.0, 1.0, 1.0)  # row i (2nd data row), column j
    assert "k" in table[2, 2].get_text().get_text()
    figure = plotting.draw_product("i", "jx")
    assert any("could not read" in t.get_text() for t in figure.axes[1].texts)


def test_rotation_with_a_zero_axis_still_draws():
    assert plotting.draw_rotation(0, 0, 0, 45).axes


def test_trackball_demo_turns_the_aircraft_on_a_real_matplotlib_drag():
    from matplotlib.backend_bases import MouseButton, MouseEvent

    demo = widgets.TrackballDemo()
    canvas = demo.figure.canvas
    width, height = demo.figure.bbox.width, demo.figure.bbox.height
    start, end = (width / 2, height / 2), (width / 2 + 60, height / 2 + 20)
    MouseEvent("button_press_event", canvas, *start, button=MouseButton.LEFT)._process()
    MouseEvent("motion_notify_event", canvas, *end, button=MouseButton.LEFT)._process()
    MouseEvent("button_release_event", canvas, *end, button=MouseButton.LEFT)._process()
    assert not np.allclose(demo.rotation, [1, 0, 0, 0])
    # dragging right carries the point of the ball facing you (+z) to the right (+x)
    assert plotting.rotation.rotate(demo.rotation, [0, 0, 1])[0] > 0
    demo.spin(0.1)
