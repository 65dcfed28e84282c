"""Real-browser fixtures: Debian's chromium driven by Playwright, a JupyterLab server, Voilà.

Servers run on 127.0.0.1 with a free port and a random token, with every Jupyter
directory in a temporary folder (nothing is written to the user's home), and are
stopped by their own process at the end (SIGTERM, then SIGKILL).

Without chromium (or Playwright) these tests are skipped, with one line saying how to
enable them; with CI=true a missing browser is a failure instead.
"""

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCREENSHOTS = Path(__file__).resolve().parent / "screenshots"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ENABLE = "install Debian's chromium (apt-get install chromium) to run the browser tests"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--disable-background-networking",
                 "--disable-component-update", "--no-first-run"]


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


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def jupyter_environment(folder):
    """Environment variables that keep every Jupyter, IPython and matplotlib file in ``folder``."""
    env = dict(os.environ)
    for name in ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR", "IPYTHONDIR", "MPLCONFIGDIR",
                 "JUPYTERLAB_SETTINGS_DIR", "JUPYTERLAB_WORKSPACES_DIR"):
        path = Path(folder) / name.lower()
        path.mkdir(parents=True, exist_ok=True)
        env[name] = str(path)
    env.pop("MPLBACKEND", None)  # the notebooks choose their own backend
    # no "would you like news?" pop-up over the notebook
    settings = Path(env["JUPYTERLAB_SETTINGS_DIR"]) / "@jupyterlab" / "apputils-extension"
    settings.mkdir(parents=True, exist_ok=True)
    (settings / "notification.jupyterlab-settings").write_text(json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    return env


class Server:
    """A server process of ours, its base URL and token."""

    def __init__(self, command, env, port, token, ready_path):
        self.port, self.token = port, token
        self.base = f"http://127.0.0.1:{port}"
        self.log = open(Path(env["JUPYTER_RUNTIME_DIR"]) / "server.log", "w")  # noqa: SIM115
        self.process = subprocess.Popen(command, env=env, cwd=ROOT, stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"the server exited with {self.process.returncode}: {self.read_log()}")
            try:
                urllib.request.urlopen(f"{self.base}{ready_path}", timeout=2)
                return
            except OSError:
                time.sleep(0.3)
        self.stop()
        raise RuntimeError(f"the server did not answer within 60 s: {self.read_log()}")

    def read_log(self):
        self.log.flush()
        return Path(self.log.name).read_text()[-3000:]

    def stop(self):
        self.process.send_signal(signal.SIGTERM)
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:  # a Lab server once ignored SIGTERM here
            self.process.kill()
            self.process.wait(timeout=10)
        self.log.close()


def root_flag():
    return ["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else []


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
    """Voilà serving the presenter demos (``make demo``'s server), on 127.0.0.1."""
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
