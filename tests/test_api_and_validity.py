import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.units import ureg
from tactile_friction.validity import INVALID_MASK, LIMITS, describe, is_valid

from .reference import JSON_KEYS


def test_predict_accepts_si_text_and_pint():
    a = tf.predict(5e-6, 50e-6, 1.0, shear_strength=2e6)
    b = tf.predict("5 um", "0.05 mm", "1 N", shear_strength="2 MPa")
    q = ureg().Quantity
    c = tf.predict(q(5, "um"), q(50, "um"), q(1000, "mN"), shear_strength=q(2, "MPa"))
    assert a.friction_coefficient == pytest.approx(b.friction_coefficient)
    assert a.friction_coefficient == pytest.approx(c.friction_coefficient)


def test_predict_defaults_and_provenance():
    res = tf.predict(texture="R5-L50")
    assert "calibration" in res.inputs and "Ch 4.2" in res.inputs["calibration"]
    assert JSON_KEYS <= set(res.to_dict())
    assert res.inputs["tip_radius"] == 5e-6 and res.inputs["spacing"] == 50e-6
    over = tf.predict(texture="R5-L50", tip_radius="10 um")
    assert over.inputs["tip_radius"] == pytest.approx(10e-6)


def test_predict_broadcasts_arrays():
    r = np.array([2e-6, 5e-6, 10e-6])[:, None]
    lam = np.array([20e-6, 50e-6, 100e-6, 150e-6])
    res = tf.predict(r, lam, [[[1.0]], [[2.0]]], shear_strength=2e6)
    assert res.friction_coefficient.shape == (2, 3, 4)
    assert np.asarray(res.valid).shape == (2, 3, 4)
    assert len(res.warnings) == 24


def test_skin_conditions_set_work_of_adhesion():
    mus = [float(tf.predict(texture="R5-L20", skin=s).friction_coefficient)
           for s in ("cleaned", "normal", "hydrated")]
    assert mus[0] < mus[1] < mus[2]
    res = tf.predict(texture="R5-L20", skin="hydrated", work_of_adhesion="5 mN/m")
    assert res.inputs["work_of_adhesion"] == pytest.approx(0.005)


@pytest.mark.parametrize("kwargs, fragment", [
    ({"tip_radius": "5", "spacing": "50 um"}, "tip_radius = '5' has no unit"),
    ({"tip_radius": "5 N", "spacing": "50 um"}, "wrong dimension"),
    ({"tip_radius": float("nan"), "spacing": 50e-6}, "tip_radius = nan"),
    ({"tip_radius": 5e-6, "spacing": 50e-6, "normal_load": 0.0}, "normal_load = 0"),
    ({"texture": "R1-L1"}, "texture = 'R1-L1' is unknown"),
    ({"texture": "R5-L20", "finger": "thumb"}, "finger = 'thumb' is unknown"),
    ({"texture": "R5-L20", "shear_law": "pressure", "viscosity": 1.0},
         "unexpected keyword argument .viscosity.: not a parameter of shear_law .pressure."),
    ({"texture": "R5-L20", "loss_fraction": 2.0}, "loss_fraction = 2"),
])
def test_predict_errors(kwargs, fragment):
    with pytest.raises(tf.InputError, match=fragment):
        tf.predict(**kwargs)


def test_validity_registry():
    bits = [lim.bit for lim in LIMITS.values()]
    assert len(set(bits)) == len(bits) and all(b & (b - 1) == 0 for b in bits)
    assert all(lim.source for lim in LIMITS.values())
    caution = LIMITS["hertz_accuracy"].bit
    assert is_valid(caution) and not (caution & INVALID_MASK)
    both = LIMITS["contact_ratio"].bit | caution
    assert not is_valid(both)
    assert describe(both)[0].startswith("invalid") and describe(both)[1].startswith("caution")


def test_units_of_result_fields():
    units = tf.predict(texture="R5-L20").units()
    assert units["real_contact_area"] == "m^2" and units["adhesion_force"] == "N"
    assert units["friction_coefficient"] == "1"
