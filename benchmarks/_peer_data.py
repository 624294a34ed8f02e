"""Data of the peer benchmarks: the generator and the real recordings.

VMG30: the 23 glove sensors (columns 2-24 of every trial file; the two
quaternions are left out). NATOPS: the UEA train and test files pooled (the
benchmark makes its own splits). The package readers are used when they are
importable, a minimal parser otherwise.
"""

from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"


def _parse_trials(folder):
    X, y = [], []
    for class_dir in sorted(p for p in folder.iterdir() if p.is_dir()):
        files = sorted(class_dir.glob("*.txt"), key=lambda p: (len(p.stem), p.stem))
        for path in files:
            rows = np.loadtxt(path, delimiter=",")
            X.append(rows[:, 2:25])
            y.append(class_dir.name)
    return X, np.asarray(y)


def _parse_ts(path):
    X, y = [], []
    in_data = False
    for line in path.read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        if not in_data:
            in_data = line.lower().startswith("@data")
            continue
        *channels, label = line.split(":")
        X.append(np.array([[float(v) for v in c.split(",")] for c in channels]).T)
        y.append(label)
    return X, np.asarray(y)


def load(name):
    """Return (X, y) of a benchmark dataset, or None when absent."""
    if name == "synthetic":
        from skcopula.datasets import make_hand_motions

        X, y = make_hand_motions("both", n_subjects=1, random_state=0, return_X_y=True)
        return list(X), np.asarray(y)
    if name == "vmg30":
        folder = DATA / "vmg30-grasp"
        if not folder.is_dir():
            return None
        try:
            from skcopula.datasets import read_trials

            X, y = read_trials(
                folder, pattern="*.txt", usecols=slice(2, 25), return_X_y=True
            )
        except ImportError:
            X, y = _parse_trials(folder)
        return list(X), np.asarray(y)
    if name == "natops":
        folder = DATA / "uea-natops"
        if not folder.is_dir():
            return None
        Xs, ys = [], []
        for part in ("TRAIN", "TEST"):
            path = folder / f"NATOPS_{part}.ts"
            try:
                from skcopula.datasets import read_ts

                X, y = read_ts(path, return_X_y=True)
            except ImportError:
                X, y = _parse_ts(path)
            Xs.extend(list(X))
            ys.extend(list(y))
        return Xs, np.asarray(ys)
    raise ValueError(name)
