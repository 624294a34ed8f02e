"""Nearest motion template of copula dependence: the paper's classifier.

With its defaults :class:`CopulaTemplateClassifier` is exactly the method of
Section III of the paper: one Spearman matrix per motion, the weighted mean
per class as template (eq. 9), the t-norm distance (eq. 10) and the optional
threshold of eq. 11. Its other parameters go beyond the paper: a temporal
pyramid of segment matrices, per-channel marginal quantiles, several
measures at once, SPD metrics with Frechet-mean templates, and thresholds
learned from the training distances.
"""

from numbers import Integral, Real

import numpy as np
from joblib import Parallel, delayed
from sklearn.base import BaseEstimator, ClassifierMixin, _fit_context
from sklearn.preprocessing import LabelEncoder
from sklearn.utils._param_validation import Interval, StrOptions
from sklearn.utils.extmath import softmax
from sklearn.utils.validation import _check_sample_weight, check_is_fitted

from ._sequences import check_sequence_labels, validate_motions
from .dependence import MEASURES
from .distances import METRICS, dependence_distances, template_thresholds
from .features import check_measures, check_pyramid, pyramid_blocks
from .riemann import log_euclidean_mean, riemann_mean, shrink

__all__ = ["CopulaTemplateClassifier", "class_templates", "weighted_templates"]

_DEFAULT_SPD_SHRINKAGE = 0.1
_MIN_OWN_LOO = 5  # training motions a class needs for a threshold of its own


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


def class_templates(
    values, y_encoded, n_classes, sample_weight=None, *, mean="arithmetic"
):
    """Template of every class: a weighted mean of its motions' values.

    Parameters
    ----------
    values : ndarray of shape (n_motions, ...)
        Dependence matrices ``(n_motions, m, m)`` or any per-motion arrays
        (with ``mean="arithmetic"``).
    y_encoded : ndarray of shape (n_motions,)
        Class index of every motion, in ``range(n_classes)``.
    n_classes : int
        Number of classes.
    sample_weight : ndarray of shape (n_motions,), default=None
        Non-negative weights; None weighs all equally.
    mean : {"arithmetic", "log_euclidean", "riemann"}, default="arithmetic"
        Eq. 9 (``"arithmetic"``), or the Frechet mean of SPD matrices under
        the log-Euclidean or affine-invariant metric
        (:func:`skcopula.riemann.log_euclidean_mean`,
        :func:`skcopula.riemann.riemann_mean`).

    Returns
    -------
    templates : ndarray of shape (n_classes, ...)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.classification import class_templates
    >>> M = np.array([np.eye(2), 4 * np.eye(2), np.eye(2)])
    >>> class_templates(M, np.array([0, 0, 1]), 2, mean="log_euclidean")[0]
    array([[2., 0.],
           [0., 2.]])
    """
    if mean == "arithmetic":
        return weighted_templates(values, y_encoded, n_classes, sample_weight)
    func = {"log_euclidean": log_euclidean_mean, "riemann": riemann_mean}[mean]
    n = values.shape[0]
    weights = np.ones(n) if sample_weight is None else np.asarray(sample_weight)
    out = np.empty((n_classes, *values.shape[1:]))
    for k in range(n_classes):
        idx = np.flatnonzero((y_encoded == k) & (weights > 0))
        out[k] = func(values[idx], weights[idx])
    return out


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

    The defaults are the paper's configuration. The parameters after
    ``n_jobs`` extend it (see Notes): a temporal pyramid, marginal
    quantiles, several measures, SPD metrics and learned thresholds.

    Parameters
    ----------
    measure : str or tuple of str, default="spearman"
        Dependence measure; any name of :data:`skcopula.dependence.MEASURES`,
        or a tuple of names whose distances are averaged.
    t : float, default=2.0
        Order of the t-norm distance, ``t >= 1``; ``numpy.inf`` is the
        maximum norm. Used by ``metric="tnorm"`` only.
    alpha : float, "learned" or None, default=None
        Threshold divisor of eq. 11 (the paper uses 10); only defined for
        ``metric="tnorm"`` without marginals. ``"learned"`` sets every
        template's threshold from the training distances (see Notes). None
        recognises every motion as its nearest template (closed set).
    unknown_label : int, str or "auto", default="auto"
        Label given to rejected motions. ``"auto"`` is -1 for numeric classes
        and ``"unknown"`` otherwise. It must not be one of the classes.
    n_jobs : int, default=None
        Number of joblib workers computing dependence matrices; None means 1
        unless in a :func:`joblib.parallel_config` context.
    pyramid : tuple of int, default=(1,)
        Temporal pyramid levels: level ``L`` cuts every motion into ``L``
        equal segments, each with its own template. ``(1,)`` is the paper.
    level_weights : array-like of shape (len(pyramid),), default=None
        Non-negative weights of the levels, normalised to sum 1; None weighs
        the levels equally.
    marginals : {None, "quantiles"}, default=None
        With ``"quantiles"``, per-channel marginal quantiles of every
        pyramid segment get templates too, and their distance is added to
        the dependence distance.
    n_quantiles : int, default=5
        Number of marginal quantiles per channel.
    marginal_weight : float, default=1.0
        Weight of the (standardised) marginal distance against the
        (standardised) dependence distance.
    metric : {"tnorm", "log_euclidean", "riemann"}, default="tnorm"
        Distance between dependence matrices: eq. 10, or the log-Euclidean /
        affine-invariant distance of SPD matrices, with the matching
        Frechet mean as template.
    shrinkage : float in [0, 1] or None, default=None
        Matrices become ``(1 - e) P + e I`` before templates and distances.
        None is 0 for ``"tnorm"`` (the paper) and 0.1 for the SPD metrics.
    threshold_quantile : float in [0, 1], default=0.95
        With ``alpha="learned"``, the quantile of a class's leave-one-out
        training distances used as its threshold.
    time_channel : bool, default=False
        Whether every dependence matrix gets time (the frame index) as a
        last channel: its last row is every channel's rank correlation with
        time, the channel's trend in the segment. The templates are then
        ``(m + 1) x (m + 1)``.
    velocity : bool, default=False
        Whether the first differences of every channel join the channels
        before the motion is cut into segments
        (:func:`skcopula.features.with_velocity`): the matrices are then
        ``2 m x 2 m`` (positions first), the copula of positions and
        velocities, and the marginals include the velocities' quantiles.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        Class labels, sorted.
    templates_ : ndarray of shape (n_classes, n_features_in_, n_features_in_)
        Template of the first dependence block: with the default pyramid and
        measure, the paper's motion template of every class (one more row
        and column with ``time_channel``, twice the channels with
        ``velocity``).
    blocks_ : list of tuple
        ``(kind, measure, level, segment)`` of every block, ``kind`` being
        ``"dependence"`` or ``"marginal"``.
    block_templates_ : list of ndarray
        Templates of every block, ``(n_classes, m, m)`` for dependence and
        ``(n_classes, m, n_quantiles)`` for marginal blocks.
    marginal_scale_ : ndarray of shape (n_features_in_,) or None
        (``2 * n_features_in_`` with ``velocity``)
        Spread (standard deviation over training motions, segments and
        quantiles) of every channel's marginal quantiles.
    distance_scales_ : ndarray of shape (2,) or None
        Mean training distance of the dependence and marginal terms, which
        divide them when ``marginals`` is set.
    thresholds_ : ndarray of shape (n_classes,)
        Threshold of every template; ``inf`` when ``alpha`` is None.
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
    skcopula.features.DependenceFeatures : The same blocks as tabular features.

    Notes
    -----
    ``score`` is the recognition rate: a rejected motion counts as wrong
    (unless its true label is ``unknown_label_``, as in open-set protocols).

    Combined distance. Each block ``b`` (a measure in a segment ``s`` of a
    level ``L``) gives a distance ``D_b`` to every template. The dependence
    distance is ``D_dep = sum_b w_L / (L * n_measures) * D_b``, i.e. each
    level's mean segment distance, averaged over measures, levels weighted
    by ``level_weights``; with the defaults it is eq. 10 itself. The
    marginal distance is ``D_marg = sqrt(sum_b w_L / L * ||(q - q_P) /
    scale||^2)`` over the marginal blocks, each channel's quantiles divided
    by ``marginal_scale_``. With marginals the distance is ``D_dep / s_dep +
    marginal_weight * D_marg / s_marg``, where ``s_dep`` and ``s_marg``
    (``distance_scales_``) are the mean distances of the training motions to
    all templates, so both terms are of order one.

    Learned thresholds (``alpha="learned"``). Every training motion of a
    class with at least two motions (of positive weight) is compared with
    its class template built without it (leave-one-out). A class with at
    least five motions gets the ``threshold_quantile`` of its own
    leave-one-out distances; the other classes get that quantile of the
    distances of all classes pooled (a few distances per class estimate a
    tail badly). When no class has two training motions (one motion per
    class, the paper's 1/10 protocol on 10 repetitions), the threshold of
    a template is its distance to the nearest other template.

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
    >>> beyond = CopulaTemplateClassifier(pyramid=(1, 2), marginals="quantiles")
    >>> beyond.fit([together, apart], ["together", "apart"]).predict([apart])
    array(['apart'], dtype='<U8')
    """

    _parameter_constraints: dict = {
        "measure": [StrOptions(set(MEASURES)), tuple, list],
        "t": [Interval(Real, 1, None, closed="both")],
        "alpha": [
            Interval(Real, 0, None, closed="neither"),
            StrOptions({"learned"}),
            None,
        ],
        "unknown_label": [Integral, str],
        "n_jobs": [Integral, None],
        "pyramid": [tuple, list],
        "level_weights": ["array-like", None],
        "marginals": [StrOptions({"quantiles"}), None],
        "n_quantiles": [Interval(Integral, 1, None, closed="left")],
        "marginal_weight": [Interval(Real, 0, None, closed="left")],
        "metric": [StrOptions(set(METRICS))],
        "shrinkage": [Interval(Real, 0, 1, closed="both"), None],
        "threshold_quantile": [Interval(Real, 0, 1, closed="both")],
        "time_channel": ["boolean"],
        "velocity": ["boolean"],
    }

    def __init__(
        self,
        *,
        measure="spearman",
        t=2.0,
        alpha=None,
        unknown_label="auto",
        n_jobs=None,
        pyramid=(1,),
        level_weights=None,
        marginals=None,
        n_quantiles=5,
        marginal_weight=1.0,
        metric="tnorm",
        shrinkage=None,
        threshold_quantile=0.95,
        time_channel=False,
        velocity=False,
    ):
        self.measure = measure
        self.t = t
        self.alpha = alpha
        self.unknown_label = unknown_label
        self.n_jobs = n_jobs
        self.pyramid = pyramid
        self.level_weights = level_weights
        self.marginals = marginals
        self.n_quantiles = n_quantiles
        self.marginal_weight = marginal_weight
        self.metric = metric
        self.shrinkage = shrinkage
        self.threshold_quantile = threshold_quantile
        self.time_channel = time_channel
        self.velocity = velocity

    # ------------------------------------------------------------------
    # configuration

    def _measures(self):
        return check_measures(self.measure)

    def _pyramid(self):
        return check_pyramid(self.pyramid)

    def _level_weights(self):
        pyramid = self._pyramid()
        if self.level_weights is None:
            return np.full(len(pyramid), 1.0 / len(pyramid))
        w = np.asarray(self.level_weights, dtype=np.float64)
        if (
            w.shape != (len(pyramid),)
            or not np.isfinite(w).all()
            or np.any(w < 0)
            or w.sum() <= 0
        ):
            raise ValueError(
                f"level_weights must hold {len(pyramid)} non-negative numbers "
                f"(one per pyramid level) with a positive sum; got "
                f"{self.level_weights!r}."
            )
        return w / w.sum()

    def _shrinkage(self):
        if self.shrinkage is not None:
            return float(self.shrinkage)
        return 0.0 if self.metric == "tnorm" else _DEFAULT_SPD_SHRINKAGE

    def _n_quantiles(self):
        return self.n_quantiles if self.marginals == "quantiles" else None

    def _check_config(self):
        self._measures()
        self._level_weights()
        numeric_alpha = self.alpha is not None and not isinstance(self.alpha, str)
        if numeric_alpha and (self.metric != "tnorm" or self.marginals is not None):
            raise ValueError(
                "A numeric alpha is the threshold of eq. 11, defined for "
                "metric='tnorm' without marginals; got "
                f"metric={self.metric!r}, marginals={self.marginals!r}. Use "
                "alpha='learned' instead."
            )

    # ------------------------------------------------------------------
    # blocks and distances

    def _block_values(self, motions):
        """Values of every block for every motion, ``[(key, values)]``."""
        measures, pyramid = self._measures(), self._pyramid()
        n_quantiles = self._n_quantiles()

        def compute(part):
            return pyramid_blocks(
                part,
                measures=measures,
                pyramid=pyramid,
                n_quantiles=n_quantiles,
                time_channel=self.time_channel,
                velocity=self.velocity,
            )

        n_jobs = self.n_jobs
        if n_jobs is None or n_jobs == 1 or len(motions) < 2:
            blocks = compute(motions)
        else:
            n_chunks = min(len(motions), 4 * abs(n_jobs))
            bounds = np.linspace(0, len(motions), n_chunks + 1).astype(int)
            parts = Parallel(n_jobs=n_jobs)(
                delayed(compute)(motions[a:b])
                for a, b in zip(bounds[:-1], bounds[1:], strict=True)
                if b > a
            )
            blocks = [
                (*parts[0][i][:4], np.concatenate([p[i][4] for p in parts]))
                for i in range(len(parts[0]))
            ]
        e = self._shrinkage()
        out = []
        for kind, measure, level, seg, values in blocks:
            if kind == "dependence" and e > 0:
                values = shrink(values, e)
            out.append(((kind, measure, level, seg), values))
        return out

    def _block_weights(self, keys):
        level_w = dict(zip(self._pyramid(), self._level_weights(), strict=True))
        n_measures = len(self._measures())
        return np.array(
            [
                level_w[level] / level / (n_measures if kind == "dependence" else 1)
                for kind, _, level, _ in keys
            ]
        )

    def _raw_parts(self, values, templates):
        """Dependence and marginal distances, ``(n, n_templates)`` each."""
        keys = self.blocks_
        weights = self._block_weights(keys)
        dep = 0.0
        marg = None
        for key, w, v, p in zip(keys, weights, values, templates, strict=True):
            if key[0] == "dependence":
                dep = dep + w * dependence_distances(v, p, metric=self.metric, t=self.t)
            else:
                scale = self.marginal_scale_[np.newaxis, :, np.newaxis]
                a = (v / scale).reshape(v.shape[0], -1)
                b = (p / scale).reshape(p.shape[0], -1)
                sq = (a**2).sum(1)[:, None] + (b**2).sum(1)[None] - 2.0 * a @ b.T
                marg = w * np.maximum(sq, 0.0) + (0.0 if marg is None else marg)
        if marg is not None:
            marg = np.sqrt(marg)
        return dep, marg

    def _combine(self, dep, marg):
        if marg is None:
            return dep
        s_dep, s_marg = self.distance_scales_
        return dep / s_dep + self.marginal_weight * marg / s_marg

    def _templates_of(self, values, y_encoded, n_classes, weights):
        mean = "arithmetic" if self.metric == "tnorm" else self.metric
        return [
            class_templates(
                v,
                y_encoded,
                n_classes,
                weights,
                mean=mean if key[0] == "dependence" else "arithmetic",
            )
            for key, v in zip(self.blocks_, values, strict=True)
        ]

    def _learned_thresholds(self, values, y_encoded, weights):
        n_classes = len(self.classes_)
        loo = {}
        for k in range(n_classes):
            idx = np.flatnonzero((y_encoded == k) & (weights > 0))
            if len(idx) < 2:
                continue
            dists = []
            for i in idx:
                rest = idx[idx != i]
                templates = self._templates_of(
                    [v[rest] for v in values],
                    np.zeros(len(rest), dtype=np.intp),
                    1,
                    weights[rest],
                )
                d = self._combine(
                    *self._raw_parts([v[i : i + 1] for v in values], templates)
                )
                dists.append(d[0, 0])
            loo[k] = np.asarray(dists)
        if not loo:
            between = self._combine(
                *self._raw_parts(self.block_templates_, self.block_templates_)
            )
            np.fill_diagonal(between, np.inf)
            return between.min(axis=1)
        pooled = np.quantile(
            np.concatenate(list(loo.values())), self.threshold_quantile
        )
        thresholds = np.full(n_classes, pooled)
        for k, dists in loo.items():
            if len(dists) >= _MIN_OWN_LOO:
                thresholds[k] = np.quantile(dists, self.threshold_quantile)
        return thresholds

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
        """Build one template per class (and block) from the training motions.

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
        self._check_config()
        motions = validate_motions(self, X, reset=True)
        y = check_sequence_labels(y, len(motions))
        encoder = LabelEncoder()
        y_encoded = encoder.fit_transform(y)
        self.classes_ = encoder.classes_
        n_classes = len(self.classes_)
        if n_classes < 2:
            raise ValueError(
                f"y holds one class only ({self.classes_[0]!r}); at least two "
                "classes are needed to recognise anything."
            )
        self.unknown_label_ = self._resolve_unknown_label()
        weights = _check_sample_weight(
            sample_weight, np.empty(len(motions)), ensure_non_negative=True
        )
        totals = np.bincount(y_encoded, weights=weights, minlength=n_classes)
        if np.any(totals <= 0):
            empty = self.classes_[totals <= 0]
            raise ValueError(
                f"sample_weight sums to zero for class(es) {list(empty)}; every "
                "class needs a positive total weight to have a template."
            )
        blocks = self._block_values(motions)
        self.blocks_ = [key for key, _ in blocks]
        values = [v for _, v in blocks]
        marginal = [v for key, v in blocks if key[0] == "marginal"]
        self.marginal_scale_ = None
        if marginal:
            pooled = np.concatenate(
                [v.transpose(1, 0, 2).reshape(v.shape[1], -1) for v in marginal], axis=1
            )
            spread = pooled.std(axis=1)
            self.marginal_scale_ = np.where(spread > 1e-12, spread, 1.0)
        self.block_templates_ = self._templates_of(
            values, y_encoded, n_classes, weights
        )
        self.templates_ = self.block_templates_[0]
        self.distance_scales_ = None
        if marginal:
            dep, marg = self._raw_parts(values, self.block_templates_)
            scales = np.array([dep.mean(), marg.mean()])
            self.distance_scales_ = np.where(scales > 1e-12, scales, 1.0)
        if self.alpha is None:
            self.thresholds_ = np.full(n_classes, np.inf)
        elif isinstance(self.alpha, str):
            self.thresholds_ = self._learned_thresholds(values, y_encoded, weights)
        else:
            block_w = self._block_weights(self.blocks_)
            self.thresholds_ = sum(
                w * template_thresholds(p, self.alpha)
                for w, p in zip(block_w, self.block_templates_, strict=True)
            )
        return self

    def _distances(self, X):
        check_is_fitted(self)
        motions = validate_motions(self, X, reset=False)
        values = [v for _, v in self._block_values(motions)]
        return self._combine(*self._raw_parts(values, self.block_templates_))

    def distances_from_matrices(self, matrices):
        """Distances of whole-motion dependence matrices to the templates.

        For configurations with one block (one measure, ``pyramid=(1,)``, no
        marginals), this is what :meth:`transform` computes after the
        dependence matrices; :class:`skcopula.streaming.StreamingRecognizer`
        uses it with matrices it maintains incrementally.

        Parameters
        ----------
        matrices : ndarray of shape (n_motions, m, m)
            Dependence matrices (before shrinkage).

        Returns
        -------
        distances : ndarray of shape (n_motions, n_classes)
        """
        check_is_fitted(self)
        if len(self.blocks_) != 1:
            raise ValueError(
                "distances_from_matrices needs a classifier with a single block "
                "(one measure, pyramid=(1,), no marginals); this one has "
                f"{len(self.blocks_)} blocks."
            )
        matrices = np.asarray(matrices, dtype=np.float64)
        e = self._shrinkage()
        if e > 0:
            matrices = shrink(matrices, e)
        return self._combine(*self._raw_parts([matrices], self.block_templates_))

    def transform(self, X):
        """Distance of every motion to every template (eq. 10 by default).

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

    def decide(self, distances):
        """Labels from distances to the templates, with rejection.

        Parameters
        ----------
        distances : ndarray of shape (n_motions, n_classes)
            As returned by :meth:`transform`.

        Returns
        -------
        labels : ndarray of shape (n_motions,)
        """
        check_is_fitted(self)
        distances = np.asarray(distances, dtype=np.float64)
        nearest = distances.argmin(axis=1)
        labels = self.classes_[nearest]
        least = distances[np.arange(len(nearest)), nearest]
        return _labels_with_unknown(
            labels, least > self.thresholds_[nearest], self.unknown_label_
        )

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
        return self.decide(self._distances(X))

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.two_d_array = False
        tags.input_tags.three_d_array = True
        return tags
