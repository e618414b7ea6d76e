"""The optional parts are there exactly when their library was built (flexarm.features), and each works."""
import numpy as np
import pytest

import flexarm
from conftest import DEGREE, SOURCE_DIR

PARTS = {
    "simulation": ["simulate", "vibration_energy", "SimulationError", "pd_feedforward_law"],
    "optimization": ["minimum_peak_plan", "minimum_time_plan", "ProfileFamily", "RobustnessBand", "InfeasibleLimits",
                     "LpError", "unshaped_bang_bang_tolerance", "reported_frequency_errors",
                     "minimum_peak_piecewise_constant", "MinimumPeakResult", "MinimumTimeResult"],
    "identification": ["excite", "identify", "Excitation", "IdentifiedModel", "IdentificationError"],
    "parameters": ["load_parameters", "load_model", "ParameterFileError", "parameter_yaml"],
}


@pytest.mark.parametrize("part", sorted(PARTS))
def test_names_follow_features(part):
    for name in PARTS[part]:
        assert hasattr(flexarm, name) == flexarm.features[part], name


def needs(part):
    return pytest.mark.skipif(not flexarm.features[part], reason=f"flexarm built without {part}")


@needs("simulation")
def test_simulated_plan_ends_at_rest(model, plan):
    # The plan's torque on its own model: at T the arm is at theta_f with the modes at rest, to CVODE's tolerance
    # (rtol 1e-10: the paper's example leaves ~1e-10 of the peak deflection, docs/simulation.md).
    t = np.linspace(0, 2.5, 251)
    result = flexarm.simulate(model, plan, t)
    assert result["t"].shape == (251,) and result["delta"].shape == (251, 3)
    assert result["theta"][-1] == pytest.approx(90 * DEGREE, abs=1e-7)
    peak = np.abs(result["delta"]).max()
    assert np.abs(result["delta"][-1]).max() < 1e-6 * peak
    np.testing.assert_allclose(result["tau"][:200], plan.torque(t[:200]), rtol=0, atol=1e-15)
    assert result["saturated"].dtype == np.bool_ and not result["saturated"].any()


@needs("simulation")
def test_simulate_callable_and_errors(model, plan):
    # A constant torque on the rigid body alone: theta = tau t^2 / (2 J) exactly, integrated to CVODE's tolerance.
    rigid = flexarm.ModalModel(2.0, [1e3], [1e-9])
    result = flexarm.simulate(rigid, lambda t, state: 0.5, np.linspace(0, 1, 11))
    np.testing.assert_allclose(result["theta"], 0.5 * np.linspace(0, 1, 11) ** 2 / (2 * 2.0), rtol=1e-8, atol=1e-12)

    def failing(t, state):
        raise KeyError("from the law")

    with pytest.raises(KeyError):
        flexarm.simulate(model, failing, [0.0, 1.0])
    with pytest.raises(flexarm.SimulationError):
        flexarm.simulate(model, lambda t, s: float("nan"), [0.0, 1.0])
    with pytest.raises(ValueError, match="give both or neither"):
        flexarm.simulate(model, plan, [0.0, 1.0], kp=1.0)
    with pytest.raises(ValueError):
        flexarm.simulate(model, plan, [1.0, 0.0])
    closed = flexarm.simulate(model, plan, np.linspace(0, 3, 31), kp=10.0, kd=1.0)
    assert closed["theta"][-1] == pytest.approx(90 * DEGREE, abs=1e-6)


@needs("simulation")
def test_pd_feedforward_law_is_eq_15(model, plan):
    # eq. (15) by hand: tau_d + kp (theta_c,d - theta_c) + kd (theta_c,d' - theta_c'), with eq. (4)'s
    # theta_c = theta + sum phi_i'(0) delta_i on the plant's gains; rounding only (1e-12 of the terms).
    plant = flexarm.ModalModel.from_arm(flexarm.paper_arm(), 4)
    law = flexarm.pd_feedforward_law(plan, plant, kp=10.0, kd=1.0)
    state = flexarm.ArmState(angle=0.3, angle_rate=0.1, deflection=[1e-3, -2e-4, 0, 1e-5],
                             deflection_rate=[0.01, 0, 0, 0])
    desired = plan.sample(0.7)
    g = plant.input_gains
    by_hand = desired["tau"] + 10.0 * (desired["theta_c"] - (0.3 + g @ state.deflection)) + \
        1.0 * (desired["theta_c_dot"] - (0.1 + g @ state.deflection_rate))
    assert law(0.7, state) == pytest.approx(by_hand, rel=1e-12, abs=1e-12)
    with pytest.raises(ValueError, match="kp = 0 is invalid"):
        flexarm.pd_feedforward_law(plan, plant, 0.0, 1.0)
    with pytest.raises(ValueError, match="state deflection has 0 values"):
        law(0.7, flexarm.ArmState())


@needs("optimization")
def test_minimum_peak_beats_the_polynomial(model, plan):
    result = flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family=flexarm.ProfileFamily(intervals=16))
    # The LP's optimum over a family that contains smooth profiles: no higher than the paper's polynomial, no lower
    # than the rigid bang-bang floor 4 J theta / T^2.
    assert result.rigid_floor <= result.lp_bound <= result.peak < plan.peak_torque
    assert result.plan.peak_torque == result.peak
    with pytest.raises(flexarm.InfeasibleLimits) as raised:
        flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family=flexarm.ProfileFamily(intervals=16),
                                  torque_limit=0.1)
    assert isinstance(raised.value, RuntimeError)


@needs("identification")
def test_excitation(model):
    excitation = flexarm.excite(low_hz=1, high_hz=50, duration=8, periods=4, model=model)
    assert excitation.torque.shape == excitation.times.shape == (8000,)
    assert np.abs(excitation.torque).max() == pytest.approx(1.0, rel=1e-12)  # scaled to the limit
    assert excitation.excursion["end_angle"] == pytest.approx(0.0, abs=1e-9)  # no drift (excitation.hpp)
    with pytest.raises(ValueError):
        flexarm.excite(low_hz=-1)
    with pytest.raises(ValueError, match="estimate"):
        flexarm.identify(excitation.times, excitation.torque, excitation.torque, estimate="fourier")


@needs("parameters")
def test_parameter_files(tmp_path):
    arm = flexarm.load_parameters(str(SOURCE_DIR / "data" / "paper_arm.yaml"))
    reference = flexarm.paper_arm()
    for field in ("length", "linear_density", "flexural_rigidity", "hub_inertia", "payload_mass", "payload_inertia"):
        assert getattr(arm, field) == getattr(reference, field)
    model = flexarm.load_model(str(SOURCE_DIR / "data" / "paper_arm.yaml"), modes=4)
    np.testing.assert_array_equal(model.frequencies, flexarm.ModalModel.from_arm(reference, 4).frequencies)
    bad = tmp_path / "arm.yaml"
    bad.write_text("length: 0.7\nlinear_density: -2\nflexural_rigidity: 2\n")
    with pytest.raises(flexarm.ParameterFileError, match=r"arm.yaml:2: linear_density = -2 is invalid"):
        flexarm.load_parameters(str(bad))
    identified = tmp_path / "identified.yaml"
    identified.write_text("total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [1.5, 1.2]\n")
    assert flexarm.load_model(str(identified)).frequencies[1] == pytest.approx(2 * np.pi * 12, rel=1e-15)
    with pytest.raises(ValueError, match="identified"):
        flexarm.load_parameters(str(identified))
    with pytest.raises(ValueError):
        flexarm.load_parameters(str(tmp_path / "missing.yaml"))
    written = tmp_path / "written.yaml"  # the writer's text reads back as the same values
    written.write_text(flexarm.parameter_yaml(reference))
    assert flexarm.load_parameters(str(written)).flexural_rigidity == reference.flexural_rigidity
    written.write_text(flexarm.parameter_yaml(model))
    # Hz in the file: omega -> f -> omega loses at most a rounding or two.
    np.testing.assert_allclose(flexarm.load_model(str(written)).frequencies, model.frequencies, rtol=1e-15, atol=0)
    np.testing.assert_array_equal(flexarm.load_model(str(written)).input_gains, model.input_gains)


@needs("parameters")
def test_friction_keys(tmp_path):
    # The four keys of docs/friction.md, read into the arm and into an identified model, and written back.
    keys = "viscous_friction: 0.02\ncoulomb_friction: 0.1\nstatic_friction: 0.15\nstribeck_velocity: 0.05\n"
    physical = tmp_path / "arm.yaml"
    physical.write_text((SOURCE_DIR / "data" / "paper_arm.yaml").read_text() + keys)
    arm = flexarm.load_parameters(str(physical))
    assert (arm.viscous_friction, arm.coulomb_friction, arm.static_friction, arm.stribeck_velocity) == \
        (0.02, 0.1, 0.15, 0.05)
    assert flexarm.load_model(str(physical)).static_friction == 0.15  # the arm's friction is its model's
    identified = tmp_path / "identified.yaml"
    identified.write_text("total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [1.5, 1.2]\n" + keys)
    model = flexarm.load_model(str(identified))
    assert (model.viscous_friction, model.coulomb_friction, model.static_friction, model.stribeck_velocity) == \
        (0.02, 0.1, 0.15, 0.05)
    for source in (arm, model):
        written = tmp_path / "written.yaml"
        written.write_text(flexarm.parameter_yaml(source))
        back = flexarm.load_model(str(written))
        assert (back.viscous_friction, back.coulomb_friction, back.static_friction, back.stribeck_velocity) == \
            (0.02, 0.1, 0.15, 0.05)
    # No friction: none of the keys is written, as before they existed.
    assert "friction" not in flexarm.parameter_yaml(flexarm.paper_arm())
    model = flexarm.ModalModel(0.4, [4.0, 12.0], [1.5, 1.2], coulomb_friction=0.1)
    assert model.static_friction == 0.1  # F_s defaults to F_c
    assert model.truncated(1).coulomb_friction == 0.1
    with pytest.raises(flexarm.ParameterFileError, match=r"identified.yaml:5: coulomb_friction = -1 is invalid"):
        identified.write_text("total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [1.5, 1.2]\n"
                              "viscous_friction: 0\ncoulomb_friction: -1\n")
        flexarm.load_model(str(identified))
