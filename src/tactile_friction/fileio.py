"""Writing output files whole or not at all."""

from __future__ import annotations

import errno
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

__all__ = ["atomic_path", "write_atomic"]


def _temporary_beside(path: Path) -> str:
    """A new, uniquely named empty file in the directory of ``path`` (created with mode 600);
    a missing directory is an error naming ``path`` (outputs never create folder trees)."""
    if not path.parent.is_dir():
        raise FileNotFoundError(errno.ENOENT, "the folder of this output does not exist",
                                str(path))
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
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
