"""Tests of skcopula._segments: velocities and segment bounds."""

import numpy as np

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
