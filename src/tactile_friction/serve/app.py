"""``tactile serve``: a local web explorer on the package's own command line (FastAPI).

Why FastAPI (on Starlette, served by uvicorn): a small, well-kept framework whose OpenAPI
description comes with it (``/openapi.json``), with multipart uploads through
python-multipart, and a test client that calls the app in process; the page itself is one
static HTML file with plain JavaScript, so there is no front-end build and nothing is fetched
from the internet. Dash or Panel would bring their own callback and plotting model on top of
numbers that here already come, with units, from the command line's functions.

The JSON API under ``/api/`` runs the same command as ``tactile ... --format json``
(:mod:`.bridge`), so its responses equal the command's output for the same inputs:

=========================  ============================================================
``GET /api/presets``       ``tactile presets``
``GET /api/predict``       ``tactile predict`` (``?texture=R5-L50&load=1N``)
``GET /api/sweep``         ``tactile sweep`` without ``--output``: axes and fields as JSON
                           arrays, at most 10^5 points (HTTP 413 beyond)
``GET /api/skin/modulus``  ``tactile skin modulus``
``GET /api/variability``   ``tactile variability``
``POST /api/analyze``      ``tactile analyze FILE`` (multipart field ``file``); ``/csv``
                           gives its CSV, ``/plot`` the PNG of ``--output``
``POST /api/topography``   ``tactile topography FILE``
=========================  ============================================================

Errors: a query that is not a valid command, or one the command refuses (its exit status 2),
answers 422 with ``{"detail": message}``; a malformed upload 400; an upload larger than
``max_upload`` 413; a failure of the environment (exit 3) 503; a bug (exit 70) 500. Uploaded
files are written under a private folder with generated names (the original name is only
shown), read by the command, and deleted; nothing outside it is read or served.
"""

from __future__ import annotations

import json
import re
import shutil
import tempfile
import uuid
from contextlib import asynccontextmanager
from importlib import resources
from pathlib import Path
from typing import Annotated

from fastapi import FastAPI, File, Request, UploadFile
from fastapi.concurrency import run_in_threadpool
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response

from .bridge import (
    CommandResult,
    QueryError,
    argv_from_query,
    parse_only,
    query_items,
    run_command,
    subparser,
)

__all__ = ["DEFAULT_MAX_UPLOAD", "MAX_SWEEP_POINTS", "STATIC_FILES", "create_app"]

#: Largest upload by default [bytes] (``--max-upload``).
DEFAULT_MAX_UPLOAD = 50_000_000
#: Largest grid ``/api/sweep`` returns (the command's limit without ``--output``).
MAX_SWEEP_POINTS = 100_000
#: The only files the server serves, from the package (no path from a request is opened).
STATIC_FILES = {"index.html": "text/html; charset=utf-8",
                "app.js": "text/javascript; charset=utf-8",
                "style.css": "text/css; charset=utf-8"}

_SUFFIX = re.compile(r"\.[A-Za-z0-9]{1,8}")


class _TooLarge(Exception):
    pass


class UploadLimit:
    """ASGI middleware: a request body larger than ``max_bytes`` is answered with 413 (by its
    Content-Length before anything is read, or as soon as the bytes received exceed it).

    Parameters
    ----------
    app : ASGI application
        The wrapped application.
    max_bytes : int
        The limit [bytes].
    """

    def __init__(self, app, max_bytes: int):
        self.app, self.max_bytes = app, int(max_bytes)

    async def _refuse(self, send):
        body = json.dumps({"detail": f"upload larger than the server's limit of "
                                     f"{self.max_bytes / 1e6:g} MB (tactile serve "
                                     "--max-upload)"}).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode()),
                                (b"connection", b"close")]})
        await send({"type": "http.response.body", "body": body})

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or scope["method"] not in ("POST", "PUT", "PATCH"):
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        length = headers.get(b"content-length")
        if length is not None and length.isdigit() and int(length) > self.max_bytes:
            return await self._refuse(send)
        received = 0
        state = {"too_large": False, "started": False}

        async def limited():
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    state["too_large"] = True
                    raise _TooLarge
            return message

        async def tracked(message):
            # the framework may turn the interruption into its own error response: the
            # client gets the 413 instead
            if state["too_large"]:
                if message["type"] == "http.response.start" and not state["started"]:
                    state["started"] = True
                    await self._refuse(send)
                return
            if message["type"] == "http.response.start":
                state["started"] = True
            await send(message)

        try:
            await self.app(scope, limited, tracked)
        except _TooLarge:
            if not state["started"]:
                state["started"] = True
                await self._refuse(send)


def _status(result: CommandResult) -> int:
    return {0: 200, 1: 200, 2: 422, 3: 503, 130: 503, 141: 503}.get(result.status, 500)


def _parameters(path) -> list[dict]:
    """OpenAPI query parameters of a command, from its parser (names, help, defaults)."""
    from .bridge import FORBIDDEN

    params = []
    for action in subparser(path)._actions:
        if not action.option_strings or action.dest in FORBIDDEN:
            continue
        name = next(o for o in action.option_strings if o.startswith("--"))[2:]
        desc = (action.help or "").replace("%(default)s", str(action.default))
        if action.default not in (None, False) and "default" not in desc:
            desc += f" (default {action.default})"
        schema = {"type": "boolean"} if action.nargs == 0 else {"type": "string"}
        if action.choices:
            schema["enum"] = [str(c) for c in action.choices]
        params.append({"name": name, "in": "query", "required": bool(action.required),
                       "description": desc.strip() or name, "schema": schema})
    return params


def _static(name: str) -> bytes:
    return resources.files("tactile_friction.serve").joinpath("static", name).read_bytes()


def create_app(*, max_upload: int = DEFAULT_MAX_UPLOAD, uploads: str | Path | None = None):
    """The web explorer as an ASGI application.

    Parameters
    ----------
    max_upload : int
        Largest request body accepted [bytes] (50 MB by default).
    uploads : str or os.PathLike, optional
        Folder for uploads in flight (a private temporary folder by default, removed when the
        application stops).

    Returns
    -------
    fastapi.FastAPI
    """
    from .. import __version__

    own = uploads is None
    folder = Path(tempfile.mkdtemp(prefix="tactile-serve-")) if own else Path(uploads)
    folder.mkdir(parents=True, exist_ok=True)

    @asynccontextmanager
    async def lifespan(app):
        yield
        if own:
            shutil.rmtree(folder, ignore_errors=True)

    app = FastAPI(title="tactile-friction", version=__version__, lifespan=lifespan,
                  docs_url=None, redoc_url=None,       # they load scripts from a CDN
                  description="The friction a finger feels on a surface: the JSON API of "
                              "`tactile serve`. Every endpoint runs the command of the same "
                              "name with `--format json`; parameters take the command's "
                              "option names and units (`5um`, `1N`).")
    app.state.uploads = folder
    app.state.max_upload = max_upload

    def answer(result: CommandResult, rewrite=None, shown=None):
        if result.status in (0, 1):
            payload = result.json()
            if rewrite:
                payload = rewrite(payload)
            return JSONResponse(payload, status_code=200)
        message = result.message
        if shown:
            message = message.replace(str(shown[0]), shown[1])
        return JSONResponse({"detail": message}, status_code=_status(result))

    def command(path, request, positionals=(), extra=()):
        try:
            argv = argv_from_query(path, [*query_items(request.query_params), *extra],
                                   positionals)
        except QueryError as exc:
            return None, JSONResponse({"detail": str(exc)}, status_code=422)
        return argv, None

    def get_endpoint(route: str, path: list[str], summary: str):
        async def endpoint(request: Request):
            argv, error = command(path, request)
            if error:
                return error
            return answer(await run_in_threadpool(run_command, argv))

        endpoint.__name__ = "api_" + "_".join(path)
        app.get(route, summary=summary, openapi_extra={"parameters": _parameters(path)})(
            endpoint)

    get_endpoint("/api/presets", ["presets"], "Bundled textures, fingers, skin states and "
                                              "countersurfaces (tactile presets)")
    get_endpoint("/api/predict", ["predict"], "Coefficient of friction with its adhesion / "
                                              "deformation split (tactile predict)")
    get_endpoint("/api/skin/modulus", ["skin", "modulus"],
                 "Effective skin modulus against the contact length scale (tactile skin "
                 "modulus)")
    get_endpoint("/api/variability", ["variability"],
                 "Population band of mu (tactile variability)")

    @app.get("/api/sweep", summary="mu over a grid as JSON arrays, at most 10^5 points "
                                   "(tactile sweep)",
             openapi_extra={"parameters": _parameters(["sweep"])})
    async def api_sweep(request: Request):
        argv, error = command(["sweep"], request)
        if error:
            return error
        try:
            from ..cli.design import sweep_points

            points = sweep_points(parse_only(argv))
        except QueryError as exc:
            return JSONResponse({"detail": str(exc)}, status_code=422)
        except ValueError as exc:           # InputError: a bad value of an axis
            return JSONResponse({"detail": str(exc)}, status_code=422)
        if points > MAX_SWEEP_POINTS:
            return JSONResponse({"detail": f"the grid has {points} points; /api/sweep returns "
                                           f"at most {MAX_SWEEP_POINTS} (use tactile sweep "
                                           "--output FILE.nc)"}, status_code=413)
        return answer(await run_in_threadpool(run_command, argv))

    async def save_upload(file: UploadFile) -> tuple[Path, str]:
        # the upload's own name (letters, digits, ._- only) in a new private subfolder: the
        # name a user gave is shown in plots and tables, but never chooses a folder
        shown = Path((file.filename or "upload").replace("\\", "/")).name or "upload"
        stem = re.sub(r"[^A-Za-z0-9._-]+", "_", Path(shown).stem).strip("._") or "upload"
        suffix = Path(shown).suffix
        suffix = suffix if _SUFFIX.fullmatch(suffix or "") else ".csv"
        box = folder / uuid.uuid4().hex
        box.mkdir()
        target = box / f"{stem[:80]}{suffix}"
        with open(target, "wb") as fh:
            while chunk := await file.read(1 << 20):
                fh.write(chunk)
        return target, shown

    def form_items(form) -> list[tuple[str, str]]:
        return [(k, str(v)) for k, v in form.multi_items() if k != "file"
                and isinstance(v, str)]

    def _rename(payload, target: Path, shown: str):
        text = json.dumps(payload).replace(json.dumps(str(target))[1:-1], shown)
        return json.loads(text)

    def upload_endpoint(route, path, summary, finish):
        async def endpoint(request: Request, file: Annotated[UploadFile, File()]):
            form = await request.form()
            target, shown = await save_upload(file)
            try:
                argv, error = command(path, request, [str(target)], form_items(form))
                if error:
                    return error
                return await finish(argv, target, shown)
            finally:
                shutil.rmtree(target.parent, ignore_errors=True)

        endpoint.__name__ = "api_" + route.strip("/").replace("/", "_")
        app.post(route, summary=summary,
                 openapi_extra={"parameters": _parameters(path)})(endpoint)

    async def analyze_json(argv, target, shown):
        result = await run_in_threadpool(run_command, argv)
        return answer(result, lambda p: _rename(p, target, shown), (target, shown))

    async def analyze_csv(argv, target, shown):
        argv = argv[:-2] + ["--format", "csv"]
        result = await run_in_threadpool(run_command, argv)
        if result.status != 0:
            return JSONResponse({"detail": result.message.replace(str(target), shown)},
                                status_code=_status(result))
        text = result.stdout.replace(str(target), shown)
        return Response(text, media_type="text/csv; charset=utf-8",
                        headers={"content-disposition": "attachment; filename=strokes.csv"})

    async def analyze_plot(argv, target, shown):
        out = target.parent / "out"
        try:
            result = await run_in_threadpool(run_command, argv + ["--output", str(out)])
            if result.status != 0:
                return JSONResponse({"detail": result.message.replace(str(target), shown)},
                                    status_code=_status(result))
            png = (out / (target.stem + ".png")).read_bytes()
        finally:
            shutil.rmtree(out, ignore_errors=True)
        return Response(png, media_type="image/png")

    async def topography_json(argv, target, shown):
        result = await run_in_threadpool(run_command, argv)
        return answer(result, lambda p: _rename(p, target, shown), (target, shown))

    upload_endpoint("/api/analyze", ["analyze"], "A load-cell recording -> strokes, mu per "
                    "stroke, stick-slip (tactile analyze; multipart field 'file')", analyze_json)
    upload_endpoint("/api/analyze/csv", ["analyze"], "The stroke table as CSV (tactile analyze "
                    "--format csv)", analyze_csv)
    upload_endpoint("/api/analyze/plot", ["analyze"], "The plot of mu(t) and Fz(t) of the "
                    "recording (PNG, as tactile analyze --output writes)", analyze_plot)
    upload_endpoint("/api/topography", ["topography"], "A measured topography -> statistics, "
                    "summits and contact (tactile topography)", topography_json)

    @app.exception_handler(400)
    async def bad_request(request, exc):
        return JSONResponse({"detail": getattr(exc, "detail", "bad request")}, status_code=400)

    @app.exception_handler(RequestValidationError)
    async def invalid(request, exc):
        missing = [".".join(str(x) for x in e.get("loc", ())) for e in exc.errors()]
        return JSONResponse({"detail": "malformed request: " + "; ".join(
            f"{m}: {e.get('msg')}" for m, e in zip(missing, exc.errors(), strict=True))},
            status_code=422)

    @app.get("/", include_in_schema=False)
    async def page():
        return Response(_static("index.html"), media_type=STATIC_FILES["index.html"])

    @app.get("/static/{name}", include_in_schema=False)
    async def static(name: str):
        if name not in STATIC_FILES:
            return JSONResponse({"detail": "not found"}, status_code=404)
        return Response(_static(name), media_type=STATIC_FILES[name])

    app.add_middleware(UploadLimit, max_bytes=max_upload)
    return app
