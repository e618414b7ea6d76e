"""compare_methods() is `flexarm compare`: the same rows bit for bit, the model's own bounds, the library's messages."""
import json
import os
import subprocess

import numpy as np
import pytest

import flexarm
from conftest import DEGREE, message_of

pytestmark = pytest.mark.skipif(not flexarm.features["optimization"], reason="flexarm built without optimization")

METHODS = ["polynomial", "zvd", "minimum-time"]


def compare_json(*arguments):
    tool = os.environ.get("FLEXARM_CLI")
    if not tool or not os.path.exists(tool):
        pytest.skip("the flexarm tool is not built (FLEXARM_CLI)")
    done = subprocess.run([tool, "compare", *arguments, "--format", "json"], check=True, capture_output=True,
                          text=True)
    return json.loads(done.stdout)["comparison"]  # doubles in the shortest form that reads back exactly


@pytest.fixture(scope="module")
def under_torque_limit(model):
    return flexarm.compare_methods(model, 90 * DEGREE, torque_limit=1.0, methods=METHODS, family="steps",
                                   control_rate=200)


def test_rows_equal_the_tool(under_torque_limit):
    tool = compare_json("--methods", ",".join(METHODS), "--family", "steps", "--rate", "200", "--torque-limit", "1")
    np.testing.assert_array_equal(under_torque_limit.curve_errors, tool["curve_errors"])
    np.testing.assert_array_equal(under_torque_limit.frequency_errors, tool["frequency_errors"])
    assert [row.key for row in under_torque_limit.methods] == METHODS
    for row, expected in zip(under_torque_limit.methods, tool["methods"]):
        assert row.key == expected["method"] and row.label == expected["label"]
        assert row.duration == expected["duration"] and row.peak == expected["peak_torque"], row.key
        assert row.rms == expected["rms_torque"] and row.residual == expected["residual_percent"], row.key
        assert row.lp_solves == expected["lp_solves"], row.key
        np.testing.assert_array_equal(row.residual_at, list(expected["residual_percent_at_error"].values()))
        np.testing.assert_array_equal(row.curve, expected["curve_percent"], err_msg=row.key)


def test_the_rows_obey_the_model(model, under_torque_limit):
    comparison = under_torque_limit
    assert comparison.given_torque and comparison.torque_limit == 1.0
    assert comparison.travel == pytest.approx(np.pi / 2, rel=1e-15)
    # The rigid bang-bang time 2 sqrt(J |dtheta| / tau_max) is every method's lower bound under |tau| <= 1 N m.
    assert comparison.rigid_time == pytest.approx(2 * np.sqrt(model.total_inertia * np.pi / 2), rel=1e-14)
    for row in comparison.methods:
        assert row.duration >= comparison.rigid_time and row.peak <= 1.0 * (1 + 1e-9), row.key
        # floor_ratio is peak / (4 J |dtheta| / T^2) by definition.
        floor = 4 * model.total_inertia * (np.pi / 2) / row.duration ** 2
        assert row.floor_ratio == pytest.approx(row.peak / floor, rel=1e-12), row.key
        assert row.residual_at.shape == (3,) and row.curve.shape == comparison.curve_errors.shape
    # The steps minimum time is the fastest of the three; the paper's degree-19 polynomial the slowest.
    polynomial, zvd, fastest = comparison.methods
    assert fastest.duration < zvd.duration < polynomial.duration and fastest.lp_solves > 0
    # Each plan ends at rest on the nominal plant: its residual there is rounding (measured ~1e-12 %).
    assert max(row.residual for row in comparison.methods) < 1e-8


def test_peaks_at_one_duration(model):
    comparison = flexarm.compare_methods(model, 90 * DEGREE, duration=2.0, methods=["polynomial", "minimum-peak"],
                                         family="steps", control_rate=200, frequency_errors=[0.1])
    assert not comparison.given_torque and comparison.duration == 2.0
    polynomial, lowest = comparison.methods
    assert polynomial.peak == pytest.approx(flexarm.plan_rest_to_rest(model, 90 * DEGREE, 2.0).peak_torque,
                                            rel=1e-12)
    rigid_floor = 4 * model.total_inertia * (np.pi / 2) / 2.0 ** 2
    assert rigid_floor <= lowest.peak < polynomial.peak
    assert comparison.frequency_errors.tolist() == [0.1]


def test_bad_options_name_the_field(model):
    assert message_of(lambda: flexarm.compare_methods(model, 1.0, methods=["nope"])).startswith("method")
    assert "family = 'bang' is invalid" in message_of(lambda: flexarm.compare_methods(model, 1.0, family="bang"))
    both = message_of(lambda: flexarm.compare_methods(model, 1.0, torque_limit=1.0, duration=2.0))
    assert "torque_limit" in both or "duration" in both
