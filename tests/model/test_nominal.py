"""Aircraft.nominal: the nominal operating point of the model."""

import numpy as np
import pytest

from fdc_cli.model.aircraft import Envelope, Nominal, default_nominal


def test_inputs_not_named_are_zero():
    nominal = Nominal(airspeed=40.0, inputs={"n": 2000, "deltaf": 0.1})
    np.testing.assert_array_equal(nominal.input_vector(), [0.0, 0.0, 0.0, 0.1, 2000.0, 0.0])
    assert isinstance(nominal.input("n"), float)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"airspeed": 0.0}, "must be positive"),
        ({"airspeed": 40.0, "inputs": {"thrust": 1.0}}, "unknown input names"),
    ],
)
def test_refuses_impossible_points(kwargs, message):
    with pytest.raises(ValueError, match=message):
        Nominal(**kwargs)


def test_default_takes_band_centre_and_centres_of_limits_that_exclude_zero():
    envelope = Envelope(
        airspeed_valid=(20.0, 30.0),
        input_limits={"deltae": (-0.3, 0.2), "n": (1000.0, 2000.0), "pz": (10.0, 20.0)},
    )
    nominal = default_nominal(envelope)
    assert nominal.airspeed == 25.0
    assert nominal.inputs == {"n": 1500.0, "pz": 15.0}
