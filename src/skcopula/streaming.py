"""Live recognition of a frame stream with a sliding window.

:class:`StreamingRecognizer` keeps the last ``window`` frames of a stream
(a data glove sends one frame at a time) in a ring buffer and, every ``hop``
frames, recognises the window with a fitted classifier on motions: a
template estimator (:class:`~skcopula.CopulaTemplateClassifier`, a pipeline
ending with :class:`~skcopula.NearestTemplate`, a
:class:`~skcopula.DistanceFusion` ...), whose distances it also reports, or
any other (:class:`~skcopula.CopulaRecognizer`,
:class:`~skcopula.OpenSetClassifier`, the baselines), whose own ``predict``
labels the window.

For the paper's classifier used directly with Spearman's rho, the window's
mid-ranks can be maintained incrementally. When a frame enters and the
oldest leaves, the mid-rank of every other value of a channel changes by
``[v > x] + [v = x] / 2 - [v > y] - [v = y] / 2`` (``x`` entering, ``y``
leaving), an ``O(window * channels)`` update at every frame; the matrix is
then one product of the centred ranks
(:func:`skcopula.dependence.spearman_from_ranks`), computed only when a
decision is due. Mid-ranks are half-integers, so the maintained ranks are
exact and the matrix equals :func:`skcopula.dependence.spearman_matrix` of
the window to rounding. Every other estimator recomputes the window at each
decision, and so does the paper's classifier when decisions are rare: the
upkeep costs at every frame, the recomputation only every ``hop`` frames.
"""

import warnings
from numbers import Integral

import numpy as np
from sklearn.pipeline import Pipeline
from sklearn.utils.validation import check_is_fitted

from ._pipelines import final_estimator
from ._unknown import nearest_labels
from .classification import CopulaTemplateClassifier
from .dependence import spearman_from_ranks, spearman_matrix
from .distances import tnorm_distances
from .exceptions import SkcopulaWarning
from .fusion import DistanceFusion
from .nearest import NearestTemplate

__all__ = ["INCREMENTAL_MAX_HOP", "StreamingRecognizer"]

INCREMENTAL_MAX_HOP = 6
"""Largest ``hop`` at which ``incremental="auto"`` maintains the ranks.

Measured with ``python benchmarks/bench_streaming.py --hops
1,2,4,6,8,10,12,16,32,100`` (300-frame window, 21 channels, 23 templates):
the rank upkeep at every frame costs about as much as one recomputation of
the window spread over 6 to 10 frames; incremental is 3x faster at ``hop=1``,
recomputing 6x faster at ``hop=100``.
"""


#: Estimators whose ``predict`` is the nearest template of ``transform``'s
#: distances, rejected beyond ``thresholds_``: the window is labelled from
#: those distances, which the recognizer keeps.
_TEMPLATE_ESTIMATORS = (CopulaTemplateClassifier, NearestTemplate, DistanceFusion)


class StreamingRecognizer:
    """Recognise the last ``window`` frames of a stream every ``hop`` frames.

    Parameters
    ----------
    classifier : estimator
        A fitted classifier of motions (``predict`` and ``classes_``), or a
        fitted pipeline ending with one (for example ``LowPassResampler`` +
        classifier). Template estimators
        (:class:`~skcopula.CopulaTemplateClassifier`,
        :class:`~skcopula.NearestTemplate`, :class:`~skcopula.DistanceFusion`)
        are labelled from their distances, which are kept in ``distances_``;
        any other classifier by its own ``predict``.
    window : int, default=300
        Number of most recent frames recognised together.
    hop : int, default=1
        A decision is taken every ``hop`` frames once ``min_frames`` frames
        have arrived.
    min_frames : int, default=None
        Frames needed before the first decision; None waits for a full
        window.
    incremental : bool or "auto", default="auto"
        Whether to maintain the window's Spearman ranks incrementally (only
        possible for a :class:`~skcopula.CopulaTemplateClassifier` with
        ``measure="spearman"`` used directly). ``"auto"`` does so when
        ``hop <= INCREMENTAL_MAX_HOP`` (where it is the faster), True
        whenever possible, False never (recompute the window at every
        decision).

    Attributes
    ----------
    mode_ : {"incremental", "recompute", "predict"}
        How the window is recognised: ranks maintained frame by frame, the
        template distances of the whole window, or the classifier's own
        ``predict`` on the window.
    n_seen_ : int
        Frames received since the last :meth:`reset`.
    label_ : object
        Label of the most recent decision (None before the first); a
        rejected window gets the estimator's ``unknown_label_``.
    distances_ : ndarray of shape (n_classes,) or None
        Distances of the most recent decision (None in ``"predict"`` mode).

    Notes
    -----
    The labels come from the distances as the estimator's own ``predict``
    gives them: the nearest template of ``classes_``, rejected beyond
    ``thresholds_`` (when the estimator has them) with ``unknown_label_``.
    A pipeline that re-samples to ``n_points`` recognises the re-sampled
    window, as in training. The window is not low-pass filtered in
    incremental mode: train the classifier on unfiltered motions, or use
    the pipeline. Refitting the classifier while the recognizer runs starts
    a new stream (with a warning), as :meth:`reset` would.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import CopulaTemplateClassifier
    >>> from skcopula.streaming import StreamingRecognizer
    >>> rng = np.random.default_rng(0)
    >>> a = rng.normal(size=(200, 2)) @ [[1.0, 0.9], [0.0, 0.4]]
    >>> b = rng.normal(size=(200, 2)) @ [[1.0, -0.9], [0.0, 0.4]]
    >>> clf = CopulaTemplateClassifier().fit([a, b], ["a", "b"])
    >>> live = StreamingRecognizer(clf, window=50, hop=10)
    >>> live.update(a[:49]) is None  # not a full window yet
    True
    >>> str(live.update(a[49:120]))
    'a'
    >>> str(live.update(b[:100]))
    'b'
    """

    def __init__(
        self, classifier, *, window=300, hop=1, min_frames=None, incremental="auto"
    ):
        self.classifier = classifier
        self.window = window
        self.hop = hop
        self.min_frames = min_frames
        self.incremental = incremental
        self.reset()

    def _check(self):
        for name in ("window", "hop"):
            value = getattr(self, name)
            if not isinstance(value, Integral) or isinstance(value, bool) or value < 1:
                raise ValueError(f"{name} must be an integer >= 1; got {value!r}.")
        if self.window < 2:
            raise ValueError(f"window must be at least 2 frames; got {self.window!r}.")
        mf = self.min_frames
        if mf is not None and (
            not isinstance(mf, Integral)
            or isinstance(mf, bool)
            or not 2 <= mf <= self.window
        ):
            raise ValueError(
                f"min_frames must be an integer in [2, window={self.window}] or "
                f"None; got {mf!r}."
            )
        if self.incremental not in (True, False, "auto"):
            raise ValueError(
                f"incremental must be True, False or 'auto'; got {self.incremental!r}."
            )
        final = final_estimator(self.classifier)
        if not (hasattr(final, "predict") and hasattr(final, "classes_")):
            check_is_fitted(final)
            raise TypeError(
                "classifier must be a fitted classifier of motions (predict and "
                "classes_), or a Pipeline ending with one; got "
                f"{type(final).__name__}."
            )
        check_is_fitted(self.classifier)
        return final

    def reset(self):
        """Forget every frame received; the next update starts a new stream.

        Returns
        -------
        self : StreamingRecognizer
        """
        final = self._check()
        self.final_ = final
        self._fitted_classes = final.classes_  # identity: a refit replaces it
        possible = (
            not isinstance(self.classifier, Pipeline)
            and isinstance(final, CopulaTemplateClassifier)
            and final.measure_ == "spearman"
        )
        wanted = (
            self.hop <= INCREMENTAL_MAX_HOP
            if self.incremental == "auto"
            else self.incremental
        )
        if possible and wanted:
            self.mode_ = "incremental"
        elif isinstance(final, _TEMPLATE_ESTIMATORS):
            self.mode_ = "recompute"
        else:
            self.mode_ = "predict"
        self._m = self.classifier.n_features_in_
        self._values = np.full((self.window, self._m), np.nan)
        self._ranks = np.zeros((self.window, self._m))
        self._pos = 0
        self._count = 0
        self.n_seen_ = 0
        self.label_ = None
        self.distances_ = None
        return self

    def _push(self, x):
        """Insert one frame ``x`` (m,), dropping the oldest of a full window."""
        values, ranks, pos, count = self._values, self._ranks, self._pos, self._count
        if self.mode_ == "incremental":
            # With s = sign(v - x): [v > x] + [v = x] / 2 = (1 + s) / 2, and the
            # mid-rank of x among the others is 1 + (n_others - sum(s)) / 2.
            if count == self.window:
                y = values[pos].copy()
                values[pos] = x  # its own sign is 0; its rank is set below
                sx = np.sign(values - x)
                ranks += 0.5 * (sx - np.sign(values - y))
                ranks[pos] = 1.0 + 0.5 * (count - 1 - sx.sum(axis=0))
            else:
                values[pos] = x
                sx = np.sign(values[: count + 1] - x)
                ranks[:count] += 0.5 * (sx[:count] + 1.0)
                ranks[pos] = 1.0 + 0.5 * (count - sx.sum(axis=0))
        values[pos] = x
        self._pos = (pos + 1) % self.window
        self._count = min(self._count + 1, self.window)
        self.n_seen_ += 1

    def _window_motion(self):
        """The window's frames in time order, ``(n, m)``."""
        if self._count < self.window:
            return self._values[: self._count]
        return np.roll(self._values, -self._pos, axis=0)

    def window_matrix(self):
        """Spearman matrix of the current window.

        Returns
        -------
        rho : ndarray of shape (n_channels, n_channels)
        """
        n = self._count
        if n < 2:
            raise ValueError(f"the window holds {n} frame(s); at least 2 are needed.")
        if self.mode_ != "incremental":
            return spearman_matrix(self._window_motion())
        return spearman_from_ranks(self._ranks if n == self.window else self._ranks[:n])

    def _decide(self):
        final = self.final_
        if self.mode_ == "predict":
            self.label_ = self.classifier.predict([self._window_motion()])[0]
            return
        if self.mode_ == "incremental":
            distances = tnorm_distances(
                self.window_matrix()[np.newaxis], final.templates_, final.t_
            )
        else:
            distances = np.asarray(self.classifier.transform([self._window_motion()]))
        self.distances_ = distances[0]
        self.label_ = nearest_labels(
            distances,
            final.classes_,
            getattr(final, "thresholds_", None),
            getattr(final, "unknown_label_", None),
        )[0]

    def update(self, frames):
        """Feed new frames; return the label of the latest decision.

        Parameters
        ----------
        frames : array-like of shape (n_frames, n_channels) or (n_channels,)
            New frames in time order.

        Returns
        -------
        label : object or None
            Label of the most recent decision, None before the first.
        """
        if final_estimator(self.classifier).classes_ is not self._fitted_classes:
            warnings.warn(
                "the classifier was refitted since the stream started; the "
                "recognizer starts a new stream (reset()).",
                SkcopulaWarning,
                stacklevel=2,
            )
            self.reset()
        frames = np.asarray(frames, dtype=np.float64)
        if frames.ndim == 1:
            frames = frames[np.newaxis]
        m = self._m
        if frames.ndim != 2 or frames.shape[1] != m:
            raise ValueError(
                f"frames must have shape (n_frames, {m}) or ({m},); got {frames.shape}."
            )
        if not np.isfinite(frames).all():
            raise ValueError("frames contain NaN or infinity.")
        need = self.window if self.min_frames is None else self.min_frames
        for x in frames:
            self._push(x)
            if self._count >= need and (self.n_seen_ - need) % self.hop == 0:
                self._decide()
        return self.label_

    def predict_stream(self, frames):
        """Replay a recording frame by frame; the label in force at each frame.

        Parameters
        ----------
        frames : array-like of shape (n_frames, n_channels)
            A stream, continued from the current state.

        Returns
        -------
        labels : ndarray of object of shape (n_frames,)
            The label of the latest decision after each frame (None before
            the first decision).
        """
        frames = np.asarray(frames, dtype=np.float64)
        out = np.empty(len(frames), dtype=object)
        for i in range(len(frames)):
            out[i] = self.update(frames[i : i + 1])
        return out
