"""Nearest template of block stacks, on the template protocol.

:class:`NearestTemplate` is pyriemann's ``MDM`` for the stacks of
:class:`skcopula.CopulaMatrices` and :class:`skcopula.MarginalQuantiles`:
one template per class (a weighted or Frechet mean per block), the nearest
one under a metric of :data:`skcopula.distances.METRICS`. It,
:class:`skcopula.DistanceFusion` (the fusion of several template distances,
defined in :mod:`skcopula.fusion`, re-exported here) and
:class:`skcopula.CopulaTemplateClassifier` share one protocol
(:class:`TemplateClassifierMixin`): ``transform`` is the distance to every
template, ``leave_one_out_distances`` the distance of every training motion
to its own class template built without it (what the open-set rejection
piece learns thresholds from).
"""

import warnings
from numbers import Real

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin, TransformerMixin
from sklearn.utils.extmath import softmax
from sklearn.utils.validation import check_is_fitted, validate_data

from ._compat import Interval, StrOptions, _fit_context
from ._labels import encode_sequence_labels
from ._persistence import VersionedPickleMixin
from ._pipelines import final_estimator, through_steps
from ._unknown import nearest_labels
from .distances import EIGEN_FLOOR, METRICS, _check_t, _weights
from .exceptions import DegenerateModelWarning
from .templates import (
    class_templates,
    class_weights,
    training_leave_one_out_distances,
)

__all__ = [
    "DistanceFusion",
    "NearestTemplate",
    "template_leave_one_out_distances",
]

#: Smallest eigenvalue of a matrix an SPD metric takes without a warning.
_SINGULAR = 1e-6


class TemplateClassifierMixin(VersionedPickleMixin, ClassifierMixin, TransformerMixin):
    """``predict``, ``decision_function``, ``predict_proba`` from distances.

    A template estimator defines ``_distances(X)``, the distance of every
    motion to every template ``(n, n_classes)``, and ``classes_``; it is a
    classifier, and a transformer to these distances (as ``KMeans`` is to
    its cluster distances).
    """

    def transform(self, X):
        """Distance of every motion to every class template.

        Parameters
        ----------
        X : collection of motions or stack of blocks
            The estimator's input.

        Returns
        -------
        distances : ndarray of shape (n_motions, n_classes)
        """
        return self._distances(X)

    def decision_function(self, X):
        """Minus the distance of every motion to every template.

        Parameters
        ----------
        X : collection of motions or stack of blocks
            The estimator's input.

        Returns
        -------
        scores : ndarray of shape (n_motions, n_classes) or (n_motions,)
            Higher is closer. With two classes, scikit-learn's binary
            convention: one column, positive when ``classes_[1]`` is nearer.
        """
        scores = -self._distances(X)
        if scores.shape[1] == 2:
            return scores[:, 1] - scores[:, 0]
        return scores

    def predict_proba(self, X):
        """Softmax of minus the distances.

        Not calibrated probabilities: a monotone map of the distances that
        sums to one over the classes (and ignores any rejection threshold).

        Parameters
        ----------
        X : collection of motions or stack of blocks
            The estimator's input.

        Returns
        -------
        proba : ndarray of shape (n_motions, n_classes)
        """
        return softmax(-self._distances(X))

    def predict(self, X):
        """Class of the nearest template of every motion.

        Parameters
        ----------
        X : collection of motions or stack of blocks
            The estimator's input.

        Returns
        -------
        labels : ndarray of shape (n_motions,)
        """
        return nearest_labels(self._distances(X), self.classes_)


class NearestTemplate(TemplateClassifierMixin, BaseEstimator):
    """Nearest class template of stacks of blocks (matrices or quantiles).

    Every class gets one template per block: the weighted mean of its
    training blocks under the metric's mean (eq. 9, or a Frechet mean). A
    stack is recognised as the class of the nearest template.

    Parameters
    ----------
    metric : {"tnorm", "minkowski", "log_euclidean", "riemann"}, default="tnorm"
        A name of :data:`skcopula.distances.METRICS`: ``"tnorm"`` sums eq. 10
        of every block with the block weights; ``"minkowski"`` is one t-norm
        over all blocks (the weighted Euclidean distance for ``t=2``, used
        for marginals); ``"log_euclidean"`` and ``"riemann"`` are the SPD
        distances with their Frechet means as templates (give them shrunk
        matrices, :class:`skcopula.CopulaMatrices` ``shrinkage > 0``).
    t : float, default=2.0
        Order of the distance, ``t >= 1``, ``numpy.inf`` the maximum. It acts
        under every metric: the t-norm of the entries of the difference
        (``"tnorm"``, ``"minkowski"``), of the difference of the matrix
        logarithms (``"log_euclidean"``) or of the log-eigenvalues
        (``"riemann"``); ``t=2`` is the usual SPD distance.
    block_weights : array-like of shape (n_blocks,), default=None
        Non-negative weights of the blocks (normalised to sum 1); None weighs
        them equally. :func:`skcopula.pyramid_weights` gives each pyramid
        level the same weight whatever its number of segments.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        Class labels, sorted.
    templates_ : ndarray of shape (n_classes, n_blocks, a, b)
        Template of every class and block.
    metric_ : str
        The metric.
    t_ : float
        The order of the distance.
    block_weights_ : ndarray of shape (n_blocks,)
        Normalised block weights.
    n_features_in_ : int
        ``X.shape[1]`` in ``fit``.

    See Also
    --------
    skcopula.CopulaMatrices : Stacks of dependence matrices.
    skcopula.MarginalQuantiles : Stacks of marginal quantiles.
    DistanceFusion : The sum of several template distances.

    Notes
    -----
    ``X`` is a stack ``(n, n_blocks, a, b)``; a 3-D ``(n, a, b)`` is one
    block per sample and a 2-D ``(n, f)`` one ``1 x f`` block (a plain
    nearest centroid under the t-norm). Fitted on one block per sample, it
    takes it in either form, ``(n, a, b)`` or ``(n, 1, a, b)``: the pipelines
    saved by 0.2.0, whose :class:`skcopula.CopulaMatrices` gave the second,
    predict as they did. The SPD metrics warn when a
    training matrix is singular (its smallest eigenvalue below 1e-6): its
    logarithm is then dominated by the eigenvalue floor and the distances
    collapse; shrink the matrices.

    Examples
    --------
    >>> import numpy as np
    >>> from sklearn.pipeline import make_pipeline
    >>> from skcopula import CopulaMatrices, NearestTemplate, pyramid_weights
    >>> rng = np.random.default_rng(0)
    >>> base = rng.normal(size=(40, 3))
    >>> together = np.column_stack([base[:, 0], base[:, 0], base[:, 1]])
    >>> apart = np.column_stack([base[:, 0], -base[:, 0], base[:, 2]])
    >>> pipe = make_pipeline(
    ...     CopulaMatrices(pyramid=(1, 2)),
    ...     NearestTemplate(block_weights=pyramid_weights((1, 2))),
    ... )
    >>> pipe.fit([together, apart], ["together", "apart"]).predict([apart])
    array(['apart'], dtype='<U8')
    """

    _parameter_constraints: dict = {
        "metric": [StrOptions(set(METRICS))],
        "t": [Interval(Real, 1, None, closed="both")],
        "block_weights": ["array-like", None],
    }

    def __init__(self, metric="tnorm", *, t=2.0, block_weights=None):
        self.metric = metric
        self.t = t
        self.block_weights = block_weights

    def _stack(self, X, *, reset):
        """``X`` as a validated float stack ``(n, n_blocks, a, b)``."""
        if not reset:
            X = self._one_block_as_fitted(X)
        X = validate_data(self, X, reset=reset, allow_nd=True, dtype=np.float64)
        if X.ndim == 2:
            X = X[:, np.newaxis, np.newaxis, :]
        elif X.ndim == 3:
            X = X[:, np.newaxis]
        elif X.ndim != 4:
            raise ValueError(
                f"X must be a stack of blocks (n, n_blocks, a, b), (n, a, b) or "
                f"(n, n_features); got a {X.ndim}-D array."
            )
        if reset:
            self._block_shape = X.shape[1:]
        elif X.shape[1:] != self._block_shape:
            raise ValueError(
                f"X holds blocks of shape {X.shape[1:]}, but {type(self).__name__} "
                f"was fitted on blocks of shape {self._block_shape}."
            )
        return X

    def _one_block_as_fitted(self, X):
        """One block per sample in the form ``fit`` saw: (n, a, b) or (n, 1, a, b).

        Both forms are one block per sample, but ``n_features_in_`` (their
        ``shape[1]``) differs. Up to 0.2.0 :class:`skcopula.CopulaMatrices`
        gave ``(n, 1, d, d)`` for one block and it gives ``(n, d, d)`` since,
        so a pipeline fitted by 0.2.0 hands its template the other form; the
        state cannot tell (the version stamp and the fitted attributes are
        those of a stack of one block given today), so either form is taken.
        """
        shape = tuple(getattr(X, "shape", ()))
        fitted = self._block_shape
        if fitted[0] != 1 or len(shape) < 2 or shape[1] == self.n_features_in_:
            return X
        if len(shape) == 3 and shape[1:] == fitted[1:]:
            return X[:, np.newaxis]
        if len(shape) == 4 and shape[1:] == fitted:
            return X[:, 0]
        return X

    def _check_spd(self, X):
        if self.metric_ not in ("log_euclidean", "riemann"):
            return
        if X.shape[-1] != X.shape[-2]:
            raise ValueError(
                f"metric={self.metric_!r} needs square matrices; got blocks of "
                f"shape {X.shape[2:]}."
            )
        least = np.linalg.eigvalsh(X).min()
        if least < _SINGULAR:
            warnings.warn(
                f"metric={self.metric_!r} on singular matrices (smallest "
                f"eigenvalue {least:.2g}): their logarithms are dominated by the "
                f"eigenvalue floor {EIGEN_FLOOR:g} and the distances collapse. "
                "Shrink them, e.g. CopulaMatrices(shrinkage=0.1).",
                DegenerateModelWarning,
                stacklevel=3,
            )

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y, sample_weight=None):
        """Build one template per class and block.

        Parameters
        ----------
        X : ndarray of shape (n, n_blocks, a, b)
            Blocks of every training sample.
        y : array-like of shape (n,)
            Class labels.
        sample_weight : array-like of shape (n,), default=None
            Non-negative weight of every sample in its class template.

        Returns
        -------
        self : NearestTemplate
        """
        X = self._stack(X, reset=True)
        self.classes_, y_encoded = encode_sequence_labels(self, y, X.shape[0])
        weights = class_weights(sample_weight, y_encoded, self.classes_)
        self.metric_, self.t_ = self.metric, _check_t(self.t)
        self.block_weights_ = _weights(self.block_weights, X.shape[1], "block_weights")
        self._check_spd(X)
        self.templates_ = class_templates(
            X, y_encoded, len(self.classes_), weights, metric=self.metric_
        )
        return self

    def _distances(self, X):
        check_is_fitted(self)
        X = self._stack(X, reset=False)
        return METRICS[self.metric_][1](
            X, self.templates_, self.t_, self.block_weights_
        )

    def leave_one_out_distances(self, X, y, sample_weight=None):
        """Distance of every training sample to its class template without it.

        Closed form (linear in the samples) for the arithmetic templates of
        ``"tnorm"`` and ``"minkowski"``; the Frechet means of the SPD metrics
        are rebuilt once per sample.

        Parameters
        ----------
        X : ndarray of shape (n, n_blocks, a, b)
            The training blocks (the templates are rebuilt from them).
        y : array-like of shape (n,)
            Their labels, classes of ``classes_``.
        sample_weight : array-like of shape (n,), default=None
            The weights of ``fit``.

        Returns
        -------
        distances : ndarray of shape (n,)
            ``inf`` for the only sample of positive weight of its class.
        """
        check_is_fitted(self)
        return training_leave_one_out_distances(
            self.classes_,
            self._stack(X, reset=False),
            y,
            sample_weight,
            metric=self.metric_,
            t=self.t_,
            block_weights=self.block_weights_,
        )

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.three_d_array = True
        return tags


def template_leave_one_out_distances(estimator, X, y, sample_weight=None):
    """Leave-one-out distances of a fitted template estimator or pipeline.

    A Pipeline transforms ``X`` through its fitted steps before the last
    (``pipe[:-1]``), whose ``leave_one_out_distances`` then takes the result,
    through nested Pipelines and fitted searches (their
    ``best_estimator_``) alike; any other estimator is asked directly.

    Parameters
    ----------
    estimator : estimator
        A fitted template estimator, or a Pipeline or search ending with one.
    X : collection of motions
        Its training input.
    y : array-like of shape (n,)
        Its training labels.
    sample_weight : array-like of shape (n,), default=None
        Its training weights.

    Returns
    -------
    distances : ndarray of shape (n,)

    Raises
    ------
    TypeError
        If no estimator on the way has ``leave_one_out_distances``.

    Examples
    --------
    >>> import numpy as np
    >>> from sklearn.pipeline import make_pipeline
    >>> from skcopula import CopulaMatrices, NearestTemplate
    >>> from skcopula.nearest import template_leave_one_out_distances
    >>> X = np.random.default_rng(0).normal(size=(6, 20, 3))
    >>> pipe = make_pipeline(CopulaMatrices(), NearestTemplate()).fit(X, [0, 0, 0, 1, 1, 1])
    >>> template_leave_one_out_distances(pipe, X, [0, 0, 0, 1, 1, 1]).shape
    (6,)
    """
    holder, Xt = through_steps(estimator, X, "leave_one_out_distances")
    if holder is None:
        raise TypeError(
            "template_leave_one_out_distances needs a template estimator (with "
            "leave_one_out_distances), or a Pipeline or search ending with one; "
            f"got {type(final_estimator(estimator)).__name__}."
        )
    return holder.leave_one_out_distances(Xt, y, sample_weight)


# Re-exported: 0.2.0 defined DistanceFusion here (its pickles name this path).
# Last, because skcopula.fusion imports the protocol above.
from .fusion import DistanceFusion  # noqa: E402
