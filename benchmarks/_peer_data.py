"""Data loading for the peer benchmarks (real recordings and the generator)."""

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

        out = make_hand_motions(random_state=0)
        X, y = out[0], out[1]
        return list(X), np.asarray(y)
    if name == "vmg30":
        folder = DATA / "vmg30-grasp"
        if not folder.is_dir():
            return None
        try:
            from skcopula.datasets import read_trials

            X, y = read_trials(folder)[:2]
        except (ImportError, TypeError, ValueError):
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

                X, y = read_ts(path)[:2]
            except (ImportError, TypeError, ValueError):
                X, y = _parse_ts(path)
            Xs.extend(list(X))
            ys.extend(list(y))
        return Xs, np.asarray(ys)
    raise ValueError(name)
