"""The neighbour expert: L1 distances to the nearest motion of every class."""

import numpy as np
import pytest
from _decisions import assert_same_but_for_a_common_term
from scipy.spatial.distance import cityblock

from skcopula.recognizer import CopulaRecognizer, _PooledVote
from skcopula.recognizer._neighbour import neighbour_distances, neighbour_weights


def _brute_force(A, table, labels, n_classes, exclude_self=False):
    """Nearest L1 distance per class, one pair at a time (scipy's cityblock)."""
    out = np.full((len(A), n_classes), np.inf)
    for i, a in enumerate(A):
        for j, (b, k) in enumerate(zip(table, labels, strict=True)):
            if exclude_self and i == j:
                continue
            out[i, k] = min(out[i, k], cityblock(a, b))
    return out


@pytest.mark.parametrize("exclude_self", [False, True])
def test_neighbour_distances_are_the_nearest_cityblock_distance(exclude_self):
    """Against a pair-by-pair loop; a class of one has inf to itself held out."""
    rng = np.random.default_rng(0)
    labels = np.array([0, 0, 0, 1, 2, 2])  # sorted by class; class 1 alone
    table = rng.normal(size=(6, 5))
    starts = np.array([0, 3, 4])
    A = table if exclude_self else rng.normal(size=(4, 5))
    got = neighbour_distances(A, table, starts, exclude_self=exclude_self)
    np.testing.assert_allclose(
        got, _brute_force(A, table, labels, 3, exclude_self), rtol=1e-12
    )
    assert np.isinf(got[3, 1]) == exclude_self


def test_neighbour_distances_in_blocks_are_the_same(monkeypatch):
    """Blocks of rows (the memory bound) change no value, bit for bit."""
    from skcopula.recognizer import _neighbour

    rng = np.random.default_rng(1)
    table, A = rng.normal(size=(30, 4)), rng.normal(size=(50, 4))
    starts = np.array([0, 10, 25])
    whole = neighbour_distances(A, table, starts)
    monkeypatch.setattr(_neighbour, "NEIGHBOUR_BYTES", 8 * 30 * 3)
    np.testing.assert_array_equal(neighbour_distances(A, table, starts), whole)
    one = np.vstack([neighbour_distances(a[None], table, starts) for a in A])
    np.testing.assert_array_equal(one, whole)


def test_neighbour_weights_give_every_view_the_same_mean_l1_norm():
    """After weighting, each view's mean L1 norm over the rows is 1 / n_views."""
    rng = np.random.default_rng(2)
    G = np.hstack([rng.normal(size=(20, 3)), 50 * rng.normal(size=(20, 7))])
    slices = [slice(0, 3), slice(3, 10)]
    weighted = G * neighbour_weights(G, slices)
    for sl in slices:
        assert np.mean(np.abs(weighted[:, sl]).sum(axis=1)) == pytest.approx(0.5)


def _motions(per_class, seed=0, n_classes=3):
    rng = np.random.default_rng(seed)
    X, y = [], []
    for k in range(n_classes):
        for _ in range(per_class):
            n = int(rng.integers(40, 60))
            t = np.linspace(0, 1, n)[:, None]
            X.append(
                np.sin(2 * np.pi * (k + 1) * t + [0, 1, 2])
                + 0.3 * rng.normal(size=(n, 3))
            )
            y.append(f"c{k}")
    return X, np.asarray(y)


def test_recognizer_decision_is_coef_plus_the_neighbour_part():
    """coef_ and the nearest training motion's L1 distance make the decision.

    With the neighbour in the pool (few motions, no trees) the decision is
    ``features @ coef_.T + intercept_`` plus minus the L1 distance (in the
    neighbour's weighted features, scipy's cityblock) to the nearest
    training motion of every class over its temperature and the number of
    linear experts, up to a term common to all classes.
    """
    X, y = _motions(per_class=4)
    model = CopulaRecognizer().fit(X, y)
    assert set(model.temperatures_) == {"ridge", "template", "neighbour"}
    assert model.pool_weights_ == {"linear": 1.0}
    vote = model.pipeline_[-1]
    F_train = model.pipeline_[:-1].transform(X)
    X_test, _ = _motions(per_class=2, seed=1)
    F = model.pipeline_[:-1].transform(X_test)
    w = vote.neighbour_weights_
    nearest = _brute_force(
        (F - vote.mean_) * w,
        (F_train - vote.mean_) * w,
        np.searchsorted(model.classes_, y),
        3,
    )
    linear = F @ model.coef_.T + model.intercept_
    linear -= nearest / model.temperatures_["neighbour"] / 3
    decision = model.decision_function(X_test)
    assert_same_but_for_a_common_term(linear, decision)


def test_neighbour_held_out_decision_leaves_the_motion_out():
    """Its leave-one-out part is the distance to the nearest *other* motion."""
    rng = np.random.default_rng(3)
    y = np.repeat(np.arange(3), 4)
    F = rng.normal(size=(12, 6)) + y[:, None]
    slices = [slice(0, 2), slice(2, 6)]
    vote = _PooledVote(view_slices=slices, experts=("neighbour",)).fit(F, y)
    w = vote.neighbour_weights_
    nearest = _brute_force((F - vote.mean_) * w, (F - vote.mean_) * w, y, 3, True)
    np.testing.assert_allclose(
        vote.loo_decision_, -nearest / vote.temperatures_["neighbour"], rtol=1e-12
    )


def test_neighbour_joins_only_where_the_trees_do_not():
    """Beside other linear experts: not with one motion a class, nor with the trees."""
    X, y = _motions(per_class=1)
    assert "neighbour" not in CopulaRecognizer().fit(X, y).temperatures_
    alone = CopulaRecognizer(experts=("neighbour",)).fit(X, y)
    assert set(alone.temperatures_) == {"neighbour"}
    assert np.array_equal(alone.predict(X), y)
    # No held-out decision: the temperature is the median distance between
    # the classes' motions.
    vote = alone.pipeline_[-1]
    table = vote.neighbour_table_
    pairs = [cityblock(table[i], table[j]) for i in range(3) for j in range(i + 1, 3)]
    assert alone.temperatures_["neighbour"] == pytest.approx(np.median(pairs))
    X, y = _motions(per_class=22)  # 66 motions, 22 a class: the trees join
    model = CopulaRecognizer().fit(X, y)
    assert set(model.pool_weights_) == {"linear", "trees"}
    assert "neighbour" not in model.temperatures_
    assert not hasattr(model.pipeline_[-1], "neighbour_table_")
    # Without the trees among the experts, the neighbour joins instead.
    asked = CopulaRecognizer(experts=("ridge", "template", "neighbour")).fit(X, y)
    assert set(asked.temperatures_) == {"ridge", "template", "neighbour"}


def test_held_out_unknown_distances_of_other_motions_refit_the_neighbour():
    """Other motions of the same classes and number: a copy is fitted on them.

    With the neighbour alone (no templates to compare), the motions it
    keeps tell the model's own training motions from others.
    """
    X, y = _motions(per_class=4)
    X_other, _ = _motions(per_class=4, seed=5)
    model = CopulaRecognizer(experts=("neighbour",)).fit(X, y)
    fresh = CopulaRecognizer(experts=("neighbour",)).fit(X_other, y)
    np.testing.assert_array_equal(
        model.leave_one_out_unknown_distances(X_other, y),
        fresh.leave_one_out_unknown_distances(X_other, y),
    )
    np.testing.assert_array_equal(
        model.leave_one_out_unknown_distances(X, y),
        CopulaRecognizer(experts=("neighbour",))
        .fit(X, y)
        .leave_one_out_unknown_distances(X, y),
    )
