"""Shared fixtures: the thesis's tables and published numbers."""

import pytest

from tactile_friction.skin import skin_preset

#: Thesis Table 2.1 (average values), SI: (thickness, reduced modulus) per layer, then muscle.
TABLE_2_1 = {
    "dry": ([25e-6, 95e-6, 1.4e-3, 0.8e-3], [500e6, 1.5e6, 0.02e6, 2e3], 0.25e6),
    "wet": ([25e-6, 95e-6, 1.4e-3, 0.8e-3], [30e6, 1.5e6, 0.02e6, 2e3], 0.25e6),
}


@pytest.fixture
def forearm_dry():
    return skin_preset("forearm-dry")


@pytest.fixture
def forearm_wet():
    return skin_preset("forearm-wet")
