"""Event metrics of whole recordings: spotted events against the true events.

Events are tables (DataFrames, or anything with ``start``, ``end`` and
``label`` columns) with one row per event: ``start`` and ``end`` are frame
indices, ``end`` exclusive. A true event may have a boolean ``known``
column: False marks a motion of a class that never trained, which no found
event can match (its right answer is silence).

Matching (:func:`match_events`): a found event and a true event match when
their labels agree and their intersection over union (of frame ranges) is
at least ``iou``; each event matches at most once, pairs taken by
decreasing intersection over union. Then

* precision = matches / found events, recall = matches / known true
  events, F1 their harmonic mean (:func:`event_scores`);
* a *false alarm* is a found event that matches nothing and lies for at
  least half of its frames on idle frames (frames of no true event);
  :func:`false_alarms_per_minute` counts them per minute of idle frames;
* a never-trained motion is *detected* when a found event (of any label)
  overlaps it by at least ``iou``; :func:`novel_detection_rate` is the
  fraction detected (lower is better);
* the delay of a match is the frame at which the event was emitted (the
  ``emitted`` column of the spotter's events, else its ``end``) minus the
  true end; :func:`mean_delay` is their mean in frames;
* :func:`frame_accuracy` compares the label of every frame (an event's
  label inside it, the unknown label elsewhere and on never-trained
  motions).

The scorers (:func:`event_f1_scorer` ...) are ``scorer(spotter,
recordings, true_events)`` callables, as scikit-learn's, summing the counts
over the recordings.
"""

from numbers import Real

import numpy as np

__all__ = [
    "event_f1_scorer",
    "event_scores",
    "events_to_frames",
    "false_alarms_per_minute",
    "frame_accuracy",
    "match_events",
    "mean_delay",
    "novel_detection_rate",
    "spotting_report",
]


def events_to_frames(events, n_frames, unknown_label):
    """Label of every frame of a recording from its events.

    Frames inside an event get its label, every other frame
    ``unknown_label``; where events overlap, the event of the larger
    ``score`` wins (the later one without scores).

    Parameters
    ----------
    events : DataFrame
        Columns ``start``, ``end`` (frame indices, end exclusive),
        ``label`` and optionally ``score``.
    n_frames : int
        Length of the recording.
    unknown_label : object
        Label of the frames outside every event.

    Returns
    -------
    labels : ndarray of shape (n_frames,)

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import events_to_frames
    >>> ev = pd.DataFrame({"start": [1, 4], "end": [3, 5], "label": ["a", "b"]})
    >>> events_to_frames(ev, 6, "-").tolist()
    ['-', 'a', 'a', '-', 'b', '-']
    """
    labels = np.asarray(events["label"]) if len(events) else np.array([])
    dtype = np.result_type(labels.dtype, np.asarray([unknown_label]).dtype)
    if dtype.kind in "US":
        dtype = object
    out = np.full(int(n_frames), unknown_label, dtype=dtype)
    if not len(events):
        return out
    order = (
        np.argsort(np.asarray(events["score"], dtype=np.float64), kind="stable")
        if "score" in events
        else np.arange(len(events))
    )
    starts = np.asarray(events["start"], dtype=np.intp)
    ends = np.asarray(events["end"], dtype=np.intp)
    for i in order:  # the best last, so that it wins overlaps
        out[max(starts[i], 0) : max(ends[i], 0)] = labels[i]
    return out


def _columns(events, name):
    """``start``, ``end`` (int arrays) and ``label`` (array) of an events table."""
    try:
        start = np.asarray(events["start"])
        end = np.asarray(events["end"])
        label = np.asarray(events["label"])
    except (KeyError, TypeError, IndexError):
        raise ValueError(
            f"{name} must be a table with columns start, end and label; got "
            f"{type(events).__name__}."
        ) from None
    if start.size and (
        start.dtype.kind not in "iu"
        and not np.all(np.mod(start.astype(float), 1) == 0)
        or end.dtype.kind not in "iu"
        and not np.all(np.mod(end.astype(float), 1) == 0)
    ):
        raise ValueError(f"{name}: start and end must be integer frame indices.")
    start, end = start.astype(np.int64), end.astype(np.int64)
    if np.any(end <= start):
        i = int(np.flatnonzero(end <= start)[0])
        raise ValueError(
            f"{name}: row {i} has end={end[i]} <= start={start[i]}; end is exclusive "
            "and must exceed start."
        )
    return start, end, label


def _known(events):
    if "known" in getattr(events, "columns", ()) or (
        isinstance(events, dict) and "known" in events
    ):
        return np.asarray(events["known"], dtype=bool)
    return np.ones(len(np.asarray(events["start"])), dtype=bool)


def _intersection(s1, e1, s2, e2):
    """Frames shared by every pair of frame ranges, (n1, n2)."""
    inter = np.minimum(e1[:, None], e2[None, :]) - np.maximum(s1[:, None], s2[None, :])
    return np.maximum(inter, 0)


def _iou(s1, e1, s2, e2, inter=None):
    """Intersection over union of every pair of frame ranges, (n1, n2).

    ``inter`` is their :func:`_intersection` when the caller has it already.
    """
    if inter is None:
        inter = _intersection(s1, e1, s2, e2)
    union = (e1 - s1)[:, None] + (e2 - s2)[None, :] - inter
    return inter / union


def _check_iou(iou):
    if not isinstance(iou, Real) or isinstance(iou, bool) or not 0 < iou <= 1:
        raise ValueError(f"iou must be a number in (0, 1]; got {iou!r}.")


def match_events(true_events, found_events, *, iou=0.5):
    """Pairs of matching true and found events.

    Parameters
    ----------
    true_events, found_events : DataFrame
        Events tables (columns ``start``, ``end``, ``label``; the true ones
        optionally ``known``).
    iou : float in (0, 1], default=0.5
        Least intersection over union of a match.

    Returns
    -------
    pairs : ndarray of shape (n_matches, 2)
        Row positions ``(true, found)`` of the matches.

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import match_events
    >>> true = pd.DataFrame({"start": [0, 100], "end": [50, 150], "label": ["a", "b"]})
    >>> found = pd.DataFrame({"start": [10, 100], "end": [50, 130], "label": ["a", "a"]})
    >>> match_events(true, found).tolist()  # IoU 0.8; the second label differs
    [[0, 0]]
    """
    _check_iou(iou)
    ts, te, tl = _columns(true_events, "true_events")
    fs, fe, fl = _columns(found_events, "found_events")
    if ts.size == 0 or fs.size == 0:
        return np.empty((0, 2), dtype=np.intp)
    overlap = _iou(ts, te, fs, fe)
    ok = (overlap >= iou) & (tl[:, None] == fl[None, :]) & _known(true_events)[:, None]
    rows, cols = np.nonzero(ok)
    order = np.argsort(-overlap[rows, cols], kind="stable")
    used_t, used_f, pairs = set(), set(), []
    for k in order:
        t, f = int(rows[k]), int(cols[k])
        if t not in used_t and f not in used_f:
            used_t.add(t)
            used_f.add(f)
            pairs.append((t, f))
    return np.array(sorted(pairs), dtype=np.intp).reshape(-1, 2)


def _counts(true_events, found_events, iou):
    n_match = len(match_events(true_events, found_events, iou=iou))
    return (
        n_match,
        len(np.asarray(found_events["start"])),
        int(_known(true_events).sum()),
    )


def _prf(n_match, n_found, n_true):
    precision = n_match / n_found if n_found else 1.0
    recall = n_match / n_true if n_true else 1.0
    total = precision + recall
    f1 = 2 * precision * recall / total if total else 0.0
    return precision, recall, f1


def event_scores(true_events, found_events, *, iou=0.5):
    """Event precision, recall and F1.

    Precision is the fraction of found events that match a true one; recall
    the fraction of the known true events matched (a never-trained motion is
    not in it, and a found event on it is a false positive). With no found
    event precision is 1, with no known true event recall is 1.

    Parameters
    ----------
    true_events, found_events : DataFrame
        Events tables.
    iou : float in (0, 1], default=0.5
        Least intersection over union of a match.

    Returns
    -------
    precision, recall, f1 : float

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import event_scores
    >>> true = pd.DataFrame({"start": [0, 100], "end": [50, 150], "label": ["a", "b"]})
    >>> found = pd.DataFrame({"start": [10, 300], "end": [50, 330], "label": ["a", "b"]})
    >>> event_scores(true, found)
    (0.5, 0.5, 0.5)
    """
    return _prf(*_counts(true_events, found_events, iou))


def _idle_mask(true_events, n_frames):
    ts, te, _ = _columns(true_events, "true_events")
    busy = np.zeros(int(n_frames), dtype=bool)
    for s, e in zip(ts, te, strict=True):
        busy[s:e] = True
    return ~busy


def _false_alarms(true_events, found_events, n_frames, iou):
    idle = _idle_mask(true_events, n_frames)
    fs, fe, _ = _columns(found_events, "found_events")
    matched = set(match_events(true_events, found_events, iou=iou)[:, 1].tolist())
    cum = np.concatenate([[0], np.cumsum(idle)])
    count = 0
    for i, (s, e) in enumerate(zip(fs, fe, strict=True)):
        s, e = max(int(s), 0), min(int(e), int(n_frames))
        on_idle = cum[e] - cum[s] if e > s else 0
        if i not in matched and 2 * on_idle >= int(fe[i] - fs[i]):
            count += 1
    return count, int(idle.sum())


def false_alarms_per_minute(
    true_events, found_events, n_frames, *, frame_rate=100.0, iou=0.5
):
    """False alarms per minute of idle frames.

    A false alarm is a found event that matches no true event and lies for
    at least half of its frames on idle frames (frames of no true event).

    Parameters
    ----------
    true_events, found_events : DataFrame
        Events tables.
    n_frames : int
        Length of the recording.
    frame_rate : float, default=100.0
        Frames per second (Hz).
    iou : float in (0, 1], default=0.5
        Least intersection over union of a match.

    Returns
    -------
    rate : float
        False alarms per minute of idle frames (NaN without idle frames).

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import false_alarms_per_minute
    >>> true = pd.DataFrame({"start": [0], "end": [6000], "label": ["a"]})
    >>> found = pd.DataFrame({"start": [7000], "end": [7100], "label": ["a"]})
    >>> false_alarms_per_minute(true, found, 12000)  # 1 alarm in 1 idle minute
    1.0
    """
    _check_iou(iou)
    if not isinstance(frame_rate, Real) or not frame_rate > 0:
        raise ValueError(f"frame_rate must be a positive number; got {frame_rate!r}.")
    count, idle = _false_alarms(true_events, found_events, n_frames, iou)
    return count / (idle / frame_rate / 60.0) if idle else float("nan")


def novel_detection_rate(true_events, found_events, *, iou=0.5):
    """Fraction of the never-trained motions on which an event was found.

    A true event with ``known=False`` is detected when a found event of any
    label overlaps it with an intersection over union of at least ``iou``.

    Parameters
    ----------
    true_events, found_events : DataFrame
        Events tables; the true ones with a ``known`` column.
    iou : float in (0, 1], default=0.5

    Returns
    -------
    rate : float
        NaN when there is no never-trained motion.

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import novel_detection_rate
    >>> true = pd.DataFrame({"start": [0, 100], "end": [50, 150],
    ...                      "label": ["a", "z"], "known": [True, False]})
    >>> found = pd.DataFrame({"start": [100], "end": [140], "label": ["a"]})
    >>> novel_detection_rate(true, found)
    1.0
    """
    _check_iou(iou)
    ts, te, _ = _columns(true_events, "true_events")
    fs, fe, _ = _columns(found_events, "found_events")
    novel = ~_known(true_events)
    if not novel.any():
        return float("nan")
    if fs.size == 0:
        return 0.0
    hit = (_iou(ts[novel], te[novel], fs, fe) >= iou).any(axis=1)
    return float(hit.mean())


def mean_delay(true_events, found_events, *, iou=0.5):
    """Mean frames from a motion's end to the emission of its event.

    The emission frame is the ``emitted`` column of the found events when
    there is one (the spotter's), else their ``end``; over the matches.

    Parameters
    ----------
    true_events, found_events : DataFrame
    iou : float in (0, 1], default=0.5

    Returns
    -------
    delay : float
        In frames (divide by the frame rate for seconds); NaN without a
        match.

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import mean_delay
    >>> true = pd.DataFrame({"start": [0, 100], "end": [50, 150], "label": ["a", "b"]})
    >>> found = pd.DataFrame({"start": [0, 100], "end": [50, 150], "label": ["a", "b"],
    ...                       "emitted": [60, 180]})
    >>> mean_delay(true, found)
    20.0
    """
    pairs = match_events(true_events, found_events, iou=iou)
    if not len(pairs):
        return float("nan")
    te = np.asarray(true_events["end"], dtype=np.float64)
    column = "emitted" if "emitted" in getattr(found_events, "columns", ()) else "end"
    emitted = np.asarray(found_events[column], dtype=np.float64)
    return float(np.mean(emitted[pairs[:, 1]] - te[pairs[:, 0]]))


def frame_accuracy(true_events, found_events, n_frames, *, unknown_label=None):
    """Fraction of frames whose label is right.

    A frame's true label is that of its known true event, ``unknown_label``
    elsewhere (never-trained motions included); its found label that of
    the found event covering it (the one of larger ``score`` where found
    events overlap), ``unknown_label`` elsewhere.

    Parameters
    ----------
    true_events, found_events : DataFrame
    n_frames : int
        Length of the recording.
    unknown_label : object, default=None
        The label of frames outside events.

    Returns
    -------
    accuracy : float

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import frame_accuracy
    >>> true = pd.DataFrame({"start": [2], "end": [6], "label": ["a"]})
    >>> found = pd.DataFrame({"start": [3], "end": [8], "label": ["a"]})
    >>> frame_accuracy(true, found, 10)  # frames 2, 6 and 7 are wrong
    0.7
    """
    ts, te, tl = _columns(true_events, "true_events")
    _columns(found_events, "found_events")
    known = _known(true_events)
    truth = np.full(int(n_frames), unknown_label, dtype=object)
    for s, e, lab, k in zip(ts, te, tl, known, strict=True):
        if k:
            truth[s:e] = lab
    found = events_to_frames(found_events, n_frames, unknown_label).astype(object)
    return float(np.mean(truth == found)) if n_frames else float("nan")


def spotting_report(true_events, found_events, n_frames, *, frame_rate=100.0, iou=0.5):
    """Every event score of one recording, as a dict.

    Keys: ``precision``, ``recall``, ``f1``, ``false_alarms`` (count),
    ``idle_minutes``, ``false_alarms_per_minute``, ``novel_detection_rate``,
    ``mean_delay`` (frames), ``frame_accuracy``, and the counts
    ``n_matches``, ``n_found``, ``n_true`` (known true events) so that
    recordings can be pooled.

    Parameters
    ----------
    true_events, found_events : DataFrame
        Events tables.
    n_frames : int
        Length of the recording.
    frame_rate : float, default=100.0
        Frames per second (Hz).
    iou : float in (0, 1], default=0.5
        Least intersection over union of a match.

    Returns
    -------
    report : dict

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import spotting_report
    >>> true = pd.DataFrame({"start": [0], "end": [50], "label": ["a"]})
    >>> spotting_report(true, true, 100)["f1"]
    1.0
    """
    n_match, n_found, n_true = _counts(true_events, found_events, iou)
    precision, recall, f1 = _prf(n_match, n_found, n_true)
    alarms, idle = _false_alarms(true_events, found_events, n_frames, iou)
    minutes = idle / frame_rate / 60.0
    return {
        "precision": precision,
        "recall": recall,
        "f1": f1,
        "n_matches": n_match,
        "n_found": n_found,
        "n_true": n_true,
        "false_alarms": alarms,
        "idle_minutes": minutes,
        "false_alarms_per_minute": alarms / minutes if idle else float("nan"),
        "novel_detection_rate": novel_detection_rate(
            true_events, found_events, iou=iou
        ),
        "mean_delay": mean_delay(true_events, found_events, iou=iou),
        "frame_accuracy": frame_accuracy(true_events, found_events, n_frames),
    }


def event_f1_scorer(spotter, recordings, true_events):
    """Event F1 at IoU 0.5 of a fitted spotter, pooled over recordings.

    A ``scorer(estimator, X, y)`` callable: ``recordings`` is a list of
    recordings, ``true_events`` the list of their events tables; the
    matches, found and true events are summed before the F1 is taken.

    Parameters
    ----------
    spotter : MotionSpotter
        A fitted spotter (anything with ``find_events``).
    recordings : list of array-like
        The recordings.
    true_events : list of DataFrame
        Their true events, in the same order.

    Returns
    -------
    f1 : float

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.metrics import event_f1_scorer
    >>> class Fixed:  # a stand-in spotter that finds the true events
    ...     def find_events(self, recording):
    ...         return pd.DataFrame({"start": [0], "end": [9], "label": ["a"]})
    >>> truth = pd.DataFrame({"start": [0], "end": [10], "label": ["a"]})
    >>> event_f1_scorer(Fixed(), [None], [truth])
    1.0
    """
    if len(recordings) != len(true_events):
        raise ValueError(
            f"got {len(recordings)} recordings and {len(true_events)} events tables."
        )
    totals = np.zeros(3, dtype=np.int64)
    for recording, truth in zip(recordings, true_events, strict=True):
        totals += _counts(truth, spotter.find_events(recording), 0.5)
    return _prf(*totals.tolist())[2]
