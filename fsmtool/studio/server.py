"""The studio's web server: bound to 127.0.0.1, a random token in every URL, other origins refused.

GET / serves the page; GET /data waits (long poll) for a version of the run newer than the page's; POST
/edit, /undo, /push and /clear change the file or the run. Requests without the token, from another
origin or naming another host are refused before anything is read; a body is at most MAX_BODY bytes.

The page is page.html (package data), one file with no library and nothing from the network: it draws
each geom projected on the chosen view (side, front, top, or an oblique one following the body), the
states, a channel against its target and the gait cycle against the human band, and puts every text
from the file or the run in through ``textContent``, never as HTML.
"""

from __future__ import annotations

import json
import secrets
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, urlsplit

from fsmtool.errors import FsmtoolError

HOST = "127.0.0.1"
MAX_BODY = 4096  # [bytes] of a request body: an edit or a push is a few dozen
LONG_POLL = 20.0  # [s] a /data request waits this long for a new version before answering 204


class Studio:
    """A session served on ``port`` (0: a free one); ``url`` holds the token."""

    def __init__(self, session, port: int = 0, page: str | None = None) -> None:
        from importlib.resources import files

        self.session, self.token = session, secrets.token_urlsafe(24)
        self.page = page or files("fsmtool.studio").joinpath("page.html").read_text(encoding="utf-8")
        handler = type("Handler", (_Handler,), {"studio": self})
        self.httpd = ThreadingHTTPServer((HOST, port), handler)
        self.httpd.daemon_threads = True
        self.port = self.httpd.server_address[1]
        self.url = f"http://{HOST}:{self.port}/?t={self.token}"
        self._threads: list[threading.Thread] = []

    def start(self) -> None:
        """Serve and watch the file in background threads."""
        for target in (self.httpd.serve_forever, self.session.watch):
            thread = threading.Thread(target=target, daemon=True)
            thread.start()
            self._threads.append(thread)

    def close(self) -> None:
        self.session.stop()
        self.httpd.shutdown()
        self.httpd.server_close()


class _Handler(BaseHTTPRequestHandler):
    studio: Studio

    def log_message(self, *args) -> None:  # the CLI prints; the server stays quiet
        pass

    def _allowed(self) -> dict | None:
        """The query when the request carries the token, names this host and comes from no other origin."""
        studio = self.studio
        query = parse_qs(urlsplit(self.path).query)
        token = (query.get("t") or [""])[0]
        own = {f"{HOST}:{studio.port}", f"localhost:{studio.port}"}
        origin = self.headers.get("Origin")
        if (self.headers.get("Host") not in own or (origin is not None and origin != f"http://{HOST}:{studio.port}")
                or not secrets.compare_digest(token.encode(), studio.token.encode())):
            self._send(HTTPStatus.FORBIDDEN, {"error": "forbidden"})
            return None
        return query

    def do_GET(self) -> None:  # noqa: N802 - http.server's name
        query = self._allowed()
        if query is None:
            return
        route = urlsplit(self.path).path
        if route == "/":
            page = self.studio.page.replace("@TOKEN@", self.studio.token)
            self._send(HTTPStatus.OK, page.encode(), "text/html; charset=utf-8")
        elif route == "/data":
            try:
                since = int((query.get("v") or ["0"])[0])
            except ValueError:
                since = 0
            data = self.studio.session.state(since, LONG_POLL)
            self._send(HTTPStatus.OK, data) if data is not None else self._send(HTTPStatus.NO_CONTENT, b"")
        else:
            self._send(HTTPStatus.NOT_FOUND, {"error": "no such page"})

    def do_POST(self) -> None:  # noqa: N802
        if self._allowed() is None:
            return
        length = int(self.headers.get("Content-Length") or 0)
        if not 0 <= length <= MAX_BODY:
            self._send(HTTPStatus.REQUEST_ENTITY_TOO_LARGE, {"error": f"at most {MAX_BODY} bytes"})
            return
        try:
            body = json.loads(self.rfile.read(length) or b"{}")
            self._act(urlsplit(self.path).path, body if isinstance(body, dict) else {})
        except (ValueError, TypeError, KeyError) as exc:
            self._send(HTTPStatus.BAD_REQUEST, {"error": f"bad request: {type(exc).__name__}"})
        except FsmtoolError as exc:
            self._send(HTTPStatus.BAD_REQUEST, {"error": str(exc)})

    def _act(self, route: str, body: dict) -> None:
        session = self.studio.session
        if route == "/edit":
            session.edit(str(body["pointer"]), float(body["value"]))
        elif route == "/undo":
            session.undo()
        elif route == "/push":
            session.push(float(body["at"]), float(body["force"]), float(body.get("angle", 0.0)))
        elif route == "/clear":
            session.clear_pushes()
        else:
            self._send(HTTPStatus.NOT_FOUND, {"error": "no such action"})
            return
        self._send(HTTPStatus.OK, {"version": session.version})

    def _send(self, status: HTTPStatus, body, kind: str = "application/json") -> None:
        data = json.dumps(body, allow_nan=False).encode() if isinstance(body, dict) else body
        self.send_response(status)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(data)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Content-Security-Policy", "default-src 'self' 'unsafe-inline'; connect-src 'self'")
        self.end_headers()
        self.wfile.write(data)
