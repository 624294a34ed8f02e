"""Tests of the memory check (skcopula._memory) where estimators meet real files."""

import tracemalloc

import numpy as np
import pytest
from _trees import write_tree

from skcopula.datasets import read_trials


@pytest.mark.slow
@pytest.mark.filterwarnings("ignore::skcopula.exceptions.ChannelMajorWarning")
def test_ten_thousand_channels_refused_before_allocating(tmp_path, monkeypatch):
    """10,000 channels: the size is estimated first and refused clearly."""
    import skcopula._memory
    from skcopula import CopulaRecognizer, CopulaTemplateClassifier

    monkeypatch.setattr(skcopula._memory, "available_memory", lambda: 2 * 2**30)
    rng = np.random.default_rng(0)
    header = ",".join(f"c{j}" for j in range(10000))
    for label in ("a", "b"):
        for i in range(2):
            rows = "\n".join(
                ",".join(f"{v:.3f}" for v in r) for r in rng.normal(size=(12, 10000))
            )
            write_tree(tmp_path, {f"{label}/{i}.csv": header + "\n" + rows + "\n"})
    data = read_trials(tmp_path)
    assert data.data[0].shape == (12, 10000)
    tracemalloc.start()
    try:
        for model in (CopulaTemplateClassifier(), CopulaRecognizer(n_points=10)):
            with pytest.raises(
                ValueError, match=r"of 4 motions .*more than the 2.0 GiB"
            ):
                model.fit(data.data, data.target)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 2**28  # refused before the gigabytes were allocated
