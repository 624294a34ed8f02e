"""Motions whose classes differ only in the order of their phases.

Shared by the tests of ``matrices``, ``nearest``, ``classification`` and the
SPD metrics of ``distances``: two halves whose coupling order depends on the
class, so the global copula is the same and only a pyramid separates them.
"""

import numpy as np
from scipy.stats import spearmanr
from sklearn.pipeline import make_pipeline

from skcopula import CopulaMatrices, NearestTemplate, pyramid_weights


def phase_motion(rng, label, n_frames=80):
    """Two halves whose coupling order depends on the class (same global copula)."""
    half = n_frames // 2
    noise = rng.normal(size=(n_frames + 4, 3))
    walk = sum(noise[i : i + n_frames] for i in range(5))
    sign = np.where(np.arange(n_frames) < half, 1.0, -1.0)
    if label == 1:
        sign = -sign
    return np.column_stack(
        [walk[:, 0], sign * walk[:, 0] + 0.3 * walk[:, 1], walk[:, 2]]
    )


def dataset(n_per_class=5, seed=0, labels=(0, 1)):
    """``n_per_class`` phase motions of each label, and their labels."""
    rng = np.random.default_rng(seed)
    y = np.repeat(np.asarray(labels), n_per_class)
    return [phase_motion(rng, label) for label in y], y


def rho(motion):
    """The Spearman matrix of one motion, from scipy."""
    return spearmanr(motion).statistic


def pyramid(levels=(1, 2), level_weights=None, **matrix_params):
    """A pyramid of copula matrices, then the nearest template with its weights."""
    return make_pipeline(
        CopulaMatrices(pyramid=levels, **matrix_params),
        NearestTemplate(block_weights=pyramid_weights(levels, level_weights)),
    )
