"""Live recognition of a frame stream with a sliding window.

:class:`StreamingRecognizer` keeps the last ``window`` frames of a stream
(a data glove sends one frame at a time) in a ring buffer and, every ``hop``
frames, recognises the window with a fitted
:class:`~skcopula.CopulaTemplateClassifier`.

For a classifier with one Spearman block (the paper's configuration, any
``metric``, ``t`` and ``alpha``) the window's Spearman matrix is maintained
incrementally. When a frame enters and the oldest leaves, the mid-rank of
every other value of a channel changes by ``[v > x] + [v = x] / 2 - [v > y]
- [v = y] / 2`` (``x`` entering, ``y`` leaving), an ``O(window * channels)``
update; the matrix itself is one ``(channels x window) @ (window x
channels)`` product of the centred ranks, computed only when a decision is
due. Mid-ranks are half-integers, so the maintained ranks are exact and the
matrix equals :func:`skcopula.dependence.spearman_matrix` of the window to
rounding. Any other classifier (pyramid levels, marginals, other measures,
or a :class:`~sklearn.pipeline.Pipeline` such as ``LowPassResampler`` +
classifier) is supported by recomputing the window at every decision.
"""

from numbers import Integral

import numpy as np
from sklearn.pipeline import Pipeline
from sklearn.utils.validation import check_is_fitted

from .classification import CopulaTemplateClassifier

__all__ = ["StreamingRecognizer"]


def _final(estimator):
    return estimator[-1] if isinstance(estimator, Pipeline) else estimator


def _correlation_from_centred_ranks(Z):
    """Spearman matrix from centred mid-ranks ``(n, m)``, constant rule applied."""
    cov = Z.T @ Z
    var = np.diag(cov).copy()
    constant = var < 0.25
    std = np.sqrt(np.where(constant, 1.0, var))
    corr = cov / std[:, np.newaxis] / std[np.newaxis, :]
    corr[constant, :] = 0.0
    corr[:, constant] = 0.0
    np.clip(corr, -1.0, 1.0, out=corr)
    np.fill_diagonal(corr, 1.0)
    return corr


class StreamingRecognizer:
    """Recognise the last ``window`` frames of a stream every ``hop`` frames.

    Parameters
    ----------
    classifier : CopulaTemplateClassifier or Pipeline
        A fitted classifier, or a fitted pipeline whose last step is one
        (for example ``LowPassResampler`` + classifier).
    window : int, default=300
        Number of most recent frames recognised together.
    hop : int, default=1
        A decision is taken every ``hop`` frames once ``min_frames`` frames
        have arrived.
    min_frames : int, default=None
        Frames needed before the first decision; None waits for a full
        window.
    incremental : bool, default=True
        Maintain the window's Spearman matrix incrementally when the
        classifier allows it (one Spearman block, no pipeline). False
        always recomputes the window, as the reference and for benchmarks.

    Attributes
    ----------
    mode_ : {"incremental", "recompute"}
        How the window is recognised.
    n_seen_ : int
        Frames received since the last :meth:`reset`.
    label_ : object
        Label of the most recent decision (None before the first), the
        classifier's ``unknown_label_`` when the window is rejected.
    distances_ : ndarray of shape (n_classes,) or None
        Distances of the most recent decision.

    Notes
    -----
    Supported: every fitted :class:`~skcopula.CopulaTemplateClassifier`,
    alone or as the last step of a pipeline. Incremental updates need a
    classifier with ``measure="spearman"``, ``pyramid=(1,)``,
    ``marginals=None`` and ``time_channel=False`` used directly; other configurations recompute the
    window at each decision, so choose a larger ``hop`` for them (the cost
    per decision is then one batch prediction of a ``window``-frame motion).
    A pipeline that re-samples to ``n_points`` recognises the re-sampled
    window, as in training. The window is not low-pass filtered in
    incremental mode: train the classifier on unfiltered motions, or use
    the pipeline.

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
        self, classifier, *, window=300, hop=1, min_frames=None, incremental=True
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
        final = _final(self.classifier)
        if not isinstance(final, CopulaTemplateClassifier):
            raise TypeError(
                "classifier must be a fitted CopulaTemplateClassifier or a Pipeline "
                f"ending with one; got {type(final).__name__}."
            )
        check_is_fitted(final)
        return final

    def reset(self):
        """Forget every frame received; the next update starts a new stream.

        Returns
        -------
        self : StreamingRecognizer
        """
        final = self._check()
        self.final_ = final
        simple = (
            not isinstance(self.classifier, Pipeline)
            and len(final.blocks_) == 1
            and final.blocks_[0][:2] == ("dependence", "spearman")
            and not final.time_channel
            and not getattr(final, "velocity", False)
        )
        self.mode_ = "incremental" if (simple and self.incremental) else "recompute"
        m = final.n_features_in_
        self._values = np.full((self.window, m), np.nan)
        self._ranks = np.zeros((self.window, m))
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
            from .dependence import spearman_matrix

            return spearman_matrix(self._window_motion())
        filled = self._ranks if n == self.window else self._ranks[:n]
        return _correlation_from_centred_ranks(filled - (n + 1) / 2.0)

    def _decide(self):
        if self.mode_ == "incremental":
            distances = self.final_.distances_from_matrices(self.window_matrix()[None])
        else:
            distances = np.asarray(self.classifier.transform([self._window_motion()]))
        self.distances_ = distances[0]
        self.label_ = self.final_.decide(distances)[0]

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
        frames = np.asarray(frames, dtype=np.float64)
        if frames.ndim == 1:
            frames = frames[np.newaxis]
        m = self.final_.n_features_in_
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
