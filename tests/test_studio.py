"""The studio: numbers edited in place, a session re-run on save, a server that only its page may use,
and the page itself in headless Chromium (the body moves; a slider edits the file; a save updates it)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import tempfile
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from fsmtool.cli.checked import check_file
from fsmtool.load.yamlsafe import parse_yaml
from fsmtool.studio.edit import knobs, set_number
from fsmtool.studio.server import Studio
from fsmtool.studio.session import Session

ROOT = Path(__file__).resolve().parents[1]
WALK = ROOT / "machines" / "walk.yaml"
CHROMIUM = next((p for p in map(shutil.which, ("chromium", "chromium-browser")) if p), None)


@pytest.fixture
def walk(tmp_path) -> Path:
    return _copy(WALK, tmp_path)


def _copy(machine: Path, folder: Path) -> Path:
    """A shipped machine beside the test (it is edited): its bundled model named as such."""
    path = folder / machine.name
    path.write_text(machine.read_text(encoding="utf-8").replace("model: ../", "model: "), encoding="utf-8")
    return path


def test_a_number_is_edited_in_place_and_nothing_else_moves():
    text = ("kind: machine  # the head\nstates:\n  - name: a\n    duration: 0.30   # the swing\n"
            "    targets: {swing_hip: 0.5, stance_knee: -0.05}\n")
    data, source, _ = parse_yaml(text)
    found = {k.pointer: k for k in knobs(data, degrees=False)}
    assert set(found) == {"/states/0/duration", "/states/0/targets/swing_hip",
                          "/states/0/targets/stance_knee"}
    edited = set_number(text, source, "/states/0/duration", 0.30, 0.25)
    assert edited == text.replace("0.30 ", "0.25 ")
    edited = set_number(text, source, "/states/0/targets/stance_knee", -0.05, -0.1)
    assert "stance_knee: -0.1}" in edited and edited.count("\n") == text.count("\n")
    with pytest.raises(Exception, match="the file changed"):
        set_number(text, source, "/states/0/duration", 0.31, 0.25)


def test_the_server_refuses_a_wrong_token_another_origin_and_another_host(walk):
    studio = Studio(Session(walk, check_file, duration=0.5))
    studio.start()
    base = f"http://127.0.0.1:{studio.port}"
    try:
        own = f"{base}/data?t={studio.token}"
        for url, headers in ((f"{base}/data?t=nope", {}), (own, {"Origin": "http://evil"}),
                             (own, {"Host": "evil.example"})):
            with pytest.raises(urllib.error.HTTPError) as refused:
                urllib.request.urlopen(urllib.request.Request(url, headers=headers), timeout=10)
            assert refused.value.code == 403
        page = urllib.request.urlopen(f"{base}/?t={studio.token}", timeout=10).read().decode()
        head = re.sub(r"http://www\.w3\.org", "", page.split("<script>")[0])
        assert studio.token in page and "http" not in head  # nothing from the network
        data = json.load(urllib.request.urlopen(f"{base}/data?t={studio.token}&v=0", timeout=30))
        assert data["ok"] and data["run"]["frames"] and len(data["knobs"]) >= 20
    finally:
        studio.close()


@pytest.mark.physics
def test_a_save_re_runs_and_an_edit_undoes(walk):
    session = Session(walk, check_file, duration=0.5)
    watcher = threading.Thread(target=session.watch, daemon=True)
    watcher.start()
    try:
        before = walk.read_text(encoding="utf-8")
        knob = session.data["knobs"][0]
        session.edit(knob["pointer"], knob["value"] * 1.1)
        assert session.version == 2 and walk.read_text(encoding="utf-8") != before
        assert session.undo() and walk.read_text(encoding="utf-8") == before and session.version == 3
        walk.write_text(before.replace("name: walk", "name: walk2"), encoding="utf-8")
        assert session.state(3, 10.0)["version"] == 4
        walk.write_text("kind: machine\nversion: 1\nstates: [", encoding="utf-8")  # broken: findings, no run
        state = session.state(4, 10.0)
        assert not state["ok"] and state["run"] is None and state["findings"][0]["line"] == 3
        session.push(0.2, 400.0, 180.0)  # still broken: the push waits for a runnable file
        assert session.pushes and session.data["version"] == 6
    finally:
        session.stop()


PROBE = """<script>
(function () {
  var out = {}, moved = [];
  function done() {
    var c = document.getElementById('scene');
    var px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data, ink = 0;
    for (var i = 0; i < px.length; i += 16) if (px[i + 3] && px[i] < 200) ink++;
    out.ink = ink; out.moved = moved; out.knobs = document.querySelectorAll('#knobs input').length;
    out.findings = document.getElementById('findings').textContent;
    fetch('/probe?t=' + TOKEN, {method: 'PUT', body: JSON.stringify(out)});
  }
  function wait(test, then) { if (test()) then(); else setTimeout(function () { wait(test, then); }, 50); }
  wait(function () { return data && run; }, function () {
    out.first = data.version;
    setTimeout(function () { moved.push(frame); }, 300);
    setTimeout(function () { moved.push(frame); }, 900);
    setTimeout(function () {
      var input = document.querySelector('#knobs input');
      input.value = +input.max; input.dispatchEvent(new Event('change'));
      wait(function () { return data.version > out.first; }, function () {
        out.edited = data.version; out.knob = data.knobs[0].value;
        wait(function () { return data.version > out.edited; }, function () {
          out.saved = data.version; done();
        });
      });
    }, 1200);
  });
})();
</script>"""


def _probed(studio) -> dict:
    """The page's own report: a PUT /probe the probe script sends (the studio has no such route)."""
    found: dict = {}
    handler = studio.httpd.RequestHandlerClass

    def do_put(self) -> None:
        found.update(json.loads(self.rfile.read(int(self.headers["Content-Length"]))))
        self.send_response(204)
        self.end_headers()

    handler.do_PUT = do_put
    return found


@pytest.mark.slow
@pytest.mark.skipif(CHROMIUM is None, reason="headless Chromium is not installed")
@pytest.mark.parametrize("machine", ["walk.yaml", "walk3d.yaml"])
def test_the_page_moves_the_body_edits_the_file_and_follows_a_save(tmp_path, machine):
    """In 2D and in 3D (the 3D view draws the same page's projections of the 3D body)."""
    from importlib.resources import files

    walk = _copy(ROOT / "machines" / machine, tmp_path)
    page = files("fsmtool.studio").joinpath("page.html").read_text(encoding="utf-8")
    session = Session(walk, check_file, duration=2.0)
    studio = Studio(session, page=page.replace("</body>", PROBE + "</body>"))
    out = _probed(studio)
    studio.start()

    def save_after_the_edit() -> None:  # a save from outside, once the page's edit is in
        session.state(1, 60.0)
        time.sleep(0.5)
        walk.write_text(walk.read_text(encoding="utf-8") + "\n# saved from outside\n", encoding="utf-8")

    threading.Thread(target=save_after_the_edit, daemon=True).start()
    with tempfile.TemporaryDirectory() as profile:
        browser = subprocess.Popen([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                    f"--user-data-dir={profile}", "--remote-debugging-port=0", studio.url],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                   stdin=subprocess.DEVNULL)
        try:
            deadline = time.monotonic() + 90
            while not out and time.monotonic() < deadline and browser.poll() is None:
                time.sleep(0.2)
        finally:
            browser.kill()
            browser.wait()
            studio.close()
    assert out, "the page sent no report"
    assert out["ink"] > 50 and out["moved"][0] != out["moved"][1]  # drawn, and the frame advanced
    assert out["knobs"] >= 20 and "no findings" in out["findings"]
    assert out["saved"] > out["edited"] > out["first"]
    assert "saved from outside" in walk.read_text(encoding="utf-8")
    first = knobs(parse_yaml((ROOT / "machines" / machine).read_text(encoding="utf-8"))[0], degrees=False)[0]
    assert out["knob"] == pytest.approx(first.high, rel=1e-5)  # the slider's value is in the file
