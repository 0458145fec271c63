"""The report is a web page: report.html (and compare.html) rendered in headless Chromium load every image
and refer to nothing outside their folder.

Chromium comes from the distribution's packages (.ci/run installs it with apt-get where it can); without it
these tests skip and say so. Chromium is driven with no extra Python package: a copy of the page with a
small script prepended and appended runs in ``chromium --headless --dump-dom``; on the page's load event
the script writes what it found (images, every reference resolved by the browser, load errors) into the
DOM, which Chromium prints.
"""

from __future__ import annotations

import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from urllib.parse import unquote

import pytest

ROOT = Path(__file__).resolve().parent.parent
WALK = ROOT / "machines" / "walk.yaml"
SIMBICON = ROOT / "machines" / "simbicon_walk.yaml"
DURATION = "2"  # [s] simulated: a few steps, enough for every plot and the cycle figure
BROWSER_TIMEOUT = 90  # [s] hang detection only: a render takes about 2 s
CHROMIUM = next((p for p in map(shutil.which, ("chromium", "chromium-browser")) if p), None)
NO_CHROMIUM = ("headless Chromium is not installed (Debian: apt-get install chromium; .ci/run installs it "
               "where apt-get and root are available)")

pytestmark = [pytest.mark.slow, pytest.mark.skipif(CHROMIUM is None, reason=NO_CHROMIUM)]

RESULT_ID = "fsmtool-browser-check"
# Before anything else on the page: resource load errors do not bubble, but a capturing listener on
# window sees them all (an <img>, <video>, <link> or <script> that fails), and so do script errors.
HEAD_SCRIPT = """<script>window.__fsmtoolErrors = [];
addEventListener('error', function (e) {
  var t = e.target;
  window.__fsmtoolErrors.push(t && t !== window ? (t.tagName + ' ' + (t.currentSrc || t.src || t.href || ''))
                                                  : 'script error: ' + e.message);
}, true);</script>"""
# After the page: on load every image has loaded or failed; report them, and every reference the page
# makes (attributes and CSS url()) both as written and as the browser resolves it.
BODY_SCRIPT = """<script>addEventListener('load', function () {
  var refs = [], attrs = ['src', 'href', 'poster', 'data', 'action', 'srcset', 'background'];
  document.querySelectorAll('*').forEach(function (el) {
    attrs.forEach(function (a) {
      var raw = el.getAttribute(a);
      if (raw === null || el.id === '@ID@') return;
      (a === 'srcset' ? raw.split(',').map(function (s) { return s.trim().split(/\\s+/)[0]; }) : [raw])
        .forEach(function (r) { refs.push([el.tagName + '@' + a, r, new URL(r, document.baseURI).href]); });
    });
  });
  var css = [];
  document.querySelectorAll('[style]').forEach(function (el) { css.push(el.getAttribute('style')); });
  for (var i = 0; i < document.styleSheets.length; i++) {
    var sheet = document.styleSheets[i];
    if (sheet.href) refs.push(['stylesheet', sheet.href, sheet.href]);
    try { for (var j = 0; j < sheet.cssRules.length; j++) css.push(sheet.cssRules[j].cssText); }
    catch (err) { window.__fsmtoolErrors.push('unreadable stylesheet ' + sheet.href); }
  }
  css.forEach(function (text) {
    (text.match(/url\\(([^)]*)\\)/g) || []).forEach(function (m) {
      var r = m.slice(4, -1).trim().replace(/^["']|["']$/g, '');
      refs.push(['css url()', r, new URL(r, document.baseURI).href]);
    });
  });
  var out = document.createElement('pre');
  out.id = '@ID@';
  out.textContent = JSON.stringify({
    base: document.baseURI,
    images: [].map.call(document.images, function (im) { return [im.getAttribute('src'), im.naturalWidth]; }),
    videos: [].map.call(document.querySelectorAll('video'), function (v) {
      return [v.getAttribute('src'), v.error ? v.error.code : null, v.readyState]; }),
    refs: refs,
    errors: window.__fsmtoolErrors
  });
  document.body.appendChild(out);
});</script>""".replace("@ID@", RESULT_ID)


def render(page: Path) -> dict:
    """What the page showed in headless Chromium: images and naturalWidth, references, load errors."""
    probe = page.with_name(f"_browser_{page.stem}.html")  # beside the page: same relative references
    text = page.read_text(encoding="utf-8")
    head = re.search(r"<head[^>]*>", text, re.IGNORECASE)
    at = head.end() if head else 0
    text = text[:at] + HEAD_SCRIPT + text[at:]
    body = text.lower().rfind("</body>")
    text = text[:body] + BODY_SCRIPT + text[body:] if body >= 0 else text + BODY_SCRIPT
    probe.write_text(text, encoding="utf-8")
    try:
        with tempfile.TemporaryDirectory() as profile:
            proc = subprocess.run(
                [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--disable-extensions", "--disable-dev-shm-usage", f"--user-data-dir={profile}",
                 # the page (and its video) get this much virtual time to settle before the DOM is dumped
                 "--virtual-time-budget=5000", "--dump-dom", probe.as_uri()],
                capture_output=True, text=True, timeout=BROWSER_TIMEOUT, stdin=subprocess.DEVNULL)
    finally:
        probe.unlink()
    found = re.search(f'<pre id="{RESULT_ID}">(.*?)</pre>', proc.stdout, re.DOTALL)
    assert found, f"Chromium exited {proc.returncode} without the page's report: {proc.stderr[-2000:]}"
    result = json.loads(html.unescape(found.group(1)))
    result["folder"] = page.parent.resolve().as_uri() + "/"
    result["probe"] = probe.as_uri()
    return result


def outside(result: dict) -> list[str]:
    """Every reference of the page that leaves its folder (as written, or as the browser resolved it)."""
    bad = []
    for where, raw, resolved in result["refs"]:
        written = raw.strip().lower()
        if resolved.startswith(("data:", result["probe"] + "#")) or written.startswith("#"):
            continue  # inline data and anchors on the page itself
        if (re.match(r"^(https?:|file:|//|/|\\\\)", written) or ".." in re.split(r"[/\\]", written)
                or not resolved.startswith(result["folder"])):
            bad.append(f"{where}: {raw!r} -> {resolved}")
    return bad


def check_page(page: Path) -> dict:
    result = render(page)
    assert result["base"] == result["probe"], "the page sets a <base> that moves its references"
    assert result["images"], f"{page.name} shows no image"
    blank = [src for src, width in result["images"] if not width > 0]
    assert not blank, f"images of {page.name} that did not load (naturalWidth 0): {blank}"
    assert not result["errors"], f"{page.name} failed to load: {result['errors']}"
    # readyState >= 1: the browser read the video's metadata (it can decode the file), no error code
    failed = [v for v in result["videos"] if v[1] is not None or v[2] < 1]
    assert not failed, f"videos of {page.name} that did not load (src, error code, readyState): {failed}"
    assert not outside(result), f"{page.name} refers outside its folder: {outside(result)}"
    folder = page.parent.resolve()
    names = {raw: unquote(resolved[len(result["folder"]):].split("#")[0].split("?")[0])
             for _, raw, resolved in result["refs"]
             if resolved.startswith(result["folder"]) and not resolved.startswith(result["probe"])}
    missing = [raw for raw, name in names.items() if not (folder / name).is_file()]
    assert not missing, f"{page.name} links files its folder does not hold: {missing}"
    return result


def _cli(cwd: Path, *argv: str) -> None:
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.run([sys.executable, "-m", "fsmtool", *argv], capture_output=True, text=True, cwd=cwd,
                          env=env, timeout=600, stdin=subprocess.DEVNULL)
    assert proc.returncode == 0, f"fsmtool {' '.join(argv)} exited {proc.returncode}: {proc.stderr[-2000:]}"


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> Path:
    """A short walk with video and a short SIMBICON walk, each simulated by the CLI into its own folder."""
    tmp = tmp_path_factory.mktemp("browser")
    _cli(tmp, "simulate", str(WALK), "--duration", DURATION, "--video", "--out", "walk")
    return tmp


def test_report_loads_every_image_and_stays_in_its_folder(runs):
    result = check_page(runs / "walk" / "report.html")
    shown = {Path(src).name for src, _ in result["images"]}
    on_disk = {p.name for pattern in ("*.png", "*.svg") for p in (runs / "walk").glob(pattern)}
    assert "cycles.svg" in on_disk
    assert on_disk <= shown, f"files of the run the page does not show: {sorted(on_disk - shown)}"
    assert [v[0] for v in result["videos"]] == ["report.mp4"]


def test_compare_page_loads_every_image_and_stays_in_its_folder(runs):
    _cli(runs, "simulate", str(SIMBICON), "--duration", DURATION, "--out", "simbicon")
    _cli(runs, "compare", "walk", "simbicon", "--out", "compare")
    check_page(runs / "compare" / "compare.html")


def test_the_check_catches_a_broken_image_and_an_outside_reference(tmp_path):
    """The browser check itself can fail: a missing image, a ../ link and an http link are all reported."""
    (tmp_path / "ok.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg" width="20" height="10">'
                                     '<rect width="20" height="10"/></svg>', encoding="utf-8")
    page = tmp_path / "page.html"
    page.write_text('<!doctype html><html><head><title>t</title></head><body><img src="ok.svg">'
                    '<img src="missing.png"><a href="../elsewhere.html">up</a>'
                    '<a href="http://example.invalid/x.html">out</a></body></html>', encoding="utf-8")
    result = render(page)
    widths = dict(result["images"])
    assert widths["ok.svg"] == 20 and widths["missing.png"] == 0
    assert any("missing.png" in e for e in result["errors"])
    bad = "\n".join(outside(result))
    assert "../elsewhere.html" in bad and "http://example.invalid/x.html" in bad and "ok.svg" not in bad
