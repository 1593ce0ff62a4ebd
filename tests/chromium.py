"""Headless Chromium driven over the DevTools protocol on a pipe (standard library only).

``open_page(path)`` loads a local file with the network disabled (a closed proxy, no name
resolution, offline emulation), records every request, exception and console or log error,
and keeps the browser for DOM queries (:meth:`Page.evaluate`) and screenshots
(:meth:`Page.screenshot`). Chromium is the Debian package ``chromium`` (``/usr/bin/chromium``);
when it is missing :func:`chromium_path` fails the test, it never skips.
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import select
import shutil
import struct
import subprocess
import tempfile
import time
import zlib
from pathlib import Path
from typing import Any

FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
    "--proxy-server=http://127.0.0.1:9",
    "--host-resolver-rules=MAP * ~NOTFOUND",
    "--remote-debugging-pipe",
)
"""The flags of the machine notes, plus a closed proxy and no name resolution: no network."""
TIMEOUT = 60.0 * float(os.environ.get("JACOB_TEST_TIME_FACTOR", "1") or 1)


def chromium_path() -> str:
    """The Chromium executable (``$JACOB_CHROMIUM``, /usr/bin/chromium or on PATH), or fail."""
    import pytest

    for candidate in (os.environ.get("JACOB_CHROMIUM"), "/usr/bin/chromium", "chromium"):
        if candidate and (found := shutil.which(candidate)):
            return found
    pytest.fail("chromium is not installed (apt-get install chromium; .ci/run installs it)")


class BrowserError(RuntimeError):
    """The browser did not answer, or answered with an error."""


class Page:
    """One page of a headless Chromium; use :func:`open_page`."""

    def __init__(self, executable: str, width: int = 1400, height: int = 900) -> None:
        self._profile = tempfile.TemporaryDirectory(prefix="jacob-chromium-")
        to_browser, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def descriptors() -> None:  # the protocol's fds 3 (commands in) and 4 (replies out)
            high_in = fcntl.fcntl(to_browser, fcntl.F_DUPFD, 10)
            high_out = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(high_in, 3)
            os.dup2(high_out, 4)

        self.process = subprocess.Popen(
            [executable, *FLAGS, f"--user-data-dir={self._profile.name}", "about:blank"],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            preexec_fn=descriptors,  # a single-threaded test helper: preexec_fn is safe
            pass_fds=(3, 4),  # kept open by the child after descriptors() made them
        )
        os.close(to_browser)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.session: str | None = None
        self.events: list[dict[str, Any]] = []
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)
        attached = self.send(
            "Target.attachToTarget",
            {"targetId": target["targetId"], "flatten": True},
            session=False,
        )
        self.session = attached["sessionId"]
        for domain in ("Page", "Network", "Runtime", "Log"):
            self.send(f"{domain}.enable")
        self.send(
            "Network.emulateNetworkConditions",
            {"offline": True, "latency": 0, "downloadThroughput": -1, "uploadThroughput": -1},
        )
        self.send(
            "Emulation.setDeviceMetricsOverride",
            {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False},
        )

    # ----- protocol ---------------------------------------------------------------------------
    def _read_message(self, deadline: float) -> dict[str, Any]:
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._from_browser], [], [], left)[0]:
                raise BrowserError("chromium did not answer in time")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise BrowserError("chromium closed the DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method: str, params: dict | None = None, *, session: bool = True) -> Any:
        """Send one command and return its result (events that arrive meanwhile are kept)."""
        self._next_id += 1
        command: dict[str, Any] = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self.session:
            command["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(command).encode() + b"\0")
        deadline = time.monotonic() + TIMEOUT
        while True:
            message = self._read_message(deadline)
            if message.get("id") == self._next_id:
                if "error" in message:
                    raise BrowserError(f"{method}: {message['error']}")
                return message.get("result", {})
            if "method" in message:
                self.events.append(message)

    def wait_for(self, event: str) -> dict[str, Any]:
        """The first event called ``event`` (already received or the next ones)."""
        deadline = time.monotonic() + TIMEOUT
        while True:
            for message in self.events:
                if message["method"] == event:
                    return message
            self.events.append(self._read_message(deadline))

    # ----- page ---------------------------------------------------------------------------------
    def open(self, path: Path) -> None:
        """Load ``path`` and wait until its load event and ``body[data-ready]`` (or timeout)."""
        self.url = path.resolve().as_uri()
        self.send("Page.navigate", {"url": self.url})
        self.wait_for("Page.loadEventFired")
        deadline = time.monotonic() + TIMEOUT
        while time.monotonic() < deadline:
            if self.evaluate("document.body && document.body.getAttribute('data-ready')"):
                return
            time.sleep(0.1)

    def evaluate(self, expression: str) -> Any:
        """The JSON value of a JavaScript expression in the page."""
        result = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        if "exceptionDetails" in result:
            raise BrowserError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def requests(self) -> list[str]:
        """Every URL the page asked for, except the page itself."""
        return [
            e["params"]["request"]["url"]
            for e in self.events
            if e["method"] == "Network.requestWillBeSent"
            and e["params"]["request"]["url"] != self.url
        ]

    def errors(self) -> list[str]:
        """Uncaught exceptions, console errors and warnings, and error log entries."""
        found = []
        for e in self.events:
            method, params = e["method"], e.get("params", {})
            if method == "Runtime.exceptionThrown":
                details = params["exceptionDetails"]
                thrown = details.get("exception", {}).get("description", "")
                found.append(f"{details.get('text')}: {thrown} (line {details.get('lineNumber')})")
            elif method == "Runtime.consoleAPICalled" and params["type"] in (
                "error",
                "warning",
                "assert",
            ):
                found.append(f"console.{params['type']}: {json.dumps(params['args'])[:300]}")
            elif method == "Log.entryAdded" and params["entry"]["level"] in ("error", "warning"):
                found.append(f"log: {params['entry'].get('text')} {params['entry'].get('url')}")
        return found

    def screenshot(self, clip: dict[str, float] | None = None) -> bytes:
        """A PNG of the viewport, the whole page (``clip=None``: full height) or a rectangle."""
        if clip is None:
            size = self.evaluate(
                "[document.documentElement.scrollWidth, document.documentElement.scrollHeight]"
            )
            clip = {"x": 0, "y": 0, "width": size[0], "height": size[1]}
        params = {
            "format": "png",
            "captureBeyondViewport": True,
            "clip": {"scale": 1, **clip},
        }
        return base64.b64decode(self.send("Page.captureScreenshot", params)["data"])

    def close(self) -> None:
        """Stop the browser (this process's child only) and remove its profile."""
        try:
            self.send("Browser.close", session=False)
            self.process.wait(timeout=TIMEOUT)
        except (BrowserError, OSError, subprocess.TimeoutExpired):
            self.process.kill()
            self.process.wait()
        finally:
            os.close(self._to_browser)
            os.close(self._from_browser)
            self._profile.cleanup()


def open_page(path: Path, **size: int) -> Page:
    """A headless Chromium showing ``path`` with no network (close it when done)."""
    page = Page(chromium_path(), **size)
    try:
        page.open(path)
    except BaseException:
        page.close()
        raise
    return page


def png_pixels(data: bytes) -> tuple[int, int, list[bytes]]:
    """Width, height and the raw rows (RGB or RGBA, 8 bits) of a non-interlaced PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    position, chunks, header = 8, [], b""
    while position < len(data):
        (length,) = struct.unpack(">I", data[position : position + 4])
        kind = data[position + 4 : position + 8]
        body = data[position + 8 : position + 8 + length]
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            chunks.append(body)
        position += 12 + length
    width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", header)
    assert depth == 8 and colour in (2, 6) and interlace == 0, (depth, colour, interlace)
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    rows: list[bytes] = []
    previous = bytearray(stride)
    for y in range(height):
        kind, line = (
            raw[y * (stride + 1)],
            bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)]),
        )
        for x in range(stride):
            left = line[x - channels] if x >= channels else 0
            up = previous[x]
            corner = previous[x - channels] if x >= channels else 0
            if kind == 1:
                line[x] = (line[x] + left) & 0xFF
            elif kind == 2:
                line[x] = (line[x] + up) & 0xFF
            elif kind == 3:
                line[x] = (line[x] + (left + up) // 2) & 0xFF
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                predictor = left if pa <= pb and pa <= pc else up if pb <= pc else corner
                line[x] = (line[x] + predictor) & 0xFF
        rows.append(bytes(line))
        previous = line
    return width, height, rows


def luminance_variance(data: bytes, step: int = 4) -> float:
    """Variance of the grey level over every ``step``-th pixel of a PNG (0 for a blank image)."""
    width, _, rows = png_pixels(data)
    channels = len(rows[0]) // width if rows else 3
    values = []
    for row in rows[::step]:
        for x in range(0, width, step):
            r, g, b = row[x * channels : x * channels + 3]
            values.append(0.299 * r + 0.587 * g + 0.114 * b)
    mean = sum(values) / len(values)
    return sum((v - mean) ** 2 for v in values) / len(values)
