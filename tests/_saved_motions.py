"""The motions the models saved by 0.2.0 in ``tests/data`` were fitted on,
and how loading those models warns.

Shared by the tests that load them (``test_persistence_version``,
``test_persistence``): 15 noisy sines of two channels, five of each of three
frequencies, 24 frames, ``numpy.random.default_rng(7)``.
"""

import warnings

import numpy as np

import skcopula
from skcopula.exceptions import InconsistentVersionWarning, SkcopulaWarning


def saved_motions():
    """The 15 motions and their labels ``"a"``, ``"b"``, ``"c"`` (five each)."""
    rng = np.random.default_rng(7)
    t = np.linspace(0, 1, 24)[:, None]
    X = [
        np.sin(2 * np.pi * (k + 1) * t + [0.0, 1.0]) + 0.1 * rng.normal(size=(24, 2))
        for k in range(3)
        for _ in range(5)
    ]
    return X, np.repeat(["a", "b", "c"], 5)


#: The skcopula estimators in each model of tests/data (the classes that warn
#: on load; the recogniser's private views and vote carry no version).
ESTIMATORS_SAVED = {
    # the recogniser, its views' re-samplers and features, its open-set wrapper
    "recognizer": {
        "CopulaRecognizer",
        "LowPassResampler",
        "DependenceFeatures",
        "OpenSetClassifier",
    },
    "fusion": {
        "DistanceFusion",
        "CopulaMatrices",
        "MarginalQuantiles",
        "NearestTemplate",
    },
    "templates": {"CopulaMatrices", "NearestTemplate"},
}


def load_saved_by_0_2_0(load):
    """``load()`` a model 0.2.0 saved; return it and the estimators that warned.

    Every skcopula estimator in such a file records 0.2.0, and this version
    is a later one (``0.3.0.dev0`` or after), so each warns
    InconsistentVersionWarning naming 0.2.0 and the running version; no
    other skcopula warning is given. (scikit-learn's own version warning,
    under another scikit-learn than wrote the file, is not checked here.)
    """
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        model = load()
    ours = [w.message for w in record if isinstance(w.message, SkcopulaWarning)]
    for message in ours:
        assert isinstance(message, InconsistentVersionWarning), message
        assert message.original_version == "0.2.0", message
        assert message.current_version == skcopula.__version__, message
    return model, {message.estimator_name for message in ours}
