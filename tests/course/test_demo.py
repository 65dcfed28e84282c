"""The Demo machinery shared by the chapters: a live demo keeps up with a hand."""

import gc
import threading
import time
import weakref

import ipywidgets

from quatedu.course.demo import Demo, LatestOnly, slider


def test_a_fast_drag_drops_stale_values_and_ends_on_the_latest():
    done, release = [], threading.Event()

    def slow(values):
        release.wait(5)  # the first call blocks while the drag goes on
        done.append(values)

    worker = LatestOnly(slow)
    for value in range(50):
        worker.submit(value)
    release.set()
    assert worker.wait(10)
    assert done[-1] == 49
    assert len(done) <= 3  # the one under way, perhaps one more, the latest: no backlog


def _line_demo():
    """A demo of one slider, angle, drawn as a line rising to it."""

    def draw(angle, figure=None):
        from quatedu.course.demo import panels

        fig, ax = panels(figure, (3, 2), None)
        ax.plot([0, 1], [0, angle])
        ax.set_ylim(-1, 1)
        return fig

    return Demo(draw, lambda: {"angle": slider(0.0, -1.0, 1.0, 0.1, "angle")})


def test_a_live_demo_shows_its_first_image_at_once_and_a_new_one_for_a_change():
    widget = _line_demo().widget()
    first = bytes(widget.image.value)
    assert first.startswith(b"\x89PNG")
    widget.controls["angle"].value = 0.5
    assert widget.renderer.wait(10)
    assert bytes(widget.image.value) != first
    assert widget.message.value == ""
    assert not any(isinstance(child, ipywidgets.Output) for child in widget.children)  # nbclient#312


def test_a_change_returns_only_once_its_picture_is_sent():
    # The kernel says it is idle when the change's handler returns: the picture is sent before
    # that, so JupyterLab's redraw at idle does not hold it back, and ipywidgets sends the next
    # value of a drag only after it.
    widget = _line_demo().widget()
    for angle in (0.5, -0.3, 0.9):
        before = bytes(widget.image.value)
        widget.controls["angle"].value = angle
        assert bytes(widget.image.value) != before  # no waiting here: the change itself waited


def test_a_live_demo_leaves_what_the_kernel_held_out_of_later_collections():
    held_before = [[]]  # a container the collector tracks, made before the demo
    widget = _line_demo().widget()
    tracked = gc.get_objects()  # every generation but the permanent one
    assert not any(obj is held_before for obj in tracked), "what the kernel held before the demo was not frozen"
    assert not any(obj is widget.figure for obj in tracked), "the demo's own figure was not frozen"

    class Node:
        pass

    node = Node()
    node.me = node  # garbage in a cycle, made after the demo: later collections still find it
    alive = weakref.ref(node)
    del node
    gc.collect()
    assert alive() is None


def test_work_that_waits_for_itself_goes_on():
    answers = []
    worker = LatestOnly(lambda values: answers.append(worker.wait()))  # no timeout: it would hang
    worker.submit(1)
    assert worker.wait(10)
    assert answers == [False]


def test_an_error_in_a_redraw_is_shown_in_the_demo():
    def draw(angle, figure=None):
        from quatedu.course.demo import panels

        if angle > 0:
            raise ValueError("no positive angles here")
        return panels(figure, (3, 2), None)[0]

    widget = Demo(draw, lambda: {"angle": slider(0.0, -1.0, 1.0, 0.1, "angle")}).widget()
    widget.controls["angle"].value = 0.5
    assert widget.renderer.wait(10)
    time.sleep(0.05)
    assert "no positive angles here" in widget.message.value


def test_the_demo_png_holds_exactly_the_pixels_agg_rendered():
    import io

    import numpy as np
    import PIL.Image

    from quatedu.course.demo import new_figure, png_of_canvas

    figure = new_figure()
    axes = figure.add_subplot()
    axes.plot([0, 1], [0, 1], color="tab:orange")
    axes.set_title("a title")
    figure.canvas.draw()
    decoded = np.asarray(PIL.Image.open(io.BytesIO(png_of_canvas(figure))).convert("RGB"))
    assert np.array_equal(decoded, np.asarray(figure.canvas.buffer_rgba())[..., :3])


def _legend_drawing(colour="tab:orange", label="the path", where="upper left"):
    from quatedu.course.demo import panels

    def draw(t, figure=None):
        figure, (left, right) = panels(figure, (8, 4), None, "3d")
        left.plot([0, t], [0, t], color=colour, label=label)  # the data move, the entry does not
        left.legend(loc=where)
        right.plot([0, t], [0, 1], [0, 1], color="k", label="an edge")
        right.set(xlim=(0, 1), ylim=(0, 1), zlim=(0, 1))  # (a 3-D redraw sets its limits)
        for legend in list(figure.legends):  # a figure's legends outlive its axes' contents: go
            legend.remove()
        figure.legend(loc="lower center")
        return figure

    return draw


def _pixels(figure):
    import numpy as np

    figure.canvas.draw()
    return np.asarray(figure.canvas.buffer_rgba()).copy()


def test_a_redraw_puts_back_the_legend_it_asks_for_again():
    import numpy as np

    from quatedu.course.demo import new_figure

    draw = _legend_drawing()
    used = draw(0.2, figure=new_figure())
    legend, figure_legend = used.axes[0].get_legend(), used.legends[0]
    draw(0.7, figure=used)
    assert used.axes[0].get_legend() is legend and used.legends == [figure_legend]
    assert legend.axes is used.axes[0] and legend.get_figure(root=False) is used
    assert np.array_equal(_pixels(used), _pixels(draw(0.7, figure=new_figure())))
    used.axes[0].get_legend().remove()  # a kept legend can still be removed, as any other
    assert used.axes[0].get_legend() is None


def test_a_legend_that_would_say_or_look_different_is_made_anew():
    import numpy as np

    from quatedu.course.demo import new_figure

    used = new_figure()
    for changed in [{"colour": "tab:blue"}, {"label": "another path"}, {"where": "lower right"}]:
        _legend_drawing()(0.5, figure=used)
        before = used.axes[0].get_legend()
        draw = _legend_drawing(**changed)
        draw(0.5, figure=used)
        assert used.axes[0].get_legend() is not before, changed
        assert np.array_equal(_pixels(used), _pixels(draw(0.5, figure=new_figure()))), changed


def test_a_title_that_changes_keeps_the_place_a_whole_draw_gives_it():
    """Titles are placed again only when how low they reach changes, not when they widen."""
    import numpy as np

    from quatedu.course.demo import Layers, new_figure, panels

    def draw(title, figure=None):
        figure, axes = panels(figure, (4, 3), None)
        axes.plot([0, 1], [0, 1])
        axes.xaxis.tick_top()  # tick labels above the axes: the title is lifted clear of them
        axes.set_title(title)
        return figure

    live = new_figure()
    layers = Layers(live)
    for title in ["a", "a much wider title, (with) brackets: 1.234", "two\nlines", r"$\sum_{i=0}^{n} x_i$ reaches lower", "q"]:
        draw(title, figure=live)
        layers.render()
        assert np.array_equal(np.asarray(live.canvas.buffer_rgba()), _pixels(draw(title, figure=new_figure()))), title
