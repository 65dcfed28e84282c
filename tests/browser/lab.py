"""Driving JupyterLab and the course's live demos in the browser, as a learner does.

Shared by the browser tests and benchmarks/latency.py: open a notebook in a fresh
workspace, Run All, find each live demo (``.quatedu-demo``: controls above an image),
move its first control and wait until its image has new pixels on the screen.
"""

import json
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DEMO = ".quatedu-demo"
DEMO_IMAGE = "img.widget-image"


def notebooks_with_demos(folder="notebooks"):
    """The notebooks of ``folder`` whose code calls a chapter demo (``*_demo()``)."""
    found = []
    for path in sorted((ROOT / folder).glob("*.ipynb")):
        code = "\n".join("".join(c["source"]) for c in json.loads(path.read_text())["cells"] if c["cell_type"] == "code")
        if "_demo(" in code:
            found.append(path.name)
    return found


def open_notebook(page, lab, name, folder="notebooks"):
    workspace = uuid.uuid4().hex  # a fresh workspace: Lab restores no tabs from earlier tests
    page.goto(f"{lab.base}/lab/workspaces/{workspace}/tree/{folder}/{name}?reset&token={lab.token}")
    page.wait_for_function("window.jupyterapp && window.jupyterapp.shell.currentWidget", timeout=60_000)
    page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=60_000)
    page.wait_for_function(
        "() => { const w = window.jupyterapp.shell.currentWidget;"
        " return w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel"
        " && w.sessionContext.session.kernel.connectionStatus === 'connected'"
        " && w.sessionContext.session.kernel.status === 'idle'; }",
        timeout=60_000,
    )


def run_all(page, timeout_ms=180_000):
    page.evaluate("window.jupyterapp.commands.execute('notebook:run-all-cells')")
    page.wait_for_function(
        "() => { const w = window.jupyterapp.shell.currentWidget; const cells = w.content.widgets;"
        " const code = cells.filter(c => c.model.type === 'code');"
        " return w.sessionContext.session.kernel.status === 'idle'"
        " && code.every(c => c.model.executionCount !== null); }",
        timeout=timeout_ms,
    )
    page.wait_for_timeout(1500)  # let the last widget views render


# The course's Lab leaves out Lab's busy favicon (Makefile, LABCONFIG): without that, the tab's
# icon would swap between hourglass and logo at every step of a demo.
_WATCH_TAB_ICON = """() => {
  window.__tabIconChanges = 0;
  const icon = node => node.nodeType === 1 && node.matches('link.favicon');
  new MutationObserver(changes => {
    window.__tabIconChanges += changes.filter(change => icon(change.target)
      || [...change.addedNodes, ...change.removedNodes].some(icon)).length;
  }).observe(document.head, {subtree: true, childList: true, attributes: true, attributeFilter: ['rel']});
}"""


def watch_the_tab_icon(page):
    page.evaluate(_WATCH_TAB_ICON)


def tab_icon_changes(page):
    """How often the page's icon links changed since ``watch_the_tab_icon``."""
    return page.evaluate("() => window.__tabIconChanges")


def shut_down_kernel(page):
    page.evaluate("window.jupyterapp.shell.currentWidget.sessionContext.shutdown()")


def error_outputs(page):
    return page.eval_on_selector_all(
        ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr'],"
        " .jp-OutputArea-output[data-mime-type='application/vnd.jupyter.error'],"
        f" {DEMO} pre",  # a live demo shows a redraw's error inside itself
        "nodes => nodes.map(n => n.innerText.slice(0, 500))",
    )


def demos(page):
    return page.locator(DEMO).all()


def control_kind(demo):
    """What a learner moves first in this demo: 'slider', 'dropdown' or 'text'."""
    if demo.locator(".noUi-handle").count():
        return "slider"
    if demo.locator("select").count():
        return "dropdown"
    return "text"


# Installed before a step: the time from the learner's input (key or change) to the
# moment the demo's image shows new pixels (its source changed, decoded, then painted).
_ARM = """demo => {
  const image = demo.querySelector('img.widget-image');
  const before = image.src;
  let start = null;
  const began = () => { if (start === null) start = performance.now(); };
  demo.addEventListener('keydown', began, {capture: true, once: true});
  demo.addEventListener('change', began, {capture: true, once: true});
  window.__demoChanged = new Promise(resolve => {
    const watch = new MutationObserver(() => {
      if (image.src === before) return;
      watch.disconnect();
      image.decode().catch(() => null).then(() => requestAnimationFrame(() => resolve(performance.now() - start)));
    });
    watch.observe(image, {attributes: true, attributeFilter: ['src']});
  });
}"""


def step(page, demo, kind, forward=True):
    """Move the demo's first control one step; return milliseconds until its image changed."""
    demo.locator(DEMO_IMAGE).first.wait_for(timeout=30_000)
    page.evaluate(_ARM, demo.element_handle())
    if kind == "slider":
        handle = demo.locator(".noUi-handle").first
        handle.focus()
        page.keyboard.press("ArrowRight" if forward else "ArrowLeft")
    elif kind == "dropdown":
        select = demo.locator("select").first
        options = select.locator("option").all_inner_texts()
        current = select.evaluate("s => s.options[s.selectedIndex].text")
        select.select_option(label=options[(options.index(current) + (1 if forward else -1)) % len(options)])
    else:
        box = demo.locator("input[type=text]").first
        box.fill("1 + 2i" if box.input_value() != "1 + 2i" else "-k")  # a new value each time
        box.press("Enter")
    return page.evaluate("() => Promise.race([window.__demoChanged,"
                         " new Promise(r => setTimeout(() => r(null), 30000))])")


def direction_away_from_the_end(demo, kind):
    if kind != "slider":
        return True
    handle = demo.locator(".noUi-handle").first
    return handle.get_attribute("aria-valuenow") != handle.get_attribute("aria-valuemax")


def nudge_and_wait(page, demo):
    """One step of the demo's first control, away from an end; ms until new pixels, or None."""
    kind = control_kind(demo)
    demo.scroll_into_view_if_needed()
    return step(page, demo, kind, forward=direction_away_from_the_end(demo, kind))
