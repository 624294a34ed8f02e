"""
==============================================
Rejecting unknown motions at a stated rate
==============================================

A recogniser that has learned some grasps will also see grasps it was never
taught. :class:`~skcopula.rejection.OpenSetClassifier` rejects a motion
whose distance to its nearest template is beyond that class's threshold,
the thresholds being set on held-out training distances so that a stated
fraction ``reject_rate`` of the motions of *known* grasps are rejected.

To see what that buys, some grasps must be unknown:
:class:`~skcopula.model_selection.HeldOutClassSplit` holds three of the 13
grasps out of every split (all their motions test, none trains) and trains
on one part in four of every known grasp. For every rate we count the known
motions rejected (the price) and the unknown motions rejected (the gain),
and compare with the paper's threshold of eq. 11 at several ``alpha``.
"""

import matplotlib.pyplot as plt
import numpy as np
from sklearn.metrics import roc_curve

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.datasets import make_hand_motions
from skcopula.metrics import (
    known_rejection_rate,
    unknown_auroc,
    unknown_rejection_rate,
    unknown_score,
)
from skcopula.model_selection import HeldOutClassSplit
from skcopula.rejection import OpenSetClassifier

X, y = make_hand_motions("grasp", n_subjects=1, random_state=0, return_X_y=True)
X = LowPassResampler(n_points=15).fit_transform(X)
cv = HeldOutClassSplit(4, n_unknown_classes=3, shuffle=True, random_state=0)
splits = list(cv.split(X, y))


def rejections(model):
    """Known and unknown motions rejected, mean over the splits."""
    known, unknown = [], []
    for train, test in splits:
        model.fit(X[train], y[train])
        pred = model.predict(X[test])
        final = model[-1] if hasattr(model, "steps") else model
        kwargs = {
            "known_classes": model.classes_,
            "unknown_label": final.unknown_label_,
        }
        known.append(known_rejection_rate(y[test], pred, **kwargs))
        unknown.append(unknown_rejection_rate(y[test], pred, **kwargs))
    return np.mean(known), np.mean(unknown)


rates = np.array([0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3])
stated = np.array(
    [
        rejections(OpenSetClassifier(CopulaTemplateClassifier(), reject_rate=r))
        for r in rates
    ]
)
for r, (k, u) in zip(rates, stated, strict=True):
    print(f"reject_rate={r:4.2f}: known rejected {k:5.1%}, unknown rejected {u:5.1%}")

# %%
# The rate asked for is about the rate obtained on the test motions of known
# grasps; ``reject_rate=0`` rejects nothing, the closed-set classifier.
#
# The paper's threshold, eq. 11, for comparison: ``sum |p_ij| / alpha`` for
# every template. Its rejection depends on how ``alpha`` meets the size of
# the distances, not on a rate.

alphas = np.array([5, 8, 10, 12, 15, 20, 30])
paper = np.array([rejections(CopulaTemplateClassifier(alpha=a)) for a in alphas])
for a, (k, u) in zip(alphas, paper, strict=True):
    print(f"alpha={a:3d}: known rejected {k:5.1%}, unknown rejected {u:5.1%}")

# %%
# Every rate is one threshold rule: the unknown score of
# :meth:`~skcopula.rejection.OpenSetClassifier.unknown_score` (distance over
# the class threshold) above a level. Sweeping that level over the test
# motions draws the whole trade-off, the ROC curve of unknown-vs-known,
# whose area is :func:`~skcopula.metrics.unknown_auroc`.

scores, truth, aurocs = [], [], []
for train, test in splits:
    model = OpenSetClassifier(CopulaTemplateClassifier()).fit(X[train], y[train])
    s = unknown_score(model, X[test])
    aurocs.append(unknown_auroc(y[test], s, known_classes=model.classes_))
    scores.append(s)
    truth.append(~np.isin(y[test], model.classes_))
fpr, tpr, _ = roc_curve(np.concatenate(truth), np.concatenate(scores))
print(f"unknown-vs-known AUROC: {np.mean(aurocs):.3f} (mean over the splits)")


def label_points(ax, points, texts, side, min_gap=2.0):
    """Label the points on one side, skipping the origin (nothing rejected,
    said in the title) and a point closer than ``min_gap`` to a labelled one."""
    done = [(0.0, 0.0)]
    offset, align = ((7, -3), "left") if side == "right" else ((-7, -3), "right")
    for (x, y), text in zip(points, texts, strict=True):
        if any(np.hypot(x - u, y - v) < min_gap for u, v in done):
            continue
        done.append((x, y))
        ax.annotate(
            text,
            (x, y),
            textcoords="offset points",
            xytext=offset,
            ha=align,
            size=8,
        )


fig, axes = plt.subplots(1, 2, figsize=(9, 4.2), layout="constrained")
for ax, zoom in zip(axes, (False, True), strict=True):
    ax.plot(100 * fpr, 100 * tpr, color="0.7", label="every level of the unknown score")
    ax.plot(
        100 * stated[:, 0],
        100 * stated[:, 1],
        "o-",
        color="C0",
        label="OpenSetClassifier(reject_rate)",
    )
    ax.plot(
        100 * paper[:, 0],
        100 * paper[:, 1],
        "s--",
        color="C3",
        markerfacecolor="white",
        label="eq. 11, alpha",
    )
    ax.set_xlabel("known motions rejected (%)")
    ax.grid(alpha=0.3)
    if zoom:
        # Labels on the zoomed panel only: reject_rate (r) right of its
        # points, alpha left of them.
        label_points(ax, 100 * stated, [f"r={r:g}" for r in rates], "right")
        label_points(ax, 100 * paper, [f"α={a}" for a in alphas], "left")
        ax.set_xlim(-3, 25)
        ax.set_ylim(-2, 70)
        ax.set_title("zoom (at the origin: r=0, α=5 and 8)", size=10)
    else:
        ax.set_xlim(-2, 102)
        ax.set_ylim(-2, 102)
        ax.set_ylabel("unknown motions rejected (%)")
        ax.set_title("Three grasps never trained (synthetic data)", size=10)
        ax.legend(loc="lower right", fontsize=8)
plt.show()

# %%
# The curve is what the distances allow; a rule picks one point of it.
# ``reject_rate`` picks it by the price on known motions, which is the
# number a user can state in advance. The paper's ``alpha`` reaches points
# of the same curve, but where it lands depends on the distance (its order
# ``t``) and on the data.
