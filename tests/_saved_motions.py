"""The motions the models saved by 0.2.0 in ``tests/data`` were fitted on.

Shared by the tests that load them (``test_persistence_version``,
``test_persistence``): 15 noisy sines of two channels, five of each of three
frequencies, 24 frames, ``numpy.random.default_rng(7)``.
"""

import numpy as np


def saved_motions():
    """The 15 motions and their labels ``"a"``, ``"b"``, ``"c"`` (five each)."""
    rng = np.random.default_rng(7)
    t = np.linspace(0, 1, 24)[:, None]
    X = [
        np.sin(2 * np.pi * (k + 1) * t + [0.0, 1.0]) + 0.1 * rng.normal(size=(24, 2))
        for k in range(3)
        for _ in range(5)
    ]
    return X, np.repeat(["a", "b", "c"], 5)
