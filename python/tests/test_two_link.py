"""plan_two_link equals `flexarm plan` with the two-link file bit for bit (docs/two_link.md), and says what is wrong."""
import numpy as np
import pytest

import flexarm
from conftest import DEGREE, SOURCE_DIR, message_of, run_cli


def test_plan_two_link_equals_the_tool():
    arm = flexarm.laboratory_two_link_arm()
    plan = flexarm.plan_two_link(arm, [30 * DEGREE, -45 * DEGREE], 1.5)
    table = run_cli("plan", "--params", str(SOURCE_DIR / "data" / "two_link_arm.yaml"), "--to", "30,-45", "--time",
                    "1.5", "--rate", "200")
    sample = plan.sample(table["t"])
    for column in ("tau1", "tau2", "theta1", "theta2", "theta1_dot", "theta2_dot", "x", "y"):
        np.testing.assert_array_equal(sample[column], table[column], err_msg=column)  # the same doubles
    for i in range(2):
        np.testing.assert_array_equal(sample["delta"][:, i], table[f"delta_{i + 1}"])
    assert plan.newton_iterations >= 1
    assert plan.end_residual < 1e-10


def test_plan_two_link_from_parameters():
    forearm = flexarm.ArmParameters(0.7, 2.65, 2.4, hub_inertia=6.35e-4)
    arm = flexarm.TwoLinkArm(0.3, 0.28, forearm)
    plan = flexarm.plan_two_link(arm, (np.pi / 2, np.pi / 2), 2.0, modes=3)
    end = plan.sample([2.0])
    np.testing.assert_allclose([end["theta1"][0], end["theta2"][0]], [np.pi / 2, np.pi / 2], rtol=0, atol=1e-15)
    assert end["delta"].shape == (1, 3)


def test_bad_input_names_the_field():
    arm = flexarm.laboratory_two_link_arm()
    assert "final_angles has 3 values" in message_of(lambda: flexarm.plan_two_link(arm, [1, 2, 3], 1.0))
    assert "duration = -1" in message_of(lambda: flexarm.plan_two_link(arm, [1, 2], -1.0))
    forearm = flexarm.ArmParameters(0.7, 2.65, 2.4)
    assert "upper_arm_length = 0" in message_of(lambda: flexarm.TwoLinkArm(0.0, 0.28, forearm))


@pytest.mark.skipif(not flexarm.features["simulation"], reason="the simulation is not built")
def test_simulate_two_link_ends_at_rest():
    arm = flexarm.laboratory_two_link_arm()
    plan = flexarm.plan_two_link(arm, [np.pi / 2, np.pi / 2], 2.0)
    run = flexarm.simulate_two_link(plan, np.linspace(0, 2, 201), relative_tolerance=1e-12, absolute_tolerance=1e-14)
    peak = np.abs(run["delta"]).max()
    # CVODE on the nonlinear model, open loop: the end state at rest to 1e-6 of the move and of the peak deflection
    np.testing.assert_allclose([run["theta1"][-1], run["theta2"][-1]], [np.pi / 2, np.pi / 2], rtol=0, atol=1e-6)
    assert np.abs(run["delta"][-1]).max() < 1e-6 * peak
    assert run["delta"].shape == (201, 2)
    held = flexarm.simulate_two_link(plan, np.linspace(0, 3, 31), kp=20.0, kd=2.0, plant_modes=3)
    assert held["delta"].shape == (31, 3)
    assert "kp and kd go together" in message_of(lambda: flexarm.simulate_two_link(plan, [0.0, 1.0], kp=1.0))
