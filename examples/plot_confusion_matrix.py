"""
==========================================
Which grasps are confused, across subjects
==========================================

The paper's Section IV.C tests the method on subjects who perform the same
grasps in their own way. Here every motion is predicted by a pipeline trained
on the *other* subjects (:class:`~sklearn.model_selection.LeaveOneGroupOut`
with the subject of every trial as ``groups``), and the predictions are
summarised as a confusion matrix.
"""

import matplotlib.pyplot as plt
import numpy as np
from sklearn.metrics import ConfusionMatrixDisplay
from sklearn.model_selection import LeaveOneGroupOut, cross_val_predict
from sklearn.pipeline import make_pipeline

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.datasets import make_hand_motions
from skcopula.metrics import recognition_rate

data = make_hand_motions("grasp", n_subjects=4, n_repeats=3, random_state=0)
pipe = make_pipeline(LowPassResampler(n_points=15), CopulaTemplateClassifier())
y_pred = cross_val_predict(
    pipe, data.data, data.target, groups=data.groups, cv=LeaveOneGroupOut()
)
print(
    f"recognition rate on unseen subjects: {recognition_rate(data.target, y_pred):.1%}"
)

# %%
# Rows are the true grasps, columns the recognised ones, normalised per row.
# The grasps are in the order of the classifier's ``classes_`` (sorted
# names), the order of every confusion matrix of the documentation, the
# benchmark's (``skcopula benchmark --out DIR``) included.

fig, ax = plt.subplots(figsize=(8, 7), layout="constrained")
ConfusionMatrixDisplay.from_predictions(
    data.target,
    y_pred,
    labels=np.unique(data.target),
    normalize="true",
    xticks_rotation="vertical",
    values_format=".1f",
    cmap="Blues",
    colorbar=False,
    ax=ax,
)
ax.set_title("Leave-one-subject-out, synthetic grasps")
plt.show()
