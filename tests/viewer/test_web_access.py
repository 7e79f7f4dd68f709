"""teleop-view serves only its own page (issue 21 item 6; docs/viewer.md "What is refused"):
the real binary on a replay, hostile requests over real sockets.

- HostAndOrigin, AllowOrigin: HTTP and WebSocket only for a Host of the server's own address
  (localhost:PORT too on 127.0.0.1, and --allow-origin's), a WebSocket only from an Origin of
  the page's own address or --allow-origin; 403 otherwise; a flood of refusals logs a line or two
- MessageLimits: a 16 MiB WebSocket message costs no memory and delays no other client; a
  control message over 4 KiB or nested deeper than 4 is not applied
- NoAbsolutePaths: the hello, /session, /robots and /replay name no absolute path
- Token: bound beyond 127.0.0.1 (127.0.0.2), every HTTP and WebSocket request needs the run's
  token (query or cookie); the URL printed carries it

Run one group: python3 test_web_access.py -v HostAndOrigin (TELEOP_VIEW_EXE selects the binary)."""
import json
import os
import re
import sys
import threading
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import viewer_process as vp  # noqa: E402

PATHS = ["/", "/index.html", "/bundle.js", "/style.css", "/session", "/robots", "/replay"]


def hello_or_nothing(reader):
    """What a refused (or, on a viewer without the check, an accepted) WebSocket got first."""
    try:
        return reader.message(timeout=2.0)[:200]
    except (ConnectionError, TimeoutError, OSError) as e:
        return f"nothing ({e})"


class HostAndOrigin(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.viewer = vp.Viewer()
        cls.port = cls.viewer.port

    @classmethod
    def tearDownClass(cls):
        cls.viewer.stop()

    def test_own_host_served(self):
        for host in (f"127.0.0.1:{self.port}", f"localhost:{self.port}", f"LocalHost:{self.port}"):
            for path in PATHS:
                status, _, _ = self.viewer.get(path, host=host)
                self.assertEqual(status, 200, f"Host {host} GET {path}")

    def test_foreign_host_refused(self):
        """DNS rebinding: the attacker's name now resolves to 127.0.0.1; the browser sends it as Host."""
        hosts = ["rebind.attacker.example", f"rebind.attacker.example:{self.port}",
                 f"127.0.0.1.attacker.example:{self.port}", "127.0.0.1:1", f"127.0.0.2:{self.port}",
                 ""]
        for host in hosts:
            for path in PATHS:
                status, _, body = self.viewer.get(path, host=host)
                self.assertEqual(status, 403, f"Host '{host}' GET {path}: {status} {body[:80]!r}")
        status, _, body = self.viewer.get("/session", headers={"Host": None})
        self.assertEqual(status, 403, f"no Host: {status} {body[:80]!r}")

    def test_http_foreign_origin_refused(self):
        for origin in ("http://evil.example", "null", f"http://127.0.0.1:{self.port}.evil.example"):
            status, _, body = self.viewer.get("/session", headers={"Origin": origin})
            self.assertEqual(status, 403, f"Origin {origin}: {status} {body[:80]!r}")
        status, _, _ = self.viewer.get("/session", headers={"Origin": f"http://127.0.0.1:{self.port}"})
        self.assertEqual(status, 200, "the page's own Origin")

    def test_websocket_foreign_origin_refused(self):
        origins = ["http://evil.example", f"http://evil.example:{self.port}", "null", f"https://127.0.0.1:{self.port}",
                   f"http://127.0.0.1:{self.port + 1 if self.port < 65535 else 1}", None]
        for origin in origins:
            s, status, _, reader = self.viewer.ws_open(origin=origin)
            with s:
                if status == 101:  # show what such a page got and could do
                    got = hello_or_nothing(reader)
                    s.sendall(vp.ws_frame(json.dumps({"cmd": "speed", "value": 4})))
                    time.sleep(0.3)
                    speed = json.loads(reader.message())["speed"]
                    self.fail(f"Origin {origin}: WebSocket accepted (101); it got {got!r}; its speed command "
                              f"left the replay at speed {speed}")
                self.assertEqual(status, 403, f"Origin {origin}")

    def test_websocket_foreign_host_refused(self):
        s, status, _, _ = self.viewer.ws_open(headers={"Host": "rebind.attacker.example"},
                                              origin="http://rebind.attacker.example")
        s.close()
        self.assertEqual(status, 403)

    def test_websocket_own_origin_served(self):
        for host in (f"127.0.0.1:{self.port}", f"localhost:{self.port}"):
            s, status, _, reader = self.viewer.ws_open(headers={"Host": host}, origin=f"http://{host}")
            with s:
                self.assertEqual(status, 101, host)
                self.assertEqual(json.loads(reader.message())["type"], "hello")
                self.assertEqual(json.loads(reader.message())["type"], "frame")


class RefusalLog(unittest.TestCase):
    def test_flood_is_counted_not_logged_per_request(self):
        viewer = vp.Viewer()
        try:
            for _ in range(200):
                viewer.get("/session", host="rebind.attacker.example")
            for _ in range(50):
                s, _, _, _ = viewer.ws_open(origin="http://evil.example")
                s.close()
            time.sleep(0.3)
        finally:
            code, stdout = viewer.stop()
        stderr = viewer.stderr()
        host_lines = vp.lines_matching(stderr, r"[Hh]ost")
        origin_lines = vp.lines_matching(stderr, r"[Oo]rigin")
        self.assertTrue(1 <= len(host_lines) <= 3, f"foreign-Host lines on stderr: {len(host_lines)}:\n{stderr[:2000]}")
        self.assertTrue(1 <= len(origin_lines) <= 3, f"foreign-Origin lines: {len(origin_lines)}:\n{stderr[:2000]}")
        self.assertEqual(code, 0)
        self.assertRegex(stdout, r"200 foreign Host")
        self.assertRegex(stdout, r"50 foreign Origin")


class AllowOrigin(unittest.TestCase):
    """--allow-origin: an SSH tunnel's name (http://localhost:9000) and a TLS proxy's (https://...)."""

    @classmethod
    def setUpClass(cls):
        cls.viewer = vp.Viewer(["--allow-origin", "http://localhost:9000", "--allow-origin", "HTTPS://Viewer.Example/"])

    @classmethod
    def tearDownClass(cls):
        cls.viewer.stop()

    def test_allowed_names_served(self):
        for host, origin in (("localhost:9000", "http://localhost:9000"), ("viewer.example", "https://viewer.example")):
            status, _, _ = self.viewer.get("/session", host=host, headers={"Origin": origin})
            self.assertEqual(status, 200, host)
            s, status, _, reader = self.viewer.ws_open(headers={"Host": host}, origin=origin)
            with s:
                self.assertEqual(status, 101, origin)
                self.assertEqual(json.loads(reader.message())["type"], "hello")

    def test_others_still_refused(self):
        for origin in ("http://localhost:9001", "http://viewer.example", "https://viewer.example:8443"):
            s, status, _, _ = self.viewer.ws_open(origin=origin)
            s.close()
            self.assertEqual(status, 403, origin)
        self.assertEqual(self.viewer.get("/", host="localhost:9001")[0], 403)

    def test_bad_values_are_usage_errors(self):
        for value in ("evil.example", "http://x.example/path", "ftp://x.example", "http://x.example:99999", "http://"):
            proc = vp.subprocess.run([vp.EXE, "--replay", vp.RECORDING, "--port", "0", "--allow-origin", value],
                                     capture_output=True, text=True, timeout=30)
            self.assertEqual(proc.returncode, 2, f"--allow-origin {value}: {proc.stdout}{proc.stderr}")


class MessageLimits(unittest.TestCase):
    def setUp(self):
        self.viewer = vp.Viewer()

    def tearDown(self):
        self.viewer.stop()

    def frame_speed(self, reader, settle=0.4):
        """The replay speed the frames report once the last command had time to act."""
        end = time.monotonic() + settle
        speed = None
        while time.monotonic() < end or speed is None:
            speed = json.loads(reader.message())["speed"]
        return speed

    def test_16_mib_message(self):
        """One WebSocket message of 16 MiB of '[' (JSON nesting 16 Mi deep): the process's
        peak RSS (VmHWM) stays under 100 MB, another client's GET /session is answered within
        1 s all along, and the sender's connection is closed."""
        before_kb = self.viewer.status_kb("VmHWM")
        s, status, _, reader = self.viewer.ws_open()
        self.assertEqual(status, 101)
        reader.message()  # hello
        payload = b"[" * (16 << 20)
        frame = vp.ws_frame(payload)
        send_error = []

        def send():
            try:
                s.settimeout(30)
                s.sendall(frame)
            except OSError as e:
                send_error.append(e)

        latencies, failures = [], []
        sender = threading.Thread(target=send)
        sender.start()
        end = time.monotonic() + 4.0
        while time.monotonic() < end:
            started = time.monotonic()
            try:
                status, _, _ = self.viewer.get("/session", timeout=3.0)
                latencies.append(time.monotonic() - started)
                if status != 200:
                    failures.append(status)
            except OSError as e:
                failures.append(str(e))
                latencies.append(time.monotonic() - started)
            time.sleep(0.1)
        sender.join(30)
        peak_kb = self.viewer.status_kb("VmHWM")
        closed = vp.closed_by_peer(s, 5.0)
        s.close()
        print(f"VmHWM {before_kb} kB before, {peak_kb} kB after; /session latency max {max(latencies):.3f} s; "
              f"sender: {send_error or 'sent all'}; closed by the viewer: {closed}", file=sys.stderr)
        self.assertTrue(self.viewer.alive(), "teleop-view died")
        self.assertLess(peak_kb, 100 * 1024, f"peak RSS {peak_kb} kB")
        self.assertEqual(failures, [], "another client was not served")
        self.assertLess(max(latencies), 1.0, f"another client waited {max(latencies):.2f} s")
        self.assertTrue(closed, "the sender of a 16 MiB message is still connected")

    def test_over_4_kib_not_applied(self):
        """A valid speed command padded to 5 KiB: not applied, its sender is disconnected."""
        s, status, _, reader = self.viewer.ws_open()
        self.assertEqual(status, 101)
        watcher, _, _, watch = self.viewer.ws_open()
        with s, watcher:
            reader.message()
            watch.message()
            text = json.dumps({"cmd": "speed", "value": 3, "pad": "x" * 5000})
            s.sendall(vp.ws_frame(text))
            self.assertEqual(self.frame_speed(watch), 1.0, "a 5 KiB message was applied")
            self.assertTrue(vp.closed_by_peer(s, 5.0), "the sender of a 5 KiB message is still connected")

    def test_deep_json_not_applied(self):
        """A speed command with a member nested 1000 deep (2 KiB) is not applied; one nested 3
        deep and a plain one are."""
        s, status, _, reader = self.viewer.ws_open()
        self.assertEqual(status, 101)
        with s:
            reader.message()
            deep = '{"cmd":"speed","value":0.25,"pad":' + "[" * 1000 + "]" * 1000 + "}"
            self.assertLess(len(deep), 4096)
            s.sendall(vp.ws_frame(deep))
            self.assertEqual(self.frame_speed(reader), 1.0, "a command nested 1000 deep was applied")
            s.sendall(vp.ws_frame('{"cmd":"speed","value":0.5,"pad":[[1]]}'))
            self.assertEqual(self.frame_speed(reader), 0.5, "a command nested 3 deep was not applied")
            s.sendall(vp.ws_frame(json.dumps({"cmd": "speed", "value": 2})))
            self.assertEqual(self.frame_speed(reader), 2.0, "a plain command was not applied")


def strings_of(value):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for k, v in value.items():
            yield k
            yield from strings_of(v)
    elif isinstance(value, list):
        for v in value:
            yield from strings_of(v)


class NoAbsolutePaths(unittest.TestCase):
    def test_hello_and_routes(self):
        """Replay of the malformed recording (its problems name files), recording and
        deployment given as absolute paths."""
        recording = os.path.realpath(vp.MALFORMED)
        deployment = os.path.realpath(os.path.join(vp.SOURCE_DIR, "config", "deployments", "local.yaml"))
        viewer = vp.Viewer(["--config", deployment], recording=recording)
        try:
            s, status, _, reader = viewer.ws_open()
            with s:
                self.assertEqual(status, 101)
                documents = {"hello": json.loads(reader.message())}
            for route in ("/session", "/robots", "/replay"):
                code, _, body = viewer.get(route)
                self.assertEqual(code, 200, route)
                documents[route] = json.loads(body)
        finally:
            viewer.stop()
        self.assertTrue(documents["hello"]["problems"], "the malformed recording reported no problem")
        forbidden = {os.path.realpath(vp.SOURCE_DIR), vp.SOURCE_DIR, recording, os.path.expanduser("~"), os.getcwd()}
        absolute = re.compile(r"(^|[\s'\"(=:,])/[^\s/]+/")
        for name, document in documents.items():
            for text in strings_of(document):
                self.assertFalse(text.startswith("/"), f"{name}: '{text[:200]}'")
                self.assertIsNone(absolute.search(text), f"{name}: '{text[:200]}'")
                for path in forbidden:
                    self.assertNotIn(path, text, f"{name}: '{text[:200]}'")
        print(f"hello problems: {documents['hello']['problems'][:2]}; replay_dir "
              f"{documents['hello']['replay_dir']!r}; robot file {documents['/robots']['master']['file']!r}",
              file=sys.stderr)
        self.assertEqual(documents["hello"]["replay_dir"], "viewer_malformed")
        self.assertEqual(documents["hello"]["deployment"], "local.yaml")


class Token(unittest.TestCase):
    def test_default_loopback_needs_none(self):
        viewer = vp.Viewer()
        try:
            self.assertIsNone(viewer.token, viewer.url)
            self.assertEqual(viewer.get("/session")[0], 200)
        finally:
            viewer.stop()

    def test_beyond_127_0_0_1_needs_the_token(self):
        """--bind 127.0.0.2: loopback on Linux, but not the default, so the token rule applies."""
        viewer = vp.Viewer(bind="127.0.0.2")
        try:
            served = [path for path in PATHS if viewer.get(path)[0] == 200]
            s, status, _, reader = viewer.ws_open()
            with s:
                got = hello_or_nothing(reader) if status == 101 else ""
            self.assertEqual(served, [], f"served without a token (printed URL {viewer.url})")
            self.assertNotEqual(status, 101, f"WebSocket without a token accepted; got {got!r}")
            self.assertEqual(status, 403)
            self.assertRegex(viewer.token or "", r"^[0-9a-f]{32}$", viewer.url)
            token = viewer.token
            for path in PATHS:
                self.assertEqual(viewer.get(f"{path}?token={'0' * 32}")[0], 403, f"{path} with a wrong token")
                self.assertEqual(viewer.get(f"{path}?token={token}")[0], 200, f"{path} with the token")
            status, headers, _ = viewer.get(f"/?token={token}")
            cookie = headers.get("set-cookie", "")
            self.assertRegex(cookie, rf"^teleop_view_token_{viewer.port}={token}; ")
            self.assertIn("HttpOnly", cookie)
            self.assertIn("SameSite=Strict", cookie)
            cookie_header = cookie.split(";")[0]
            for path in ("/bundle.js", "/style.css", "/session"):
                self.assertEqual(viewer.get(path, headers={"Cookie": f"a=b; {cookie_header}"})[0], 200, path)
            for path in (f"/ws?token={token}", "/ws"):
                extra = {} if "token" in path else {"Cookie": cookie_header}
                s, status, _, reader = viewer.ws_open(path, headers=extra)
                with s:
                    self.assertEqual(status, 101, path)
                    self.assertEqual(json.loads(reader.message())["type"], "hello")
        finally:
            viewer.stop()
        other = vp.Viewer(bind="127.0.0.2")
        other.stop()
        self.assertNotEqual(other.token, token, "two runs made the same token")

    def test_require_token_on_loopback(self):
        viewer = vp.Viewer(["--require-token"])
        try:
            self.assertIsNotNone(viewer.token, viewer.url)
            self.assertEqual(viewer.get("/session")[0], 403)
            self.assertEqual(viewer.get(f"/session?token={viewer.token}")[0], 200)
        finally:
            viewer.stop()


if __name__ == "__main__":
    unittest.main()
