"""The real teleop-view as the hostile-client tests see it: a process started on a replay
(no DDS), its printed URL, its memory from /proc, and raw HTTP / WebSocket over plain sockets
(python3 stdlib only), so that a test can send what no browser would.

Environment: TELEOP_VIEW_EXE (the binary under test; e.g. an older build to show what it did),
TELEOP_SOURCE_DIR (the committed recordings), TELEOP_VIEW_WEB_DIR (the built page, for tests
that serve a copy of it)."""
import base64
import os
import re
import resource
import select
import signal
import socket
import struct
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.realpath(__file__))
SOURCE_DIR = os.environ.get("TELEOP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
EXE = os.environ.get("TELEOP_VIEW_EXE", os.path.join(SOURCE_DIR, "build", "bin", "teleop-view"))
WEB_DIR = os.environ.get("TELEOP_VIEW_WEB_DIR", os.path.join(os.path.dirname(os.path.dirname(EXE)), "share",
                                                             "teleop-view"))
RECORDING = os.path.join(SOURCE_DIR, "tests", "data", "recordings", "viewer_short")
MALFORMED = os.path.join(SOURCE_DIR, "tests", "data", "recordings", "viewer_malformed")


class Viewer:
    """teleop-view --replay RECORDING --port 0 [args]; stopped with SIGINT (SIGKILL if it hangs)."""

    def __init__(self, args=(), recording=RECORDING, nofile=None, bind=None):
        self.stderr_file = tempfile.TemporaryFile(mode="w+")
        command = [EXE, "--replay", recording, "--port", "0", *args]
        if bind:
            command += ["--bind", bind]

        def limit():
            if nofile is not None:
                resource.setrlimit(resource.RLIMIT_NOFILE, (nofile, nofile))

        self.proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=self.stderr_file, text=True,
                                     preexec_fn=limit)
        self.stdout_lines = []
        deadline = time.monotonic() + 30
        self.url = None
        while time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            self.stdout_lines.append(line)
            match = re.search(r"page at (http://\S+)", line)
            if match:
                self.url = match.group(1)
                break
        if not self.url:
            self.proc.kill()
            self.proc.wait()
            raise AssertionError(f"teleop-view did not start ({command}): {''.join(self.stdout_lines)}"
                                 f"{self.stderr()}")
        match = re.match(r"http://(\[[^\]]+\]|[^:/]+):(\d+)/(?:\?token=([0-9a-f]+))?$", self.url)
        assert match, f"unexpected URL {self.url}"
        self.host = match.group(1).strip("[]")
        self.port = int(match.group(2))
        self.token = match.group(3)
        self.authority = f"{match.group(1)}:{self.port}"
        self.pid = self.proc.pid

    def stderr(self):
        if self.stderr_file.closed:
            return self.final_stderr
        self.stderr_file.flush()
        self.stderr_file.seek(0)
        return self.stderr_file.read()

    def status_kb(self, field):
        """VmRSS (resident now) or VmHWM (the peak so far) of the process [kB]."""
        with open(f"/proc/{self.pid}/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
        raise AssertionError(f"no {field} in /proc/{self.pid}/status")

    def alive(self):
        return self.proc.poll() is None

    def stop(self, timeout=10):
        """SIGINT; returns (exit code, the rest of stdout). A process that hangs is killed (code None)."""
        code = None
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                code = self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        else:
            code = self.proc.returncode
        if not self.proc.stdout.closed:
            self.stdout_lines.append(self.proc.stdout.read())
            self.proc.stdout.close()
        if not self.stderr_file.closed:
            self.final_stderr = self.stderr()
            self.stderr_file.close()
        return code, "".join(self.stdout_lines)

    def connect(self, timeout=5.0):
        return socket.create_connection((self.host, self.port), timeout=timeout)

    def get(self, path="/", headers=None, timeout=5.0, host=None):
        """One GET on a new connection; (status, {header: value}, body bytes). Host defaults to
        the viewer's own authority; headers may replace it (None drops it)."""
        all_headers = {"Host": self.authority if host is None else host, "Connection": "close"}
        all_headers.update(headers or {})
        lines = [f"GET {path} HTTP/1.1"] + [f"{k}: {v}" for k, v in all_headers.items() if v is not None]
        with self.connect(timeout) as s:
            s.settimeout(timeout)
            s.sendall(("\r\n".join(lines) + "\r\n\r\n").encode("latin-1"))
            return read_http_response(s, timeout)

    def ws_open(self, path="/ws", origin="own", headers=None, timeout=5.0):
        """WebSocket handshake on a new connection: (socket, status, headers, WsReader). origin "own" is
        http://<the viewer's authority>; None sends no Origin."""
        if origin == "own":
            origin = f"http://{self.authority}"
        all_headers = {"Host": self.authority, "Upgrade": "websocket", "Connection": "Upgrade",
                       "Sec-WebSocket-Key": base64.b64encode(os.urandom(16)).decode(),
                       "Sec-WebSocket-Version": "13", "Origin": origin}
        all_headers.update(headers or {})
        lines = [f"GET {path} HTTP/1.1"] + [f"{k}: {v}" for k, v in all_headers.items() if v is not None]
        s = self.connect(timeout)
        s.settimeout(timeout)
        s.sendall(("\r\n".join(lines) + "\r\n\r\n").encode("latin-1"))
        status, response_headers, rest = read_http_response(s, timeout, head_only=True)
        return s, status, response_headers, WsReader(s, rest)


def read_http_response(s, timeout, head_only=False):
    """(status, headers, body) of one HTTP response on s: body by Content-Length, or to EOF."""
    deadline = time.monotonic() + timeout
    data = b""
    while b"\r\n\r\n" not in data:
        s.settimeout(max(0.01, deadline - time.monotonic()))
        chunk = s.recv(65536)
        if not chunk:
            if not data:
                raise ConnectionError("closed without a response")
            break
        data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    headers = {}
    for line in lines[1:]:
        key, _, value = line.partition(":")
        headers[key.strip().lower()] = value.strip()
    if head_only:
        return status, headers, body
    length = int(headers.get("content-length", -1))
    while length < 0 or len(body) < length:
        s.settimeout(max(0.01, deadline - time.monotonic()))
        chunk = s.recv(65536)
        if not chunk:
            break
        body += chunk
    return status, headers, body


def ws_frame(payload, opcode=1):
    """A masked client frame (RFC 6455 5.2)."""
    if isinstance(payload, str):
        payload = payload.encode()
    mask = os.urandom(4)
    n = len(payload)
    if n < 126:
        header = struct.pack("!BB", 0x80 | opcode, 0x80 | n)
    elif n < 65536:
        header = struct.pack("!BBH", 0x80 | opcode, 0x80 | 126, n)
    else:
        header = struct.pack("!BBQ", 0x80 | opcode, 0x80 | 127, n)
    return header + mask + _mask(payload, mask)


def _mask(payload, mask):
    """payload XOR the repeated mask, four bytes at a time through one big integer (fast for 16 MiB)."""
    whole = len(payload) - len(payload) % 4
    words = int.from_bytes(payload[:whole], "big") ^ int.from_bytes(mask * (whole // 4), "big")
    return words.to_bytes(whole, "big") + bytes(b ^ mask[i % 4] for i, b in enumerate(payload[whole:]))


class WsReader:
    """Reads server frames from a socket (answers pings, so the viewer sees a live client)."""

    def __init__(self, s, initial=b""):
        self.s = s
        self.buffer = initial

    def _need(self, n, deadline):
        while len(self.buffer) < n:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError("no WebSocket frame in time")
            self.s.settimeout(remaining)
            chunk = self.s.recv(65536)
            if not chunk:
                raise ConnectionError("closed by the viewer")
            self.buffer += chunk

    def message(self, timeout=5.0):
        """The next text message (str); raises ConnectionError on a close frame or EOF."""
        deadline = time.monotonic() + timeout
        while True:
            self._need(2, deadline)
            b0, b1 = self.buffer[0], self.buffer[1]
            n, offset = b1 & 0x7F, 2
            if n == 126:
                self._need(4, deadline)
                n, offset = struct.unpack("!H", self.buffer[2:4])[0], 4
            elif n == 127:
                self._need(10, deadline)
                n, offset = struct.unpack("!Q", self.buffer[2:10])[0], 10
            self._need(offset + n, deadline)
            payload = self.buffer[offset:offset + n]
            self.buffer = self.buffer[offset + n:]
            opcode = b0 & 0x0F
            if opcode == 8:
                raise ConnectionError(f"close frame {payload[:2].hex()}")
            if opcode == 9:
                self.s.sendall(ws_frame(payload, 10))
                continue
            if opcode == 1:
                return payload.decode()


def closed_by_peer(s, timeout):
    """True when the peer closed s (EOF or reset) within timeout; data that arrives is read and
    dropped. False when it is still open at the end."""
    deadline = time.monotonic() + timeout
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return False
        readable, _, _ = select.select([s], [], [], remaining)
        if not readable:
            return False
        try:
            if not s.recv(65536):
                return True
        except (ConnectionResetError, BrokenPipeError):
            return True


def lines_matching(text, pattern):
    return [line for line in text.splitlines() if re.search(pattern, line)]
