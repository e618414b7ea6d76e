"""No reference cycles and no leaks when plans are made and evaluated in a loop."""
import gc
import sys
import tracemalloc

import numpy as np

import flexarm


def resident_kib():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4  # resident pages of 4 KiB


def make_and_use(model, t):
    plan = flexarm.plan_rest_to_rest(model, 1.0, 2.0)
    plan.sample(t)
    plan.torque(t)
    _ = plan.model.frequencies, plan.initial_state.deflection
    try:
        flexarm.plan_rest_to_rest(model, 1.0, -1.0)
    except flexarm.InvalidInput:
        pass


def test_no_cycles_and_no_python_leak(model):
    t = np.linspace(0, 2, 100)
    for _ in range(50):  # warm-up: caches, interned strings
        make_and_use(model, t)
    gc.collect()
    gc.disable()
    try:
        references = sys.getrefcount(model)
        tracemalloc.start()
        before = tracemalloc.get_traced_memory()[0]
        for _ in range(2000):
            make_and_use(model, t)
        after = tracemalloc.get_traced_memory()[0]
        tracemalloc.stop()
        assert gc.collect() == 0  # nothing was left for the cycle collector: no cycles
    finally:
        gc.enable()
    assert sys.getrefcount(model) == references
    # 2000 iterations: a leak of one small Python object each would be > 50 kB; allow tracemalloc's own 16 kB.
    assert after - before < 16 * 1024, after - before


def test_optimal_results_do_not_leak(model):
    # The optimal results hold a Plan by value; a min-peak steps plan (20 steps, one small LP) in a loop.
    if not flexarm.features["optimization"]:
        return
    t = np.linspace(0, 1, 50)

    def make():
        result = flexarm.minimum_peak_plan(model, 1.0, 0.2, family="steps", control_rate=100)
        result.torque(t), result.sample(t), result.residuals, result.plan.breakpoints

    for _ in range(20):
        make()
    gc.collect()
    references = sys.getrefcount(model)
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    start = resident_kib()
    for _ in range(300):
        make()
    after = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    assert gc.collect() == 0 and sys.getrefcount(model) == references
    # 300 results: a leaked result each (measured 45 kB a result kept alive) would add 13 MB; allow 2 MB of
    # allocator noise, and tracemalloc's own 16 kB.
    assert after - before < 16 * 1024, after - before
    assert resident_kib() - start < 2 * 1024


def test_no_native_leak(model):
    # The C++ side (plan tables, Eigen vectors) is invisible to tracemalloc: watch the resident size. One plan holds
    # about 4 kB, so 5000 leaked plans would add 20 MB; allow 4 MB of allocator noise.
    t = np.linspace(0, 2, 100)
    for _ in range(200):
        make_and_use(model, t)
    start = resident_kib()
    for _ in range(5000):
        make_and_use(model, t)
    assert resident_kib() - start < 4 * 1024
