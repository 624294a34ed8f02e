"""Tests of skcopula._ranks: centred mid-ranks of many channels at once."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.stats import rankdata

from skcopula import _ranks


def _scipy_centred_midranks(batch):
    """Centred mid-ranks by scipy.stats.rankdata, channel-major (the reference)."""
    ranks = rankdata(batch, axis=1) - (batch.shape[1] + 1) / 2
    return ranks.transpose(0, 2, 1)


def _counted_centred_midranks(batch):
    """Centred mid-ranks by counting: #below + (#equal - 1) / 2 - (T - 1) / 2."""
    values = batch.transpose(0, 2, 1)[..., :, np.newaxis]
    others = batch.transpose(0, 2, 1)[..., np.newaxis, :]
    below = (others < values).sum(axis=-1)
    equal = (others == values).sum(axis=-1)
    return below + (equal - 1) / 2 - (batch.shape[1] - 1) / 2


@pytest.mark.parametrize(
    "kind",
    [
        "untied",
        "few-ties",
        "integers",
        "few-levels",
        "fractions",
        "tiny",
        "signed-zeros",
    ],
)
@pytest.mark.parametrize("n_frames", [1, 2, 3, 17, 64, 255])
def test_centred_midranks_equal_rankdata_tied_and_untied(kind, n_frames):
    """The mid-ranks equal scipy's rankdata and a count, bit for bit, any ties."""
    rng = np.random.default_rng(n_frames)
    shape = (7, n_frames, 5)
    if kind == "untied":
        X = rng.normal(size=shape)
    elif kind == "few-ties":  # a few values shared within a channel
        X = rng.normal(size=shape)
        X[rng.random(shape) < 0.08] = 0.5
        X[:, -1] = X[:, 0]
    elif kind == "integers":  # quantised sensors: the packed-key sort
        X = rng.integers(-40, 40, size=shape).astype(np.float64)
    elif kind == "few-levels":  # heavy ties and constant channels
        X = rng.integers(0, 3, size=shape).astype(np.float64)
        X[2, :, 1] = 7.0
    elif kind == "fractions":  # tied but not integers: the argsort path
        X = rng.integers(0, 9, size=shape) / 3.0
    elif kind == "tiny":  # distinct values one rounding apart
        X = 1.0 + rng.integers(0, 4, size=shape) * np.finfo(float).eps
    else:  # -0.0 and 0.0 are one value
        X = rng.choice([-0.0, 0.0, 1.0, -1.0], size=shape)
    ranks = _ranks.centred_midranks(X)
    assert ranks.shape == (7, 5, n_frames)
    assert np.array_equal(ranks, _scipy_centred_midranks(X))
    assert np.array_equal(ranks, _counted_centred_midranks(X))
    rows = np.ascontiguousarray(X.transpose(0, 2, 1)).reshape(-1, n_frames)
    assert np.array_equal(
        _ranks.centred_midranks_rows(rows), ranks.reshape(-1, n_frames)
    )


def test_centred_midranks_chunks_change_no_rank(monkeypatch):
    """Ranking a block at a time gives the ranks of one block, bit for bit."""
    rng = np.random.default_rng(3)
    X = np.round(rng.normal(size=(40, 300, 6)) * 4) / 4  # tied fractions
    X[5] = np.round(rng.normal(size=(300, 6)) * 1e3)  # and an integer motion
    expected = _scipy_centred_midranks(X)
    for budget in (1, 8 * 300, 8 * 300 * 6 * 3 + 5, 2**40):
        monkeypatch.setattr(_ranks, "_CHUNK_BYTES", budget)
        assert np.array_equal(_ranks.centred_midranks(X), expected)
        rows = np.ascontiguousarray(X.transpose(0, 2, 1)).reshape(-1, 300)
        assert np.array_equal(
            _ranks.centred_midranks_rows(rows), expected.reshape(-1, 300)
        )


@given(
    arrays(
        np.float64,
        st.tuples(st.integers(1, 40), st.integers(1, 5)),
        elements=st.integers(0, 6).map(float),
    )
)
@settings(max_examples=30, deadline=None)
def test_centred_midranks_equal_rankdata_on_quantised_motions(motion):
    """On any small-integer motion (and its fractions) the ranks are scipy's."""
    for scale in (1.0, 0.1):
        batch = (motion * scale)[np.newaxis]
        assert np.array_equal(
            _ranks.centred_midranks(batch), _scipy_centred_midranks(batch)
        )


def test_centred_midranks_few_and_many_ties_take_both_paths(monkeypatch):
    """Few ties mend the ordinal ranks, many ties rank by group; both exact."""
    calls = []
    mend = _ranks._mend_ties
    monkeypatch.setattr(_ranks, "_mend_ties", lambda *a: calls.append(1) or mend(*a))
    rng = np.random.default_rng(5)
    few = rng.normal(size=(4, 200, 3))
    few[:, 50:60] = few[:, 50:51]  # one tie group of ten frames per channel
    many = np.round(few * 2)
    for X, mended in ((few, True), (many, False)):
        calls.clear()
        ranks = _ranks.centred_midranks(X)
        assert np.array_equal(ranks, _scipy_centred_midranks(X))
        assert bool(calls) == mended
