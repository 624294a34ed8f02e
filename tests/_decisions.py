"""Comparing decisions that may differ by a term common to all classes."""

import numpy as np


def assert_same_but_for_a_common_term(expected, decision):
    """Rows of ``expected`` and ``decision`` equal up to one shift per row."""
    np.testing.assert_allclose(
        expected - expected.mean(axis=1, keepdims=True),
        decision - decision.mean(axis=1, keepdims=True),
        atol=1e-8 * np.abs(decision).max(),
    )
