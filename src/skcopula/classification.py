"""The paper's classifier: nearest motion template of copula dependence."""

from numbers import Integral, Real

import numpy as np
from joblib import Parallel, delayed
from sklearn.base import BaseEstimator, ClassifierMixin, _fit_context
from sklearn.preprocessing import LabelEncoder
from sklearn.utils._param_validation import Interval, StrOptions
from sklearn.utils.extmath import softmax
from sklearn.utils.validation import _check_sample_weight, check_is_fitted

from ._sequences import check_sequence_labels, validate_motions
from .dependence import MEASURES, dependence_matrix
from .distances import template_thresholds, tnorm_distances

__all__ = ["CopulaTemplateClassifier", "weighted_templates"]


def weighted_templates(matrices, y_encoded, n_classes, sample_weight=None):
    """Weighted mean of the dependence matrices of each class (eq. 9).

    Parameters
    ----------
    matrices : ndarray of shape (n_motions, m, m)
        Dependence matrix of every training motion.
    y_encoded : ndarray of shape (n_motions,)
        Class index of every motion, in ``range(n_classes)``.
    n_classes : int
        Number of classes.
    sample_weight : ndarray of shape (n_motions,), default=None
        Non-negative weight of every motion; None weighs all equally.

    Returns
    -------
    templates : ndarray of shape (n_classes, m, m)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.classification import weighted_templates
    >>> M = np.array([np.eye(2), np.ones((2, 2)), np.ones((2, 2))])
    >>> weighted_templates(M, np.array([0, 0, 1]), 2, np.array([1.0, 3.0, 1.0]))[0]
    array([[1.  , 0.75],
           [0.75, 1.  ]])
    """
    n = matrices.shape[0]
    weights = np.ones(n) if sample_weight is None else np.asarray(sample_weight)
    onehot = np.zeros((n_classes, n))
    onehot[y_encoded, np.arange(n)] = weights
    totals = onehot.sum(axis=1)
    flat = onehot @ matrices.reshape(n, -1) / totals[:, np.newaxis]
    return flat.reshape(n_classes, *matrices.shape[1:])


def _labels_with_unknown(labels, reject, unknown):
    """Replace rejected labels by ``unknown`` without coercing types."""
    if not reject.any():
        return labels
    numeric_classes = labels.dtype.kind in "iufb"
    numeric_unknown = isinstance(unknown, Real) and not isinstance(unknown, bool)
    if numeric_classes == numeric_unknown:
        return np.where(reject, unknown, labels)
    out = labels.astype(object)
    out[reject] = unknown
    return out


class CopulaTemplateClassifier(ClassifierMixin, BaseEstimator):
    """Nearest template of copula dependence matrices (the paper's method).

    Every motion becomes the matrix of pairwise dependence between its
    channels (Spearman's rho of the bivariate empirical copula by default).
    A class is the weighted mean of its training matrices, its *template*
    (eq. 9). A motion is recognised as the class of the nearest template
    under the t-norm distance (eq. 10). With ``alpha`` set, a motion whose
    least distance exceeds its template's threshold ``sum |p_ij| / alpha``
    (eq. 11) is not recognised and gets ``unknown_label``.

    Parameters
    ----------
    measure : {"spearman", ...}, default="spearman"
        Dependence measure; any name of :data:`skcopula.dependence.MEASURES`.
    t : float, default=2.0
        Order of the t-norm distance, ``t >= 1``; ``numpy.inf`` is the
        maximum norm.
    alpha : float, default=None
        Threshold divisor of eq. 11 (the paper uses 10). None recognises
        every motion as its nearest template (closed-set recognition).
    unknown_label : int, str or "auto", default="auto"
        Label given to rejected motions. ``"auto"`` is -1 for numeric classes
        and ``"unknown"`` otherwise. It must not be one of the classes.
    n_jobs : int, default=None
        Number of joblib workers computing dependence matrices; None means 1
        unless in a :func:`joblib.parallel_config` context.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        Class labels, sorted.
    templates_ : ndarray of shape (n_classes, n_features_in_, n_features_in_)
        Motion template of every class.
    thresholds_ : ndarray of shape (n_classes,)
        Threshold of every template (eq. 11); ``inf`` when ``alpha`` is None.
    unknown_label_ : int or str
        The label given to rejected motions.
    n_features_in_ : int
        Number of channels.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.

    See Also
    --------
    skcopula.LowPassResampler : The paper's pre-processing.
    skcopula.dependence.spearman_matrix : The dependence engine.

    Notes
    -----
    ``score`` is the recognition rate: a rejected motion counts as wrong
    (unless its true label is ``unknown_label_``, as in open-set protocols).

    References
    ----------
    The method of *Human Hand Motion Recognition Using Empirical Copula*,
    Section III, equations 9-11.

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
        *,
        measure="spearman",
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

    def _matrices(self, motions):
        """Dependence matrix of every motion, ``(n, m, m)``."""
        n_jobs = self.n_jobs
        if n_jobs is None or n_jobs == 1 or len(motions) < 2:
            return dependence_matrix(motions, measure=self.measure)
        n_chunks = min(len(motions), 4 * abs(n_jobs))
        bounds = np.linspace(0, len(motions), n_chunks + 1).astype(int)
        parts = Parallel(n_jobs=n_jobs)(
            delayed(dependence_matrix)(motions[a:b], measure=self.measure)
            for a, b in zip(bounds[:-1], bounds[1:], strict=True)
            if b > a
        )
        return np.concatenate(parts)

    def _resolve_unknown_label(self):
        label = self.unknown_label
        if isinstance(label, str) and label == "auto":
            label = -1 if self.classes_.dtype.kind in "iufb" else "unknown"
        if np.any(self.classes_ == np.asarray(label, dtype=object)):
            raise ValueError(
                f"unknown_label={label!r} is one of the classes {list(self.classes_)}; "
                "choose a label no training motion has."
            )
        return label

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y, sample_weight=None):
        """Build one template per class from the training motions.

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
        motions = validate_motions(self, X, reset=True)
        y = check_sequence_labels(y, len(motions))
        encoder = LabelEncoder()
        y_encoded = encoder.fit_transform(y)
        self.classes_ = encoder.classes_
        if self.classes_.shape[0] < 2:
            raise ValueError(
                f"y holds one class only ({self.classes_[0]!r}); at least two "
                "classes are needed to recognise anything."
            )
        self.unknown_label_ = self._resolve_unknown_label()
        weights = _check_sample_weight(
            sample_weight, np.empty(len(motions)), ensure_non_negative=True
        )
        totals = np.bincount(y_encoded, weights=weights, minlength=len(self.classes_))
        if np.any(totals <= 0):
            empty = self.classes_[totals <= 0]
            raise ValueError(
                f"sample_weight sums to zero for class(es) {list(empty)}; every "
                "class needs a positive total weight to have a template."
            )
        matrices = self._matrices(motions)
        self.templates_ = weighted_templates(
            matrices, y_encoded, len(self.classes_), weights
        )
        if self.alpha is None:
            self.thresholds_ = np.full(len(self.classes_), np.inf)
        else:
            self.thresholds_ = template_thresholds(self.templates_, self.alpha)
        return self

    def _distances(self, X):
        check_is_fitted(self)
        motions = validate_motions(self, X, reset=False)
        return tnorm_distances(self._matrices(motions), self.templates_, self.t)

    def transform(self, X):
        """Distance of every motion to every template (eq. 10).

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

        Returns
        -------
        distances : ndarray of shape (n_motions, n_classes)
        """
        return self._distances(X)

    def decision_function(self, X):
        """Minus the distance of every motion to every template.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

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

        These are not calibrated probabilities: they are a monotone map of
        the distances that sums to one over the classes, and they ignore the
        rejection threshold.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

        Returns
        -------
        proba : ndarray of shape (n_motions, n_classes)
        """
        return softmax(-self._distances(X))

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
        nearest = distances.argmin(axis=1)
        labels = self.classes_[nearest]
        least = distances[np.arange(len(nearest)), nearest]
        return _labels_with_unknown(
            labels, least > self.thresholds_[nearest], self.unknown_label_
        )

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.two_d_array = False
        tags.input_tags.three_d_array = True
        return tags
