"""Every chapter with a widget, opened in JupyterLab in a real browser, as a learner would.

Run All, wait for the kernel, then: no error output, no "Loading widget…", every slider
drawn, every demo's first control, moved as a learner does, changes its image (and the
tab's icon stays as it was: the course's Lab has no busy favicon), and every jshtml animation
has its controls and changes its image on "Next frame". Screenshots go to
tests/browser/screenshots/. Chapters are found automatically: any notebook that calls
a chapter demo (``*_demo()``) is tested.
"""

from pathlib import Path

import pytest
from lab import (
    DEMO,
    DEMO_IMAGE,
    error_outputs,
    notebooks_with_demos,
    nudge_and_wait,
    open_notebook,
    run_all,
    shut_down_kernel,
    tab_icon_changes,
    watch_the_tab_icon,
)
from mouse import drag_across

BROKEN_WIDGET_TEXTS = ("Loading widget", "Error displaying widget", "Model not found")


@pytest.mark.parametrize("name", notebooks_with_demos())
def test_chapter_runs_and_its_widgets_respond(page, lab, screenshots, name):
    open_notebook(page, lab, name)
    watch_the_tab_icon(page)
    run_all(page)
    assert error_outputs(page) == [], f"{name} shows error output"
    text = page.inner_text(".jp-Notebook")
    for broken in BROKEN_WIDGET_TEXTS:
        assert broken not in text, f"{name} shows {broken!r}"
    assert page.locator(DEMO).count() >= 1, f"{name}: no demo rendered"
    for slider in page.locator(".widget-slider").all():
        assert slider.locator(".noUi-handle").count() == 1, f"{name}: a slider without its handle"

    for demo in page.locator(DEMO).all():  # each demo answers its first control with a new image
        demo.locator(DEMO_IMAGE).first.wait_for(timeout=30_000)
        assert nudge_and_wait(page, demo) is not None, f"{name}: moving a demo's first control did not change its image"
        assert error_outputs(page) == [], f"{name}: moving a control shows an error"
    assert tab_icon_changes(page) == 0, (
        f"{name}: the tab's icon changed while the kernel worked; `make test` and `make lab` run Lab"
        " without its busy favicon (Makefile, LABCONFIG)")

    for animation in page.locator(".animation").all():
        assert animation.locator(".anim-controls button").count() >= 8, f"{name}: animation controls missing"
        image = animation.locator("img").first
        before = image.get_attribute("src")
        next_frame = animation.locator("button[title='Next frame']")
        next_frame.scroll_into_view_if_needed()
        # JupyterLab spends the first click on an inactive cell selecting it, so a learner
        # may need a second click: allow exactly that, no more
        for _ in range(2):
            next_frame.click()
            page.wait_for_timeout(300)
            if image.get_attribute("src") != before:
                break
        assert image.get_attribute("src") != before, f"{name}: 'Next frame' did not change the image"

    page.screenshot(path=str(screenshots / f"{Path(name).stem}.png"), full_page=False)
    shut_down_kernel(page)  # free its kernel


def test_a_mouse_drag_turns_the_trackball_object(page, lab, screenshots):
    open_notebook(page, lab, "12-trackball.ipynb")
    run_all(page)
    canvas = page.locator(".jupyter-matplotlib canvas").first  # the trackball: the first figure
    canvas.wait_for(timeout=30_000)
    canvas.scroll_into_view_if_needed()
    page.wait_for_timeout(1000)
    before = canvas.screenshot()
    drag_across(page, canvas)
    page.wait_for_timeout(2000)  # the kernel redraws and ipympl sends the new image
    assert canvas.screenshot() != before, "dragging did not turn the object"
    assert error_outputs(page) == []
    canvas.screenshot(path=str(screenshots / "12-trackball-drag.png"))
    shut_down_kernel(page)


def test_the_mouse_loop_selector_redraws_its_image_and_adds_no_figure(page, lab):
    # under %matplotlib widget a pyplot figure would show itself as a canvas under some cell
    open_notebook(page, lab, "12-trackball.ipynb")
    run_all(page)
    demo = page.locator(DEMO).filter(has=page.locator("select")).first
    demo.locator(DEMO_IMAGE).first.wait_for(timeout=30_000)
    figures_on_the_page = page.locator(".jupyter-matplotlib").count()
    for _ in range(3):
        assert nudge_and_wait(page, demo) is not None, "choosing another trackball did not redraw the mouse-loop figure"
    assert demo.locator(DEMO_IMAGE).count() == 1
    assert page.locator(".jupyter-matplotlib").count() == figures_on_the_page, "a redraw left a stray figure"
    assert error_outputs(page) == []
    shut_down_kernel(page)
