"""Every scikit-learn private name skcopula uses, in one place.

scikit-learn's private API (``_fit_context``, the parameter-validation
helpers, ``_check_sample_weight``) can move between releases; importing it
here only means one module to adapt. :func:`final_estimator` unwraps the
meta-estimators of a fitted model to the estimator that predicts,
:func:`through_steps` also passes the input through the steps before it, and
:func:`fit_kwargs` routes ``sample_weight`` to a Pipeline's last step.
"""

from sklearn.base import _fit_context
from sklearn.metrics._scorer import _BaseScorer
from sklearn.pipeline import Pipeline
from sklearn.utils import _safe_indexing
from sklearn.utils._param_validation import (
    HasMethods,
    Interval,
    StrOptions,
    validate_params,
)
from sklearn.utils.metadata_routing import _raise_for_params, _routing_enabled
from sklearn.utils.metaestimators import _BaseComposition
from sklearn.utils.validation import (
    _check_method_params,
    _check_sample_weight,
    _num_samples,
)

__all__ = [
    "HasMethods",
    "Interval",
    "StrOptions",
    "_BaseComposition",
    "_BaseScorer",
    "_check_method_params",
    "_check_sample_weight",
    "_raise_for_params",
    "_routing_enabled",
    "_fit_context",
    "_num_samples",
    "_safe_indexing",
    "MotionInputMixin",
    "final_estimator",
    "fit_kwargs",
    "shown",
    "through_steps",
    "validate_params",
]


class MotionInputMixin:
    """Tags of an estimator on collections of motions: 3-D input, not 2-D.

    scikit-learn's common checks then know not to feed it 2-D tables.
    """

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.two_d_array = False
        tags.input_tags.three_d_array = True
        return tags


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
    >>> from skcopula._compat import final_estimator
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
    >>> from skcopula._compat import through_steps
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
    >>> from skcopula._compat import fit_kwargs
    >>> fit_kwargs(make_pipeline(StandardScaler(), LogisticRegression()), [1, 2])
    {'logisticregression__sample_weight': [1, 2]}
    """
    if sample_weight is None:
        return {}
    if isinstance(estimator, Pipeline):
        return {f"{estimator.steps[-1][0]}__sample_weight": sample_weight}
    return {"sample_weight": sample_weight}


def shown(value):
    """``value`` as a message prints it: numpy scalars as Python values.

    numpy 2 writes the ``repr`` of its scalars with their type
    (``np.float64(0.5)``); a message about a parameter or a label should say
    ``0.5`` whether it came from a list or from ``np.linspace``.

    Parameters
    ----------
    value : object
        Any value.

    Returns
    -------
    value : object
        ``value.item()`` for a numpy scalar, ``value.tolist()`` for an
        array, else ``value`` itself.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._compat import shown
    >>> f"got {shown(np.float64(0.5))!r}, {shown(np.array([1, 2]))!r}"
    'got 0.5, [1, 2]'
    """
    import numpy as np

    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value
