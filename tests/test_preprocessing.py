"""Tests of LowPassResampler and its functions."""

import pickle

import numpy as np
import pandas as pd
import pytest
from scipy.signal import butter, sosfiltfilt
from sklearn.base import clone
from sklearn.utils.estimator_checks import (
    check_get_params_invariance,
    check_no_attributes_set_in_init,
    check_parameters_default_constructible,
    check_set_params,
)
from sklearn.utils.validation import check_is_fitted

from skcopula import LowPassResampler
from skcopula.preprocessing import low_pass, resample


def _motions(lengths=(60, 80), m=3, seed=0):
    rng = np.random.default_rng(seed)
    return [rng.normal(size=(T, m)).cumsum(axis=0) for T in lengths]


def test_low_pass_equals_scipy_sosfiltfilt():
    """The filter is scipy's zero-phase Butterworth with the given parameters."""
    X = np.random.default_rng(1).normal(size=(2, 100, 3))
    expected = sosfiltfilt(butter(3, 0.25, output="sos"), X, axis=1)
    np.testing.assert_allclose(low_pass(X, cutoff=0.25, order=3), expected)


def test_low_pass_cutoff_hz_with_sampling_rate():
    """cutoff_hz with sampling_rate equals the same fraction of Nyquist."""
    X = np.random.default_rng(2).normal(size=(2, 80, 2))
    a = low_pass(X, cutoff=None, cutoff_hz=10.0, sampling_rate=100.0)
    b = low_pass(X, cutoff=0.2)
    np.testing.assert_allclose(a, b)


def test_low_pass_removes_high_frequency():
    """A sine far above the cut-off is attenuated; one below it is kept."""
    t = np.arange(400)
    slow = np.sin(2 * np.pi * 0.01 * t)
    fast = np.sin(2 * np.pi * 0.4 * t)
    out = low_pass([np.column_stack([slow, fast])], cutoff=0.1)[0]
    assert np.abs(out[50:-50, 1]).max() < 0.01
    assert np.abs(out[50:-50, 0] - slow[50:-50]).max() < 0.01


def test_low_pass_keeps_constant_channels_exactly_constant():
    """A constant channel stays exactly constant after filtering."""
    motion = np.random.default_rng(3).normal(size=(50, 3))
    motion[:, 1] = 7.25
    out = low_pass([motion])[0]
    assert np.all(out[:, 1] == 7.25)


def test_low_pass_short_motion_does_not_crash():
    """A motion shorter than scipy's default padding is filtered, not refused."""
    out = low_pass([np.random.default_rng(4).normal(size=(5, 2))], cutoff=0.2)
    assert out.shape == (1, 5, 2) and np.isfinite(out).all()


def test_low_pass_bad_cutoff_raises():
    """A cutoff outside (0, Nyquist) is refused with the allowed range."""
    with pytest.raises(ValueError, match=r"\(0, 1\)"):
        low_pass(np.zeros((1, 30, 2)), cutoff=1.5)
    with pytest.raises(ValueError, match="Nyquist"):
        low_pass(np.zeros((1, 30, 2)), cutoff=None, cutoff_hz=60.0, sampling_rate=100.0)


def test_resample_equal_interval_takes_first_and_last_frames():
    """Equal-interval re-sampling picks evenly spaced frames including both ends."""
    motion = np.arange(21.0).reshape(21, 1)
    out = resample([motion], 5)
    np.testing.assert_array_equal(out[0, :, 0], [0, 5, 10, 15, 20])


def test_resample_linear_interpolates():
    """Linear re-sampling of a straight line lies on the line."""
    motion = np.linspace(0.0, 1.0, 10).reshape(10, 1) * np.array([[1.0, 2.0]])
    out = resample([motion], 4, method="linear")
    np.testing.assert_allclose(out[0, :, 0], np.linspace(0.0, 1.0, 4))
    np.testing.assert_allclose(out[0, :, 1], np.linspace(0.0, 2.0, 4))


def test_resample_upsamples_short_motion_by_repeating_frames():
    """A motion shorter than n_points is up-sampled with repeated frames."""
    motion = np.array([[0.0], [1.0], [2.0]])
    out = resample([motion], 5)
    np.testing.assert_array_equal(out[0, :, 0], [0, 0, 1, 2, 2])


def test_resample_bad_n_points_raises():
    """n_points below 2 or not an integer is refused."""
    with pytest.raises(ValueError, match="n_points"):
        resample([np.zeros((5, 1))], 1)
    with pytest.raises(ValueError, match="method"):
        resample([np.zeros((5, 1))], 3, method="cubic")


def test_resampler_output_shape_and_dtype():
    """Unequal motions come out as one (n, k, m) float64 array."""
    Xt = LowPassResampler(n_points=15).fit_transform(_motions())
    assert Xt.shape == (2, 15, 3) and Xt.dtype == np.float64


def test_resampler_none_keeps_all_frames():
    """n_points=None and cutoff=None return the motions unchanged."""
    X = _motions()
    Xt = LowPassResampler(cutoff=None).fit_transform(X)
    for a, b in zip(X, Xt, strict=True):
        np.testing.assert_array_equal(a, b)


def test_resampler_equals_filter_then_resample():
    """The transformer is low_pass followed by resample."""
    X = _motions()
    expected = resample(low_pass(X, cutoff=0.3, order=2), 12, method="linear")
    got = LowPassResampler(12, cutoff=0.3, order=2, method="linear").fit_transform(X)
    np.testing.assert_allclose(got, expected)


def test_resampler_is_stateless():
    """transform works without fit and the tags say no fit is required."""
    tr = LowPassResampler(n_points=10)
    assert tr.transform(_motions()).shape == (2, 10, 3)
    check_is_fitted(tr)
    tags = tr.__sklearn_tags__()
    assert tags.requires_fit is False
    assert tags.input_tags.three_d_array and not tags.input_tags.two_d_array


def test_resampler_fit_returns_self_and_sets_features():
    """fit returns self and records the channels, names from DataFrames."""
    frames = [pd.DataFrame(m, columns=["a", "b", "c"]) for m in _motions()]
    tr = LowPassResampler(n_points=8)
    assert tr.fit(frames) is tr
    assert tr.n_features_in_ == 3
    assert list(tr.feature_names_in_) == ["a", "b", "c"]


def test_resampler_channel_mismatch_after_fit_raises():
    """After fit, motions with another channel count are refused."""
    tr = LowPassResampler(n_points=8).fit(_motions(m=3))
    with pytest.raises(ValueError, match="2 channels.*fitted with 3"):
        tr.transform(_motions(m=2))


def test_resampler_bad_parameters_raise():
    """Invalid parameters are refused at fit with the parameter's name."""
    with pytest.raises(ValueError, match="n_points"):
        LowPassResampler(n_points=1).fit(_motions())
    with pytest.raises(ValueError, match="method"):
        LowPassResampler(method="spline").fit(_motions())
    with pytest.raises(ValueError, match="cutoff"):
        LowPassResampler(cutoff=2.0).fit(_motions())


def test_resampler_clone_and_pickle():
    """clone keeps the parameters; a pickled resampler transforms identically."""
    tr = LowPassResampler(n_points=9, cutoff=0.3)
    assert clone(tr).get_params() == tr.get_params()
    X = _motions()
    np.testing.assert_array_equal(
        pickle.loads(pickle.dumps(tr)).transform(X), tr.transform(X)
    )


@pytest.mark.parametrize(
    "check",
    [
        check_no_attributes_set_in_init,
        check_get_params_invariance,
        check_set_params,
    ],
)
def test_resampler_sklearn_data_free_checks(check):
    """scikit-learn's data-free estimator checks pass."""
    check("LowPassResampler", LowPassResampler())


def test_resampler_default_constructible():
    """scikit-learn's default-constructible check passes."""
    check_parameters_default_constructible("LowPassResampler", LowPassResampler())


# --------------------------------------------------------------------------
# One unit for cutoff


def test_resampler_cutoff_is_fraction_of_nyquist_whatever_sampling_rate():
    """The default cutoff=0.2 is never reinterpreted in Hz: sampling_rate alone is refused."""
    X = _motions(lengths=(90, 120))
    with pytest.raises(ValueError, match="sampling_rate=100.0 is only used with"):
        LowPassResampler(sampling_rate=100.0).fit(X)
    with pytest.raises(ValueError, match="sampling_rate=100.0 is only used with"):
        LowPassResampler(cutoff=None, sampling_rate=100.0).fit(X)


def test_resampler_cutoff_hz_equals_fraction():
    """cutoff_hz at a sampling rate filters as the matching fraction of Nyquist."""
    X = _motions(lengths=(90, 120))
    hz = LowPassResampler(n_points=20, cutoff=None, cutoff_hz=5.0, sampling_rate=50.0)
    fraction = LowPassResampler(n_points=20, cutoff=0.2)
    np.testing.assert_allclose(hz.fit_transform(X), fraction.fit_transform(X))
    expected = sosfiltfilt(butter(4, 5.0, output="sos", fs=50.0), X[0], axis=0)
    np.testing.assert_allclose(
        LowPassResampler(cutoff=None, cutoff_hz=5.0, sampling_rate=50.0).fit_transform(
            [X[0]]
        )[0],
        expected,
    )


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"cutoff_hz": 5.0, "sampling_rate": 50.0}, "Both cutoff=0.2"),
        ({"cutoff": None, "cutoff_hz": 5.0}, "needs sampling_rate"),
        (
            {"cutoff": None, "cutoff_hz": 30.0, "sampling_rate": 50.0},
            r"cutoff_hz must lie in \(0, 25\)",
        ),
        ({"cutoff": 5.0}, "For a cut-off in Hz give cutoff=None, cutoff_hz"),
    ],
)
def test_resampler_inconsistent_cutoff_raises(params, match):
    """Every inconsistent cut-off combination is refused at fit, naming the fix."""
    with pytest.raises(ValueError, match=match):
        LowPassResampler(**params).fit(_motions())


# --------------------------------------------------------------------------
# Channel names and set_output


def _frames(columns=("thumb", "index", "wrist")):
    return [pd.DataFrame(m, columns=list(columns)) for m in _motions()]


def test_resampler_feature_names_out_are_channel_names():
    """get_feature_names_out gives the DataFrame columns, else ch0, ch1, ..."""
    tr = LowPassResampler(n_points=8).fit(_frames())
    assert tr.get_feature_names_out().tolist() == ["thumb", "index", "wrist"]
    tr = LowPassResampler(n_points=8).fit(_motions())
    assert tr.get_feature_names_out().tolist() == ["ch0", "ch1", "ch2"]
    assert tr.get_feature_names_out(["a", "b", "c"]).tolist() == ["a", "b", "c"]


def test_resampler_feature_names_out_bad_input_raises():
    """Wrong number of names, or names other than those seen in fit, are refused."""
    tr = LowPassResampler().fit(_frames())
    with pytest.raises(ValueError, match="2 names, but the transformer was fitted"):
        tr.get_feature_names_out(["a", "b"])
    with pytest.raises(ValueError, match="differ from the channel names"):
        tr.get_feature_names_out(["a", "b", "c"])


def test_resampler_set_output_pandas_gives_list_of_dataframes():
    """set_output(transform='pandas') returns one DataFrame per motion, names kept."""
    frames = _frames()
    tr = LowPassResampler(n_points=8).set_output(transform="pandas")
    out = tr.fit_transform(frames)
    assert isinstance(out, list) and len(out) == len(frames)
    assert all(isinstance(m, pd.DataFrame) for m in out)
    assert list(out[0].columns) == ["thumb", "index", "wrist"]
    np.testing.assert_allclose(
        np.stack([m.to_numpy() for m in out]),
        LowPassResampler(n_points=8).fit_transform(frames),
    )
    tr.set_output(transform="default")
    assert isinstance(tr.transform(frames), np.ndarray)


def test_resampler_global_transform_output_pandas():
    """The global transform_output='pandas' is honoured as scikit-learn's are."""
    from sklearn import config_context

    with config_context(transform_output="pandas"):
        out = LowPassResampler(n_points=8).fit_transform(_motions())
    assert list(out[0].columns) == ["ch0", "ch1", "ch2"]


def test_resampler_set_output_polars_raises():
    """Only 'default' and 'pandas' outputs exist for motions."""
    with pytest.raises(ValueError, match="takes 'default'"):
        LowPassResampler().set_output(transform="polars")


def test_pipeline_set_output_pandas_keeps_channel_names():
    """make_pipeline(LowPassResampler(), DependenceFeatures()).set_output works."""
    from sklearn.pipeline import make_pipeline

    from skcopula import DependenceFeatures

    frames = _frames()
    pipe = make_pipeline(LowPassResampler(n_points=20), DependenceFeatures())
    table = pipe.set_output(transform="pandas").fit_transform(frames)
    assert isinstance(table, pd.DataFrame)
    assert "rho[thumb,index]" in " ".join(map(str, table.columns))
    alone = DependenceFeatures().fit_transform(
        LowPassResampler(n_points=20).fit_transform(frames)
    )
    np.testing.assert_allclose(table.to_numpy(), alone)
    names = make_pipeline(LowPassResampler(n_points=20), DependenceFeatures())
    assert list(names.fit(frames).get_feature_names_out()) == list(table.columns)


def test_resampled_short_motions_raise_no_channel_major_warning():
    """Fewer re-sampled points than channels is time-major: no warning downstream."""
    import warnings

    from skcopula import CopulaTemplateClassifier
    from skcopula.exceptions import ChannelMajorWarning

    X = _motions(lengths=(60, 70, 80, 90), m=12)
    Xt = LowPassResampler(n_points=6).fit_transform(X)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ChannelMajorWarning)
        CopulaTemplateClassifier().fit(Xt, [0, 0, 1, 1]).predict(Xt[:1].copy())


def _linear_reference(motion, n_points):
    """Linear interpolation of one motion at n_points equally spaced positions."""
    n_frames = motion.shape[0]
    grid = np.linspace(0.0, n_frames - 1.0, n_points)
    left = np.minimum(np.floor(grid).astype(np.intp), n_frames - 2)
    frac = (grid - left)[:, np.newaxis]
    return motion[left] * (1.0 - frac) + motion[left + 1] * frac


@pytest.mark.filterwarnings("ignore::skcopula.exceptions.ChannelMajorWarning")
@pytest.mark.parametrize("table_bytes", [1, 8 * 4 * 700, 4 * 2**20])
def test_resample_linear_equals_the_formula_motion_by_motion(table_bytes, monkeypatch):
    """Batched linear re-sampling is the one-motion formula, bit for bit, in
    tables of any size (one motion, a few, all)."""
    from skcopula import _resampling

    monkeypatch.setattr(_resampling, "TABLE_BYTES", table_bytes)
    rng = np.random.default_rng(0)
    lengths = [2, 3, 5, 63, 64, 65, 100, 255, 256, 257, 401, 999]
    ragged = [np.round(rng.normal(size=(n, 4)) * 50) for n in lengths]
    equal = np.round(rng.normal(size=(6, 211, 4)) * 50) / 7
    for motions in (ragged, equal, list(equal)):
        for n_points in (5, 64, 206, 256, 300):
            expected = np.stack([_linear_reference(m, n_points) for m in motions])
            resampler = LowPassResampler(n_points, cutoff=None, method="linear")
            assert np.array_equal(resampler.fit_transform(motions), expected)
            batched = _resampling.LinearResampling(motions).resample(n_points)
            assert np.array_equal(batched, expected)
