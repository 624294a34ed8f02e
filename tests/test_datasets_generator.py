"""Tests of skcopula.datasets.make_hand_motions."""

import numpy as np
import pandas as pd
import pytest

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.datasets import CHANNELS, make_hand_motions


@pytest.fixture(scope="module")
def grasps():
    return make_hand_motions(random_state=0)


def test_make_hand_motions_shapes(grasps):
    """Default: 4 subjects x 10 repeats x 13 grasps of 21 channels, ~3 s."""
    assert len(grasps.data) == 520
    assert {m.shape[1] for m in grasps.data} == {21}
    lengths = np.array([m.shape[0] for m in grasps.data])
    assert 200 < np.median(lengths) < 400 and len(set(lengths)) > 50
    assert len(grasps.channel_names) == 21 == len(set(grasps.channel_names))
    assert grasps.frame_rate == 100.0
    assert grasps.DESCR.startswith("Synthetic CyberGlove")


@pytest.mark.parametrize(("kind", "n_classes"), [("in_hand", 10), ("both", 23)])
def test_make_hand_motions_kinds(kind, n_classes):
    """in_hand has the 10 manipulations, both all 23 classes."""
    b = make_hand_motions(kind, n_subjects=1, n_repeats=1, random_state=0)
    assert len(b.target_names) == n_classes == len(b.data)
    assert sorted(b.target.tolist()) == sorted(b.target_names)


def test_make_hand_motions_deterministic():
    """The same random_state gives the same data; another one differs."""
    a = make_hand_motions(n_subjects=1, n_repeats=2, random_state=3)
    b = make_hand_motions(n_subjects=1, n_repeats=2, random_state=3)
    c = make_hand_motions(n_subjects=1, n_repeats=2, random_state=4)
    assert all(np.array_equal(x, z) for x, z in zip(a.data, b.data, strict=True))
    assert not all(
        x.shape == z.shape and np.array_equal(x, z)
        for x, z in zip(a.data, c.data, strict=True)
    )


def test_make_hand_motions_balanced(grasps):
    """Every (subject, class) pair has n_repeats trials."""
    pairs = pd.Series(list(zip(grasps.groups, grasps.target, strict=True)))
    counts = pairs.value_counts()
    assert len(counts) == 4 * 13 and (counts == 10).all()
    assert sorted(set(grasps.repeats.tolist())) == list(range(10))


def test_make_hand_motions_quantised_within_range(grasps):
    """Each channel takes at most 256 values, all on its 8-bit grid."""
    X = np.concatenate(grasps.data)
    lo, hi = grasps.channel_ranges.T
    assert (lo - 1e-9 <= X).all() and (hi + 1e-9 >= X).all()
    steps = (X - lo) / (hi - lo) * 255
    np.testing.assert_allclose(steps, np.rint(steps), atol=1e-6)
    for j in range(21):
        assert len(np.unique(X[:, j])) <= 256


def test_make_hand_motions_constant_channels(grasps):
    """Some motions have exactly constant channels; others move everywhere."""
    n_const = np.array([(np.ptp(m, axis=0) == 0).sum() for m in grasps.data])
    assert (n_const > 0).any() and (n_const == 0).any()
    still = grasps.target == "parallel_extension"
    assert (n_const[still] > 0).all()


def test_make_hand_motions_joints_coupled(grasps):
    """Flexion joints of neighbouring fingers are strongly correlated."""
    X = np.concatenate(grasps.data)
    names = grasps.channel_names
    r = np.corrcoef(X[:, names.index("middle_mcp")], X[:, names.index("ring_mcp")])
    assert r[0, 1] > 0.5


def test_make_hand_motions_as_frame():
    """as_frame gives DataFrames with channel names, and Series labels."""
    X, y = make_hand_motions(
        n_subjects=1, n_repeats=1, random_state=0, as_frame=True, return_X_y=True
    )
    assert list(X[0].columns) == [c[0] for c in CHANNELS]
    assert isinstance(y, pd.Series)


def test_make_hand_motions_bad_parameters():
    """Invalid parameters raise with the parameter's name."""
    with pytest.raises(ValueError, match="kind"):
        make_hand_motions("wave")
    with pytest.raises(ValueError, match="n_subjects"):
        make_hand_motions(n_subjects=0)


def _within_subject_rate(data, model):
    """Recognition rate at the paper's 1/10 protocol within each subject."""
    rates = []
    for s in np.unique(data.groups):
        for k in (0, 5):
            tr = np.flatnonzero((data.groups == s) & (data.repeats == k))
            te = np.flatnonzero((data.groups == s) & (data.repeats != k))
            model.fit([data.data[i] for i in tr], data.target[tr])
            pred = model.predict([data.data[i] for i in te])
            rates.append(np.mean(pred == data.target[te]))
    return np.mean(rates)


@pytest.mark.slow
def test_make_hand_motions_separable_not_trivial(grasps):
    """The copula classifier is far above chance but below 100 %, and is worse
    across subjects than within one."""
    from sklearn.pipeline import make_pipeline

    model = make_pipeline(LowPassResampler(n_points=15), CopulaTemplateClassifier())
    within = _within_subject_rate(grasps, model)
    assert 0.5 < within < 0.98
    g = grasps.groups
    model.fit([grasps.data[i] for i in np.flatnonzero(g != 0)], grasps.target[g != 0])
    across = np.mean(
        model.predict([grasps.data[i] for i in np.flatnonzero(g == 0)])
        == grasps.target[g == 0]
    )
    assert 1 / 13 < across < within


def test_make_hand_motions_variation_spreads_postures():
    """Held postures of one class vary more across trials with variation=1
    than with variation=0, by a few degrees per joint."""

    def spread(variation):
        b = make_hand_motions(
            n_subjects=1, n_repeats=10, variation=variation, random_state=0
        )
        held = np.array(
            [
                m[-10:].mean(axis=0)
                for m, y in zip(b.data, b.target, strict=True)
                if y == "medium_wrap"
            ]
        )
        return np.median(held.std(axis=0))

    low, high = spread(0.0), spread(1.0)
    assert high > 2 * low and 2.0 < high < 10.0
