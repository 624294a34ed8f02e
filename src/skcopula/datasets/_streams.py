"""Whole recordings built from motions: the motions joined by idle frames."""

from numbers import Real

import numpy as np
import pandas as pd
from sklearn.utils import Bunch, check_random_state

from .._labels import check_sequence_labels
from .._sequences import check_motions, n_channels

__all__ = ["make_stream"]


def _ramp(n):
    """Smooth 0 -> 1 over ``n`` frames (cosine), flat at both ends."""
    if n <= 1:
        return np.ones(n)
    return 0.5 - 0.5 * np.cos(np.pi * np.arange(n) / (n - 1))


def _check_pair(value, name):
    try:
        low, high = (float(v) for v in value)
    except (TypeError, ValueError):
        low = high = np.nan
    if not (np.isfinite(low) and np.isfinite(high) and 0 <= low <= high):
        raise ValueError(
            f"{name} must be a pair (low, high) with 0 <= low <= high; got {value!r}."
        )
    return low, high


def make_stream(
    X,
    y,
    *,
    X_novel=None,
    y_novel=None,
    idle=(0.5, 1.5),
    jitter=0.02,
    random_state=None,
):
    """A continuous recording with its true events, from segmented motions.

    The motions (of ``X`` and, when given, of ``X_novel``, the classes that
    never trained) are put in a random order. Before the first, between
    every two and after the last lies an idle stretch made from the
    motions' own first and last frames: the last frame of the motion before
    is held, moves smoothly (a half cosine over the middle third) to the
    first frame of the motion after, which is held in turn, so that every
    join is continuous; Gaussian jitter is added to every idle frame. The
    motions themselves are unchanged.

    Parameters
    ----------
    X : collection of motions
        Motions of the known classes (see the data contract).
    y : array-like of shape (n_motions,)
        Their labels.
    X_novel : collection of motions or None, default=None
        Motions of classes that never trained; their events have
        ``known=False``.
    y_novel : array-like or None, default=None
        Their labels (required with ``X_novel``).
    idle : (float, float), default=(0.5, 1.5)
        Length of each idle stretch, drawn uniformly between these
        multiples of the median motion length (rounded, at least one
        frame when ``high > 0``).
    jitter : float, default=0.02
        Standard deviation of the jitter of the idle frames, a fraction of
        each channel's standard deviation over all the motions' frames.
    random_state : int, RandomState instance or None, default=None
        Seeds the order, the idle lengths and the jitter.

    Returns
    -------
    stream : Bunch
        ``data``: the recording, ``(n_frames, n_channels)`` (a DataFrame
        with the motions' column names when they had them); ``events``: a
        DataFrame with ``start``, ``end`` (frame indices, end exclusive),
        ``label`` and ``known``, one row per motion in time order;
        ``order``: for every event its index in ``X`` (known) or
        ``X_novel`` (novel).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.datasets import make_stream
    >>> X = [np.full((4, 2), 1.0), np.full((6, 2), 2.0)]
    >>> s = make_stream(X, ["a", "b"], idle=(1, 1), random_state=0)
    >>> s.data.shape  # 3 idle stretches of 5 frames and 10 motion frames
    (25, 2)
    >>> s.events[["start", "end"]].to_numpy().tolist()
    [[5, 11], [16, 20]]
    """
    motions, columns = check_motions(X)
    labels = check_sequence_labels(y, len(motions))
    items = [
        (np.asarray(m, dtype=np.float64), lab, True, i)
        for i, (m, lab) in enumerate(zip(motions, labels, strict=True))
    ]
    if X_novel is not None:
        if y_novel is None:
            raise ValueError("y_novel is required with X_novel (their labels).")
        novel = check_motions(X_novel, name="X_novel")[0]
        if n_channels(novel) != n_channels(motions):
            raise ValueError(
                f"X_novel has {n_channels(novel)} channels, X has "
                f"{n_channels(motions)}."
            )
        novel_labels = check_sequence_labels(y_novel, len(novel), name="y_novel")
        clash = set(novel_labels.tolist()) & set(labels.tolist())
        if clash:
            raise ValueError(
                f"y_novel shares labels with y: {sorted(map(str, clash))}; novel "
                "motions must be of classes that never trained."
            )
        items += [
            (np.asarray(m, dtype=np.float64), lab, False, i)
            for i, (m, lab) in enumerate(zip(novel, novel_labels, strict=True))
        ]
    elif y_novel is not None:
        raise ValueError("y_novel was given without X_novel.")
    low, high = _check_pair(idle, "idle")
    if not isinstance(jitter, Real) or isinstance(jitter, bool) or not jitter >= 0:
        raise ValueError(f"jitter must be a number >= 0; got {jitter!r}.")
    rng = check_random_state(random_state)

    frames = np.concatenate([m for m, *_ in items])
    scale = frames.std(axis=0) * jitter
    median = float(np.median([len(m) for m, *_ in items]))
    order = rng.permutation(len(items))

    def stretch(before, after):
        n = int(round(rng.uniform(low, high) * median))
        if high > 0:
            n = max(n, 1)
        third = n // 3
        w = np.zeros(n)
        w[third : n - third] = _ramp(n - 2 * third)
        w[n - third :] = 1.0
        held = before + w[:, None] * (after - before)
        return held + rng.normal(size=held.shape) * scale

    parts, rows, index = [], [], []
    position = 0
    previous = items[order[0]][0][0]
    for k in order:
        motion, label, known, i = items[k]
        gap = stretch(previous, motion[0])
        parts.extend([gap, motion])
        start = position + len(gap)
        rows.append((start, start + len(motion), label, known))
        index.append(i)
        position = start + len(motion)
        previous = motion[-1]
    parts.append(stretch(previous, previous))
    data = np.concatenate(parts)
    events = pd.DataFrame(rows, columns=["start", "end", "label", "known"])
    events = events.astype({"start": np.int64, "end": np.int64, "known": bool})
    if columns is not None:
        data = pd.DataFrame(data, columns=list(columns))
    return Bunch(data=data, events=events, order=np.asarray(index))
