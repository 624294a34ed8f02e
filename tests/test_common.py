"""scikit-learn's common estimator checks on every public estimator.

The estimators on motions take collections of 2-D arrays, which
scikit-learn's checks do not generate. As tslearn's
``tests/test_estimators.py`` does, the data are supplied by an adapter:
:class:`_OnMotions` turns every row ``x`` of the checks' 2-D data into a
motion of ``_N_FRAMES`` frames whose channel ``j`` is ``x_j * c(t) + d(t)``
(two fixed, different time courses), so that the channel count is the
feature count, the row's values decide the motion's dependence and
marginals, and NaN, infinity and object data reach the estimator unchanged.
Transformers' outputs are flattened to 2-D. The estimators on stacks of
blocks (NearestTemplate, DistanceFusion of them) take 2-D data themselves
and are checked directly. The rejecting configurations
(``CopulaTemplateClassifier(alpha=10)``, ``OpenSetClassifier``,
``CopulaRecognizer(reject_rate=0.05)``) are checked too. The checks that
cannot hold are in ``EXPECTED_FAILED`` with their reason and the pattern of
the failure, and ``test_expected_failures_fail_for_their_reason`` asserts
both: the check fails that way, and passes once nothing is rejected.
"""

import warnings
from functools import partial

import numpy as np
import pandas as pd
import pytest
from sklearn.base import (
    BaseEstimator,
    ClassifierMixin,
    TransformerMixin,
    clone,
    is_classifier,
)
from sklearn.utils.estimator_checks import (
    _yield_all_checks,
    parametrize_with_checks,
)
from sklearn.utils.metaestimators import available_if
from sklearn.utils.validation import check_is_fitted

from skcopula import (
    CopulaMatrices,
    CopulaRecognizer,
    CopulaTemplateClassifier,
    DependenceFeatures,
    DistanceFusion,
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    LowPassResampler,
    MarginalQuantiles,
    NearestTemplate,
    OpenSetClassifier,
    TimeClusteringClassifier,
    _layers,
)

_N_FRAMES = 12
_TIME = np.arange(_N_FRAMES, dtype=np.float64)
_COURSE = np.sin(0.7 * _TIME + 0.3)  # c(t): scaled by the row's values
_DRIFT = _TIME / _N_FRAMES  # d(t): common to every channel


def _to_motions(X):
    """Rows of a 2-D table as motions ``(n, _N_FRAMES, n_features)``."""
    if isinstance(X, pd.DataFrame):
        return [
            pd.DataFrame(np.outer(_COURSE, row) + _DRIFT[:, None], columns=X.columns)
            for row in X.to_numpy(dtype=np.float64)
        ]
    if hasattr(X, "toarray"):
        # Not a form of the data contract: refused here, as check_array would.
        raise TypeError("sparse input is not supported: motions are dense arrays.")
    if not (hasattr(X, "__len__") or hasattr(X, "__array__")):
        return X  # not a sequence: the estimator decides
    arr = np.asarray(X)
    if arr.ndim != 2:
        return X
    try:
        return arr[:, None, :] * _COURSE[None, :, None] + _DRIFT[None, :, None]
    except TypeError:  # non-numeric data: let the estimator say so
        return arr[:, None, :].repeat(_N_FRAMES, axis=1)


def _has(method):
    return lambda self: hasattr(self.estimator, method)


class _OnMotions(BaseEstimator):
    """An estimator on motions, fed the rows of 2-D data as motions."""

    def __init__(self, estimator):
        self.estimator = estimator

    def fit(self, X, y=None, **fit_params):
        self.estimator_ = clone(self.estimator).fit(_to_motions(X), y, **fit_params)
        for attr in ("classes_", "n_features_in_", "feature_names_in_"):
            if hasattr(self.estimator_, attr):
                setattr(self, attr, getattr(self.estimator_, attr))
        return self

    def _call(self, method, X):
        if self.__sklearn_tags__().requires_fit:
            check_is_fitted(self)
            estimator = self.estimator_
        else:  # a stateless transformer transforms unfitted
            estimator = getattr(self, "estimator_", self.estimator)
        out = getattr(estimator, method)(_to_motions(X))
        if method == "transform":
            out = np.asarray(out).reshape(len(out), -1)
        return out

    @available_if(_has("predict"))
    def predict(self, X):
        """Predict the rows' motions."""
        return self._call("predict", X)

    @available_if(_has("predict_proba"))
    def predict_proba(self, X):
        """Class probabilities of the rows' motions."""
        return self._call("predict_proba", X)

    @available_if(_has("decision_function"))
    def decision_function(self, X):
        """Decision scores of the rows' motions."""
        return self._call("decision_function", X)

    @available_if(_has("transform"))
    def transform(self, X):
        """Transform the rows' motions (flattened to 2-D)."""
        return self._call("transform", X)

    def __sklearn_tags__(self):
        tags = clone(self.estimator).__sklearn_tags__()
        tags.input_tags.two_d_array = True
        tags.input_tags.three_d_array = False
        tags.input_tags.sparse = False
        return tags


class _ClassifierOnMotions(ClassifierMixin, _OnMotions):
    """A classifier on motions, fed the rows of 2-D data."""


class _TransformerOnMotions(TransformerMixin, _OnMotions):
    """A transformer on motions, fed the rows of 2-D data."""


class _TemplateOnMotions(ClassifierMixin, TransformerMixin, _OnMotions):
    """A template classifier (a transformer to distances too), fed the rows."""

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        # The rows become motions whose copula keeps the order of the row's
        # values, not their size: the checks' blobs are not separable by rank
        # dependence to the 0.83 of a good classifier.
        tags.classifier_tags.poor_score = True
        return tags


def _on_motions(estimator):
    if is_classifier(estimator):
        has_transform = hasattr(estimator, "transform")
        kind = _TemplateOnMotions if has_transform else _ClassifierOnMotions
    else:
        kind = _TransformerOnMotions
    return kind(estimator)


def _fusion():
    return DistanceFusion(
        [("t1", NearestTemplate(t=1.0)), ("t2", NearestTemplate("minkowski"))],
        weights=[1.0, 0.5],
    )


ON_MOTIONS = [
    CopulaTemplateClassifier(),
    CopulaMatrices(pyramid=(1, 2)),
    MarginalQuantiles(pyramid=(1, 2), n_quantiles=3),
    DependenceFeatures(),
    LowPassResampler(n_points=8),
    TimeClusteringClassifier(random_state=0),
    GMMSequenceClassifier(random_state=0),
    HMMSequenceClassifier(random_state=0),
    CopulaRecognizer(),
    # The rejecting configurations, where the open-set convention lives.
    CopulaTemplateClassifier(alpha=10),
    CopulaRecognizer(reject_rate=0.05),
]
ESTIMATORS = [_on_motions(est) for est in ON_MOTIONS] + [
    NearestTemplate(),
    _fusion(),
    OpenSetClassifier(NearestTemplate()),
]

# Checks that cannot pass, with the reason (imbalanced-learn style) and the
# pattern of the failure the reason explains (asserted by
# test_expected_failures_fail_for_their_reason).
_REJECTS = (
    "a rejecting model gives unknown_label_ (not a class) to the motions beyond "
    "its thresholds, while decision_function is given a known class (the "
    "open-set convention): predict differs from the decision's argmax exactly "
    "at the rejected motions",
    r"(decision_function does not match classifier|Arrays are not equal)",
)
_REJECTING_CHECKS = {
    "check_classifiers_classes": _REJECTS,
    "check_classifiers_train": _REJECTS,
    "check_classifiers_train(readonly_memmap=True)": _REJECTS,
    "check_classifiers_train(readonly_memmap=True,X_dtype=float32)": _REJECTS,
}
EXPECTED_FAILED = {
    "OpenSetClassifier": _REJECTING_CHECKS,
    "CopulaTemplateClassifier(alpha=10)": _REJECTING_CHECKS,
    # check_classifiers_classes rejects none of its motions: it passes.
    "CopulaRecognizer(reject_rate=0.05)": {
        check: _REJECTS
        for check in _REJECTING_CHECKS
        if check != "check_classifiers_classes"
    },
}


def _key(inner):
    """The table's key of an estimator: its class, or its rejecting setting."""
    name = type(inner).__name__
    params = inner.get_params(deep=False)
    if params.get("alpha") is not None:
        return f"{name}(alpha={params['alpha']:g})"
    if name == "CopulaRecognizer" and params.get("reject_rate") is not None:
        return f"{name}(reject_rate={params['reject_rate']:g})"
    return name


def _inner(estimator):
    adapted = type(estimator).__name__.endswith("OnMotions")
    return estimator.estimator if adapted else estimator


def _expected_failed(estimator):
    table = EXPECTED_FAILED.get(_key(_inner(estimator)), {})
    return {check: reason for check, (reason, _) in table.items()}


@parametrize_with_checks(ESTIMATORS, expected_failed_checks=_expected_failed)
def test_sklearn_common_checks(estimator, check):
    """Every public estimator passes scikit-learn's common checks."""
    check(estimator)


def _check_name(check):
    """A check's id as parametrize_with_checks writes it."""
    if isinstance(check, partial):
        kwargs = ",".join(
            f"{k}={getattr(v, '__name__', v)}" for k, v in check.keywords.items()
        )
        return f"{check.func.__name__}({kwargs})" if kwargs else check.func.__name__
    return check.__name__


def _without_rejection(estimator):
    """The same estimator with a rejection that rejects nothing."""
    inner = clone(_inner(estimator))
    if isinstance(inner, CopulaTemplateClassifier):
        inner.set_params(alpha=None)
    elif isinstance(inner, OpenSetClassifier):
        inner.set_params(reject_rate=0.0)
    else:
        inner.set_params(reject_rate=None)
    return inner if type(inner) is type(estimator) else _on_motions(inner)


_XFAIL_CASES = [
    pytest.param(est, check, id=f"{_key(_inner(est))}-{_check_name(check)}")
    for est in ESTIMATORS
    for check in _yield_all_checks(est, legacy=True)
    if _check_name(check) in _expected_failed(est)
]


@pytest.mark.parametrize(("estimator", "check"), _XFAIL_CASES)
def test_expected_failures_fail_for_their_reason(estimator, check):
    """Every expected failure fails with the failure its reason names, and the
    same check passes once the estimator rejects nothing (the reason's cause)."""
    name = type(estimator).__name__
    _, pattern = EXPECTED_FAILED[_key(_inner(estimator))][_check_name(check)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(AssertionError, match=pattern):
            check(name, clone(estimator))
        check(name, _without_rejection(estimator))


def _motion_data(n_per_class=6, n_frames=40, n_channels=3):
    rng = np.random.default_rng(0)
    y = np.repeat([0, 1, 2], n_per_class)
    mixes = rng.normal(size=(3, n_channels, n_channels))
    X = np.stack(
        [rng.normal(size=(n_frames, n_channels)).cumsum(0) @ mixes[k] for k in y]
    )
    return X, y


#: For every estimator with fitted state: new values of its parameters.
_CHANGES = {
    "CopulaTemplateClassifier": {
        "measure": "kendall",
        "t": 1.0,
        "alpha": 0.01,
        "unknown_label": 99,
    },
    "CopulaMatrices": {
        "measure": "kendall",
        "pyramid": (1, 2),
        "time_channel": True,
        "velocity": True,
        "shrinkage": 0.5,
    },
    "MarginalQuantiles": {"pyramid": (1, 2), "n_quantiles": 2, "velocity": True},
    "DependenceFeatures": {
        "measure": "kendall",
        "pyramid": (1, 2),
        "marginals": "quantiles",
        "time_channel": True,
        "velocity": True,
        "lags": (0.1,),
    },
    "NearestTemplate": {"metric": "minkowski", "t": 1.0, "block_weights": [1.0, 3.0]},
    "DistanceFusion": {"weights": [1.0, 9.0], "a__t": np.inf},
    "TimeClusteringClassifier": {"n_clusters": 2, "standardize": False},
    "GMMSequenceClassifier": {"n_components": 1, "standardize": False},
    "HMMSequenceClassifier": {"n_states": 2, "standardize": False},
    "CopulaRecognizer": {"reject_rate": None, "n_points": 8},
    "OpenSetClassifier": {"reject_rate": 0.4, "threshold_rule": "location"},
}


def _stack_data():
    X, y = _motion_data()
    return CopulaMatrices(pyramid=(1, 2)).fit_transform(X)[:, :2], y


_SET_PARAMS_CASES = [
    (CopulaTemplateClassifier(), _motion_data),
    (CopulaMatrices(), _motion_data),
    (MarginalQuantiles(), _motion_data),
    (DependenceFeatures(), _motion_data),
    (NearestTemplate(), _stack_data),
    (
        DistanceFusion([("a", NearestTemplate()), ("b", NearestTemplate(t=1.0))]),
        _stack_data,
    ),
    (TimeClusteringClassifier(random_state=0), _motion_data),
    (GMMSequenceClassifier(random_state=0), _motion_data),
    (HMMSequenceClassifier(random_state=0), _motion_data),
    (CopulaRecognizer(reject_rate=0.05, n_points=16), _motion_data),
    (OpenSetClassifier(NearestTemplate()), _stack_data),
]


def _outputs(estimator, X):
    out = []
    for method in ("predict", "transform", "decision_function", "predict_proba"):
        if hasattr(estimator, method):
            out.append(np.asarray(getattr(estimator, method)(X)))
    return out


@pytest.mark.parametrize(
    ("estimator", "data"),
    _SET_PARAMS_CASES,
    ids=[type(e).__name__ for e, _ in _SET_PARAMS_CASES],
)
def test_set_params_after_fit_changes_no_output(estimator, data):
    """Every parameter is resolved in fit: set_params after fit changes no output."""
    X, y = data()
    fitted = clone(estimator).fit(X, y)
    before = _outputs(fitted, X)
    fitted.set_params(**_CHANGES[type(estimator).__name__])
    for a, b in zip(before, _outputs(fitted, X), strict=True):
        np.testing.assert_array_equal(a, b)
    refitted = clone(fitted).fit(X, y)  # the changes act at the next fit
    assert any(
        a.shape != b.shape or not np.array_equal(a, b)
        for a, b in zip(before, _outputs(refitted, X), strict=True)
    )


#: The layers of docs/architecture.md (one table, skcopula._layers): a module
#: imports its own layer or lower.
LAYERS = {layer.number: set(layer.modules) for layer in _layers.LAYERS}


def _layer(module):
    top = module.split(".")[0]
    for level, names in LAYERS.items():
        if top in names:
            return level
    raise AssertionError(f"module skcopula.{module} is in no layer")


def _imported_names(path, package):
    """``(line, module, name, whether the import names a module)`` of every
    ``from ... import`` of skcopula; ``module`` is relative to the package."""
    import ast

    names = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(node, ast.ImportFrom):
            continue
        if node.level:
            parts = package.split(".")[: len(package.split(".")) - node.level + 1]
            base = ".".join(parts + ([node.module] if node.module else []))
        elif (node.module or "").startswith("skcopula."):
            base = node.module
        else:
            continue
        base = base.removeprefix("skcopula").lstrip(".")
        for alias in node.names:
            names.append((node.lineno, base, alias.name, node.module is not None))
    return names


def _imports(path, package):
    """The skcopula modules a file imports from (relative to the package)."""
    return {
        base if has_module else ".".join(filter(None, (base, name)))
        for _, base, name, has_module in _imported_names(path, package)
    } - {""}


def test_import_graph_follows_the_layers():
    """No module imports a higher layer; the classifier does not import features."""
    from pathlib import Path

    import skcopula

    root = Path(skcopula.__file__).parent
    upward = []
    for path in root.rglob("*.py"):
        rel = path.relative_to(root).with_suffix("")
        if rel.parts == ("__init__",):
            continue  # the package namespace re-exports every layer
        module = ".".join(rel.parts).removesuffix(".__init__")
        package = (
            "skcopula." + ".".join(rel.parts[:-1]) if len(rel.parts) > 1 else "skcopula"
        )
        if path.name == "__init__.py":
            package = "skcopula." + module
        for dep in _imports(path, package):
            if dep.split(".")[0] != module.split(".")[0] and _layer(dep) > _layer(
                module
            ):
                upward.append((module, dep))
    assert upward == []
    assert "features" not in _imports(root / "classification.py", "skcopula")


def _private_imports(root):
    """``file:line imports name`` of every private import across top-level modules.

    A private import is an underscore name (or module) of another top-level
    module of layer 3 or above (estimators, glue, experiments).
    """
    found = []
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).with_suffix("")
        module = ".".join(rel.parts).removesuffix("__init__").rstrip(".")
        package = ".".join(["skcopula", *rel.parts[:-1]])
        me = module.split(".")[0] or "__init__"
        for line, base, name, _ in _imported_names(path, package):
            dotted = ".".join(filter(None, (base, name)))
            top, *rest = dotted.split(".")
            private = [p for p in rest if p.startswith("_") and not p.startswith("__")]
            if top != me and private and _layer(top) >= 3:
                found.append(f"{rel.as_posix()}.py:{line} imports {dotted}")
    return found


def test_no_private_imports_from_estimators_or_glue():
    """No module imports a private name of another estimator or glue module:
    helpers that several estimators share live in the layers below."""
    from pathlib import Path

    import skcopula

    assert _private_imports(Path(skcopula.__file__).parent) == []


def test_private_import_check_finds_what_it_must(tmp_path):
    """Private names of estimators and private glue modules are found; private
    names of lower layers and imports inside one package are not."""
    (tmp_path / "baselines").mkdir()
    (tmp_path / "classification.py").write_text(
        "from .nearest import _x, y\nfrom ._sequences import _z\n"
        "from .dependence import _chunks\n",
        encoding="utf-8",
    )
    (tmp_path / "persistence.py").write_text(
        "def f():\n    from .datasets._loading import A\n", encoding="utf-8"
    )
    (tmp_path / "baselines" / "gmm.py").write_text(
        "from ._base import _segment_means\n", encoding="utf-8"
    )
    assert _private_imports(tmp_path) == [
        "classification.py:1 imports nearest._x",
        "persistence.py:2 imports datasets._loading.A",
    ]


def _frames(X, names):
    return [pd.DataFrame(m, columns=names) for m in X]


_REFIT_CASES = [
    CopulaTemplateClassifier(alpha=10),
    CopulaMatrices(),
    MarginalQuantiles(),
    DependenceFeatures(),
    CopulaRecognizer(reject_rate=0.05, n_points=16),
    OpenSetClassifier(CopulaTemplateClassifier()),
    DistanceFusion([("a", CopulaTemplateClassifier())]),
    TimeClusteringClassifier(random_state=0),
]


@pytest.mark.parametrize(
    "estimator", _REFIT_CASES, ids=[type(e).__name__ for e in _REFIT_CASES]
)
def test_refit_on_other_channels_and_classes_leaves_nothing_stale(estimator):
    """A refit on other channels (named, then not) and classes has exactly the
    state of a fresh fit on them, and predicts as it does."""
    X, y = _motion_data(n_channels=3)
    X2, y2 = _motion_data(n_channels=4, n_frames=30)
    y2 = np.array(["p", "q", "r"])[y2]
    refitted = clone(estimator).fit(_frames(X, ["a", "b", "c"]), y).fit(X2, y2)
    fresh = clone(estimator).fit(X2, y2)
    assert sorted(vars(refitted)) == sorted(vars(fresh))
    assert not hasattr(refitted, "feature_names_in_")
    for a, b in zip(_outputs(refitted, X2), _outputs(fresh, X2), strict=True):
        np.testing.assert_array_equal(a, b)
