"""Spotting motions in a whole recording: where each starts and ends, and its label.

:class:`MotionSpotter` is fitted on segmented motions (one motion per
example, the ``X, y`` of every classifier of motions) and finds the motions
of a long recording ``(n_frames, n_channels)`` that nobody has cut. Its
method is a multi-scale window search:

1. *Candidates.* Windows of a few lengths, the ``scales`` quantiles of the
   training lengths, start every ``stride`` of their own length. The
   classifier recognises every window with rejection: a window is a
   candidate when the classifier does not reject it, its label is a trained
   class (not the idle class, when examples of "nothing" were given), and
   its length suits that class (the duration prior: within
   ``duration_tolerance`` of the shortest and longest training motions of
   the class), and it moves as much as that class's motions do (the
   activity gate, ``activity_rate``: idle time is little motion). Its score
   is the margin to rejection, ``unknown_cut_ - unknown_score`` (the cut is
   1 unless the classifier trains on shifted copies of the motions,
   ``train_shift``), and with an idle class
   at most its margin to the idle class (``idle_margin``: the idle class's
   unknown score minus its own; a window without a positive margin to the
   idle class is no candidate), or the largest class probability when the
   classifier cannot reject.
2. *Non-maximum suppression.* Candidates are taken best first; a candidate
   that overlaps one already taken by more than ``max_overlap`` of the
   shorter of the two is dropped (whatever its label). "Best" is the score
   plus ``agreement`` times the scores of the other candidates of the same
   label that would match the same motion (intersection over union at
   least 1/2, any scale): a label that holds over neighbouring windows
   beats one window of another label a hop away.
3. *Commitment.* A candidate taken in step 2 becomes an event ``delay``
   frames after its end (the median training length by default): later
   windows can no longer replace it. This makes the spotter causal, so
   that :meth:`MotionSpotter.update` (online, frames in any chunks) and
   :meth:`MotionSpotter.find_events` (a whole recording) give the same
   events.

The window scores are computed in batches: every window of one scale that
the new frames complete is one view into the buffer
(:func:`numpy.lib.stride_tricks.sliding_window_view`), scored by one call
of the classifier.
"""

import warnings
from numbers import Integral, Real

import numpy as np
import pandas as pd
from numpy.lib.stride_tricks import sliding_window_view
from sklearn.base import BaseEstimator, clone
from sklearn.model_selection import StratifiedKFold
from sklearn.utils import check_random_state
from sklearn.utils.validation import check_is_fitted

from ._labels import check_sequence_labels
from ._pipelines import final_estimator
from ._sequences import check_motions, motion_lengths, validate_motions
from ._unknown import resolve_unknown_label
from .datasets import make_stream
from .metrics import events_to_frames
from .metrics._events import _intersection, _iou
from .recognizer import CopulaRecognizer
from .rejection import OpenSetClassifier

__all__ = ["EVENT_COLUMNS", "MotionSpotter", "hard_idle_windows", "idle_windows"]

#: Columns of an events table, in order.
EVENT_COLUMNS = ("start", "end", "label", "score")

#: Candidates agree when they would match the same motion (the IoU of the
#: event scores' default).
_AGREE_IOU = 0.5


def idle_windows(
    recording,
    events,
    lengths,
    n_windows,
    *,
    max_iou=0.25,
    max_coverage=1.0,
    random_state=None,
):
    """Windows of a recording that are no motion, to train the idle class.

    Windows of the given lengths at random starts whose intersection over
    union with every event is below ``max_iou``: idle time, and the parts
    of motions with the rest around them (which a window that is partly on
    a motion shows). Fed to :meth:`MotionSpotter.fit` as ``idle``, they
    teach the classifier what is not a motion.

    Parameters
    ----------
    recording : array-like of shape (n_frames, n_channels)
        An annotated recording (a training session, or a stream of the
        training motions from :func:`skcopula.datasets.make_stream`).
    events : DataFrame
        Its events (``start``, ``end``).
    lengths : sequence of int
        Window lengths, drawn uniformly.
    n_windows : int
        Number of windows wanted (fewer when the draws run out: at most 20
        tries a window).
    max_iou : float, default=0.25
        Largest intersection over union of a window with an event.
    max_coverage : float, default=1.0
        Largest fraction of a window's frames on events (all of them
        together): a window between two close events can have a small
        intersection over union with each and still be mostly motion.
    random_state : int, RandomState instance or None, default=None

    Returns
    -------
    windows : list of ndarray
        Each ``(length, n_channels)``.

    Examples
    --------
    >>> import numpy as np
    >>> import pandas as pd
    >>> from skcopula.spotting import idle_windows
    >>> rec = np.arange(200.0)[:, None] * [1.0, -1.0]
    >>> ev = pd.DataFrame({"start": [50], "end": [100], "label": ["a"]})
    >>> w = idle_windows(rec, ev, [40], 5, random_state=0)
    >>> len(w), w[0].shape
    (5, (40, 2))
    """
    values = np.asarray(recording, dtype=np.float64)
    lengths = np.asarray(lengths, dtype=np.intp).ravel()
    rng = check_random_state(random_state)
    starts = np.asarray(events["start"], dtype=np.int64)
    ends = np.asarray(events["end"], dtype=np.int64)
    out = []
    for _ in range(20 * int(n_windows)):
        if len(out) >= n_windows:
            break
        L = int(rng.choice(lengths))
        if len(values) < L:
            continue
        s = int(rng.randint(0, len(values) - L + 1))
        if not _off_events(
            np.array([s]), np.array([s + L]), starts, ends, max_iou, max_coverage
        )[0]:
            continue
        out.append(values[s : s + L].copy())
    return out


def _off_events(s, e, starts, ends, max_iou, max_coverage):
    """Which windows ``[s, e)`` are off every event ``[starts, ends)``.

    Off: an intersection over union below ``max_iou`` with each event, and
    at most ``max_coverage`` of the window's frames on the events together.
    Every window is off when there is no event.
    """
    if not len(starts):
        return np.ones(len(s), dtype=bool)
    inter = _intersection(s, e, starts, ends)
    iou = _iou(s, e, starts, ends, inter).max(axis=1)
    return (iou < max_iou) & (inter.sum(axis=1) <= max_coverage * (e - s))


def hard_idle_windows(
    spotter,
    X,
    y,
    idle=None,
    *,
    n_folds=4,
    n_streams=8,
    max_iou=0.25,
    max_coverage=1.0,
    random_state=None,
):
    """Windows of rest that a spotter takes for motions: hard examples of "nothing".

    The training motions are cut into ``n_folds`` stratified folds. For
    each fold, a clone of ``spotter`` is fitted on the other folds (with
    ``idle``) and finds the events of ``n_streams`` recordings made of the
    fold's motions by :func:`~skcopula.datasets.make_stream` (rest between
    them, each stream seeded anew). Every event whose intersection over
    union with each motion of its stream is below ``max_iou`` is a false
    alarm (the criterion of :func:`idle_windows`), and its frames are one
    window. Fitting the spotter on ``idle`` plus these windows trains its
    idle class on the rest it mistakes for motions: the hard negatives of a
    detector trained by bootstrapping. Random idle windows rarely hit them,
    since a false alarm is a rare window.

    The rest is :func:`~skcopula.datasets.make_stream`'s (the last frame of a
    motion held, a smooth move to the next one's first frame, held, with
    jitter): that assumption about what lies between motions is the one
    the benchmark's idle examples make too (see the user guide).

    Parameters
    ----------
    spotter : MotionSpotter
        An unfitted (or fitted: it is cloned) spotter with the parameters to
        be used.
    X : collection of motions
        The segmented training motions (as for :meth:`MotionSpotter.fit`).
    y : array-like of shape (n_motions,)
        Their labels.
    idle : collection of motions or None, default=None
        The examples of "nothing" the clones train on (as for
        :meth:`MotionSpotter.fit`).
    n_folds : int, default=4
        Folds of the motions, at least 2 (stratified, shuffled; at most the
        size of the largest class).
    n_streams : int, default=8
        Recordings made of each fold's motions, at least 1.
    max_iou : float, default=0.25
        An event whose intersection over union with every motion of its
        recording is below this, in (0, 1], is a false alarm.
    max_coverage : float, default=1.0
        Largest fraction of a false alarm's frames on motions (all of them
        together), in [0, 1], as in :func:`idle_windows`: an event between
        two close motions can have a small intersection over union with
        each and still be mostly motion.
    random_state : int, RandomState instance or None, default=None
        Seeds the folds and the recordings.

    Returns
    -------
    windows : list of ndarray or DataFrame
        Each ``(length, n_channels)``, a window length of the clone that
        raised it (a DataFrame with the motions' column names when they had
        them); empty when no clone raised a false alarm.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import CopulaRecognizer
    >>> from skcopula.spotting import MotionSpotter, hard_idle_windows
    >>> rng = np.random.default_rng(0)
    >>> def motion(k, n=40):
    ...     t = np.linspace(0, 1, n)[:, None]
    ...     return np.sin(2 * np.pi * (k + 1) * t + [0, 1]) + 0.05 * rng.normal(size=(n, 2))
    >>> X = [motion(k) for k in (0, 1) for _ in range(8)]
    >>> y = np.repeat(["a", "b"], 8)
    >>> # No rejection, no gate, no idle class: rest is taken for motions.
    >>> spotter = MotionSpotter(CopulaRecognizer(), activity_rate=None)
    >>> hard = hard_idle_windows(spotter, X, y, n_streams=2, random_state=0)
    >>> len(hard) > 0, {w.shape for w in hard}
    (True, {(40, 2)})
    """
    if not isinstance(spotter, MotionSpotter):
        raise TypeError(
            f"spotter must be a MotionSpotter; got {type(spotter).__name__}."
        )
    for name, value, low in (("n_folds", n_folds, 2), ("n_streams", n_streams, 1)):
        if not isinstance(value, Integral) or isinstance(value, bool) or value < low:
            raise ValueError(f"{name} must be an integer >= {low}; got {value!r}.")
    if not (_finite_number(max_iou) and 0 < max_iou <= 1):
        raise ValueError(f"max_iou must be a number in (0, 1]; got {max_iou!r}.")
    if not (_finite_number(max_coverage) and 0 <= max_coverage <= 1):
        raise ValueError(
            f"max_coverage must be a number in [0, 1]; got {max_coverage!r}."
        )
    motions, columns = check_motions(X)
    y = check_sequence_labels(y, len(motions))
    if columns is not None:
        # The clones train on named motions: their folds and windows keep
        # the names (and the channels are matched by them).
        motions = [pd.DataFrame(m, columns=list(columns)) for m in motions]
    counts = np.unique(y, return_counts=True)[1]
    k = int(min(n_folds, counts.max()))
    if k < 2:
        raise ValueError(
            "hard_idle_windows needs a class with at least 2 motions to hold "
            f"motions out; the largest class has {int(counts.max())}."
        )
    rng = check_random_state(random_state)
    folds = StratifiedKFold(k, shuffle=True, random_state=rng.randint(2**31))
    # A class smaller than the folds leaves some folds without it: the clone
    # of such a fold simply does not know the class.
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "The least populated class", UserWarning)
        splits = list(folds.split(np.zeros(len(y)), y))
    hard = []
    for train, test in splits:
        clone_ = clone(spotter).fit([motions[i] for i in train], y[train], idle=idle)
        for _ in range(n_streams):
            stream = make_stream(
                [motions[i] for i in test], y[test], random_state=rng.randint(2**31)
            )
            events = clone_.find_events(stream.data)
            s = events["start"].to_numpy()
            e = events["end"].to_numpy()
            true = stream.events
            false = _off_events(
                s,
                e,
                true["start"].to_numpy(),
                true["end"].to_numpy(),
                max_iou,
                max_coverage,
            )
            hard.extend(
                stream.data[a:b].copy()
                for a, b in zip(s[false].tolist(), e[false].tolist(), strict=True)
            )
    return hard


def _shifted(motion, shift):
    """A motion delayed and advanced by ``shift`` frames, the ends held.

    The frames shifted in before (after) the motion are its first (last)
    frame held, the stillest neighbour: the nearest window the spotter
    scores starts up to half a hop off a motion. No copy (an empty list)
    unless ``0 < shift < len(motion)``.
    """
    m = np.asarray(motion, dtype=np.float64)
    d = int(shift)
    if not 0 < d < len(m):
        return []
    return [
        np.concatenate([np.repeat(m[:1], d, axis=0), m[:-d]]),
        np.concatenate([m[d:], np.repeat(m[-1:], d, axis=0)]),
    ]


def _finite_number(value):
    """A real, finite number (not a bool)."""
    return (
        isinstance(value, Real) and not isinstance(value, bool) and np.isfinite(value)
    )


class _Training:
    """What the spotter's classifier trains on: motions, shifted copies, idle.

    :meth:`fit_set` is the whole training set. With copies of the motions
    the classifier's own held-out scores see each left-out motion's copies,
    so :meth:`calibrated_cut` sets the rejection's cut on scores held out
    with their copies (folds of whole motions).
    """

    def __init__(self, spotter, motions, y, idle):
        self.names = getattr(spotter, "feature_names_in_", None)
        self.motions = [np.asarray(m, dtype=np.float64) for m in motions]
        self.y = np.asarray(y)
        self.idle = [np.asarray(m, dtype=np.float64) for m in idle]
        self.idle_label = spotter.idle_label_
        self.array = hasattr(motions, "ndim") and not idle
        shift = spotter.train_shift
        self.copies = [
            [] if shift is None else _shifted(m, shift * spotter.stride * len(m))
            for m in self.motions
        ]
        self.n_copies = sum(len(c) for c in self.copies)

    def _set(self, rows, idle_rows):
        X = [self.motions[i] for i in rows]
        labels = self.y[rows].tolist()
        for i in rows:
            X.extend(self.copies[i])
            labels.extend([self.y[i]] * len(self.copies[i]))
        X.extend(self.idle[j] for j in idle_rows)
        labels.extend([self.idle_label] * len(idle_rows))
        # numpy picks the dtype: ints stay ints, strings widen to "idle".
        labels = np.asarray(labels)
        if self.names is not None:
            X = [pd.DataFrame(m, columns=self.names) for m in X]
        elif self.array and not self.n_copies:
            X = np.asarray(X)
        return X, labels

    def fit_set(self):
        return self._set(np.arange(len(self.motions)), np.arange(len(self.idle)))

    def calibrated_cut(self, base, reject_rate, n_folds=5):
        """The cut of the unknown score: a quantile of held-out scores.

        The motions are split into ``min(n_folds, smallest class)`` folds,
        the ``j``-th motion of every class (and the ``j``-th idle example)
        in fold ``j mod k``;
        for every fold a clone of ``base`` is fitted on the other folds (the
        motions with their copies) and scores the fold's motions and copies,
        each for its own class. The cut is the ``1 - reject_rate`` quantile
        (Weibull's position) of these unknown scores: about ``reject_rate``
        of the windows of held-out motions score above it. 1 (the
        classifier's own thresholds) with ``reject_rate`` 0 or fewer than
        two motions in a class.
        """
        counts = np.unique(self.y, return_counts=True)[1]
        k = int(min(n_folds, counts.min()))
        if not reject_rate or k < 2:
            return 1.0
        # The j-th motion of every class in fold j mod k (the idle examples
        # likewise): every fold has motions from all along the training set,
        # which is often ordered by session or subject.
        fold = np.empty(len(self.y), dtype=np.intp)
        for c in np.unique(self.y):
            mine = np.flatnonzero(self.y == c)
            fold[mine] = np.arange(len(mine)) % k
        idle_fold = np.arange(len(self.idle)) % k
        held = []
        for f in range(k):
            train, test = np.flatnonzero(fold != f), np.flatnonzero(fold == f)
            model = clone(base).fit(*self._set(train, np.flatnonzero(idle_fold != f)))
            # Motions in the form the model was fitted on (DataFrames with
            # names): no warning about feature names to silence here.
            X_test, y_test = self._set(test, [])
            ratio = MotionSpotter._rejection_piece(model)._unknown_matrix(X_test)[0]
            own = np.searchsorted(np.asarray(model.classes_), y_test)
            held.append(ratio[np.arange(len(own)), own])
        held = np.concatenate(held)
        finite = np.isfinite(held)
        if not finite.any():
            return 1.0
        # A score without bound (no class scale) counts as the largest.
        held = np.where(finite, held, held[finite].max())
        return float(np.quantile(held, 1.0 - reject_rate, method="weibull"))


class MotionSpotter(BaseEstimator):
    """Find, label and delimit the motions of a whole recording.

    Parameters
    ----------
    classifier : estimator or None, default=None
        An unfitted classifier of motions, cloned and fitted in :meth:`fit`.
        Best with rejection: :class:`~skcopula.CopulaRecognizer` with
        ``reject_rate`` set, or any classifier in an
        :class:`~skcopula.OpenSetClassifier`; a window it rejects is never
        an event. A classifier without rejection needs ``predict_proba``
        (then every window of a suitable length is a candidate and only the
        suppression and the idle class keep the spotter quiet). None is
        ``CopulaRecognizer(reject_rate=0.02)``.
    scales : sequence of float, default=(0.1, 0.3, 0.5, 0.7, 0.9)
        Window lengths, as quantiles in [0, 1] of the training lengths (the
        same lengths counted once: motions of one length give one scale).
    stride : float, default=0.2
        Hop between the starts of consecutive windows, a fraction in (0, 1]
        of the window length (rounded down, at least one frame).
    duration_tolerance : float, default=0.25
        A window labelled ``c`` is a candidate when its length is within
        ``[min_c / (1 + tol), max_c * (1 + tol)]``, ``min_c`` and ``max_c``
        the shortest and longest training motions of class ``c``.
    max_overlap : float, default=0.25
        Two events may share at most this fraction of the shorter one, in
        [0, 1).
    delay : int or None, default=None
        Frames after a candidate's end before it becomes an event (the
        latency of :meth:`update`); None is half the median training length.
    activity_rate : float or None, default=0.05
        False-rejection rate of the activity gate on the training motions, in
        [0, 1); None turns the gate off. The gate refuses a window labelled
        ``c`` that moves too little for ``c``: each window is cut into
        ``activity_segments`` parts, a part's activity is the mean over the
        channels of its range (in units of the channel's standard deviation
        over the training motions), and each of the least active half of the
        parts (``h`` of them) must reach the class's median activity of the
        same rank times a ratio, the ``activity_rate / h`` quantile of these
        ratios over all the training motions, whole and shifted by ``stride /
        2`` of their length (the misalignment of the nearest window, the
        frames outside the motion held). Idle time and windows half on a
        motion are "little motion" where every part of a motion moves. The
        rate is met on the training motions; on new motions the rejections
        can be more (see the user guide).
    activity_segments : int, default=6
        Parts of a window for the activity gate (at most the shortest
        training motion over five, so that every part has five frames).
    agreement : float, default=0.5
        Weight, >= 0, of the agreeing candidates in the suppression: a
        candidate is ranked by its score plus ``agreement`` times the sum of
        the scores of the other candidates with its label whose intersection
        over union with it is at least 1/2 (of any scale; those that have
        ended by the decision, so :meth:`update` stays causal). 0 ranks by
        the score alone. The events keep their own window's score.
    idle_margin : bool, default=True
        With a classifier that rejects and examples of "nothing" in
        :meth:`fit`, a window's score is the smaller of its margin to
        rejection and its margin to the idle class (the idle class's
        unknown score minus that of the window's class, in the same unit):
        a window nearly as close to idle as to its class scores low, and
        one at least as close to idle as to its class (a margin <= 0) is
        no candidate.
    train_shift : float or None, default=None
        With a number in (0, 1], the classifier also trains on two copies of
        every training motion shifted by ``train_shift`` of a hop (``stride``
        times the motion's length) either way, the frames shifted in being
        the motion's first (last) frame held: the windows the spotter scores
        start up to half a hop off a motion (0.5 is that misalignment). With
        rejection, the classifier's thresholds were then set on held-out
        scores that saw each left-out motion's copies, far too tight; the
        spotter's cut on the unknown score, ``unknown_cut_``, is set instead
        on motions held out with their copies (up to five folds of whole
        motions, as many more fits of the classifier). Without rejection
        the copies only train the classifier. None trains on the motions
        alone.
        Better on sets of fixed-length motions, worse on others (the user
        guide's measurements), hence off by default.

    Attributes
    ----------
    classifier_ : estimator
        The fitted classifier (with the idle class when :meth:`fit` got
        examples of "nothing").
    classes_ : ndarray
        The classes of motions (the idle class excluded).
    unknown_label_ : int or str
        Label of the frames outside every event in :meth:`predict_frames`.
    idle_label_ : int or str or None
        Label of the idle class in ``classifier_``, None without one.
    unknown_cut_ : float
        The largest unknown score of a candidate window (its score is the
        margin ``unknown_cut_ - unknown``): 1, the classifier's own
        thresholds, unless ``train_shift`` is set and the classifier
        rejects; then the ``1 - reject_rate`` quantile (Weibull's position)
        of the unknown scores, each for its own class, of the training
        motions and their copies held out together in ``k = min(5,
        smallest class)`` folds (the ``j``-th motion of every class, and the
        ``j``-th idle example, in fold ``j mod k``), each fold scored by the
        classifier fitted on the others.
    n_features_in_ : int
        Number of channels.
    feature_names_in_ : ndarray of str
        Channel names, when the training motions were DataFrames.
    scales_ : ndarray of int
        The window lengths, increasing.
    hops_ : ndarray of int
        Hop of each scale.
    duration_range_ : dict
        ``label -> (shortest, longest)`` admitted window length.
    delay_ : int
        The resolved ``delay``.
    min_length_ : int
        The shortest training motion: a recording must be at least as long.
    channel_scale_ : ndarray of shape (n_channels,)
        Standard deviation of every channel over the training motions' frames.
    activity_segments_ : int
        The parts of the activity gate (``activity_segments``, at most the
        shortest training motion over five).
    activity_ratio_ : ndarray
        The gate's ratio of each rank of part (least active first); absent
        when ``activity_rate`` is None.
    activity_threshold_ : dict or None
        ``label -> thresholds`` of the least active half of the parts; None
        without the gate.

    See Also
    --------
    skcopula.StreamingRecognizer : A fixed sliding window, labelled at every hop.
    skcopula.metrics.event_scores : Precision, recall and F1 over events.

    Notes
    -----
    Latency of :meth:`update`: the event of a motion that ends at frame
    ``e`` (exclusive) is returned by the call whose frames reach the first
    decision time at or after ``e' + delay_``, ``e'`` the end of the window
    that became the event; decision times are the multiples of the
    smallest hop. The ``emitted`` column of the events gives that time.
    Cost: ``sum(1 / hops_)`` window recognitions per frame (one batch per
    scale and update), whatever the windows hold; short training motions
    mean short hops, and so more windows per second of recording.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import CopulaRecognizer
    >>> from skcopula.datasets import make_stream
    >>> from skcopula.spotting import MotionSpotter, idle_windows
    >>> rng = np.random.default_rng(0)
    >>> def motion(k, n=60):
    ...     t = np.linspace(0, 1, n)[:, None]
    ...     wave = np.sin(2 * np.pi * (k + 1) * t + [0, 1, 2])
    ...     return wave + 0.05 * rng.normal(size=(n, 3))
    >>> X = [motion(k, int(rng.integers(50, 70))) for k in (0, 1, 2) for _ in range(8)]
    >>> y = np.repeat(["a", "b", "c"], 8)
    >>> practice = make_stream(X, y, random_state=1)  # a session of the training motions
    >>> idle = idle_windows(practice.data, practice.events, [50, 60, 70], 24, random_state=0)
    >>> # Few and very regular training motions: a lower rate for the activity gate.
    >>> spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.05), activity_rate=0.02)
    >>> spotter = spotter.fit(X, y, idle=idle)
    >>> stream = make_stream([motion(1), motion(2), motion(0)], ["b", "c", "a"], random_state=0)
    >>> stream.events[["start", "end", "label"]]
       start  end label
    0     73  133     a
    1    212  272     c
    2    322  382     b
    >>> spotter.find_events(stream.data)[["start", "end", "label"]]
       start  end label
    0     72  132     a
    1    208  274     c
    2    324  384     b
    """

    def __init__(
        self,
        classifier=None,
        *,
        scales=(0.1, 0.3, 0.5, 0.7, 0.9),
        stride=0.2,
        duration_tolerance=0.25,
        max_overlap=0.25,
        delay=None,
        activity_rate=0.05,
        activity_segments=6,
        agreement=0.5,
        idle_margin=True,
        train_shift=None,
    ):
        self.classifier = classifier
        self.scales = scales
        self.stride = stride
        self.duration_tolerance = duration_tolerance
        self.max_overlap = max_overlap
        self.delay = delay
        self.activity_rate = activity_rate
        self.activity_segments = activity_segments
        self.agreement = agreement
        self.idle_margin = idle_margin
        self.train_shift = train_shift

    # ------------------------------------------------------------------
    # fit

    def _check_params(self):
        try:
            q = np.asarray(self.scales, dtype=np.float64).ravel()
        except (TypeError, ValueError):
            q = np.array([])
        if q.size == 0 or not np.all((q >= 0) & (q <= 1)):
            raise ValueError(
                "scales must be a non-empty sequence of quantiles in [0, 1] of the "
                f"training lengths; got {self.scales!r}."
            )
        for name, inside, what in (
            ("stride", lambda v: 0 < v <= 1, "a fraction in (0, 1]"),
            ("duration_tolerance", lambda v: v >= 0, "a number >= 0"),
            ("max_overlap", lambda v: 0 <= v < 1, "a fraction in [0, 1)"),
            ("agreement", lambda v: v >= 0, "a number >= 0"),
        ):
            v = getattr(self, name)
            if not (_finite_number(v) and inside(v)):
                raise ValueError(f"{name} must be {what}; got {v!r}.")
        d = self.delay
        if d is not None and (
            not isinstance(d, Integral) or isinstance(d, bool) or d < 0
        ):
            raise ValueError(f"delay must be None or an integer >= 0; got {d!r}.")
        r = self.activity_rate
        if r is not None and not (_finite_number(r) and 0 <= r < 1):
            raise ValueError(
                f"activity_rate must be None or a fraction in [0, 1); got {r!r}."
            )
        if not isinstance(self.idle_margin, (bool, np.bool_)):
            raise ValueError(
                f"idle_margin must be True or False; got {self.idle_margin!r}."
            )
        t = self.train_shift
        if t is not None and not (_finite_number(t) and 0 < t <= 1):
            raise ValueError(
                f"train_shift must be None or a fraction in (0, 1] of the hop; got {t!r}."
            )
        k = self.activity_segments
        if not isinstance(k, Integral) or isinstance(k, bool) or k < 1:
            raise ValueError(f"activity_segments must be an integer >= 1; got {k!r}.")
        return q

    def fit(self, X, y, idle=None):
        """Fit the classifier on segmented motions and set the window scales.

        Parameters
        ----------
        X : collection of motions
            Segmented training motions (see the data contract).
        y : array-like of shape (n_motions,)
            Their labels.
        idle : collection of motions or None, default=None
            Examples of "nothing" (idle time, other movement): they train
            one more class, ``idle_label_``, whose windows are never events.
            They do not set the window scales.

        Returns
        -------
        self : MotionSpotter
        """
        q = self._check_params()
        motions = validate_motions(self, X, reset=True)
        y = check_sequence_labels(y, len(motions))
        lengths = motion_lengths(motions)
        classes = np.unique(y)
        self.classes_ = classes
        base = (
            CopulaRecognizer(reject_rate=0.02)
            if self.classifier is None
            else self.classifier
        )
        self.min_length_ = int(lengths.min())
        scales = np.unique(
            np.maximum(2, np.round(np.quantile(lengths, q)).astype(np.intp))
        )
        self.scales_ = scales
        self.hops_ = np.maximum(1, np.floor(self.stride * scales).astype(np.intp))
        tol = 1.0 + self.duration_tolerance
        self.duration_range_ = {
            c: (lengths[y == c].min() / tol, lengths[y == c].max() * tol)
            for c in classes.tolist()
        }
        self._fit_activity(motions, y, classes)
        self.idle_label_ = None
        idle_motions = []
        if idle is not None:
            idle_motions = list(validate_motions(self, idle, reset=False, name="idle"))
            self.idle_label_ = resolve_unknown_label("auto", classes)
            if isinstance(self.idle_label_, str):
                self.idle_label_ = self.idle_label_.replace("unknown", "idle")
        training = _Training(self, motions, y, idle_motions)
        self.classifier_ = clone(base).fit(*training.fit_set())
        final = final_estimator(self.classifier_)
        self._open_set = self._rejection_piece(self.classifier_)
        if self._open_set is None and not hasattr(self.classifier_, "predict_proba"):
            raise TypeError(
                f"classifier {type(final).__name__} can neither reject motions "
                "(unknown_score, as CopulaRecognizer(reject_rate=...) or "
                "OpenSetClassifier) nor give probabilities (predict_proba); the "
                "spotter needs one of them to score windows (wrap it in "
                "OpenSetClassifier for rejection)."
            )
        self._classifier_classes = np.asarray(self.classifier_.classes_)
        self.unknown_cut_ = 1.0
        if training.n_copies and self._open_set is not None:
            self.unknown_cut_ = training.calibrated_cut(
                base, self._open_set.reject_rate
            )
        self._idle_index = None
        if (
            self.idle_margin
            and self.idle_label_ is not None
            and self._open_set is not None
        ):
            self._idle_index = int(
                np.flatnonzero(self._classifier_classes == self.idle_label_)[0]
            )
        self.unknown_label_ = getattr(
            self.classifier_, "unknown_label_", resolve_unknown_label("auto", classes)
        )
        self.delay_ = (
            int(np.median(lengths)) // 2 if self.delay is None else int(self.delay)
        )
        self.reset()
        return self

    def _fit_activity(self, motions, y, classes):
        """Channel scales and per-class thresholds of the activity gate."""
        # Parts of at least five frames (a range of fewer is mostly noise).
        k = int(max(1, min(self.activity_segments, self.min_length_ // 5)))
        self.activity_segments_ = k
        self._gated_parts = -(-k // 2)
        if self.activity_rate is None:
            self.channel_scale_ = None
            self.activity_threshold_ = None
            return
        frames = np.concatenate([np.asarray(m, dtype=np.float64) for m in motions])
        scale = frames.std(axis=0)
        self.channel_scale_ = np.where(scale > 0, scale, 1.0)
        # The windows the spotter scores start up to half a hop off a motion:
        # each training motion is seen whole and shifted by stride / 2 of its
        # length either way, the frames before (after) it being its first
        # (last) frame held: the stillest neighbour, so the least activity
        # that the nearest window of a motion can show.
        stats, crops = [], []
        for m in motions:
            m = np.asarray(m, dtype=np.float64)
            views = [m, *_shifted(m, self.stride / 2 * len(m))]
            stats.append(self._activity(m[np.newaxis])[0])
            crops.append([self._activity(v[np.newaxis])[0] for v in views])
        stats = np.array(stats)
        # Each of the least active half of the parts against the class's
        # median, as a ratio pooled over the classes and the crops (a class
        # has too few motions for its own small quantiles); each part is held
        # to the rate / n_parts quantile of its ratios, so that at most
        # activity_rate of the training motions and crops fail the gate.
        medians = {c: np.median(stats[y == c], axis=0) for c in classes.tolist()}
        ratios = np.concatenate(
            [
                np.array(views) / np.where(medians[c] > 0, medians[c], 1.0)
                for views, c in zip(crops, y.tolist(), strict=True)
            ]
        )
        level = self.activity_rate / self._gated_parts
        self.activity_ratio_ = np.quantile(ratios, level, axis=0)
        self.activity_threshold_ = {
            c: medians[c] * self.activity_ratio_ for c in classes.tolist()
        }
        self._activity_floor = np.min(list(self.activity_threshold_.values()), axis=0)

    def _activity(self, W):
        """Activity of windows ``W`` (n, L, m): of each part, least active first.

        Each window is cut into ``activity_segments_`` consecutive parts of
        (nearly) equal length; a part's activity is the mean over channels of
        its range (largest minus smallest value) in units of the channel's
        standard deviation over the training motions. Returns ``(n, k)``,
        every row sorted increasing.
        """
        L = W.shape[1]
        edges = np.linspace(0, L, self.activity_segments_ + 1).round().astype(np.intp)
        parts = [
            (
                (W[:, a:b].max(axis=1) - W[:, a:b].min(axis=1)) / self.channel_scale_
            ).mean(axis=1)
            for a, b in zip(edges[:-1], edges[1:], strict=True)
        ]
        return np.sort(np.stack(parts, axis=1), axis=1)[:, : self._gated_parts]

    def _active(self, activity, thresholds=None):
        """Windows whose sorted part activities all reach the thresholds.

        ``thresholds`` broadcasts against ``activity`` (a class's, or one row
        per window); None is the least over the classes.
        """
        t = self._activity_floor if thresholds is None else thresholds
        return (activity >= t).all(axis=-1)

    @staticmethod
    def _rejection_piece(classifier):
        """The :class:`OpenSetClassifier` that rejects for ``classifier``, or None."""
        if isinstance(classifier, OpenSetClassifier):
            return classifier
        piece = getattr(classifier, "open_set_", None)
        return piece if isinstance(piece, OpenSetClassifier) else None

    # ------------------------------------------------------------------
    # input

    def _check_recording(self, recording, name="recording"):
        """The recording as a float ``(n_frames, n_channels)`` array."""
        check_is_fitted(self, "classifier_")
        names = getattr(self, "feature_names_in_", None)
        if isinstance(recording, pd.DataFrame):
            columns = [str(c) for c in recording.columns]
            if names is not None and columns != list(names):
                missing = [c for c in names if c not in columns]
                extra = [c for c in columns if c not in set(names)]
                if missing or extra:
                    raise ValueError(
                        f"{name} has other channels than the model: missing "
                        f"{missing}, not in the model {extra}."
                    )
                recording = recording[list(names)]
            values = recording.to_numpy(dtype=np.float64)
        else:
            try:
                values = np.asarray(recording, dtype=np.float64)
            except (TypeError, ValueError) as exc:
                raise TypeError(
                    f"{name} must be a 2-D numeric array or DataFrame (n_frames, "
                    f"n_channels); got {type(recording).__name__}."
                ) from exc
        if values.ndim == 1 and values.size == self.n_features_in_:
            values = values[np.newaxis]
        if values.ndim != 2 or values.shape[1] != self.n_features_in_:
            raise ValueError(
                f"{name} must have shape (n_frames, {self.n_features_in_}) (the "
                f"model's channels); got {values.shape}."
            )
        bad = ~np.isfinite(values).all(axis=1)
        if bad.any():
            raise ValueError(
                f"{name} has NaN or infinite values in {int(bad.sum())} frame(s), "
                f"the first at frame {int(np.flatnonzero(bad)[0])}."
            )
        return values

    # ------------------------------------------------------------------
    # window scores

    def _score_windows(self, W):
        """Label index, score and acceptance of windows ``W`` (n, L, m)."""
        # The windows are arrays whose channels the spotter has already put in
        # the model's order by name (_check_recording), so the classifier's
        # warning about arrays after named training motions does not apply.
        with warnings.catch_warnings():
            warnings.filterwarnings(
                "ignore", message="X does not have valid feature names"
            )
            if self._open_set is not None:
                ratio, nearest = self._open_set._unknown_matrix(W)
                unknown = ratio[np.arange(len(W)), nearest]
                # A spotter saved before train_shift has no cut: its own, 1.
                cut = getattr(self, "unknown_cut_", 1.0)
                score = cut - unknown
                accepted = unknown <= cut
                if self._idle_index is not None:
                    # Margin to the idle class too, in the same unit; a window
                    # at least as close to idle as to its class is no motion.
                    to_idle = ratio[:, self._idle_index] - unknown
                    score = np.minimum(score, to_idle)
                    accepted &= to_idle > 0
                return nearest, score, accepted
            proba = np.asarray(self.classifier_.predict_proba(W))
        nearest = proba.argmax(axis=1)
        return nearest, proba[np.arange(len(proba)), nearest], np.ones(len(W), bool)

    def _candidates(self, buffer, offset, first_end, last_end):
        """Candidates of the windows ending in ``(first_end, last_end]``.

        ``buffer`` holds the frames from ``offset`` on; windows of scale
        ``L`` start at multiples of its hop.
        """
        rows = []
        for L, hop in zip(self.scales_.tolist(), self.hops_.tolist(), strict=True):
            # starts s (multiples of hop) with first_end < s + L <= last_end
            s0 = max(first_end - L + 1, 0)
            s0 = -(-s0 // hop) * hop
            starts = np.arange(s0, last_end - L + 1, hop)
            if starts.size == 0:
                continue
            view = sliding_window_view(buffer, L, axis=0)  # (n, m, L)
            W = np.ascontiguousarray(view[starts - offset].transpose(0, 2, 1))
            if self.activity_threshold_ is not None:
                # The gate first: a window quieter than every class's
                # threshold is not scored at all.
                activity = self._activity(W)
                keep = self._active(activity)
                starts, W, activity = starts[keep], W[keep], activity[keep]
                if starts.size == 0:
                    continue
            index, score, accepted = self._score_windows(W)
            # A candidate: accepted, of a class of motions whose durations
            # admit L (never the idle class), and as active as that class.
            admits, thresholds = self._class_filters(L)
            keep = accepted & admits[index]
            if thresholds is not None:
                keep &= self._active(activity, thresholds[index])
            labels = self._classifier_classes[index[keep]]
            rows.extend(
                (s, s + L, lab, sc)
                for s, lab, sc in zip(
                    starts[keep].tolist(), labels, score[keep].tolist(), strict=True
                )
            )
        return rows

    def _class_filters(self, L):
        """Per class of the classifier: does its duration range admit ``L``,
        and the activity gate's thresholds (None without the gate).

        The idle class admits no window; its thresholds row is never used.
        """
        classes = self._classifier_classes.tolist()
        admits = np.zeros(len(classes), dtype=bool)
        for i, c in enumerate(classes):
            if c in self.duration_range_:  # the idle class is not
                lo, hi = self.duration_range_[c]
                admits[i] = lo <= L <= hi
        if self.activity_threshold_ is None:
            return admits, None
        thresholds = np.stack(
            [self.activity_threshold_.get(c, self._activity_floor) for c in classes]
        )
        return admits, thresholds

    # ------------------------------------------------------------------
    # decoding

    def _conflict(self, a, b):
        inter = min(a[1], b[1]) - max(a[0], b[0])
        return inter > self.max_overlap * min(a[1] - a[0], b[1] - b[0])

    def _arrive(self, c):
        """Candidate ``c`` joins the pool; it and its agreeing candidates add up."""
        self._pool.append(c)
        support = c[3]
        if self.agreement:
            # The other candidates of its label that would match the same
            # motion (intersection over union >= 1/2, any scale).
            same = self._seen.setdefault(c[2], [])
            if same:
                s, e = np.array([(a[0], a[1]) for a in same]).T
                agree = np.flatnonzero(
                    _iou(s, e, np.array([c[0]]), np.array([c[1]]))[:, 0] >= _AGREE_IOU
                )
                for j in agree.tolist():
                    other = same[j]
                    support += self.agreement * other[3]
                    self._support[other[:2]] += self.agreement * c[3]
            same.append(c)
        self._support[c[:2]] = support

    def _decide(self, now, final=False):
        """Commit the candidates taken whose end is ``delay_`` frames before ``now``."""
        # A candidate in conflict with an event is dropped for good (before
        # the old events are forgotten below).
        pool = sorted(
            (
                c
                for c in self._pool
                if not any(self._conflict(c, k) for k in self._recent)
            ),
            key=lambda c: -self._support[c[:2]],
        )
        taken = []
        for c in pool:
            if any(self._conflict(c, k) for k in taken):
                continue
            taken.append(c)
        committed = [c for c in taken if final or c[1] + self.delay_ <= now]
        if not committed:
            self._pool = pool
            return []
        self._recent.extend(committed)
        horizon = now - 2 * int(self.scales_[-1]) - self.delay_
        self._recent = [k for k in self._recent if k[1] > horizon]
        self._pool = [
            c
            for c in pool
            if c not in committed and not any(self._conflict(c, k) for k in committed)
        ]
        # A new candidate ends after now: the candidates it can agree with
        # (intersection over union >= 1/2) end after now - 2 * longest; the
        # supports are kept for those and for the pool.
        horizon = now - 2 * int(self.scales_[-1])
        self._seen = {
            lab: [c for c in same if c[1] > horizon] for lab, same in self._seen.items()
        }
        keep = {c[:2] for c in self._pool}
        self._support = {
            k: v for k, v in self._support.items() if k[1] > horizon or k in keep
        }
        return [(*c, now) for c in committed]

    #: What :meth:`reset` sets and :meth:`update` moves on.
    _ONLINE_STATE = (
        "_buffer",
        "_offset",
        "_pool",
        "_recent",
        "_seen",
        "_support",
        "n_seen_",
    )

    def reset(self):
        """Start a new stream: forget the frames and candidates of :meth:`update`.

        Returns
        -------
        self : MotionSpotter
        """
        check_is_fitted(self, "classifier_")
        self._buffer = np.empty((0, self.n_features_in_))
        self._offset = 0  # stream index of the buffer's first frame
        self._pool = []
        self._recent = []
        self._seen = {}  # label -> recent candidates (agreement)
        self._support = {}  # (start, end) -> score with the agreeing candidates
        self.n_seen_ = 0
        return self

    def _table(self, rows):
        frame = pd.DataFrame(rows, columns=[*EVENT_COLUMNS, "emitted"])
        frame = frame.sort_values("start", kind="stable").reset_index(drop=True)
        return frame.astype(
            {
                "start": np.int64,
                "end": np.int64,
                "score": np.float64,
                "emitted": np.int64,
            }
        )

    def update(self, frames):
        """Feed the next frames of a stream; return the events that closed.

        Parameters
        ----------
        frames : array-like of shape (n_frames, n_channels) or (n_channels,)
            The next frames, in time order (any number at a time).

        Returns
        -------
        events : DataFrame
            Columns ``start``, ``end`` (stream frame indices, end exclusive),
            ``label``, ``score`` and ``emitted`` (frames seen when the event
            closed), one row per event closed by these frames.
        """
        check_is_fitted(self, "classifier_")
        new = self._check_recording(frames, name="frames")
        first_end = self.n_seen_
        buffer = np.concatenate([self._buffer, new]) if len(self._buffer) else new
        self.n_seen_ += len(new)
        rows = []
        if self.n_seen_ >= self.scales_[0]:
            cands = self._candidates(buffer, self._offset, first_end, self.n_seen_)
            cands.sort(key=lambda c: c[1])
            tick = int(self.hops_.min())
            times = range((first_end // tick + 1) * tick, self.n_seen_ + 1, tick)
            i = 0
            for now in times:
                while i < len(cands) and cands[i][1] <= now:
                    self._arrive(cands[i])
                    i += 1
                if any(c[1] + self.delay_ <= now for c in self._pool):
                    rows.extend(self._decide(now))
            for c in cands[i:]:
                self._arrive(c)
        keep = int(self.scales_[-1])
        self._buffer = buffer[-keep:]
        self._offset = self.n_seen_ - len(self._buffer)
        return self._table(rows)

    def flush(self):
        """End the stream: return the events still open, then :meth:`reset`.

        Returns
        -------
        events : DataFrame
            As :meth:`update`; ``emitted`` is the number of frames seen.
        """
        check_is_fitted(self, "classifier_")
        rows = self._decide(self.n_seen_, final=True)
        self.reset()
        return self._table(rows)

    def find_events(self, recording):
        """The events of a whole recording.

        The same events as :meth:`update` fed the recording (in any chunks)
        followed by :meth:`flush`; the online state is left untouched.

        Parameters
        ----------
        recording : array-like or DataFrame of shape (n_frames, n_channels)
            A whole recording; with column names, matched to the model's
            channels by name.

        Returns
        -------
        events : DataFrame
            Columns ``start``, ``end`` (frame indices, end exclusive),
            ``label``, ``score`` (margin to rejection, or the class
            probability) and ``emitted`` (the frame at which the online
            spotter would have closed the event), sorted by ``start``.
        """
        values = self._check_recording(recording)
        if len(values) < self.min_length_:
            raise ValueError(
                f"recording has {len(values)} frames, fewer than the shortest "
                f"training motion ({self.min_length_} frames)."
            )
        state = {name: getattr(self, name) for name in self._ONLINE_STATE}
        try:
            self.reset()
            found = self.update(values)
            rest = self._decide(self.n_seen_, final=True)
            events = pd.concat([found, self._table(rest)], ignore_index=True)
        finally:
            for name, value in state.items():
                setattr(self, name, value)
        return events.sort_values("start", kind="stable").reset_index(drop=True)

    def predict_frames(self, recording):
        """The label of every frame: its event's, ``unknown_label_`` elsewhere.

        Parameters
        ----------
        recording : array-like or DataFrame of shape (n_frames, n_channels)

        Returns
        -------
        labels : ndarray of shape (n_frames,)
        """
        events = self.find_events(recording)
        return events_to_frames(events, len(recording), self.unknown_label_)
