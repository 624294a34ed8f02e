"""Tests of saving and loading models with skops (skcopula.persistence)."""

import subprocess
import sys
import warnings

import numpy as np
import pytest
from _saved_motions import ESTIMATORS_SAVED, load_saved_by_0_2_0, saved_motions
from numpy.testing import assert_array_equal

import skcopula._version
from skcopula.datasets import make_hand_motions
from skcopula.exceptions import InconsistentVersionWarning, SkcopulaWarning
from skcopula.experiments.registry import make_method
from skcopula.persistence import load_model, save_model, trusted_types

skops_io = pytest.importorskip("skops.io")


@pytest.fixture(scope="module")
def data():
    """One subject, three trials of each of the 13 grasps."""
    return make_hand_motions(
        "grasp", n_subjects=1, n_repeats=3, random_state=0, return_X_y=True
    )


@pytest.mark.parametrize("method", ["EC", "TC", "GMM", "HMM", "EC-lagged-ridge"])
def test_load_model_predicts_as_saved(tmp_path, data, method):
    """A loaded model gives the saved model's labels and scores exactly."""
    X, y = data
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SkcopulaWarning)
        model = make_method(method, n_points=10, random_state=0).fit(X, y)
        loaded = load_model(save_model(model, tmp_path / "m.skops"))
        assert_array_equal(loaded.predict(X), model.predict(X))
        assert_array_equal(loaded.decision_function(X), model.decision_function(X))


@pytest.mark.slow
def test_load_model_copula_recognizer_with_trees(tmp_path):
    """The recogniser with its trees expert loads and decides as saved."""
    from skcopula.recognizer import EXPERTS, CopulaRecognizer

    rng = np.random.default_rng(0)
    X = [rng.normal(size=(30, 2)).cumsum(axis=0) for _ in range(64)]
    y = np.repeat(["a", "b"], 32)
    model = CopulaRecognizer(experts=EXPERTS).fit(X, y)
    assert "trees" in model.pool_weights_
    loaded = load_model(save_model(model, tmp_path / "m.skops"))
    assert_array_equal(loaded.decision_function(X), model.decision_function(X))


@pytest.mark.slow
def test_load_model_fresh_process_predicts_as_saved(tmp_path, data):
    """A model saved here predicts the same labels when loaded in a new process."""
    X, y = data
    model = make_method("EC", n_points=15).fit(X, y)
    path = save_model(model, tmp_path / "m.skops")
    np.save(tmp_path / "X.npy", np.asarray([x[:200] for x in X]))
    code = (
        "import sys, numpy as np; from skcopula.persistence import load_model; "
        f"m = load_model({str(path)!r}); X = np.load({str(tmp_path / 'X.npy')!r}); "
        "print(','.join(map(str, m.predict(X))))"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stderr
    expected = model.predict(np.asarray([x[:200] for x in X]))
    assert proc.stdout.strip().split(",") == expected.tolist()


def test_load_model_returns_reading_options(tmp_path, data):
    """The reading options saved with the model come back unchanged."""
    X, y = data
    options = {
        "header": "infer",
        "time_column": "t",
        "drop_columns": 2,
        "delimiter": None,
    }
    path = save_model(
        make_method("EC").fit(X, y), tmp_path / "m.skops", reading_options=options
    )
    _, got = load_model(path, return_options=True)
    assert got == options


class _Foreign:
    """A type skcopula does not know."""


def test_load_model_refuses_untrusted_types(tmp_path):
    """A file holding a type outside the trusted list is refused, naming it."""
    path = tmp_path / "evil.skops"
    skops_io.dump({"format": "skcopula-model", "model": _Foreign()}, path)
    with pytest.raises(ValueError, match="does not trust: .*_Foreign"):
        load_model(path)


def test_load_model_refuses_other_files(tmp_path):
    """A file that is no skops file, or a skops file of something else, is refused."""
    (tmp_path / "a.skops").write_text("hello")
    with pytest.raises(ValueError, match="not a model file saved by skops"):
        load_model(tmp_path / "a.skops")
    skops_io.dump([1, 2], tmp_path / "b.skops")
    with pytest.raises(ValueError, match="not a skcopula model file"):
        load_model(tmp_path / "b.skops")


def test_load_model_warns_on_other_version(tmp_path, data, monkeypatch):
    """A model written by another skcopula version loads with a warning."""
    X, y = data
    monkeypatch.setattr(skcopula._version, "__version__", "0.0.1")
    path = save_model(make_method("EC").fit(X, y), tmp_path / "m.skops")
    monkeypatch.undo()
    with pytest.warns(InconsistentVersionWarning, match="from version 0.0.1"):
        load_model(path)


@pytest.mark.parametrize(
    "saved_by, loaded_by", [("0.3.0.dev0", "0.3.0"), ("0.3.0", "0.3.0.dev0")]
)
def test_load_model_tells_a_development_version_from_its_release(
    tmp_path, data, monkeypatch, saved_by, loaded_by
):
    """A file of a development version loaded by its release warns, and a
    file of the release loaded by the development version too."""
    X, y = data
    monkeypatch.setattr(skcopula._version, "__version__", saved_by)
    path = save_model(make_method("EC").fit(X, y), tmp_path / "m.skops")
    monkeypatch.setattr(skcopula._version, "__version__", loaded_by)
    with pytest.warns(InconsistentVersionWarning) as record:
        load_model(path)
    versions = {(w.message.original_version, w.message.current_version) for w in record}
    assert versions == {(saved_by, loaded_by)}


def test_save_model_rejects_non_plain_options(tmp_path, data):
    """Reading options must be plain values (they are stored as data, not code)."""
    X, y = data
    with pytest.raises(TypeError, match=r"reading_options\['usecols'\]"):
        save_model(
            make_method("EC").fit(X, y),
            tmp_path / "m.skops",
            reading_options={"usecols": slice(1, None)},
        )
    assert not list(tmp_path.iterdir())


def test_trusted_types_are_skcopula_and_listed_third_party():
    """Every trusted type is skcopula's own or one of the listed third-party types."""
    names = trusted_types()
    assert "skcopula.preprocessing.LowPassResampler" in names
    # where 0.2.0 saved a class that has moved since (re-exported there)
    assert {"skcopula.fusion.DistanceFusion", "skcopula.nearest.DistanceFusion"} <= set(
        names
    )
    others = {n for n in names if not n.startswith("skcopula.")}
    assert others == {
        "collections.deque",
        "hmmlearn.base.ConvergenceMonitor",
        "hmmlearn.hmm.GaussianHMM",
        "sklearn.tree._tree.Tree",
    }


# -- issue 19, point 13: malformed model files, save refuses what load refuses --


def _content(**parts):
    content = {
        "format": "skcopula-model",
        "skcopula_version": "0",
        "reading_options": {},
        "model": make_method("EC"),
    }
    content.update(parts)
    return {k: v for k, v in content.items() if v is not _DROP}


_DROP = object()


@pytest.mark.parametrize(
    "parts, message",
    [
        ({"model": _DROP}, r"m.skops: this skcopula model file lacks model"),
        ({"reading_options": _DROP}, r"m.skops: .* lacks reading_options"),
        ({"reading_options": {"usecols": 2}}, r"m.skops: the reading option\(s\) "
         r"\['usecols'\] are unknown"),
        ({"model": [1, 2]}, r"m.skops: the model is a list, not an estimator"),
        ({"reading_options": [1]}, r"m.skops: reading_options is a list"),
    ],
)  # fmt: skip
def test_load_model_malformed_files_name_the_file(tmp_path, parts, message):
    path = tmp_path / "m.skops"
    skops_io.dump(_content(**parts), path)
    with pytest.raises(ValueError, match=message):
        load_model(path, return_options=True)


def test_save_model_refuses_what_load_model_refuses(tmp_path, data):
    """A fitted GridSearchCV (its splitter, its scorer) is refused at save."""
    from sklearn.model_selection import GridSearchCV

    X, y = data
    search = GridSearchCV(make_method("EC"), {"copulatemplateclassifier__t": [1, 2]},
                          cv=2).fit(X, y)  # fmt: skip
    with pytest.raises(ValueError, match=r"StratifiedKFold.*best_estimator_"):
        save_model(search, tmp_path / "m.skops")
    assert not list(tmp_path.iterdir())
    path = save_model(search.best_estimator_, tmp_path / "m.skops")
    assert (load_model(path).predict(X) == search.predict(X)).all()
    with pytest.raises(TypeError, match="fitted estimator"):
        save_model([1, 2], tmp_path / "x.skops")
    with pytest.raises(ValueError, match=r"\['usecol'\] are not options"):
        save_model(search.best_estimator_, tmp_path / "x.skops",
                   reading_options={"usecol": 1})  # fmt: skip


def test_load_model_reads_a_fusion_saved_by_0_2_0():
    """A DistanceFusion that 0.2.0's save_model wrote (its type named
    skcopula.nearest.DistanceFusion, where the class then lived) loads with
    load_model (every skcopula estimator in it warning that 0.2.0 saved it)
    and gives the distances it gave then. (The file's members are
    those 0.2.0 wrote; only its zip is deflated, to keep the repository
    small.)"""
    from pathlib import Path

    from skcopula import DistanceFusion

    data = Path(__file__).parent / "data"
    path = data / "fusion-0.2.0.skops"
    expected = np.load(data / "fusion-0.2.0.npz")
    assert "skcopula.nearest.DistanceFusion" in skops_io.get_untrusted_types(file=path)
    model, warned = load_saved_by_0_2_0(lambda: load_model(path))
    assert warned == ESTIMATORS_SAVED["fusion"]
    assert type(model) is DistanceFusion
    X, _ = saved_motions()
    # within rounding, as the pickle of 0.2.0 (test_persistence_version)
    np.testing.assert_allclose(
        model.transform(X), expected["distances"], rtol=1e-12, atol=0
    )


def test_load_model_reads_a_recognizer_saved_by_0_2_0():
    """A CopulaRecognizer that 0.2.0's save_model wrote, when the recogniser
    was one module (skcopula.recognizer.CopulaRecognizer, _CopulaViews,
    _PooledVote), loads with load_model (every skcopula estimator in it
    warning that 0.2.0 saved it) and gives the decisions and labels it gave
    then (the model of tests/data/recognizer-0.2.0.pkl; the file's
    members as 0.2.0 wrote them, its zip deflated)."""
    from pathlib import Path

    data = Path(__file__).parent / "data"
    path = data / "recognizer-0.2.0.skops"
    expected = np.load(data / "recognizer-0.2.0.npz")
    assert {
        "skcopula.recognizer.CopulaRecognizer",
        "skcopula.recognizer._CopulaViews",
        "skcopula.recognizer._PooledVote",
    } <= set(skops_io.get_untrusted_types(file=path))
    model, warned = load_saved_by_0_2_0(lambda: load_model(path))
    assert warned == ESTIMATORS_SAVED["recognizer"]
    assert type(model) is skcopula.CopulaRecognizer
    X, _ = saved_motions()
    # Within rounding, as the pickle of 0.2.0: the linear part is now summed
    # row by row (einsum) where 0.2.0 took a matrix product of one row.
    np.testing.assert_allclose(
        model.decision_function(X), expected["decision"], rtol=1e-12, atol=1e-12
    )
    assert np.array_equal(model.predict(X).astype(str), expected["predict"])


def test_load_model_reads_a_one_block_template_pipeline_saved_by_0_2_0():
    """make_pipeline(CopulaMatrices(), NearestTemplate()) that 0.2.0's
    save_model wrote, when one block came out as (n, 1, d, d), loads with
    load_model (both estimators warning that 0.2.0 saved them) and gives the distances and labels it gave then (the model of
    tests/data/templates-0.2.0.pkl, made as test_persistence_version says;
    the file's members as 0.2.0 wrote them, its zip deflated)."""
    from pathlib import Path

    data = Path(__file__).parent / "data"
    expected = np.load(data / "templates-0.2.0.npz")
    model, warned = load_saved_by_0_2_0(
        lambda: load_model(data / "templates-0.2.0.skops")
    )
    assert warned == ESTIMATORS_SAVED["templates"]
    X, _ = saved_motions()
    np.testing.assert_array_equal(model.transform(X), expected["distances"])
    assert np.array_equal(model.predict(X).astype(str), expected["predict"])
