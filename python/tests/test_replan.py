"""replan(): from a measured state to the goal at rest, the C++ replan() (docs/state_to_state.md), with the C++
messages for bad input."""
import numpy as np
import pytest

import flexarm
from conftest import DEGREE


def knocked_state(plan, t):
    """The plan's own state at t, knocked on the joint rate and on every mode (as tests/core/test_replan.cpp)."""
    s = plan.sample(t)
    return flexarm.ArmState(angle=float(s["theta"]), angle_rate=float(s["theta_dot"]) + 0.2,
                            deflection=s["delta"] + np.array([1e-3, -3e-4, 5e-5]),
                            deflection_rate=s["delta_dot"] + np.array([0.04, -0.03, 0.02]))


def distance(a, b):
    return max(abs(a.angle - b.angle), abs(a.angle_rate - b.angle_rate),
               np.max(np.abs(a.deflection - b.deflection)), np.max(np.abs(a.deflection_rate - b.deflection_rate)))


def test_replan_starts_at_the_measurement_and_ends_at_rest_at_the_goal(plan):
    measured = knocked_state(plan, 1.0)
    new = flexarm.replan(plan, 1.0, measured)
    # A Plan exists only if its states and its exactly integrated torque end as asked within 1e-6 of the move; its
    # tabulated states meet both ends far closer: 1e-9 (rad, rad/s) against a move of 0.8 rad.
    assert new.duration == pytest.approx(1.0, abs=1e-15)
    assert distance(new.initial_state, measured) < 1e-9
    assert distance(new.final_state, flexarm.ArmState(angle=plan.final_state.angle,
                                                      deflection=np.zeros(3), deflection_rate=np.zeros(3))) < 1e-9
    # t = T - t_now of the new plan is the old plan's T; the torque there is zero (it ends at rest).
    assert abs(new.torque(new.duration)) < 1e-9 * new.peak_torque


def test_replan_is_the_state_to_state_transfer_of_the_cpp_library(plan, model):
    # replan() is plan_state_to_state() from the measurement to the goal at rest: the same doubles, bit for bit.
    measured = knocked_state(plan, 0.6)
    new = flexarm.replan(plan, 0.6, measured, goal=80 * DEGREE, duration=1.5)
    same = flexarm.plan_state_to_state(model, measured, flexarm.ArmState(angle=80 * DEGREE), 1.5)
    t = np.linspace(0.0, 1.5, 301)
    np.testing.assert_array_equal(new.torque(t), same.torque(t))
    assert (new.degree, new.pieces, new.peak_torque) == (same.degree, same.pieces, same.peak_torque)
    # A goal given as an ArmState at rest is the same goal.
    rest = flexarm.ArmState(angle=80 * DEGREE, deflection=np.zeros(3), deflection_rate=np.zeros(3))
    np.testing.assert_array_equal(flexarm.replan(plan, 0.6, measured, goal=rest, duration=1.5).torque(t),
                                  new.torque(t))


def test_bad_input_raises_value_error_with_the_cpp_message(plan):
    measured = knocked_state(plan, 1.0)

    def message(call):
        with pytest.raises(ValueError) as raised:
            call()
        assert isinstance(raised.value, flexarm.InvalidInput)
        return str(raised.value)

    short = flexarm.ArmState(angle=0.5, deflection=[0.0, 0.0], deflection_rate=[0.0, 0.0, 0.0])
    assert message(lambda: flexarm.replan(plan, 1.0, short)) == \
        "measured.deflection has 2 values: allowed 3 (one per mode)"
    not_finite = flexarm.ArmState(angle=0.5, angle_rate=float("nan"))
    assert message(lambda: flexarm.replan(plan, 1.0, not_finite)) == \
        "measured.angle_rate = nan is invalid: allowed a finite rate [rad/s]"
    nan_mode = flexarm.ArmState(angle=0.5, deflection=[0.0, float("inf"), 0.0])
    assert message(lambda: flexarm.replan(plan, 1.0, nan_mode)).startswith("measured.deflection[2] = inf is invalid")
    for t_now in (2.0, 2.5, -0.1, float("nan")):
        assert message(lambda: flexarm.replan(plan, t_now, measured)).startswith("t_now = ")
    moving = flexarm.ArmState(angle=1.0, angle_rate=0.1)
    assert message(lambda: flexarm.replan(plan, 1.0, measured, goal=moving)).startswith("goal.angle_rate = 0.1")
    assert message(lambda: flexarm.replan(plan, 1.0, measured, goal=float("inf"))).startswith("goal.angle = inf")
    assert message(lambda: flexarm.replan(plan, 1.0, measured, duration=0.0)).startswith("duration = 0")
