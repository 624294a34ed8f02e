"""Tests of the experiment runner, the method registry, tables and figures."""

from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose
from sklearn.base import is_classifier
from sklearn.model_selection import LeaveOneGroupOut, cross_val_score
from sklearn.pipeline import make_pipeline

from skcopula import (
    CopulaMatrices,
    CopulaTemplateClassifier,
    LowPassResampler,
    NearestTemplate,
)
from skcopula.datasets import make_hand_motions
from skcopula.experiments import registry
from skcopula.experiments.registry import (
    available_methods,
    make_method,
    paper_methods,
    register_method,
)
from skcopula.experiments.runner import default_methods, make_cv, run_benchmark
from skcopula.experiments.tables import markdown_table, reference_k, summarize
from skcopula.metrics import recognition_rate_scorer
from skcopula.model_selection import InvertedStratifiedKFold


@pytest.fixture(scope="module")
def small_data():
    """Two subjects, three trials of each of the 13 grasps."""
    bunch = make_hand_motions("grasp", n_subjects=2, n_repeats=3, random_state=0)
    return bunch.data, np.asarray(bunch.target), np.asarray(bunch.groups)


@pytest.fixture
def scratch_registry(monkeypatch):
    """A copy of the registry that the test may change."""
    monkeypatch.setattr(registry, "_REGISTRY", dict(registry._REGISTRY))


def test_registry_paper_methods_are_the_default_four():
    """The paper's four methods are registered and flagged as the default."""
    assert paper_methods() == ["EC", "TC", "GMM", "HMM"]
    assert set(paper_methods()) < set(available_methods())


@pytest.mark.parametrize("name", available_methods())
def test_make_method_builds_unfitted_estimator_at_n_points(name):
    """Every built-in factory gives a fresh unfitted classifier re-sampling to k."""
    est = make_method(name, n_points=7, random_state=0)
    assert is_classifier(est)
    assert any(
        value == 7
        for key, value in est.get_params().items()
        if key.endswith("n_points")
    )
    assert make_method(name, n_points=7) is not make_method(name, n_points=7)


def _ec_factory(n_points=None, random_state=None, **params):
    """A custom factory in the registry's factory(n_points, random_state) form."""
    return make_pipeline(
        LowPassResampler(n_points=n_points), CopulaTemplateClassifier(**params)
    )


def test_register_method_adds_a_runnable_method(scratch_registry, small_data):
    """A registered factory runs in the benchmark under its name."""
    X, y, _ = small_data

    def factory(n_points=None, random_state=None):
        return _ec_factory(n_points, random_state, t=1.0)

    register_method("EC-t1", factory, description="EC, t=1")
    assert "EC-t1" in available_methods() and "EC-t1" not in paper_methods()
    res = run_benchmark(X, y, methods=["EC-t1"], n_points=[5], n_splits=3)
    assert set(res.results.method) == {"EC-t1"}


def test_default_methods_paper_then_flagged(scratch_registry):
    """The default rows are the paper's methods, then those flagged default."""
    assert default_methods() == [*paper_methods(), "CopulaRecognizer"]
    flagged = SimpleNamespace(
        name="Extra", factory=_ec_factory, paper=False, default=True, description=""
    )
    registry._REGISTRY["Extra"] = flagged
    assert default_methods() == [*paper_methods(), "CopulaRecognizer", "Extra"]


@pytest.mark.parametrize(
    ("name", "error", "match"),
    [
        ("EC", ValueError, "already registered"),
        ("a,b", ValueError, "characters other than"),
        ("all", ValueError, "reserved"),
        ("", TypeError, "non-empty str"),
    ],
)
def test_register_method_rejects_bad_names(scratch_registry, name, error, match):
    """Duplicate, comma-containing, reserved and empty names are refused."""
    with pytest.raises(error, match=match):
        register_method(name, lambda random_state=None: None)


def test_register_method_rejects_non_callable(scratch_registry):
    """A factory that is not callable is refused."""
    with pytest.raises(TypeError, match="factory must be callable"):
        register_method("X", 3)


def test_make_method_passes_n_points_and_random_state(scratch_registry):
    """A factory gets n_points and random_state; no step-name contract."""
    register_method("bare", lambda n_points, random_state: (n_points, random_state))
    assert make_method("bare", n_points=7, random_state=3) == (7, 3)


def test_get_method_unknown_lists_methods():
    """An unknown name raises a KeyError listing the registered methods."""
    with pytest.raises(KeyError, match="registered methods: EC, TC"):
        make_method("nope")


@pytest.mark.slow
@pytest.mark.parametrize("method", ["EC", "GMM"])
def test_run_benchmark_rates_equal_cross_val_score(small_data, method):
    """Per-fold rates equal scikit-learn's cross_val_score on the full pipeline."""
    X, y, _ = small_data
    res = run_benchmark(
        X, y, methods=[method], n_points=[4, 9], n_splits=3, random_state=3
    )
    for k in (4, 9):
        pipe = make_method(method, n_points=k, random_state=3)
        cv = InvertedStratifiedKFold(3, shuffle=True, random_state=3)
        expected = cross_val_score(pipe, X, y, cv=cv, scoring=recognition_rate_scorer)
        got = res.results.query("k == @k").sort_values("fold")["rate"]
        assert_allclose(got, expected)


def test_run_benchmark_tenth_trains_on_one_part(small_data):
    """The tenth protocol trains on one part of every class and tests the rest."""
    X, y, _ = small_data
    res = run_benchmark(X, y, methods=["EC"], n_points=[5], n_splits=3)
    # 6 motions per class in 3 parts: 2 of each of the 13 classes train.
    assert (res.results.n_train == 2 * 13).all()
    assert (res.results.n_test == len(X) - 2 * 13).all()


def test_run_benchmark_loso_folds_are_subjects(small_data):
    """Under loso every fold tests exactly one subject's motions."""
    X, y, groups = small_data
    res = run_benchmark(
        X, y, groups=groups, methods=["EC"], n_points=[5], protocol="loso"
    )
    sizes = np.unique(groups, return_counts=True)[1]
    assert_allclose(res.results.n_test, sizes)
    expected = cross_val_score(
        make_method("EC", n_points=5),
        X,
        y,
        groups=groups,
        cv=LeaveOneGroupOut(),
        scoring=recognition_rate_scorer,
    )
    assert_allclose(res.results.rate, expected)


def test_run_benchmark_repeats_reshuffle(small_data):
    """Repeats run the protocol again with other shuffles of the parts."""
    X, y, _ = small_data
    res = run_benchmark(X, y, methods=["EC"], n_points=[5], n_splits=3, repeats=2)
    assert res.results.groupby("repeat").size().tolist() == [3, 3]
    first = res.results.query("repeat == 0").rate.to_numpy()
    second = res.results.query("repeat == 1").rate.to_numpy()
    assert not np.array_equal(first, second)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("confusion_method", "expected"), [(None, "EC"), ("HMM", "HMM")]
)
def test_run_benchmark_confusion_of_named_method(
    small_data, confusion_method, expected
):
    """The confusion matrix is the named method's (default EC) at its best k."""
    X, y, _ = small_data
    res = run_benchmark(
        X,
        y,
        methods=["HMM", "EC"],
        n_points=[5, 9],
        n_splits=3,
        confusion_method=confusion_method,
    )
    assert res.confusion_method == expected
    k = res.best_k[expected]
    folds = res.results.query("method == @expected and k == @k")
    assert res.confusion.sum() == folds.n_test.sum()
    assert np.trace(res.confusion) == round((folds.rate * folds.n_test).sum())
    assert k == summarize(res.results).loc[expected, "best_k"]


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"methods": ["nope"]}, KeyError, "Unknown method"),
        ({"n_points": [1]}, ValueError, "int >= 2"),
        ({"n_points": []}, ValueError, "at least one"),
        ({"protocol": "loso"}, ValueError, "needs groups"),
        ({"protocol": "half"}, ValueError, "protocol must be"),
        ({"repeats": 0}, ValueError, "repeats must be"),
        ({"n_splits": 1}, ValueError, "n_splits must be an int >= 2"),
        ({"confusion_method": "TC"}, ValueError, "not one of the methods run"),
    ],
)
def test_run_benchmark_rejects_bad_arguments(small_data, kwargs, error, match):
    """Bad methods, k values, protocols and repeats raise clear errors."""
    X, y, _ = small_data
    with pytest.raises(error, match=match):
        run_benchmark(X, y, **{"n_splits": 3, "methods": ["EC"], **kwargs})


def test_make_cv_unknown_protocol():
    """make_cv names the protocols it knows."""
    with pytest.raises(ValueError, match="tenth"):
        make_cv("third")


def test_make_cv_pooled_is_tenth():
    """pooled and tenth are the same splitter (the data differ, not the folds)."""
    assert repr(make_cv("pooled", random_state=1)) == repr(
        make_cv("tenth", random_state=1)
    )


def test_summarize_known_answer():
    """Means and sample standard deviations match numpy on hand-made folds."""
    rates = {5: [0.5, 0.7, 0.6], 15: [0.9, 0.8, 1.0], 20: [0.9, 1.0, 0.8]}
    df = pd.DataFrame(
        [
            {"method": "A", "k": k, "rate": r, "fit_s": k / 10, "predict_s": 1.0}
            for k, rs in rates.items()
            for r in rs
        ]
    )
    row = summarize(df).loc["A"]
    assert row.best_k == 15  # tie between 15 and 20: the smaller k
    assert_allclose(row.best_mean, np.mean(rates[15]))
    assert_allclose(row.best_std, np.std(rates[15], ddof=1))
    assert row.ref_k == 15 and row.fit_s == pytest.approx(1.5)


def test_reference_k_nearest_to_paper():
    """The reference k is the swept value nearest to 15, the smaller on ties."""
    assert reference_k([2, 30]) == 2
    assert reference_k([10, 20]) == 10
    assert reference_k([16, 30, 5]) == 16


def test_markdown_table_one_row_per_method():
    """The table has a header, a rule and one row per method, in percent."""
    df = pd.DataFrame(
        {
            "method": ["EC", "EC", "TC", "TC"],
            "k": 15,
            "rate": [1.0, 0.5, 0.25, 0.25],
            "fit_s": 0.5,
            "predict_s": 0.1,
        }
    )
    lines = markdown_table(summarize(df), caption="cap").splitlines()
    assert lines[0] == "cap" and len(lines) == 6
    assert lines[4].startswith("| EC | 15 | 75.0 ± 35.4 |")
    assert lines[5].startswith("| TC | 15 | 25.0 ± 0.0 |")


@pytest.mark.slow
def test_plots_draw_one_line_per_method(small_data):
    """The rate and time figures draw one line per method; templates one panel each."""
    pytest.importorskip("matplotlib")
    from skcopula.experiments import plots

    X, y, _ = small_data
    res = run_benchmark(X, y, methods=["EC", "HMM"], n_points=[4, 8], n_splits=3)
    assert len(plots.plot_rates(res.results).axes[0].get_lines()) == 2
    assert len(plots.plot_fit_times(res.results).axes[0].get_lines()) == 2
    fig = plots.plot_confusion(res.confusion, res.classes)
    assert fig.axes[0].images[0].get_array().shape == (13, 13)
    clf = make_method("EC", n_points=8).fit(X, y)
    fig = plots.plot_templates(clf)
    assert sum(len(ax.images) for ax in fig.axes) == 13  # every class, a grid


def test_plots_many_methods_distinct_styles_integer_ticks():
    """Twenty methods get twenty distinct styles; k ticks are the swept ints."""
    pytest.importorskip("matplotlib")
    from skcopula.experiments import plots

    df = pd.DataFrame(
        [
            {"method": f"M{i}", "k": k, "rate": 0.5, "fit_s": 0.1}
            for i in range(20)
            for k in (5, 10, 15)
        ]
    )
    ax = plots.plot_rates(df).axes[0]
    styles = {(ln.get_color(), ln.get_marker(), ln.get_linestyle()) for ln in ax.lines}
    assert len(styles) == 20
    assert list(ax.get_xticks()) == [5, 10, 15]
    assert ax.get_legend() is None  # the legend is the figure's, below the axes


@pytest.mark.slow
def test_run_benchmark_dask_backend_same_rates(small_data):
    """Folds run on a dask.distributed cluster give the default backend's rates."""
    pytest.importorskip("dask.distributed")
    import joblib
    from dask.distributed import Client, LocalCluster

    X, y, _ = small_data
    kwargs = {"methods": ["EC", "TC"], "n_points": [5], "n_splits": 3}
    expected = run_benchmark(X, y, **kwargs).results
    with (
        LocalCluster(
            processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None
        ) as cluster,
        Client(cluster),
        joblib.parallel_config(backend="dask"),
    ):
        got = run_benchmark(X, y, n_jobs=-1, **kwargs).results
    assert_allclose(got.rate, expected.rate)
    assert got[["method", "k", "fold"]].equals(expected[["method", "k", "fold"]])


def test_run_benchmark_failed_cell_is_recorded(scratch_registry, small_data):
    """A method that cannot run at some k gets NaN there and a recorded error."""
    X, y, _ = small_data

    def pyramid(n_points, random_state):
        return make_pipeline(
            LowPassResampler(n_points=n_points),
            CopulaMatrices(pyramid=(1, 3)),
            NearestTemplate(),
        )

    register_method("EC-pyr3", pyramid)
    res = run_benchmark(X, y, methods=["EC-pyr3"], n_points=[4, 8], n_splits=3)
    assert res.results.query("k == 4").rate.isna().all()
    assert res.results.query("k == 8").rate.notna().all()
    assert res.best_k == {"EC-pyr3": 8}
    assert [f[:2] for f in res.info["failures"]] == [("EC-pyr3", 4)]
    assert "at least 6 frames" in res.info["failures"][0][2]


@pytest.mark.slow
def test_builtin_copula_variants_run(small_data):
    """The registered variants of the copula classifier run at k = 8 without failures."""
    X, y, _ = small_data
    variants = [name for name in available_methods() if name.startswith("EC-")]
    res = run_benchmark(X, y, methods=variants, n_points=[8], n_splits=3)
    assert res.info["failures"] == []
    assert res.results.rate.between(0, 1).all()
