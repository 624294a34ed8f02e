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
and are checked directly. The checks that cannot hold for a reason of the
data contract are in ``EXPECTED_FAILED`` with that reason.
"""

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
from sklearn.utils.estimator_checks import parametrize_with_checks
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
]
ESTIMATORS = [_on_motions(est) for est in ON_MOTIONS] + [
    NearestTemplate(),
    _fusion(),
    OpenSetClassifier(NearestTemplate()),
]

# Checks that cannot pass, with the reason (imbalanced-learn style).
_MOTION_MESSAGES = (
    "the one motion validator (skcopula._sequences) words its errors for "
    "motions and channels (e.g. 'X has 1 channels, but ... was fitted with 4 "
    "channels'), not with the literal 2-D phrases this check matches; the "
    "error itself is raised"
)
_MOTIONS = {
    "check_n_features_in_after_fitting": _MOTION_MESSAGES,
    "check_estimators_empty_data_messages": _MOTION_MESSAGES,
    "check_fit2d_predict1d": _MOTION_MESSAGES,
    "check_dtype_object": _MOTION_MESSAGES,
}
_CLASSIFIER = {
    **_MOTIONS,
    "check_requires_y_none": _MOTION_MESSAGES,
}  # the baselines validate labels with check_sequence_labels alone
_TRANSFORMER = _MOTIONS
_BASELINE = _CLASSIFIER
_RANK_DATA = (
    "the rows become motions whose copula keeps the order of the row's "
    "values, not their size: the checks' blobs are not separable by rank "
    "dependence to the check's accuracy of 0.83"
)
_REJECTS = (
    "an open-set classifier rejects about reject_rate of the motions of known "
    "classes by design: some predictions are unknown_label_, which is not in "
    "classes_, and the training accuracy is below the check's bound"
)
EXPECTED_FAILED = {
    "CopulaRecognizer": _CLASSIFIER,
    "OpenSetClassifier": {
        "check_classifiers_classes": _REJECTS,
        "check_classifiers_train": _REJECTS,
        "check_classifiers_train(readonly_memmap=True)": _REJECTS,
        "check_classifiers_train(readonly_memmap=True,X_dtype=float32)": _REJECTS,
    },
    "CopulaTemplateClassifier": {
        **_MOTIONS,
        "check_classifiers_train": _RANK_DATA,
        "check_classifiers_train(readonly_memmap=True)": _RANK_DATA,
        "check_classifiers_train(readonly_memmap=True,X_dtype=float32)": _RANK_DATA,
    },
    "CopulaMatrices": _TRANSFORMER,
    "MarginalQuantiles": _TRANSFORMER,
    "DependenceFeatures": _TRANSFORMER,
    "LowPassResampler": _TRANSFORMER,
    "TimeClusteringClassifier": _BASELINE,
    "GMMSequenceClassifier": _BASELINE,
    "HMMSequenceClassifier": _BASELINE,
}


def _expected_failed(estimator):
    adapted = type(estimator).__name__.endswith("OnMotions")
    inner = estimator.estimator if adapted else estimator
    return EXPECTED_FAILED.get(type(inner).__name__, {})


@parametrize_with_checks(ESTIMATORS, expected_failed_checks=_expected_failed)
def test_sklearn_common_checks(estimator, check):
    """Every public estimator passes scikit-learn's common checks."""
    check(estimator)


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


#: The layers of docs/architecture.md: a module imports its own layer or lower.
LAYERS = {
    0: {"_version", "_compat", "exceptions", "_persistence", "_atomic", "_memory"},
    1: {"_sequences", "convert"},
    2: {"dependence", "marginals", "_segments", "distances", "templates"},
    3: {
        "preprocessing",
        "classification",
        "matrices",
        "nearest",
        "rejection",
        "features",
        "recognizer",
        "baselines",
    },
    4: {"streaming", "model_selection", "persistence", "datasets"},
    5: {"experiments", "__main__"},
}


def _layer(module):
    top = module.split(".")[0]
    for level, names in LAYERS.items():
        if top in names:
            return level
    raise AssertionError(f"module skcopula.{module} is in no layer")


def _imports(path, package):
    import ast

    deps = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level:
            parts = package.split(".")[: len(package.split(".")) - node.level + 1]
            if node.module:
                deps.add(".".join(parts + [node.module]))
            else:
                deps.update(".".join(parts + [a.name]) for a in node.names)
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith(
            "skcopula."
        ):
            deps.add(node.module)
    return {d.removeprefix("skcopula").lstrip(".") for d in deps} - {""}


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
