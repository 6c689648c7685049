"""Writing output files whole or not at all."""

from __future__ import annotations

import errno
import json
import os
import shutil
import tempfile
import time
from collections.abc import Iterable
from contextlib import contextmanager
from pathlib import Path

__all__ = ["MANIFEST", "atomic_directory", "atomic_path", "write_atomic"]

#: The file that marks a directory of outputs written by tactile (conventions page, Files).
MANIFEST = "tactile-manifest.json"

#: A leftover temporary directory of a killed run older than this [s] is removed.
STALE_AFTER = 3600.0


def _temporary_beside(path: Path) -> str:
    """A new, uniquely named empty file in the directory of ``path`` (created with mode 600);
    a missing directory is an error naming ``path`` (outputs never create folder trees)."""
    if not path.parent.is_dir():
        raise FileNotFoundError(errno.ENOENT, "the folder of this output does not exist",
                                str(path))
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:              # name the user's path, not the temporary one
        raise type(exc)(exc.errno, exc.strerror or str(exc), str(path)) from None
    os.close(fd)
    return tmp


def _publish(tmp: str, path: Path) -> None:
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    os.replace(tmp, path)


@contextmanager
def atomic_path(path):
    """A temporary path beside ``path`` for a writer that wants a file name (netCDF, savefig);
    on a clean exit it is moved onto ``path``, on an error it is removed.

    Parameters
    ----------
    path : str or os.PathLike
        Destination, in an existing directory.
    """
    path = Path(path)
    tmp = _temporary_beside(path)
    try:
        yield Path(tmp)
        _publish(tmp, path)
    except OSError as exc:
        if os.path.exists(tmp):
            os.unlink(tmp)
        # name the user's path, not the temporary one
        raise type(exc)(exc.errno, exc.strerror or str(exc), str(path)) from exc
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_atomic(path, data: str | bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same directory and a rename,
    so that a reader never sees a partial file and a failure leaves no file behind.

    Parameters
    ----------
    path : str or os.PathLike
        Destination, in an existing directory.
    data : str or bytes
        Content; text is written as UTF-8.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    with atomic_path(path) as tmp:
        tmp.write_bytes(data.encode("utf-8") if isinstance(data, str) else data)
    return Path(path)


def _inside(child: Path, parent: Path) -> bool:
    try:
        child.resolve().relative_to(parent.resolve())
    except ValueError:
        return False
    return True


def _legacy_output(path: Path) -> bool:
    """A folder of outputs from a tactile version before manifests: its ``validation.json``
    or ``analysis.json`` records a tactile command."""
    for name in ("validation.json", "analysis.json", "report.json", "variation.json"):
        f = path / name
        if f.is_file():
            with open(f, "rb") as fh:
                if b'"command": "tactile ' in fh.read(1 << 20):
                    return True
    return False


def _remove_stale(path: Path) -> None:
    """Remove leftovers ``.NAME.*.tmp`` of killed runs (older than :data:`STALE_AFTER`)."""
    now = time.time()
    for p in path.parent.glob(f".{path.name}.*.tmp"):
        try:
            if p.is_dir() and now - p.stat().st_mtime > STALE_AFTER:
                shutil.rmtree(p, ignore_errors=True)
        except OSError:
            pass


@contextmanager
def atomic_directory(path, *, overwrite: bool = False, inputs: Iterable = (),
                     provenance: dict | None = None):
    """A temporary directory beside ``path`` to write a set of outputs into; on a clean exit
    it gets a :data:`MANIFEST` (the files, and ``provenance``) and replaces ``path`` as one
    set, on an error it is removed and ``path`` is left as it was (conventions page, Files).

    An existing ``path`` is replaced only when tactile wrote it (it holds a manifest), when it
    is empty, or with ``overwrite``; a directory that holds one of ``inputs`` is never
    replaced.

    Parameters
    ----------
    path : str or os.PathLike
        The output directory, in an existing folder.
    overwrite : bool
        Replace a directory tactile did not write (``--overwrite``).
    inputs : iterable of path
        Files the command reads; refused when one lies inside ``path``.
    provenance : dict, optional
        Version and command, recorded in the manifest.
    """
    from .units import InputError

    path = Path(path)
    for inp in inputs:
        if _inside(Path(inp), path):
            raise InputError(f"--output {str(path)!r} holds the input {str(inp)!r}: an output "
                             "never replaces an input; choose another folder")
    if path.exists():
        if not path.is_dir():
            raise FileExistsError(errno.EEXIST, "exists and is not a directory (give a folder "
                                  "name for --output)", str(path))
        ours = (path / MANIFEST).is_file() or not any(path.iterdir()) or _legacy_output(path)
        if not ours and not overwrite:
            raise InputError(f"--output {str(path)!r} exists and was not written by tactile "
                             f"(no {MANIFEST}): give --overwrite to replace it, or another "
                             "folder")
    if not path.parent.is_dir():
        raise FileNotFoundError(errno.ENOENT, "the folder of this output does not exist",
                                str(path))
    _remove_stale(path)
    tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"))
    try:
        yield tmp
        files = sorted(p.name for p in tmp.iterdir())
        (tmp / MANIFEST).write_text(json.dumps({"files": files, **(provenance or {})},
                                               indent=2) + "\n", encoding="utf-8")
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)
        if path.exists():
            old = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"))
            os.rmdir(old)
            os.rename(path, old)
            os.rename(tmp, path)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.rename(tmp, path)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
