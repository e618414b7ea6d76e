"""Every bad input the C++ library rejects with InvalidInput raises flexarm.InvalidInput, a ValueError, with the C++
message (compared with the tool's, which prints the library's message and then the flag it came from), and
NumericalLimit is an ArithmeticError."""
import numpy as np
import pytest

import flexarm
from conftest import DEGREE, cli_error, invalid_input


def message(call):
    error = invalid_input(call)
    return str(error), error.field


def paper(**changes):
    fields = dict(length=0.7, linear_density=2.975, flexural_rigidity=2.4507, hub_inertia=1.95e-3,
                  payload_mass=0.117, payload_inertia=0.0)
    fields.update(changes)
    return flexarm.ArmParameters(**fields)


# (the Python call, its field, the tool's arguments giving the same library message)
CASES = [
    (lambda m: paper(length=-1), "length", ["modes", "--length", "-1"]),
    (lambda m: paper(linear_density=0), "linear_density", ["modes", "--linear-density", "0"]),
    (lambda m: paper(flexural_rigidity=float("inf")), "flexural_rigidity", ["modes", "--flexural-rigidity", "inf"]),
    (lambda m: paper(hub_inertia=-1e-3), "hub_inertia", ["modes", "--hub-inertia", "-1e-3"]),
    (lambda m: paper(payload_mass=-0.5), "payload_mass", ["modes", "--payload-mass", "-0.5"]),
    (lambda m: paper(payload_inertia=float("nan")), "payload_inertia", ["modes", "--payload-inertia", "nan"]),
    (lambda m: paper(rotor_inertia=-1), "rotor_inertia", ["modes", "--rotor-inertia", "-1"]),
    (lambda m: paper(joint_stiffness=0), "joint_stiffness", ["modes", "--joint-stiffness", "0"]),
    (lambda m: paper(joint_stiffness=float("nan")), "joint_stiffness", ["modes", "--joint-stiffness", "nan"]),
    (lambda m: paper(viscous_friction=-0.02), "viscous_friction", ["modes", "--viscous-friction", "-0.02"]),
    (lambda m: paper(coulomb_friction=float("inf")), "coulomb_friction", ["modes", "--coulomb-friction", "inf"]),
    (lambda m: paper(coulomb_friction=0.2, static_friction=0.1), "static_friction",
     ["modes", "--coulomb-friction", "0.2", "--static-friction", "0.1"]),
    (lambda m: m.with_friction(static_friction=0.15, stribeck_velocity=-1), "stribeck_velocity",
     ["modes", "--static-friction", "0.15", "--stribeck-velocity", "-1"]),
    (lambda m: flexarm.plan_rest_to_rest(m, 1.0, 2.0, degree=4), "degree", ["plan", "--degree", "4"]),
    (lambda m: flexarm.plan_rest_to_rest(m, 1.0, 2.0, degree=20), "degree", ["plan", "--degree", "20"]),
    (lambda m: flexarm.ModalModel.from_arm(flexarm.paper_arm(), 3, damping=[0.1, 1.0, 0.1]), "damping[2]",
     ["modes", "--damping", "0.1,1.0,0.1"]),
    (lambda m: flexarm.plan_bang_coast_bang(m, 1.0, 2.0, transition=0.3), "transition",
     ["plan", "--profile", "bang-coast-bang", "--transition", "0.3"]),
    (lambda m: flexarm.plan_bang_coast_bang(m, 1.0, 2.0, transition=0.2, coast=0.5), "coast",
     ["plan", "--profile", "bang-coast-bang", "--transition", "0.2", "--coast", "0.5"]),
]


@pytest.mark.parametrize("call,field,arguments", CASES, ids=[case[1] + "-" + "_".join(case[2][1:3]) for case in CASES])
def test_message_is_the_library_message(model, call, field, arguments):
    text, raised_field = message(lambda: call(model))
    assert raised_field == field
    tool = cli_error(*arguments)
    # "flexarm: <library message> (from --flag)" or "flexarm: <file or source>: <library message>"
    assert text in tool, (text, tool)


def test_messages_without_a_flag(model):
    # The library's own wording (include/flexarm/error.hpp, modal_model.hpp, planner.hpp).
    assert message(lambda: flexarm.plan_rest_to_rest(model, 1.0, -1.0))[0] == \
        "duration = -1 is invalid: allowed a finite value > 0 [s]"
    assert message(lambda: flexarm.plan_rest_to_rest(model, float("nan"), 1.0))[0] == \
        "final_angle = nan is invalid: allowed a finite angle [rad]"
    assert message(lambda: flexarm.plan_rest_to_rest(model, 1.0, 1.0, initial_angle=float("inf")))[0] == \
        "initial_angle = inf is invalid: allowed a finite angle [rad]"
    assert message(lambda: flexarm.plan_rest_to_rest(model, 1.0, 2.0, robust_order=4))[0] == \
        "robust_order = 4 is invalid: allowed 1, 2 or 3"  # (the tool checks --robust's range itself)
    assert message(lambda: flexarm.ModalModel(0.0, [1.0], [1.0]))[0] == \
        "total_inertia = 0 is invalid: allowed a finite value > 0"
    assert message(lambda: flexarm.ModalModel(1.0, [2.0, 1.0], [1.0, 1.0]))[0] == \
        "frequencies[2] = 1 is invalid: allowed a finite value > frequencies[1] = 2 (strictly increasing)"
    assert message(lambda: flexarm.ModalModel(1.0, [1.0, 2.0], [1.0]))[0] == \
        "input_gains has 1 values: allowed 2 (one per frequency)"
    assert message(lambda: flexarm.ModalModel(1.0, [1.0], [0.0]))[0] == \
        "input_gains[1] = 0 is invalid: allowed a finite non-zero value"
    assert message(lambda: flexarm.ModalModel(1.0, [], []))[0] == "modes = 0 is invalid: allowed at least 1 mode"
    assert message(lambda: flexarm.ModalModel(1.0, [[1.0]], [1.0]))[0] == \
        "frequencies has 2 dimensions: allowed a 1-D sequence of numbers"
    assert message(lambda: model.truncated(4))[0] == "modes = 4 is invalid: allowed 1 to 3"
    state = flexarm.ArmState(angle=0.0, deflection=[0.0, 0.0])
    assert message(lambda: flexarm.plan_state_to_state(model, state, flexarm.ArmState(), 1.0))[0] == \
        "initial.deflection has 2 values: allowed 3 (one per mode)"
    assert message(lambda: flexarm.plan_state_to_state(model, flexarm.ArmState(angle_rate=float("nan")),
                                                       flexarm.ArmState(), 1.0))[0] == \
        "initial.angle_rate = nan is invalid: allowed a finite rate [rad/s]"


def test_numerical_limit_is_an_arithmetic_error(model):
    # A very short move against the modes' periods: the pinned angle swings far beyond the move (planner.hpp).
    with pytest.raises(ArithmeticError) as raised:
        flexarm.plan_rest_to_rest(flexarm.ModalModel.from_arm(flexarm.paper_arm(), 20), 90 * DEGREE, 0.01)
    assert isinstance(raised.value, flexarm.NumericalLimit)
    assert "cannot be computed accurately" in str(raised.value) or "overflows" in str(raised.value)


def test_wrong_types_are_type_errors(model):
    with pytest.raises(TypeError):
        flexarm.plan_rest_to_rest("model", 1.0, 2.0)
    with pytest.raises(TypeError):
        flexarm.ArmParameters(1.0)
    assert np.isfinite(flexarm.plan_rest_to_rest(model, 1, 2).peak_torque)  # ints are numbers


def test_every_exception_is_a_flexarm_error_of_its_kind():
    """`except flexarm.Error` catches any refusal; each class keeps its standard family and names its kind as
    the C++ Error::kind() does."""
    kinds = {"InvalidInput": ("invalid_input", ValueError), "NumericalLimit": ("numerical_limit", ArithmeticError)}
    optional = {"SimulationError": ("simulation", "simulation_failure", RuntimeError),
                "InfeasibleLimits": ("optimization", "infeasible_limits", RuntimeError),
                "LpError": ("optimization", "lp_failure", RuntimeError),
                "IdentificationError": ("identification", "identification_failure", RuntimeError),
                "ParameterFileError": ("parameters", "invalid_input", ValueError)}
    for name, (feature, kind, family) in optional.items():
        if flexarm.features[feature]:
            kinds[name] = (kind, family)
    for name, (kind, family) in kinds.items():
        error_class = getattr(flexarm, name)
        assert issubclass(error_class, flexarm.Error) and issubclass(error_class, family), name
        assert error_class.kind == kind, name
    with pytest.raises(flexarm.Error) as caught:
        paper(length=-1)
    assert caught.value.kind == "invalid_input" and caught.value.field == "length"
