"""The methods the benchmark can compare, by name.

A *method* is a name and a factory: ``factory(n_points, random_state)``
returns a fresh, unfitted estimator that takes raw motions, with its own
filtering and re-sampling to ``n_points`` frames inside (usually a
:class:`~sklearn.pipeline.Pipeline` starting with
``LowPassResampler(n_points=n_points)``); ``n_points`` is an int, the x-axis
of the paper's Figs. 7-11, or None (every frame). :func:`make_method` builds
one.

The four methods of the paper (Section IV) are registered with
``paper=True`` and are the benchmark's default: ``EC`` (the paper's
:class:`~skcopula.CopulaTemplateClassifier` with its defaults), ``TC``,
``GMM`` and ``HMM`` (the baselines of :mod:`skcopula.baselines` with their
defaults). ``HMM-paper`` is the HMM under
:data:`~skcopula.baselines.PAPER_HMM_PARAMS`, the configuration that collapses
with one training motion per class as the paper's HMM did. The variants
beyond the paper are compositions of the library's pieces
(:class:`~skcopula.CopulaMatrices`, :class:`~skcopula.MarginalQuantiles`,
:class:`~skcopula.NearestTemplate`, :class:`~skcopula.DistanceFusion`,
:class:`~skcopula.rejection.OpenSetClassifier`, :class:`~skcopula.DependenceFeatures`).

Further methods are added by name with :func:`register_method`, either by a
user at run time or in :data:`_BUILTIN_METHODS` below.
"""

from dataclasses import dataclass

from sklearn.pipeline import make_pipeline

from .._segments import pyramid_weights
from ..classification import CopulaTemplateClassifier
from ..fusion import DistanceFusion
from ..matrices import CopulaMatrices, MarginalQuantiles
from ..nearest import NearestTemplate
from ..preprocessing import LowPassResampler
from ..rejection import OpenSetClassifier

__all__ = [
    "Method",
    "available_methods",
    "get_method",
    "make_method",
    "paper_methods",
    "register_method",
]


@dataclass(frozen=True)
class Method:
    """A registered method: its name, factory and description.

    Parameters
    ----------
    name : str
        Name used on the command line (``--methods``) and in the tables.
    factory : callable
        ``factory(n_points, random_state)`` returning a fresh estimator.
    paper : bool
        Whether the method is one of the paper's four (the default set).
    default : bool
        Whether the method is a row of a benchmark run without ``methods``,
        after the paper's (see :func:`skcopula.experiments.default_methods`).
    description : str
        One line for ``skcopula benchmark --list-methods`` and the docs.
    """

    name: str
    factory: object
    paper: bool = False
    description: str = ""
    default: bool = False


_REGISTRY: dict[str, Method] = {}


def register_method(
    name, factory, *, paper=False, description="", default=False, replace=False
):
    """Register a method under ``name``.

    Parameters
    ----------
    name : str
        Name of the method; letters, digits, ``-``, ``_`` and ``.`` only (no
        commas: ``--methods`` is a comma list).
    factory : callable
        ``factory(n_points, random_state)`` returning a fresh, unfitted
        estimator on raw motions that re-samples them to ``n_points`` frames
        (an int, or None for every frame).
    paper : bool, default=False
        Whether the method is one of the paper's (run by default).
    description : str, default=""
        One-line description.
    default : bool, default=False
        Whether the method is run, after the paper's, when no methods are
        named (``skcopula benchmark`` without ``--methods``).
    replace : bool, default=False
        Allow replacing a method already registered under ``name``.

    Returns
    -------
    method : Method
        The registered method.

    Examples
    --------
    >>> from sklearn.pipeline import make_pipeline
    >>> from skcopula import CopulaTemplateClassifier, LowPassResampler
    >>> from skcopula.experiments.registry import register_method, get_method
    >>> def max_norm(n_points, random_state):
    ...     return make_pipeline(
    ...         LowPassResampler(n_points=n_points), CopulaTemplateClassifier(t=float("inf"))
    ...     )
    >>> _ = register_method(
    ...     "EC-max", max_norm, description="EC, max-norm distance", replace=True
    ... )
    >>> get_method("EC-max").description
    'EC, max-norm distance'
    """
    if not isinstance(name, str) or not name:
        raise TypeError(f"name must be a non-empty str; got {name!r}.")
    bad = set(name) - set(
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_."
    )
    if bad:
        raise ValueError(
            f"Method name {name!r} has characters other than letters, digits, "
            f"'-', '_' and '.': {sorted(bad)}."
        )
    if name.lower() == "all":
        raise ValueError("'all' is reserved: --methods all runs every method.")
    if not callable(factory):
        raise TypeError(f"factory must be callable; got {factory!r}.")
    if name in _REGISTRY and not replace:
        raise ValueError(
            f"A method named {name!r} is already registered; pass replace=True "
            "to replace it."
        )
    method = Method(name, factory, bool(paper), str(description), bool(default))
    _REGISTRY[name] = method
    return method


def available_methods():
    """Names of every registered method, in registration order.

    Returns
    -------
    names : list of str

    Examples
    --------
    >>> from skcopula.experiments.registry import available_methods
    >>> available_methods()[:4]
    ['EC', 'TC', 'GMM', 'HMM']
    """
    return list(_REGISTRY)


def paper_methods():
    """Names of the paper's methods (the benchmark's default).

    Returns
    -------
    names : list of str

    Examples
    --------
    >>> from skcopula.experiments.registry import paper_methods
    >>> paper_methods()
    ['EC', 'TC', 'GMM', 'HMM']
    """
    return [name for name, method in _REGISTRY.items() if method.paper]


def get_method(name):
    """Return the registered method ``name``.

    Parameters
    ----------
    name : str

    Returns
    -------
    method : Method

    Raises
    ------
    KeyError
        If no method is registered under ``name``; the message lists them.

    Examples
    --------
    >>> from skcopula.experiments.registry import get_method
    >>> get_method("EC").paper
    True
    """
    try:
        return _REGISTRY[name]
    except KeyError:
        raise KeyError(
            f"Unknown method {name!r}; registered methods: "
            f"{', '.join(available_methods())}."
        ) from None


def make_method(name, *, n_points=None, random_state=None):
    """Build a fresh, unfitted estimator of the method ``name``.

    Parameters
    ----------
    name : str
        A registered method.
    n_points : int or None, default=None
        Number of re-sampled points of every motion; None keeps every frame.
    random_state : int or None, default=None
        Seed of the method's estimators.

    Returns
    -------
    estimator : estimator
        It takes raw motions.

    Examples
    --------
    >>> from skcopula.experiments.registry import make_method
    >>> make_method("EC", n_points=15)[0].n_points
    15
    """
    return get_method(name).factory(n_points, random_state)


# --------------------------------------------------------------------------
# Built-in methods


def _ec(n_points, random_state):
    return make_pipeline(
        LowPassResampler(n_points=n_points), CopulaTemplateClassifier()
    )


def _baseline(name, **params):
    """A factory of the baseline ``name`` of :mod:`skcopula.baselines`."""

    def factory(n_points, random_state):
        from .. import baselines

        estimator = getattr(baselines, name)(random_state=random_state, **params)
        return make_pipeline(LowPassResampler(n_points=n_points), estimator)

    return factory


def _hmm_paper(n_points, random_state):
    from ..baselines import PAPER_HMM_PARAMS

    return _baseline("HMMSequenceClassifier", **PAPER_HMM_PARAMS)(
        n_points, random_state
    )


#: A pyramid level ``L`` needs at least ``2 L`` re-sampled points; smaller
#: ``k`` are reported as failed cells.
_PYRAMID = (1, 2, 4)


def _templates(metric="tnorm", **matrix_params):
    """Dependence matrices of the pyramid, nearest template under ``metric``."""
    return make_pipeline(
        CopulaMatrices(pyramid=_PYRAMID, **matrix_params),
        NearestTemplate(metric, block_weights=pyramid_weights(_PYRAMID)),
    )


def _with_marginals(**matrix_params):
    """Pyramid templates fused with 3 marginal quantiles per segment."""
    marginals = make_pipeline(
        MarginalQuantiles(pyramid=_PYRAMID, n_quantiles=3),
        NearestTemplate("minkowski", block_weights=pyramid_weights(_PYRAMID)),
    )
    return DistanceFusion(
        [("dependence", _templates(**matrix_params)), ("marginals", marginals)]
    )


def _composed(build, **params):
    """A factory: the low-pass re-sampler, then ``build(**params)``."""

    def factory(n_points, random_state):
        return make_pipeline(LowPassResampler(n_points=n_points), build(**params))

    return factory


def _learned_alpha(n_points, random_state):
    return make_pipeline(
        LowPassResampler(n_points=n_points),
        OpenSetClassifier(_with_marginals(time_channel=True), reject_rate=0.05),
    )


def _ridge_on_features(*, cutoff=0.2, **feature_params):
    """A factory: dependence features, standardised, then a ridge classifier.

    ``cutoff`` is the low-pass filter's; ``feature_params`` go to
    :class:`~skcopula.DependenceFeatures`.
    """

    def factory(n_points, random_state):
        import numpy as np
        from sklearn.linear_model import RidgeClassifierCV
        from sklearn.preprocessing import StandardScaler

        from ..features import DependenceFeatures

        return make_pipeline(
            LowPassResampler(n_points=n_points, cutoff=cutoff),
            DependenceFeatures(**feature_params),
            StandardScaler(),
            RidgeClassifierCV(alphas=np.logspace(-3, 3, 10)),
        )

    return factory


_MARGINALS = {"pyramid": _PYRAMID, "marginals": "quantiles", "n_quantiles": 3}
#: One whole-motion level: the copula of positions and velocities, marginal
#: quantiles and every channel's trend (the ridge variants' features).
_VELOCITY = {
    "marginals": "quantiles",
    "n_quantiles": 3,
    "time_channel": True,
    "velocity": True,
}

#: The methods registered when the package is imported: ``(name, factory,
#: paper, description)``. New variants of the copula classifier go here.
_BUILTIN_METHODS = [
    ("EC", _ec, True, "Empirical copula templates (the paper's method, defaults)"),
    (
        "TC",
        _baseline("TimeClusteringClassifier"),
        True,
        "Time Clustering (fuzzy c-means + Takagi-Sugeno models)",
    ),
    (
        "GMM",
        _baseline("GMMSequenceClassifier"),
        True,
        "Time-indexed Gaussian mixture per class",
    ),
    (
        "HMM",
        _baseline("HMMSequenceClassifier"),
        True,
        "Gaussian HMM per class (diagonal, variance floor)",
    ),
    ("HMM-paper", _hmm_paper, False, "Gaussian HMM, the paper's collapsing setup"),
    (
        "EC-pyramid",
        _composed(_templates),
        False,
        "EC with a temporal pyramid of templates (levels 1, 2, 4)",
    ),
    (
        "EC-marginals",
        _composed(_with_marginals),
        False,
        "EC-pyramid plus per-channel marginal quantiles (3 per segment)",
    ),
    (
        "EC-trend",
        _composed(_with_marginals, time_channel=True),
        False,
        "EC-marginals plus the dependence of every channel on time",
    ),
    (
        "EC-logeuclid",
        _composed(_templates, metric="log_euclidean", shrinkage=0.1),
        False,
        "EC-pyramid with the log-Euclidean distance of SPD matrices",
    ),
    (
        "EC-riemann",
        _composed(_templates, metric="riemann", shrinkage=0.1),
        False,
        "EC-pyramid with the affine-invariant distance and Frechet means",
    ),
    (
        "EC-learned-alpha",
        _learned_alpha,
        False,
        "EC-trend with thresholds learned from the training distances",
    ),
    (
        "EC-features-ridge",
        _ridge_on_features(**_MARGINALS, time_channel=True),
        False,
        "EC-trend's features (DependenceFeatures) in a ridge classifier",
    ),
    (
        "EC-velocity-ridge",
        _ridge_on_features(cutoff=None, **_VELOCITY),
        False,
        "Copula of positions and velocities (one level) in a ridge classifier",
    ),
    (
        "EC-lagged-ridge",
        _ridge_on_features(cutoff=None, **_VELOCITY, lags=(0.1, 0.25)),
        False,
        "EC-velocity-ridge plus lagged (lead-lag) Spearman's rho at 10% and 25%",
    ),
]

for _name, _factory, _paper, _description in _BUILTIN_METHODS:
    register_method(_name, _factory, paper=_paper, description=_description)


def _recognizer(n_points, random_state):
    from ..recognizer import CopulaRecognizer

    return (
        CopulaRecognizer() if n_points is None else CopulaRecognizer(n_points=n_points)
    )


#: The recommended recogniser: a row of every default benchmark, after the
#: paper's four.
register_method(
    "CopulaRecognizer",
    _recognizer,
    default=True,
    description="The recommended recogniser (copula views, LOO ridge + templates)",
)
