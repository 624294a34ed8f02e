"""The recommended recogniser: copula views, ridge votes and class templates.

:class:`CopulaRecognizer` is the model this library recommends for hand
motions when the question is "which model should I use on my recordings?".
It takes raw motions of any length, re-samples them to one length, and
describes every motion by six *views*, each a piece of its copula or of its
marginals (Sklar's theorem splits a distribution into both):

``"dependence"``
    Spearman's rho between every pair of channels, of channels with their
    velocities (first differences) and of every channel with time (its
    trend), over the whole motion (:class:`~skcopula.DependenceFeatures`
    with ``time_channel=True, velocity=True``); with at most
    ``IMAGE_MAX_CHANNELS`` (6) channels also the *copula image* of every
    pair of channels and velocities, their empirical copula (the paper's
    eq. 5) at a 3 x 3 grid of points (``IMAGE_LEVELS``; the shape of the
    path in rank space, of which rho is one number).
``"lagged"``
    Spearman's rho of every channel now against every channel 10% and 25%
    of the motion later (which channel leads which), with the same-time
    rho of the positions (``DependenceFeatures(lags=(0.1, 0.25))``).
``"autocorrelation"``
    Spearman's rho of every channel and velocity with itself 1, 2, 4, ...
    frames later, up to half the motion (the serial copula: how smooth,
    how periodic, at every octave of time scales). This view sees the
    motions at their own time resolution: re-sampled to the median length
    of the training motions (at least ``n_points``, at most 256 frames),
    not to ``n_points``, so that the fine time scales of long recordings
    are not lost.
``"quantiles"``
    Five quantiles of every channel and of every velocity over the whole
    motion (:func:`skcopula.marginals.marginal_quantiles`).
``"segments"``
    Three quantiles of every channel and velocity in each half and each
    quarter of the motion (where the motion is, phase by phase).
``"increments"``
    Five quantiles of the increments ``x[t + d] - x[t]`` of every channel at
    three time scales, ``d`` of 1/64, 1/16 and 1/4 of the motion (how fast it
    moves, at several scales).

Four experts judge the views, the last two never together. The ridge
expert gives every view its own ridge classifier (one-vs-rest targets, the
penalty chosen from ``alphas`` by the closed-form leave-one-out error,
:func:`loo_ridge`) and sums their votes; the template expert compares a
motion with one template per class, the mean of its training motions'
features (the paper's eq. 9 carried over to the views). Both are
calibrated on their leave-one-out decisions and pooled; that part is
linear in the features, up to a term common to all classes (``coef_``,
named by ``feature_names_out_``): a weighted sum of rank correlations and
quantiles. With few training motions (fewer than 64, or a class of fewer
than 5) the neighbour expert joins that pool: the L1 distance to the
nearest training motion of each class, calibrated on the distance to the
nearest *other* motion. With more, the trees expert, extremely randomised
trees on the same feature table (QUANT's settings), is what grows with the
number of training motions; its out-of-bag votes and the linear part's
leave-one-out decisions weigh the two in the pool (least held-out
log-loss), and ``feature_importances_`` name the rank correlations and
quantiles it rests on.
"""

from ._estimator import CopulaRecognizer
from ._pool import (
    DEFAULT_EXPERTS,
    EXPERTS,
    MIN_TREES,
    N_TREES,
    TREE_MAX_FEATURES,
    TREE_MOTIONS,
    TREES_MIN_MOTIONS,
    TREES_MIN_PER_CLASS,
    _PooledVote,
)
from ._ridge import DEFAULT_ALPHAS, loo_ridge
from ._serial import SERIAL_MAX_POINTS, serial_lags
from ._transformer import _CopulaViews
from ._views import (
    IMAGE_LEVELS,
    IMAGE_MAX_CHANNELS,
    INCREMENT_SCALES,
    LAGS,
    N_QUANTILES,
    N_SEGMENT_QUANTILES,
    SEGMENT_LEVELS,
    VIEW_TABLE,
    VIEWS,
    View,
    ViewBatch,
)

__all__ = [
    "VIEW_TABLE",
    "VIEWS",
    "CopulaRecognizer",
    "View",
    "loo_ridge",
    "serial_lags",
]

# Models pickled before the recogniser became a package name these classes
# at their old path, skcopula.recognizer._CopulaViews and _PooledVote.
_OLD_PICKLE_PATHS = (_CopulaViews, _PooledVote)
