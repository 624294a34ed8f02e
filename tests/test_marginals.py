"""Tests of skcopula.marginals: the one implementation of marginal quantiles."""

import numpy as np
import pytest

from skcopula.marginals import marginal_quantiles, quantiles_validated


@pytest.mark.parametrize("n_quantiles", [1, 3, 5])
def test_marginal_quantiles_equal_numpy_with_ties(n_quantiles):
    """The one-sort quantiles equal numpy.quantile (up to rounding) on tied
    equal-length motions and on motions of different lengths."""
    rng = np.random.default_rng(0)
    levels = (np.arange(n_quantiles) + 0.5) / n_quantiles
    equal = np.round(rng.normal(size=(4, 17, 3)), 1)  # with ties
    expected = np.moveaxis(np.quantile(equal, levels, axis=1), 0, -1)
    np.testing.assert_allclose(marginal_quantiles(equal, n_quantiles), expected)
    ragged = [np.round(rng.normal(size=(n, 2)), 1) for n in (2, 9, 40)]
    expected = np.stack([np.quantile(m, levels, axis=0).T for m in ragged])
    np.testing.assert_allclose(quantiles_validated(ragged, n_quantiles), expected)
