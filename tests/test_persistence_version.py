"""Tests of version-stamped pickles (``skcopula._persistence``)."""

import pickle
import warnings

import numpy as np
import pytest
from _saved_motions import ESTIMATORS_SAVED, load_saved_by_0_2_0, saved_motions
from sklearn.base import BaseEstimator, ClassifierMixin, clone

import skcopula
from skcopula._persistence import VERSION_KEY, VersionedPickleMixin
from skcopula.baselines import (
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    TimeClusteringClassifier,
)
from skcopula.exceptions import InconsistentVersionWarning, SkcopulaWarning

BASELINES = [
    TimeClusteringClassifier(n_clusters=2),
    GMMSequenceClassifier(n_components=1, random_state=0),
    HMMSequenceClassifier(n_states=2, random_state=0),
]
IDS = ["tc", "gmm", "hmm"]


def _fitted(estimator):
    rng = np.random.default_rng(0)
    t = np.linspace(0, 1, 20)[:, None]
    X = [np.c_[t, s * t] + 0.01 * rng.normal(size=(20, 2)) for s in (1, -1) * 3]
    return clone(estimator).fit(X, [0, 1] * 3), X


def _tampered(estimator, version):
    """Pickle bytes of ``estimator`` whose recorded version is ``version``."""
    state = estimator.__getstate__()
    if version is None:
        del state[VERSION_KEY]
    else:
        state[VERSION_KEY] = version
    cls = type(estimator)
    return pickle.dumps(_Rebuild(cls, state))


class _Rebuild:
    """Pickles as ``cls`` with the given state (how a file of another version looks)."""

    def __init__(self, cls, state):
        self.cls, self.state = cls, state

    def __reduce__(self):
        return (object.__new__, (self.cls,), self.state)


@pytest.mark.parametrize("estimator", BASELINES, ids=IDS)
def test_pickle_round_trip_keeps_predictions_without_warning(estimator):
    """Pickling and loading with this version warns nothing and predicts the same."""
    model, X = _fitted(estimator)
    data = pickle.dumps(model)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        restored = pickle.loads(data)
    np.testing.assert_array_equal(restored.predict_proba(X), model.predict_proba(X))
    assert not hasattr(restored, VERSION_KEY)
    assert not hasattr(model, VERSION_KEY)


@pytest.mark.parametrize("estimator", BASELINES, ids=IDS)
def test_pickle_records_skcopula_and_sklearn_state(estimator):
    """The state holds skcopula's version beside the estimator's attributes."""
    model, _ = _fitted(estimator)
    state = model.__getstate__()
    assert state[VERSION_KEY] == skcopula.__version__
    assert "class_models_" in state
    assert "_sklearn_version" not in state  # sklearn stamps only its own classes


def test_pickle_of_another_version_warns_with_both_versions():
    """A pickle recorded by another version warns InconsistentVersionWarning."""
    model, X = _fitted(BASELINES[0])
    data = _tampered(model, "0.0.1")
    with pytest.warns(InconsistentVersionWarning, match="") as record:
        restored = pickle.loads(data)
    message = str(record[0].message)
    assert "TimeClusteringClassifier" in message
    assert "version 0.0.1" in message and f"version {skcopula.__version__}" in message
    warning = record[0].message
    assert warning.original_version == "0.0.1"
    assert warning.current_version == skcopula.__version__
    assert warning.estimator_name == "TimeClusteringClassifier"
    np.testing.assert_array_equal(restored.predict(X), model.predict(X))


def test_pickle_without_version_warns_unrecorded():
    """A pickle that records no version (older skcopula) warns too."""
    model, _ = _fitted(BASELINES[1])
    with pytest.warns(InconsistentVersionWarning, match="an unrecorded version"):
        pickle.loads(_tampered(model, None))


def test_inconsistent_version_warning_is_a_skcopula_user_warning():
    """The warning class sits under SkcopulaWarning and UserWarning."""
    assert issubclass(InconsistentVersionWarning, SkcopulaWarning)
    assert issubclass(InconsistentVersionWarning, UserWarning)
    plain = InconsistentVersionWarning("text")
    assert str(plain) == "text" and plain.original_version is None


class _Tiny(VersionedPickleMixin, ClassifierMixin, BaseEstimator):
    """A minimal estimator using the mixin."""

    def __init__(self, c=1.0):
        self.c = c


def test_mixin_cooperates_with_base_estimator_state():
    """The mixin calls BaseEstimator's __getstate__/__setstate__ through super()."""
    est = _Tiny(c=3.0)
    est.fitted_ = np.arange(3)
    restored = pickle.loads(pickle.dumps(est))
    assert restored.c == 3.0
    np.testing.assert_array_equal(restored.fitted_, est.fitted_)
    assert set(vars(restored)) == {"c", "fitted_"}
    assert VERSION_KEY not in vars(est)  # getstate does not touch the live object


@pytest.mark.parametrize("estimator", BASELINES, ids=IDS)
def test_skops_round_trip_keeps_predictions_without_warning(estimator, tmp_path):
    """skops.io.dump/load round-trips a baseline, version check included."""
    sio = pytest.importorskip("skops.io")
    model, X = _fitted(estimator)
    path = tmp_path / "model.skops"
    sio.dump(model, path)
    untrusted = sio.get_untrusted_types(file=path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", SkcopulaWarning)
        restored = sio.load(path, trusted=untrusted)
    np.testing.assert_array_equal(restored.predict_proba(X), model.predict_proba(X))
    assert not hasattr(restored, VERSION_KEY)


def test_skops_file_of_another_version_warns(tmp_path, monkeypatch):
    """A skops file written by another skcopula version warns on load."""
    sio = pytest.importorskip("skops.io")
    model, _ = _fitted(BASELINES[0])
    path = tmp_path / "model.skops"
    monkeypatch.setattr(skcopula._version, "__version__", "0.0.1")
    sio.dump(model, path)
    monkeypatch.undo()
    untrusted = sio.get_untrusted_types(file=path)
    with pytest.warns(InconsistentVersionWarning, match="from version 0.0.1 when"):
        sio.load(path, trusted=untrusted)


def test_recognizer_pickled_before_the_package_split_loads_and_predicts_the_same():
    """A CopulaRecognizer pickled by 0.2.0, when the recogniser was one module
    (its views and vote at skcopula.recognizer._CopulaViews / _PooledVote),
    loads (every skcopula estimator in it warning that 0.2.0 saved it) and
    gives the decisions, unknown scores and labels it gave then."""
    from pathlib import Path

    from skcopula.recognizer import CopulaRecognizer

    data = Path(__file__).parent / "data"
    expected = np.load(data / "recognizer-0.2.0.npz")
    X, _ = saved_motions()  # the motions the model was fitted on
    raw = (data / "recognizer-0.2.0.pkl").read_bytes()
    # the old paths: the module skcopula.recognizer, no submodule
    assert b"_CopulaViews" in raw and b"_PooledVote" in raw
    assert b"_transformer" not in raw and b"_pool" not in raw
    assert str(expected["version"]) == "0.2.0"
    model, warned = load_saved_by_0_2_0(lambda: pickle.loads(raw))
    assert warned == ESTIMATORS_SAVED["recognizer"]
    assert isinstance(model, CopulaRecognizer)
    # Within rounding, not bit for bit: the linear part is now summed row by
    # row (einsum) where 0.2.0 took a matrix product of one row.
    np.testing.assert_allclose(
        model.decision_function(X), expected["decision"], rtol=1e-12, atol=1e-12
    )
    np.testing.assert_allclose(
        model.unknown_score(X), expected["unknown"], rtol=1e-12, atol=1e-12
    )
    assert np.array_equal(model.predict(X).astype(str), expected["predict"])


def test_fusion_pickled_at_its_old_path_loads_and_gives_the_same_distances():
    """A DistanceFusion pickled by 0.2.0, when it was defined in skcopula.nearest
    (CopulaMatrices(pyramid=(1, 2)) then NearestTemplate with the pyramid's
    weights, MarginalQuantiles(n_quantiles=3) then NearestTemplate("minkowski"),
    weights 1 and 0.5), loads unchanged from the bytes 0.2.0 wrote (every
    skcopula estimator in it warning that 0.2.0 saved it) and gives
    the distances and labels it gave then."""
    from pathlib import Path

    from skcopula import DistanceFusion

    data = Path(__file__).parent / "data"
    expected = np.load(data / "fusion-0.2.0.npz")
    raw = (data / "fusion-0.2.0.pkl").read_bytes()
    # the old path, not rewritten: the class now lives in skcopula.fusion
    assert b"skcopula.nearest" in raw and b"skcopula.fusion" not in raw
    assert DistanceFusion.__module__ == "skcopula.fusion"
    assert str(expected["version"]) == "0.2.0"
    model, warned = load_saved_by_0_2_0(lambda: pickle.loads(raw))
    assert warned == ESTIMATORS_SAVED["fusion"]
    assert type(model) is DistanceFusion
    X, y = saved_motions()
    # Within rounding, not bit for bit: the Spearman matrices of 0.2.0 differ
    # from today's in the last bit (at most 6e-16 relative), as a fusion
    # refitted by each version shows; the pickle is not the cause.
    np.testing.assert_allclose(
        model.transform(X), expected["distances"], rtol=1e-12, atol=0
    )
    np.testing.assert_allclose(
        model.leave_one_out_distances(X, y), expected["loo"], rtol=1e-12, atol=0
    )
    assert np.array_equal(model.predict(X).astype(str), expected["predict"])
    # and pickled again, it names the class where it now lives
    assert b"skcopula.fusion" in pickle.dumps(model)


def test_one_block_template_pipeline_pickled_by_0_2_0_predicts_the_same():
    """make_pipeline(CopulaMatrices(), NearestTemplate()) pickled by 0.2.0,
    when one block came out as (n, 1, d, d) (it is (n, d, d) since), loads
    (both estimators warning that 0.2.0 saved them) and gives the distances, leave-one-out distances and labels it gave then.

    tests/data/templates-0.2.0.{pkl,skops,npz} were written by the 0.2.0
    release code (e63c6d4, in a worktree first on PYTHONPATH): that pipeline
    fitted on ``saved_motions()``, ``pickle.dumps`` of it, ``save_model`` of
    it (the zip re-deflated), and its ``transform``, the leave-one-out
    distances of ``template_leave_one_out_distances`` and ``predict`` on the
    same motions."""
    from pathlib import Path

    from skcopula import CopulaMatrices
    from skcopula.nearest import template_leave_one_out_distances

    data = Path(__file__).parent / "data"
    expected = np.load(data / "templates-0.2.0.npz")
    X, y = saved_motions()
    assert str(expected["version"]) == "0.2.0"
    model, warned = load_saved_by_0_2_0(
        lambda: pickle.loads((data / "templates-0.2.0.pkl").read_bytes())
    )
    assert warned == ESTIMATORS_SAVED["templates"]
    # fitted on the old form, given the new one
    assert model[-1].n_features_in_ == 1
    assert CopulaMatrices().fit(X).transform(X).shape == (15, 2, 2)
    np.testing.assert_array_equal(model.transform(X), expected["distances"])
    np.testing.assert_array_equal(
        template_leave_one_out_distances(model, X, y), expected["loo"]
    )
    assert np.array_equal(model.predict(X).astype(str), expected["predict"])
