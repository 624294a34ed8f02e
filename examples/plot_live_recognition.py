"""
==================================
Live recognition of a glove stream
==================================

A robot watching a demonstration receives one glove frame at a time.
:class:`~skcopula.streaming.StreamingRecognizer` keeps the most recent
``window`` frames and, every ``hop`` frames, recognises them with a fitted
:class:`~skcopula.CopulaTemplateClassifier`. For the paper's configuration
and a hop of at most ``INCREMENTAL_MAX_HOP`` (6) frames it updates the
window's Spearman matrix incrementally as frames arrive and leave; at the
hop of 10 used here it ranks the window again, which is faster then.

Here the templates are trained on one trial of every in-hand manipulation;
the stream is five other trials of one subject played back to back. The
window is about one motion long (3 s at 100 frames per second). The
example counts how many of the decisions are right, and shows where the
wrong ones fall.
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
print(f"motion lengths: {[len(data.data[i]) for i in shown]}")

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
# How many decisions are right? A decision is judged against the motion
# being performed at its last frame. Right after a change of motion the
# window still holds mostly the previous one, so only the decisions whose
# window lies inside one motion are a fair test; the others mix two.

frames = np.array(frames)
labels = np.array(labels)
performed = truth[frames - 1]
starts = np.cumsum([0] + [len(data.data[i]) for i in shown])
motion_of = np.searchsorted(starts, frames - 1, side="right") - 1
inside = frames - live.window >= starts[motion_of]
right = labels == performed
print(f"right: {right.mean():.0%} of all {len(frames)} decisions")
print(
    f"right: {right[inside].mean():.0%} of the {inside.sum()} decisions whose "
    f"window lies inside one motion, {right[~inside].mean():.0%} of the others"
)
whole = clf.score([data.data[i] for i in shown], data.target[shown])
print(f"the same five motions recognised whole: {whole:.0%}")

# %%
# A window recognises a motion only once it holds most of it: the motions
# here are 350 to 410 frames long, so a 300-frame window lies inside one
# motion only near its end, and most decisions are made on a window that
# straddles two motions, where they are mostly wrong. That is the lag of a
# sliding window, and it lasts most of a window, not a few frames. A
# shorter window reacts sooner and sees less of each motion; finding where
# motions start, and recognising each found motion whole, avoids the mixed
# windows.

# %%
# Top: the motion being performed (grey band) and the one recognised (dots,
# filled where the window lies inside one motion). Bottom: the distance of
# the window to the template of the motion performed, and to the nearest
# other template: the decision is right where the first is below the second.

names = list(clf.classes_)
fig, (top, bottom) = plt.subplots(
    2, 1, figsize=(8, 6.5), sharex=True, layout="constrained"
)
top.plot(
    np.arange(len(truth)),
    [names.index(t) for t in truth],
    "k-",
    lw=6,
    alpha=0.25,
    label="performed",
)
codes = np.array([names.index(lab) for lab in labels])
top.plot(frames[inside], codes[inside], ".", color="C3", label="recognised")
top.plot(
    frames[~inside],
    codes[~inside],
    ".",
    color="C3",
    markerfacecolor="none",
    label="recognised, window across two motions",
)
for start in starts[1:-1]:
    top.axvline(start, color="0.5", lw=0.8, ls=":")
top.set_yticks(range(len(names)), names, fontsize=8)
top.set_ylabel("in-hand manipulation")
top.legend(loc="lower left", bbox_to_anchor=(0, 1.0), ncol=3, fontsize=7, frameon=False)
fig.suptitle("Sliding-window recognition (window 300 frames, decision every 10)")
own = np.array([names.index(p) for p in performed])
d_own = distances[np.arange(len(frames)), own]
others = distances.copy()
others[np.arange(len(frames)), own] = np.inf
bottom.plot(frames, d_own, color="k", lw=1.2, label="template of the motion performed")
bottom.plot(
    frames,
    others.min(axis=1),
    color="C3",
    lw=1,
    ls="--",
    label="nearest other template",
)
for start in starts[1:-1]:
    bottom.axvline(start, color="0.5", lw=0.8, ls=":")
bottom.set_xlabel("frame")
bottom.set_ylabel("distance (eq. 10)")
bottom.legend(fontsize=7, loc="upper right")
plt.show()
