"""teleop-view cannot be stopped by a client (issue 21 item 7; docs/viewer.md "What is
refused"): the real binary on a replay, hostile clients over real sockets.

- AcceptErrors: with a low descriptor limit (RLIMIT_NOFILE 32) accept() fails with EMFILE;
  once the connections are gone a new client is served again (the accept loop is re-armed)
- ConnectionCap: connections over --max-connections (default 32) are closed at once; once some
  close, a new client is served
- FileNames: "../", "%2e%2e" and other names outside the page folder's listing, a FIFO next to
  it or in it, a symbolic link, a file replaced by a FIFO after start: 404 at once, nothing
  opened, no other client waits
- SlowClients: a request trickled a byte at a time and a WebSocket client that never reads are
  closed after --client-timeout-s (default 10 s), not held for ever; others are served meanwhile

Run one group: python3 test_web_robustness.py -v FileNames (TELEOP_VIEW_EXE selects the binary)."""
import os
import shutil
import socket
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import viewer_process as vp  # noqa: E402


def served_within(viewer, seconds):
    """Seconds a new client waited for GET /session (200), or an error text."""
    started = time.monotonic()
    try:
        status, _, _ = viewer.get("/session", timeout=seconds)
    except OSError as e:
        return f"not served within {seconds} s ({e.__class__.__name__}: {e})"
    if status != 200:
        return f"HTTP {status}"
    return time.monotonic() - started


class AcceptErrors(unittest.TestCase):
    def test_served_again_after_emfile(self):
        viewer = vp.Viewer(nofile=32)
        clients = []
        try:
            for _ in range(60):
                clients.append(viewer.connect())
            time.sleep(1.5)  # the viewer accepts until it has no descriptor left, then fails
            self.assertTrue(viewer.alive(), "teleop-view died")
            for c in clients:
                c.close()
            clients = []
            time.sleep(0.5)
            waited = served_within(viewer, 5.0)
            self.assertIsInstance(waited, float, f"after the accept errors: {waited}")
            self.assertLess(waited, 3.0)
            again = served_within(viewer, 2.0)
            self.assertIsInstance(again, float, f"a second client: {again}")
        finally:
            for c in clients:
                c.close()
            viewer.stop()
        stderr = viewer.stderr()
        accept_lines = vp.lines_matching(stderr, "accept failed")
        print(f"accept lines on stderr: {accept_lines}", file=sys.stderr)
        self.assertTrue(accept_lines, f"no accept error was provoked (stderr: {stderr[-1500:]})")
        self.assertLessEqual(len(accept_lines), 3, "accept errors logged per failure")


class ConnectionCap(unittest.TestCase):
    def test_extra_connections_closed_at_once(self):
        viewer = vp.Viewer()
        held = []
        try:
            for _ in range(40):
                held.append(viewer.connect())
                time.sleep(0.01)
            time.sleep(1.0)
            closed = [i for i, c in enumerate(held) if vp.closed_by_peer(c, 0.05)]
            self.assertEqual(len(closed), 8, f"of 40 idle connections (cap 32) the viewer closed {closed}")
            self.assertEqual(closed, list(range(32, 40)), "not the ones over the cap")
            extra = viewer.connect()
            started = time.monotonic()
            self.assertTrue(vp.closed_by_peer(extra, 1.0), "a 41st connection was kept open")
            self.assertLess(time.monotonic() - started, 1.0)
            extra.close()
            for c in held[:10]:
                c.close()
            time.sleep(0.3)
            waited = served_within(viewer, 2.0)
            self.assertIsInstance(waited, float, f"after 10 closed: {waited}")
        finally:
            for c in held:
                c.close()
            code, stdout = viewer.stop()
        cap_lines = vp.lines_matching(viewer.stderr(), "over the cap")
        self.assertTrue(1 <= len(cap_lines) <= 2, f"connection-cap lines on stderr: {cap_lines}")
        self.assertRegex(stdout, r"9 over the connection cap")

    def test_cap_is_configurable(self):
        viewer = vp.Viewer(["--max-connections", "2"])
        try:
            a, b, c = viewer.connect(), viewer.connect(), viewer.connect()
            self.assertFalse(vp.closed_by_peer(a, 0.5))
            self.assertFalse(vp.closed_by_peer(b, 0.1))
            self.assertTrue(vp.closed_by_peer(c, 0.5))
            for s in (a, b, c):
                s.close()
            time.sleep(0.3)
            self.assertIsInstance(served_within(viewer, 2.0), float)
        finally:
            viewer.stop()


class FileNames(unittest.TestCase):
    """A viewer per test on a copy of the page's folder with hostile neighbours: a FIFO next to
    the folder and in it, a symbolic link to a file outside, a hidden file, a listed file
    replaced by a FIFO after start and a file added after start."""
    SECRET = "not for the page\n"

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="teleop_view_files_")
        web = os.path.join(self.tmp, "web")
        shutil.copytree(vp.WEB_DIR, web)
        self.fifos = [os.path.join(self.tmp, "fifo"), os.path.join(web, "inside_fifo")]
        for fifo in self.fifos:
            os.mkfifo(fifo)
        with open(os.path.join(self.tmp, "secret.txt"), "w") as f:
            f.write(self.SECRET)
        os.symlink(os.path.join(self.tmp, "secret.txt"), os.path.join(web, "secret_link"))
        with open(os.path.join(web, ".hidden"), "w") as f:
            f.write(self.SECRET)
        with open(os.path.join(web, "extra.txt"), "w") as f:
            f.write("a regular file at start-up\n")
        self.viewer = vp.Viewer(["--web-dir", web])
        os.unlink(os.path.join(web, "extra.txt"))
        os.mkfifo(os.path.join(web, "extra.txt"))
        self.fifos.append(os.path.join(web, "extra.txt"))
        with open(os.path.join(web, "late.txt"), "w") as f:
            f.write(self.SECRET)

    def tearDown(self):
        # A viewer that opened a FIFO blocks in open() until a writer comes: release it.
        for fifo in self.fifos:
            try:
                os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
            except OSError:
                pass
        self.viewer.stop(timeout=5)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def check_refused(self, names):
        """Each name: 404 within 2 s, no secret in the answer, another client served within 1 s meanwhile."""
        for name in names:
            hostile = self.viewer.connect(timeout=3.0)
            with hostile:
                hostile.sendall(f"GET {name} HTTP/1.1\r\nHost: {self.viewer.authority}\r\n\r\n".encode())
                waited = served_within(self.viewer, 1.0)
                self.assertIsInstance(waited, float, f"while GET {name} was pending, another client: {waited}")
                try:
                    status, _, body = vp.read_http_response(hostile, 2.0)
                except OSError as e:
                    self.fail(f"GET {name}: no answer within 2 s ({e})")
                self.assertNotIn(self.SECRET.encode(), body, f"GET {name}: {status}, the secret file's content")
                self.assertEqual(status, 404, f"GET {name}: {status} {body[:80]!r}")

    def test_page_still_served(self):
        for path in ("/", "/index.html", "/bundle.js", "/style.css"):
            self.assertEqual(self.viewer.get(path)[0], 200, path)

    def test_links_hidden_late_and_encoded_names(self):
        self.check_refused(["/secret_link", "/.hidden", "/late.txt", "/../secret.txt", "/%2e%2e/secret.txt",
                            "/..%2fsecret.txt", "/" + "a" * 300, "/bundle.js%00", "/%00", "/index.html/"])

    def test_fifos(self):
        self.check_refused(["/../fifo", "/%2e%2e/fifo", "/%2E%2E/fifo", "/..%2ffifo", "/%2e%2e%2ffifo", "/./../fifo",
                            "/index.html/../../fifo", "/web/../../fifo", "/inside_fifo", "/extra.txt"])


class SlowClients(unittest.TestCase):
    def test_slow_clients_closed_after_the_timeout(self):
        """Default --client-timeout-s 10: both are closed by 14 s; another client is served meanwhile."""
        viewer = vp.Viewer()
        results = {}

        def trickle():
            s = viewer.connect()
            started = time.monotonic()
            s.sendall(f"GET /session HTTP/1.1\r\nHost: {viewer.authority}\r\nX-Slow: ".encode())
            try:
                while time.monotonic() - started < 16:
                    s.sendall(b"a")
                    if vp.closed_by_peer(s, 0.5):
                        break
                results["trickle"] = time.monotonic() - started if time.monotonic() - started < 16 else None
            except OSError:
                results["trickle"] = time.monotonic() - started
            s.close()

        try:
            thread = threading.Thread(target=trickle)
            thread.start()
            # A WebSocket client that reads nothing, not even the pings.
            s = socket.socket()
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            s.settimeout(5)
            s.connect((viewer.host, viewer.port))
            key = "dGhlIHNhbXBsZSBub25jZQ=="
            s.sendall((f"GET /ws HTTP/1.1\r\nHost: {viewer.authority}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                       f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
                       f"Origin: http://{viewer.authority}\r\n\r\n").encode())
            ws_started = time.monotonic()
            waits = []
            while time.monotonic() - ws_started < 14:
                waits.append(served_within(viewer, 1.0))
                time.sleep(1.0)
            ws_closed = vp.closed_by_peer(s, 3.0)  # drains what it was sent; EOF only if closed
            s.close()
            thread.join(20)
        finally:
            viewer.stop()
        print(f"trickled request closed after {results.get('trickle')} s; the WebSocket that reads nothing "
              f"closed within 14 s: {ws_closed}", file=sys.stderr)
        self.assertTrue(all(isinstance(w, float) and w < 1.0 for w in waits), f"another client: {waits}")
        self.assertIsNotNone(results.get("trickle"), "a request trickled a byte every 0.5 s held its "
                             "connection for 16 s")
        self.assertLess(results["trickle"], 14.0)
        self.assertTrue(ws_closed, "a WebSocket client that reads nothing was still connected after 14 s")


if __name__ == "__main__":
    unittest.main()
