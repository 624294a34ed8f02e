"""Tests of skcopula._segments: velocities, segment bounds, pyramid weights."""

import numpy as np
import pytest

from skcopula import pyramid_weights
from skcopula._segments import with_velocity


def test_with_velocity_channel_major_is_the_transpose_bit_for_bit():
    """The channel-major velocities are those of the time-major form, transposed."""
    rng = np.random.default_rng(0)
    X = np.round(rng.normal(size=(3, 20, 4)) * 10) / 3
    expected = np.concatenate([X[:, 1:], np.diff(X, axis=1)], axis=2)
    assert np.array_equal(with_velocity(X), expected)
    rows = with_velocity(X, channel_major=True)
    assert rows.flags.c_contiguous
    assert np.array_equal(rows, expected.transpose(0, 2, 1))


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
