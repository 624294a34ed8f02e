"""The paper's evaluation protocols: its splitters.

Section IV of the paper evaluates every method the same way: the motions of
each class are divided into ten equal parts, *one* part trains the templates
and the other nine test them. :class:`InvertedStratifiedKFold` is that
protocol as a scikit-learn splitter: a stratified k-fold with train and test
swapped. Its ``n_train`` option trains on exactly ``n_train`` motions of every
class instead ("one trial per class").

Across subjects (Section IV.C, "different persons"), pass the subject of
every motion as ``groups`` and use scikit-learn's
:class:`~sklearn.model_selection.LeaveOneGroupOut`: every test fold is then
exactly one subject, never seen in training::

    cross_val_score(clf, X, y, groups=subjects, cv=LeaveOneGroupOut())

:class:`InvertedStratifiedKFold` ignores ``groups``; it stratifies within
class only.

Open-set recognition (eq. 11, a motion farther than the threshold from every
template is not recognised) is tested with :class:`HeldOutClassSplit`: some
classes never appear in training, and the right answer for their motions is
the classifier's unknown label.

The recognition and open-set metrics and scorers (:func:`~skcopula.metrics.recognition_rate`,
``recognition_rate_scorer``, :func:`~skcopula.metrics.make_open_set_scorer`
...) now live in
:mod:`skcopula.metrics`. They are re-exported here for one release, as
plain aliases of the same objects: import them from ``skcopula.metrics``;
the names here will be removed in the next release.
"""

import numbers

import numpy as np
from sklearn.model_selection import BaseCrossValidator, StratifiedKFold
from sklearn.utils import check_random_state

from ._compat import _num_samples
from ._labels import check_sequence_labels

# Deprecated aliases, for one release: import these from skcopula.metrics.
from .metrics import (  # noqa: F401
    known_rejection_rate,
    known_rejection_rate_scorer,
    make_open_set_scorer,
    open_set_accuracy,
    open_set_accuracy_scorer,
    recognised_accuracy,
    recognised_accuracy_scorer,
    recognition_rate,
    recognition_rate_scorer,
    rejection_rate,
    rejection_rate_scorer,
    unknown_auroc,
    unknown_auroc_scorer,
    unknown_rejection_at,
    unknown_rejection_at_scorer,
    unknown_rejection_rate,
    unknown_rejection_rate_scorer,
    unknown_score,
)

__all__ = [
    "HeldOutClassSplit",
    "InvertedStratifiedKFold",
    "known_rejection_rate",
    "known_rejection_rate_scorer",
    "make_open_set_scorer",
    "open_set_accuracy",
    "open_set_accuracy_scorer",
    "recognised_accuracy",
    "recognised_accuracy_scorer",
    "recognition_rate",
    "recognition_rate_scorer",
    "rejection_rate",
    "rejection_rate_scorer",
    "unknown_auroc",
    "unknown_auroc_scorer",
    "unknown_rejection_at",
    "unknown_rejection_at_scorer",
    "unknown_rejection_rate",
    "unknown_rejection_rate_scorer",
    "unknown_score",
]


# --------------------------------------------------------------------------
# Splitters


def _check_int(value, name, minimum):
    """Raise a ValueError unless ``value`` is an int at least ``minimum``."""
    if not isinstance(value, numbers.Integral) or isinstance(value, bool):
        raise ValueError(f"{name} must be an int >= {minimum}; got {value!r}.")
    if value < minimum:
        raise ValueError(f"{name} must be an int >= {minimum}; got {value}.")
    return int(value)


def _check_shuffle(shuffle, random_state):
    """Check the ``shuffle`` / ``random_state`` pair as scikit-learn does."""
    if not isinstance(shuffle, bool | np.bool_):
        raise TypeError(f"shuffle must be True or False; got {shuffle!r}.")
    if not shuffle and random_state is not None:
        raise ValueError(
            "Setting random_state has no effect since shuffle is False; "
            "leave random_state=None or set shuffle=True."
        )


def _split_labels(X, y):
    """Validate ``y`` against ``len(X)``; return labels, classes and counts."""
    if y is None:
        raise ValueError(
            "y is required: the split is stratified by class, one label per motion."
        )
    y = check_sequence_labels(y, _num_samples(X))
    classes, y_encoded, counts = np.unique(y, return_inverse=True, return_counts=True)
    return y, classes, y_encoded, counts


def _check_class_sizes(classes, counts, n_splits, n_train):
    """Raise a ValueError naming the first class too small for the protocol."""
    if n_train is None:
        needed = n_splits
        reason = f"n_splits={n_splits} (one part per split)"
    else:
        needed = n_train + 1
        reason = f"n_train={n_train} (n_train to train and one to test)"
    small = np.flatnonzero(counts < needed)
    if small.size:
        k = small[0]
        label = classes[k].item() if hasattr(classes[k], "item") else classes[k]
        raise ValueError(
            f"Class {label!r} has {counts[k]} motion(s), but {needed} are "
            f"needed for {reason}; {small.size} class(es) are too small."
        )


def _train_masks(y_encoded, n_classes, n_splits, n_train, shuffle, rng):
    """Yield one boolean train mask per split (one part or n_train per class)."""
    n = y_encoded.shape[0]
    if n_train is None:
        # The test fold of a stratified k-fold is one part of every class.
        skf = StratifiedKFold(
            n_splits, shuffle=shuffle, random_state=rng if shuffle else None
        )
        for _, part in skf.split(np.zeros(n), y_encoded):
            mask = np.zeros(n, dtype=bool)
            mask[part] = True
            yield mask
        return
    members = []
    for k in range(n_classes):
        idx = np.flatnonzero(y_encoded == k)
        members.append(rng.permutation(idx) if shuffle else idx)
    for i in range(n_splits):
        mask = np.zeros(n, dtype=bool)
        for idx in members:
            mask[idx[(i * n_train + np.arange(n_train)) % idx.size]] = True
        yield mask


class _FixedSplits(BaseCrossValidator):
    """A splitter whose number of splits is its ``n_splits``, whatever the data."""

    def _set_split_parameters(self, n_splits, shuffle, random_state, n_train):
        """Check and store the parameters every protocol shares."""
        self.n_splits = _check_int(n_splits, "n_splits", 1 if n_train else 2)
        if n_train is not None:
            n_train = _check_int(n_train, "n_train", 1)
        _check_shuffle(shuffle, random_state)
        self.shuffle = shuffle
        self.random_state = random_state
        self.n_train = n_train

    def _masks(self, classes, y_encoded, counts):
        """Check the class sizes; return the random state and the train masks.

        The masks are a generator: they draw from the random state only as
        they are read.
        """
        _check_class_sizes(classes, counts, self.n_splits, self.n_train)
        rng = check_random_state(self.random_state)
        masks = _train_masks(
            y_encoded, classes.size, self.n_splits, self.n_train, self.shuffle, rng
        )
        return rng, masks

    def get_n_splits(self, X=None, y=None, groups=None):
        """Return the number of splits, ``n_splits``.

        Parameters
        ----------
        X, y, groups : object, default=None
            Ignored, exist for API compatibility.

        Returns
        -------
        n_splits : int
            The number of splits.
        """
        return self.n_splits


class InvertedStratifiedKFold(_FixedSplits):
    """Stratified k-fold with train and test swapped: one part trains.

    The paper's protocol (Section IV.B): the motions of every class are
    divided into ``n_splits`` near-equal parts; in split ``i`` part ``i`` of
    every class trains and all the other parts test, so every part trains
    once. Parts of one class differ in size by at most one motion, and the
    training sets of the splits differ in size by at most one motion
    (the train set of split ``i`` is the test set of
    :class:`~sklearn.model_selection.StratifiedKFold` with the same
    arguments).

    With ``n_train`` set, split ``i`` trains on exactly ``n_train`` motions
    of every class and tests on the rest. The splits cycle through each
    class's motions: split ``i`` trains on the class's motions at positions
    ``i * n_train, ..., i * n_train + n_train - 1`` (modulo the class size)
    in order of appearance, or in a random order if ``shuffle``. When a class
    has fewer than ``n_splits * n_train`` motions the cycle wraps and its
    training motions repeat across splits.

    Only ``len(X)`` is used, so ``X`` may be any collection of motions (a
    3-D array, a list of 2-D arrays of different lengths, a list of
    DataFrames).

    Parameters
    ----------
    n_splits : int, default=10
        Number of splits; without ``n_train`` also the number of parts of
        each class. At least 2 (at least 1 with ``n_train``).
    shuffle : bool, default=False
        Whether to assign each class's motions to parts (or, with
        ``n_train``, to order them) at random rather than in order of
        appearance.
    random_state : int, RandomState instance or None, default=None
        Seed of the shuffle; an int gives the same splits on every call.
        Must be None when ``shuffle=False``.
    n_train : int or None, default=None
        If set, the number of training motions per class in every split.

    See Also
    --------
    sklearn.model_selection.StratifiedKFold : The usual protocol, one part tests.
    sklearn.model_selection.LeaveOneGroupOut : Across subjects, with ``groups``.
    HeldOutClassSplit : The same protocol with some classes never trained.

    Notes
    -----
    ``groups`` is accepted and ignored: stratification is within class only.
    For across-subject evaluation use
    :class:`~sklearn.model_selection.LeaveOneGroupOut` with ``groups``.

    ``split`` raises a ValueError when a class has fewer than ``n_splits``
    motions (without ``n_train``) or fewer than ``n_train + 1`` motions (with
    ``n_train``): such a class would have no template in some split, or no
    motion to test.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.model_selection import InvertedStratifiedKFold
    >>> X = [np.zeros((5 + i, 2)) for i in range(6)]  # motions of 5..10 frames
    >>> y = [0, 0, 0, 1, 1, 1]
    >>> cv = InvertedStratifiedKFold(n_splits=3)
    >>> for train, test in cv.split(X, y):
    ...     print(train, test)
    [0 3] [1 2 4 5]
    [1 4] [0 2 3 5]
    [2 5] [0 1 3 4]
    >>> cv = InvertedStratifiedKFold(n_splits=2, n_train=2)
    >>> for train, test in cv.split(X, y):
    ...     print(train, test)
    [0 1 3 4] [2 5]
    [0 2 3 5] [1 4]
    """

    def __init__(self, n_splits=10, *, shuffle=False, random_state=None, n_train=None):
        self._set_split_parameters(n_splits, shuffle, random_state, n_train)

    def split(self, X, y, groups=None):
        """Generate indices to split the motions into training and test set.

        Parameters
        ----------
        X : collection of motions
            Only its length is used.
        y : array-like of shape (n_motions,)
            Class labels; the split is stratified by them.
        groups : object, default=None
            Ignored (use :class:`~sklearn.model_selection.LeaveOneGroupOut`
            to split by subject).

        Yields
        ------
        train : ndarray of int
            Indices of the training motions of the split, sorted.
        test : ndarray of int
            Indices of the test motions of the split, sorted.

        Raises
        ------
        ValueError
            If ``y`` is missing, does not hold one label per motion, or a
            class has too few motions (see Notes of the class).
        """
        _, classes, y_encoded, counts = _split_labels(X, y)
        _, masks = self._masks(classes, y_encoded, counts)
        indices = np.arange(y_encoded.shape[0])
        for mask in masks:
            yield indices[mask], indices[~mask]


class HeldOutClassSplit(_FixedSplits):
    """Open-set protocol: some classes never train and must be rejected.

    In split ``i``, ``n_unknown_classes`` classes are held out: none of their
    motions trains, all of them test, and the right answer for them is the
    classifier's unknown label. The other (known) classes are split as by
    :class:`InvertedStratifiedKFold` with the same ``n_splits``, ``shuffle``
    and ``n_train``: one part (or ``n_train`` motions) of every known class
    trains, the rest tests. The held-out classes cycle through the sorted
    classes (or a random order of them if ``shuffle``): split ``i`` holds out
    classes ``i * n_unknown_classes, ...`` modulo the number of classes.

    Score it with :data:`open_set_accuracy_scorer`.

    Parameters
    ----------
    n_splits : int, default=10
        Number of splits (and of parts of each class without ``n_train``).
    n_unknown_classes : int, default=1
        Number of classes held out of training in every split; less than
        the number of classes.
    shuffle : bool, default=False
        Whether to order the classes and assign motions to parts at random.
    random_state : int, RandomState instance or None, default=None
        Seed of the shuffle. Must be None when ``shuffle=False``.
    n_train : int or None, default=None
        If set, the number of training motions per known class.

    See Also
    --------
    InvertedStratifiedKFold : The closed-set protocol.
    open_set_accuracy : The score of this protocol.

    Notes
    -----
    Every class is held out in some split and known in others, so every
    class must satisfy the size requirement of :class:`InvertedStratifiedKFold`.
    ``groups`` is ignored.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.model_selection import HeldOutClassSplit
    >>> X = np.zeros((6, 8, 2))  # six motions of 8 frames and 2 channels
    >>> y = ["a", "a", "b", "b", "c", "c"]
    >>> cv = HeldOutClassSplit(n_splits=2, n_unknown_classes=1)
    >>> for train, test in cv.split(X, y):  # "a", then "b" never trains
    ...     print(train, test)
    [2 4] [0 1 3 5]
    [1 5] [0 2 3 4]
    """

    def __init__(
        self,
        n_splits=10,
        *,
        n_unknown_classes=1,
        shuffle=False,
        random_state=None,
        n_train=None,
    ):
        self._set_split_parameters(n_splits, shuffle, random_state, n_train)
        self.n_unknown_classes = _check_int(n_unknown_classes, "n_unknown_classes", 1)

    def split(self, X, y, groups=None):
        """Generate indices to split the motions into training and test set.

        Parameters
        ----------
        X : collection of motions
            Only its length is used.
        y : array-like of shape (n_motions,)
            Class labels.
        groups : object, default=None
            Ignored.

        Yields
        ------
        train : ndarray of int
            Indices of the training motions (known classes only), sorted.
        test : ndarray of int
            Indices of the test motions, sorted.

        Raises
        ------
        ValueError
            If ``y`` is missing or wrong, ``n_unknown_classes`` leaves no
            known class, or a class has too few motions.
        """
        _, classes, y_encoded, counts = _split_labels(X, y)
        u = self.n_unknown_classes
        if u >= classes.size:
            raise ValueError(
                f"n_unknown_classes={u} must be less than the number of classes "
                f"({classes.size}) so that some class is known."
            )
        # The masks are drawn lazily, after the order of the held-out classes.
        rng, masks = self._masks(classes, y_encoded, counts)
        order = (
            rng.permutation(classes.size) if self.shuffle else np.arange(classes.size)
        )
        indices = np.arange(y_encoded.shape[0])
        for i, mask in enumerate(masks):
            unknown = order[(i * u + np.arange(u)) % classes.size]
            mask &= ~np.isin(y_encoded, unknown)
            yield indices[mask], indices[~mask]
