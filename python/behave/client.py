# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""The socket client: one connection, requests answered in order, watch as an iterator."""

import collections
import itertools
import json
import os
import socket
import time

PROTO_MAJOR = 1
SYSTEM_SOCKET_PATH = "/run/behaved/behaved.sock"
MAX_LINE_BYTES = 4096


class BehaveError(Exception):
    """Anything this client raises."""


class ConnectError(BehaveError):
    """No daemon could be reached on the socket (the message names the path tried)."""


class ConnectionClosed(BehaveError):
    """The daemon closed the connection (its last ERROR, if any, is the message)."""


class ProtocolError(BehaveError):
    """The daemon sent something this client does not understand."""


class RequestError(BehaveError):
    """The daemon answered a request with an ERROR."""

    def __init__(self, request, reply):
        self.request = request
        self.reply = reply
        super().__init__(reply.get("message", "error"))


class PermissionDenied(RequestError):
    """A change from a peer that may only read (join socket.control_group)."""


def default_socket_path():
    """Where behavectl looks: /run/behaved, then $XDG_RUNTIME_DIR, then /tmp/behaved-UID."""
    if os.path.exists(SYSTEM_SOCKET_PATH):
        return SYSTEM_SOCKET_PATH
    xdg = os.environ.get("XDG_RUNTIME_DIR")
    if xdg and os.path.exists(os.path.join(xdg, "behaved.sock")):
        return os.path.join(xdg, "behaved.sock")
    return "/tmp/behaved-%d.sock" % os.getuid()


def connect(path=None, timeout=5.0):
    """A Client connected to the daemon at `path` (default: default_socket_path())."""
    return Client(path, timeout)


class Client:
    """One connection to behaved. Not thread-safe: use one Client per thread."""

    def __init__(self, path=None, timeout=5.0):
        self.path = path or default_socket_path()
        self.timeout = timeout
        self._ids = itertools.count(1)
        self._buffer = b""
        self._unsolicited = collections.deque()  # EVENTs and watched STATUS met on the way
        self._watching = False
        self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self._sock.settimeout(timeout)
        try:
            self._sock.connect(self.path)
        except OSError as e:
            self._sock.close()
            hint = ""
            if isinstance(e, PermissionError):
                hint = " (join the socket's group, socket.group in behaved.toml)"
            elif isinstance(e, (FileNotFoundError, ConnectionRefusedError)):
                hint = " (is behaved running? give its socket.path)"
            raise ConnectError("%s: %s%s" % (self.path, e.strerror or e, hint)) from e
        self.version = self._receive()
        if self.version.get("class") != "VERSION":
            self.close()
            raise ConnectionClosed(self.version.get("message", "no VERSION greeting"))
        if self.version.get("proto_major") != PROTO_MAJOR:
            self.close()
            raise ProtocolError("protocol %s is not %d" % (self.version.get("proto_major"), PROTO_MAJOR))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        if self._sock is not None:
            self._sock.close()
            self._sock = None

    # Reads: anyone who can connect may make them.
    def status(self):
        return self.request({"class": "status"})

    def stats(self):
        return self.request({"class": "stats"})

    # Changes: root, the daemon's user or socket.control_group. Each returns the OK reply,
    # which carries the state that resulted.
    def mode(self, mode):
        """idle, auto, manual, dock or undock."""
        return self.request({"class": "mode", "mode": mode})

    def enable(self, name):
        return self.request({"class": "enable", "name": name})

    def disable(self, name):
        return self.request({"class": "disable", "name": name})

    def drive(self, left_mm_s, right_mm_s, for_s=None):
        """Wheel speeds in manual mode. Lasts for_s or the dead-man timeout (500 ms by
        default), whichever is shorter: renew it more often than that to keep driving."""
        request = {"class": "drive", "left_mm_s": left_mm_s, "right_mm_s": right_mm_s}
        if for_s is not None:
            request["for_s"] = for_s
        return self.request(request)

    def reload(self):
        return self.request({"class": "reload"})

    def locate(self):
        """The robot plays a short chirp so that it can be found; it does not move."""
        return self.request({"class": "locate"})

    def watch(self, rate_hz=10.0, timeout=None):
        """Yields every STATUS (at rate_hz) and EVENT, until the caller stops iterating.
        `timeout` (seconds) bounds the wait for each message; None: the client's timeout."""
        reply = self.request({"class": "watch", "rate_hz": rate_hz})
        if reply.get("class") != "WATCH":
            raise ProtocolError("watch answered with %s" % reply.get("class"))
        self._watching = True
        try:
            while True:
                if self._unsolicited:
                    yield self._unsolicited.popleft()
                else:
                    yield self._receive(timeout)
        finally:
            # The stream stops; its reply and whatever was in flight are passed over.
            self._watching = False
            self._unsolicited.clear()
            if self._sock is not None:
                self._send({"class": "watch", "enable": False, "id": "py-unwatch"})

    def request(self, request):
        """Sends one request object and returns its reply; an ERROR raises RequestError."""
        request = dict(request)
        request.setdefault("id", "py-%d" % next(self._ids))
        self._send(request)
        while True:
            message = self._receive()
            if message.get("id") == request["id"]:
                break
            if message.get("class") == "ERROR" and "id" not in message:
                raise ConnectionClosed(message.get("message", "error"))
            if self._watching and "id" not in message:
                self._unsolicited.append(message)  # for watch() to yield in order
        if message.get("class") == "ERROR":
            error = PermissionDenied if "permission denied" in message.get("message", "") else RequestError
            raise error(request, message)
        return message

    def _send(self, message):
        if self._sock is None:
            raise ConnectionClosed("the client is closed")
        line = json.dumps(message, separators=(",", ":")).encode() + b"\n"
        if len(line) > MAX_LINE_BYTES:
            raise BehaveError("request longer than %d bytes" % MAX_LINE_BYTES)
        try:
            self._sock.sendall(line)
        except OSError as e:
            raise ConnectionClosed("%s: %s" % (self.path, e)) from e

    def _receive(self, timeout=None):
        if self._sock is None:
            raise ConnectionClosed("the client is closed")
        deadline = time.monotonic() + (self.timeout if timeout is None else timeout)
        while b"\n" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("no message from behaved within the timeout")
            self._sock.settimeout(left)
            try:
                chunk = self._sock.recv(65536)
            except socket.timeout as e:
                raise TimeoutError("no message from behaved within the timeout") from e
            except OSError as e:
                raise ConnectionClosed("%s: %s" % (self.path, e)) from e
            if not chunk:
                raise ConnectionClosed("behaved closed the connection")
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        try:
            message = json.loads(line)
        except ValueError as e:
            raise ProtocolError("not JSON from behaved: %r" % line[:80]) from e
        if not isinstance(message, dict) or not isinstance(message.get("class"), str):
            raise ProtocolError("a message without a class: %r" % line[:80])
        return message
