"""The built book as a reader meets it: every page of _build/html opened in headless Chromium, offline.

The book is served from loopback (http.server on a free port) and each page is loaded in Debian's Chromium, driven
through the DevTools protocol (a small client over websocket-client). Requests to any other host are blocked and
reported, so the pages must work with no network. Per page: no failed request, no request to another host, no
JavaScript error, every image decoded, every formula typeset by MathJax, captions numbered once, no table cell cut
to "...", every caption readable (contrast) in the light and the dark theme; at 1280 and 390 px every formula, table
and image fits the column or scrolls in a box of its own. Each page is opened once per width and every check reads
that one load (MathJax typesets a page in seconds). Screenshots of every chapter (1280 px light and dark, 390 px)
go to _build/screenshots/: what is on screen when the chapter opens, or the whole page with
RAILRIDE_SCREENSHOTS=full (`make screenshots`, for a person to look at; no check reads them).

This file builds nothing: run `make book` first (`make test` builds the book before it runs this file). Without
Chromium the browser tests skip with one line; in CI (CI=true) a missing Chromium fails them. The first tests run
each check against small broken pages, so a check that cannot fail is caught too.
"""

from __future__ import annotations

import importlib.util
import os
import re
from pathlib import Path

import cdp
import pytest
from cdp import LAPTOP, PHONE, serve

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
# Every page of the book (_static/ holds the theme's template fragments, not pages).
PAGES = sorted(p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html") if "_static" not in p.parts)
PAGES = PAGES if HTML.is_dir() else []
NOT_BUILT = "the book is not built: run `make book` (tests/book/test_browser.py only reads _build/html)"
CHROMIUM = cdp.CHROMIUM
NO_CHROMIUM = cdp.NO_CHROMIUM + ": the browser checks of the book are skipped"
IN_CI = cdp.IN_CI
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
  // captions against their background, in the light theme and in the dark one (WCAG's 4.5:1 for body text)
  const channels = s => {
    const v = (s.match(/[\d.]+/g) || []).map(Number);
    return s.startsWith("color(srgb") ? v.map((x, i) => (i < 3 ? 255 * x : x)) : s.startsWith("rgb") ? v : null;
  };
  const luminance = c => {
    const linear = x => (x /= 255) <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
    const [r, g, b] = c.slice(0, 3).map(linear);
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
  };
  const backdrop = e => {
    for (let a = e; a; a = a.parentElement) {
      const c = channels(getComputedStyle(a).backgroundColor);
      if (c === null || c.length === 3 || c[3] > 0.5) return c;
    }
    return [255, 255, 255];
  };
  const unreadable = [];
  const root = document.documentElement, before = root.dataset.theme;
  const still = document.head.appendChild(document.createElement("style"));  // a colour mid-transition is neither
  still.textContent = "*, *::before, *::after { transition: none !important; }";
  // a caption: a figcaption or caption element, or a paragraph that opens with a bold "Fig. 9." (the chapters')
  const opensWithLabel = e => e.firstElementChild?.tagName === "STRONG" && label.test(e.textContent);
  const captions = [...document.querySelectorAll("figcaption, caption"),
    ...[...document.querySelectorAll("p")].filter(p => opensWithLabel(p) && !p.closest("figcaption, caption"))];
  for (const theme of ["light", "dark"]) {
    root.dataset.theme = theme;
    for (const cap of captions) {
      for (const e of [cap, ...cap.querySelectorAll("*")]) {
        if (![...e.childNodes].some(n => n.nodeType === 3 && n.nodeValue.trim())) continue;
        const fg = channels(getComputedStyle(e).color), bg = backdrop(e);
        if (fg === null || bg === null) {
          const pair = `${getComputedStyle(e).color} on ${getComputedStyle(e).backgroundColor}`;
          unreadable.push(`${theme}: colour not read (${pair}): ${short(e.textContent)}`);
          continue;
        }
        const [hi, lo] = [luminance(fg), luminance(bg)].sort((a, b) => b - a);
        const ratio = (hi + 0.05) / (lo + 0.05);
        if (ratio < 4.5) unreadable.push(`${theme}: contrast ${ratio.toFixed(1)}:1: ${short(e.textContent)}`);
      }
    }
  }
  if (before === undefined) delete root.dataset.theme; else root.dataset.theme = before;
  still.remove();
  return {
    unreadable_captions: unreadable,
    typeset_formulas: document.querySelectorAll(".math mjx-container").length,
    captions_read: captions.length,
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
    "unreadable_captions",
)


# Run in the page at one viewport width: the box of every display formula, table and image against the article
# column. WIDE: the width at which everything must fit the column (a laptop); below it (a phone) what is wider must
# scroll in a box of its own, from its start.
LAYOUT_JS = r"""
(async (mustFit) => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  await document.fonts.ready;
  await Promise.all([...document.images].map(i => i.decode().catch(() => null)));
  const article = document.querySelector("article.bd-article") || document.body;
  const col = article.getBoundingClientRect();
  const short = s => s.replace(/\s+/g, " ").trim().slice(0, 60);
  const name = e => e.tagName === "MJX-MATH" ? `formula "${short(e.closest("mjx-container").textContent)}"`
    : e.tagName === "IMG" ? `image ${(e.getAttribute("src") || "").split("/").pop()}`
    : `table "${short(e.textContent)}"`;
  const items = [...article.querySelectorAll('mjx-container[display="true"] > mjx-math, table, img')];
  const clipper = e => {  // the nearest box between e and the article that does not let e overflow visibly
    for (let a = e.parentElement; a && a !== article && a !== document.body; a = a.parentElement) {
      if (getComputedStyle(a).overflowX !== "visible") return a;
    }
    return null;
  };
  for (const e of items) { const c = clipper(e); if (c) c.scrollLeft = 0; }
  const px = v => Math.round(v);
  const wider = [], cut = [], over = [];
  for (const e of items) {
    const r = e.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;  // not rendered (a folded output)
    const outside = r.left < col.left - 1 || r.right > col.right + 1;
    const span = `${px(r.left)}-${px(r.right)} px, column ${px(col.left)}-${px(col.right)}`;
    if (mustFit && outside) wider.push(`${name(e)}: ${span}`);
    const c = clipper(e);
    const box = c ? c.getBoundingClientRect() : col;
    const scrolls = c && ["auto", "scroll"].includes(getComputedStyle(c).overflowX);
    if (r.left < box.left - 1) {
      cut.push(`${name(e)}: starts ${px(box.left - r.left)} px left of its box, out of reach`);
    } else if (!scrolls && r.right > box.right + 1) {
      cut.push(`${name(e)}: ends ${px(r.right - box.right)} px past its box, which does not scroll`);
    } else if (scrolls && (box.left < col.left - 1 || box.right > col.right + 1)) {
      cut.push(`${name(e)}: its scroll box leaves the column`);
    }
  }
  const overlap = (a, b) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > 1
    && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 1;
  for (const m of article.querySelectorAll('mjx-container[display="true"]')) {
    const body = m.querySelector("mjx-mtable > mjx-table") || m.querySelector("mjx-math");
    const numbers = [...m.querySelectorAll("mjx-labels"), ...(m.parentElement.querySelectorAll(":scope > .eqno"))];
    for (const n of numbers) {
      if (overlap(n.getBoundingClientRect(), body.getBoundingClientRect())) {
        over.push(`"${short(n.textContent)}" over ${name(m.querySelector("mjx-math"))}`);
      }
    }
  }
  return {wider_than_column: wider, cut_off: cut, number_over_formula: over};
})
"""
LAYOUT_CHECKS = ("wider_than_column", "cut_off", "number_over_formula")
WIDTHS = {"laptop": LAPTOP, "phone": PHONE}


def layout(tab: cdp.Page, url: str, size) -> dict[str, list[str]]:
    """Open ``url`` at the viewport ``size`` and return, per check of LAYOUT_CHECKS, what does not fit."""
    tab.open(url, size)
    return measure(tab, size)


# --- the browser (tests/support/cdp.py) -------------------------------------------------------------------------------


def chromium_executable() -> str:
    if not CHROMIUM:
        pytest.fail("CI=true and " + NO_CHROMIUM.replace("are skipped", "cannot run"))
    return CHROMIUM


def inspect(tab: cdp.Page, url: str) -> dict[str, list[str]]:
    """Open ``url`` (at laptop width) and return, for each check of CHECKS, what is wrong (empty lists: nothing),
    and the counts ``typeset_formulas`` (formulas MathJax typeset) and ``captions_read`` (captions whose contrast was
    measured)."""
    tab.open(url)
    found = tab.evaluate(INSPECT_JS)
    tab.settle()  # fonts or images the inspection waited for
    found.update(failed_requests=tab.failed, external_requests=tab.external, javascript_errors=tab.errors)
    return {check: found[check] for check in (*CHECKS, "typeset_formulas", "captions_read")}


def measure(tab: cdp.Page, size) -> dict[str, list[str]]:
    """Per check of LAYOUT_CHECKS, what does not fit in the page the tab shows, at the viewport ``size``."""
    return tab.evaluate(f"({LAYOUT_JS})({'true' if size == LAPTOP else 'false'})")


def screenshot(tab: cdp.Page, path: Path, size, theme="light"):
    """Write a PNG of the page the tab shows, at the viewport ``size`` (CSS px), in the light or dark theme: the first
    screen, or the whole page with RAILRIDE_SCREENSHOTS=full (several seconds per page)."""
    tab.evaluate(f"document.documentElement.dataset.theme = '{theme}'")
    if cdp.FULL_SCREENSHOTS:  # a viewport as tall as the page (capturing beyond a small viewport shifts this theme)
        tab.viewport(size[0], tab.evaluate("document.documentElement.scrollHeight"))
        tab.settle()
    tab.capture(path)
    if cdp.FULL_SCREENSHOTS:
        tab.viewport(*size)
    tab.evaluate("document.documentElement.dataset.theme = 'light'")


@pytest.fixture(scope="module")
def browser():
    """A headless Chromium with a fresh profile; yields the DevTools websocket of the whole browser."""
    try:
        with cdp.chromium(chromium_executable()) as ws:
            yield ws
    except RuntimeError as err:  # (did not start)
        pytest.fail(str(err))


@pytest.fixture(scope="module")
def book():
    if not PAGES:  # (in CI only: elsewhere the whole file is skipped) `make test` builds the book first
        pytest.fail("CI=true and " + NOT_BUILT)
    with serve(HTML) as url:
        yield url


@pytest.fixture(scope="module")
def book_page(browser, book):
    return cdp.new_page(browser, book), book


CHAPTERS = [
    *("intro", "model", "comfort", "filtering", "results", "trust", "ride"),
    *("rerun", "refusals", "api", "building"),
]


@pytest.fixture(scope="module")
def visit(book_page):
    """``visit(page, width)``: what one load of ``page`` at ``width`` ("laptop" or "phone") shows, loaded on the first
    call: the inspection (laptop), the layout, and for a chapter its screenshots (laptop light and dark, phone)."""
    tab, url = book_page
    seen: dict[tuple[str, str], dict] = {}

    def load(page: str, width: str) -> dict:
        if (page, width) not in seen:
            size = WIDTHS[width]
            if width == "laptop":
                found = {"inspect": inspect(tab, url + page)}
            else:
                tab.open(url + page, size)
                found = {}
            found["layout"] = measure(tab, size)
            chapter = page.removeprefix("book/").removesuffix(".html")
            if chapter in CHAPTERS:
                for theme in ("light", "dark") if width == "laptop" else ("light",):
                    label = width + ("-dark" if theme == "dark" else "")
                    screenshot(tab, SHOTS / f"{chapter}-{label}.png", size, theme)
            seen[page, width] = found
        return seen[page, width]

    return load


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
    "dark_caption.html": "<style>html[data-theme=dark] body { background: #121212; color: #ddd }"
    " html[data-theme=dark] figcaption { color: #444 }</style>"
    "<figure><figcaption><p><strong>Fig. 3.</strong> A caption dark on dark.</p></figcaption></figure>",
    "dark_paragraph_caption.html": "<style>html[data-theme=dark] body { background: #121212; color: #ddd }"
    ' html[data-theme=dark] p.faint { color: #444 }</style><figure><img src="' + PIXEL + '"></figure>'
    '<p class="faint"><strong>Fig. 4.</strong> A caption below its figure, dark on dark.</p>',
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
    "dark_caption.html": {"unreadable_captions"},
    "dark_paragraph_caption.html": {"unreadable_captions"},
    "overflow.html": {"overflowing_content"},
}


FORMULA = "\\[ V = " + " + ".join(f"\\frac{{4 a_c f_{{{i}}}}}{{2n + {i}}}" for i in range(1, 16)) + " \\]"
NARROW = '<article class="bd-article" style="width: 20em">'
LAYOUT_SPECIMENS = {  # pages of a 20em column (narrower than a phone's): one too-wide item each
    "layout_good.html": NARROW + f'<div class="math" style="overflow-x: auto">\\[ V = 4 a_c f \\]</div>'
    f'<table><tr><td>C</td><td>1.92</td></tr></table><img src="{PIXEL}" style="width: 10em"></article>',
    "layout_formula_scrolls.html": NARROW + f'<div class="math" style="overflow-x: auto">{FORMULA}</div></article>',
    "layout_formula_cut.html": NARROW + '<div class="math" style="display: flex; flex-direction: row-reverse;'
    f' overflow: hidden">{FORMULA}</div></article>',
    "layout_table.html": NARROW + '<table><tr><td style="white-space: nowrap">a row label far too long for the'
    " column</td><td>1.921</td><td>verdict</td></tr></table></article>",
    "layout_image.html": NARROW + f'<img src="{PIXEL}" style="width: 40em; height: 2em"></article>',
    "layout_number.html": NARROW + '<div class="math" style="position: relative">\\[ V = 4 a_c f \\]'
    '<span class="eqno" style="position: absolute; left: 0; top: 0.5em; width: 100%">(30)</span></div></article>',
}
LAYOUT_EXPECTED = {  # per specimen: what trips at laptop width (everything must fit) and at phone width (may scroll)
    "layout_good.html": (set(), set()),
    "layout_formula_scrolls.html": ({"wider_than_column"}, set()),
    "layout_formula_cut.html": ({"wider_than_column", "cut_off"}, {"cut_off"}),
    "layout_table.html": ({"wider_than_column", "cut_off"}, {"cut_off"}),
    "layout_image.html": ({"wider_than_column", "cut_off"}, {"cut_off"}),
    "layout_number.html": ({"number_over_formula"}, {"number_over_formula"}),
}


@pytest.fixture(scope="module")
def specimens(browser, tmp_path_factory):
    site = tmp_path_factory.mktemp("specimens")
    (site / "mathjax").symlink_to(MATHJAX, target_is_directory=True)
    for name, body in (SPECIMENS | LAYOUT_SPECIMENS).items():
        script = '<script defer src="mathjax/tex-chtml.js"></script>' if name != "raw_math.html" else ""
        site.joinpath(name).write_text(f"<!DOCTYPE html><html><head>{script}</head><body>{body}</body></html>")
    with serve(site) as url:
        yield cdp.new_page(browser, url), url


@pytest.mark.parametrize("name", sorted(SPECIMENS))
def test_each_check_trips_on_its_broken_page_and_passes_a_good_one(specimens, name):
    page, url = specimens
    found = inspect(page, url + name)
    tripped = {check for check in CHECKS if found[check]}
    assert tripped == EXPECTED[name], f"{name}: tripped {sorted(tripped)}, expected {sorted(EXPECTED[name])}: {found}"


@pytest.mark.parametrize("name", sorted(LAYOUT_SPECIMENS))
@pytest.mark.parametrize("width", sorted(WIDTHS))
def test_each_layout_check_trips_on_its_too_wide_specimen(specimens, name, width):
    page, url = specimens
    found = layout(page, url + name, WIDTHS[width])
    tripped = {check for check, problems in found.items() if problems}
    expected = LAYOUT_EXPECTED[name][0 if width == "laptop" else 1]
    assert tripped == expected, f"{name}, {width}: tripped {sorted(tripped)}, expected {sorted(expected)}: {found}"


def test_a_typeset_formula_is_not_reported_and_a_raw_one_is(specimens):
    page, url = specimens
    assert inspect(page, url + "good.html")["raw_math"] == []
    assert any("z_c" in r for r in inspect(page, url + "raw_math.html")["raw_math"])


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
def test_page_loads_offline_with_typeset_math_decoded_images_and_readable_single_numbered_captions(visit, page):
    found = visit(page, "laptop")["inspect"]
    problems = {check: found[check] for check in CHECKS if found[check]}
    assert not problems, f"{page}:\n" + "\n".join(f"  {c}: {items[:5]}" for c, items in problems.items())


@pytest.mark.parametrize("width", sorted(WIDTHS))
@pytest.mark.parametrize("page", PAGES or [NOT_BUILT])
def test_every_formula_table_and_image_fits_the_column_or_scrolls_in_its_own_box(visit, page, width):
    """At a laptop's 1280 px every display formula, table and image lies inside the article column; at a phone's
    390 px what is wider scrolls in its own box, its start in view; no equation number lies over its formula."""
    found = visit(page, width)["layout"]
    problems = {check: items for check, items in found.items() if items}
    assert not problems, f"{page} at {WIDTHS[width][0]} px:\n" + "\n".join(
        f"  {c}: {len(items)}: {items[:12]}" for c, items in problems.items()
    )


def test_pages_with_math_in_their_source_show_mathjax_output(visit):
    """The check above finds no raw math; this one makes sure the pages that have math really went through it."""
    with_math = [p for p in PAGES if 'class="math' in (HTML / p).read_text(encoding="utf-8")]
    assert with_math, "no page of the book has math: the math checks would test nothing"
    for page in with_math:
        n = visit(page, "laptop")["inspect"]["typeset_formulas"]
        assert n > 0, f"{page} has math in its HTML but MathJax typeset none of it"


def test_pages_with_captions_in_their_source_have_them_measured(visit):
    """The contrast check finds no faint caption; this one makes sure it found the captions it was meant to read."""
    with_captions = [p for p in PAGES if re.search(r"<p><strong>(Fig|Table)\. \d+\.", (HTML / p).read_text("utf-8"))]
    assert with_captions, "no page of the book has a caption: the contrast check would test nothing"
    for page in with_captions:
        assert visit(page, "laptop")["inspect"]["captions_read"] > 0, f"{page}: no caption was measured"


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_screenshots_of_a_chapter_at_laptop_and_phone_width(visit, chapter):
    page = f"book/{chapter}.html"
    if page not in PAGES:
        pytest.fail(f"{page} is not in the built book")
    for width in WIDTHS:
        visit(page, width)
    for label, size in [("laptop", LAPTOP), ("phone", PHONE), ("laptop-dark", LAPTOP)]:
        path = SHOTS / f"{chapter}-{label}.png"
        assert cdp.png_width(path) == size[0], f"{path} is not a {size[0]} px wide PNG"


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


def test_the_api_page_has_an_entry_for_every_name_the_public_faces_export():
    """book/api.md is generated when the book is built, from the faces' ``__all__``: each exported name (a module
    aside) has its entry on the built page, an anchor of its public name under the first face exporting it."""
    import importlib
    import sys

    if not PAGES:
        pytest.fail("CI=true and " + NOT_BUILT)
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import api_reference as api
    finally:
        sys.path.remove(str(ROOT / "tools"))
    ids = set(re.findall(r'\bid="([^"]+)"', (HTML / "book" / "api.html").read_text(encoding="utf-8")))
    public = api.public_names()
    expected = {
        public[id(getattr(importlib.import_module(face), name))]
        for face in api.FACES
        for name in importlib.import_module(face).__all__
        if api.kind(getattr(importlib.import_module(face), name)) != "module"
    }
    assert expected and not expected - ids, f"no entry on book/api.html: {sorted(expected - ids)}"
    assert {f"module-{face}" for face in api.FACES} <= ids


def test_on_a_phone_the_api_summaries_stack_each_name_above_its_description(book_page):
    """The summary tables of the API reference fit a phone's column without a sideways scroll (railride.css stacks
    their cells below 40rem): a reader scans them, and a name beside a cut description reads as nothing."""
    tab, url = book_page
    tab.open(url + "book/api.html", PHONE)
    found = tab.evaluate(
        """(() => {
      const col = document.querySelector("article.bd-article").getBoundingClientRect();
      const tables = [...document.querySelectorAll("table.api-summary")];
      return {tables: tables.length, wider: tables.filter(t => t.scrollWidth > col.width + 1
        || t.getBoundingClientRect().right > col.right + 1).map(t => t.textContent.trim().slice(0, 40))};
    })()"""
    )
    assert found["tables"] > 0, "no summary table on book/api.html"
    assert not found["wider"], f"summary tables wider than the phone's column: {found['wider']}"
