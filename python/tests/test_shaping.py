"""The input shapers (Singer & Seering's closed forms), the rigid bang-bang they shape, and the torque-steps plan of a
zero-order-hold controller, all in the core module (no optional library)."""
import numpy as np
import pytest

import flexarm
from conftest import message_of

OMEGA = 10 * np.pi  # half a period pi / omega = 0.1 s: ten control periods of 10 ms
PERIOD = 0.01


def test_shapers_have_their_closed_forms():
    # Undamped: ZV (1/2, 1/2) at (0, pi/omega); ZVD (1/4, 1/2, 1/4) at (0, pi/omega, 2 pi/omega);
    # EI ((1+V)/4, (1-V)/2, (1+V)/4) with V(omega) = V at the design frequency. Rounding only: 1e-15.
    zv = flexarm.make_shaper("zv", OMEGA)
    np.testing.assert_allclose(zv.amplitudes, [0.5, 0.5], rtol=1e-15)
    np.testing.assert_allclose(zv.times, [0.0, 0.1], rtol=1e-15)
    zvd = flexarm.make_shaper("zvd", OMEGA)
    np.testing.assert_allclose(zvd.amplitudes, [0.25, 0.5, 0.25], rtol=1e-15)
    assert zvd.duration == pytest.approx(0.2, rel=1e-15)
    ei = flexarm.make_shaper("ei", OMEGA, tolerance=0.1)
    np.testing.assert_allclose(ei.amplitudes, [0.275, 0.45, 0.275], rtol=1e-15)
    assert ei.residual_ratio(OMEGA) == pytest.approx(0.1, rel=1e-12)
    assert zv.residual_ratio(OMEGA) < 1e-15 and zvd.residual_ratio(OMEGA) < 1e-15
    # ZV's V(omega') = |cos(pi omega' / (2 omega))|, as an array for an array.
    omegas = np.linspace(0.5, 1.5, 11) * OMEGA
    np.testing.assert_allclose(zv.residual_ratio(omegas), np.abs(np.cos(np.pi * omegas / (2 * OMEGA))), atol=1e-15)
    assert type(zv.residual_ratio(OMEGA)) is float and zv.residual_ratio(omegas).shape == (11,)
    # Convolution: all sums of times, products of amplitudes (ZV * ZV = ZVD undamped).
    np.testing.assert_allclose(zv.convolve(zv).amplitudes, zvd.amplitudes, rtol=1e-15)
    shaper = flexarm.InputShaper([0.2, 0.0, 0.2], [1.0, 2.0, 1.0])  # sorted, merged, normalised
    np.testing.assert_array_equal(shaper.times, [0.0, 0.2])
    np.testing.assert_allclose(shaper.amplitudes, [0.5, 0.5], rtol=1e-15)


def test_shapers_per_mode(model):
    shaper = flexarm.shaper_for_modes(model, "zvd")
    assert len(shaper.times) == 3 ** 3  # three impulses a mode, times distinct for the paper's frequencies
    assert shaper.duration == pytest.approx(sum(2 * np.pi / w for w in model.frequencies), rel=1e-14)
    for omega in model.frequencies:
        assert shaper.residual_ratio(omega) < 1e-14


def test_bang_bang_and_shaped(model):
    # The rigid bang-bang: +tau for T/2, -tau for T/2, T = 2 sqrt(J theta / tau).
    J, travel, limit = model.total_inertia, np.pi / 2, 1.0
    T = flexarm.rigid_bang_bang_time(J, travel, limit)
    assert T == pytest.approx(2 * np.sqrt(J * travel / limit), rel=1e-15)
    bang = flexarm.rigid_bang_bang(J, -travel, limit)
    np.testing.assert_array_equal(bang.levels, [-1.0, 1.0])
    assert bang.torque(0.25 * T) == -1.0 and bang.torque(T) == 0.0 and bang.torque([-1.0, 0.75 * T]).tolist() == [0, 1]
    shaped = flexarm.shaped_bang_bang(model, travel, limit, "zv")
    zv = flexarm.shaper_for_modes(model, "zv")
    assert shaped.duration == pytest.approx(T + zv.duration, rel=1e-14)
    assert shaped.peak_torque <= limit * (1 + 1e-15)
    # Rest to rest for the rigid body: int tau = 0 and int (t_end - t) tau = J theta, exactly per piece.
    t, levels = shaped.times, shaped.levels
    assert np.sum(levels * np.diff(t)) == pytest.approx(0.0, abs=1e-14)
    end = t[-1]
    moment = np.sum(levels * ((end - t[:-1]) ** 2 - (end - t[1:]) ** 2) / 2)
    assert moment == pytest.approx(J * travel, rel=1e-13)
    by_hand = flexarm.rigid_bang_bang(J, travel, limit).shaped(zv)
    np.testing.assert_array_equal(by_hand.times, shaped.times)
    np.testing.assert_array_equal(by_hand.levels, shaped.levels)
    assert shaped.rms_torque == pytest.approx(np.sqrt(np.sum(levels ** 2 * np.diff(t)) / end), rel=1e-14)


def test_torque_steps_plan_of_a_shaped_bang_bang():
    # One undamped mode at omega = 10 pi rad/s, J = 1, 0.25 rad under 1 N m: the rigid bang-bang lasts 1 s and the
    # ZV-shaped one 1.1 s, every switch on the 10 ms grid. ZV leaves no residual in the mode, so the zero-order-hold
    # plan of those levels ends at rest (the Plan's own end check: within 1e-6 of the move); unshaped, it cannot.
    model = flexarm.ModalModel(1.0, [OMEGA], [1.0])
    shaped = flexarm.shaped_bang_bang(model, 0.25, 1.0, "zv")
    assert shaped.duration == pytest.approx(1.1, rel=1e-14)
    steps = round(shaped.duration / PERIOD)
    levels = shaped.torque((np.arange(steps) + 0.5) * PERIOD)
    plan = flexarm.plan_torque_steps(model, levels, PERIOD, 0.0, 0.25)
    assert plan.pieces == steps and plan.duration == pytest.approx(1.1, rel=1e-14)
    # Each level from the piece's table of the closed-form states: rounding only, a few ulp.
    np.testing.assert_allclose(plan.torque((np.arange(steps) + 0.5) * PERIOD), levels, rtol=0, atol=1e-15)
    assert abs(plan.final_state.deflection[0]) < 1e-12 and plan.final_state.angle == pytest.approx(0.25, abs=1e-12)
    same = flexarm.plan_torque_steps(model, levels, PERIOD, flexarm.ArmState(0.0), flexarm.ArmState(0.25))
    np.testing.assert_array_equal(same.torque(np.linspace(0, 1.1, 57)), plan.torque(np.linspace(0, 1.1, 57)))
    unshaped = flexarm.rigid_bang_bang(1.0, 0.25, 1.0).torque((np.arange(100) + 0.5) * PERIOD)
    with pytest.raises(flexarm.NumericalLimit):
        flexarm.plan_torque_steps(model, unshaped, PERIOD, 0.0, 0.25)


def test_messages_are_the_library_ones(model):
    # include/flexarm/input_shaping.hpp and torque_steps.hpp's wording.
    assert message_of(lambda: flexarm.make_shaper("zv", -1.0)) == \
        "frequency = -1 is invalid: allowed a finite value > 0 [rad/s]"
    assert message_of(lambda: flexarm.make_shaper("zv", 1.0, zeta=1.0)) == "damping = 1 is invalid: allowed [0, 1)"
    assert message_of(lambda: flexarm.make_shaper("ei", 1.0, tolerance=1.5)) == \
        "tolerance = 1.5 is invalid: allowed a residual fraction in (0, 1)"
    assert message_of(lambda: flexarm.make_shaper("zvdd", 1.0)) == \
        "kind = 'zvdd' is invalid: allowed 'zv', 'zvd' or 'ei'"
    assert message_of(lambda: flexarm.InputShaper([0.0], [-1.0])) == \
        "impulse amplitude = -1 is invalid: allowed a finite value > 0"
    assert message_of(lambda: flexarm.rigid_bang_bang_time(1.0, 1.0, 0.0)) == \
        "torque_limit = 0 is invalid: allowed a finite value > 0 [N m]"
    assert message_of(lambda: flexarm.PiecewiseConstantTorque([0.0, 1.0], [1.0, 2.0])).startswith("times has 2 ")
    assert message_of(lambda: flexarm.plan_torque_steps(model, [1.0], 1.0, 0.0, 1.0)).startswith(
        "period = 1 is invalid: allowed at most one period of the highest mode")
    assert message_of(lambda: flexarm.plan_torque_steps(model, [1.0, float("nan")], 0.001, 0.0, 1.0)) == \
        "levels[2] = nan is invalid: allowed a finite torque [N m]"
