"""Motions to stacks of blocks: dependence matrices and marginal quantiles.

The transformers of the pieces beyond the paper, in the spirit of
pyriemann's ``Covariances``: :class:`CopulaMatrices` turns every motion into
the dependence matrices of the segments of a temporal pyramid (optionally
with velocities and time as channels), :class:`MarginalQuantiles` into the
standardised quantiles of every channel in the same segments. Their output,
``(n_motions, n_blocks, a, b)`` (``(n_motions, d, d)`` for one dependence
matrix per motion, the form pyriemann's estimators take), is what
:class:`skcopula.NearestTemplate` takes.
"""

from numbers import Integral, Real

import numpy as np
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.utils.validation import check_is_fitted

from ._compat import Interval, MotionInputMixin, _fit_context
from ._persistence import VersionedPickleMixin
from ._segments import (
    check_pyramid,
    check_pyramid_motions,
    map_chunks,
    pyramid_blocks,
)
from ._sequences import validate_motions
from .dependence import check_measures
from .distances import shrink

__all__ = ["CopulaMatrices", "MarginalQuantiles"]


class CopulaMatrices(
    VersionedPickleMixin, MotionInputMixin, TransformerMixin, BaseEstimator
):
    """Dependence matrices of every segment of a temporal pyramid.

    Level ``L`` of ``pyramid`` cuts a motion into ``L`` equal segments; every
    segment gives one dependence matrix per measure. The blocks are ordered
    by level, then segment, then measure (``blocks_``), the order of
    :func:`skcopula.pyramid_weights`.

    Parameters
    ----------
    measure : str or tuple of str, default="spearman"
        Dependence measure(s), names of :data:`skcopula.dependence.MEASURES`.
    pyramid : tuple of int, default=(1,)
        Levels of the temporal pyramid; ``(1,)`` is one matrix per motion
        (the paper).
    time_channel : bool, default=False
        Whether time (the frame index) is a last channel of every segment:
        the last row of a matrix is then every channel's rank correlation
        with time, its trend in the segment.
    velocity : bool, default=False
        Whether the first differences of every channel join the channels
        before the cut (positions first, ``2 m`` channels).
    shrinkage : float in [0, 1], default=0.0
        Every matrix becomes ``(1 - e) P + e I``: positive definite for
        ``e > 0``, as the SPD metrics of :class:`skcopula.NearestTemplate`
        need. 0 leaves the matrices as they are (eq. 10).
    n_jobs : int, default=None
        Threads computing the matrices of chunks of motions; None means 1
        unless in a :func:`joblib.parallel_config` context. The result does
        not depend on it.

    Attributes
    ----------
    measures_ : tuple of str
        The measures.
    pyramid_ : tuple of int
        The levels.
    time_channel_, velocity_ : bool
        Whether time and velocities are channels.
    shrinkage_ : float
        The shrinkage.
    blocks_ : list of tuple
        ``(level, segment, measure)`` of every block, segments from 1.
    n_features_in_ : int
        Number of channels of the motions.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.

    See Also
    --------
    MarginalQuantiles : The marginals of the same segments.
    skcopula.NearestTemplate : Nearest template of these stacks.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import CopulaMatrices
    >>> X = np.random.default_rng(0).normal(size=(4, 20, 3))
    >>> CopulaMatrices(pyramid=(1, 2)).fit_transform(X).shape
    (4, 3, 3, 3)
    >>> CopulaMatrices().fit_transform(X).shape  # one block: pyriemann's form
    (4, 3, 3)
    """

    _parameter_constraints: dict = {
        "measure": [str, tuple, list],
        "pyramid": [tuple, list],
        "time_channel": ["boolean"],
        "velocity": ["boolean"],
        "shrinkage": [Interval(Real, 0, 1, closed="both")],
        "n_jobs": [Integral, None],
    }

    def __init__(
        self,
        measure="spearman",
        *,
        pyramid=(1,),
        time_channel=False,
        velocity=False,
        shrinkage=0.0,
        n_jobs=None,
    ):
        self.measure = measure
        self.pyramid = pyramid
        self.time_channel = time_channel
        self.velocity = velocity
        self.shrinkage = shrinkage
        self.n_jobs = n_jobs

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y=None):
        """Resolve the parameters and record the channels of ``X``.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions (arrays or DataFrames).
        y : None
            Ignored.

        Returns
        -------
        self : CopulaMatrices
        """
        measures = check_measures(self.measure)
        pyramid = check_pyramid(self.pyramid)
        motions = validate_motions(self, X, reset=True)
        check_pyramid_motions(motions, pyramid, self.velocity)
        self.measures_, self.pyramid_ = measures, pyramid
        self.time_channel_, self.velocity_ = (
            bool(self.time_channel),
            bool(self.velocity),
        )
        self.shrinkage_ = float(self.shrinkage)
        self.blocks_ = [
            (level, s, measure)
            for level in pyramid
            for s in range(1, level + 1)
            for measure in measures
        ]
        return self

    def _compute(self, motions):
        blocks = pyramid_blocks(
            motions,
            measures=self.measures_,
            pyramid=self.pyramid_,
            time_channel=self.time_channel_,
            velocity=self.velocity_,
        )
        out = np.stack([b[4] for b in blocks], axis=1)
        return shrink(out, self.shrinkage_) if self.shrinkage_ > 0 else out

    def transform(self, X):
        """Dependence matrices of every block of every motion.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

        Returns
        -------
        matrices : ndarray of shape (n_motions, n_blocks, d, d) or (n_motions, d, d)
            ``d`` is the channel count, doubled with ``velocity``, plus one
            with ``time_channel``. With one block (one pyramid level of one
            segment and one measure, the default) the block axis is dropped:
            ``(n_motions, d, d)``, the stack of matrices pyriemann's
            estimators take (``MDM``, ``TangentSpace``; give them
            ``shrinkage > 0``, they need positive definite matrices).
        """
        check_is_fitted(self)
        motions = validate_motions(self, X, reset=False)
        out = map_chunks(self._compute, motions, self.n_jobs)
        # One block: pyriemann's (n, d, d) stack of matrices (MDM, TangentSpace).
        return out[:, 0] if len(self.blocks_) == 1 else out


class MarginalQuantiles(
    VersionedPickleMixin, MotionInputMixin, TransformerMixin, BaseEstimator
):
    """Standardised quantiles of every channel in every pyramid segment.

    By Sklar's theorem the copula keeps none of the marginals: these
    quantiles keep what it leaves out. Each channel's quantiles are divided
    by their spread over the training motions (``scale_``), so that channels
    of any unit weigh alike in a Euclidean distance.

    Parameters
    ----------
    pyramid : tuple of int, default=(1,)
        Levels of the temporal pyramid.
    n_quantiles : int, default=5
        Quantiles per channel, at probabilities ``(k + 1/2) / q``.
    velocity : bool, default=False
        Whether the first differences of every channel join the channels
        (their quantiles follow those of the positions).

    Attributes
    ----------
    pyramid_ : tuple of int
        The levels.
    n_quantiles_ : int
        The number of quantiles.
    velocity_ : bool
        Whether velocities are channels.
    scale_ : ndarray of shape (n_channels,)
        Standard deviation of every channel's quantiles over the training
        motions, segments and quantiles (1 where it is 0); ``2 *
        n_features_in_`` channels with ``velocity``.
    blocks_ : list of tuple
        ``(level, segment)`` of every block.
    n_features_in_ : int
        Number of channels of the motions.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.

    See Also
    --------
    CopulaMatrices : The dependence of the same segments.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import MarginalQuantiles
    >>> X = np.random.default_rng(0).normal(size=(4, 20, 3))
    >>> MarginalQuantiles(pyramid=(1, 2), n_quantiles=3).fit_transform(X).shape
    (4, 3, 3, 3)
    """

    _parameter_constraints: dict = {
        "pyramid": [tuple, list],
        "n_quantiles": [Interval(Integral, 1, None, closed="left")],
        "velocity": ["boolean"],
    }

    def __init__(self, *, pyramid=(1,), n_quantiles=5, velocity=False):
        self.pyramid = pyramid
        self.n_quantiles = n_quantiles
        self.velocity = velocity

    def _quantiles(self, motions, pyramid, n_quantiles, velocity):
        blocks = pyramid_blocks(
            motions,
            measures=(),
            pyramid=pyramid,
            n_quantiles=n_quantiles,
            velocity=velocity,
        )
        return np.stack([b[4] for b in blocks], axis=1)

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y=None):
        """Resolve the parameters and the spread of every channel.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions (arrays or DataFrames).
        y : None
            Ignored.

        Returns
        -------
        self : MarginalQuantiles
        """
        pyramid = check_pyramid(self.pyramid)
        motions = validate_motions(self, X, reset=True)
        check_pyramid_motions(motions, pyramid, self.velocity)
        q = self._quantiles(motions, pyramid, self.n_quantiles, self.velocity)
        spread = q.transpose(2, 0, 1, 3).reshape(q.shape[2], -1).std(axis=1)
        self.scale_ = np.where(spread > 1e-12, spread, 1.0)
        self.pyramid_, self.n_quantiles_ = pyramid, int(self.n_quantiles)
        self.velocity_ = bool(self.velocity)
        self.blocks_ = [(level, s) for level in pyramid for s in range(1, level + 1)]
        return self

    def transform(self, X):
        """Standardised marginal quantiles of every block of every motion.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

        Returns
        -------
        quantiles : ndarray of shape (n_motions, n_blocks, n_channels, n_quantiles)
            Divided by ``scale_`` channel by channel.
        """
        check_is_fitted(self)
        motions = validate_motions(self, X, reset=False)
        q = self._quantiles(motions, self.pyramid_, self.n_quantiles_, self.velocity_)
        return q / self.scale_[:, np.newaxis]
