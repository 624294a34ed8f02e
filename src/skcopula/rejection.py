"""Open-set rejection calibrated to a stated false-rejection rate.

:class:`OpenSetClassifier` wraps any classifier (a template classifier, a
:class:`~sklearn.pipeline.Pipeline` ending in one, or any scikit-learn
classifier with ``decision_function``) and rejects a motion whose score to
its nearest class is beyond that class's threshold. The thresholds are set
on *held-out* scores of the training motions, so that about ``reject_rate``
of the motions of known classes are rejected: the rate is the parameter,
not a divisor whose effect depends on the distance (the paper's eq. 11).
"""

import warnings
from numbers import Integral, Real

import numpy as np
from scipy.sparse import issparse
from sklearn.base import BaseEstimator, ClassifierMixin, MetaEstimatorMixin, clone
from sklearn.model_selection import StratifiedKFold, check_cv
from sklearn.utils import get_tags
from sklearn.utils.metadata_routing import (
    MetadataRouter,
    MethodMapping,
    get_routing_for_object,
    process_routing,
)
from sklearn.utils.metaestimators import available_if
from sklearn.utils.validation import check_is_fitted

from ._compat import (
    HasMethods,
    Interval,
    StrOptions,
    _check_method_params,
    _fit_context,
    _num_samples,
    _raise_for_params,
    _routing_enabled,
    _safe_indexing,
)
from ._covariance import class_locations
from ._labels import check_sequence_labels
from ._persistence import VersionedPickleMixin
from ._pipelines import final_estimator, fit_kwargs, through_steps
from ._scores import rejection_matrix, score_matrix
from ._unknown import open_set_correct, resolve_unknown_label, with_unknown

__all__ = ["OpenSetClassifier", "OpenSetMixin"]


class OpenSetMixin:
    """The open-set convention of every estimator that can reject a motion.

    * ``score`` is the open-set accuracy: a motion of a class of
      ``classes_`` is right when it is predicted as its class (rejecting it
      is wrong); a motion of any other class is right when it is rejected
      (:func:`skcopula.metrics.open_set_accuracy`). A search scored
      by default therefore tunes the rejection. When the fitted model cannot
      reject, it is the plain accuracy.
    * ``predict_proba`` and ``decision_function`` are those of the class
      *given* that the motion is of a known class: they ignore the
      rejection, and ``predict`` is their argmax wherever it rejects nothing.
    * ``unknown_score`` (higher is more unknown, above 1 rejected) exists
      exactly when the model can reject (``sklearn.utils.metaestimators.available_if``).

    An estimator using it defines ``_can_reject()`` (from the fitted state
    when fitted, else from the parameters) and ``unknown_label_``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import CopulaTemplateClassifier
    >>> rng = np.random.default_rng(0)
    >>> X = rng.normal(size=(6, 30, 3))
    >>> clf = CopulaTemplateClassifier(alpha=1e6).fit(X, [0, 0, 0, 1, 1, 1])
    >>> clf.predict(X[:2])  # far beyond the tiny thresholds: rejected
    array([-1, -1])
    >>> clf.score(X[:2], [7, 7])  # motions of an unseen class, rejected: right
    1.0
    >>> hasattr(CopulaTemplateClassifier(), "unknown_score")
    False
    """

    def score(self, X, y, sample_weight=None):
        """Open-set accuracy: right class for known motions, rejection for others.

        Parameters
        ----------
        X : collection of motions
            Test motions, of known classes and possibly of others.
        y : array-like of shape (n_motions,)
            Their true labels (classes never trained included).
        sample_weight : array-like of shape (n_motions,), default=None
            Weights of the motions.

        Returns
        -------
        score : float
            In ``[0, 1]``; the accuracy when the model cannot reject.
        """
        y = check_sequence_labels(y, _num_samples(X), estimator=self)
        y_pred = self.predict(X)
        label = self.unknown_label_ if self._can_reject() else None
        if label is not None and label in self.classes_.tolist():
            label = None  # allowed only where nothing is rejected (reject_rate=0)
        correct = open_set_correct(y, y_pred, self.classes_, label)
        return float(np.average(correct, weights=sample_weight))


def model_can_reject(estimator):
    """``available_if`` check of ``unknown_score``: whether the model can reject."""
    return estimator._can_reject()


def _estimator_has(name):
    """``available_if`` check: the (fitted, else given) estimator has ``name``."""
    return lambda self: hasattr(
        self.estimator_ if hasattr(self, "estimator_") else self.estimator, name
    )


def _plain_array_like(X):
    """An array-like that is not an ndarray (whose subclass is kept), nor a
    list of motions, nor a DataFrame (indexed by rows as it is)."""
    return (
        hasattr(X, "__array__")
        and not isinstance(X, np.ndarray | list)
        and not hasattr(X, "iloc")
    )


def _offset(scores):
    """Zero point of the unknown score: 0, or the least score if negative."""
    finite = scores[np.isfinite(scores)]
    return min(0.0, float(finite.min())) if finite.size else 0.0


class OpenSetClassifier(
    VersionedPickleMixin,
    OpenSetMixin,
    MetaEstimatorMixin,
    ClassifierMixin,
    BaseEstimator,
):
    """Reject motions of unknown classes at a stated false-rejection rate.

    The wrapped classifier is fitted as usual. Every motion gets a score to
    every class, lower being closer: the distances of a template classifier
    (its ``transform``), or minus ``decision_function`` otherwise. A motion
    is recognised as the class of its least score, and rejected (given
    ``unknown_label_``) when that score exceeds the class's threshold. The
    thresholds are set on *held-out* scores of the training motions (each
    to its own class, by a model that did not see it), one per class, so
    that about ``reject_rate`` of the motions of known classes are rejected.

    Parameters
    ----------
    estimator : classifier or Pipeline ending in one
        The classifier to wrap; cloned in ``fit``. It needs a ``transform``
        returning one distance per class (template classifiers) or a
        ``decision_function``.
    reject_rate : float in [0, 1), default=0.05
        Fraction of motions of known classes that may be rejected, the
        false-rejection rate a user accepts. 0 rejects nothing: every
        threshold is ``inf`` and the predictions are the wrapped
        classifier's closed-set predictions.
    unknown_label : int, str or "auto", default="auto"
        Label of a rejected motion. ``"auto"`` is -1 for numeric classes
        (one less than the least class if -1 is a class) and ``"unknown"``
        otherwise (with underscores appended while it is a class). A label
        that is one of the classes is refused unless ``reject_rate=0``.
    cv : int, cross-validation generator or iterable, default=5
        Inner cross-validation giving the held-out scores when the
        classifier has no leave-one-out distances: an int is the most folds
        of a :class:`~sklearn.model_selection.StratifiedKFold` (see Notes),
        anything else is used as scikit-learn's ``cv`` parameters are.
    min_class_size : int, default=5
        Held-out scores a class needs for a scale (or location) of its own.
    threshold_rule : {"auto", "scale", "location"}, default="auto"
        How a class's threshold follows its held-out scores: ``"scale"``
        multiplies the class's median score (from zero, or from the least
        score when some are negative) by a common factor, for distances;
        ``"location"`` adds a common deviation to the class's median score,
        for scores with an arbitrary zero such as decisions. ``"auto"`` is
        ``"scale"`` when no held-out score is negative, ``"location"``
        otherwise.

    Attributes
    ----------
    estimator_ : estimator
        The wrapped classifier fitted on all the training motions.
    classes_ : ndarray of shape (n_classes,)
        Class labels, those of ``estimator_``.
    unknown_label_ : int or str
        Label given to rejected motions.
    thresholds_ : ndarray of shape (n_classes,)
        Threshold of every class on its score; ``inf`` when
        ``reject_rate=0``.
    threshold_rule_ : {"scale", "location"}
        The rule used (``threshold_rule`` with ``"auto"`` resolved).
    class_scales_ : ndarray of shape (n_classes,)
        Scale of every class: with the scale rule, the median of its
        held-out scores above ``score_offset_`` (or of all classes' when it
        has too few); with the location rule, the pooled median absolute
        deviation of the held-out scores from their class's median, the
        same for every class.
    threshold_sources_ : ndarray of shape (n_classes,), dtype=object
        Where every scale comes from: ``"class"`` (its own held-out
        scores), ``"pooled"`` (all classes' held-out scores) or
        ``"nearest_other"`` (the one-motion fallback, see Notes).
    held_out_scores_ : ndarray of shape (n_motions,)
        Held-out score of every training motion to its own class; NaN where
        there is none (a class of one motion, a motion of zero weight).
    score_offset_ : float
        Zero point of :meth:`unknown_score`: 0 for non-negative scores
        (distances), else the least held-out (or training) score.

    See Also
    --------
    skcopula.metrics.unknown_score : Unknown-ness of any fitted model.
    skcopula.model_selection.HeldOutClassSplit : The open-set protocol.

    Notes
    -----
    Held-out scores: ``leave_one_out_unknown_distances(Z, y)`` when the
    final estimator has it and ``unknown_distances(Z)``
    (:class:`~skcopula.CopulaRecognizer`; the latter is then the score
    compared with the threshold); else ``leave_one_out_distances(Z, y,
    sample_weight=None)`` (template classifiers), ``Z`` the motions
    transformed by the steps before it; else an inner
    :class:`~sklearn.model_selection.StratifiedKFold` of ``min(cv, n)``
    folds, ``n`` the size of the smallest class of two motions or more,
    scoring every held-out motion against its own class. A class of one
    motion has no held-out score. Medians and quantiles are unweighted.

    The scale rule: with ``s_k`` the median of class ``k``'s held-out scores
    (of all classes' when it has fewer than ``min_class_size``), the
    threshold is ``q s_k``, ``q`` the ``1 - reject_rate`` quantile of every
    held-out score divided by its class's scale, at Weibull's position
    (``numpy.quantile(..., method="weibull")``). The location rule: with
    ``m_k`` the class's median and ``d`` the median of ``|s - m_k|`` over
    every held-out score ``s``, the threshold is ``m_k + q d``, ``q`` the
    same quantile of every ``(s - m_k) / d``; :meth:`unknown_score` is then
    ``1 + (s - threshold) / d``.

    With no held-out score at all (one training motion per class), the
    threshold of class ``k`` is the least score of its training motions to
    any *other* class (for a template classifier, the distance from its
    template to the nearest other one), whatever ``reject_rate`` above 0.

    The class of a motion is that of its least score: the wrapped
    classifier's ``predict`` for template classifiers and for classifiers
    predicting the largest ``decision_function``. A rejection the wrapped
    classifier does itself (e.g. its own ``alpha``) is not used.

    Examples
    --------
    >>> import numpy as np
    >>> from sklearn.linear_model import LogisticRegression
    >>> from skcopula.rejection import OpenSetClassifier
    >>> rng = np.random.default_rng(0)
    >>> X = np.concatenate([rng.normal(c, 1.0, size=(40, 2)) for c in (0, 6)])
    >>> y = np.repeat([0, 1], 40)
    >>> clf = OpenSetClassifier(LogisticRegression(), reject_rate=0.1).fit(X, y)
    >>> clf.predict([[0.0, 0.0], [6.0, 6.0], [3.0, 3.0]])
    array([ 0,  1, -1])
    >>> round(float(np.mean(clf.predict(X) == -1)), 2) <= 0.15
    True
    """

    _parameter_constraints: dict = {
        "estimator": [HasMethods(["fit", "predict"])],
        "reject_rate": [Interval(Real, 0, 1, closed="left")],
        "unknown_label": [Integral, str],
        "cv": [Interval(Integral, 2, None, closed="left"), "cv_object"],
        "min_class_size": [Interval(Integral, 1, None, closed="left")],
        "threshold_rule": [StrOptions({"auto", "scale", "location"})],
    }

    def __init__(
        self, estimator, *, reject_rate=0.05, unknown_label="auto", cv=5,
        min_class_size=5, threshold_rule="auto",
    ):  # fmt: skip
        self.estimator = estimator
        self.reject_rate = reject_rate
        self.unknown_label = unknown_label
        self.cv = cv
        self.min_class_size = min_class_size
        self.threshold_rule = threshold_rule

    # ------------------------------------------------------------------
    # fit

    def _leave_one_out_scores(
        self, X, y_encoded, sample_weight, method="leave_one_out_distances"
    ):
        """Held-out scores from the final step's leave-one-out distances."""
        final, Z = through_steps(self.estimator_, X)
        y = self.classes_[y_encoded]
        kwargs = {} if sample_weight is None else {"sample_weight": sample_weight}
        scores = np.asarray(getattr(final, method)(Z, y, **kwargs), float)
        if scores.shape != y_encoded.shape:
            raise ValueError(
                f"{type(final).__name__}.{method} returned shape "
                f"{scores.shape}; one distance per training motion "
                f"{y_encoded.shape} was expected."
            )
        return scores

    def _cross_validated_scores(self, X, y_encoded, fit_params, split_params):
        """Held-out scores from an inner stratified cross-validation.

        ``fit_params`` are the wrapped estimator's (of all the motions),
        indexed by every fold; ``split_params`` the splitter's (``groups``).
        """
        n_classes = self.classes_.size
        counts = np.bincount(y_encoded, minlength=n_classes)
        if counts.max() < 2:
            return np.full(y_encoded.shape, np.nan)
        if isinstance(self.cv, Integral):
            cv = StratifiedKFold(int(min(self.cv, counts[counts >= 2].min())))
        else:
            cv = check_cv(self.cv, y_encoded, classifier=True)
        scores = np.full(y_encoded.shape, np.nan)
        with warnings.catch_warnings():
            # A class of one motion is expected here: it gets no score.
            warnings.filterwarnings("ignore", "The least populated class", Warning)
            folds = list(cv.split(np.zeros(y_encoded.size), y_encoded, **split_params))
        for train, test in folds:
            model = clone(self.estimator)
            model.fit(
                _safe_indexing(X, train),
                self.classes_[y_encoded[train]],
                **_check_method_params(X, fit_params, train),
            )
            fold_classes = np.searchsorted(self.classes_, model.classes_)
            S = score_matrix(model, _safe_indexing(X, test), fold_classes.size)
            column = np.full(n_classes, -1)
            column[fold_classes] = np.arange(fold_classes.size)
            own = column[y_encoded[test]]
            has = own >= 0
            scores[test[has]] = S[np.flatnonzero(has), own[has]]
        return scores

    def _thresholds(self, X, held_out, y_encoded):
        """Thresholds, unknown-score units, class scales and their sources."""
        n_classes = self.classes_.size
        finite = np.isfinite(held_out)
        self.threshold_rule_ = self.threshold_rule
        if self.threshold_rule == "auto":
            signed = finite.any() and held_out[finite].min() < 0
            self.threshold_rule_ = "location" if signed else "scale"
        self._unknown_offsets = None
        if not finite.any():
            S = self._scores(X)[1]
            S[np.arange(S.shape[0]), y_encoded] = np.inf
            nearest_other = np.full(n_classes, np.inf)
            np.minimum.at(nearest_other, y_encoded, S.min(axis=1))
            self.score_offset_ = _offset(S)
            span = nearest_other - self.score_offset_
            sources = np.full(n_classes, "nearest_other", object)
            thresholds = np.inf * span if self.reject_rate == 0 else nearest_other
            return thresholds, span, span, sources
        if self.threshold_rule_ == "location":
            return self._location_thresholds(held_out, y_encoded)
        # Scores above the zero point; a class's scale is their median.
        o = self.score_offset_
        above = held_out[finite] - o
        labels = y_encoded[finite]
        pooled_scale = np.median(above)
        scales = np.full(n_classes, pooled_scale if pooled_scale > 0 else 1.0)
        sources = np.full(n_classes, "pooled", object)
        for k in range(n_classes):
            own = above[labels == k]
            if own.size >= self.min_class_size and np.median(own) > 0:
                scales[k] = np.median(own)
                sources[k] = "class"
        # Weibull position p (n + 1): a new score exceeds it with probability
        # 1 - p when the scores are exchangeable (numpy's default, p (n - 1)
        # + 1, with (n (1 - p) + p) / (n + 1): 9% for 5% of 20 scores).
        q = np.quantile(
            above / scales[labels], 1.0 - self.reject_rate, method="weibull"
        )
        thresholds = o + q * scales
        if self.reject_rate == 0:
            thresholds = np.full(n_classes, np.inf)
        return thresholds, q * scales, scales, sources

    def _location_thresholds(self, held_out, y_encoded):
        """The location rule: class medians, one pooled spread and quantile."""
        n_classes = self.classes_.size
        locations, spread, own = class_locations(
            held_out, y_encoded, n_classes, self.min_class_size
        )
        finite = np.isfinite(held_out)
        shifted = (held_out[finite] - locations[y_encoded[finite]]) / spread
        rate = self.reject_rate if self.reject_rate > 0 else 0.0
        q = (
            np.quantile(shifted, 1.0 - rate, method="weibull")
            if rate > 0
            else shifted.max()
        )
        at = locations + q * spread
        # unknown_score = 1 + (s - threshold) / spread: the same unit per class.
        self._unknown_offsets = at - spread
        thresholds = at if self.reject_rate > 0 else np.full(n_classes, np.inf)
        sources = np.where(own, "class", "pooled").astype(object)
        return (
            thresholds,
            np.full(n_classes, spread),
            np.full(n_classes, spread),
            sources,
        )

    def _scores(self, X):
        """Class scores (for the class) and the scores a threshold applies to."""
        together = getattr(self.estimator_, "_decision_and_unknown", None)
        if together is not None and hasattr(self.estimator_, "_unknown_state"):
            # CopulaRecognizer: both from one pass of its views (half the
            # cost); the class scores are minus decision_function's, as below.
            decision, U = together(X)
            if decision.shape[1] == 2:
                binary = decision[:, 1] - decision[:, 0]
                decision = np.column_stack([-binary, binary])
            return -decision, U
        S = score_matrix(self.estimator_, X, self.classes_.size)
        U = rejection_matrix(self.estimator_, X)
        return S, (S if U is None else U)

    def _route_fit(self, sample_weight, fit_params):
        """The wrapped estimator's fit parameters, the weights its final step
        gets and the inner splitter's parameters.

        With metadata routing enabled (:func:`sklearn.set_config`), the
        parameters the wrapped estimator requested (``set_fit_request``) and
        those a splitter given as ``cv`` requests (``groups`` for
        ``GroupKFold``); otherwise ``sample_weight`` for the final step, the
        old way.
        """
        if _routing_enabled():
            if sample_weight is not None:
                fit_params = {"sample_weight": sample_weight, **fit_params}
            routed = process_routing(self, "fit", **fit_params)
            params = dict(routed.estimator.fit)
            has_splitter = not isinstance(self.cv, Integral)
            split = dict(routed.splitter.split) if has_splitter else {}
            final = final_estimator(self.estimator)
            wanted = get_routing_for_object(final).consumes("fit", ["sample_weight"])
            return params, (sample_weight if wanted else None), split
        _raise_for_params(fit_params, self, "fit")
        return fit_kwargs(self.estimator, sample_weight), sample_weight, {}

    def get_metadata_routing(self):
        """How ``fit`` routes metadata to the wrapped estimator.

        ``sample_weight`` and any other metadata the wrapped estimator (or a
        step of it) requests with ``set_fit_request`` reach its ``fit``, in
        the inner folds too; a splitter given as ``cv`` gets what its
        ``split`` requests (``groups``). See scikit-learn's metadata routing
        guide.

        Returns
        -------
        routing : sklearn.utils.metadata_routing.MetadataRouter
        """
        router = MetadataRouter(owner=self).add(
            estimator=self.estimator,
            method_mapping=MethodMapping().add(caller="fit", callee="fit"),
        )
        if not isinstance(self.cv, Integral):  # a splitter: groups and the like
            router.add(
                splitter=check_cv(self.cv, classifier=True),
                method_mapping=MethodMapping().add(caller="fit", callee="split"),
            )
        return router

    @_fit_context(prefer_skip_nested_validation=False)
    def fit(self, X, y, sample_weight=None, **fit_params):
        """Fit the wrapped classifier and the per-class thresholds.

        Parameters
        ----------
        X : collection of motions
            Whatever the wrapped estimator accepts (motions for skcopula's
            classifiers, a 2-D array for scikit-learn's).
        y : array-like of shape (n_motions,)
            Class labels.
        sample_weight : array-like of shape (n_motions,), default=None
            Weights passed to the final step's ``fit`` (and to its
            leave-one-out distances); a motion of zero weight gets no
            held-out score. With metadata routing enabled, they reach the
            wrapped estimator only where it requested them.
        **fit_params : dict
            Other metadata, routed to the wrapped estimator's ``fit`` (only
            with metadata routing enabled).

        Returns
        -------
        self : OpenSetClassifier
            The fitted classifier.
        """
        y = check_sequence_labels(y, _num_samples(X), estimator=self)
        # Rows of X are indexed in the inner folds: array-likes as arrays,
        # sparse matrices in a format with rows.
        if issparse(X):
            X = X.tocsr()
        elif _plain_array_like(X):
            X = np.asarray(X)
        if sample_weight is not None:
            sample_weight = np.asarray(sample_weight, dtype=np.float64)
        inner_params, final_weights, split_params = self._route_fit(
            sample_weight, fit_params
        )
        self.estimator_ = clone(self.estimator).fit(X, y, **inner_params)
        self.classes_ = np.asarray(self.estimator_.classes_)
        self.unknown_label_ = resolve_unknown_label(
            self.unknown_label, self.classes_, can_reject=self.reject_rate > 0
        )
        y_encoded = np.searchsorted(self.classes_, y)
        final = final_estimator(self.estimator_)
        if hasattr(final, "leave_one_out_unknown_distances"):
            held_out = self._leave_one_out_scores(
                X, y_encoded, final_weights, "leave_one_out_unknown_distances"
            )
        elif hasattr(final, "leave_one_out_distances"):
            held_out = self._leave_one_out_scores(X, y_encoded, final_weights)
        else:
            held_out = self._cross_validated_scores(
                X, y_encoded, inner_params, split_params
            )
        held_out = np.where(np.isfinite(held_out), held_out, np.nan)
        if sample_weight is not None:
            held_out[sample_weight <= 0] = np.nan
        self.held_out_scores_ = held_out
        self.score_offset_ = _offset(held_out)  # the fallback may reset it
        (
            self.thresholds_,
            self._unknown_units,
            self.class_scales_,
            self.threshold_sources_,
        ) = self._thresholds(X, held_out, y_encoded)
        return self

    # ------------------------------------------------------------------
    # predictions

    def _thresholded(self, X):
        """Thresholded scores ``(n_motions, n_classes)`` and every motion's nearest class."""
        check_is_fitted(self)
        S, U = self._scores(X)
        return U, S.argmin(axis=1)

    def _nearest(self, X):
        """Thresholded score of every motion and the index of its class."""
        U, nearest = self._thresholded(X)
        return U[np.arange(U.shape[0]), nearest], nearest

    def predict(self, X):
        """Class of the least score, or ``unknown_label_`` beyond its threshold.

        Parameters
        ----------
        X : collection of motions
            Motions to recognise.

        Returns
        -------
        labels : ndarray of shape (n_motions,)
            The recognised class, or ``unknown_label_`` for a rejected motion.
        """
        least, nearest = self._nearest(X)
        reject = least > self.thresholds_[nearest]
        return with_unknown(self.classes_[nearest], reject, self.unknown_label_)

    def _can_reject(self):
        """An open-set classifier can always reject (at ``reject_rate=0`` its
        unknown score still ranks the motions)."""
        return True

    @available_if(_can_reject)
    def unknown_score(self, X):
        """How unknown every motion is: its least score over that class's threshold.

        ``(s - o) / (th - o)``, with ``s`` the least score of the motion,
        ``th`` the threshold of that class and ``o`` the ``score_offset_``
        (0 for distances, so the plain ratio ``s / th``); with the location
        rule ``1 + (s - th) / d``, ``d`` the pooled spread
        (``class_scales_``). ``s`` is the score the threshold applies to
        (the ``unknown_distances`` of the motion's class when the model has
        them). Above 1 the motion is rejected; the scale is the same for
        every class. With
        ``reject_rate=0`` nothing is rejected and ``th`` is taken at the
        largest held-out score instead of ``inf``, so that the scores still
        rank the motions as for any other rate.

        Parameters
        ----------
        X : collection of motions
            Motions to score.

        Returns
        -------
        scores : ndarray of shape (n_motions,)
            Higher is more unknown; above 1 means rejected (when
            ``reject_rate > 0``).
        """
        return self._unknown_nearest(X)[0]

    def _unknown_matrix(self, X):
        """The unknown score of every motion for every class, and its nearest class.

        ``(n_motions, n_classes)``: :meth:`unknown_score` as if each class
        were the motion's nearest (the spotter's margin to its idle class),
        from one scoring of ``X``.
        """
        U, nearest = self._thresholded(X)
        unit = self._unknown_units
        offset = (
            self.score_offset_
            if self._unknown_offsets is None
            else self._unknown_offsets
        )
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = (U - offset) / unit
        # A unit of zero (a threshold at the zero point): rejected if above it.
        flat = ~(unit > 0)
        above = offset < U
        return np.where(flat, np.where(above, np.inf, 0.0), ratio), nearest

    def _unknown_nearest(self, X):
        """:meth:`unknown_score` and the index of every motion's nearest class.

        One scoring of ``X`` for both (the spotter needs the two together).
        """
        ratio, nearest = self._unknown_matrix(X)
        return ratio[np.arange(len(nearest)), nearest], nearest

    @available_if(_estimator_has("decision_function"))
    def decision_function(self, X):
        """The wrapped classifier's ``decision_function``, given a known class.

        It ignores the rejection (see :class:`OpenSetMixin`): ``predict`` is
        its argmax wherever it does not reject.

        Parameters
        ----------
        X : collection of motions
            Motions to score.

        Returns
        -------
        scores : ndarray of shape (n_motions, n_classes) or (n_motions,)
        """
        check_is_fitted(self)
        return self.estimator_.decision_function(X)

    @available_if(_estimator_has("predict_proba"))
    def predict_proba(self, X):
        """The wrapped classifier's ``predict_proba``, given a known class.

        The probabilities of the known classes for a motion of one of them:
        they ignore the rejection (see :class:`OpenSetMixin`), and
        ``predict`` is their argmax wherever it does not reject.

        Parameters
        ----------
        X : collection of motions
            Motions to score.

        Returns
        -------
        proba : ndarray of shape (n_motions, n_classes)
        """
        check_is_fitted(self)
        return self.estimator_.predict_proba(X)

    @available_if(_estimator_has("transform"))
    def fit_transform(self, X, y, sample_weight=None):
        """Fit, then the wrapped classifier's ``transform`` of ``X``.

        Parameters
        ----------
        X : collection of motions
            Training motions.
        y : array-like of shape (n_motions,)
            Their labels.
        sample_weight : array-like of shape (n_motions,), default=None
            Passed to :meth:`fit`.

        Returns
        -------
        distances : ndarray of shape (n_motions, n_classes)
        """
        return self.fit(X, y, sample_weight=sample_weight).transform(X)

    @available_if(_estimator_has("transform"))
    def transform(self, X):
        """The wrapped classifier's ``transform`` (distances to the templates).

        Parameters
        ----------
        X : collection of motions
            Motions to transform.

        Returns
        -------
        Xt : ndarray
            The wrapped classifier's output, e.g. ``(n_motions, n_classes)``
            distances.
        """
        check_is_fitted(self)
        return self.estimator_.transform(X)

    @property
    def n_features_in_(self):
        """Number of features (channels) seen by the wrapped estimator."""
        return self.estimator_.n_features_in_

    @property
    def feature_names_in_(self):
        """Names of the features (channels) seen by the wrapped estimator."""
        return self.estimator_.feature_names_in_

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        inner = get_tags(self.estimator)
        tags.input_tags = inner.input_tags
        # A transformer (to the distances) exactly when the wrapped one is.
        tags.transformer_tags = inner.transformer_tags
        return tags
