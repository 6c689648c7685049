"""HDF5 chunks encoded by the package (``hdf5_chunks``): zlib streams that any inflate reads,
with the byte planes that do not deflate stored, read back by HDF5's own filters."""

import zlib

import numpy as np
import pytest

from tactile_friction.hdf5_chunks import (
    KEEP,
    PROBE,
    ChunkEncoder,
    deflate_planes,
    deflate_planes_into,
    shuffle,
    stream_bound,
)

h5py = pytest.importorskip("h5py")

RNG = np.random.default_rng(12)


def _data():
    """Arrays of the kinds a sweep writes, and edge cases of the stream's framing."""
    smooth = np.geomspace(0.05, 3.0, 200_000)                         # mu along a load axis
    return {
        "random float64": RNG.random(200_000),
        "smooth float64": smooth,
        "float32": smooth.astype(np.float32),
        "constant": np.full(50_000, 0.37),
        "nan and inf": np.where(RNG.random(40_000) < 0.3, np.nan,
                                np.where(RNG.random(40_000) < 0.1, np.inf, 1.5)),
        # a pattern repeating every 1000 points (a field of the last axis alone): deflate
        # finds it, so the planes must not be stored
        "periodic": np.tile(RNG.random(1000), 200),
        "flags int64": RNG.integers(0, 4, 100_000, dtype=np.int64) << 3,
        "valid int8": RNG.integers(0, 2, 100_000).astype(np.int8),
        "one element": np.array([2.5]),
        # planes of exactly one and two stored blocks past the probe, and one byte more
        "one stored block": RNG.random(PROBE + 65535),
        "two stored blocks": RNG.random(PROBE + 2 * 65535),
        "a byte past": RNG.random(PROBE + 65536),
        "shorter than the probe": RNG.random(PROBE - 3),
    }


@pytest.mark.parametrize("name", list(_data()))
@pytest.mark.parametrize("level", [1, 3, 6, 9])
def test_stream_inflates_to_the_shuffled_bytes(name, level):
    a = _data()[name]
    planes = shuffle(a)
    assert planes.shape == (a.itemsize, a.size)
    expected = np.ascontiguousarray(a.view(np.uint8).reshape(-1, a.itemsize).T).tobytes()
    assert planes.tobytes() == expected
    stream = deflate_planes(planes, level)
    assert zlib.decompress(stream) == expected           # the zlib wrapper and Adler-32 agree
    # never more than the data and the framing (a stored block's 5 bytes a 64 KiB, headers)
    assert len(stream) <= planes.size + 5 * (planes.size // 65535 + 1) + 64 * a.itemsize + 16
    assert (stream[0] * 256 + stream[1]) % 31 == 0 and stream[0] == 0x78   # RFC 1950 header


def test_noise_planes_are_stored_and_the_rest_deflated(monkeypatch):
    import tactile_friction.hdf5_chunks as chunks

    stored = []
    put_stored = chunks._put_stored
    monkeypatch.setattr(chunks, "_put_stored",
                        lambda dest, at, data: stored.append(data.size) or
                        put_stored(dest, at, data))
    a = RNG.random(200_000)
    planes = shuffle(a)
    stream = deflate_planes(planes)
    # the planes of random mantissa bytes do not deflate: their rest is stored, 5 bytes a block
    noise = [p for p in planes if len(zlib.compress(p[:PROBE].tobytes(), 1)) >= KEEP * PROBE]
    assert len(noise) >= 5
    assert stored == [a.size - PROBE] * len(noise)
    assert zlib.decompress(stream) == planes.tobytes()
    # the whole is no larger than zlib's own deflate of the shuffled chunk, plus the framing
    assert len(stream) <= len(zlib.compress(planes.tobytes(), 1)) * 1.001 + 64
    # a field that deflates well stays deflated: far below its size
    stored.clear()
    smooth = shuffle(np.full(200_000, 0.25))
    assert len(deflate_planes(smooth)) < 0.01 * smooth.size
    periodic = shuffle(np.tile(RNG.random(1000), 200))
    assert len(deflate_planes(periodic)) < 0.05 * periodic.size
    assert stored == []


def test_into_writes_at_the_offset_and_leaves_the_rest():
    planes = shuffle(RNG.random(30_000))
    dest = np.full(100 + stream_bound(planes.shape), 7, np.uint8)
    end = deflate_planes_into(planes, dest, 100)
    assert np.all(dest[:100] == 7)
    assert zlib.decompress(dest[100:end].tobytes()) == planes.tobytes()
    assert dest[100:end].tobytes() == deflate_planes(planes)
    with pytest.raises(ValueError, match="dest"):
        deflate_planes_into(planes, np.empty(10, np.uint8))
    with pytest.raises(ValueError, match="level"):
        deflate_planes(planes, 0)
    with pytest.raises(ValueError, match="level"):
        deflate_planes(planes, 10)
    with pytest.raises(ValueError, match="planes"):
        deflate_planes(np.zeros((2, 3), np.float64))
    with pytest.raises(ValueError, match="planes"):
        deflate_planes(planes[:, ::2])                  # not contiguous


@pytest.mark.parametrize("dtype", ["float64", "float32"])
def test_hdf5_reads_the_chunks_with_its_own_filters(tmp_path, dtype):
    """Chunks written with ``write_direct_chunk`` and read through HDF5's shuffle and deflate
    filters (an edge chunk padded, as HDF5 stores it)."""
    values = {"mu": np.linspace(0.1, 0.9, 250).reshape(10, 25) ** 1.7,
              "noise": RNG.random((10, 25)),
              "flags": RNG.integers(0, 9, (10, 25), dtype=np.int64)}
    dtypes = {"mu": dtype, "noise": dtype, "flags": "int64"}
    chunk = (4, 25)
    encoder = ChunkEncoder(dtypes, 100, level=1)
    path = tmp_path / "c.h5"
    with h5py.File(path, "w") as f:
        sets = {k: f.create_dataset(k, (10, 25), dtype=dtypes[k], chunks=chunk,
                                    compression="gzip", compression_opts=1, shuffle=True)
                for k in values}
        for row in range(0, 10, 4):
            block = {k: v[row:row + 4].ravel() for k, v in values.items()}
            buffer, layout = encoder(block)
            assert buffer.size <= encoder.bound()
            for k, (at, length) in layout.items():
                sets[k].id.write_direct_chunk((row, 0), buffer[at:at + length])
    with h5py.File(path, "r") as f:
        for k, v in values.items():
            np.testing.assert_array_equal(f[k][...], v.astype(dtypes[k]))


def test_encoder_writes_into_a_given_buffer():
    encoder = ChunkEncoder({"a": "float64", "b": "int8"}, 1000)
    block = {"a": RNG.random(1000), "b": np.ones(1000, np.int8)}
    into = bytearray(encoder.bound())
    view, layout = encoder(block, into)
    assert np.shares_memory(view, np.frombuffer(into, np.uint8))
    fresh, same = encoder(block)
    assert layout == same and view.tobytes() == fresh.tobytes()
    at, length = layout["b"]
    assert zlib.decompress(view[at:at + length].tobytes()) == np.ones(1000, np.int8).tobytes()
