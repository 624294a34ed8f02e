"""
======================================
A motion template (the paper's Fig. 3)
======================================

The template of a class is the mean of the Spearman's rho matrices of its
training motions (eq. 9): entry ``(i, j)`` says how monotonically joint ``i``
and joint ``j`` move together during the motion, from -1 (one opens while the
other closes) to +1 (they close together). Joints that do not move in a grasp
have zero dependence with every other joint.

Here we build the template of one grasp from ten synthetic trials of one
subject and draw it as a heatmap, with its threshold of eq. 11 for the
paper's ``alpha = 10`` (the paper's big-ball template has 28.46).
"""

import matplotlib.pyplot as plt
import numpy as np

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.datasets import make_hand_motions

data = make_hand_motions("grasp", n_subjects=1, random_state=0)
Xt = LowPassResampler(n_points=30).fit_transform(data.data)
clf = CopulaTemplateClassifier(alpha=10).fit(Xt, data.target)

grasp = "power_sphere"  # grasping a big ball, as in the paper
k = list(clf.classes_).index(grasp)
template = clf.templates_[k]
print(f"template of {grasp!r}: {template.shape}, threshold {clf.thresholds_[k]:.2f}")

# %%
# The heatmap. The matrix is symmetric with a unit diagonal.

fig, ax = plt.subplots(figsize=(7.5, 6.5), layout="constrained")
image = ax.imshow(template, cmap="RdBu_r", vmin=-1, vmax=1)
names = data.channel_names
ax.set_xticks(np.arange(len(names)), names, rotation=90, fontsize=7)
ax.set_yticks(np.arange(len(names)), names, fontsize=7)
ax.set_title(f"Motion template of {grasp!r} (Spearman's rho)")
fig.colorbar(image, ax=ax, shrink=0.8, label="rho")
plt.show()
