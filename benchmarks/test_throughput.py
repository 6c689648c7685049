"""Throughput benchmarks (pytest-benchmark). Run: ``pytest benchmarks --benchmark-only``.

Targets (issue #2), reported as numbers and ratios, never asserted as timings:

* fingerpad-on-texture chain: >= 5 million (tip radius, spacing, load) points per second;
* layered contact solve (Paper B Fig 8), vectorised: >= 200,000 points per second, and
  >= 50x a per-point :func:`scipy.optimize.brentq` solve of the same equation, timed here.
"""

import numpy as np
import pytest
from scipy import optimize

from tactile_friction.models import finger_on_texture
from tactile_friction.skin import skin_preset

RNG = np.random.default_rng(20261214)
N_FINGER = 1_000_000
N_LAYERED = 200_000
N_BRENTQ = 400


@pytest.fixture(scope="module")
def finger_points():
    return (RNG.uniform(1e-6, 20e-6, N_FINGER), RNG.uniform(20e-6, 300e-6, N_FINGER),
            RNG.uniform(0.2, 3.0, N_FINGER))


@pytest.fixture(scope="module")
def layered_points():
    return RNG.uniform(1e-6, 10e-3, N_LAYERED), RNG.uniform(1e-4, 2.0, N_LAYERED)


def test_finger_on_texture_chain(benchmark, finger_points, throughput):
    r, lam, f = finger_points
    res = benchmark(finger_on_texture, r, lam, f, shear_strength=2e6)
    assert res.friction_coefficient.shape == (N_FINGER,)
    rate = N_FINGER / benchmark.stats.stats.median
    benchmark.extra_info["points_per_second"] = rate
    throughput["fingerpad-on-texture chain"] = {"points_per_second": rate, "target": ">= 5e6"}


def _brentq_one(skin, radius, load):
    target = np.log(0.75 * radius * load)

    def g(u):
        return 3.0 * u + np.log(skin.effective_modulus(np.exp(u))) - target

    return np.exp(optimize.brentq(g, np.log(1e-12), np.log(10.0), xtol=1e-14))


def test_layered_contact_brentq_baseline(benchmark, layered_points, throughput):
    skin = skin_preset("forearm-dry")
    r, f = layered_points
    r, f = r[:N_BRENTQ], f[:N_BRENTQ]
    out = benchmark.pedantic(lambda: [_brentq_one(skin, ri, fi) for ri, fi in zip(r, f, strict=True)],
                             rounds=3, iterations=1)
    np.testing.assert_allclose(out, skin.contact(r, f).contact_radius, rtol=1e-9)
    rate = N_BRENTQ / benchmark.stats.stats.median
    benchmark.extra_info["points_per_second"] = rate
    throughput["layered contact, per-point brentq (baseline)"] = {"points_per_second": rate}


def test_layered_contact_vectorised(benchmark, layered_points, throughput):
    skin = skin_preset("forearm-dry")
    r, f = layered_points
    res = benchmark(skin.contact, r, f)
    assert res.contact_radius.shape == (N_LAYERED,)
    rate = N_LAYERED / benchmark.stats.stats.median
    benchmark.extra_info["points_per_second"] = rate
    info = {"points_per_second": rate, "target": ">= 2e5 and >= 50x brentq"}
    base = throughput.get("layered contact, per-point brentq (baseline)")
    if base:
        info["ratio"] = rate / base["points_per_second"]
        info["baseline"] = "the per-point brentq solve"
        benchmark.extra_info["ratio_vs_brentq"] = info["ratio"]
    throughput["layered contact, vectorised"] = info
