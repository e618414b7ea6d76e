#!/usr/bin/env python3
"""The Python module's speed beside its references, in one run (docs/python.md, Speed):

  - plan.torque(t) on 10^6 times against NumPy's own numpy.polyval of a degree-19 polynomial on the same array,
    and against the C++ evaluator's per-sample time (bench_planner's evaluate_torque_only) times 10^6;
  - a whole plan from Python (ModalModel.from_arm + plan_rest_to_rest, the paper's arm, n_e = 3) against the same
    two calls in C++ (bench_modes' flexarm_from_arm/3 + bench_planner's plan_flexarm/3).
  - where the optimisation library is built, a min-peak steps plan (T = 2 s at 1 kHz: 2000 steps, one LP) from
    Python against the same call in C++ (bench_optimization's side_by_side/min_peak_steps_2000/steps_family).

Usage: /usr/bin/python3 bench/bench_python.py [BUILD_DIR]   (default build/release; needs its python/ and bench/)
"""
import json
import pathlib
import subprocess
import sys
import timeit

build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build/release").resolve()
sys.path.insert(0, str(build / "python"))

import numpy as np  # noqa: E402

import flexarm  # noqa: E402


def best(function, number, repeat=7):
    """The fastest of `repeat` runs of `number` calls, per call [s]: the least disturbed by the machine's load."""
    return min(timeit.repeat(function, number=number, repeat=repeat)) / number


def cpp_time(program, name):
    """The C++ time per iteration [s] of one Google Benchmark case (its minimum over 5 repetitions)."""
    done = subprocess.run([str(build / "bench" / program), f"--benchmark_filter=^{name}$", "--benchmark_repetitions=5",
                           "--benchmark_format=json"], check=True, capture_output=True, text=True)
    runs = [run for run in json.loads(done.stdout)["benchmarks"] if run.get("run_type") == "iteration"]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return min(run["real_time"] * scale[run["time_unit"]] for run in runs)


arm = flexarm.paper_arm()
model = flexarm.ModalModel.from_arm(arm, 3)
plan = flexarm.plan_rest_to_rest(model, np.pi / 2, 2.0)
t = np.linspace(0.0, 2.0, 1_000_000)
coefficients = np.random.default_rng(1).standard_normal(20)  # degree 19, as the paper's plan

torque = best(lambda: plan.torque(t), 5)
polyval = best(lambda: np.polyval(coefficients, t), 5)
sample = best(lambda: plan.sample(t), 1, repeat=3)
cpp_sample = cpp_time("bench_planner", "evaluate_torque_only/modes:3")
python_plan = best(lambda: flexarm.plan_rest_to_rest(flexarm.ModalModel.from_arm(arm, 3), np.pi / 2, 2.0), 200)
cpp_plan = cpp_time("bench_modes", "flexarm_from_arm/3") + cpp_time("bench_planner", "plan_flexarm/3")

print(f"{'what':58} {'time':>10}  ratio")
print(f"{'plan.torque(t), 10^6 times (Python, one call)':58} {torque * 1e3:8.2f} ms  1")
print(f"{'numpy.polyval, degree 19, 10^6 times':58} {polyval * 1e3:8.2f} ms  {polyval / torque:.2f}")
print(f"{'Plan::torque(t) in C++, 10^6 calls (per-call time x 10^6)':58} {cpp_sample * 1e9:8.2f} ms  "
      f"{cpp_sample * 1e6 / torque:.2f}")
print(f"{'plan.sample(t), every quantity, 10^6 times':58} {sample * 1e3:8.2f} ms")
print(f"{'from_arm + plan_rest_to_rest from Python (n_e = 3)':58} {python_plan * 1e6:8.2f} us  1")
print(f"{'ModalModel::from_arm + plan_rest_to_rest in C++':58} {cpp_plan * 1e6:8.2f} us  {cpp_plan / python_plan:.2f}")

if flexarm.features["optimization"]:
    python_steps = best(lambda: flexarm.minimum_peak_plan(model, np.pi / 2, 2.0, family="steps", control_rate=1000),
                        3, repeat=5)
    cpp_steps = cpp_time("bench_optimization", "side_by_side/min_peak_steps_2000/steps_family")
    print(f"{'minimum_peak_plan, steps, 1 kHz, T = 2 s, from Python':58} {python_steps * 1e3:8.2f} ms  1")
    print(f"{'minimum_peak_plan, steps, in C++':58} {cpp_steps * 1e3:8.2f} ms  {cpp_steps / python_steps:.2f}")
