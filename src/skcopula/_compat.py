"""What skcopula takes from scikit-learn's changing internals, in one place.

scikit-learn's private API (``_fit_context``, the parameter-validation
helpers, ``_check_sample_weight``) can move between releases, and its
estimator tags changed form in 1.6; importing the private names here, and
setting the tags of estimators on motions in :class:`MotionInputMixin`,
means one module to adapt.
"""

from sklearn.base import _fit_context
from sklearn.metrics._scorer import _BaseScorer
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
