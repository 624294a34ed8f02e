"""
======================================
Spotting the motions of a whole record
======================================

A glove session is one long recording: motions with rest in between, nobody
has cut it. :class:`~skcopula.MotionSpotter` finds where every motion starts
and ends and labels it, and stays silent in between. It is fitted on cut
motions (the ``X, y`` of every classifier) and, here, on windows of "nothing"
cut from a session of the training motions
(:func:`~skcopula.spotting.idle_windows`), so that its classifier,
:class:`~skcopula.CopulaRecognizer` with rejection, knows rest and the parts
of motions for what they are.

The data are the built-in synthetic grasps: six trials of every grasp train,
the other four make a session (:func:`~skcopula.datasets.make_stream`: the
motions in random order, rest made from their own first and last frames,
held and jittered).
"""

import matplotlib.pyplot as plt
import numpy as np

from skcopula import CopulaRecognizer, MotionSpotter
from skcopula.datasets import make_hand_motions, make_stream
from skcopula.metrics import spotting_report
from skcopula.spotting import idle_windows

data = make_hand_motions("grasp", n_subjects=1, n_repeats=10, random_state=0)
train = data.repeats < 6
X_train = [m for m, keep in zip(data.data, train, strict=True) if keep]
y_train = data.target[train]
rest = np.flatnonzero(~train)
rng = np.random.default_rng(0)
shown = rng.choice(rest, size=12, replace=False)
session = make_stream([data.data[i] for i in shown], data.target[shown], random_state=0)
print(f"session of {len(session.data)} frames, {len(session.events)} motions")

# %%
# Windows of "nothing" from a session made of the training motions, then the
# spotter.
practice = make_stream(X_train, y_train, random_state=1)
lengths = [len(m) for m in X_train]
idle = idle_windows(
    practice.data,
    practice.events,
    np.quantile(lengths, [0.1, 0.5, 0.9]).round().astype(int),
    len(X_train),
    random_state=0,
)
spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02))
spotter.fit(X_train, y_train, idle=idle)
found = spotter.find_events(session.data)
report = spotting_report(session.events, found, len(session.data))
print(
    f"event F1 {report['f1']:.2f} (precision {report['precision']:.2f}, recall "
    f"{report['recall']:.2f}), {report['false_alarms']} false alarm(s)"
)

# %%
# The session (three of its channels) with the true motions above and the
# events found below; a found event is green when it matches a true one
# (same label, intersection over union at least 0.5).
from skcopula.metrics import match_events  # noqa: E402

matched = set(match_events(session.events, found)[:, 1].tolist())
fig, ax = plt.subplots(figsize=(10, 4))
t = np.arange(len(session.data))
for c in (3, 7, 12):
    ax.plot(t, session.data[:, c], lw=0.8)
top, bottom = ax.get_ylim()
span = top - bottom
for row in session.events.itertuples():
    ax.axvspan(row.start, row.end, ymin=0.92, ymax=1.0, color="0.4")
    ax.text(row.start, top + 0.02 * span, str(row.label), fontsize=7, rotation=30)
for i, row in enumerate(found.itertuples()):
    colour = "tab:green" if i in matched else "tab:red"
    ax.axvspan(row.start, row.end, ymin=0.0, ymax=0.08, color=colour)
    ax.text(row.start, bottom - 0.1 * span, str(row.label), fontsize=7, rotation=30)
ax.set_xlabel("frame (100 Hz)")
ax.set_ylabel("joint angle")
ax.set_title("true motions (grey, top) and events found (bottom)", pad=48)
fig.tight_layout()
plt.show()
