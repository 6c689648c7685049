"""The page of ``tactile serve`` in a real browser: headless Chromium driven by Playwright.

The real server (uvicorn on 127.0.0.1, a free port, in a background thread) serves the page; the
tests move its controls, upload files and compare what the page shows with the JSON API's answer
for the same inputs (which is ``tactile ... --format json``).

Chromium is Debian's (``chromium`` on the PATH, or ``/usr/bin/chromium``); no browser is ever
downloaded. The module is skipped without Playwright (python) or without that executable.
Screenshots go to ``tmp_path`` and, when ``TACTILE_SCREENSHOTS`` names a folder, there too
(``TACTILE_SCREENSHOTS=docs/img pytest tests/test_serve_browser.py`` makes the pictures of
docs/serve.md).
"""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
import socket
import statistics
import threading
import time
from pathlib import Path

import pytest

sync_api = pytest.importorskip("playwright.sync_api",
                               reason="Playwright (python) is not installed")
httpx = pytest.importorskip("httpx", reason="httpx is not installed")
uvicorn = pytest.importorskip("uvicorn", reason="uvicorn is not installed (tactile serve)")


def _chromium() -> str | None:
    found = shutil.which("chromium")
    if found:
        return found
    return "/usr/bin/chromium" if Path("/usr/bin/chromium").is_file() else None


CHROMIUM = _chromium()
if CHROMIUM is None:
    pytest.skip("no Chromium executable (Debian's 'chromium' package: /usr/bin/chromium); "
                "the browser tests never download one", allow_module_level=True)

# reading a file that is no topography, SurfaceTopography's XYZ reader warns in the server thread
pytestmark = pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")

TIMEOUT_MS = 15_000          # wait limit for anything the page does
VIEWPORT = {"width": 1280, "height": 900}


# ------------------------------------------------------------------------------ fixtures

class Server:
    """The app under uvicorn in a background thread, on a port the OS picked."""

    def __init__(self):
        from tactile_friction.serve import create_app

        self.socket = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.socket.bind(("127.0.0.1", 0))
        self.socket.listen(128)
        self.port = self.socket.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}/"
        config = uvicorn.Config(create_app(), log_level="warning", lifespan="on")
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self.server.run,
                                       kwargs={"sockets": [self.socket]}, daemon=True)

    def start(self):
        self.thread.start()
        deadline = time.monotonic() + 20
        while not self.server.started:
            if not self.thread.is_alive() or time.monotonic() > deadline:
                raise RuntimeError("tactile serve did not start")
            time.sleep(0.02)
        return self

    def stop(self):
        self.server.should_exit = True
        self.thread.join(timeout=10)
        self.socket.close()

    def get(self, path: str, **params) -> dict:
        """The API's JSON answer (status 200 expected)."""
        r = httpx.get(self.url + path, params=params, timeout=30)
        assert r.status_code == 200, r.text
        return r.json()

    def post(self, path: str, file: Path, **fields) -> httpx.Response:
        with open(file, "rb") as fh:
            return httpx.post(self.url + path, files={"file": (file.name, fh.read())},
                              data=fields, timeout=60)


@pytest.fixture(scope="module")
def server():
    s = Server().start()
    yield s
    s.stop()


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True,
                              args=["--no-sandbox", "--disable-dev-shm-usage"])
        yield b
        b.close()


class Console:
    """Errors the page reported: uncaught exceptions and console errors."""

    def __init__(self, page):
        self.errors: list[str] = []
        self.exceptions: list[str] = []
        page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: self.exceptions.append(str(e)))

    def check(self, *, expected_http_errors: bool = False):
        assert not self.exceptions, self.exceptions
        errors = self.errors
        if expected_http_errors:      # the browser logs the 4xx answers the test provoked
            errors = [e for e in errors if not e.startswith("Failed to load resource: the "
                                                            "server responded with a status of 4")]
        assert not errors, errors


@pytest.fixture
def page(browser, server):
    context = browser.new_context(viewport=VIEWPORT, accept_downloads=True)
    pg = context.new_page()
    pg.set_default_timeout(TIMEOUT_MS)
    pg.console = Console(pg)
    pg.goto(server.url)
    pg.wait_for_function("document.getElementById('mu').textContent !== '–'")
    yield pg
    context.close()


@pytest.fixture
def shots(tmp_path):
    """``shots(page_or_locator, name)``: a screenshot in tmp_path (and $TACTILE_SCREENSHOTS)."""
    folder = os.environ.get("TACTILE_SCREENSHOTS")

    def take(target, name: str) -> Path:
        path = tmp_path / name
        target.screenshot(path=str(path))
        if folder:
            out = Path(folder)
            out.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, out / name)
        assert path.stat().st_size > 1000
        return path

    return take


# ------------------------------------------------------------------------------ helpers

def mu(value: float) -> str:
    return f"{value:.3f}"


def wait_text(page, selector: str, text: str):
    page.wait_for_function("([s, t]) => document.querySelector(s).textContent === t",
                           arg=[selector, text], timeout=TIMEOUT_MS)


def wait_ready(page, selector: str, attribute: str):
    page.wait_for_function("([s, a]) => !!document.querySelector(s).getAttribute(a)",
                           arg=[selector, attribute], timeout=TIMEOUT_MS)


def recording(tmp_path: Path, name: str = "rec.csv") -> Path:
    from tactile_friction.measurement import simulate_recording

    rec = simulate_recording(strokes=6, stick_slip_strokes=(2,), seed=7)
    return Path(rec.write_csv(tmp_path / name))


# ------------------------------------------------------------------------------ tests

def test_prediction_follows_the_controls(page, server, shots):
    """(a) mu on the page is the API's mu for the same inputs, after every change."""
    first = server.get("api/predict", texture="R5-L50", load="1N", skin="normal",
                       samples="200", seed="1")
    wait_text(page, "#mu", mu(first["friction_coefficient"]))
    assert page.text_content("#mu-adhesion") == mu(first["adhesion_friction_coefficient"])
    assert page.text_content("#mu-deformation") == mu(first["deformation_friction_coefficient"])
    assert page.text_content("#validity") == ("valid" if first["valid"] else "invalid")
    assert page.locator("#warnings li").all_text_contents() == first["warnings"]
    band = first["friction_coefficient_band"]
    assert page.text_content("#band") == (f"{mu(band['p05'])} – {mu(band['median'])} – "
                                          f"{mu(band['p95'])}")
    assert page.text_content("#load-value") == "1.00 N"
    assert "0.162 mm²" in page.text_content("#predict-numbers")      # real contact area

    # the load slider (log10 of the load in N): each step shows the API's new mu
    latencies = []
    shown = mu(first["friction_coefficient"])
    for slider, load in [("0.301", "2.00"), ("-1", "0.100"), ("0.5", "3.16"), ("-0.5", "0.316"),
                         ("0.699", "5.00")]:
        want = mu(server.get("api/predict", texture="R5-L50", load=f"{load}N",
                             skin="normal")["friction_coefficient"])
        assert want != shown                      # so that the wait below means an update
        t0 = time.perf_counter()
        page.fill("#load", slider)
        wait_text(page, "#mu", want)
        latencies.append(time.perf_counter() - t0)
        assert page.text_content("#load-value") == f"{load} N"
        shown = want
    in_page = page.get_attribute("#mu", "data-latency-ms")
    print(f"\nupdate latency (fill -> new mu shown, seen from the test): median "
          f"{statistics.median(latencies) * 1e3:.0f} ms, max {max(latencies) * 1e3:.0f} ms; "
          f"in the page (last input -> shown, 80 ms debounce included): {in_page} ms")

    # the texture select
    want = server.get("api/predict", texture="R10-L100", load="5.00N", skin="normal")
    page.select_option("#texture", "R10-L100")
    wait_text(page, "#mu", mu(want["friction_coefficient"]))
    assert page.input_value("#tip-radius") == "10"
    assert page.input_value("#spacing") == "100"

    # a burst of inputs (a drag): stale answers are dropped, the last one is shown
    want = server.get("api/predict", texture="R10-L100", load="1.00N", skin="damp",
                      countersurface="glass")
    page.select_option("#skin", "damp")
    page.select_option("#countersurface", "glass")
    page.evaluate("""() => {
        const s = document.getElementById('load');
        for (const v of ['0.6', '0.4', '0.2', '-0.2', '-0.4', '0.1', '0']) {
            s.value = v; s.dispatchEvent(new Event('input', {bubbles: true}));
        }
    }""")
    wait_text(page, "#mu", mu(want["friction_coefficient"]))
    page.wait_for_timeout(300)                    # no late answer overwrites it
    assert page.text_content("#mu") == mu(want["friction_coefficient"])
    assert page.text_content("#validity") == ("valid" if want["valid"] else "invalid")

    # a bad custom input shows the API's message and the page recovers
    page.select_option("#texture", "custom")
    refused = httpx.get(server.url + "api/predict", params={
        "tip-radius": "-1um", "spacing": "50um", "load": "1.00N", "skin": "damp",
        "countersurface": "glass"})
    assert refused.status_code == 422
    page.fill("#tip-radius", "-1")
    page.wait_for_selector("#predict-error:not([hidden])")
    assert page.text_content("#predict-error") == refused.json()["detail"]
    page.fill("#tip-radius", "5")
    page.fill("#spacing", "50")
    want = server.get("api/predict", **{"tip-radius": "5um", "spacing": "50um"}, load="1.00N",
                      skin="damp", countersurface="glass")
    wait_text(page, "#mu", mu(want["friction_coefficient"]))
    assert page.is_hidden("#predict-error")

    # back to the defaults for the picture of the docs
    page.select_option("#texture", "R5-L50")
    page.select_option("#skin", "normal")
    page.select_option("#countersurface", "")
    wait_text(page, "#mu", mu(first["friction_coefficient"]))
    wait_ready(page, "#design-map", "data-points")
    page.wait_for_function("document.getElementById('design-map').dataset.query.includes"
                           "('skin=normal')")
    page.wait_for_function("document.getElementById('skin-plot').dataset.points")
    shots(page, "serve-predict.png")
    page.console.check(expected_http_errors=True)


def test_design_map_click_loads_the_point(page, server, shots):
    """(b) A click on a cell of the map sets the custom tip radius and spacing."""
    wait_ready(page, "#design-map", "data-points")
    sweep = server.get("api/sweep", **{"tip-radius": "1um:20um:30:log",
                                       "spacing": "10um:300um:30:log"}, load="1.00N",
                       skin="normal")
    canvas = page.locator("#design-map")
    assert canvas.get_attribute("data-points") == str(sweep["points"]) == "900"
    box = canvas.bounding_box()
    left, top, width, height = (float(v) for v in canvas.get_attribute("data-plot").split(","))
    page.mouse.click(box["x"] + left + 0.62 * width, box["y"] + top + 0.45 * height)
    page.wait_for_function("document.getElementById('texture').value === 'custom'")
    tip, spacing = page.input_value("#tip-radius"), page.input_value("#spacing")
    assert (tip, spacing) != ("5", "50")
    assert page.is_enabled("#tip-radius") and page.is_enabled("#spacing")

    # the inputs are a cell of the sweep's axes (3 significant digits)
    i = min(range(30), key=lambda k: abs(sweep["axes"]["tip_radius"][k] * 1e6 - float(tip)))
    j = min(range(30), key=lambda k: abs(sweep["axes"]["spacing"][k] * 1e6 - float(spacing)))
    assert float(tip) == pytest.approx(sweep["axes"]["tip_radius"][i] * 1e6, rel=5e-3)
    assert float(spacing) == pytest.approx(sweep["axes"]["spacing"][j] * 1e6, rel=5e-3)

    want = server.get("api/predict", **{"tip-radius": f"{tip}um", "spacing": f"{spacing}um"},
                      load="1.00N", skin="normal")
    wait_text(page, "#mu", mu(want["friction_coefficient"]))
    # the same model at (nearly) the same point: the map's value
    assert want["friction_coefficient"] == pytest.approx(
        sweep["fields"]["friction_coefficient"][i][j], rel=2e-2)
    assert bool(want["valid"]) == bool(sweep["fields"]["valid"][i][j])
    assert "click to load" in page.text_content("#map-readout")
    shots(page.locator("#map-panel"), "serve-design-map.png")
    page.console.check()


def test_skin_modulus_plot(page, server, shots):
    """The skin panel plots the API's curve (and band) and follows the preset."""
    wait_ready(page, "#skin-plot", "data-points")
    want = server.get("api/skin/modulus", **{"length-scale": "1um:10mm:60:log",
                                             "skin-preset": "forearm-dry"}, band="true")
    plot = page.locator("#skin-plot")
    assert plot.get_attribute("data-points") == str(len(want["length_scale"]))
    points = plot.locator("polyline").get_attribute("points").split()
    assert len(points) == len(want["effective_modulus"])
    assert plot.locator("polygon").count() == 1                        # the band
    plot.scroll_into_view_if_needed()
    box = plot.bounding_box()
    page.mouse.move(box["x"] + box["width"] * 0.5, box["y"] + box["height"] * 0.5)
    page.wait_for_function("document.getElementById('skin-readout').textContent"
                           ".includes('E*eff =')")
    shots(page.locator("#skin-panel"), "serve-skin.png")

    page.select_option("#skin-preset", "forearm-wet")
    page.wait_for_function("document.querySelector('#skin-plot g text') && [...document."
                           "querySelectorAll('#skin-plot text')].some(t => t.textContent."
                           "startsWith('forearm-wet'))")
    page.uncheck("#skin-band")
    page.wait_for_function("document.querySelectorAll('#skin-plot polygon').length === 0")
    page.console.check()


def test_recording_upload_table_plot_and_downloads(page, server, shots, tmp_path):
    """(c) An uploaded recording: one row per stroke, the plot, CSV and JSON downloads."""
    path = recording(tmp_path)
    r = server.post("api/analyze", path, towards="-x")
    assert r.status_code == 200, r.text
    analysis = r.json()
    strokes = analysis["files"][0]["strokes"]
    csv_api = server.post("api/analyze/csv", path, towards="-x")
    assert csv_api.status_code == 200

    page.set_input_files("#recording-file", str(path))
    page.wait_for_function("n => document.querySelectorAll('#stroke-table tbody tr').length "
                           "=== n", arg=len(strokes))
    rows = page.locator("#stroke-table tbody tr")
    assert rows.count() == len(strokes) == 6
    for k, stroke in enumerate(strokes):
        cells = rows.nth(k).locator("td").all_text_contents()
        assert cells[0] == str(stroke["index"])
        assert cells[1] == stroke["direction"]
        assert cells[3] == mu(stroke["friction_coefficient"])
        assert cells[5] == mu(stroke["normal_load"])
        assert cells[8].startswith("yes" if stroke["stick_slip"] else "no")
    assert any(s["stick_slip"] for s in strokes)
    summary = page.text_content("#recording-summary")
    assert mu(analysis["files"][0]["friction_coefficient"]) in summary

    page.wait_for_function("() => { const i = document.getElementById('recording-plot'); "
                           "return !i.hidden && i.complete && i.naturalWidth > 0; }")
    wait_ready(page, "#download-csv", "href")

    with page.expect_download() as info:
        page.click("#download-csv")
    download = info.value
    assert download.suggested_filename == "strokes.csv"
    got = list(csv.reader(io.StringIO(Path(download.path()).read_text())))
    assert got == list(csv.reader(io.StringIO(csv_api.text)))
    assert len(got) == len(strokes) + 1

    with page.expect_download() as info:
        page.click("#download-json")
    assert info.value.suggested_filename == "analysis.json"
    assert json.loads(Path(info.value.path()).read_text()) == analysis

    page.locator("#recording-panel").scroll_into_view_if_needed()
    shots(page.locator("#recording-panel"), "serve-recording.png")
    page.console.check()


def test_malformed_uploads_show_the_message_and_the_page_still_works(page, server, tmp_path):
    """(d) A malformed recording or topography shows the API's message; nothing breaks."""
    bad = tmp_path / "bad.csv"
    bad.write_text("this is not,a recording\n1,2\n")
    detail = server.post("api/analyze", bad, towards="-x")
    assert detail.status_code == 422
    page.set_input_files("#recording-file", str(bad))
    page.wait_for_selector("#recording-error:not([hidden])")
    assert page.text_content("#recording-error") == detail.json()["detail"]
    assert page.locator("#stroke-table tbody tr").count() == 0
    assert "disabled" in page.get_attribute("#download-csv", "class")

    # the page still works: the prediction follows the load, a good recording is analysed
    want = server.get("api/predict", texture="R5-L50", load="2.00N", skin="normal")
    page.fill("#load", "0.301")
    wait_text(page, "#mu", mu(want["friction_coefficient"]))
    good = recording(tmp_path, "good.csv")
    page.set_input_files("#recording-file", str(good))
    page.wait_for_function("document.querySelectorAll('#stroke-table tbody tr').length === 6")
    assert page.is_hidden("#recording-error")

    # a topography: a file that is none, then a height map
    detail = server.post("api/topography", bad, unit="um")
    assert detail.status_code == 422
    page.set_input_files("#topography-file", str(bad))
    page.wait_for_selector("#topography-error:not([hidden])")
    assert page.text_content("#topography-error") == detail.json()["detail"]

    import numpy as np

    heights = tmp_path / "heights.npy"
    np.save(heights, np.random.default_rng(0).normal(size=(64, 64)))
    want = server.post("api/topography", heights, unit="um", size="0.5mm,0.5mm",
                       detrend="slope", load="2.00N", skin="normal")
    assert want.status_code == 200, want.text
    want = want.json()
    page.fill("#topography-size", "0.5mm,0.5mm")
    page.set_input_files("#topography-file", str(heights))
    page.wait_for_selector("#topography-mu")
    assert page.text_content("#topography-mu") == mu(want["prediction"]["friction_coefficient"])
    assert page.is_hidden("#topography-error")
    result = page.text_content("#topography-result")
    assert f"{want['statistics']['rms_height'] * 1e9:.0f} nm" in result        # Sq, 997 nm
    assert "heights.npy" in result
    page.console.check(expected_http_errors=True)
