"""``tactile serve``'s JSON API (issue 15, items 2-3): the same answers as the command line,
uploads limited, nothing outside the uploads read or served, concurrent requests answered."""

from __future__ import annotations

import concurrent.futures
import contextlib
import io
import json
import socket
import subprocess
import sys
import threading
import time
import warnings

import pytest

pytest.importorskip("fastapi")
httpx = pytest.importorskip("httpx")

with warnings.catch_warnings():        # starlette's note on its httpx-based test client
    warnings.simplefilter("ignore", DeprecationWarning)
    from fastapi.testclient import TestClient  # noqa: E402

from tactile_friction.cli import main  # noqa: E402
from tactile_friction.measurement import simulate_recording  # noqa: E402
from tactile_friction.serve import create_app  # noqa: E402

PROVENANCE = ("version", "command")
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def cli_json(*argv) -> dict:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main([*map(str, argv), "--format", "json"]) == 0
    return json.loads(out.getvalue())


def without_provenance(d: dict) -> dict:
    return {k: v for k, v in d.items() if k not in PROVENANCE}


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(max_upload=200_000)) as c:
        yield c


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    path = tmp_path_factory.mktemp("rec") / "rec.csv"
    simulate_recording(strokes=4, seed=3, stick_slip_strokes=(1,)).write_csv(path)
    return path


def test_predict_equals_the_command_line(client):
    r = client.get("/api/predict", params={"texture": "R5-L50", "load": "1N"})
    assert r.status_code == 200
    api = r.json()
    assert api["command"].startswith("tactile predict")
    assert without_provenance(api) == without_provenance(
        cli_json("predict", "--texture", "R5-L50", "--load", "1N"))
    # the option names with dashes or underscores, the same texts with units
    a = client.get("/api/predict", params={"tip-radius": "5um", "spacing": "20um",
                                           "load": "2N", "skin": "damp"}).json()
    b = client.get("/api/predict", params={"tip_radius": "5 um", "spacing": "20um",
                                           "normal_load": "2N", "skin": "damp"}).json()
    want = cli_json("predict", "--tip-radius", "5um", "--spacing", "20um", "--load", "2N",
                    "--skin", "damp")
    assert a["friction_coefficient"] == b["friction_coefficient"] == \
        want["friction_coefficient"]


def test_sweep_skin_and_variability_equal_the_command_line(client):
    params = {"tip-radius": "1um:20um:4:log", "spacing": "10um:300um:5:log", "load": "1N"}
    api = client.get("/api/sweep", params=params).json()
    cli = cli_json("sweep", "--tip-radius", "1um:20um:4:log", "--spacing",
                   "10um:300um:5:log", "--load", "1N")
    assert without_provenance(api) == without_provenance(cli)
    assert len(api["axes"]["tip_radius"]) == 4 and len(api["axes"]["spacing"]) == 5
    assert len(api["fields"]["friction_coefficient"]) == 4
    assert len(api["fields"]["friction_coefficient"][0]) == 5
    api = client.get("/api/skin/modulus", params={"length-scale": "1um:10mm:7:log",
                                                   "band": "true"}).json()
    cli = cli_json("skin", "modulus", "--length-scale", "1um:10mm:7:log", "--band")
    assert without_provenance(api) == without_provenance(cli)
    api = client.get("/api/variability", params={"texture": "R5-L20", "samples": "300"}).json()
    cli = cli_json("variability", "--texture", "R5-L20", "--samples", "300")
    assert without_provenance(api) == without_provenance(cli)


def test_sweep_is_refused_beyond_1e5_points(client):
    r = client.get("/api/sweep", params={"tip-radius": "1um:20um:400",
                                         "spacing": "10um:300um:400"})
    assert r.status_code == 413 and "160000 points" in r.json()["detail"]
    r = client.get("/api/sweep", params={"tip-radius": "1um:20um:316",
                                         "spacing": "10um:300um:316"})
    assert r.status_code == 200 and r.json()["points"] == 99856


def test_bad_queries_are_422_with_the_command_line_message(client):
    r = client.get("/api/predict", params={"texture": "R5-L50", "load": "1"})
    assert r.status_code == 422 and "has no unit" in r.json()["detail"]
    r = client.get("/api/predict", params={"colour": "red"})
    assert r.status_code == 422 and "unknown parameter 'colour'" in r.json()["detail"]
    r = client.get("/api/skin/modulus", params={"band": "maybe", "length-scale": "1um"})
    assert r.status_code == 422 and "true or false" in r.json()["detail"]
    r = client.get("/api/predict", params={"texture": "R5-L50", "skin": "wet"})
    assert r.status_code == 422 and "wet" in r.json()["detail"]


def test_no_file_outside_the_uploads_is_read_written_or_served(client, tmp_path):
    for url in ("/static/../../etc/passwd", "/static/..%2F..%2Fetc%2Fpasswd",
                "/static/app.py", "/../pyproject.toml", "/static/%2e%2e/app.py"):
        r = client.get(url)
        assert r.status_code == 404, url
        assert "root:" not in r.text
    assert client.get("/static/app.js").status_code == 200
    # options that would read or write server files are not parameters of the API
    target = tmp_path / "written.nc"
    for params in ({"texture": "R5-L50", "output": str(target)},
                   {"texture": "R5-L50", "calibration": "/etc/passwd"},
                   {"texture": "R5-L50", "topography": "/etc/passwd"}):
        r = client.get("/api/predict", params=params)
        assert r.status_code == 422 and "unknown parameter" in r.json()["detail"]
    r = client.get("/api/predict", params={"texture": "R5-L50", "finger": "/etc/passwd"})
    assert r.status_code == 422 and "finger preset" in r.json()["detail"]
    r = client.get("/api/sweep", params={"tip-radius": "5um", "spacing": "20um",
                                         "plot": str(target)})
    assert r.status_code == 422 and not target.exists()
    # an upload's name is only shown: it never chooses where the file goes
    evil = tmp_path / "evil.csv"
    r = client.post("/api/analyze", files={"file": (f"../../../../{evil}", b"time [s]\n")})
    assert r.status_code == 422 and not evil.exists()
    assert str(tmp_path) not in r.json()["detail"]
    assert list(client.app.state.uploads.iterdir()) == []         # uploads removed


def test_analyze_equals_the_command_line_and_its_csv(client, recording):
    with open(recording, "rb") as fh:
        r = client.post("/api/analyze", files={"file": ("my rec.csv", fh)},
                        data={"towards": "-x"})
    assert r.status_code == 200
    api = r.json()
    cli = cli_json("analyze", recording, "--towards=-x")
    assert api["files"][0]["path"] == "my rec.csv"
    for d in (api, cli):
        for f in d["files"]:
            f.pop("path")
    assert without_provenance(api) == without_provenance(cli)
    with open(recording, "rb") as fh:
        r = client.post("/api/analyze/csv?towards=-x", files={"file": ("my rec.csv", fh)})
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    rows = [ln for ln in r.text.splitlines() if ln and not ln.startswith("file,")]
    assert len(rows) == len(cli["files"][0]["strokes"]) == 4
    assert all(ln.startswith("my rec.csv,") for ln in rows)
    with open(recording, "rb") as fh:
        r = client.post("/api/analyze/plot", files={"file": ("my rec.csv", fh)})
    assert r.status_code == 200 and r.content[:8] == b"\x89PNG\r\n\x1a\n"


def test_malformed_uploads_are_clear_errors(client):
    r = client.post("/api/analyze", files={"file": ("bad.csv", b"hello,world\n1,2\n")})
    assert r.status_code == 422
    assert "bad.csv" in r.json()["detail"] and "time" in r.json()["detail"]
    r = client.post("/api/analyze")
    assert r.status_code == 422 and "file" in r.json()["detail"]
    r = client.post("/api/analyze", content=b"not a form",
                    headers={"content-type": "multipart/form-data; boundary=x"})
    assert r.status_code in (400, 422)
    r = client.post("/api/topography", files={"file": ("scan.npy", b"\x93NUMPY broken")},
                    data={"unit": "um", "size": "1mm,1mm"})
    assert r.status_code == 422 and "scan.npy" in r.json()["detail"]
    assert client.get("/api/predict", params={"texture": "R5-L50"}).status_code == 200


def test_uploads_larger_than_the_limit_are_413(client):
    big = b"time [s],Fx [N],Fy [N],Fz [N]\n" + b"0,0,0,1\n" * 40_000       # 320 kB
    r = client.post("/api/analyze", files={"file": ("big.csv", big)})
    assert r.status_code == 413 and "--max-upload" in r.json()["detail"]

    head = (b'--b\r\nContent-Disposition: form-data; name="file"; filename="big.csv"\r\n'
            b"Content-Type: text/csv\r\n\r\n")

    def chunks():                                   # no Content-Length: counted as it comes
        yield head
        for _ in range(40):
            yield b"0,0,0,1\n" * 1250
        yield b"\r\n--b--\r\n"

    r = client.post("/api/analyze", content=chunks(),
                    headers={"content-type": "multipart/form-data; boundary=b"})
    assert r.status_code == 413


def test_openapi_describes_the_api(client):
    d = client.get("/openapi.json").json()
    assert {"/api/predict", "/api/sweep", "/api/skin/modulus", "/api/analyze"} <= set(d["paths"])
    names = {p["name"] for p in d["paths"]["/api/predict"]["get"]["parameters"]}
    assert {"tip-radius", "spacing", "load", "texture", "skin"} <= names
    assert "output" not in names and "calibration" not in names


@pytest.fixture(scope="module")
def live_server():
    import uvicorn

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(create_app(), log_level="error"))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.time() + 30
    while not server.started and time.time() < deadline:
        time.sleep(0.05)
    yield f"http://127.0.0.1:{port}"
    server.should_exit = True
    thread.join(timeout=10)
    sock.close()


def test_200_concurrent_requests_are_all_answered(live_server):
    loads = [f"{0.2 + 0.02 * i:.2f}N" for i in range(200)]
    with httpx.Client(base_url=live_server, timeout=60) as c:
        want = {ld: c.get("/api/predict", params={"texture": "R5-L20", "load": ld}).json()[
            "friction_coefficient"] for ld in loads[:5]}

        def ask(ld):
            r = c.get("/api/predict", params={"texture": "R5-L20", "load": ld})
            return ld, r.status_code, r.json()["friction_coefficient"]

        with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
            answers = list(pool.map(ask, loads))
    assert len(answers) == 200 and all(code == 200 for _, code, _ in answers)
    assert len({ld for ld, _, _ in answers}) == 200
    for ld, _, mu in answers[:5]:
        assert mu == want[ld]


def test_tactile_serve_prints_its_address_and_refuses_a_busy_port(tmp_path, capsys):
    proc = subprocess.Popen([sys.executable, "-m", "tactile_friction", "serve", "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        assert line.startswith("tactile serve: http://127.0.0.1:")
        url = line.split()[2]
        page = httpx.get(url, timeout=30)
        assert page.status_code == 200 and "<html" in page.text.lower()
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    busy = socket.socket()
    busy.bind(("127.0.0.1", 0))
    busy.listen(1)
    try:
        status = main(["serve", "--port", str(busy.getsockname()[1])])
    finally:
        busy.close()
    err = capsys.readouterr().err
    assert status == 3 and "in use" in err and err.count("\n") == 1
    assert main(["serve", "--max-upload", "50"]) == 2
    assert "--max-upload" in capsys.readouterr().err
