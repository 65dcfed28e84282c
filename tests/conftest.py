"""Fixtures shared by the tests: a seeded generator, the static site built once, and the
real-browser fixtures of tests/browser/.

The browser fixtures drive Debian's chromium with Playwright against a JupyterLab server
and a Voilà server. Servers run on 127.0.0.1 with a free port and a random token, with
every Jupyter directory in a temporary folder (nothing is written to the user's home),
and are stopped by their own process at the end (SIGTERM, then SIGKILL). Without
chromium (or Playwright) the browser tests are skipped, with one line saying how to
enable them; with CI=true a missing browser is a failure instead.
"""

import os
import secrets
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from named_quaternions import SEED
from servers import CHROMIUM, CHROMIUM_ARGS, ROOT, Server, free_port, jupyter_environment, root_flag

#: What must run in one pytest-xdist worker under ``--dist loadgroup`` (``make test``), by the
#: session fixture it starts: the book is built, and Lab and Voila are served, once per worker.
ONE_WORKER_FIXTURES = ("built_site", "lab", "voila")


def pytest_collection_modifyitems(config, items):
    """Mark what runs notebooks, browsers or the site build, so ``make check`` can leave it out;
    and group for ``make test``'s two workers what must stay together.

    A notebook's cells are one kernel's steps in order, so every cell of it runs in one worker,
    in order (xdist's default ``load`` would deal them out to both, each worker with its own
    kernel missing the other's cells); the book, Lab and Voila are each started in one worker.
    """
    for item in items:
        path = Path(str(item.fspath))
        fixtures = getattr(item, "fixturenames", ())
        if path.suffix == ".ipynb":
            item.add_marker(pytest.mark.notebooks)
            item.add_marker(pytest.mark.xdist_group(str(path)))
        elif "browser" in path.parts:
            item.add_marker(pytest.mark.browser)
        if "built_site" in fixtures:
            item.add_marker(pytest.mark.site)
        shared = [name for name in ONE_WORKER_FIXTURES if name in fixtures]
        if shared and path.suffix != ".ipynb":
            item.add_marker(pytest.mark.xdist_group(shared[0]))
    grouped = not hasattr(config, "workerinput") or config.getoption("loadgroup", False)  # (set in a worker)
    if not grouped and any(Path(str(item.fspath)).suffix == ".ipynb" for item in items):
        raise pytest.UsageError("notebooks under pytest-xdist need --dist loadgroup, as make test runs them: "
                                "any other --dist may deal one notebook's cells out to several kernels")


@pytest.fixture(autouse=True)
def unfrozen_heap():
    """Each test starts and ends with nothing frozen out of the garbage collector.

    A live demo, once built, freezes what the kernel holds (``demo.keep_full_collections_short``),
    as it should in a learner's kernel. In the test process that would keep every figure and
    widget a test built, and any cycle among them, out of every later collection, test after
    test: so the freeze is undone after each test. (A test of the freeze checks it before then.)
    """
    import gc

    yield
    gc.unfreeze()


@pytest.fixture
def rng():
    return np.random.default_rng(SEED)


@pytest.fixture(scope="session")
def built_site(tmp_path_factory):
    """The book (docs/build_site.py), built once per test run into a temporary folder.

    QUATEDU_BUILT_SITE=folder tests a book built before instead (while editing the site tests).
    """
    import importlib.util

    if os.environ.get("QUATEDU_BUILT_SITE"):
        return Path(os.environ["QUATEDU_BUILT_SITE"])

    spec = importlib.util.spec_from_file_location("build_site", ROOT / "docs" / "build_site.py")
    build_site = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build_site)
    if shutil.which("npm") is None and not build_site.assets_are_cached():
        message = "the static site needs npm once, to fetch MathJax and the widget renderer (apt-get install npm)"
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    output = tmp_path_factory.mktemp("site")
    build_site.build(output)
    return output


# --- the browser -------------------------------------------------------------------------

SCREENSHOTS = Path(__file__).resolve().parent / "browser" / "screenshots"
ENABLE = "install Debian's chromium (apt-get install chromium) to run the browser tests"


def _browser_missing():
    if not Path(CHROMIUM).exists():
        return f"no chromium at {CHROMIUM}"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "Playwright is not installed (pip install playwright)"
    return None


@pytest.fixture(scope="session")
def browser():
    missing = _browser_missing()
    if missing:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI needs the browser tests, but {missing}: {ENABLE}")
        pytest.skip(f"{missing}: {ENABLE}")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


@pytest.fixture
def page(browser):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    yield page
    context.close()


@pytest.fixture(scope="session")
def lab(browser, tmp_path_factory):
    """JupyterLab on 127.0.0.1, serving the repository, with the app exposed to the page."""
    env = jupyter_environment(tmp_path_factory.mktemp("jupyter"))
    port, token = free_port(), secrets.token_hex(16)
    command = [
        sys.executable, "-m", "jupyter", "lab", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
        f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={ROOT}", "--LabApp.expose_app_in_browser=True",
        *root_flag(),
    ]
    server = Server(command, env, port, token, f"/api/status?token={token}")
    yield server
    server.stop()


@pytest.fixture(scope="session")
def voila(browser, tmp_path_factory):
    """Voilà serving the presenter demos (``make demo``'s server, its stock kernel client), on 127.0.0.1."""
    env = jupyter_environment(tmp_path_factory.mktemp("voila"))
    port = free_port()
    command = [sys.executable, "-m", "voila", "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1",
               str(ROOT / "demos")]
    server = Server(command, env, port, "", "/")  # the index; a demo page would run its notebook
    yield server
    server.stop()


@pytest.fixture(scope="session")
def screenshots():
    SCREENSHOTS.mkdir(exist_ok=True)
    return SCREENSHOTS
