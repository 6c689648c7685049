"""HDF5 chunks of a sweep file, encoded by this package for ``write_direct_chunk``.

A variable of a ``tactile sweep`` file is chunked, byte-shuffled and deflated: HDF5 stores each
chunk as the zlib stream (RFC 1950) of its bytes rearranged by byte position, byte 0 of every
element, then byte 1 of every element, and so on (the shuffle filter, HDF5's ``H5Zshuffle.c``).
The workers of a sweep build those streams themselves, so that the writing process only stores
finished chunks; every reader (netCDF-C, h5py, h5netcdf, xarray) undoes them with HDF5's own
filters.

The low bytes of a float64 mantissa are noise to deflate: on a block of the friction
coefficient, each of the four lowest byte planes deflates to 1.00 of its size, the fifth to
0.96, and they took 2.3 of the 3.2 ms that deflating the eight planes one by one took
(docs/performance.md). :func:`deflate_planes_into` therefore deflates each byte plane only
where its first :data:`PROBE` bytes deflate to less than :data:`KEEP` of their size, and stores
the rest of the plane as it is otherwise, in the deflate format's stored blocks (RFC 1951,
section 3.2.4: 5 bytes of header a 64 KiB block, what zlib's level 0 writes). The stream is one
zlib stream all the same, with the Adler-32 checksum of the whole shuffled chunk: any inflate
reads it, and it decodes to the same bytes as the deflate of the whole chunk. On the sweep of
the benchmark the file is 0.96 of the size the whole-chunk deflate gave (which spent bytes on
Huffman codes for noise), and a block's encoding took 0.54-0.67 of the time (four blocks of
200,000 points, 2026-12-25).

Levels 1 to 3 use ISA-L's deflate (``isal``), 4 to 9 the standard library's (ISA-L has no
higher level).
"""

from __future__ import annotations

import zlib

import numpy as np

__all__ = ["KEEP", "PROBE", "ChunkEncoder", "deflate_planes", "deflate_planes_into",
           "shuffle", "stream_bound"]

try:                        # ISA-L's deflate: several times zlib's speed, the same format
    from isal import isal_zlib as _isal
except ImportError:         # pragma: no cover - isal is a dependency
    _isal = None

#: bytes at the head of a byte plane deflated to decide how the rest of it is written (two
#: pieces of deflate's 32 KiB window: a pattern repeating within 8 KiB is seen)
PROBE = 16384
#: a plane is deflated where its probe deflates to less than this fraction of its size
KEEP = 0.95
#: zlib headers (RFC 1950, section 2.2: deflate with a 32 KiB window, FLEVEL by the level,
#: no preset dictionary, FCHECK making the pair a multiple of 31)
_HEADERS = {1: b"\x78\x01", 2: b"\x78\x5e", 3: b"\x78\x5e", 4: b"\x78\x5e", 5: b"\x78\x5e",
            6: b"\x78\x9c", 7: b"\x78\xda", 8: b"\x78\xda", 9: b"\x78\xda"}
#: an empty final deflate block: what ends the stream
_FINAL = zlib.compressobj(1, zlib.DEFLATED, -15).flush()


def _raw_deflate(level: int):
    """A raw deflate compressor (RFC 1951, no zlib wrapper): ISA-L's for levels 1 to 3 (its
    range), the standard library's for 4 to 9."""
    if 1 <= level <= 3 and _isal is not None:
        return _isal.compressobj(level, _isal.DEFLATED, -15)
    return zlib.compressobj(level, zlib.DEFLATED, -15)


def _adler32(data) -> int:
    return (_isal or zlib).adler32(data)


def shuffle(values: np.ndarray) -> np.ndarray:
    """The byte planes of ``values`` (HDF5's shuffle filter).

    Parameters
    ----------
    values : numpy.ndarray
        Any array (flattened in C order).

    Returns
    -------
    numpy.ndarray
        C-contiguous uint8 array of shape (itemsize, size) whose row k holds byte k of every
        element, in memory order.
    """
    values = np.ascontiguousarray(values).reshape(-1)
    return np.ascontiguousarray(values.view(np.uint8).reshape(-1, values.itemsize).T)


#: the largest stored block (RFC 1951, section 3.2.4: LEN is 16 bits)
_STORED = 65535


def stream_bound(planes_shape: tuple[int, int]) -> int:
    """Bytes that the zlib stream of byte planes of this shape, (itemsize, size), stays
    under: the data and an eighth more (fixed Huffman codes spend at most 9 bits on a byte,
    and a dynamic code is no longer than the fixed one on the same data), and 512 bytes for
    every 16 KiB and every plane (block headers and code tables, sync flushes, stored blocks'
    5 bytes, the zlib header and checksum).

    Parameters
    ----------
    planes_shape : tuple of int
        (itemsize, size) of the byte planes.

    Returns
    -------
    int
        The bound [bytes].
    """
    itemsize, size = planes_shape
    raw = itemsize * size
    return raw + raw // 8 + 512 * (raw // 16384 + itemsize + 1)


def _put_stored(dest: np.ndarray, at: int, data: np.ndarray) -> int:
    """Non-final stored blocks of ``data`` written into ``dest`` from byte ``at`` (which is on
    a byte boundary of the stream); returns the end."""
    n = data.size
    full, tail = divmod(n, _STORED)
    if full:
        blocks = dest[at:at + full * (_STORED + 5)].reshape(full, _STORED + 5)
        blocks[:, :5] = np.frombuffer(b"\x00\xff\xff\x00\x00", np.uint8)  # LEN, NLEN
        blocks[:, 5:] = data[:full * _STORED].reshape(full, _STORED)
        at += full * (_STORED + 5)
    if tail:
        dest[at:at + 5] = np.frombuffer(b"\x00" + tail.to_bytes(2, "little")
                                        + (tail ^ 0xFFFF).to_bytes(2, "little"), np.uint8)
        dest[at + 5:at + 5 + tail] = data[full * _STORED:]
        at += 5 + tail
    return at


def _put(dest: np.ndarray, at: int, data: bytes) -> int:
    dest[at:at + len(data)] = np.frombuffer(data, np.uint8)
    return at + len(data)


def deflate_planes_into(planes: np.ndarray, dest: np.ndarray, at: int = 0,
                        level: int = 1) -> int:
    """Write the zlib stream of byte planes into ``dest`` from byte ``at``; returns its end.

    Each plane is deflated at ``level`` where its first :data:`PROBE` bytes deflate to less
    than :data:`KEEP` of their size, and the rest of it is stored otherwise (the probe stays
    deflated); see the module docstring. A deflated segment ends with deflate's sync flush (an
    empty stored block, which ends on a byte), so that the next one starts on a byte.

    Parameters
    ----------
    planes : numpy.ndarray
        C-contiguous uint8 array of shape (itemsize, size), from :func:`shuffle`.
    dest : numpy.ndarray
        Writable 1-D uint8 array with at least :func:`stream_bound` bytes from ``at``.
    at : int
        Where the stream starts in ``dest``.
    level : int
        Deflate level, 1 (fastest) to 9.
    """
    if not isinstance(level, int) or not 1 <= level <= 9:
        raise ValueError(f"level = {level!r} is out of range: expected 1 to 9")
    planes = np.asarray(planes)
    if planes.dtype != np.uint8 or planes.ndim != 2 or not planes.flags.c_contiguous:
        raise ValueError("planes: expected a C-contiguous 2-D uint8 array (see shuffle)")
    if dest.size - at < stream_bound(planes.shape):
        raise ValueError(f"dest: {dest.size - at} bytes from {at}, expected at least "
                         f"{stream_bound(planes.shape)} (stream_bound)")
    at = _put(dest, at, _HEADERS[level])
    for row in planes:
        head, rest = row[:PROBE], row[PROBE:]
        deflate = _raw_deflate(level)
        probe = deflate.compress(head) + deflate.flush(zlib.Z_SYNC_FLUSH)
        at = _put(dest, at, probe)
        if not rest.size:
            continue
        if len(probe) < KEEP * head.size:
            at = _put(dest, at, deflate.compress(rest) + deflate.flush(zlib.Z_SYNC_FLUSH))
        else:                                   # the plane is noise: stored as it is
            at = _put_stored(dest, at, rest)
    at = _put(dest, at, _FINAL)
    return _put(dest, at, _adler32(planes).to_bytes(4, "big"))


def deflate_planes(planes: np.ndarray, level: int = 1) -> bytes:
    """The zlib stream of byte planes (HDF5's deflate filter applied to shuffled data), as
    :func:`deflate_planes_into` writes it.

    Parameters
    ----------
    planes : numpy.ndarray
        C-contiguous uint8 array of shape (itemsize, size), from :func:`shuffle`.
    level : int
        Deflate level, 1 (fastest) to 9.

    Returns
    -------
    bytes
        The stream: ``zlib.decompress`` gives ``planes.tobytes()``.
    """
    planes = np.asarray(planes)
    dest = np.empty(stream_bound(planes.shape) if planes.ndim == 2 else 0, np.uint8)
    return dest[:deflate_planes_into(planes, dest, 0, level)].tobytes()


class ChunkEncoder:
    """Turns a block's arrays into HDF5 chunks: cast to the variable's type, padded to the
    chunk, byte-shuffled and deflated (:func:`deflate_planes_into`), one after the other in
    one buffer.

    Parameters
    ----------
    dtypes : dict
        Variable name -> the type it is stored as.
    chunk_size : int
        Elements in a chunk (an edge block is padded with zeros to it, as HDF5 stores it).
    level : int
        Deflate level, 1 (fastest) to 9.
    """

    def __init__(self, dtypes: dict, chunk_size: int, level: int = 1):
        self.dtypes = {k: np.dtype(v) for k, v in dtypes.items()}
        self.chunk_size, self.level = int(chunk_size), level

    def bound(self) -> int:
        """Bytes that one block's chunks stay under (:func:`stream_bound` of each)."""
        return sum(stream_bound((t.itemsize, self.chunk_size)) for t in self.dtypes.values())

    def __call__(self, out: dict, into=None) -> tuple[np.ndarray, dict]:
        """The chunks of the block ``out`` (name -> values).

        Parameters
        ----------
        out : dict
            Variable name -> the block's values.
        into : writable buffer, optional
            Where the chunks are written (at least :meth:`bound` bytes: shared memory, say);
            a new array otherwise.

        Returns
        -------
        (numpy.ndarray, dict)
            The bytes written (a view of ``into``) and name -> (offset, length) of each
            chunk in them.
        """
        dest = (np.empty(self.bound(), np.uint8) if into is None
                else np.frombuffer(into, np.uint8))
        at, layout = 0, {}
        for name, values in out.items():
            dtype = self.dtypes[name]
            with np.errstate(over="ignore"):        # beyond float32: inf, as numpy casts
                a = np.asarray(values, dtype=dtype).ravel()
            if a.size < self.chunk_size:            # an edge chunk is stored whole
                a = np.concatenate([a, np.zeros(self.chunk_size - a.size, dtype)])
            end = deflate_planes_into(shuffle(a), dest, at, self.level)
            layout[name] = (at, end - at)
            at = end
        return dest[:at], layout
