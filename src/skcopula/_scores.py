"""Scores of fitted classifiers to every class, for rejections and metrics.

:func:`score_matrix` gives the scores of every motion to every class (lower
is closer) of a template classifier, a Pipeline ending in one, or any
classifier with ``decision_function``; :func:`rejection_matrix` the scores a
rejection thresholds, where the final estimator has its own. They serve
:class:`~skcopula.rejection.OpenSetClassifier` and
:func:`~skcopula.metrics.unknown_score` alike.
"""

import numpy as np

from ._pipelines import final_estimator, through_steps

__all__ = ["rejection_matrix", "score_matrix"]


def score_matrix(estimator, X, n_classes):
    """Scores of every motion to every class, lower is closer.

    Template classifiers (a ``transform`` returning one column per class)
    give their distances; other classifiers give minus their
    ``decision_function``, the binary ``(n,)`` form expanded to two columns.
    """
    if hasattr(final_estimator(estimator), "transform"):
        distances = np.asarray(estimator.transform(X), dtype=np.float64)
        if distances.ndim == 2 and distances.shape[1] == n_classes:
            return distances
    if not hasattr(estimator, "decision_function"):
        raise TypeError(
            f"{type(final_estimator(estimator)).__name__} has neither a transform "
            "returning one distance per class nor a decision_function; "
            "OpenSetClassifier needs one of them to score motions."
        )
    decision = np.asarray(estimator.decision_function(X), dtype=np.float64)
    if decision.ndim == 1:
        # scikit-learn's binary form: positive when classes_[1] is preferred.
        decision = np.column_stack([-decision, decision])
    return -decision


def rejection_matrix(estimator, X):
    """Scores to every class that a rejection thresholds, or None.

    A final estimator with ``unknown_distances(X)`` (one score per class,
    lower is closer, on the scale of its ``leave_one_out_distances``) gives
    those, after the steps of a Pipeline before it; otherwise None, and the
    class scores of :func:`score_matrix` are thresholded.
    """
    if not hasattr(final_estimator(estimator), "unknown_distances"):
        return None
    final, Z = through_steps(estimator, X)
    return np.asarray(final.unknown_distances(Z), dtype=np.float64)
