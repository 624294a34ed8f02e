"""A fitted Pipeline or search, seen from the estimator inside it.

:func:`final_estimator` unwraps the meta-estimators of a fitted model to the
estimator that predicts (the last step of a Pipeline, the
``best_estimator_`` of a search, repeatedly), :func:`through_steps` also
passes the input through the steps before it, and :func:`fit_kwargs` routes
``sample_weight`` to a Pipeline's last step (without metadata routing).
"""

from sklearn.pipeline import Pipeline

__all__ = ["final_estimator", "fit_kwargs", "through_steps"]


def final_estimator(estimator):
    """The estimator that predicts: last Pipeline step, fitted search's best.

    Pipelines are unwrapped to their last step and fitted searches
    (``GridSearchCV`` ...) to ``best_estimator_``, repeatedly; any other
    estimator is returned as it is.

    Parameters
    ----------
    estimator : estimator
        A (fitted) estimator, Pipeline or search.

    Returns
    -------
    final : estimator

    Examples
    --------
    >>> from sklearn.pipeline import make_pipeline
    >>> from sklearn.preprocessing import StandardScaler
    >>> from sklearn.linear_model import LogisticRegression
    >>> from skcopula._pipelines import final_estimator
    >>> final_estimator(make_pipeline(StandardScaler(), LogisticRegression()))
    LogisticRegression()
    """
    return _unwrap(estimator, _NO_INPUT, None)[0]


def through_steps(estimator, X, method=None):
    """An unwrapped estimator and ``X`` as the steps before it pass it on.

    Pipelines transform ``X`` through every step but the last (``None`` and
    ``"passthrough"`` steps pass it as it is) and are unwrapped to their last
    step, fitted searches to ``best_estimator_``, repeatedly, as
    :func:`final_estimator` unwraps them. With ``method``, the unwrapping
    stops at the first estimator that has ``method``.

    Parameters
    ----------
    estimator : estimator
        A fitted estimator, Pipeline or search.
    X : object
        The input of ``estimator``.
    method : str, default=None
        Name of the method looked for; None unwraps to the final estimator.

    Returns
    -------
    holder : estimator or None
        The final estimator, or the first one with ``method`` (None when no
        estimator on the way has it).
    Xt : object
        ``X`` as the steps before ``holder`` transform it.

    Examples
    --------
    >>> import numpy as np
    >>> from sklearn.pipeline import make_pipeline
    >>> from sklearn.preprocessing import FunctionTransformer
    >>> from sklearn.linear_model import LogisticRegression
    >>> from skcopula._pipelines import through_steps
    >>> pipe = make_pipeline(FunctionTransformer(np.negative), LogisticRegression())
    >>> pipe = pipe.fit([[0.0], [1.0]], [0, 1])
    >>> final, Xt = through_steps(pipe, np.array([[2.0]]))
    >>> final, Xt.tolist()
    (LogisticRegression(), [[-2.0]])
    """
    return _unwrap(estimator, X, method)


#: The input of :func:`final_estimator`'s walk: none, nothing is transformed.
_NO_INPUT = object()


def _unwrap(estimator, X, method):
    """The one walk of :func:`final_estimator` and :func:`through_steps`."""
    while method is None or not hasattr(estimator, method):
        if isinstance(estimator, Pipeline):
            if X is not _NO_INPUT:
                for _, step in estimator.steps[:-1]:
                    if step is not None and step != "passthrough":
                        X = step.transform(X)
            estimator = estimator.steps[-1][1]
        elif hasattr(estimator, "best_estimator_"):
            estimator = estimator.best_estimator_
        else:
            return (estimator if method is None else None), X
    return estimator, X


def fit_kwargs(estimator, sample_weight):
    """``fit`` keyword arguments passing ``sample_weight`` to the final step.

    Parameters
    ----------
    estimator : estimator
        The estimator to fit; a Pipeline gets ``<last step>__sample_weight``.
    sample_weight : array-like or None
        The weights; None gives no argument.

    Returns
    -------
    kwargs : dict

    Examples
    --------
    >>> from sklearn.pipeline import make_pipeline
    >>> from sklearn.preprocessing import StandardScaler
    >>> from sklearn.linear_model import LogisticRegression
    >>> from skcopula._pipelines import fit_kwargs
    >>> fit_kwargs(make_pipeline(StandardScaler(), LogisticRegression()), [1, 2])
    {'logisticregression__sample_weight': [1, 2]}
    """
    if sample_weight is None:
        return {}
    if isinstance(estimator, Pipeline):
        return {f"{estimator.steps[-1][0]}__sample_weight": sample_weight}
    return {"sample_weight": sample_weight}
