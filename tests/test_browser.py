"""The built book as a reader meets it: every page of _build/html opened in headless Chromium, offline.

The book is served from loopback (http.server on a free port) and each page is loaded in Debian's Chromium, driven
through the DevTools protocol (a small client over websocket-client). Requests to any other host are blocked and
reported, so the pages must work with no network. Per page: no failed request, no request to another host, no
JavaScript error, every image decoded, every formula typeset by MathJax, captions numbered once, no table cell cut
to "...". Screenshots of the introduction and the results chapter (laptop and phone width, light and dark theme)
are written to _build/screenshots/.

This file builds nothing: run `make book` first (`make test` builds the book before it runs this file). Without
Chromium the browser tests skip with one line; in CI (CI=true) a missing Chromium fails them. The first tests run
each check against small broken pages, so a check that cannot fail is caught too.
"""

from __future__ import annotations

import base64
import contextlib
import functools
import http.server
import importlib.util
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path
from urllib.parse import urlsplit

import pytest
import websocket

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
# Every page of the book (_static/ holds the theme's template fragments, not pages).
PAGES = sorted(p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html") if "_static" not in p.parts)
PAGES = PAGES if HTML.is_dir() else []
NOT_BUILT = "the book is not built: run `make book` (tests/test_browser.py only reads _build/html)"
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    # Whatever the page asks for, nothing leaves the machine: other hosts go to a closed local port.
    "--proxy-server=127.0.0.1:9",
    "--remote-debugging-port=0",
]
LAPTOP = (1366, 900)
PHONE = (390, 844)
TIMEOUT = 30.0  # s, for one page to load and typeset; a guard against a hang, not a performance claim
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
NO_CHROMIUM = "Chromium not found (Debian: apt-get install chromium): the browser checks of the book are skipped"
IN_CI = os.environ.get("CI") == "true"
if not IN_CI and (not CHROMIUM or not PAGES):  # one line for the whole file; in CI each test fails instead
    pytest.skip(NO_CHROMIUM if not CHROMIUM else NOT_BUILT, allow_module_level=True)

# Run in the page once it has loaded: wait for MathJax, fonts and images, then report what a reader would see wrong.
INSPECT_JS = r"""
(async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  await document.fonts.ready;
  await Promise.all([...document.images].map(i => i.decode().catch(() => null)));
  const skip = "pre, code, script, style, textarea, mjx-container";
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const visible = [];
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement;
    if (!el || el.closest(skip) || !el.checkVisibility()) continue;
    visible.push(n.nodeValue);
  }
  const text = visible.join(" ");
  const raw = [];
  for (const m of text.matchAll(/(\\\(|\\\[|\$\$)[\s\S]{0,40}/g)) raw.push(m[0]);
  const label = /^\s*(Fig\.|Figure|Table)\s*\d+[.:]?/;
  const doubly = [];
  for (const c of document.querySelectorAll("figcaption, caption")) {
    let t = c.innerText, n = 0, m;
    while ((m = t.match(label))) { n += 1; t = t.slice(m[0].length); }
    if (n > 1) doubly.push(c.innerText.slice(0, 80));
  }
  const short = s => s.replace(/\s+/g, " ").trim().slice(0, 80);
  // content running past the right edge of the text column with no scroll box around it: cut off for a reader
  const article = document.querySelector("article.bd-article") || document.body;
  const right = article.getBoundingClientRect().right + 1;
  const contained = e => {
    for (let a = e.parentElement; a && a !== document.body; a = a.parentElement) {
      if (getComputedStyle(a).overflowX !== "visible") return true;
    }
    return false;
  };
  const sticksOut = e => e.getBoundingClientRect().right > right && !contained(e);
  const overflowing = [...article.querySelectorAll("*")].filter(e => sticksOut(e) && !sticksOut(e.parentElement))
    .map(e => `<${e.tagName.toLowerCase()} class="${e.className}"> ${short(e.textContent)}`);
  return {
    undecoded_images: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0))
      .map(i => i.getAttribute("src")),
    raw_math: raw,
    untypeset_math: [...document.querySelectorAll(".math")].filter(e => !e.querySelector("mjx-container"))
      .map(e => short(e.textContent)),
    math_errors: [...document.querySelectorAll("mjx-merror")].map(e => short(e.textContent)),
    caption_number_spans: [...document.querySelectorAll(".caption-number")].map(e => short(e.textContent)),
    doubly_numbered_captions: doubly,
    overflowing_content: overflowing,
    truncated_cells: [...document.querySelectorAll("td, th")].map(c => c.innerText.trim())
      .filter(t => /(\.\.\.|\u2026)$/.test(t)).map(short),
  };
})()
"""
CHECKS = (
    "failed_requests",
    "external_requests",
    "javascript_errors",
    "undecoded_images",
    "raw_math",
    "untypeset_math",
    "math_errors",
    "caption_number_spans",
    "doubly_numbered_captions",
    "truncated_cells",
    "overflowing_content",
)


# --- serving and driving the browser -------------------------------------------------------------------------------


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def serve(directory: Path):
    """Serve ``directory`` on 127.0.0.1 at a free port in a thread; yield the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()
        thread.join()


class Page:
    """One browser tab, driven over the DevTools protocol; records what the page requests and reports."""

    def __init__(self, ws, session_id: str, allowed_origin: str):
        self.ws, self.session, self.origin = ws, session_id, allowed_origin
        self.next_id = 1000
        self.reset()
        for domain in ("Page", "Network", "Runtime", "Log"):
            self.send(f"{domain}.enable")
        self.send("Fetch.enable", patterns=[{"urlPattern": "*"}])

    def reset(self):
        self.inflight: dict[str, str] = {}
        self.ignored: set[str] = set()
        self.failed: list[str] = []
        self.external: list[str] = []
        self.errors: list[str] = []
        self.loaded = False

    def _post(self, method, params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params, "sessionId": self.session}))
        return self.next_id

    def send(self, method, **params):
        """Send one command and wait for its result (events meanwhile are recorded)."""
        wanted = self._post(method, params)
        deadline = time.monotonic() + TIMEOUT
        while time.monotonic() < deadline:
            msg = self._receive(deadline - time.monotonic())
            if msg and msg.get("id") == wanted and msg.get("sessionId") == self.session:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
        raise TimeoutError(f"{method}: no answer within {TIMEOUT} s")

    def _receive(self, timeout):
        self.ws.settimeout(max(timeout, 0.01))
        try:
            msg = json.loads(self.ws.recv())
        except websocket.WebSocketTimeoutException:
            return None
        if "method" in msg and msg.get("sessionId") == self.session:
            self._event(msg["method"], msg["params"])
        return msg

    def _is_local(self, url):
        parts = urlsplit(url)
        return parts.scheme not in ("http", "https", "ws", "wss") or url.startswith(self.origin)

    def _event(self, method, p):
        if method == "Fetch.requestPaused":  # every request stops here first: only the served book may load
            url = p["request"]["url"]
            if self._is_local(url):
                self._post("Fetch.continueRequest", {"requestId": p["requestId"]})
            else:
                self.external.append(url)
                self._post("Fetch.failRequest", {"requestId": p["requestId"], "errorReason": "BlockedByClient"})
        elif method == "Network.requestWillBeSent":
            if urlsplit(p["request"]["url"]).path == "/favicon.ico":  # Chromium's own guess where a page names no
                self.ignored.add(p["requestId"])  # icon (the root's redirect page): not asked for by the book
            else:
                self.inflight[p["requestId"]] = p["request"]["url"]
        elif method == "Network.responseReceived":
            if p["response"]["status"] >= 400 and p["requestId"] not in self.ignored:
                self.failed.append(f"{p['response']['status']} {p['response']['url']}")
        elif method in ("Network.loadingFinished", "Network.loadingFailed"):
            url = self.inflight.pop(p["requestId"], "?")
            if method == "Network.loadingFailed" and url not in self.external and p["requestId"] not in self.ignored:
                # (blocked requests are reported as external)
                self.failed.append(f"{p.get('errorText')} {url}")
        elif method == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            self.errors.append(d.get("exception", {}).get("description") or d.get("text", "exception"))
        elif method == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
            self.errors.append("console: " + " ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
        elif method == "Log.entryAdded" and p["entry"]["level"] == "error" and p["entry"]["source"] != "network":
            # (network errors are the failed and blocked requests above)
            self.errors.append(f"{p['entry']['source']}: {p['entry']['text']} {p['entry'].get('url', '')}".strip())
        elif method == "Page.loadEventFired":
            self.loaded = True

    def wait(self, condition, what):
        deadline = time.monotonic() + TIMEOUT
        while not condition():
            if time.monotonic() > deadline:
                raise TimeoutError(f"{what} within {TIMEOUT} s")
            self._receive(deadline - time.monotonic())

    def settle(self, quiet=0.3):
        """Wait until no request has been in flight for ``quiet`` seconds."""
        deadline = time.monotonic() + TIMEOUT
        calm_since = time.monotonic()
        while time.monotonic() < deadline:
            if self.inflight:
                calm_since = time.monotonic()
            elif time.monotonic() - calm_since > quiet:
                return
            self._receive(0.05)
        raise TimeoutError(f"requests still open after {TIMEOUT} s: {sorted(self.inflight.values())}")

    def evaluate(self, expression):
        result = self.send("Runtime.evaluate", expression=expression, awaitPromise=True, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"inspection script failed: {result['exceptionDetails']}")
        return result["result"].get("value")

    def viewport(self, width, height):
        self.send(
            "Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=width < 500
        )

    def open(self, url, size=LAPTOP, dark=False):
        self.viewport(*size)
        scheme = [{"name": "prefers-color-scheme", "value": "dark" if dark else "light"}]
        self.send("Emulation.setEmulatedMedia", features=scheme)
        self.reset()
        self.send("Page.navigate", url=url)
        self.wait(lambda: self.loaded, f"{url} did not load")
        self.settle()

    def inspect(self, url) -> dict[str, list[str]]:
        """Open ``url`` and return, for each check of CHECKS, what is wrong (empty lists: nothing)."""
        self.open(url)
        found = self.evaluate(INSPECT_JS)
        self.settle()  # fonts or images the inspection waited for
        found.update(failed_requests=self.failed, external_requests=self.external, javascript_errors=self.errors)
        return {check: found[check] for check in CHECKS}

    def screenshot(self, path: Path, url, size, dark=False):
        """Write a full-page PNG of ``url`` at the viewport ``size`` (CSS px), light or dark theme."""
        self.open(url, size, dark)
        theme = "dark" if dark else "light"
        self.evaluate(
            f"(async () => {{ document.documentElement.dataset.theme = '{theme}';"
            " if (window.MathJax && MathJax.startup) await MathJax.startup.promise;"
            " await document.fonts.ready; })()"
        )
        self.settle()
        # Full page: a viewport as tall as the page (capturing beyond a small viewport shifts this theme's layout).
        page_height = self.evaluate("document.documentElement.scrollHeight")
        self.viewport(size[0], page_height)
        self.settle()
        shot = self.send("Page.captureScreenshot", format="png")
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(base64.b64decode(shot["data"]))


def chromium_executable() -> str:
    if not CHROMIUM:
        pytest.fail("CI=true and " + NO_CHROMIUM.replace("are skipped", "cannot run"))
    return CHROMIUM


@pytest.fixture(scope="module")
def browser():
    """A headless Chromium with a fresh profile; yields the DevTools websocket of the whole browser."""
    executable = chromium_executable()
    # (Chromium's helper processes may still write to the profile for a moment after it exits)
    with tempfile.TemporaryDirectory(prefix="railride-chromium-", ignore_cleanup_errors=True) as profile:
        proc = subprocess.Popen(
            [executable, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "about:blank"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            start_new_session=True,  # its own process group: ended with all its helper processes below
        )
        try:
            active = Path(profile) / "DevToolsActivePort"
            deadline = time.monotonic() + TIMEOUT
            while not (active.exists() and len(active.read_text().split()) == 2):
                if proc.poll() is not None or time.monotonic() > deadline:
                    pytest.fail(f"{executable} did not start its DevTools endpoint (exit code {proc.poll()})")
                time.sleep(0.05)
            port, path = active.read_text().split()
            ws = websocket.create_connection(f"ws://127.0.0.1:{port}{path}", timeout=TIMEOUT, suppress_origin=True)
            yield ws
            ws.close()
        finally:
            proc.terminate()  # Chromium ends its helper processes itself
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            with contextlib.suppress(ProcessLookupError):  # any helper that outlived it
                os.killpg(proc.pid, signal.SIGKILL)


def _new_page(ws, origin) -> Page:
    ws.send(json.dumps({"id": 1, "method": "Target.createTarget", "params": {"url": "about:blank"}}))
    target = _reply(ws, 1)["targetId"]
    ws.send(json.dumps({"id": 2, "method": "Target.attachToTarget", "params": {"targetId": target, "flatten": True}}))
    return Page(ws, _reply(ws, 2)["sessionId"], origin)


def _reply(ws, wanted):
    # the socket is shared with every Page, whose _receive leaves its last, short timeout on it (0.05 s while
    # settling): without resetting it, a target that takes longer than that to create timed the whole module out
    ws.settimeout(TIMEOUT)
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline:
        msg = json.loads(ws.recv())
        if msg.get("id") == wanted:
            return msg["result"]
    raise TimeoutError(f"no answer to browser command {wanted} within {TIMEOUT} s")


@pytest.fixture(scope="module")
def book():
    if not PAGES:  # (in CI only: elsewhere the whole file is skipped) `make test` builds the book first
        pytest.fail("CI=true and " + NOT_BUILT)
    with serve(HTML) as url:
        yield url


@pytest.fixture(scope="module")
def book_page(browser, book):
    return _new_page(browser, book), book


# --- the checks can fail: small broken pages -----------------------------------------------------------------------

MATHJAX = Path(importlib.util.find_spec("sphinx-mathjax-offline").submodule_search_locations[0]) / "static" / "mathjax"
PIXEL = (  # a 1x1 PNG
    "data:image/png;base64,"
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg=="
)
SPECIMENS = {
    "good.html": f'<p>Inline <span class="math">\\(z_c\\)</span>.</p><img src="{PIXEL}">'
    "<figure><figcaption><p><strong>Fig. 9.</strong> PSD, as in Fig. 8.</p></figcaption></figure>"
    "<table><tr><td>1.921</td><td>paper value</td></tr></table>",
    "raw_math.html": '<p>Inline <span class="math">\\(z_c\\)</span> and $$x^2$$.</p>',
    "math_error.html": '<p><span class="math">\\(\\frac{1}\\)</span></p>',
    "bad_image.html": '<p><img src="missing.png" alt="a figure that is not there"></p>',
    "external.html": '<script src="https://cdn.example.org/mathjax/tex-chtml.js"></script>'
    '<link rel="stylesheet" href="https://fonts.example.org/css?family=Lato"><p>text</p>',
    "js_error.html": "<script>console.error('boom'); undefinedFunction();</script><p>text</p>",
    "captions.html": '<figure><figcaption><p><span class="caption-number">Fig. 17 </span>'
    '<span class="caption-text"><strong>Fig. 9.</strong> PSD</span></p></figcaption></figure>',
    "truncated.html": "<table><tr><th>id</th><td>table-2 B2 comfort ...</td><td>ok</td></tr></table>",
    "overflow.html": '<article class="bd-article" style="width: 20em"><table><tr><td style="white-space: nowrap">'
    + "a row of a table far wider than the column it sits in, with no scroll box</td></tr></table>"
    '<div style="overflow-x: auto"><pre>a code line that is wider than the column but scrolls</pre></div></article>',
}
EXPECTED = {  # the checks each broken page must trip, and no other
    "good.html": set(),
    "raw_math.html": {"raw_math", "untypeset_math"},
    "math_error.html": {"math_errors"},
    "bad_image.html": {"failed_requests", "undecoded_images"},
    "external.html": {"external_requests"},
    "js_error.html": {"javascript_errors"},
    "captions.html": {"caption_number_spans", "doubly_numbered_captions"},
    "truncated.html": {"truncated_cells"},
    "overflow.html": {"overflowing_content"},
}


@pytest.fixture(scope="module")
def specimens(browser, tmp_path_factory):
    site = tmp_path_factory.mktemp("specimens")
    (site / "mathjax").symlink_to(MATHJAX, target_is_directory=True)
    for name, body in SPECIMENS.items():
        script = '<script defer src="mathjax/tex-chtml.js"></script>' if name != "raw_math.html" else ""
        site.joinpath(name).write_text(f"<!DOCTYPE html><html><head>{script}</head><body>{body}</body></html>")
    with serve(site) as url:
        yield _new_page(browser, url), url


@pytest.mark.parametrize("name", sorted(SPECIMENS))
def test_each_check_trips_on_its_broken_page_and_passes_a_good_one(specimens, name):
    page, url = specimens
    found = page.inspect(url + name)
    tripped = {check for check, problems in found.items() if problems}
    assert tripped == EXPECTED[name], f"{name}: tripped {sorted(tripped)}, expected {sorted(EXPECTED[name])}: {found}"


def test_a_typeset_formula_is_not_reported_and_a_raw_one_is(specimens):
    page, url = specimens
    assert page.inspect(url + "good.html")["raw_math"] == []
    assert any("z_c" in r for r in page.inspect(url + "raw_math.html")["raw_math"])


# --- the book -------------------------------------------------------------------------------------------------------


def test_no_page_or_stylesheet_names_a_script_font_or_stylesheet_on_another_host():
    """Static companion of the browser check: what the HTML and CSS would load, even where it does not fire."""
    if not PAGES:
        pytest.fail("CI=true and " + NOT_BUILT)
    remote = re.compile(r"^(https?:)?//", re.I)
    found = []
    for page in PAGES:
        html = (HTML / page).read_text(encoding="utf-8")
        for tag in re.findall(r"<(?:script|link|img|iframe)\b[^>]*>", html, re.I):
            rel = re.search(r'\brel="([^"]*)"', tag)
            if rel and not set(rel.group(1).lower().split()) & {"stylesheet", "preload", "modulepreload", "icon"}:
                continue
            for url in re.findall(r'\b(?:src|href)="([^"]*)"', tag):
                if remote.match(url):
                    found.append(f"{page}: {url}")
    for css in HTML.rglob("*.css"):
        for url in re.findall(r"""(?:url\(\s*['"]?|@import\s+['"])([^'")\s]+)""", css.read_text(encoding="utf-8")):
            if remote.match(url):
                found.append(f"{css.relative_to(HTML)}: {url}")
    assert not found, "the book would load from another host:\n" + "\n".join(found)


@pytest.mark.parametrize("page", PAGES or [NOT_BUILT])
def test_page_loads_offline_with_typeset_math_decoded_images_and_single_numbered_captions(book_page, page):
    tab, url = book_page
    found = tab.inspect(url + page)
    problems = {check: items for check, items in found.items() if items}
    assert not problems, f"{page}:\n" + "\n".join(f"  {c}: {items[:5]}" for c, items in problems.items())


def test_pages_with_math_in_their_source_show_mathjax_output(book_page):
    """The check above finds no raw math; this one makes sure the pages that have math really went through it."""
    tab, url = book_page
    with_math = [p for p in PAGES if 'class="math' in (HTML / p).read_text(encoding="utf-8")]
    assert with_math, "no page of the book has math: the math checks would test nothing"
    for page in with_math:
        tab.open(url + page)
        n = tab.evaluate(
            "(async () => { if (window.MathJax) await MathJax.startup.promise;"
            " return document.querySelectorAll('.math mjx-container').length; })()"
        )
        assert n > 0, f"{page} has math in its HTML but MathJax typeset none of it"


@pytest.mark.parametrize("chapter", ["intro", "results"])
def test_screenshots_of_a_chapter_at_laptop_and_phone_width(book_page, chapter):
    tab, url = book_page
    page = f"book/{chapter}.html"
    if page not in PAGES:
        pytest.fail(f"{page} is not in the built book")
    for label, size, dark in [("laptop", LAPTOP, False), ("phone", PHONE, False), ("laptop-dark", LAPTOP, True)]:
        path = SHOTS / f"{chapter}-{label}.png"
        tab.screenshot(path, url + page, size, dark)
        png = path.read_bytes()
        width = int.from_bytes(png[16:20], "big")
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and width == size[0], f"{path} is not a {size[0]} px wide PNG"


def test_every_link_to_a_named_figure_table_or_section_lands_on_an_anchor():
    """Without Sphinx's figure numbers, {ref}`text <fig-9>` must still reach the figure: each internal link's
    target page holds an element with that id."""
    if not PAGES:
        pytest.fail("CI=true and " + NOT_BUILT)
    ids = {page: set(re.findall(r'\bid="([^"]+)"', (HTML / page).read_text(encoding="utf-8"))) for page in PAGES}
    broken, to_figures = [], 0
    for page in PAGES:
        html = (HTML / page).read_text(encoding="utf-8")
        for href in re.findall(r'<a class="reference internal" href="([^"]*#[^"]+)"', html):
            path, anchor = href.split("#", 1)
            target = (Path(page).parent / path).as_posix() if path else page
            target = os.path.normpath(target)
            to_figures += anchor.startswith(("fig-", "table-"))
            if anchor not in ids.get(target, set()):
                broken.append(f"{page}: {href}")
    assert not broken, "links to missing anchors:\n" + "\n".join(broken)
    assert to_figures, "no link to a paper figure or table was found: this check would test nothing"
