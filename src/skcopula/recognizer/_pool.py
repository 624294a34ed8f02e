"""The experts judging the view features and their pool (:class:`_PooledVote`)."""

import warnings

import numpy as np
from scipy.optimize import minimize, minimize_scalar
from scipy.special import log_softmax
from sklearn.base import BaseEstimator, ClassifierMixin

from ..templates import leave_one_out_factor, weighted_templates
from ._neighbour import neighbour_distances, neighbour_weights
from ._ridge import DEFAULT_ALPHAS, loo_ridge

__all__ = [
    "DEFAULT_EXPERTS",
    "EXPERTS",
    "MIN_TREES",
    "N_TREES",
    "TREES_MIN_MOTIONS",
    "TREES_MIN_PER_CLASS",
    "TREE_MAX_FEATURES",
    "TREE_MOTIONS",
]

#: The experts that judge the view features, pooled.
EXPERTS = ("ridge", "template", "neighbour", "trees")
#: The default experts: all four. The trees join only with enough motions
#: (:data:`TREES_MIN_PER_CLASS` and :data:`TREES_MIN_MOTIONS`), the
#: neighbour beside another linear expert only where the trees do not
#: (too few motions for them, or ``"trees"`` not among the experts).
DEFAULT_EXPERTS = EXPERTS
#: The trees expert: extremely randomised trees with QUANT's settings (a
#: tenth of the features tried at every split, entropy), bootstrap samples
#: for out-of-bag decisions. ``N_TREES`` trees up to ``TREE_MOTIONS /
#: N_TREES`` training motions, then ``TREE_MOTIONS`` divided by their
#: number, at least ``MIN_TREES``: the fit's cost (trees times motions)
#: stops growing with the motions (what fewer trees cost in accuracy:
#: ``docs/recognizer.md``).
N_TREES = 200
MIN_TREES = 32
TREE_MOTIONS = 40_000
TREE_MAX_FEATURES = 0.1
#: Training motions the trees expert needs to join the pool beside a linear
#: expert: every class at least ``TREES_MIN_PER_CLASS``, and at least
#: ``TREES_MIN_MOTIONS`` in all; below, the model is the linear experts'
#: alone, the neighbour expert among them. Both thresholds were chosen on
#: the development panel's learning curve and 1/10 protocol
#: (``docs/recognizer.md``).
TREES_MIN_PER_CLASS = 5
TREES_MIN_MOTIONS = 64


def _fit_temperature(decision, y_index):
    """Temperature of the softmax with the least log-loss on held-out decisions."""

    def log_loss(log_t):
        p = log_softmax(decision / np.exp(log_t), axis=1)
        return -np.mean(p[np.arange(len(p)), y_index])

    result = minimize_scalar(log_loss, bounds=(-7.0, 7.0), method="bounded")
    return float(np.exp(result.x))


def _pool_weights(decisions, y_index, held):
    """Weight of every expert's decision: least log-loss of their weighted sum.

    ``decisions`` maps the experts to their held-out decisions of the
    training motions ``(n, n_classes)``; the weights (between ``e^-7`` and
    ``e^7``, fitted on their logarithms) minimise the log-loss of the
    softmax of the weighted sum on the motions ``held`` (those with a
    held-out decision), so that an expert that held out badly, or that says
    what another already says, gets little weight. With fewer than two such
    motions the first expert alone decides.
    """
    names = list(decisions)
    if held.sum() < 2:
        return {name: float(i == 0) for i, name in enumerate(names)}
    parts = [decisions[name][held] for name in names]
    rows = np.arange(int(held.sum())), y_index[held]

    def log_loss(log_w):
        pooled = sum(np.exp(w) * d for w, d in zip(log_w, parts, strict=True))
        return -np.mean(log_softmax(pooled, axis=1)[rows])

    bounds = [(-7.0, 7.0)] * len(names)
    result = minimize(log_loss, np.zeros(len(names)), method="L-BFGS-B", bounds=bounds)
    return {name: float(np.exp(w)) for name, w in zip(names, result.x, strict=True)}


def _view_weights(F, view_slices):
    """Mean of the features and a weight per column: views of equal mean square.

    Every view's columns get ``1 / sqrt(n_views * e)``, ``e`` the mean over
    the motions of the squared norm of the view's centred features, so that
    every view weighs the same in a squared distance of weighted features.
    """
    mean = F.mean(axis=0)
    weights = np.ones(F.shape[1])
    for sl in view_slices:
        centred = F[:, sl] - mean[sl]
        norm = np.mean(np.einsum("ij,ij->i", centred, centred))
        weights[sl] = 1.0 / np.sqrt(max(norm, 1e-300) * len(view_slices))
    return mean, weights


def _n_trees(n_motions):
    """Trees of the trees expert fitted on ``n_motions`` motions."""
    return int(np.clip(TREE_MOTIONS // max(n_motions, 1), MIN_TREES, N_TREES))


def _squared_distances(G, templates):
    """Squared Euclidean distances of the rows of G to every template."""
    d = (
        np.einsum("ij,ij->i", G, G)[:, None]
        - 2.0 * G @ templates.T
        + np.einsum("ij,ij->i", templates, templates)[None, :]
    )
    return np.maximum(d, 0.0)


class _PooledVote(ClassifierMixin, BaseEstimator):
    """The experts on the view features, pooled: ridge votes, templates, trees.

    ``y`` are class indices ``0 .. K-1``. The ridge expert is one
    leave-one-out ridge per view (targets +1 for the class, -1 for the
    others), its decision the sum of the views'. The template expert is the
    nearest class mean (a template, as in the paper's eq. 9) of the centred
    features, every view weighted so that its mean squared norm is
    ``1 / n_views``. Each expert's decision is divided by a temperature
    fitted on its leave-one-out decisions (the ridge's in closed form, the
    templates' by rebuilding the own-class mean without the motion), and the
    linear part is their mean: a log-linear pool, in which an expert that
    held out badly has a large temperature and little say. The trees expert
    (extremely randomised trees, ``_n_trees`` of them) joins when the
    training motions are enough (``TREES_MIN_MOTIONS``,
    ``TREES_MIN_PER_CLASS``); the linear part and the trees' log-votes are
    then summed with the weights of least log-loss on their held-out
    decisions (``pool_weights_``).
    """

    def __init__(
        self,
        view_slices=None,
        alphas=DEFAULT_ALPHAS,
        experts=DEFAULT_EXPERTS,
        random_state=0,
    ):
        self.view_slices = view_slices
        self.alphas = alphas
        self.experts = experts
        self.random_state = random_state

    def _ridge(self, F, Y):
        self.alpha_ = []
        coef = np.zeros((Y.shape[1], F.shape[1]))
        intercept = np.zeros(Y.shape[1])
        loo = np.zeros_like(Y)
        for sl in self.view_slices:
            alpha, w, b, held_out = loo_ridge(F[:, sl], Y, self.alphas)
            self.alpha_.append(alpha)
            coef[:, sl] = w.T
            intercept += b
            loo += held_out
        return coef, intercept, loo

    def _standardised(self, F):
        """Features centred, every view weighted to the same mean square."""
        return (F - self.mean_) * self.weights_

    def _neighbour_rows(self, F):
        """Features as the neighbour expert measures them (its table's rows)."""
        return (F - self.mean_) * self.neighbour_weights_

    def _templates(self, F, y):
        G = self._standardised(F)
        templates = weighted_templates(G, y, self.n_classes_)  # eq. 9
        loo = _squared_distances(G, templates)
        rows = np.arange(len(y))
        # Without motion i its class mean moves away from it: x - m' equals
        # n / (n - 1) (x - m); a class of one motion has no template left.
        factor = leave_one_out_factor(y, self.n_classes_)
        alone = np.isinf(factor)
        loo[rows, y] = np.where(
            alone, np.inf, loo[rows, y] * np.where(alone, 1.0, factor) ** 2
        )
        return templates, loo

    def _neighbour(self, F, y, held):
        """Fit the neighbour expert; its held-out distances (self excluded)."""
        G = self._standardised(F)
        self.neighbour_weights_ = self.weights_ * neighbour_weights(G, self.view_slices)
        order = np.argsort(y, kind="stable")
        self.neighbour_table_ = self._neighbour_rows(F[order])
        self.neighbour_starts_ = np.searchsorted(y[order], np.arange(self.n_classes_))
        loo = np.empty((len(y), self.n_classes_))
        loo[order] = neighbour_distances(
            self.neighbour_table_,
            self.neighbour_table_,
            self.neighbour_starts_,
            exclude_self=True,
        )
        if held.sum() >= 2:
            t = _fit_temperature(-loo[held], y[held])
        else:  # one motion per class: the typical distance between them
            # (row i of the sorted held-out distances is class i's motion;
            # off the diagonal, its distances to the other classes')
            gap = np.median(loo[order][np.triu_indices(self.n_classes_, 1)])
            t = float(gap) if gap > 0 else 1.0
        self.temperatures_["neighbour"] = t
        return loo

    def fit(self, F, y):
        y = np.asarray(y)
        self.n_classes_ = int(y.max()) + 1
        self.n_features_in_ = F.shape[1]
        Y = -np.ones((len(y), self.n_classes_))
        Y[np.arange(len(y)), y] = 1.0
        # Motions whose class has another motion: the only ones with a
        # meaningful held-out decision.
        held = np.bincount(y, minlength=self.n_classes_)[y] > 1
        # Every view weighed the same (templates, unknown-ness): centred,
        # each view scaled to the same mean squared norm.
        self.mean_, self.weights_ = _view_weights(F, self.view_slices)
        self.temperatures_ = {}
        loo_parts = []
        if "ridge" in self.experts:
            self.ridge_coef_, self.ridge_intercept_, loo = self._ridge(F, Y)
            t = _fit_temperature(loo[held], y[held]) if held.sum() >= 2 else 1.0
            self.temperatures_["ridge"] = t
            loo_parts.append(loo / t)
        if "template" in self.experts:
            self.templates_, loo = self._templates(F, y)
            if held.sum() >= 2:
                finite = np.where(np.isfinite(loo[held]), loo[held], np.nan)
                filled = np.where(np.isnan(finite), np.nanmax(finite), finite)
                t = _fit_temperature(-filled, y[held])
            else:  # one motion per class: the typical gap between templates
                gaps = _squared_distances(self.templates_, self.templates_)
                gap = np.median(gaps[np.triu_indices(self.n_classes_, 1)])
                t = float(gap) if gap > 0 else 1.0
            self.temperatures_["template"] = t
            loo_parts.append(-loo / t)
        counts = np.bincount(y, minlength=self.n_classes_)
        enough = counts.min() >= TREES_MIN_PER_CLASS and len(y) >= TREES_MIN_MOTIONS
        # The neighbour where the trees do not join (too few motions, or
        # not among the experts) and with a held-out decision to calibrate
        # it on; or alone among the linear experts.
        trees_join = enough and "trees" in self.experts
        if "neighbour" in self.experts and (
            not loo_parts or (held.sum() >= 2 and not trees_join)
        ):
            loo = self._neighbour(F, y, held)
            loo_parts.append(-loo / self.temperatures_["neighbour"])
        self.held_out_ = held
        linear = sum(loo_parts) / len(loo_parts) if loo_parts else 0.0
        self.pool_weights_ = {"linear": 1.0} if loo_parts else {}
        if "trees" in self.experts and (not loo_parts or enough):
            loo_trees = self._trees(F, y)
            parts = {"linear": linear} if loo_parts else {}
            parts["trees"] = loo_trees
            self.pool_weights_ = _pool_weights(parts, y, held)
            linear = self.pool_weights_.get("linear", 0.0) * linear
            linear = linear + self.pool_weights_["trees"] * loo_trees
        self.loo_decision_ = linear
        if held.sum() >= 2:
            self.temperature_ = _fit_temperature(self.loo_decision_[held], y[held])
        else:
            self.temperature_ = 1.0
        self._linear_part()
        return self

    def _trees(self, F, y):
        """Fit the trees expert; its out-of-bag log-probabilities."""
        from sklearn.ensemble import ExtraTreesClassifier

        self.trees_ = ExtraTreesClassifier(
            n_estimators=_n_trees(len(y)),
            max_features=TREE_MAX_FEATURES,
            criterion="entropy",
            bootstrap=True,
            oob_score=True,
            random_state=self.random_state,
            n_jobs=1,
        )
        with warnings.catch_warnings():  # a motion in every bootstrap sample
            warnings.simplefilter("ignore", UserWarning)
            self.trees_.fit(F, y)
        oob = np.nan_to_num(self.trees_.oob_decision_function_, nan=0.0)
        # A motion no tree left out has no held-out vote: uniform.
        oob[oob.sum(axis=1) == 0] = 1.0 / self.n_classes_
        return self._log_votes(oob)

    def _log_votes(self, proba):
        """Log of the trees' vote shares, floored at half a tree's vote."""
        return np.log(np.maximum(proba, 0.5 / len(self.trees_.estimators_)))

    def _linear_part(self):
        """The decision as one linear model, up to a term common to all classes."""
        n_experts = len(self.temperatures_)
        coef = 0.0
        intercept = 0.0
        if "ridge" in self.temperatures_:
            t = self.temperatures_["ridge"]
            coef = coef + self.ridge_coef_ / t
            intercept = intercept + self.ridge_intercept_ / t
        if "template" in self.temperatures_:
            t = self.temperatures_["template"]
            # -|G - c|^2 = -|G|^2 + 2 G.c - |c|^2 with G = (F - mean) * weights
            scaled = self.templates_ * self.weights_
            coef = coef + 2.0 * scaled / t
            intercept = (
                intercept
                - (
                    2.0 * scaled @ self.mean_
                    + np.einsum("ij,ij->i", self.templates_, self.templates_)
                )
                / t
            )
        weight = self.pool_weights_.get("linear", 0.0)
        self.coef_ = weight * coef / max(n_experts, 1)
        self.intercept_ = weight * intercept / max(n_experts, 1)
        if isinstance(self.coef_, float):  # the trees expert alone
            self.coef_ = np.zeros((self.n_classes_, self.n_features_in_))
            self.intercept_ = np.zeros(self.n_classes_)

    def _linear_decision(self, F):
        """The linear experts' pooled decision (before weighting).

        Row by row: every product is an ``einsum`` (a sum over the features
        of one row at a time), not a matrix product, whose rounding depends
        on the number of rows, and every neighbour distance is one pair's;
        so a motion's decision is the one it has alone, bit for bit, in a
        batch of any size.
        """
        parts = []
        if "ridge" in self.temperatures_:
            ridge = np.einsum("ij,kj->ik", F, self.ridge_coef_)
            parts.append((ridge + self.ridge_intercept_) / self.temperatures_["ridge"])
        if "template" in self.temperatures_:
            G = self._standardised(F)
            t = self.templates_
            distances = (
                np.einsum("ij,ij->i", G, G)[:, None]
                - 2.0 * np.einsum("ij,kj->ik", G, t)
                + np.einsum("ij,ij->i", t, t)[None, :]
            )
            distances = np.maximum(distances, 0.0)
            parts.append(-distances / self.temperatures_["template"])
        if "neighbour" in self.temperatures_:
            distances = neighbour_distances(
                self._neighbour_rows(F), self.neighbour_table_, self.neighbour_starts_
            )
            parts.append(-distances / self.temperatures_["neighbour"])
        return sum(parts) / len(parts)

    def decision_function(self, F):
        """Pooled decision; a motion's is the one it has alone, bit for bit.

        The linear part is computed row by row (:meth:`_linear_decision`);
        the trees' votes of a motion do not depend on the rows predicted
        with it either (every tree's leaf values are summed tree by tree,
        row by row).
        """
        F = np.asarray(F)
        decision = 0.0
        weight = self.pool_weights_.get("linear", 0.0)
        if weight:
            decision = weight * self._linear_decision(F)
        if "trees" in self.pool_weights_:
            votes = self._log_votes(self.trees_.predict_proba(F))
            decision = decision + self.pool_weights_["trees"] * votes
        return decision

    def predict(self, F):
        return np.argmax(self.decision_function(F), axis=1)
