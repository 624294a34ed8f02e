"""Tests of the dependence engine against scipy, pandas and the paper's eq. 5-8."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.stats import kendalltau, rankdata, spearmanr

from skcopula import _ranks
from skcopula.dependence import (
    MEASURES,
    blomqvist_matrix,
    copula_frequency,
    dependence_matrix,
    empirical_copula,
    gini_matrix,
    kendall_matrix,
    spearman_from_copula,
    spearman_matrix,
)

DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "vmg30-grasp"
ALL_MEASURES = sorted(MEASURES)
FAST = settings(max_examples=30, deadline=None)


@st.composite
def tie_free_motions(draw, max_frames=24, max_channels=4):
    """A motion whose every channel is a permutation of distinct values."""
    n_frames = draw(st.integers(2, max_frames))
    n_chan = draw(st.integers(2, max_channels))
    columns = [draw(st.permutations(range(n_frames))) for _ in range(n_chan)]
    # Integers (packed-key sort) or fractions (argsort): both sorting paths.
    scale = draw(st.sampled_from([1.0, 0.5, 1e-3]))
    return np.array(columns, dtype=np.float64).T * scale - 3.0


@st.composite
def quantised_motions(draw, min_frames=2, max_frames=30, max_channels=5):
    """A motion of small integers: ties everywhere, constant channels too."""
    n_frames = draw(st.integers(min_frames, max_frames))
    n_chan = draw(st.integers(1, max_channels))
    levels = draw(st.integers(1, 6))
    return draw(
        arrays(
            np.float64,
            (n_frames, n_chan),
            elements=st.integers(0, levels).map(float),
        )
    )


def _non_constant(motion):
    return np.flatnonzero(np.ptp(motion, axis=0) > 0)


# Independent forms of the sample measures from the empirical copula grid
# (Nelsen, An Introduction to Copulas, 2006, Sec. 5.6 and p. 182), valid
# without ties.


def _kendall_from_copula(x, y):
    grid = np.zeros((len(x) + 1, len(x) + 1))
    grid[1:, 1:] = empirical_copula(x, y)
    n = len(x)
    terms = grid[2:, 2:] * grid[1:-1, 1:-1] - grid[2:, 1:-1] * grid[1:-1, 2:]
    return 2.0 * n / (n - 1) * terms.sum()


def _gini_from_copula(x, y):
    grid = empirical_copula(x, y)
    n = len(x)
    anti = sum(grid[i - 1, n - i - 1] for i in range(1, n))
    diagonal = (np.arange(1, n + 1) / n - np.diag(grid)).sum()
    return 2.0 * n / (n * n // 2) * (anti - diagonal)


def _blomqvist_from_copula(x, y):
    grid = empirical_copula(x, y)
    half = len(x) // 2
    return 4.0 * grid[half - 1, half - 1] - 1.0


@given(tie_free_motions())
@FAST
def test_spearman_matrix_equals_eq8_without_ties(motion):
    """Without ties the engine equals the literal eq. 5-8 for every pair."""
    rho = spearman_matrix(motion)
    m = motion.shape[1]
    for i in range(m):
        for j in range(m):
            expected = spearman_from_copula(motion[:, i], motion[:, j])
            assert rho[i, j] == pytest.approx(expected, abs=1e-12)


@given(tie_free_motions(max_channels=2))
@FAST
def test_copula_frequency_cumulates_to_copula(motion):
    """Eq. 7: the double cumulative sum of the frequency is the copula."""
    x, y = motion[:, 0], motion[:, 1]
    cumulated = copula_frequency(x, y).cumsum(axis=0).cumsum(axis=1)
    np.testing.assert_allclose(cumulated, empirical_copula(x, y), atol=1e-12)


def test_copula_frequency_marks_sample_points():
    """Eq. 6: one mark per frame, at the ranks of that frame."""
    x = np.array([0.3, -1.0, 2.0, 0.0])
    y = np.array([5.0, 1.0, 0.5, 2.0])
    freq = copula_frequency(x, y)
    expected = np.zeros((4, 4))
    for rx, ry in zip(rankdata(x).astype(int), rankdata(y).astype(int), strict=True):
        expected[rx - 1, ry - 1] = 0.25
    np.testing.assert_array_equal(freq, expected)


def test_empirical_copula_margins_are_uniform():
    """Eq. 5: the last row and column of the grid are i / n."""
    rng = np.random.default_rng(0)
    x, y = rng.normal(size=(2, 9))
    grid = empirical_copula(x, y)
    np.testing.assert_allclose(grid[-1], np.arange(1, 10) / 9)
    np.testing.assert_allclose(grid[:, -1], np.arange(1, 10) / 9)


def test_spearman_from_copula_leaves_bounds_with_ties():
    """Eq. 8 read literally gives 3.5 for x = y = (0, 0, 1); the engine gives 1."""
    x = np.array([0.0, 0.0, 1.0])
    assert spearman_from_copula(x, x) == pytest.approx(3.5)
    assert spearman_matrix(np.column_stack([x, x]))[0, 1] == pytest.approx(1.0)


@given(quantised_motions(min_frames=3))
@FAST
def test_spearman_matrix_equals_scipy_and_pandas_with_ties(motion):
    """With ties, mid-rank rho equals scipy.stats.spearmanr and pandas."""
    keep = _non_constant(motion)
    if keep.size < 2:
        return
    rho = spearman_matrix(motion)[np.ix_(keep, keep)]
    expected = np.atleast_2d(spearmanr(motion[:, keep]).statistic)
    if keep.size == 2:
        expected = np.array([[1.0, expected[0, 0]], [expected[0, 0], 1.0]])
    np.testing.assert_allclose(rho, expected, atol=1e-12)
    frame = pd.DataFrame(motion[:, keep]).corr(method="spearman").to_numpy()
    np.testing.assert_allclose(rho, frame, atol=1e-12)


@given(quantised_motions(min_frames=3))
@FAST
def test_kendall_matrix_equals_scipy_and_pandas_with_ties(motion):
    """With ties, the engine is tau-b: scipy.stats.kendalltau and pandas."""
    keep = _non_constant(motion)
    tau = kendall_matrix(motion)
    for i in keep:
        for j in keep:
            if i < j:
                expected = kendalltau(motion[:, i], motion[:, j], variant="b")
                assert tau[i, j] == pytest.approx(expected.statistic, abs=1e-12)
    if keep.size >= 2:
        frame = pd.DataFrame(motion[:, keep]).corr(method="kendall").to_numpy()
        np.testing.assert_allclose(tau[np.ix_(keep, keep)], frame, atol=1e-12)


@given(tie_free_motions())
@FAST
def test_kendall_gini_blomqvist_equal_copula_forms_without_ties(motion):
    """Without ties each measure equals its empirical-copula form (Nelsen)."""
    tau, gamma, beta = (
        f(motion) for f in (kendall_matrix, gini_matrix, blomqvist_matrix)
    )
    m = motion.shape[1]
    for i in range(m):
        for j in range(i + 1, m):
            x, y = motion[:, i], motion[:, j]
            assert tau[i, j] == pytest.approx(_kendall_from_copula(x, y), abs=1e-12)
            assert gamma[i, j] == pytest.approx(_gini_from_copula(x, y), abs=1e-12)
            if len(x) % 2 == 0:
                expected = _blomqvist_from_copula(x, y)
                assert beta[i, j] == pytest.approx(expected, abs=1e-12)


@given(quantised_motions())
@FAST
def test_gini_matrix_equals_rank_formula_with_ties(motion):
    """Gini's gamma equals Nelsen's rank formula on scipy mid-ranks."""
    n = motion.shape[0]
    gamma = gini_matrix(motion)
    ranks = rankdata(motion, axis=0)
    for i in range(motion.shape[1]):
        for j in range(i + 1, motion.shape[1]):
            r, s = ranks[:, i], ranks[:, j]
            total = np.sum(np.abs(r + s - n - 1) - np.abs(r - s))
            assert gamma[i, j] == pytest.approx(total / (n * n // 2), abs=1e-12)


@given(quantised_motions())
@FAST
def test_blomqvist_matrix_counts_quadrants(motion):
    """Blomqvist's beta is (n1 - n2) / (n1 + n2) around the medians."""
    beta = blomqvist_matrix(motion)
    med = np.median(motion, axis=0)
    for i in range(motion.shape[1]):
        for j in range(i + 1, motion.shape[1]):
            n1 = n2 = 0
            for a, b in zip(motion[:, i], motion[:, j], strict=True):
                if (a - med[i]) * (b - med[j]) > 0:
                    n1 += 1
                elif (a - med[i]) * (b - med[j]) < 0:
                    n2 += 1
            expected = (n1 - n2) / (n1 + n2) if n1 + n2 else 0.0
            assert beta[i, j] == pytest.approx(expected, abs=1e-12)


def test_measures_reach_one_and_minus_one_without_ties():
    """Comonotone channels give 1 and countermonotone ones -1, every measure."""
    t = np.linspace(0.0, 1.0, 10)
    motion = np.column_stack([t, np.exp(t), -(t**3)])
    for name in ALL_MEASURES:
        np.testing.assert_allclose(
            dependence_matrix(motion, measure=name),
            [[1, 1, -1], [1, 1, -1], [-1, -1, 1]],
            err_msg=name,
        )


@pytest.mark.parametrize("measure", ALL_MEASURES)
@given(motion=quantised_motions())
@FAST
def test_dependence_matrix_is_a_valid_dependence_matrix(measure, motion):
    """Symmetric, unit diagonal, within [-1, 1] and never NaN, with ties."""
    mat = dependence_matrix(motion, measure=measure)
    assert mat.shape == (motion.shape[1],) * 2
    assert not np.isnan(mat).any()
    np.testing.assert_array_equal(mat, mat.T)
    np.testing.assert_array_equal(np.diag(mat), 1.0)
    assert np.all(np.abs(mat) <= 1.0)


@pytest.mark.parametrize("measure", ALL_MEASURES)
@given(motion=quantised_motions(), channel=st.integers(0, 4))
@FAST
def test_dependence_matrix_invariant_under_increasing_transform(
    measure, motion, channel
):
    """A strictly increasing transform of one channel changes nothing."""
    channel %= motion.shape[1]
    transformed = motion.copy()
    transformed[:, channel] = np.exp(transformed[:, channel] / 3.0) - 7.0
    np.testing.assert_allclose(
        dependence_matrix(transformed, measure=measure),
        dependence_matrix(motion, measure=measure),
        atol=1e-12,
    )


@pytest.mark.parametrize("measure", ALL_MEASURES)
@given(motion=quantised_motions(), seed=st.integers(0, 2**16))
@FAST
def test_dependence_matrix_invariant_under_frame_permutation(measure, motion, seed):
    """Reordering the frames (the same way in every channel) changes nothing."""
    order = np.random.default_rng(seed).permutation(motion.shape[0])
    np.testing.assert_allclose(
        dependence_matrix(motion[order], measure=measure),
        dependence_matrix(motion, measure=measure),
        atol=1e-12,
    )


@pytest.mark.parametrize("measure", ["spearman", "kendall", "blomqvist"])
@given(motion=quantised_motions(), repeats=st.integers(2, 4))
@FAST
def test_dependence_matrix_invariant_under_frame_repetition(measure, motion, repeats):
    """Repeating every frame r times leaves rho, tau-b and beta unchanged.

    Mid-ranks of the repeated motion are r R - (r - 1) / 2 (affine in the
    old mid-ranks R), tau-b's sums all scale by r^2 and the medians stay.
    """
    slowed = np.repeat(motion, repeats, axis=0)
    np.testing.assert_allclose(
        dependence_matrix(slowed, measure=measure),
        dependence_matrix(motion, measure=measure),
        atol=1e-12,
    )


@given(motion=quantised_motions(), repeats=st.integers(2, 4))
@FAST
def test_gini_matrix_repetition_scales_by_normaliser(motion, repeats):
    """Repeating frames r times scales Gini's sum by r^2; only floor(T^2/2) differs.

    So gamma is unchanged when T is even and changes by the ratio of the
    normalisers when T is odd.
    """
    n = motion.shape[0]
    slowed = gini_matrix(np.repeat(motion, repeats, axis=0))
    original = gini_matrix(motion)
    ratio = repeats**2 * (n * n // 2) / ((repeats * n) ** 2 // 2)
    off = ~np.eye(motion.shape[1], dtype=bool)
    np.testing.assert_allclose(slowed[off], original[off] * ratio, atol=1e-12)
    if n % 2 == 0:
        np.testing.assert_allclose(slowed, original, atol=1e-12)


@pytest.mark.parametrize("measure", ALL_MEASURES)
def test_dependence_matrix_constant_channel_is_zero(measure):
    """A constant channel has 0 off the diagonal and 1 on it."""
    rng = np.random.default_rng(0)
    motion = rng.integers(0, 5, size=(40, 4)).astype(float)
    motion[:, 2] = 7.0
    mat = dependence_matrix(motion, measure=measure)
    np.testing.assert_array_equal(mat[2], [0.0, 0.0, 1.0, 0.0])
    np.testing.assert_array_equal(mat[:, 2], [0.0, 0.0, 1.0, 0.0])
    every = dependence_matrix(np.full((5, 3), 2.0), measure=measure)
    np.testing.assert_array_equal(every, np.eye(3))


@pytest.mark.parametrize("measure", ALL_MEASURES)
def test_dependence_matrix_batch_equals_single_motions(measure):
    """A 3-D batch gives, motion by motion, the single-motion results."""
    rng = np.random.default_rng(1)
    X = rng.integers(0, 8, size=(6, 25, 5)).astype(float)
    X[2, :, 1] = 3.0
    batch = dependence_matrix(X, measure=measure)
    assert batch.shape == (6, 5, 5)
    for motion, mat in zip(X, batch, strict=True):
        np.testing.assert_array_equal(mat, dependence_matrix(motion, measure=measure))
    np.testing.assert_array_equal(dependence_matrix(list(X), measure=measure), batch)


@pytest.mark.parametrize("measure", ALL_MEASURES)
def test_dependence_matrix_unequal_lengths_equal_per_motion(measure):
    """A list of motions of different lengths gives the per-motion results."""
    rng = np.random.default_rng(2)
    motions = [rng.normal(size=(t, 3)).round(1) for t in (12, 30, 12, 7, 30)]
    frames = [pd.DataFrame(m, columns=["a", "b", "c"]) for m in motions]
    out = dependence_matrix(motions, measure=measure)
    assert out.shape == (5, 3, 3)
    for motion, mat in zip(motions, out, strict=True):
        np.testing.assert_array_equal(mat, dependence_matrix(motion, measure=measure))
    np.testing.assert_array_equal(dependence_matrix(frames, measure=measure), out)


@pytest.mark.parametrize("measure", ALL_MEASURES)
def test_dependence_matrix_chunks_give_the_same_result(measure, monkeypatch):
    """Cutting a batch into chunks of motions to bound memory changes nothing."""
    rng = np.random.default_rng(3)
    X = rng.integers(0, 6, size=(7, 20, 4)).astype(float)
    whole = dependence_matrix(X, measure=measure)
    monkeypatch.setattr(_ranks, "_CHUNK_BYTES", 1)
    np.testing.assert_array_equal(dependence_matrix(X, measure=measure), whole)


def test_dependence_matrix_dispatches_every_measure():
    """Each registered name gives the result of its own function."""
    rng = np.random.default_rng(4)
    X = rng.normal(size=(3, 15, 4))
    assert set(MEASURES) == {"spearman", "kendall", "gini", "blomqvist"}
    for name, func in MEASURES.items():
        np.testing.assert_array_equal(dependence_matrix(X, measure=name), func(X))
    np.testing.assert_array_equal(dependence_matrix(X), spearman_matrix(X))


@pytest.mark.parametrize("measure", ALL_MEASURES)
@pytest.mark.parametrize(
    "X, error, match",
    [
        (np.array([[0.0, 1.0], [np.nan, 2.0], [1.0, 0.0]]), ValueError, "NaN"),
        (np.array([[0.0, 1.0], [np.inf, 2.0], [1.0, 0.0]]), ValueError, "infinity"),
        ([np.arange(5.0)], ValueError, "must be 2-D"),
        (np.arange(5.0), ValueError, "collection of motions"),
        (np.zeros((0, 5, 3)), ValueError, "zero motions"),
        ([], ValueError, "zero motions"),
        (np.zeros((1, 3)), ValueError, "at least 2"),
        ([np.zeros((4, 2)), np.zeros((1, 2))], ValueError, "at least 2"),
        ([np.array([["a", "b"], ["c", "d"]])], ValueError, "non-numeric"),
        ("motion", TypeError, "3-D array or a list"),
    ],
)
def test_dependence_matrix_rejects_bad_input(measure, X, error, match):
    """Bad motions raise a clear error naming the problem, for every measure."""
    with pytest.raises(error, match=match):
        dependence_matrix(X, measure=measure)


@pytest.mark.parametrize("measure", ["pearson", "", None, 3])
def test_dependence_matrix_rejects_unknown_measure(measure):
    """An unknown measure name lists the known ones."""
    with pytest.raises(ValueError, match="measure must be one of"):
        dependence_matrix(np.zeros((4, 2)), measure=measure)


@pytest.mark.parametrize(
    "x, y, match",
    [
        ([1.0, 2.0, 3.0], [1.0, 2.0], "same length"),
        ([1.0], [1.0], "at least 2"),
        ([[1.0, 2.0]], [1.0, 2.0], "1-D"),
        ([1.0, np.nan], [1.0, 2.0], "NaN"),
        (["a", "b"], [1.0, 2.0], "numeric"),
    ],
)
def test_empirical_copula_rejects_bad_input(x, y, match):
    """The literal construction checks its two channels too."""
    for func in (empirical_copula, copula_frequency, spearman_from_copula):
        with pytest.raises(ValueError, match=match):
            func(x, y)


def _read_vmg30():
    motions = []
    for path in sorted(DATA.glob("*/*.txt")):
        table = np.loadtxt(path, delimiter=",", ndmin=2)
        motions.append(table[:, 2:])
    return motions


@pytest.mark.slow
@pytest.mark.skipif(not DATA.is_dir(), reason="real VMG30 recordings not present")
def test_dependence_matrix_on_vmg30_recordings():
    """Every measure on every real glove trial: finite, unit diagonal, bounded."""
    motions = _read_vmg30()
    assert len(motions) > 100
    assert all(m.shape[1] == 31 for m in motions)
    constant = np.array([np.ptp(m, axis=0) == 0 for m in motions])
    assert constant.any()  # the recordings hold constant sensors
    for name in ALL_MEASURES:
        mats = dependence_matrix(motions, measure=name)
        assert mats.shape == (len(motions), 31, 31)
        assert not np.isnan(mats).any(), name
        assert np.all(np.abs(mats) <= 1.0), name
        np.testing.assert_array_equal(mats, mats.transpose(0, 2, 1))
        np.testing.assert_array_equal(np.einsum("nii->ni", mats), 1.0)
        off = mats[constant[:, :, np.newaxis] & ~np.eye(31, dtype=bool)]
        np.testing.assert_array_equal(off, 0.0)


@pytest.mark.parametrize("scale", [1.0, 0.37, 2.0**40, 2.0**60])
def test_spearman_matrix_equals_scipy_at_any_scale(scale):
    """Integer, fractional and huge values (both sorting paths) agree with scipy."""
    rng = np.random.default_rng(5)
    motion = rng.integers(-20, 20, size=(50, 4)) * scale
    motion[:, 3] += scale * 1000.0
    np.testing.assert_allclose(
        spearman_matrix(motion), spearmanr(motion).statistic, atol=1e-12
    )


def test_blomqvist_matrix_adjacent_middle_values():
    """Two adjacent floats in the middle: no frame falls on the median."""
    a = 1.0
    b = np.nextafter(a, 2.0)
    motion = np.array([[0.0, 0.0], [a, 3.0], [b, 1.0], [3.0, 2.0]])
    assert np.median(motion[:, 0]) in (a, b)  # the float median hits a frame
    # Every frame is off both medians: two concordant, two discordant.
    assert blomqvist_matrix(motion)[0, 1] == 0.0


def test_normalised_gram_memory_within_result_size():
    """The constant-channel rule divides in place: no second or third copy."""
    import tracemalloc

    from skcopula.dependence import spearman_matrix

    rng = np.random.default_rng(0)
    X = rng.normal(size=(300, 50, 60))
    X[3, :, 5] = 1.0  # a constant channel takes the rule's other branch
    spearman_matrix(X[:2])
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        rho = spearman_matrix(X)
        peak = tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()
    assert peak < 1.75 * rho.nbytes  # the result and the ranks' chunks
    assert np.all(rho[3, 5, np.arange(60) != 5] == 0.0) and rho[3, 5, 5] == 1.0
