"""``tactile serve``: the local web explorer (:mod:`tactile_friction.serve`)."""

from __future__ import annotations

import errno
import socket
import sys

from ..units import InputError, as_si

__all__ = ["add_parsers", "run_serve"]


def run_serve(args) -> int:
    """``tactile serve``: start the web explorer and print its address (Ctrl-C stops it).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv``.
    """
    max_upload = int(as_si(args.max_upload, "--max-upload", "byte", minimum=1e3,
                           maximum=1e10))
    if not 0 <= args.port <= 65535:
        raise InputError(f"--port = {args.port}: expected 0 to 65535 (0: any free port)")
    try:
        infos = socket.getaddrinfo(args.host, args.port, type=socket.SOCK_STREAM)
    except socket.gaierror as exc:
        raise InputError(f"--host = {args.host!r}: not an address of this machine "
                         f"({exc.strerror})") from None
    family, _, _, _, address = infos[0]
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(address)
    except OSError as exc:
        sock.close()
        why = "the port is in use" if exc.errno == errno.EADDRINUSE else exc.strerror
        raise OSError(exc.errno, f"cannot serve on {args.host}:{args.port}: {why} (try "
                      "--port 0 for any free port)") from None
    sock.listen(128)
    import uvicorn

    from ..serve import create_app

    host, port = sock.getsockname()[:2]
    shown = f"[{host}]" if ":" in host else host
    print(f"tactile serve: http://{shown}:{port}/ (API at /api/, description at "
          f"/openapi.json; Ctrl-C stops)", flush=True)
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        print(f"tactile: note: listening on {args.host}: other machines can reach it",
              file=sys.stderr)
    config = uvicorn.Config(create_app(max_upload=max_upload), log_level=args.log_level,
                            access_log=args.log_level in ("info", "debug"))
    server = uvicorn.Server(config)
    try:
        server.run(sockets=[sock])
    finally:
        sock.close()
    return 0


def add_parsers(sub) -> None:
    """Add ``serve`` to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    import argparse

    sv = sub.add_parser(
        "serve", help="a local web explorer: predict, design map, skin, recordings",
        description="Start a local web server with a page to explore the model (texture, "
                    "load, skin, countersurface -> mu and its split, a design map, the skin "
                    "modulus, uploaded recordings and topographies) and a JSON API under "
                    "/api/ whose answers equal the commands' --format json.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Examples:\n  tactile serve\n  tactile serve --port 8080\n"
               "  tactile serve --port 0 --max-upload 200MB")
    sv.add_argument("--port", type=int, default=8050, metavar="PORT",
                    help="TCP port, a whole number from 0 to 65535 (default: %(default)s; 0 picks "
                         "a free one)")
    sv.add_argument("--host", default="127.0.0.1", metavar="ADDRESS",
                    help="address to listen on, e.g. 0.0.0.0 for every interface (default: "
                         "%(default)s, this machine only)")
    sv.add_argument("--max-upload", default="50MB", metavar="SIZE",
                    help="largest upload, a size in bytes with its unit, e.g. 200MB (default: "
                         "%(default)s); larger answers HTTP 413")
    sv.add_argument("--log-level", default="warning",
                    choices=("critical", "error", "warning", "info", "debug"),
                    help="server log level, a choice (default: %(default)s; info logs each "
                         "request)")
    sv.set_defaults(run=run_serve)
