"""
==========================================
Your own recordings: read, test, save, use
==========================================

The journey from a folder of glove recordings to a saved recogniser and
back, with the package's public functions: write (here: simulate) a folder
of CSV files, read it with :func:`~skcopula.datasets.read_trials`, test
:class:`~skcopula.CopulaRecognizer` on subjects it has not seen, train it on
everything, save it, load it in another session and recognise new files.

Each step is also a command of ``skcopula``, given with the step; the
:ref:`getting-started page <own-recordings>` runs the commands.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from sklearn.model_selection import LeaveOneGroupOut, cross_val_score

from skcopula import CopulaRecognizer
from skcopula.datasets import make_hand_motions, read_recordings, read_trials
from skcopula.persistence import load_model, save_model

# %%
# A folder of recordings
# ----------------------
#
# One CSV file per trial, in ``<subject>/<class>/`` folders, with a header
# row naming the sensors and a first column ``time`` in seconds: the layout
# most glove software exports. Here the trials are four grasps of three
# subjects of the built-in synthetic data (100 frames per second).

root = Path(tempfile.mkdtemp()) / "my_recordings"
data = make_hand_motions("grasp", n_subjects=3, n_repeats=5, random_state=0)
grasps = ["large_diameter", "lateral_pinch", "power_sphere", "tripod"]
for i, (motion, grasp) in enumerate(zip(data.data, data.target, strict=True)):
    if grasp not in grasps:
        continue
    folder = root / f"subject{data.groups[i]}" / grasp
    folder.mkdir(parents=True, exist_ok=True)
    frame = pd.DataFrame(motion, columns=data.channel_names)
    frame.insert(0, "time", np.arange(len(motion)) / data.frame_rate)
    frame.to_csv(folder / f"trial{data.repeats[i]:02d}.csv", index=False)

# %%
# Read it
# -------
#
# :func:`~skcopula.datasets.read_trials` detects the layout (subjects, then
# classes), reads the header and takes the time column out of the channels;
# the subjects become ``groups``.

recordings = read_trials(root, time_column="time")
print(f"{len(recordings.data)} motions, layout {recordings.layout!r}")
print(f"{recordings.data[0].shape[1]} channels, {recordings.sampling_rate:.0f} Hz")

# %%
# Test on subjects never seen
# ---------------------------
#
# Leaving one subject out trains on two people and tests on the third
# (``skcopula benchmark --dataset my_recordings --time-column time
# --protocol loso`` runs the same protocol for several methods at once).

model = CopulaRecognizer()
scores = cross_val_score(
    model,
    recordings.data,
    recordings.target,
    groups=recordings.groups,
    cv=LeaveOneGroupOut(),
)
subjects = np.unique(recordings.groups)
print(pd.Series(scores, index=subjects, name="recognition rate"))

fig, ax = plt.subplots(figsize=(4, 2.4), layout="constrained")
ax.bar(subjects, 100 * scores, color="0.4")
ax.set_ylim(0, 100)
ax.set_ylabel("recognition rate (%)")
ax.set_title("CopulaRecognizer, trained on the other subjects")
plt.show()

# %%
# Train, save, load
# -----------------
#
# Train on every recording and save the model with the options the files
# were read with (``skcopula fit --dataset my_recordings --time-column time
# --model grasps.skops``). The file is in skops' safe format: loading it
# builds only known types.

model.fit(recordings.data, recordings.target)
options = {"time_column": "time"}
path = save_model(model, root.parent / "grasps.skops", reading_options=options)

# %%
# In another session (``skcopula predict --model grasps.skops new.csv``),
# the model and its reading options come back together, and new files are
# read the same way, matched to the model's channels by name.

loaded, options = load_model(path, return_options=True)
new = read_recordings(sorted((root / "subject2" / "tripod").glob("*.csv")), **options)
labels = loaded.predict(new.data)
print(pd.DataFrame({"file": [Path(f).name for f in new.filenames], "label": labels}))
