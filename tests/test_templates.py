"""Tests of the template helpers: pyramid_weights."""

import numpy as np
import pytest

from skcopula import pyramid_weights


def test_pyramid_weights_follow_level_semantics():
    """Each level's segments share its weight, measures share a segment's."""
    np.testing.assert_allclose(
        pyramid_weights((1, 2, 4)), [1 / 3, 1 / 6, 1 / 6] + [1 / 12] * 4
    )
    np.testing.assert_allclose(
        pyramid_weights((1, 2), [1.0, 3.0], n_measures=2),
        [0.125, 0.125] + [0.1875] * 4,
    )
    with pytest.raises(ValueError, match="level_weights must be 2"):
        pyramid_weights((1, 2), [1.0])
    with pytest.raises(ValueError, match="n_measures must be"):
        pyramid_weights((1,), n_measures=0)
