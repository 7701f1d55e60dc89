"""The viewer's page (`softfinger view`) in a real browser: headless Chromium driven through the
DevTools protocol. For the paper's cases A-E (C with and without gamma, side by side) and every
shipped hand, the page loads from file:// without console errors, draws a scene that is not
blank, and moving the time slider changes the picture; the fingertips are drawn with the
recorded deformation times the factor the page is set to. Screenshots go to
target/test-output/view/."""

import base64
import csv
import io
import json
import shutil
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from conftest import HANDS, SCENARIOS, SHIPPED_HANDS, target_directory

websocket = pytest.importorskip("websocket", reason="websocket-client is not installed (scripts/python-env installs it)")
Image = pytest.importorskip("PIL.Image", reason="Pillow (a dependency of matplotlib) is not installed")

BACKGROUND = (244, 246, 248)
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--remote-debugging-port=0",
    "--window-size=1400,1000",
]
# name -> arguments of `softfinger view` (besides --out)
PAGES = {
    "case-a": [SCENARIOS / "case-a.toml"],
    "case-b": [SCENARIOS / "case-b.toml"],
    "case-c-with-and-without-gamma": [SCENARIOS / "case-c.toml", SCENARIOS / "case-c-gamma.toml"],
    "case-d": [SCENARIOS / "case-d.toml"],
    "case-e": [SCENARIOS / "case-e.toml"],
    **{Path(file).stem: [HANDS / file] for file in SHIPPED_HANDS},
}


def output_directory() -> Path:
    directory = target_directory() / "test-output" / "view"
    directory.mkdir(parents=True, exist_ok=True)
    return directory


class Browser:
    """One headless Chromium with a fresh profile and one page, spoken to over its DevTools
    WebSocket (loopback only)."""

    def __init__(self, executable: str):
        self.profile = tempfile.mkdtemp(prefix="softfinger-view-chromium-")
        self.process = subprocess.Popen(
            [executable, *CHROMIUM_FLAGS, f"--user-data-dir={self.profile}", "about:blank"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        port_file = Path(self.profile) / "DevToolsActivePort"
        deadline = time.monotonic() + 30
        while not (port_file.is_file() and port_file.read_text().count("\n") >= 1):
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.close()
                raise RuntimeError("chromium did not open its DevTools port")
            time.sleep(0.05)
        port = port_file.read_text().split("\n")[0]
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10))
        page = next(target for target in targets if target["type"] == "page")
        self.socket = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=30)
        self.next_id = 0
        self.events = []
        for domain in ("Page", "Runtime", "Log"):
            self.call(f"{domain}.enable")

    def call(self, method: str, **params):
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message["result"]
            self.events.append(message)

    def evaluate(self, expression: str):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def open(self, url: str):
        self.events.clear()
        self.call("Page.navigate", url=url)
        deadline = time.monotonic() + 30
        while not any(event.get("method") == "Page.loadEventFired" for event in self.events):
            assert time.monotonic() < deadline, f"{url} did not load in 30 s"
            self.events.append(json.loads(self.socket.recv()))

    def console_errors(self) -> list[str]:
        errors = []
        for event in self.events:
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.exceptionThrown":
                errors.append(json.dumps(params["exceptionDetails"])[:500])
            elif method == "Runtime.consoleAPICalled" and params["type"] in ("error", "assert"):
                errors.append(" ".join(str(argument.get("value", argument.get("description"))) for argument in params["args"]))
            elif method == "Log.entryAdded" and params["entry"]["level"] == "error":
                errors.append(params["entry"]["text"])
        return errors

    def screenshot(self, path: Path) -> "Image.Image":
        data = base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])
        path.write_bytes(data)
        return Image.open(io.BytesIO(data)).convert("RGB")

    def close(self):
        if getattr(self, "socket", None) is not None:
            self.socket.close()
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


@pytest.fixture(scope="module")
def browser():
    executable = shutil.which("chromium")
    if executable is None:
        pytest.skip("no chromium: scripts/install-system-deps installs Debian's chromium package, which did not install on this machine")
    session = Browser(executable)
    yield session
    session.close()


def write_page(binary: Path, name: str, runs: list, *extra: str) -> Path:
    directory = output_directory() / name
    subprocess.run([str(binary), "view", *map(str, runs), "--out", str(directory), *extra], check=True, capture_output=True)
    return directory / "view.html"


def canvas_pixels(browser: Browser, image, index: int):
    """The pixels of the index-th 3D view, cropped from a screenshot."""
    box = browser.evaluate(
        f"(() => {{ const r = document.querySelectorAll('canvas.scene')[{index}].getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom].map(v => v * devicePixelRatio); }})()"
    )
    return image.crop(tuple(round(value) for value in box))


def differing(first, second) -> int:
    """Number of pixels that differ between two same-sized images."""
    return int((np.asarray(first) != np.asarray(second)).any(axis=2).sum())


def move_slider(browser: Browser, seconds: float):
    browser.evaluate(f"(() => {{ const s = document.getElementById('time'); s.value = '{seconds}'; s.dispatchEvent(new Event('input')); }})()")


@pytest.mark.parametrize("name", PAGES)
def test_page_animates_in_chromium(browser, softfinger_cli, name):
    page = write_page(softfinger_cli, name, PAGES[name])
    assert b"<script src" not in page.read_bytes(), "the page must not load scripts from elsewhere"
    browser.open(page.resolve().as_uri())
    assert browser.evaluate("window.softfingerViewer !== undefined"), "the viewer did not start"
    runs = browser.evaluate("softfingerViewer.scene.runs.length")
    assert runs == len(PAGES[name])
    duration = browser.evaluate("softfingerViewer.scene.duration")
    browser.evaluate("softfingerViewer.pause()")
    move_slider(browser, 0)
    start = browser.screenshot(output_directory() / f"{name}-start.png")
    move_slider(browser, 0.6 * duration)
    later = browser.screenshot(output_directory() / f"{name}-later.png")
    assert browser.console_errors() == []
    for index in range(runs):
        first, second = canvas_pixels(browser, start, index), canvas_pixels(browser, later, index)
        drawn = int((np.asarray(first) != BACKGROUND).any(axis=2).sum())
        assert drawn > 0.02 * first.width * first.height, f"view {index + 1} is blank: {drawn} pixels differ from the background"
        assert differing(first, second) > 100, f"moving the slider did not change view {index + 1}"
    assert browser.evaluate("softfingerViewer.time()") == pytest.approx(0.6 * duration, abs=1e-3)


def test_drawn_deformation_is_the_recorded_one_times_the_factor(browser, softfinger_cli, tmp_path):
    """End to end from a CSV: the page's drawing rule puts fingertip i's hemisphere base at its
    undeformed place plus factor * d[i] along x, and flattens it by factor * |d[i]|."""
    recorded = tmp_path / "case-b.csv"
    subprocess.run([str(softfinger_cli), "run", str(SCENARIOS / "case-b.toml"), "--csv", str(recorded)], check=True, capture_output=True)
    with open(recorded, newline="") as file:
        rows = list(csv.DictReader(file))
    page = write_page(softfinger_cli, "case-b-from-csv", [recorded], "--scenario", str(SCENARIOS / "case-b.toml"))
    browser.open(page.resolve().as_uri())
    browser.evaluate("softfingerViewer.pause()")
    factor = 2.5
    browser.evaluate(f"(() => {{ const s = document.getElementById('exaggeration'); s.value = '{factor}'; s.dispatchEvent(new Event('input')); }})()")
    assert browser.evaluate("softfingerViewer.exaggeration()") == factor
    for sample in (0, 200, 799):
        for finger in (1, 2):
            drawn = browser.evaluate(
                f"""(() => {{ const v = softfingerViewer, run = v.scene.runs[0], frame = run.frames[{sample}];
                     const tip = frame.fingers[{finger - 1}].tip, shape = run.fingers[{finger - 1}];
                     const d = v.drawnTip(tip, shape.tip_radius, v.exaggeration());
                     return {{ shift: [0, 1, 2].map(k => d.base[k] - tip.undeformed[k]), flattening: d.flattening, time: run.time[{sample}] }}; }})()"""
            )
            d = float(rows[sample][f"d[{finger}]"])
            assert drawn["time"] == float(rows[sample]["time"])
            assert drawn["shift"] == pytest.approx([factor * d, 0.0, 0.0], abs=1e-15)
            assert drawn["flattening"] == pytest.approx(factor * abs(d), rel=1e-12)
    assert browser.console_errors() == []


def test_fmpy_result_of_a_hand_unit(hand_fmu_directory, softfinger_cli, tmp_path):
    """fmpy's CSV of a <Hand>Hand unit (quoted header, Booleans as True/False) is read by its
    variable names through the Python front end."""
    fmpy = pytest.importorskip("fmpy")
    from fmpy.util import write_csv

    from softfinger_fmi.view import main

    result = fmpy.simulate_fmu(str(hand_fmu_directory / "PlanarThreeFingerHand.fmu"), stop_time=0.1, output_interval=0.002)
    recorded = tmp_path / "planar-three-finger-hand.csv"
    write_csv(recorded, result)
    assert b'"finger[1].contact"' in recorded.read_bytes().split(b"\n")[0]
    out = output_directory() / "fmpy-planar-three-finger-hand"
    gif = tmp_path / "hand.gif"
    assert main([str(recorded), "--hand", str(HANDS / "planar-three-finger.toml"), "--out", str(out), "--gif", str(gif)]) == 0
    page = (out / "view.html").read_text()
    assert '"label":"planar-three-finger-hand.csv"' in page
    assert gif.read_bytes()[:6] == b"GIF89a"
