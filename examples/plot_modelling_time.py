"""
========================================================
Modelling time vs re-sampled points (the paper's Fig. 9)
========================================================

The paper computes Spearman's rho from the empirical copula grid (eq. 5-8),
which costs :math:`O(n^3)` per pair of channels for :math:`n` frames; without
re-sampling, modelling its in-hand manipulations took 1236 seconds. The
package computes the same number from ranks: one sort per channel and one
matrix product per motion.

Here we time both on the training set of the paper's protocol (one trial of
each of the 10 in-hand manipulations, 21 channels): the literal construction,
:func:`~skcopula.dependence.spearman_from_copula` over every pair of
channels, and the rank engine, :func:`~skcopula.spearman_matrix`, which is
timed up to the full motions.
"""

import time
from itertools import combinations

import matplotlib.pyplot as plt
import numpy as np

from skcopula import spearman_matrix
from skcopula.datasets import make_hand_motions
from skcopula.dependence import spearman_from_copula
from skcopula.preprocessing import low_pass, resample

data = make_hand_motions("in_hand", n_subjects=1, n_repeats=1, random_state=0)
motions = low_pass(data.data)
n_full = min(len(m) for m in motions)
print(f"{len(motions)} training motions of {n_full} to {max(map(len, motions))} frames")


def literal_templates(X):
    """Spearman matrices of every motion by the literal eq. 5-8."""
    out = np.empty((len(X), X.shape[2], X.shape[2]))
    for k, motion in enumerate(X):
        out[k] = np.eye(X.shape[2])
        for i, j in combinations(range(X.shape[2]), 2):
            out[k, i, j] = out[k, j, i] = spearman_from_copula(
                motion[:, i], motion[:, j]
            )
    return out


def seconds(func, X, repeat=3):
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        func(X)
        best = min(best, time.perf_counter() - start)
    return best


literal_points = [5, 10, 20, 40, 80]
rank_points = [*literal_points, 160, n_full]
literal = [
    seconds(literal_templates, resample(motions, k), repeat=1) for k in literal_points
]
ranks = [seconds(spearman_matrix, resample(motions, k)) for k in rank_points]
full = seconds(spearman_matrix, motions)
print(f"rank engine on the full motions (every frame): {full * 1e3:.1f} ms")

# %%
# The literal construction grows as the cube of the number of points; the
# rank engine stays within milliseconds even with every frame.

fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
ax.loglog(literal_points, literal, marker="o", label="eq. 5-8 literally (copula grid)")
ax.loglog(rank_points, ranks, marker="s", label="mid-ranks + matrix product")
ax.set_xlabel("re-sampled points per motion")
ax.set_ylabel("modelling time (s)")
ax.set_title("Templates of 10 in-hand manipulations, 21 channels")
ax.grid(alpha=0.3, which="both")
ax.legend()
plt.show()
