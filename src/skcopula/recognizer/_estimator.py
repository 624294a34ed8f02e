"""The recommended recogniser (:class:`CopulaRecognizer`) and its open-set wiring."""

from numbers import Integral, Real

import numpy as np
from scipy.special import softmax
from sklearn.base import BaseEstimator, ClassifierMixin, clone
from sklearn.pipeline import Pipeline
from sklearn.utils.metaestimators import available_if
from sklearn.utils.validation import check_is_fitted

from .._compat import Interval, MotionInputMixin, _fit_context
from .._covariance import SharedCovariance, class_locations
from .._labels import encode_sequence_labels
from .._messages import shown
from .._persistence import VersionedPickleMixin
from .._sequences import channel_names, validate_motions
from ..rejection import OpenSetMixin, model_can_reject
from ..templates import weighted_templates
from ._pool import DEFAULT_EXPERTS, EXPERTS, _PooledVote
from ._ridge import DEFAULT_ALPHAS
from ._transformer import _CopulaViews
from ._views import VIEW_TABLE, VIEWS

__all__ = ["CopulaRecognizer"]


class CopulaRecognizer(
    VersionedPickleMixin, OpenSetMixin, MotionInputMixin, ClassifierMixin, BaseEstimator
):
    """Recommended hand-motion recogniser: copula views, ridge votes and templates.

    Raw motions of any length go in. Each is re-sampled to ``n_points``
    frames (linear interpolation, after an optional low-pass filter) and
    described by the ``views``, each a piece of its copula or of its
    marginals (:data:`skcopula.recognizer.VIEW_TABLE`; the module
    documentation describes each). Four experts judge the feature table
    (``"ridge"``, ``"template"``, and either ``"neighbour"`` with few
    motions or ``"trees"`` with enough):

    * ``"ridge"``: every view trains a ridge classifier whose penalty is
      chosen among ``alphas`` by its closed-form leave-one-out error
      (:func:`loo_ridge`); the expert's decision is the sum of the views'.
    * ``"template"``: one template per class, the mean of its training
      motions' features (every view weighted to the same mean squared norm),
      and minus the squared distance to it, as the paper's nearest template.
    * ``"neighbour"``: minus the L1 (cityblock) distance to the nearest
      training motion of each class, on the same weighted features with
      every view scaled again to the same mean L1 norm. With a couple of
      motions a class a mean and a ridge vote rest on a few points; the
      nearest motion keeps each one's shape. Beside another linear expert
      it joins exactly where the trees do not (fewer than 64 training
      motions, a class of fewer than 5, or ``"trees"`` not among the
      experts), and not with one motion a class (no held-out decision to
      calibrate it on).
    * ``"trees"``: extremely randomised trees on the whole feature table
      (QUANT's settings, bootstrap samples), the logarithm of their vote
      shares; its capacity grows with the number of training motions, where
      the linear experts saturate. 200 trees up to 200 training motions,
      then 40 000 divided by their number (at least 32), so that the fit's
      cost stops growing with the motions. Beside a linear expert it joins
      only with at least 64 training motions and 5 in every class; below,
      the model is that of the ridge, template and neighbour experts (its
      cost and gain: ``docs/recognizer.md``).

    The ridge, template and neighbour experts are pooled first, as the
    *linear part* (so named though the neighbour's distance is not linear
    in the features): each one's decision is divided by a temperature
    fitted on its own leave-one-out decisions of the training motions, and
    their mean (a log-linear pool) is the linear part: an expert that held out badly gets
    a large temperature and little say. The linear part and the trees'
    votes are then summed with the weights of least log-loss on the
    held-out decisions (the linear part's leave-one-out, the trees'
    out-of-bag votes): ``pool_weights_``. Everything that depends on the
    data (penalties, temperatures, the resolution of the autocorrelation
    view) is chosen in ``fit`` from the training motions alone.

    Parameters
    ----------
    n_points : int, default=64
        Frames every motion is re-sampled to, at least 5 (the shortest length
        at which every view is defined; the defaults were chosen at 64, and
        few points lose the lagged and segment views' detail). Longer or
        shorter motions are brought to this length by linear interpolation.
    cutoff : float or None, default=None
        Cut-off of the zero-phase low-pass filter applied before
        re-sampling, a fraction of the Nyquist frequency in (0, 1); None
        (the default) filters nothing.
    views : tuple of str, default=("dependence", "lagged", "autocorrelation", \
"quantiles", "segments", "increments")
        The views, distinct names of
        :data:`~skcopula.recognizer.VIEW_TABLE` (the six defaults, and any
        view added to the table).
    experts : tuple of str, default=("ridge", "template", "neighbour", \
"trees")
        The experts that may be pooled, distinct names among ``"ridge"``,
        ``"template"``, ``"neighbour"`` and ``"trees"``; beside another
        linear expert the trees join only with at least 64 training
        motions and 5 a class, the neighbour wherever the trees do not
        (always without ``"trees"``), except with one motion a class.
        Without the trees and the neighbour in the pool (``temperatures_`` and
        ``pool_weights_`` say who is), the decision is one linear model of
        the features (``coef_``).
    alphas : sequence of float, default=13 values from 1e-2 to 1e4
        Ridge penalties; each view keeps the one with the least
        leave-one-out error.
    reject_rate : float in [0, 1) or None, default=None
        With a number, open-set rejection: the model is wrapped in
        :class:`~skcopula.rejection.OpenSetClassifier` with this
        false-rejection rate, which thresholds :meth:`unknown_distances`
        (minus the decision plus a shared-covariance Mahalanobis distance
        in the feature table) on their closed-form held-out values
        (:meth:`leave_one_out_unknown_distances`), and ``predict`` gives
        ``unknown_label_`` to a rejected motion. The class of a motion that
        is not rejected is that of ``reject_rate=None``. None rejects
        nothing.
    random_state : int, RandomState instance or None, default=0
        Seed of the trees expert's bootstrap samples and random splits
        (ignored without ``"trees"``); the default makes ``fit`` repeatable.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        Class labels.
    n_features_in_ : int
        Number of channels.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.
    pipeline_ : Pipeline
        The fitted internal pipeline: ``("views", ...)`` (motions to the
        feature table: its ``resampler_`` and ``serial_resampler_`` are the
        two fitted :class:`~skcopula.LowPassResampler`, ``serial_points_``
        and ``serial_lags_`` the resolution and lags of the autocorrelation
        view) and ``("vote", ...)`` (the pooled experts, decisions by class
        index).
    feature_names_out_ : ndarray of str of shape (n_features_out,)
        Names of the features (``rho[a,b]@1.1``, ``rho[a->b]@lag0.1@1.1``,
        ``q50[d(a)]``, ``q50[a]@4.2``, ``q10[inc0.25(a)]``; see
        :class:`~skcopula.DependenceFeatures` for the rank-correlation
        names; ``rho[a->a]@lag4/206`` is a rank autocorrelation at a lag of
        4 frames of motions re-sampled to 206).
    view_slices_ : list of slice
        Columns of each view in the feature table, in the order of ``views``.
    alpha_ : list of float
        The penalty chosen for each view (empty without the ridge expert).
    temperatures_ : dict
        Temperature of each linear expert in the pool (``"ridge"``,
        ``"template"``, ``"neighbour"``), fitted on its leave-one-out
        decisions.
    pool_weights_ : dict
        Weight of the linear part (``"linear"``) and of the trees' log-votes
        (``"trees"``) in the decision, fitted on their held-out decisions.
    coef_ : ndarray of shape (n_classes, n_features_out)
        The ridge and template experts' part of the decision as one linear
        model of the features, its pool weight included: ``features @
        coef_.T + intercept_ + pool_weights_["trees"] * log(votes)``
        (``votes`` the trees' vote shares, floored at half a tree's vote)
        differs from ``decision_function`` only by a term that is the same
        for every class; with the neighbour in the pool instead of the
        trees, its distances divided by ``temperatures_["neighbour"]`` and
        by the number of linear experts are subtracted, and without either
        ``coef_`` alone gives the same predictions and probabilities.
        Large entries name the rank correlations and quantiles a class
        rests on.
    intercept_ : ndarray of shape (n_classes,)
    feature_importances_ : ndarray of shape (n_features_out,)
        The trees' impurity-based importance of every feature (named by
        ``feature_names_out_``), when the trees expert is in the pool.
    temperature_ : float
        Softmax temperature of ``predict_proba``, fitted on the pooled
        leave-one-out decisions.
    reject_rate_ : float or None
        The false-rejection rate (``reject_rate``), resolved in ``fit``.
    open_set_ : OpenSetClassifier
        The fitted rejection wrapper, when ``reject_rate`` is a number.
    unknown_label_ : int or str
        Label of a rejected motion, when ``reject_rate`` is a number.

    See Also
    --------
    skcopula.CopulaTemplateClassifier : The paper's method (nearest template).
    skcopula.DependenceFeatures : The rank-correlation features.
    skcopula.rejection.OpenSetClassifier : Open-set rejection of any model.

    Notes
    -----
    With ``reject_rate`` set the model follows the package's open-set
    convention (:class:`skcopula.rejection.OpenSetMixin`): ``score`` is the
    open-set accuracy, ``decision_function`` and ``predict_proba`` are given
    a known class (``predict`` is their argmax wherever it rejects nothing)
    and ``unknown_score`` exists (only then).

    One training motion per class: no motion has a held-out decision, so
    the ridge temperature is 1 (its targets are +-1), the template
    temperature is the median squared distance between templates, and
    neither the trees (fewer than 5 motions per class) nor the neighbour
    (nothing to calibrate it on) join beside them.

    The features are computed in batches of at most 512 motions and about
    16 MiB of working memory. ``predict``, ``decision_function``,
    ``predict_proba``, ``unknown_score`` and ``unknown_distances`` run the
    views batch by batch (and the vote on the features of as many motions
    as fit in one batch's working memory, the linear part row by row), so
    their extra memory is about one batch's whatever the number of motions
    (about 50 MiB: the input's size at 1,000 motions of 300 x 21, a tenth
    of it at 10,000), and the decision of a motion does not depend on the
    motions predicted with it, bit for bit. ``fit`` holds the feature table
    (``n_motions x n_features_out`` floats). ``sample_weight`` is not
    supported. With two classes ``decision_function`` has one column
    (positive for ``classes_[1]``), as in scikit-learn.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.recognizer import CopulaRecognizer
    >>> rng = np.random.default_rng(0)
    >>> def motion(k):
    ...     n = int(rng.integers(60, 100))
    ...     t = np.linspace(0, 1, n)[:, None]
    ...     return np.sin(2 * np.pi * (k + 1) * t + [0, 1, 2]) + 0.1 * rng.normal(size=(n, 3))
    >>> X = [motion(k) for k in (0, 1, 2) for _ in range(4)]
    >>> y = np.repeat(["a", "b", "c"], 4)
    >>> model = CopulaRecognizer().fit(X, y)
    >>> model.predict([motion(1), motion(2)]).tolist()
    ['b', 'c']
    >>> model.predict_proba([motion(0)]).shape
    (1, 3)
    """

    _parameter_constraints: dict = {
        "n_points": [Interval(Integral, 5, None, closed="left")],
        "cutoff": [Interval(Real, 0, 1, closed="neither"), None],
        "views": [str, tuple, list],
        "experts": [str, tuple, list],
        "alphas": ["array-like", Interval(Real, 0, None, closed="neither")],
        # the range in _resolved: a grid's np.float64 is printed as a number
        "reject_rate": [Real, None],
        "random_state": ["random_state"],
    }

    def __init__(
        self,
        *,
        n_points=64,
        cutoff=None,
        views=VIEWS,
        experts=DEFAULT_EXPERTS,
        alphas=DEFAULT_ALPHAS,
        reject_rate=None,
        random_state=0,
    ):
        self.n_points = n_points
        self.cutoff = cutoff
        self.views = views
        self.experts = experts
        self.alphas = alphas
        self.reject_rate = reject_rate
        self.random_state = random_state

    @staticmethod
    def _names(value, allowed, name):
        names = (value,) if isinstance(value, str) else tuple(value)
        if (
            not names
            or len(set(names)) != len(names)
            or any(v not in allowed for v in names)
        ):
            raise ValueError(
                f"{name} must be a non-empty sequence of distinct names from "
                f"{list(allowed)}; got {value!r}."
            )
        return names

    def _resolved(self):
        """The views, experts and penalties (and the rejection rate's range)."""
        views = self._names(self.views, VIEW_TABLE, "views")
        experts = self._names(self.experts, EXPERTS, "experts")
        try:
            alphas = np.asarray(self.alphas, dtype=np.float64).ravel()
        except (TypeError, ValueError):
            alphas = np.array([])
        if alphas.size == 0 or not np.all(np.isfinite(alphas)) or np.any(alphas <= 0):
            raise ValueError(
                f"alphas must be a non-empty sequence of positive numbers; got "
                f"{self.alphas!r}."
            )
        r = self.reject_rate
        if r is not None and (isinstance(r, bool) or not 0.0 <= r < 1.0):
            raise ValueError(
                f"reject_rate must be None or in [0, 1); got {shown(r)!r}."
            )
        return views, experts, tuple(alphas.tolist())

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y):
        """Fit the views and the pooled experts on training motions.

        Parameters
        ----------
        X : collection of motions
            A 3-D array ``(n_motions, n_frames, n_channels)`` or a list of
            2-D motions (arrays or DataFrames) of any lengths (at least 2
            frames each).
        y : array-like of shape (n_motions,)
            Class labels; at least two classes. A class may have a single
            motion.

        Returns
        -------
        self : CopulaRecognizer
        """
        views, experts, alphas = self._resolved()
        # A refit keeps nothing of the previous one (open_set_, the unknown
        # score's state ...), whatever reject_rate was then.
        for name in [n for n in vars(self) if n.endswith("_") or n == "_unknown_state"]:
            if not name.startswith("__"):
                delattr(self, name)
        self.reject_rate_ = self.reject_rate
        if self.reject_rate_ is not None:
            return self._fit_open_set(X, y)
        motions = validate_motions(self, X, reset=True)
        self.classes_, y_index = encode_sequence_labels(self, y, len(motions))
        copula_views = _CopulaViews(
            views=views, n_points=self.n_points, cutoff=self.cutoff
        )
        F = copula_views.fit_transform(motions)
        vote = _PooledVote(
            view_slices=copula_views.view_slices_,
            alphas=alphas,
            experts=experts,
            random_state=self.random_state,
        )
        vote.fit(F, y_index)
        self.pipeline_ = Pipeline([("views", copula_views), ("vote", vote)])
        self.feature_names_out_ = copula_views._names(
            channel_names(self, self.n_features_in_)
        )
        self.view_slices_ = list(copula_views.view_slices_)
        self.alpha_ = list(getattr(vote, "alpha_", []))
        self.temperatures_ = dict(vote.temperatures_)
        self.pool_weights_ = dict(vote.pool_weights_)
        if hasattr(vote, "trees_"):
            self.feature_importances_ = vote.trees_.feature_importances_
        self.coef_ = vote.coef_
        self.intercept_ = vote.intercept_
        self.temperature_ = vote.temperature_
        return self

    def _fit_open_set(self, X, y):
        from ..rejection import OpenSetClassifier

        inner = clone(self).set_params(reject_rate=None)
        self.open_set_ = OpenSetClassifier(inner, reject_rate=self.reject_rate_)
        self.open_set_.fit(X, y)
        fitted = self.open_set_.estimator_
        for name, value in vars(fitted).items():
            if name.endswith("_") and not name.startswith("_"):
                setattr(self, name, value)
        self.reject_rate_ = self.reject_rate
        self.unknown_label_ = self.open_set_.unknown_label_
        return self

    def leave_one_out_distances(self, X, y, sample_weight=None):
        """Held-out score of every training motion to its own class.

        Minus the pooled leave-one-out decision of motion ``i`` for its class,
        from a model fitted on ``(X, y)`` (lower is closer); ``inf`` for the
        motion of a class of one motion, which has no held-out decision.
        :class:`~skcopula.rejection.OpenSetClassifier` sets its thresholds
        on these.

        Parameters
        ----------
        X : collection of motions
            Training motions; a copy of this model is fitted on them.
        y : array-like of shape (n_motions,)
            Their labels.
        sample_weight : None
            Not supported; must be None.

        Returns
        -------
        scores : ndarray of shape (n_motions,)
            Minus the held-out pooled decision for the own class.
        """
        model = self._copy_fitted_on(X, y, sample_weight)
        vote = model.pipeline_[-1]
        y_index = np.searchsorted(model.classes_, np.asarray(y))
        scores = -vote.loo_decision_[np.arange(len(y_index)), y_index]
        return np.where(vote.held_out_, scores, np.inf)

    def _batched(self, X, score, width=None):
        """``score(features)`` of the motions of X, a chunk at a time.

        The views run on one batch of motions at a time, so no re-sampled
        copy of the input is held; ``score`` gets the features of as many
        motions as fit in one batch's working memory (``_BATCH_BYTES``; the
        trees' votes cost much less in one call than in many), never the
        feature table of all motions at once.
        """
        check_is_fitted(self, "pipeline_")
        motions = validate_motions(self, X, reset=False)
        views = self.pipeline_["views"]
        out = np.empty((len(motions), width or len(self.classes_)))
        for chunk in views._feature_chunks(len(motions)):
            out[chunk] = score(views.transform(motions[chunk]))
        return out

    def _decision(self, X):
        """Pooled decisions ``(n, n_classes)``, a chunk of motions at a time."""
        check_is_fitted(self, "pipeline_")
        vote = self.pipeline_["vote"]
        return self._batched(X, vote.decision_function)

    def decision_function(self, X):
        """Pooled decision of the experts, one column per class.

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        scores : ndarray of shape (n_motions, n_classes) or (n_motions,)
            Higher means more likely; with two classes one column, the
            difference of the two classes' decisions, positive for
            ``classes_[1]``.
        """
        scores = self._decision(X)
        return scores[:, 1] - scores[:, 0] if scores.shape[1] == 2 else scores

    def predict(self, X):
        """Class of the largest decision (or ``unknown_label_`` if rejected).

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        labels : ndarray of shape (n_motions,)
        """
        if hasattr(self, "open_set_"):
            return self.open_set_.predict(X)
        scores = self._decision(X)
        return self.classes_[np.argmax(scores, axis=1)]

    def predict_proba(self, X):
        """Softmax of the pooled decisions at the fitted temperature.

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        proba : ndarray of shape (n_motions, n_classes)
            Rows sum to 1, columns in the order of ``classes_``.
        """
        return softmax(self._decision(X) / self.temperature_, axis=1)

    def _can_reject(self):
        fitted = hasattr(self, "reject_rate_")
        return (self.reject_rate_ if fitted else self.reject_rate) is not None

    @available_if(model_can_reject)
    def unknown_score(self, X):
        """How unknown every motion is (above 1: rejected); with ``reject_rate``.

        Available only when the model can reject (fitted, or to be fitted,
        with ``reject_rate`` set).

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        scores : ndarray of shape (n_motions,)
            See :meth:`skcopula.rejection.OpenSetClassifier.unknown_score`.
        """
        check_is_fitted(self, "open_set_")
        return self.open_set_.unknown_score(X)

    # ------------------------------------------------------------------
    # Unknown-ness (open-set rejection)

    def leave_one_out_unknown_distances(self, X, y, sample_weight=None):
        """Held-out unknown score of every training motion to its own class.

        The score of :meth:`unknown_distances` (lower is closer) of motion
        ``i`` to its class by a model that did not see it: its pooled
        leave-one-out decision and its leave-one-out Mahalanobis distance
        to its class mean, both in closed form; ``inf`` for the motion of a
        class of one motion, which has none.
        :class:`~skcopula.rejection.OpenSetClassifier` sets its thresholds
        on these (rather than on :meth:`leave_one_out_distances`) and
        thresholds :meth:`unknown_distances`. A model already fitted on
        ``(X, y)`` (as the rejection piece's is) keeps what
        :meth:`unknown_distances` needs; otherwise a copy is fitted on them
        here.

        Parameters
        ----------
        X : collection of motions
            The training motions of this fitted model, or others (for which
            a copy is fitted).
        y : array-like of shape (n_motions,)
            Their labels.
        sample_weight : None
            Not supported; must be None.

        Returns
        -------
        scores : ndarray of shape (n_motions,)
            The held-out unknown score to the own class.
        """
        y = np.asarray(y)
        model, F = self, None
        if sample_weight is None and hasattr(self, "pipeline_"):
            F = self.pipeline_[:-1].transform(validate_motions(self, X, reset=False))
        if F is None or not self._trained_on(F, y):
            model = self._copy_fitted_on(X, y, sample_weight)
            F = model.pipeline_[:-1].transform(validate_motions(model, X, reset=False))
        return model._fit_unknown(F, y)

    def _copy_fitted_on(self, X, y, sample_weight):
        """A copy of this model without rejection, fitted on ``(X, y)``."""
        if sample_weight is not None:
            raise ValueError("CopulaRecognizer does not support sample_weight.")
        return clone(self).set_params(reject_rate=None).fit(X, y)

    def _trained_on(self, F, y):
        """Whether this model was fitted on the motions of features ``F``, ``y``.

        Their number, the classes and (with the template expert) the class
        templates must agree, and (with the neighbour in the pool) the
        training motions it keeps.
        """
        vote = self.pipeline_[-1]
        if len(y) != vote.loo_decision_.shape[0]:
            return False
        if not np.array_equal(np.unique(y), self.classes_):
            return False
        y_index = np.searchsorted(self.classes_, y)
        if hasattr(vote, "neighbour_table_"):
            order = np.argsort(y_index, kind="stable")
            table = vote._neighbour_rows(F[order])
            if not np.allclose(table, vote.neighbour_table_, rtol=1e-7, atol=1e-9):
                return False
        if not hasattr(vote, "templates_"):
            return True
        means = weighted_templates(vote._standardised(F), y_index, len(vote.templates_))
        return bool(np.allclose(means, vote.templates_, rtol=1e-7, atol=1e-9))

    def _fit_unknown(self, F, y):
        """Fit the unknown score on the training features; held-out scores."""
        vote = self.pipeline_[-1]
        y_index = np.searchsorted(self.classes_, y)
        n_classes = len(self.classes_)
        self._unknown_state = {}
        mahalanobis = SharedCovariance(vote._standardised(F), y_index)
        rows = np.arange(len(y_index))
        decision = -vote.loo_decision_[rows, y_index]
        decision = np.where(vote.held_out_, decision, np.nan)
        parts = []
        for name, held in (
            ("decision", decision),
            ("mahalanobis", mahalanobis.held_out_),
        ):
            locations, spread, _ = class_locations(held, y_index, n_classes)
            self._unknown_state[name] = (locations, spread)
            parts.append((held - locations[y_index]) / spread)
        self._unknown_state["model"] = mahalanobis.state()
        held_out = parts[0] + parts[1]
        return np.where(np.isfinite(held_out), held_out, np.inf)

    def _has_unknown_state(self):
        return hasattr(self, "_unknown_state")

    @available_if(_has_unknown_state)
    def unknown_distances(self, X):
        """Unknown-ness of every motion to every class; lower is closer.

        The sum of two standardised scores of the motion to class ``k``:
        minus its pooled decision, and its squared Mahalanobis distance to
        the class mean in the feature table (every view weighted to the same
        mean square, one covariance of the within-class residuals shrunk by
        Ledoit-Wolf). Each is shifted by the median of the class's held-out
        training scores and divided by their pooled median absolute
        deviation, so 0 is a typical training motion of the class. Available
        once :meth:`leave_one_out_unknown_distances` has run on the training
        motions of this fitted model, as
        :class:`~skcopula.rejection.OpenSetClassifier` (and ``reject_rate``)
        does in ``fit``; the rejection thresholds the score of a motion's
        recognised class (that of its largest decision).

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        scores : ndarray of shape (n_motions, n_classes)
        """
        return self._decision_and_unknown(X)[1]

    def _decision_and_unknown(self, X):
        """Pooled decisions and :meth:`unknown_distances`, from one pass of the views.

        Both ``(n_motions, n_classes)``; the decisions are those of
        :meth:`_decision`, bit for bit (row by row). Open-set
        rejection needs the two together.
        """
        check_is_fitted(self, "_unknown_state")
        state = self._unknown_state
        (dl, ds), (ml, ms) = state["decision"], state["mahalanobis"]
        vote = self.pipeline_[-1]
        k = len(self.classes_)

        def score(F):
            # The decisions as _decision computes them (row by row); the
            # distances a chunk at a time (matrix products).
            decision = vote.decision_function(F)
            distances = SharedCovariance.distances_of(
                state["model"], vote._standardised(F)
            )
            unknown = (-decision - dl) / ds + (distances - ml) / ms
            return np.hstack([decision, unknown])

        both = self._batched(X, score, width=2 * k)
        return both[:, :k], both[:, k:]
