"""The base class of the sequence-classifier baselines.

:class:`BaseSequenceClassifier` owns everything that does not depend on the
model: validation of motions and labels, label encoding, the channel
standardisation, one seed per class, fitting one model per class (in
parallel over classes with ``n_jobs``), scoring in memory-bounded chunks, and
``predict`` / ``predict_proba`` / ``decision_function`` / ``score``. A
subclass fills two hooks:

- ``_fit_class(motions, random_state) -> (model, n_iter)``: fit the model of
  one class on that class's (standardised) motions, and say how many
  iterations its EM or clustering ran;
- ``_score_class(model, motions) -> scores``: one finite score per motion,
  higher meaning "more like this class".

and may set ``_score_copies``: about how many copies of a chunk of motions
``_score_class`` holds at once, which sizes the chunks.
"""

import logging
import warnings
from abc import abstractmethod
from contextlib import contextmanager
from numbers import Integral

import numpy as np
from joblib import Parallel, delayed
from scipy.special import softmax
from sklearn import get_config
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.utils import check_random_state
from sklearn.utils.validation import check_is_fitted
from threadpoolctl import threadpool_limits

from .._compat import MotionInputMixin, _fit_context
from .._labels import encode_sequence_labels
from .._persistence import VersionedPickleMixin
from .._sequences import motion_lengths, motion_slices, validate_motions
from ..exceptions import DegenerateModelWarning, SkcopulaWarning

__all__ = ["BaseSequenceClassifier"]

#: Score given to a motion whose class score could not be computed (NaN or
#: -inf from a collapsed model): below every finite score.
LOWEST_SCORE = -np.finfo(np.float64).max


#: Largest magnitude of a (standardised) value the models accept. They
#: square values and sum the squares over frames and channels (variances,
#: Mahalanobis and Euclidean distances); below 1e100 the squares stay far from
#: the float64 overflow at 1.8e308 even when divided by a variance floor of
#: 1e-3 and summed over 1e8 values.
MAX_MAGNITUDE = 1e100


def _standardiser(motions):
    """Return the per-channel mean and scale of all frames of ``motions``.

    Computed without overflow or underflow for any finite values: every
    channel is first divided by the power of two nearest above its largest
    magnitude (exact in floating point), so its squares stay in [0, 1], and
    the mean and standard deviation are multiplied back. On ordinary data
    the result is numpy's ``mean`` and ``std`` to the last bit.

    A channel whose standard deviation is zero, or numerically zero relative
    to its largest magnitude (below 1e-12 of it), gets the scale 1, so it
    stays constant (zero) instead of becoming NaN.
    """
    frames = _stack_frames(motions)
    peak = np.maximum(frames.max(axis=0), -frames.min(axis=0))
    _, exponent = np.frexp(peak)
    # 2**(e-1) <= peak < 2**e; never 2**1024, which overflows.
    power = np.ldexp(1.0, exponent - 1)
    scaled = frames / power
    mean = scaled.mean(axis=0)
    scale = scaled.std(axis=0)
    constant = scale <= 1e-12 * (peak / power)
    mean *= power
    scale *= power
    scale[constant] = 1.0
    return mean, scale


def _check_magnitude(motions, offset, where, hint):
    """Raise a ValueError if standardised ``motions`` exceed MAX_MAGNITUDE.

    ``offset`` is the index of the first motion in the caller's collection,
    so that the message names the motion the user passed.
    """
    frames = _stack_frames(motions)
    if frames.size == 0:  # pragma: no cover - motions have frames
        return
    largest = max(float(frames.max()), -float(frames.min()))
    if largest <= MAX_MAGNITUDE:
        return
    peaks = [max(float(m.max()), -float(m.min())) for m in motions]
    i = next(k for k, value in enumerate(peaks) if value > MAX_MAGNITUDE)
    value = peaks[i]
    raise ValueError(
        f"{where}[{offset + i}] has values of magnitude {value:.3g} after the "
        f"channel standardisation, above the {MAX_MAGNITUDE:.0e} the models "
        f"accept: their squares overflow float64 (1.8e308). {hint}"
    )


def _stack_frames(motions):
    """Return all frames of validated ``motions`` as one 2-D array."""
    if isinstance(motions, np.ndarray):
        return motions.reshape(-1, motions.shape[2])
    return np.concatenate(list(motions), axis=0)


def _normalised_times(lengths):
    """Return the normalised time ``t`` in [0, 1] of every frame.

    Frame ``j`` of a motion of ``T`` frames has ``t = j / (T - 1)``; the
    motions' times are concatenated in order.
    """
    lengths = np.asarray(lengths, dtype=np.intp)
    starts = np.repeat(np.cumsum(lengths) - lengths, lengths)
    position = np.arange(lengths.sum()) - starts
    return position / np.repeat(np.maximum(lengths - 1, 1), lengths)


def _segment_means(values, lengths):
    """Return the mean over each motion's frames of the 1-D ``values``."""
    starts = np.concatenate([[0], np.cumsum(lengths)[:-1]])
    return np.add.reduceat(values, starts) / lengths


class _RecordingFilter(logging.Filter):
    """A logging filter that keeps the records it blocks."""

    def __init__(self):
        super().__init__()
        self.records = []

    def filter(self, record):
        self.records.append(record)
        return False


@contextmanager
def _captured(logger_name):
    """Capture the log records of ``logger_name`` (and its children) and warnings.

    Inside the block, records logged to ``logger_name`` or any of its
    children are kept in the returned list instead of reaching the handlers,
    and warnings other than skcopula's own are recorded instead of shown.
    Yields a dict with lists ``"records"`` and ``"warnings"``.
    """
    logger_filter = _RecordingFilter()
    names = [logger_name] + [
        name
        for name in list(logging.Logger.manager.loggerDict)
        if name.startswith(logger_name + ".")
    ]
    loggers = [logging.getLogger(name) for name in names]
    for logger in loggers:
        logger.addFilter(logger_filter)
    out = {"records": logger_filter.records, "warnings": []}
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            yield out
        for w in caught:
            if issubclass(w.category, SkcopulaWarning):
                warnings.warn_explicit(
                    w.message, w.category, w.filename, w.lineno, source=w.source
                )
            else:
                out["warnings"].append(w)
    finally:
        for logger in loggers:
            logger.removeFilter(logger_filter)


def _call_recording_warnings(func, *args):
    """Call ``func(*args)``; return its result and the skcopula warnings raised.

    Warnings raised in joblib worker processes do not reach the parent, so
    the per-class fits return theirs, and the parent re-emits them.
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SkcopulaWarning)
        result = func(*args)
    own = [w for w in caught if issubclass(w.category, SkcopulaWarning)]
    for w in caught:
        if not issubclass(w.category, SkcopulaWarning):
            warnings.warn_explicit(
                w.message, w.category, w.filename, w.lineno, source=w.source
            )
    return result, [(str(w.message), w.category) for w in own]


class BaseSequenceClassifier(
    VersionedPickleMixin, MotionInputMixin, ClassifierMixin, BaseEstimator
):
    """Base class of the classifiers that fit one generative model per class.

    Do not use it directly; use one of the baselines
    (:class:`~skcopula.baselines.TimeClusteringClassifier`,
    :class:`~skcopula.baselines.GMMSequenceClassifier`,
    :class:`~skcopula.baselines.HMMSequenceClassifier`).

    Parameters
    ----------
    standardize : bool, default=True
        Whether to centre and scale every channel by its mean and standard
        deviation over all training frames (of all classes, so that the
        class models share one scale) before fitting and scoring. A channel
        constant in the training data gets the scale 1.
    random_state : int, RandomState instance or None, default=None
        Seeds the per-class fits: it is resolved with
        :func:`~sklearn.utils.check_random_state` in ``fit`` and one integer
        seed is drawn from it for every class, in the order of ``classes_``.
    n_jobs : int or None, default=None
        Number of jobs that fit and score the classes in parallel (joblib).
        ``None`` means 1 unless in a :func:`joblib.parallel_backend` context,
        ``-1`` means all processors.

    Notes
    -----
    The per-class problems are small (a few hundred frames, tens of
    channels), where multi-threaded BLAS costs more than it gains (ten times
    slower was measured on 2 shared cores), so fitting and scoring run with
    BLAS limited to one thread (:func:`threadpoolctl.threadpool_limits`);
    use ``n_jobs`` for parallelism.

    ``predict`` takes the class of the highest per-class score (per-frame
    log-likelihood, or minus a distance) and ``predict_proba`` the softmax
    of the scores over classes. ``decision_function`` follows scikit-learn:
    the per-class scores, shape (n_motions, n_classes), with three classes or
    more; with two classes, shape (n_motions,), the score of ``classes_[1]``
    minus that of ``classes_[0]`` (positive when ``classes_[1]`` is likelier),
    so that ``scoring="roc_auc"`` works. A score that is NaN or -inf (a
    collapsed class model) is replaced by the lowest finite float, with a
    :class:`~skcopula.exceptions.DegenerateModelWarning`.

    Scoring runs in chunks of consecutive motions whose working memory is
    about a quarter of the input's size, between 8 and 16 MiB (and at most
    scikit-learn's ``working_memory`` setting, :func:`sklearn.set_config`),
    so the peak extra memory of ``predict`` stays below the input's size
    (from about 100 motions of 300 frames x 21 channels on) and its time is
    linear in the motions; the chunked scores equal the unchunked ones.

    The standardisation is computed without overflow for any finite values
    (channels near 1e300 are scaled before they are squared). The models
    square the standardised values, so values whose magnitude exceeds 1e100
    after standardisation (raw values with ``standardize=False``, or a motion
    at predict time far outside the training range) are refused with a
    ValueError naming the motion, instead of overflowing to one class for
    every motion.

    ``fit`` takes no ``sample_weight``: the models are fitted by their
    libraries' unweighted EM or clustering. Pickles record the skcopula
    version and warn an :class:`~skcopula.exceptions.InconsistentVersionWarning`
    when another version loads them.
    """

    _parameter_constraints: dict = {
        "standardize": ["boolean"],
        "random_state": ["random_state"],
        "n_jobs": [None, Integral],
    }

    #: About how many chunk-sized arrays ``_score_class`` holds at once
    #: (measured with tracemalloc); sizes the chunks of ``decision_function``.
    _score_copies = 4

    @abstractmethod
    def __init__(self, *, standardize=True, random_state=None, n_jobs=None):
        self.standardize = standardize
        self.random_state = random_state
        self.n_jobs = n_jobs

    # hooks -----------------------------------------------------------------

    @abstractmethod
    def _fit_class(self, motions, random_state):
        """Fit the model of one class; return it and its iteration count."""

    @abstractmethod
    def _score_class(self, model, motions):
        """Return one score per motion, shape (n_motions,), higher is better."""

    # public API ------------------------------------------------------------

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y):
        """Fit one model per class.

        Parameters
        ----------
        X : collection of motions
            A 3-D array ``(n_motions, n_frames, n_channels)`` or a list of
            2-D arrays / DataFrames ``(n_frames_i, n_channels)``.
        y : array-like of shape (n_motions,)
            Class labels (ints or strings).

        Returns
        -------
        self : object
            The fitted classifier.
        """
        motions = validate_motions(self, X, reset=True)
        self.classes_, y_encoded = encode_sequence_labels(self, y, len(motions))
        if self.standardize:
            self.channel_mean_, self.channel_scale_ = _standardiser(motions)
        else:
            m = self.n_features_in_
            self.channel_mean_, self.channel_scale_ = np.zeros(m), np.ones(m)
        motions = self._transform(motions)
        _check_magnitude(
            motions,
            0,
            "X",
            "Use standardize=True, or rescale the channels."
            if not self.standardize
            else "The channels span more than float64 can hold; rescale them.",
        )
        rng = check_random_state(self.random_state)
        seeds = rng.randint(np.iinfo(np.int32).max, size=len(self.classes_))
        per_class = [
            [motions[i] for i in np.flatnonzero(y_encoded == k)]
            for k in range(len(self.classes_))
        ]
        with threadpool_limits(limits=1, user_api="blas"):
            results = Parallel(n_jobs=self.n_jobs)(
                delayed(_call_recording_warnings)(self._fit_class, motions_k, seed)
                for motions_k, seed in zip(per_class, seeds, strict=True)
            )
        labels = self.classes_.tolist()  # plain Python values for messages
        for k, (_, raised) in enumerate(results):
            for message, category in raised:
                warnings.warn(f"class {labels[k]!r}: {message}", category, stacklevel=2)
        self.class_models_ = [model for (model, _), _ in results]
        self.n_iter_ = np.array([n_iter for (_, n_iter), _ in results], dtype=np.intp)
        return self

    def decision_function(self, X):
        """Return the scores of the motions, in scikit-learn's shape.

        Parameters
        ----------
        X : collection of motions
            Motions with the channels seen in ``fit``.

        Returns
        -------
        scores : ndarray of shape (n_motions, n_classes) or (n_motions,)
            With three classes or more, the per-class scores, higher is
            better; column ``k`` belongs to ``classes_[k]``. With two
            classes, the score of ``classes_[1]`` minus that of
            ``classes_[0]``: positive when ``classes_[1]`` is likelier.
            Always finite.
        """
        scores = self._class_scores(X)
        if scores.shape[1] == 2:
            with np.errstate(over="ignore"):
                diff = scores[:, 1] - scores[:, 0]
            top = np.finfo(np.float64).max
            return np.clip(diff, -top, top)
        return scores

    def predict(self, X):
        """Return the class of the highest score for every motion.

        Parameters
        ----------
        X : collection of motions
            Motions with the channels seen in ``fit``.

        Returns
        -------
        y_pred : ndarray of shape (n_motions,)
            Predicted labels, from ``classes_``.
        """
        scores = self._class_scores(X)
        return self.classes_[np.argmax(scores, axis=1)]

    def predict_proba(self, X):
        """Return the softmax over classes of the per-class scores.

        For the likelihood-based baselines (per-frame mean log-likelihoods)
        this is the class posterior under equal priors of a model whose
        per-frame likelihoods are combined by their geometric mean; for Time
        Clustering (minus a distance) it is a monotone, normalised version of
        the scores. It is a ranking device, not a calibrated probability.

        Parameters
        ----------
        X : collection of motions
            Motions with the channels seen in ``fit``.

        Returns
        -------
        proba : ndarray of shape (n_motions, n_classes)
            Rows sum to 1; column ``k`` belongs to ``classes_[k]``.
        """
        return softmax(self._class_scores(X), axis=1)

    # helpers ---------------------------------------------------------------

    def _class_scores(self, X, chunk_bytes=None):
        """Return the finite (n_motions, n_classes) per-class scores of X.

        The motions are standardised and scored chunk by chunk: slices of
        consecutive motions (:func:`~skcopula._sequences.motion_slices`, by
        the frames of every motion) whose standardised frames plus
        ``_score_copies`` arrays of their size fit in a working-memory
        budget (:func:`_chunk_budget`); ``chunk_bytes`` overrides the budget
        (tests use it to compare with one chunk).
        """
        check_is_fitted(self, "class_models_")
        motions = validate_motions(self, X, reset=False)
        lengths = motion_lengths(motions)
        if chunk_bytes is None:
            chunk_bytes = _chunk_budget(lengths, self.n_features_in_)
        # The standardised chunk plus ``_score_copies`` arrays of its size.
        per_frame = 8 * self.n_features_in_ * (self._score_copies + 1)
        chunks = motion_slices(len(lengths), per_frame * lengths, chunk_bytes)
        scores = np.empty((len(lengths), len(self.class_models_)))
        with (
            threadpool_limits(limits=1, user_api="blas"),
            Parallel(n_jobs=self.n_jobs) as parallel,
        ):
            for chunk in chunks:
                part = self._transform(motions[chunk])
                _check_magnitude(
                    part,
                    chunk.start,
                    "X",
                    "The motion is far outside the range of the training "
                    "motions (in units of their standard deviation)."
                    if self.standardize
                    else "Use standardize=True, or rescale the channels.",
                )
                columns = parallel(
                    delayed(self._score_class)(model, part)
                    for model in self.class_models_
                )
                scores[chunk] = np.column_stack(columns)
                del part, columns
        bad = ~np.isfinite(scores) & ~(scores == np.inf)
        if bad.any():
            warnings.warn(
                f"{int(bad.sum())} of {bad.size} class scores were NaN or -inf "
                "(a collapsed class model) and were replaced by the lowest "
                "finite score.",
                DegenerateModelWarning,
                stacklevel=3,
            )
            scores[bad] = LOWEST_SCORE
        scores[scores == np.inf] = np.finfo(np.float64).max
        return scores

    def _transform(self, motions):
        """Standardise validated motions with the training mean and scale.

        Values that overflow (only possible beyond MAX_MAGNITUDE) become
        infinite and are refused by :func:`_check_magnitude`.
        """
        with np.errstate(over="ignore", invalid="ignore"):
            if isinstance(motions, np.ndarray):
                out = motions - self.channel_mean_
                out /= self.channel_scale_
                return out
            return [(m - self.channel_mean_) / self.channel_scale_ for m in motions]


#: Smallest working-memory budget of a chunk (bytes): below it the per-chunk
#: overhead (the HMM's forward loop over frames) costs more than memory gains.
MIN_CHUNK_BYTES = 8 * 2**20

#: Largest working-memory budget of a chunk (bytes). Larger chunks were
#: measured slower, not faster (Time Clustering, 10k motions of 300 x 21:
#: 11-14 CPU s with 12 MiB chunks, 14-22 s with 32 MiB, 16-22 s with 120 MiB),
#: as their temporaries leave the CPU caches; a fixed size keeps predict linear.
MAX_CHUNK_BYTES = 16 * 2**20


def _chunk_budget(lengths, n_channels):
    """Return the working-memory budget (bytes) of one chunk of scoring.

    A quarter of the (float64) input's size, kept between MIN_CHUNK_BYTES
    and MAX_CHUNK_BYTES, and at most scikit-learn's ``working_memory`` (MiB).
    """
    input_bytes = 8 * int(np.sum(lengths)) * n_channels
    limit = get_config()["working_memory"] * 2**20
    budget = max(MIN_CHUNK_BYTES, min(input_bytes // 4, MAX_CHUNK_BYTES))
    return min(budget, limit)


def _frames_and_times(motions):
    """Return the stacked frames, their normalised times and the lengths."""
    lengths = motion_lengths(motions)
    return _stack_frames(motions), _normalised_times(lengths), lengths


def _reduce_warning(what, requested, used, reason):
    """Emit the DegenerateModelWarning for a reduced model size."""
    warnings.warn(
        f"{what}={requested} is more than the data supports ({reason}); using {used}.",
        DegenerateModelWarning,
        stacklevel=3,
    )
