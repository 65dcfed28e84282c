"""A worker thread that always works on the latest values it was given, and drops the rest."""

import threading
import traceback


class LatestOnly:
    """Call ``work(values)`` on a thread of its own, always with the latest values submitted.

    Values submitted while a call runs replace each other: the next call gets the last
    of them, the rest are dropped. The thread starts with the first submission.
    """

    def __init__(self, work, on_error=None):
        self.work = work
        self.on_error = on_error
        self._latest = None
        self._lock = threading.Lock()
        self._wake = threading.Event()
        self._idle = threading.Event()
        self._idle.set()
        self._thread = None

    def submit(self, values):
        with self._lock:
            self._latest = values
            self._idle.clear()
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, name="quatedu-demo", daemon=True)
                self._thread.start()
        self._wake.set()

    def _run(self):
        while True:
            self._wake.wait()
            self._wake.clear()
            with self._lock:
                values, self._latest = self._latest, None
            if values is not None:
                try:
                    self.work(values)
                except Exception:  # noqa: BLE001  (a thread has no caller to raise to: show it)
                    if self.on_error is None:
                        traceback.print_exc()
                    else:
                        self.on_error(traceback.format_exc())
            with self._lock:
                if self._latest is None:
                    self._idle.set()

    def wait(self, timeout=None):
        """Wait until the latest values submitted are done; False if ``timeout`` (s) passed first,
        or at once if called from the work itself, which cannot wait for itself."""
        if threading.current_thread() is self._thread:
            return False
        return self._idle.wait(timeout)
