"""What a learner waits for: from one step of a demo's control to new pixels, in the browser.

For every live demo of the chapters (in JupyterLab) and of the presenter pages (in
Voilà), in Debian's chromium: Run All (or load the page), then step the demo's first
control (a slider by one arrow key, a dropdown to its next option, a text box to a new
quaternion and Enter) STEPS times, and time each step from the key or change event to
the moment the demo's image has been replaced, decoded and painted. Then a drag: BURST
arrow keys 20 ms apart, timed from the last key to the last new image (a backlog would
show here as a time that grows with BURST). On chapter 12's trackball (an ipympl canvas)
STEPS steps of a mouse drag, each from the mousemove to the next picture drawn on the
canvas, painted. Prints a table of medians and worsts, and beside each row (host) how long
this machine took for one fixed piece of pure Python work just before it: when the host
runs slower, every time in that row is slower too. Before each demo it waits until the
machine is quiet and its host runs at its usual speed (a virtual machine's host has slow
stretches lasting minutes); a row it had to measure in a slow stretch says so, and at
the end it lists the rows measured while the host ran slower than its fastest in the run.
Targets: median ≤ 100 ms, worst ≤ 250 ms. A benchmark, not a test.

    python benchmarks/latency.py [chapter or page names...]     (make latency)

Run it from the repository root with nothing else busy: on two cores every other
process shows up in the worst column.
"""

import os
import secrets
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "tests"), str(ROOT / "tests" / "browser")]

from lab import (  # noqa: E402
    control_kind,
    demos,
    direction_away_from_the_end,
    notebooks_with_demos,
    open_notebook,
    run_all,
    shut_down_kernel,
    step,
)
from servers import CHROMIUM, CHROMIUM_ARGS, Server, free_port, jupyter_environment, root_flag  # noqa: E402

STEPS = 12
BURST = 10
TARGET_MEDIAN_MS, TARGET_WORST_MS = 100, 250
QUIET = 0.10  # of both cores' time busy: what wait_until_quiet waits for
HOST_SLOWER = 1.25  # host_ms this much above the fastest this run has seen: a slow stretch
HOST_PATIENCE = 90.0  # seconds to wait for a slow stretch to end before measuring anyway


class Row(NamedTuple):
    """One demo's measurement: its steps' times (ms, None for a step that never redrew), the
    drag burst's result (sliders only), and the host's speed just before it."""

    where: str
    number: int
    kind: str
    times: list
    burst: dict | None
    host: float
    slow: bool


# the times of the image's changes after a burst of keys, until it has been quiet for a while
_BURST = """async ([demo, presses, quietMs]) => {
  const image = demo.querySelector('img.widget-image');
  const handle = demo.querySelector('.noUi-handle');
  let changes = 0, last = performance.now();
  const watch = new MutationObserver(() => { changes += 1; last = performance.now(); });
  watch.observe(image, {attributes: true, attributeFilter: ['src']});
  const key = handle.getAttribute('aria-valuenow') === handle.getAttribute('aria-valuemax') ? 'ArrowLeft' : 'ArrowRight';
  handle.focus();
  let lastKey = 0;
  for (let n = 0; n < presses; n++) {
    handle.dispatchEvent(new KeyboardEvent('keydown', {key, bubbles: true}));
    lastKey = performance.now();
    await new Promise(r => setTimeout(r, 20));
  }
  while (performance.now() - last < quietMs || changes === 0) await new Promise(r => setTimeout(r, 50));
  watch.disconnect();
  return {settle: last - lastKey, images: changes, value: handle.getAttribute('aria-valuenow')};
}"""


# Installed once per page: when each visible ipympl canvas last had a new picture drawn on it,
# and the drag steps waiting for one
_WATCH_CANVASES = """() => {
  if (window.__canvasDrawn) return;
  window.__canvasDrawn = new Map();
  window.__canvasWaiters = [];
  const drawImage = CanvasRenderingContext2D.prototype.drawImage;
  CanvasRenderingContext2D.prototype.drawImage = function (...args) {
    const result = drawImage.apply(this, args);
    if (this.canvas.isConnected) {
      const now = performance.now();
      window.__canvasDrawn.set(this.canvas, now);
      window.__canvasWaiters = window.__canvasWaiters.filter(waiter => !waiter(this.canvas, now));
    }
    return result;
  };
}"""

# One step of a mouse drag on an ipympl canvas (the button already down): from the mousemove
# to the next picture drawn on that canvas, painted
_ARM_DRAG = """canvas => {
  window.__dragDone = new Promise(resolve => {
    let start = null;
    canvas.parentElement.addEventListener('mousemove', () => { if (start === null) start = performance.now(); },
                                          {capture: true, once: true});
    window.__canvasWaiters.push((drawnOn, when) => {
      if (drawnOn !== canvas || start === null || when < start) return false;
      requestAnimationFrame(() => resolve(performance.now() - start));
      return true;
    });
    setTimeout(() => resolve(null), 30000);
  });
}"""


def measure_drags(page, where):
    """The ipympl canvases of the page (chapter 12's trackball): STEPS mouse-drag steps each."""
    rows = []
    page.evaluate(_WATCH_CANVASES)
    # each figure's picture is the first canvas of its canvas div (the second, on top, takes the mouse)
    canvases = page.locator(".jupyter-matplotlib-canvas-div > canvas:first-child").all()
    for number, canvas in enumerate(canvases, 1):
        canvas.scroll_into_view_if_needed()
        page.wait_for_timeout(500)
        box = canvas.bounding_box()
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        host, slow = wait_for_usual_speed(f"{where} #{number} drag")
        page.mouse.move(x, y)
        page.mouse.down()
        times = []
        for n in range(STEPS):
            page.evaluate(_ARM_DRAG, canvas.element_handle())
            page.mouse.move(x + 6 * (n + 1), y + 2 * (n + 1))
            times.append(page.evaluate("() => window.__dragDone"))
            page.wait_for_timeout(300)  # past ipympl's 33 ms throttle of mouse moves
        page.mouse.up()
        page.wait_for_timeout(500)
        before = canvas.evaluate("c => window.__canvasDrawn.get(c)")
        page.wait_for_timeout(1000)
        if canvas.evaluate("c => window.__canvasDrawn.get(c)") != before:  # its times would mean nothing
            print(f"{where}: the canvas keeps drawing with the mouse still", flush=True)
        rows.append(Row(where, number, "drag", times, None, host, slow))
        print(_row(rows[-1]), flush=True)
    return rows


def _busy_fraction(seconds):
    """The share of both cores' time spent busy (anything but idle and iowait) over ``seconds``."""

    def sample():
        fields = [int(n) for n in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
        return sum(fields), fields[3] + fields[4]

    (total0, idle0) = sample()
    time.sleep(seconds)
    (total1, idle1) = sample()
    return 1 - (idle1 - idle0) / max(total1 - total0, 1)


def wait_until_quiet(page, timeout=20.0):
    """Wait, after a scroll, until the machine is quiet: the page's late work done (typesetting what
    came into view, the last notebook's kernel gone), as it is when a learner reaches for a slider.

    Quiet: under QUIET of the machine's time busy over half a second. Returns the seconds waited.
    """
    page.wait_for_timeout(500)
    started = time.monotonic()
    while time.monotonic() - started < timeout and _busy_fraction(0.5) > QUIET:
        pass
    return time.monotonic() - started


def host_ms():
    """How long this machine takes, now, for one fixed piece of pure Python work (best of five).

    A virtual machine's host can run it slower for minutes at a time with nothing busy
    here; every time in a row measured then is slower too. Printed beside each row.
    """
    best = float("inf")
    for _ in range(5):
        started = time.perf_counter()
        sum(n * n for n in range(100_000))
        best = min(best, time.perf_counter() - started)
    return 1e3 * best


_fastest_host = [float("inf")]


def wait_for_usual_speed(where):
    """Wait until the host runs at its usual speed: host_ms() within HOST_SLOWER of the fastest
    this run has seen, for at most HOST_PATIENCE seconds. Returns (host_ms, still slow)."""
    started = time.monotonic()
    while True:
        host = host_ms()
        _fastest_host[0] = min(_fastest_host[0], host)
        slow = host > HOST_SLOWER * _fastest_host[0]
        waited = time.monotonic() - started
        if not slow or waited > HOST_PATIENCE:
            if waited > 1:
                print(f"{where}: waited {waited:.0f} s for a slow stretch of the host to end"
                      + (" (it had not)" if slow else ""), flush=True)
            return host, slow
        time.sleep(2)


def measure(page, where):
    rows = []
    for number, demo in enumerate(demos(page), 1):
        kind = control_kind(demo)
        demo.scroll_into_view_if_needed()
        waited = wait_until_quiet(page)
        if waited > 0.6:
            print(f"{where} #{number}: waited {waited:.1f} s for the machine to be quiet", flush=True)
        host, slow = wait_for_usual_speed(f"{where} #{number}")
        forward = direction_away_from_the_end(demo, kind)
        times = []
        for n in range(STEPS):
            times.append(step(page, demo, kind, forward=forward if n < STEPS // 2 else not forward))
            page.wait_for_timeout(300)  # each step on its own, as a learner's single press is
        burst = page.evaluate(_BURST, [demo.element_handle(), BURST, 1500]) if kind == "slider" else None
        rows.append(Row(where, number, kind, times, burst, host, slow))
        print(_row(rows[-1]), flush=True)
    return rows


def _row(row):
    where, number, kind, times, burst, host, slow = row
    done = [t for t in times if t is not None]
    missed = len(times) - len(done)
    median = statistics.median(done) if done else float("nan")
    worst = max(done) if done else float("nan")
    flag = "" if not missed and median <= TARGET_MEDIAN_MS and worst <= TARGET_WORST_MS else "  <- over target"
    drag = f"{burst['settle']:6.0f} ms ({burst['images']} images)" if burst else "       -"
    missing = f"  {missed} steps never redrew" if missed else ""
    stretch = "  (in a slow stretch of the host)" if slow else ""
    return (f"{where:<42} {number:>2} {kind:<9} {median:6.0f} ms {worst:6.0f} ms   {drag:<22}  {host:5.1f} ms"
            f"{flag}{missing}{stretch}")


def chapters(page, names):
    env = jupyter_environment(tempfile.mkdtemp(prefix="latency-lab-"))
    port, token = free_port(), secrets.token_hex(16)
    lab = Server([sys.executable, "-m", "jupyter", "lab", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
                  f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={ROOT}", "--LabApp.expose_app_in_browser=True",
                  *root_flag()], env, port, token, f"/api/status?token={token}")  # fmt: skip
    rows = []
    try:
        for name in names:
            open_notebook(page, lab, name)
            run_all(page)
            rows += measure(page, f"notebooks/{name}")
            rows += measure_drags(page, f"notebooks/{name}")
            shut_down_kernel(page)
    finally:
        lab.stop()
    return rows


def presenter_pages(page, names):
    env = jupyter_environment(tempfile.mkdtemp(prefix="latency-voila-"))
    port = free_port()
    voila = Server([sys.executable, "-m", "voila", "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1",
                    str(ROOT / "demos")], env, port, "", "/")  # fmt: skip
    rows = []
    try:
        for name in names:
            page.goto(f"{voila.base}/voila/render/{name}", timeout=120_000)
            page.locator(".quatedu-demo img.widget-image").first.wait_for(timeout=120_000)
            page.wait_for_timeout(1000)
            rows += measure(page, f"demos/{name} (Voilà)")
            rows += measure_drags(page, f"demos/{name} (Voilà)")
            page.goto("about:blank")  # Voilà stops the page's kernel
    finally:
        voila.stop()
    return rows


def main(wanted):
    from playwright.sync_api import sync_playwright

    chosen = lambda names: [n for n in names if not wanted or any(w in n for w in wanted)]  # noqa: E731
    print(f"one step of a demo's first control to new pixels, {STEPS} steps; drag: {BURST} keys 20 ms apart,"
          f" last key to last image.\ntargets: median ≤ {TARGET_MEDIAN_MS} ms, worst ≤ {TARGET_WORST_MS} ms\n")
    print(f"{'page':<42} {'#':>2} {'control':<9} {'median':>9} {'worst':>9}   {'drag settles':<22}  host")
    started, load_at_start = time.monotonic(), os.getloadavg()[0]
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        page = browser.new_context(viewport={"width": 1400, "height": 1000}).new_page()
        rows = chapters(page, chosen(notebooks_with_demos("notebooks")))
        rows += presenter_pages(page, chosen(notebooks_with_demos("demos")))
        browser.close()
    # a run that starts in a slow stretch takes it for the usual speed until it has seen better
    slower = [row for row in rows if row.host > HOST_SLOWER * _fastest_host[0]]
    if slower:
        print(f"\nmeasured while the host ran more than {HOST_SLOWER:g} times slower than its fastest"
              f" in this run ({_fastest_host[0]:.1f} ms):")
        for row in slower:
            print(_row(row))
    print(f"\n({time.monotonic() - started:.0f} s; load average {os.getloadavg()[0]:.1f} at the end,"
          f" {load_at_start:.1f} at the start: on 2 cores, anything above 1 shows in these times)")


if __name__ == "__main__":
    main(sys.argv[1:])
