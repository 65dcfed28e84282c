"""Time every live demo of the course, headlessly: what the kernel does for one slider move.

For each demo of every chapter's course module (its ``DEMOS``), redraw its persistent
figure with each of its sample arguments (defaults and extremes) several times, as the
live demo's render thread does: with a picture, ``show`` and only the moving artists drawn
over the still pixels (the picture drawn again, whole, when a control that is not moving
changed); without one, the drawing function and a whole draw. Then the PNG the demo's image
receives. (Sample calls jump between extremes, which draws the picture again more often than
a drag does.) Prints the median and 95th percentile of
the drawing and render, and the median with the PNG. Target: the median with the PNG
under 100 ms, which leaves the browser its share of benchmarks/latency.py's 100 ms.
A benchmark, not a test.

    python benchmarks/widgets.py [repeats]
"""

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import importlib

import matplotlib.pyplot as plt
import numpy as np

from quatedu.course import CHAPTERS, mouse_trackball
from quatedu.course.demo import png_of_canvas

TARGET_SECONDS = 0.100
# the chapters' figure style, as the notebooks load it
matplotlib.rc_file(Path(__file__).resolve().parent.parent / "notebooks" / "matplotlibrc")


def time_demo(demo, repeats):
    """Seconds per redraw: (draw into the figure and render it), and (that and the PNG).

    As the live demo's render thread does it: into its widget's figure (through the demo's
    picture, when it has one: only what moved is drawn again).
    """
    widget = demo.widget()  # (which draws its first image at once)
    drawn, encoded = [], []
    for _ in range(repeats):
        for values in demo.sample_calls():
            start = time.perf_counter()
            widget.draw_frame(values)
            drawn.append(time.perf_counter() - start)
            png_of_canvas(widget.figure)
            encoded.append(time.perf_counter() - start)
    return drawn, encoded


def main(repeats):
    print(f"redraw = drawing into the demo's figure plus rendering it; target: median with PNG < {TARGET_SECONDS * 1e3:.0f} ms")
    print(f"{'demo':<20} {'median':>9} {'95th pct':>9} {'with PNG':>9}")
    demos = {}
    for chapter in CHAPTERS:
        demos.update(importlib.import_module(f"quatedu.course.{chapter}").DEMOS)
    for name, demo in sorted(demos.items()):
        drawn, encoded = time_demo(demo, repeats)
        flag = "" if np.median(encoded) < TARGET_SECONDS else "  <- over target"
        print(
            f"{name:<20} {np.median(drawn) * 1e3:7.1f}ms {np.percentile(drawn, 95) * 1e3:7.1f}ms"
            f" {np.median(encoded) * 1e3:7.1f}ms{flag}"
        )


def time_trackball_drag(moves=20):
    """Chapter 12's mouse demo: seconds per drag step (the trackball, then the redraw, without the PNG ipympl makes)."""
    from matplotlib.backend_bases import MouseButton, MouseEvent

    def mouse(name, x, y):
        canvas.callbacks.process(name, MouseEvent(name, canvas, x, y, button=MouseButton.LEFT))

    demo = mouse_trackball.TrackballDemo()
    canvas = demo.figure.canvas
    x, y = demo.figure.bbox.width / 2, demo.figure.bbox.height / 2
    mouse("button_press_event", x, y)
    times = []
    for step in range(1, moves + 1):
        start = time.perf_counter()
        mouse("motion_notify_event", x + 5 * step, y + 2 * step)
        demo.renderer.wait(10)  # the aircraft alone drawn again, on the demo's own thread, as each drag step is
        times.append(time.perf_counter() - start)
    plt.close(demo.figure)
    return times


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
    drag = time_trackball_drag()
    print(f"{'trackball drag':<20} {np.median(drag) * 1e3:7.1f}ms {np.percentile(drag, 95) * 1e3:7.1f}ms")
