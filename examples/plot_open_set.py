"""
=========================================
Rejecting unknown motions (eq. 11, alpha)
=========================================

With ``alpha`` set, :class:`~skcopula.CopulaTemplateClassifier` does not
recognise a motion whose distance to its nearest template exceeds that
template's threshold ``sum |p_ij| / alpha`` (eq. 11), and predicts
``unknown_label_`` instead.

To see what ``alpha`` does, some classes must be unknown to the classifier.
:class:`~skcopula.model_selection.HeldOutClassSplit` holds two of the 13
grasps out of every split; the known grasps are split by the paper's
protocol. For every ``alpha`` we count the motions of known grasps that are
recognised correctly and the motions of unknown grasps that are rejected.
"""

import matplotlib.pyplot as plt
import numpy as np

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.datasets import make_hand_motions
from skcopula.model_selection import HeldOutClassSplit

X, y = make_hand_motions("grasp", n_subjects=1, random_state=0, return_X_y=True)
X = LowPassResampler(n_points=15).fit_transform(X)
cv = HeldOutClassSplit(n_splits=10, n_unknown_classes=2)
alphas = np.array([5, 10, 15, 20, 25, 30, 40, 60])


def scores(alpha):
    """Known motions recognised and unknown motions rejected, over the splits."""
    known_ok, unknown_ok = [], []
    for train, test in cv.split(X, y):
        clf = CopulaTemplateClassifier(alpha=alpha).fit(X[train], y[train])
        pred = clf.predict(X[test])
        known = np.isin(y[test], clf.classes_)
        known_ok.append(np.mean(pred[known] == y[test][known]))
        unknown_ok.append(np.mean(pred[~known] == clf.unknown_label_))
    return np.mean(known_ok), np.mean(unknown_ok)


known, unknown = np.array([scores(a) for a in alphas]).T
for a, k, u in zip(alphas, known, unknown, strict=True):
    print(f"alpha={a:3d}: known recognised {k:.0%}, unknown rejected {u:.0%}")

# %%
# A small ``alpha`` is a loose threshold: nothing is rejected, unknown grasps
# are recognised as some known grasp. A large one rejects everything. Between
# the two lies the operating point of an application.

fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
ax.plot(alphas, 100 * known, marker="o", label="known grasps recognised")
ax.plot(alphas, 100 * unknown, marker="s", label="unknown grasps rejected")
ax.axvline(10, color="grey", linestyle=":", label="the paper's alpha = 10")
ax.set_xlabel("alpha (threshold = sum |p_ij| / alpha)")
ax.set_ylabel("% of test motions")
ax.set_ylim(-2, 102)
ax.set_title("Open-set recognition, two grasps never trained (synthetic data)")
ax.grid(alpha=0.3)
ax.legend(loc="center right")
plt.show()
