"""The optimal profiles as `flexarm plan --profile min-peak|min-time` gives them: the same torque column and the same
residual report bit for bit, the Plan's view on the results, and the library's messages for bad input."""
import json
import os
import re
import subprocess

import numpy as np
import pytest

import flexarm
from conftest import DEGREE, SOURCE_DIR, cli_error, message_of, run_cli

pytestmark = pytest.mark.skipif(not flexarm.features["optimization"], reason="flexarm built without optimization")

RATE = 500  # the control rate, and the tool's sample rate t_k = k / rate (src/cli/plan_sampling.cpp)


@pytest.fixture(scope="module")
def steps_plan(model):
    return flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family="steps", control_rate=RATE)


def cli_json(*arguments):
    tool = os.environ.get("FLEXARM_CLI")
    if not tool or not os.path.exists(tool):
        pytest.skip("the flexarm tool is not built (FLEXARM_CLI)")
    done = subprocess.run([tool, *arguments, "--format", "json"], check=True, capture_output=True, text=True)
    return json.loads(done.stdout)  # nlohmann::json prints each double in the shortest form that reads back exactly


def test_min_peak_steps_equals_the_tool(steps_plan):
    # --modes 3: the fixture's model (the tool plans the modes up to a tenth of the rate by default: 4 at 500 Hz).
    arguments = ["plan", "--profile", "min-peak", "--family", "steps", "--time", "2", "--rate", str(RATE), "--modes", "3"]
    table = run_cli(*arguments)
    t = np.arange(round(2.0 * RATE) + 1, dtype=np.float64) / RATE
    np.testing.assert_array_equal(t, table["t"])
    np.testing.assert_array_equal(steps_plan.torque(t), table["tau"])  # exact: the same doubles
    sample = steps_plan.sample(t)
    for column in ("tau", "theta", "theta_c", "y_tip"):
        np.testing.assert_array_equal(sample[column], table[column], err_msg=column)
    report = cli_json(*arguments)["plan"]["optimal"]
    assert report["family"] == "steps" and report["lp_solves"] == steps_plan.lp_solves
    assert report["reference_torque"] == steps_plan.reference_torque
    assert report["rigid_floor"] == steps_plan.rigid_floor
    assert {row["frequency_error"]: row["percent"] for row in report["residuals"]} == steps_plan.residuals


def test_min_peak_steps_is_a_plan(steps_plan, model):
    # One level per control period, held: T = 2 s at 500 Hz is 1000 pieces, each of constant torque.
    assert steps_plan.duration == 2.0 and steps_plan.pieces == 1000 and steps_plan.grid_points == 1000
    np.testing.assert_array_equal(steps_plan.breakpoints, steps_plan.plan.breakpoints)
    levels = steps_plan.torque((np.arange(1000) + 0.5) / RATE)
    # Constant over each period, to the rounding of the piece's table (a few ulp of the peak).
    quarter = steps_plan.torque((np.arange(1000) + 0.25) / RATE)
    np.testing.assert_allclose(quarter, levels, rtol=0, atol=1e-15)
    assert steps_plan.peak_torque == steps_plan.peak == steps_plan.plan.peak_torque
    assert steps_plan.peak == pytest.approx(np.abs(levels).max(), rel=1e-15)  # the tables' rounding
    # No lower than the rigid floor 4 J theta / T^2, and below the paper's 19th-degree polynomial.
    assert steps_plan.rigid_floor <= steps_plan.peak < flexarm.plan_rest_to_rest(model, 90 * DEGREE, 2.0).peak_torque
    assert list(steps_plan.residuals) == list(flexarm.reported_frequency_errors())
    # The same levels replayed as a torque-steps plan give the same plan: equal torque at every sample.
    # (levels read back from the tables: equal to a few ulp.)
    replayed = flexarm.plan_torque_steps(model, levels, 1.0 / RATE, 0.0, 90 * DEGREE)
    t = np.linspace(0, 2, 777)
    np.testing.assert_allclose(replayed.torque(t), steps_plan.torque(t), rtol=0, atol=1e-15)
    # The plan's end state is at rest at theta_f to the end check's 1e-6 of the move (planner.hpp).
    assert steps_plan.plan.final_state.angle == pytest.approx(90 * DEGREE, abs=1e-6 * 90 * DEGREE)


def test_min_time_steps_equals_the_tool(model):
    result = flexarm.minimum_time_plan(model, 90 * DEGREE, 1.0, family="steps", control_rate=200)
    arguments = ["plan", "--profile", "min-time", "--family", "steps", "--torque-limit", "1", "--rate", "200"]
    table = run_cli(*arguments)
    np.testing.assert_array_equal(result.torque(table["t"]), table["tau"])
    assert result.duration == result.plan.duration == table["t"][-1]
    # The steps search is exact: one period fewer than the optimum cannot meet the limit.
    assert result.duration - result.shortest_infeasible == pytest.approx(1 / 200, rel=1e-12)
    assert result.peak_torque <= 1.0 and result.rigid_time <= result.duration
    report = cli_json(*arguments)["plan"]["optimal"]
    assert {row["frequency_error"]: row["percent"] for row in report["residuals"]} == result.residuals


def test_robust_band_and_tolerance_as_the_tool(model):
    # --band 0.15 --tolerance 0.05: residual <= 5 % of the unshaped envelope for every error in +-15 %, so at the
    # reported +-5 % and +-10 % too (the +-20 % ones lie outside the band).
    result = flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family="steps", control_rate=100, band=0.15,
                                       tolerance=0.05)
    for error, percent in result.residuals.items():
        if abs(error) <= 0.15:
            assert percent <= 5.0 * (1 + 1e-6), (error, percent)
    table = run_cli("plan", "--profile", "min-peak", "--family", "steps", "--time", "2", "--rate", "100", "--band",
                    "0.15", "--tolerance", "0.05")
    np.testing.assert_array_equal(result.torque(table["t"]), table["tau"])
    explicit = flexarm.RobustnessBand(band=0.15, fraction=0.05)
    same = flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family="steps", control_rate=100, robustness=explicit)
    np.testing.assert_array_equal(same.torque(table["t"]), table["tau"])


def test_smooth_family_by_name_or_spline(model):
    spline = flexarm.ProfileFamily(intervals=16)
    by_spline = flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family=spline)
    assert by_spline.pieces == 16 and by_spline.degree == 2 * 3 + 4  # the spline y_d's default degree 2 n_e + 4
    # |tau_d'| <= 5 N m/s on the LP's grid (12 points an interval): between them the rate may exceed it a little,
    # measured 0.5 %; allowed 1 %.
    t = np.linspace(0, 2, 401)
    limited = flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family=spline, rate_limit=5.0)
    assert np.abs(np.diff(limited.torque(t))).max() <= 5.0 * (t[1] - t[0]) * (1 + 1e-2)
    assert limited.peak > by_spline.peak  # the unlimited optimum's rate is higher: the limit binds


def test_simulate_takes_a_result(model, steps_plan):
    if not flexarm.features["simulation"]:
        pytest.skip("flexarm built without simulation")
    t = np.linspace(0, 2, 21)
    a = flexarm.simulate(model, steps_plan, t)
    b = flexarm.simulate(model, steps_plan.plan, t)
    np.testing.assert_array_equal(a["theta"], b["theta"])


def test_messages_are_the_library_ones(model):
    # The tool prints the library's message and the flag it came from.
    low = message_of(lambda: flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family="steps", control_rate=50))
    assert low.startswith("control_rate = 50 is invalid: allowed at least 91.49")
    assert low in cli_error("plan", "--profile", "min-peak", "--time", "2", "--rate", "50")
    odd = message_of(lambda: flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0011, family="steps",
                                                            control_rate=RATE))
    assert odd == "duration = 2.0011 is invalid: allowed a whole number of control periods at 500 Hz " \
                  "(nearest 2 s or 2.002 s)"
    assert odd in cli_error("plan", "--profile", "min-peak", "--time", "2.0011", "--rate", str(RATE))
    assert message_of(lambda: flexarm.minimum_time_plan(model, 90 * DEGREE, -1.0)).startswith(
        "torque_limit = -1 is invalid")
    assert message_of(lambda: flexarm.minimum_peak_plan(model, 1.0, 2.0, family="bang")) == \
        "family = 'bang' is invalid: allowed 'smooth', 'steps' or a ProfileFamily"
    assert "give both or neither" in message_of(lambda: flexarm.minimum_peak_plan(model, 1.0, 2.0, band=0.1))
    assert message_of(lambda: flexarm.minimum_peak_plan(model, 1.0, 2.0, band=0.6, tolerance=0.05)) == \
        "robustness.band = 0.6 is invalid: allowed a relative frequency error in (0, 0.5]"
    assert message_of(lambda: flexarm.minimum_peak_plan(model, 1.0, 2.0, band=0.1, tolerance=0.0)) == \
        "robustness.fraction = 0 is invalid: allowed a fraction of the unshaped bang-bang's residual in (0, 1)"


def test_piecewise_constant_bound(model, steps_plan):
    # The LP over 1000 equal steps is the steps family's problem at 500 Hz: the same optimum peak (LP tolerance).
    bound = flexarm.minimum_peak_piecewise_constant(model, 90 * DEGREE, 2.0, steps=1000)
    assert bound.levels.shape == (1000,) and bound.duration == pytest.approx(2.0, rel=1e-15)
    assert bound.peak_torque == pytest.approx(steps_plan.peak, rel=1e-6)


def test_the_docs_example_runs(capsys):
    page = (SOURCE_DIR / "docs" / "python.md").read_text()
    block = re.search(r"### Optimal profiles and input shaping.*?```python\n(.*?)```", page, re.S).group(1)
    exec(compile(block, "docs/python.md", "exec"), {})
    printed = capsys.readouterr().out
    # docs/optimal_profiles.md: min-time under 1 N m in the steps family is 1.59 s at 200 Hz (1.588 s at 1 kHz), ZVD
    # 1.956 s; min-peak at T = 2 s is just above the rigid floor 0.6274 N m.
    assert "rigid floor 0.6274 N m" in printed and "min-time 1.590 s, ZVD-shaped bang-bang 1.956 s" in printed, printed


def test_iteration_limit_as_the_tool(model, steps_plan):
    # Five simplex iterations cannot reach the 1000-step optimum (tens are needed): LpError naming CLP's status.
    with pytest.raises(flexarm.LpError, match="CLP stopped on iterations or time.*iteration_limit spent"):
        flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family="steps", control_rate=RATE, iteration_limit=5)
    with pytest.raises(flexarm.LpError, match="iteration_limit spent"):
        flexarm.minimum_time_plan(model, 90 * DEGREE, 1.0, family="steps", control_rate=200, iteration_limit=5)
    # A budget the solve does not reach leaves it as it was: the same doubles.
    same = flexarm.minimum_peak_plan(model, 90 * DEGREE, 2.0, family="steps", control_rate=RATE,
                                     iteration_limit=10 ** 6)
    assert same.peak == steps_plan.peak
    assert "iteration_limit = 0 is invalid" in message_of(lambda: flexarm.minimum_peak_plan(
        model, 90 * DEGREE, 2.0, family="steps", control_rate=RATE, iteration_limit=0))


@pytest.mark.parametrize("rate, duration", [(300, 2.0), (1000, 2.0), (3000, 1.7)])
def test_held_levels_at_the_tools_ticks(model, rate, duration):
    # A zero-order-hold controller applies level k from t = k / rate: plan.torque there is exactly that level
    # (a breakpoint k h and a tick k / rate may differ by an ulp), and the grid ends at T with the rest after the move.
    plan = flexarm.minimum_peak_plan(model, 90 * DEGREE, duration, family="steps", control_rate=rate).plan
    t = plan.sample_times(rate)
    levels = plan.levels
    assert plan.ticks == len(levels) == len(t) - 1
    np.testing.assert_array_equal(t[:-1], np.arange(len(levels)) / rate)
    assert t[-1] == plan.duration
    np.testing.assert_array_equal(plan.torque(t[:-1]), levels)  # exact: stored levels, nothing interpolated
    np.testing.assert_array_equal(plan.sample(t)["tau"][:-1], levels)
    end = plan.sample(t[-1])
    assert end["tau"] == 0.0
    # At rest at 90 deg: the closed-form propagation over N steps, to its rounding (1e-12).
    assert end["theta_c"] == pytest.approx(90 * DEGREE, abs=1e-12)
    assert np.max(np.abs(end["delta_dot"])) < 1e-12


def test_polynomial_plans_have_no_ticks(model):
    plan = flexarm.plan_rest_to_rest(model, 90 * DEGREE, 1.234)
    assert plan.ticks == 0 and plan.levels is None
    t = plan.sample_times(300)
    assert t[-1] == 1.234 and t[-2] < 1.234 and len(t) == 372  # ticks k = 0..370 before T (370 / 300 = 1.2333 s), then T
