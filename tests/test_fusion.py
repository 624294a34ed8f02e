"""Tests of the fusion of template distances: DistanceFusion."""

import numpy as np
import pytest
from _phase_motions import dataset as _dataset
from sklearn.pipeline import make_pipeline

from skcopula import (
    CopulaMatrices,
    CopulaTemplateClassifier,
    DistanceFusion,
    MarginalQuantiles,
    NearestTemplate,
)
from skcopula.nearest import template_leave_one_out_distances


def test_fusion_is_sum_of_scaled_distances():
    """DistanceFusion adds each member's distance over its mean training distance."""
    X, y = _dataset()
    dep = make_pipeline(CopulaMatrices(), NearestTemplate())
    marg = make_pipeline(MarginalQuantiles(n_quantiles=3), NearestTemplate("minkowski"))
    fusion = DistanceFusion([("d", dep), ("m", marg)], weights=[1.0, 0.5]).fit(X, y)
    a = dep.fit(X, y).transform(X)
    b = marg.fit(X, y).transform(X)
    np.testing.assert_allclose(fusion.scales_, [a.mean(), b.mean()])
    np.testing.assert_allclose(fusion.transform(X), a / a.mean() + 0.5 * b / b.mean())


def test_fusion_weight_zero_is_scaled_dependence():
    """With the marginal weight 0 the distance is the dependence distance over its scale."""
    X, y = _dataset()
    dep = make_pipeline(CopulaMatrices(), NearestTemplate())
    marg = make_pipeline(MarginalQuantiles(), NearestTemplate("minkowski"))
    fusion = DistanceFusion([("d", dep), ("m", marg)], weights=[1.0, 0.0]).fit(X, y)
    paper = CopulaTemplateClassifier().fit(X, y)
    np.testing.assert_allclose(
        fusion.transform(X), paper.transform(X) / fusion.scales_[0]
    )


def test_fusion_refuses_members_with_other_classes():
    """Members must learn the same classes; duplicate names are refused."""
    X, y = _dataset()
    nt = make_pipeline(CopulaMatrices(), NearestTemplate())
    with pytest.raises(ValueError, match="distinct names"):
        DistanceFusion([("a", nt), ("a", nt)]).fit(X, y)
    with pytest.raises(ValueError, match="weights must be 2"):
        DistanceFusion([("a", nt), ("b", nt)], weights=[1.0]).fit(X, y)


def test_fusion_leave_one_out_through_pipelines():
    """A fusion's leave-one-out is the scaled sum of its members' (through pipe[:-1])."""
    X, y = _dataset()
    dep = make_pipeline(CopulaMatrices(), NearestTemplate())
    marg = make_pipeline(MarginalQuantiles(), NearestTemplate("minkowski"))
    fusion = DistanceFusion([("d", dep), ("m", marg)]).fit(X, y)
    parts = [
        template_leave_one_out_distances(est, X, y) / s
        for est, s in zip(fusion.estimators_, fusion.scales_, strict=True)
    ]
    np.testing.assert_allclose(fusion.leave_one_out_distances(X, y), sum(parts))


def test_fusion_keeps_its_public_paths():
    """DistanceFusion is defined in skcopula.fusion and is the same class at
    skcopula.DistanceFusion and skcopula.nearest.DistanceFusion (0.2.0's)."""
    import skcopula.fusion
    import skcopula.nearest

    assert DistanceFusion.__module__ == "skcopula.fusion"
    assert skcopula.nearest.DistanceFusion is DistanceFusion
    assert skcopula.fusion.DistanceFusion is DistanceFusion
    assert "DistanceFusion" in skcopula.nearest.__all__
