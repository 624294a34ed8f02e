"""Tests of the class templates and their held-out distances (skcopula.templates)."""

import numpy as np

from skcopula.templates import leave_one_out_factor


def test_leave_one_out_factor_is_the_distance_to_the_mean_rebuilt_without_the_motion():
    """x_i minus its class's weighted mean without it is W / (W - w_i) times
    x_i minus the mean with it; inf for the only motion of positive weight."""
    rng = np.random.default_rng(0)
    x = rng.normal(size=(9, 4))
    y = np.array([0, 0, 0, 1, 1, 1, 1, 2, 2])
    w = rng.uniform(0.5, 2.0, size=9)
    w[8] = 0.0  # class 2: motion 7 is its only motion of positive weight
    factor = leave_one_out_factor(y, 3, w)
    for i in range(7):
        same = (y == y[i]) & (np.arange(9) != i)
        without = np.average(x[same], axis=0, weights=w[same])
        with_it = np.average(x[y == y[i]], axis=0, weights=w[y == y[i]])
        np.testing.assert_allclose(x[i] - without, factor[i] * (x[i] - with_it))
    assert np.isinf(factor[7])
    counts = leave_one_out_factor(y, 3)
    np.testing.assert_array_equal(counts, [1.5] * 3 + [4 / 3] * 4 + [2.0] * 2)
