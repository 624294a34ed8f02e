"""Nearest motion template of copula dependence: the paper's classifier.

:class:`CopulaTemplateClassifier` is the method of Section III of the paper
and nothing more: one dependence matrix per motion (Spearman's rho of the
bivariate empirical copula, eq. 5-8), the weighted mean per class as
template (eq. 9), the t-norm distance (eq. 10) and the optional threshold of
eq. 11. What goes beyond the paper is composed from pieces instead
(:class:`skcopula.CopulaMatrices`, :class:`skcopula.MarginalQuantiles`,
:class:`skcopula.NearestTemplate`, :class:`skcopula.DistanceFusion`).
"""

from numbers import Integral, Real

import numpy as np
from sklearn.base import BaseEstimator
from sklearn.utils.metaestimators import available_if
from sklearn.utils.validation import check_is_fitted

from ._compat import Interval, MotionInputMixin, StrOptions, _fit_context
from ._labels import encode_sequence_labels
from ._segments import map_chunks
from ._sequences import motion_slices, validate_motions
from ._unknown import nearest_labels, resolve_unknown_label
from .dependence import MEASURES, _dependence_validated
from .distances import _check_t, template_thresholds, tnorm_distances
from .nearest import TemplateClassifierMixin
from .rejection import OpenSetMixin, model_can_reject
from .templates import (
    class_weights,
    training_leave_one_out_distances,
    weighted_templates,
)

__all__ = ["CopulaTemplateClassifier"]

#: Largest size (bytes) of the dependence matrices of one block of motions in
#: predict (64 MiB: 19k motions of 21 channels, 93 of 300).
_BLOCK_BYTES = 64 * 2**20


class CopulaTemplateClassifier(
    MotionInputMixin, OpenSetMixin, TemplateClassifierMixin, BaseEstimator
):
    """Nearest template of copula dependence matrices (the paper's method).

    Every motion becomes the matrix of pairwise dependence between its
    channels (Spearman's rho of the bivariate empirical copula by default).
    A class is the weighted mean of its training matrices, its *template*
    (eq. 9). A motion is recognised as the class of the nearest template
    under the t-norm distance (eq. 10). With ``alpha`` set, a motion whose
    least distance exceeds its template's threshold ``sum |p_ij| / alpha``
    (eq. 11) is not recognised and gets ``unknown_label``. The defaults are
    the paper's configuration.

    Parameters
    ----------
    measure : str, default="spearman"
        Dependence measure, a name of :data:`skcopula.dependence.MEASURES`
        (the paper's is Spearman's rho; it names the three others).
    t : float, default=2.0
        Order of the t-norm distance, ``t >= 1``; ``numpy.inf`` is the
        maximum norm. Any finite ``t`` is computed stably.
    alpha : float or None, default=None
        Threshold divisor of eq. 11 (the paper uses 10). None recognises
        every motion as its nearest template (closed set). Thresholds learned
        from the training distances are
        :class:`skcopula.rejection.OpenSetClassifier`.
    unknown_label : int, str or "auto", default="auto"
        Label given to rejected motions. ``"auto"`` is -1 for numeric classes
        (one less than the least class if -1 is a class) and ``"unknown"``
        otherwise (with underscores appended while it is a class). With
        ``alpha`` set an explicit label must not be one of the classes; with
        ``alpha=None`` nothing is rejected and any label is accepted.
    n_jobs : int, default=None
        Threads computing the dependence matrices of chunks of motions; None
        means 1 unless in a :func:`joblib.parallel_config` context. Batches
        too small to share are computed serially. The result does not depend
        on it.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        Class labels, sorted.
    templates_ : ndarray of shape (n_classes, n_features_in_, n_features_in_)
        The motion template of every class (eq. 9).
    thresholds_ : ndarray of shape (n_classes,)
        Threshold of every template (eq. 11); ``inf`` when ``alpha`` is None.
    measure_ : str
        The dependence measure.
    t_ : float
        The order of the distance.
    alpha_ : float or None
        The threshold divisor (``alpha``).
    unknown_label_ : int or str
        The label given to rejected motions (only ever given with ``alpha``).
    n_features_in_ : int
        Number of channels.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.

    See Also
    --------
    skcopula.LowPassResampler : The paper's pre-processing.
    skcopula.dependence.spearman_matrix : The dependence engine.
    skcopula.NearestTemplate : The same idea on any stack of blocks.

    Notes
    -----
    With ``alpha`` set the classifier follows the package's open-set
    convention (:class:`skcopula.rejection.OpenSetMixin`): ``score`` is the
    open-set accuracy (a rejected motion of a class not in ``classes_``
    counts as right, a rejected known motion as wrong; with ``alpha=None``
    the plain accuracy), ``predict_proba`` and ``decision_function`` are
    given a known class (they ignore the thresholds) and ``unknown_score``
    exists. The paper's recognition rate, where every rejection is wrong, is
    :func:`skcopula.metrics.recognition_rate`. Every parameter is
    resolved in ``fit``: ``set_params`` after ``fit`` changes no output
    until the next ``fit`` (``n_jobs`` changes only the speed).

    References
    ----------
    The method of *Human Hand Motion Recognition Using Empirical Copula*,
    Section III, equations 5-11.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import CopulaTemplateClassifier
    >>> rng = np.random.default_rng(0)
    >>> base = rng.normal(size=(40, 3))
    >>> together = np.column_stack([base[:, 0], base[:, 0], base[:, 1]])
    >>> apart = np.column_stack([base[:, 0], -base[:, 0], base[:, 2]])
    >>> clf = CopulaTemplateClassifier().fit([together, apart], ["together", "apart"])
    >>> clf.predict([together + 0.1 * rng.normal(size=(40, 3))])
    array(['together'], dtype='<U8')
    """

    _parameter_constraints: dict = {
        "measure": [StrOptions(set(MEASURES))],
        "t": [Interval(Real, 1, None, closed="both")],
        "alpha": [Interval(Real, 0, None, closed="neither"), None],
        "unknown_label": [Integral, str],
        "n_jobs": [Integral, None],
    }

    def __init__(
        self,
        measure="spearman",
        *,
        t=2.0,
        alpha=None,
        unknown_label="auto",
        n_jobs=None,
    ):
        self.measure = measure
        self.t = t
        self.alpha = alpha
        self.unknown_label = unknown_label
        self.n_jobs = n_jobs

    def _dependence(self, motions, measure):
        """Dependence matrices of validated motions, chunks of them in threads."""
        return map_chunks(
            lambda part: _dependence_validated(part, measure), motions, self.n_jobs
        )

    def _matrices(self, X, *, reset):
        """Validate the motions (once) and compute their dependence matrices."""
        motions = validate_motions(self, X, reset=reset)
        return self._dependence(motions, self.measure if reset else self.measure_)

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y, sample_weight=None):
        """Build one template per class from the training motions (eq. 9).

        Parameters
        ----------
        X : collection of motions
            A 3-D array ``(n_motions, n_frames, n_channels)`` or a list of
            2-D motions (arrays or DataFrames); lengths may differ.
        y : array-like of shape (n_motions,)
            Class labels (integers or strings).
        sample_weight : array-like of shape (n_motions,), default=None
            Non-negative weight of every motion in its class template (the
            ``w`` of eq. 9). None weighs all motions equally.

        Returns
        -------
        self : CopulaTemplateClassifier
            The fitted classifier.
        """
        matrices = self._matrices(X, reset=True)
        self.classes_, y_encoded = encode_sequence_labels(self, y, len(matrices))
        weights = class_weights(sample_weight, y_encoded, self.classes_)
        self.measure_, self.t_ = self.measure, _check_t(self.t)
        self.alpha_ = None if self.alpha is None else float(self.alpha)
        self.unknown_label_ = resolve_unknown_label(
            self.unknown_label, self.classes_, can_reject=self.alpha_ is not None
        )
        self.templates_ = weighted_templates(
            matrices, y_encoded, len(self.classes_), weights
        )
        self.thresholds_ = (
            np.full(len(self.classes_), np.inf)
            if self.alpha_ is None
            else template_thresholds(self.templates_, self.alpha_)
        )
        return self

    def _distances(self, X):
        """Distances to the templates, the matrices a block of motions at a time.

        A block's matrices take at most ``_BLOCK_BYTES`` (one motion at
        least), so predict never holds the matrices of all motions (as large
        as the input when there are as many channels as frames); every
        distance depends on its own motion only, so the blocks change no value.
        """
        check_is_fitted(self)
        motions = validate_motions(self, X, reset=False)
        m = self.templates_.shape[1]
        out = np.empty((len(motions), len(self.templates_)))
        for block in motion_slices(len(motions), 8 * m * m, _BLOCK_BYTES):
            part = self._dependence(motions[block], self.measure_)
            out[block] = tnorm_distances(part, self.templates_, self.t_)
        return out

    def predict(self, X):
        """Recognise every motion as the class of its nearest template.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

        Returns
        -------
        labels : ndarray of shape (n_motions,)
            The class of the nearest template, or ``unknown_label_`` where
            ``alpha`` is set and that distance exceeds the template's
            threshold.
        """
        distances = self._distances(X)
        if not self._can_reject():
            return nearest_labels(distances, self.classes_)
        return nearest_labels(
            distances, self.classes_, self.thresholds_, self.unknown_label_
        )

    def _can_reject(self):
        alpha = self.alpha_ if hasattr(self, "alpha_") else self.alpha
        return alpha is not None

    @available_if(model_can_reject)
    def unknown_score(self, X):
        """Least distance over its template's threshold (eq. 11); with ``alpha``.

        Above 1 the motion is rejected. Available only when the classifier
        can reject (``alpha`` set).

        Parameters
        ----------
        X : collection of motions
            Motions to score.

        Returns
        -------
        scores : ndarray of shape (n_motions,)
            Higher is more unknown.
        """
        distances = self._distances(X)
        nearest = distances.argmin(axis=1)
        least = distances[np.arange(len(nearest)), nearest]
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = least / self.thresholds_[nearest]
        # A zero threshold (a template of zeros): rejected if above it.
        return np.where(
            self.thresholds_[nearest] > 0, ratio, np.where(least > 0, np.inf, 0.0)
        )

    def leave_one_out_distances(self, X, y, sample_weight=None):
        """Distance of every training motion to its class template without it.

        In closed form (linear in the motions): the template without motion
        ``i`` of weight ``w_i`` in a class of total weight ``W`` is ``(W P -
        w_i U_i) / (W - w_i)``, at a distance ``W / (W - w_i) * D_t(U_i, P)``.

        Parameters
        ----------
        X : collection of motions
            The training motions (the templates are rebuilt from them).
        y : array-like of shape (n_motions,)
            Their labels, classes of ``classes_``.
        sample_weight : array-like of shape (n_motions,), default=None
            The weights of ``fit``.

        Returns
        -------
        distances : ndarray of shape (n_motions,)
            ``inf`` for the only motion of positive weight of its class.
        """
        check_is_fitted(self)
        return training_leave_one_out_distances(
            self.classes_,
            self._matrices(X, reset=False)[:, np.newaxis],
            y,
            sample_weight,
            metric="tnorm",
            t=self.t_,
            block_weights=np.ones(1),
        )
