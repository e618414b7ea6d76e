"""The plans equal the C++ ones bit for bit: every column of `flexarm plan`'s CSV, which prints each double in the
shortest form that reads back to the same value, so float() recovers the tool's exact doubles."""
import numpy as np
import pytest

import flexarm
from conftest import DEGREE, run_cli

RATE = 500


def times(duration):
    # the tool's grid (flexarm::sample_times): t_k = k / rate before T, then T
    grid = np.arange(int(np.ceil(duration * RATE - 1e-9)), dtype=np.float64) / RATE
    return np.append(grid, duration)


def assert_same(evaluated, printed, name):
    """The same doubles between the ends; the tool's end rows are the move's own states, which the evaluator gives
    to its rounding (a few 1e-16 here; 1e-12 bounds it with room)."""
    np.testing.assert_array_equal(evaluated[1:-1], printed[1:-1], err_msg=name)
    np.testing.assert_allclose(evaluated[[0, -1]], printed[[0, -1]], rtol=0, atol=1e-12, err_msg=name)


def assert_same_as_cli(plan, table):
    n = plan.model.modes
    sample = plan.sample(times(plan.duration))
    for column in ("t", "tau", "y", "theta", "theta_dot", "theta_c", "theta_c_dot", "y_tip"):
        assert_same(sample[column], table[column], column)
    for i in range(n):
        assert_same(sample["delta"][:, i], table[f"delta_{i + 1}"], f"delta_{i + 1}")
        assert_same(sample["delta_dot"][:, i], table[f"delta_dot_{i + 1}"], f"delta_dot_{i + 1}")
    assert_same(plan.torque(sample["t"]), table["tau"], "tau")


def test_elastic_joint_equals_the_tool():
    # docs/elastic_joint.md's arm: the keyword arguments give the tool's model and plan, the hub gains apart.
    arm = flexarm.ArmParameters(0.7, 4.0, 0.6, rotor_inertia=1.0, joint_stiffness=100.0)
    assert (arm.rotor_inertia, arm.joint_stiffness) == (1.0, 100.0)
    model = flexarm.ModalModel.from_arm(arm, 3)
    assert model.total_inertia == arm.total_inertia()
    assert np.all(model.input_gains > 0) and model.hub_gains[1] < 0  # psi_R > 0; above sqrt(k/I_R) the hub lags
    plan = flexarm.plan_rest_to_rest(model, 90 * DEGREE, 1.0)
    table = run_cli("plan", "--length", "0.7", "--linear-density", "4", "--flexural-rigidity", "0.6", "--hub-inertia",
                    "0", "--payload-mass", "0", "--rotor-inertia", "1", "--joint-stiffness", "100", "--time", "1",
                    "--rate", str(RATE))
    assert_same_as_cli(plan, table)
    sample = plan.sample(times(plan.duration))
    for column in ("theta_m", "theta_m_dot"):  # the tool prints the motor angle behind an elastic joint
        assert_same(sample[column], table[column], column)
    # The control reference's own rows (Plan::control_reference) against the full sample: two Clenshaw sums of the
    # same coefficients, a few 1e-16 apart (1e-12 bounds it); the motor leads the hub (the spring's twist).
    reference = plan.control_reference(sample["t"])
    for key in ("tau", "theta_c", "theta_c_dot", "theta_m", "theta_m_dot"):
        np.testing.assert_allclose(reference[key], sample[key], rtol=0, atol=1e-12, err_msg=key)
    assert np.max(np.abs(reference["theta_m"] - reference["theta_c"])) > 0.05
    scalar = plan.control_reference(0.5)
    assert isinstance(scalar["theta_m"], float) and scalar["theta_m"] == reference["theta_m"][RATE // 2]


def test_rigid_joint_motor_angle_is_the_hub_angle(plan):
    # With a rigid joint theta_m is theta_c: the same row combination (input gains = hub gains), bit for bit.
    sample = plan.sample(times(plan.duration))
    np.testing.assert_array_equal(sample["theta_m"], sample["theta_c"])
    np.testing.assert_array_equal(sample["theta_m_dot"], sample["theta_c_dot"])
    reference = plan.control_reference(sample["t"])
    np.testing.assert_array_equal(reference["theta_m"], reference["theta_c"])


@pytest.mark.parametrize("modes,robust,duration", [(3, 1, 2.0), (3, 2, 2.5), (5, 1, 1.5), (1, 3, 1.0)])
def test_rest_to_rest_equals_the_tool(modes, robust, duration):
    model = flexarm.ModalModel.from_arm(flexarm.paper_arm(), modes)
    plan = flexarm.plan_rest_to_rest(model, 90 * DEGREE, duration, initial_angle=-10 * DEGREE, robust_order=robust)
    table = run_cli("plan", "--modes", str(modes), "--robust", str(robust), "--time", repr(duration), "--from", "-10",
                    "--rate", str(RATE))
    assert_same_as_cli(plan, table)


def test_bang_coast_bang_equals_the_tool(model):
    plan = flexarm.plan_bang_coast_bang(model, 45 * DEGREE, 2.0, transition=0.15, coast=0.2)
    assert plan.pieces > 1  # several pieces: the evaluator's piece search is exercised
    table = run_cli("plan", "--profile", "bang-coast-bang", "--transition", "0.15", "--coast", "0.2", "--to", "45",
                    "--rate", str(RATE))
    assert_same_as_cli(plan, table)


def test_state_to_state_equals_the_tool(model):
    initial = flexarm.ArmState(angle=0.0, angle_rate=10 * DEGREE, deflection=[1e-3, 0, 0])
    final = flexarm.ArmState(angle=30 * DEGREE)
    plan = flexarm.plan_state_to_state(model, initial, final, 1.0)
    table = run_cli("plan", "--to", "30", "--time", "1", "--from-rate", "10", "--from-deflection", "1e-3,0,0",
                    "--rate", str(RATE))
    assert_same_as_cli(plan, table)


def test_plan_properties(plan, model):
    # The paper's plan (Sect. IV): degree 19, T = 2 s; its peak torque as the README's example prints it (2.78...).
    assert (plan.duration, plan.degree, plan.pieces, plan.robust_order) == (2.0, 19, 1, 1)
    assert 2.78 < plan.peak_torque < 2.79
    assert flexarm.default_degree(3) == 19 and flexarm.minimum_degree(3) == 15
    np.testing.assert_array_equal(plan.breakpoints, [0.0, 2.0])
    assert plan.initial_state.angle == pytest.approx(0.0, abs=1e-12)  # the end check's own tolerance is 1e-6 rad
    assert plan.final_state.angle == pytest.approx(90 * DEGREE, abs=1e-6)
    np.testing.assert_array_equal(plan.model.frequencies, model.frequencies)


def test_torque_scalar_and_array_agree(plan):
    t = np.linspace(-0.5, 2.5, 3001)
    array = plan.torque(t)
    scalars = np.array([plan.torque(float(x)) for x in t])
    np.testing.assert_array_equal(array, scalars)  # the block evaluator is Plan::torque()'s arithmetic exactly
    assert np.all(array[t < 0] == 0) and np.all(array[t > 2] == 0)
    assert plan.torque(float("nan")) == 0.0 and plan.torque(float("inf")) == 0.0


def test_model_round_trip():
    # A model built from its own arrays is the same model: equal frequencies, gains and plans.
    source = flexarm.ModalModel.from_arm(flexarm.paper_arm(), 3, damping=[0.01, 0.02, 0.0])
    copy = flexarm.ModalModel(source.total_inertia, source.frequencies, source.input_gains, source.tip_gains,
                              source.damping)
    assert copy.is_damped and copy.modes == 3
    t = np.linspace(0, 2, 101)
    a = flexarm.plan_rest_to_rest(source, 1.0, 2.0).sample(t)
    b = flexarm.plan_rest_to_rest(copy, 1.0, 2.0).sample(t)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])
    assert flexarm.ModalModel(1.0, [10.0], [1.0]).tip_gains is None
    assert np.isnan(flexarm.plan_rest_to_rest(flexarm.ModalModel(1.0, [10.0], [1.0]), 1.0, 2.0).sample(1.0)["y_tip"])
