"""
==================================
Live recognition of a glove stream
==================================

A robot watching a demonstration receives one glove frame at a time.
:class:`~skcopula.streaming.StreamingRecognizer` keeps the most recent
``window`` frames and, every ``hop`` frames, recognises them with a fitted
:class:`~skcopula.CopulaTemplateClassifier`. For the paper's configuration
it updates the window's Spearman matrix incrementally as frames arrive and
leave, instead of ranking the whole window again.

Here the templates are trained on one trial of every in-hand manipulation;
the stream is five other trials of one subject played back to back. The
window is about one motion long (3 s at 100 frames per second).
"""

import matplotlib.pyplot as plt
import numpy as np

from skcopula import CopulaTemplateClassifier
from skcopula.datasets import make_hand_motions
from skcopula.streaming import StreamingRecognizer

data = make_hand_motions("in_hand", n_subjects=1, n_repeats=2, random_state=0)
first = data.repeats == 0
X_train = [m for m, keep in zip(data.data, first, strict=True) if keep]
clf = CopulaTemplateClassifier().fit(X_train, data.target[first])

# The stream: five trials of the second repeat, one after the other.
rng = np.random.default_rng(0)
shown = rng.choice(np.flatnonzero(~first), size=5, replace=False)
stream = np.concatenate([data.data[i] for i in shown])
truth = np.concatenate([[data.target[i]] * len(data.data[i]) for i in shown])
print(f"stream of {len(stream)} frames: {[str(data.target[i]) for i in shown]}")

# %%
# Feed the stream ``hop`` frames at a time, as a glove driver would, and keep
# every decision and its distances to the templates.

live = StreamingRecognizer(clf, window=300, hop=10)
frames, labels, distances = [], [], []
for start in range(0, len(stream), live.hop):
    label = live.update(stream[start : start + live.hop])
    if label is not None:
        frames.append(live.n_seen_)
        labels.append(label)
        distances.append(live.distances_)
distances = np.array(distances)
print(f"{len(labels)} decisions ({live.mode_} mode)")

# %%
# Top: the motion being performed and the one recognised. Bottom: the
# distance of the window to each template; the nearest one is recognised.
# Right after a change of motion the window still holds mostly the previous
# one, so recognition lags by up to one window.

names = list(clf.classes_)
fig, (top, bottom) = plt.subplots(
    2, 1, figsize=(8, 7), sharex=True, layout="constrained"
)
top.plot(
    np.arange(len(truth)),
    [names.index(t) for t in truth],
    "k-",
    lw=6,
    alpha=0.25,
    label="performed",
)
top.plot(
    frames, [names.index(lab) for lab in labels], ".", color="C3", label="recognised"
)
top.set_yticks(range(len(names)), names, fontsize=8)
top.legend(loc="upper left", fontsize=8)
top.set_title("Sliding-window recognition (window 300 frames, decision every 10)")
for k, name in enumerate(names):
    bottom.plot(frames, distances[:, k], lw=1, label=name)
bottom.set_xlabel("frame")
bottom.set_ylabel("distance to template (eq. 10)")
bottom.legend(ncol=2, fontsize=7, loc="upper right")
plt.show()
