"""The fusion of template distances (:class:`DistanceFusion`).

Several template estimators (each a :class:`skcopula.NearestTemplate` or a
pipeline ending with one) are fitted on the same motions; their distances,
each divided by its mean training distance, are weighted and summed. The
fusion follows the template protocol of :mod:`skcopula.nearest`
(``transform`` the distances to the templates, ``leave_one_out_distances``
the held-out ones), so the open-set rejection and live recognition take it
as they take one member. Its public path is ``skcopula.DistanceFusion``
(and ``skcopula.nearest.DistanceFusion``, where 0.2.0 defined it).
"""

import numpy as np
from sklearn.base import clone
from sklearn.utils.metadata_routing import (
    MetadataRouter,
    MethodMapping,
    process_routing,
)
from sklearn.utils.validation import check_is_fitted

from ._compat import (
    _BaseComposition,
    _check_sample_weight,
    _fit_context,
    _raise_for_params,
    _routing_enabled,
)
from ._pipelines import fit_kwargs
from .nearest import TemplateClassifierMixin, template_leave_one_out_distances

__all__ = ["DistanceFusion"]


class DistanceFusion(TemplateClassifierMixin, _BaseComposition):
    """Sum of the distances of several template estimators, each standardised.

    Every member (a template estimator, or a Pipeline ending with one) is
    fitted on the same motions; its distances are divided by their mean over
    the training motions and all templates (``scales_``), so that every
    member is of order one, then weighted and summed. The nearest template
    of the sum wins.

    Parameters
    ----------
    estimators : list of (str, estimator)
        Named members; each has ``transform`` (distances to its templates)
        after ``fit``, and all learn the same classes.
    weights : array-like of shape (n_estimators,), default=None
        Non-negative weight of every member's standardised distance; None
        weighs them equally (1 each).

    Attributes
    ----------
    estimators_ : list of estimator
        The fitted members.
    named_estimators_ : dict
        The fitted members by name.
    scales_ : ndarray of shape (n_estimators,)
        Mean distance of the training motions (weighted by ``sample_weight``)
        to all templates, of every member (1 where it is 0).
    weights_ : ndarray of shape (n_estimators,)
        The weights.
    classes_ : ndarray of shape (n_classes,)
        Class labels, sorted.

    See Also
    --------
    NearestTemplate : The usual member, after a transformer.

    Examples
    --------
    >>> import numpy as np
    >>> from sklearn.pipeline import make_pipeline
    >>> from skcopula import (CopulaMatrices, DistanceFusion, MarginalQuantiles,
    ...                       NearestTemplate)
    >>> rng = np.random.default_rng(0)
    >>> X = rng.normal(size=(6, 30, 3)) + np.repeat([0.0, 2.0], 3)[:, None, None]
    >>> fusion = DistanceFusion([
    ...     ("dependence", make_pipeline(CopulaMatrices(), NearestTemplate())),
    ...     ("marginals", make_pipeline(MarginalQuantiles(), NearestTemplate("minkowski"))),
    ... ], weights=[1.0, 0.5])
    >>> fusion.fit(X, [0, 0, 0, 1, 1, 1]).predict(X[[0, 5]])
    array([0, 1])
    """

    _parameter_constraints: dict = {
        "estimators": [list],
        "weights": ["array-like", None],
    }

    def __init__(self, estimators, *, weights=None):
        self.estimators = estimators
        self.weights = weights

    def get_params(self, deep=True):
        """Parameters of the fusion and, with ``deep``, of its members.

        Parameters
        ----------
        deep : bool, default=True
            Whether to include the members' parameters (``name__param``).

        Returns
        -------
        params : dict
        """
        return self._get_params("estimators", deep=deep)

    def set_params(self, **params):
        """Set parameters of the fusion or of its members (``name__param``).

        Parameters
        ----------
        **params : dict
            Parameters.

        Returns
        -------
        self : DistanceFusion
        """
        self._set_params("estimators", **params)
        return self

    def get_metadata_routing(self):
        """How ``fit`` routes metadata to the members.

        Every member's ``fit`` gets the metadata it (or a step of it)
        requests with ``set_fit_request``. See scikit-learn's metadata
        routing guide.

        Returns
        -------
        routing : sklearn.utils.metadata_routing.MetadataRouter
        """
        router = MetadataRouter(owner=self)
        for name, est in self.estimators:
            router.add(
                **{name: est},
                method_mapping=MethodMapping().add(caller="fit", callee="fit"),
            )
        return router

    def _route_fit(self, sample_weight, fit_params):
        """Every member's fit parameters, by name."""
        names = [name for name, _ in self.estimators]
        if _routing_enabled():
            if sample_weight is not None:
                fit_params = {"sample_weight": sample_weight, **fit_params}
            routed = process_routing(self, "fit", **fit_params)
            return {name: dict(routed[name].fit) for name in names}
        _raise_for_params(fit_params, self, "fit")
        return {name: fit_kwargs(est, sample_weight) for name, est in self.estimators}

    @_fit_context(prefer_skip_nested_validation=False)
    def fit(self, X, y, sample_weight=None, **fit_params):
        """Fit every member and the scale of its distances.

        Parameters
        ----------
        X : collection of motions
            Training motions, as every member takes them.
        y : array-like of shape (n_motions,)
            Class labels.
        sample_weight : array-like of shape (n_motions,), default=None
            Weights of the scales, and passed to every member (to a
            Pipeline's last step); with metadata routing enabled, to the
            members that requested them only.
        **fit_params : dict
            Other metadata, routed to the members that request it (only with
            metadata routing enabled).

        Returns
        -------
        self : DistanceFusion
        """
        names = [name for name, _ in self.estimators]
        if not names or len(set(names)) != len(names):
            raise ValueError(
                f"estimators must be a non-empty list of (name, estimator) with "
                f"distinct names; got names {names!r}."
            )
        self._validate_names(names)
        self.weights_ = (
            np.ones(len(names))
            if self.weights is None
            else np.asarray(self.weights, dtype=np.float64)
        )
        if self.weights_.shape != (len(names),) or np.any(~(self.weights_ >= 0)):
            raise ValueError(
                f"weights must be {len(names)} non-negative numbers (one per "
                f"estimator); got {self.weights!r}."
            )
        params = self._route_fit(sample_weight, fit_params)
        self.estimators_ = [
            clone(est).fit(X, y, **params[name]) for name, est in self.estimators
        ]
        # The members whose leave-one-out distances take the weights.
        self._weighted = [
            any(key.endswith("sample_weight") for key in params[name]) for name in names
        ]
        self.named_estimators_ = dict(zip(names, self.estimators_, strict=True))
        self.classes_ = self.estimators_[0].classes_
        for name, est in self.named_estimators_.items():
            if not np.array_equal(est.classes_, self.classes_):
                raise ValueError(
                    f"estimator {name!r} learned the classes "
                    f"{np.asarray(est.classes_).tolist()}, the first one "
                    f"{np.asarray(self.classes_).tolist()}."
                )
        distances = [est.transform(X) for est in self.estimators_]
        weights = (
            None
            if sample_weight is None
            else _check_sample_weight(sample_weight, distances[0])
        )
        means = np.array(
            [np.average(d.mean(axis=1), weights=weights) for d in distances]
        )
        self.scales_ = np.where(means > 1e-12, means, 1.0)
        first = self.estimators_[0]
        for attr in ("n_features_in_", "feature_names_in_"):
            if hasattr(first, attr):
                setattr(self, attr, getattr(first, attr))
            elif attr in vars(self):  # not stale from a previous fit
                delattr(self, attr)
        return self

    def _combine(self, parts):
        return sum(
            w * d / s
            for w, d, s in zip(self.weights_, parts, self.scales_, strict=True)
        )

    def _distances(self, X):
        check_is_fitted(self)
        return self._combine([est.transform(X) for est in self.estimators_])

    def leave_one_out_distances(self, X, y, sample_weight=None):
        """Weighted sum of the members' standardised leave-one-out distances.

        The scales stay those of ``fit`` (a distance does not change its
        unit when one motion leaves).

        Parameters
        ----------
        X : collection of motions
            The training motions.
        y : array-like of shape (n_motions,)
            Their labels.
        sample_weight : array-like of shape (n_motions,), default=None
            The weights of ``fit``.

        Returns
        -------
        distances : ndarray of shape (n_motions,)
        """
        check_is_fitted(self)
        weighted = getattr(self, "_weighted", [True] * len(self.estimators_))
        return self._combine(
            [
                template_leave_one_out_distances(
                    est, X, y, sample_weight if weights else None
                )
                for est, weights in zip(self.estimators_, weighted, strict=True)
            ]
        )

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        first = self.estimators[0][1] if self.estimators else None
        if first is not None:
            member = first.__sklearn_tags__().input_tags
            tags.input_tags.two_d_array = member.two_d_array
            tags.input_tags.three_d_array = member.three_d_array
        return tags
