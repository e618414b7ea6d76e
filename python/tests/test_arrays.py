"""NumPy in and out: shapes, dtypes, scalars, lists and views."""
import numpy as np
import pytest

import flexarm


def test_torque_types(plan):
    assert type(plan.torque(1.0)) is float
    assert type(plan.torque(1)) is float
    assert type(plan.torque(np.float64(0.5))) is float
    out = plan.torque([0.5, 1.0])
    assert isinstance(out, np.ndarray) and out.dtype == np.float64 and out.shape == (2,)
    grid = np.linspace(0, 2, 12).reshape(3, 4)
    assert plan.torque(grid).shape == (3, 4)
    np.testing.assert_array_equal(plan.torque(grid), plan.torque(grid.ravel()).reshape(3, 4))
    assert plan.torque(np.array([1, 2], dtype=np.int32)).dtype == np.float64
    strided = np.linspace(0, 2, 21)[::2]  # not contiguous
    np.testing.assert_array_equal(plan.torque(strided), plan.torque(strided.copy()))
    assert plan.torque(np.empty(0)).shape == (0,)
    assert plan.torque(np.float32(0.5)) == plan.torque(float(np.float32(0.5)))


def test_sample_shapes(plan):
    one = plan.sample(1.0)
    assert all(type(one[k]) is float for k in ("t", "tau", "theta", "y_tip"))
    assert one["delta"].shape == (3,) and one["delta_dot"].shape == (3,)
    many = plan.sample(np.linspace(0, 2, 50).reshape(5, 10))
    assert many["theta"].shape == (5, 10) and many["theta"].dtype == np.float64
    assert many["delta"].shape == (5, 10, 3) and many["delta_ddot"].shape == (5, 10, 3)
    listed = plan.sample([0.0, 1.0])
    assert listed["tau"].shape == (2,)
    assert listed["theta_c"][1] == one["theta_c"]


def test_model_arrays(model):
    for name in ("frequencies", "input_gains", "tip_gains", "damping"):
        value = getattr(model, name)
        assert isinstance(value, np.ndarray) and value.dtype == np.float64 and value.shape == (3,)
    model.frequencies[0] = 0.0  # a copy: the model is unchanged
    assert model.frequencies[0] > 0
    with pytest.raises(AttributeError):
        model.frequencies = [1.0, 2.0, 3.0]
    # omega_1 of the paper's arm (Sect. IV): f_1 = 4.05 Hz, i.e. 25.46 rad/s.
    assert model.frequencies[0] == pytest.approx(25.46, abs=0.01)
    assert model.modes == 3 and model.total_inertia == pytest.approx(flexarm.paper_arm().total_inertia(), rel=1e-15)


def test_gil_released_allows_threads(plan):
    # Two threads evaluate at once; each result equals the single-threaded one.
    import threading

    t = np.linspace(0, 2, 200_001)
    expected = plan.torque(t)
    results = [None, None]

    def work(k):
        results[k] = plan.torque(t)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for result in results:
        np.testing.assert_array_equal(result, expected)
