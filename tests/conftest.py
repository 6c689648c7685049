"""Shared fixtures. The thesis's tables and published numbers are in ``tests/reference.py``."""

import pytest

from tactile_friction.skin import skin_preset


@pytest.fixture
def forearm_dry():
    return skin_preset("forearm-dry")


@pytest.fixture
def forearm_wet():
    return skin_preset("forearm-wet")
