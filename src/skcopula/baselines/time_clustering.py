"""Time Clustering: a fuzzy Takagi-Sugeno model of each class's trajectory."""

from numbers import Integral, Real
from typing import NamedTuple

import numpy as np

from .._compat import Interval, StrOptions
from ._base import (
    BaseSequenceClassifier,
    _frames_and_times,
    _reduce_warning,
    _segment_means,
)
from ._fuzzy import fuzzy_c_means, fuzzy_memberships, gustafson_kessel

__all__ = ["TimeClusterModel", "TimeClusteringClassifier", "model_trajectory"]


class TimeClusterModel(NamedTuple):
    """The fuzzy model of one class: local linear models over time.

    Attributes
    ----------
    time_centres : ndarray of shape (n_clusters,)
        Normalised-time coordinate of every cluster centre.
    slopes : ndarray of shape (n_clusters, n_channels)
        ``A_i`` of the local models ``x = A_i t + d_i``.
    intercepts : ndarray of shape (n_clusters, n_channels)
        ``d_i`` of the local models.
    fuzziness : float
        The exponent used for the memberships of time.
    n_iter : int
        Number of clustering updates run.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.baselines import TimeClusteringClassifier
    >>> t = np.linspace(0, 1, 10)[:, None]
    >>> clf = TimeClusteringClassifier(n_clusters=2).fit([t, -t], [0, 1])
    >>> clf.class_models_[0].time_centres.shape
    (2,)
    """

    time_centres: np.ndarray
    slopes: np.ndarray
    intercepts: np.ndarray
    fuzziness: float
    n_iter: int


def model_trajectory(model, times):
    """Return the output of a time-cluster model at normalised ``times``.

    ``x(t) = sum_i beta_i(t) (A_i t + d_i)``, where ``beta_i(t)`` are the
    fuzzy c-means memberships of ``t`` to the centres' time coordinates
    (Palm & Iliev).

    Parameters
    ----------
    model : TimeClusterModel
        A fitted class model.
    times : ndarray of shape (n_times,)
        Normalised times in [0, 1].

    Returns
    -------
    trajectory : ndarray of shape (n_times, n_channels)
        The model's output at every time.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.baselines.time_clustering import (
    ...     TimeClusterModel, model_trajectory)
    >>> model = TimeClusterModel(np.array([0.0, 1.0]), np.array([[1.0], [1.0]]),
    ...                          np.array([[0.0], [2.0]]), 2.0, 1)
    >>> model_trajectory(model, np.array([0.0, 0.5, 1.0])).ravel()
    array([0. , 1.5, 3. ])
    """
    times = np.asarray(times, dtype=np.float64)
    beta = fuzzy_memberships(
        (times[:, None] - model.time_centres[None, :]) ** 2, model.fuzziness
    )
    # sum_i beta_i (A_i t + d_i) = (beta t) A + beta d
    return (beta * times[:, None]) @ model.slopes + beta @ model.intercepts


def _time_segment_centres(Z, times, n_clusters):
    """Return initial centres: the means of ``n_clusters`` equal time slices."""
    order = np.argsort(times, kind="stable")
    return np.array(
        [Z[chunk].mean(axis=0) for chunk in np.array_split(order, n_clusters)]
    )


def _local_linear_models(times, frames, memberships):
    """Fit ``x = A_i t + d_i`` per cluster by weighted least squares."""
    phi = np.column_stack([times, np.ones_like(times)])  # (N, 2)
    n_clusters = memberships.shape[1]
    m = frames.shape[1]
    slopes = np.empty((n_clusters, m))
    intercepts = np.empty((n_clusters, m))
    for i in range(n_clusters):
        w = memberships[:, i]
        gram = (phi * w[:, None]).T @ phi
        # When a cluster's weight sits on one instant the slope is not
        # determined; a tiny ridge on it then gives the flat local model.
        if np.linalg.cond(gram) > 1e12:
            gram[0, 0] += 1e-10 * (np.trace(gram) + 1.0)
        rhs = (phi * w[:, None]).T @ frames
        coef = np.linalg.solve(gram, rhs)
        slopes[i], intercepts[i] = coef
    return slopes, intercepts


class TimeClusteringClassifier(BaseSequenceClassifier):
    """Time Clustering: one fuzzy Takagi-Sugeno trajectory model per class.

    Per class, the training frames augmented with their normalised time
    ``[t, x]`` (``t`` from 0 to 1 along every motion) are clustered with
    fuzzy c-means or Gustafson-Kessel. Every cluster gives a local linear
    model ``x = A_i t + d_i``, fitted by least squares weighted by the
    cluster's memberships; the class model's trajectory is the blend
    ``sum_i beta_i(t) (A_i t + d_i)``, where ``beta_i(t)`` are the fuzzy
    memberships of ``t`` to the centres' time coordinates (Palm & Iliev's
    time clustering). A motion goes to the class whose trajectory is nearest
    to it at the same normalised times: the score is minus the mean over
    frames of the distance between frame and model.

    Parameters
    ----------
    n_clusters : int, default=5
        Number of clusters (local models) per class.
    fuzziness : float, default=2.0
        The fuzziness exponent ``m > 1`` of the clustering and of the
        memberships of time.
    clustering : {"fcm", "gk"}, default="fcm"
        Fuzzy c-means, or Gustafson-Kessel (cluster-wise adaptive norms, with
        regularised covariances; slower).
    distance : {"euclidean", "sqeuclidean", "cityblock", "chebyshev"}, \
            default="euclidean"
        Distance between a frame and the model output at its time.
    time_weight : float, default=1.0
        The time coordinate is scaled so that its variance equals
        ``time_weight`` times the summed variance of the channels before
        clustering: with 1, time weighs as much as all channels together,
        which keeps the clusters local in time.
    init : {"time-segments", "k-means++"}, default="time-segments"
        Initial centres: the means of equal time slices of the frames
        (deterministic), or k-means++ seeding (uses ``random_state``).
    max_iter : int, default=100
        Largest number of clustering updates.
    tol : float, default=1e-5
        Clustering stops when no membership changes by more than ``tol``.
    standardize : bool, default=True
        Centre and scale every channel on the training frames first.
    random_state : int, RandomState instance or None, default=None
        Seeds the k-means++ initialisation (one seed per class).
    n_jobs : int or None, default=None
        Number of classes fitted and scored in parallel.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        Class labels.
    class_models_ : list of TimeClusterModel
        The model of every class, in the order of ``classes_``.
    channel_mean_ : ndarray of shape (n_features_in_,)
        Channel means used for standardisation (zeros without it).
    channel_scale_ : ndarray of shape (n_features_in_,)
        Channel scales used for standardisation (ones without it).
    n_iter_ : ndarray of shape (n_classes,)
        Number of clustering updates run for every class (at most
        ``max_iter``), in the order of ``classes_``.
    n_features_in_ : int
        Number of channels.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when the motions were DataFrames with string columns.

    See Also
    --------
    GMMSequenceClassifier : time-indexed Gaussian mixtures per class.
    HMMSequenceClassifier : Gaussian hidden Markov models per class.

    Notes
    -----
    Degenerate data: a class with fewer training frames than ``n_clusters``
    is modelled with one cluster per frame, with a
    :class:`~skcopula.exceptions.DegenerateModelWarning`. A constant channel
    is fitted exactly (flat local models); Gustafson-Kessel covariances are
    regularised (eigenvalue floor), so scores stay finite. One training
    motion per class is enough. ``fit`` takes no ``sample_weight``.

    References
    ----------
    .. [1] R. Palm and B. Iliev, "Learning of grasp behaviors for an
       artificial hand by time clustering and Takagi-Sugeno modeling", IEEE
       Int. Conf. on Fuzzy Systems, 2006.
    .. [2] Z. Ju, H. Liu, X. Zhu and Y. Xiong, "Dynamic grasp recognition
       using time clustering, Gaussian mixture models and hidden Markov
       models", Advanced Robotics, 2009.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.baselines import TimeClusteringClassifier
    >>> t = np.linspace(0, 1, 20)[:, None]
    >>> X = np.stack([np.c_[t, t**2], np.c_[t, -t], np.c_[t, t**2 + 0.01],
    ...               np.c_[t, 0.01 - t]])
    >>> clf = TimeClusteringClassifier(n_clusters=3).fit(X, ["up", "down"] * 2)
    >>> clf.predict(X).tolist()
    ['up', 'down', 'up', 'down']
    """

    _parameter_constraints: dict = {
        **BaseSequenceClassifier._parameter_constraints,
        "n_clusters": [Interval(Integral, 1, None, closed="left")],
        "fuzziness": [Interval(Real, 1.0, None, closed="neither")],
        "clustering": [StrOptions({"fcm", "gk"})],
        "distance": [
            StrOptions({"euclidean", "sqeuclidean", "cityblock", "chebyshev"})
        ],
        "time_weight": [Interval(Real, 0.0, None, closed="neither")],
        "init": [StrOptions({"time-segments", "k-means++"})],
        "max_iter": [Interval(Integral, 1, None, closed="left")],
        "tol": [Interval(Real, 0.0, None, closed="left")],
    }

    def __init__(
        self,
        n_clusters=5,
        *,
        fuzziness=2.0,
        clustering="fcm",
        distance="euclidean",
        time_weight=1.0,
        init="time-segments",
        max_iter=100,
        tol=1e-5,
        standardize=True,
        random_state=None,
        n_jobs=None,
    ):
        super().__init__(
            standardize=standardize, random_state=random_state, n_jobs=n_jobs
        )
        self.n_clusters = n_clusters
        self.fuzziness = fuzziness
        self.clustering = clustering
        self.distance = distance
        self.time_weight = time_weight
        self.init = init
        self.max_iter = max_iter
        self.tol = tol

    def _fit_class(self, motions, random_state):
        frames, times, _ = _frames_and_times(motions)
        n_clusters = self.n_clusters
        if n_clusters > frames.shape[0]:
            _reduce_warning(
                "n_clusters",
                n_clusters,
                frames.shape[0],
                f"the class has {frames.shape[0]} training frames",
            )
            n_clusters = frames.shape[0]
        channel_var = frames.var(axis=0).sum()
        time_var = times.var()
        scale = (
            np.sqrt(self.time_weight * channel_var / time_var)
            if channel_var > 0
            else 1.0
        )
        Z = np.column_stack([scale * times, frames])
        if self.init == "time-segments":
            init = _time_segment_centres(Z, times, n_clusters)
        else:
            init = None
        common = dict(
            fuzziness=self.fuzziness,
            max_iter=self.max_iter,
            tol=self.tol,
            init=init,
            random_state=random_state,
        )
        if self.clustering == "fcm":
            centres, u, n_iter = fuzzy_c_means(Z, n_clusters, **common)
        else:
            centres, u, _, n_iter = gustafson_kessel(Z, n_clusters, **common)
        slopes, intercepts = _local_linear_models(times, frames, u)
        model = TimeClusterModel(
            centres[:, 0] / scale, slopes, intercepts, float(self.fuzziness), n_iter
        )
        return model, n_iter

    def _score_class(self, model, motions):
        frames, times, lengths = _frames_and_times(motions)
        diff = frames - model_trajectory(model, times)
        if self.distance == "euclidean":
            d = np.sqrt((diff**2).sum(axis=1))
        elif self.distance == "sqeuclidean":
            d = (diff**2).sum(axis=1)
        elif self.distance == "cityblock":
            d = np.abs(diff).sum(axis=1)
        else:
            d = np.abs(diff).max(axis=1)
        return -_segment_means(d, lengths)
