"""Data of the peer benchmarks: the generator and the real recordings.

The development panel is eight public sets in ``../shared/data`` (see its
README): the VMG30 glove (the 23 glove sensors, columns 2-24 of every trial
file; the two quaternions are left out), and the UEA sets NATOPS, Libras,
Epilepsy, RacketSports, UWaveGestureLibrary, BasicMotions and PenDigits
(train and test files pooled, train first: the benchmark makes its own
splits; :func:`default_split` gives the files' own train/test split). ``synthetic`` is the
built-in generator with one subject (23 classes x 10 trials);
``synthetic-subjects`` has four subjects and their ``groups``, for the
leave-one-subject-out protocol. The package readers are used when they are
importable, a minimal parser otherwise.
"""

from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"

#: Benchmark name -> UEA problem name, for the UEA sets of the panel.
UEA = {
    "natops": "NATOPS",
    "libras": "Libras",
    "epilepsy": "Epilepsy",
    "racketsports": "RacketSports",
    "uwave": "UWaveGestureLibrary",
    "basicmotions": "BasicMotions",
    "pendigits": "PenDigits",
}
#: The eight sets of the development panel, in the order of the tables.
PANEL = ("vmg30", *UEA)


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


def _read_uea(problem, parts=("TRAIN", "TEST")):
    folder = DATA / f"uea-{problem.lower()}"
    if not folder.is_dir():
        return None
    Xs, ys = [], []
    for part in parts:
        path = folder / f"{problem}_{part}.ts"
        try:
            from skcopula.datasets import read_ts

            X, y = read_ts(path, return_X_y=True)
        except ImportError:
            X, y = _parse_ts(path)
        Xs.extend(np.asarray(m, dtype=np.float64) for m in X)
        ys.extend(list(y))
    return Xs, np.asarray(ys)


def default_split(name, n_motions):
    """``(train, test)`` indices of a UEA set's own files into :func:`load`'s.

    ``load`` pools the ``TRAIN`` file's motions first, then the ``TEST``
    file's (``n_motions`` in all), so the archive's default split is the
    first ``n_train`` motions against the rest. None for a set without such
    files (VMG30, the generated data) or when the set is absent.
    """
    if name not in UEA:
        return None
    train = _read_uea(UEA[name], parts=("TRAIN",))
    if train is None:
        return None
    n_train = len(train[1])
    return np.arange(n_train), np.arange(n_train, n_motions)


def load(name):
    """Return ``(X, y)`` of a benchmark dataset, or None when it is absent.

    ``synthetic-subjects`` returns ``(X, y, groups)``.
    """
    if name in ("synthetic", "synthetic-subjects"):
        from skcopula.datasets import make_hand_motions

        subjects = 1 if name == "synthetic" else 4
        data = make_hand_motions("both", n_subjects=subjects, random_state=0)
        X, y = list(data.data), np.asarray(data.target)
        if name == "synthetic":
            return X, y
        return X, y, np.asarray(data.groups)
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
        return [np.asarray(m, dtype=np.float64) for m in X], np.asarray(y)
    if name in UEA:
        return _read_uea(UEA[name])
    raise ValueError(
        f"unknown dataset {name!r}; known: synthetic, synthetic-subjects, "
        f"{', '.join(PANEL)}."
    )
