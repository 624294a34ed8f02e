"""Class locations and one shrunk covariance shared by the classes.

Plain mathematics on score vectors and feature rows, for the rejections of
:class:`~skcopula.rejection.OpenSetClassifier` and
:class:`~skcopula.recognizer.CopulaRecognizer`: :func:`class_locations`
(medians of held-out scores and their pooled spread),
:func:`ledoit_wolf_shrinkage` (the Ledoit-Wolf weight, in the smaller space)
and :class:`SharedCovariance` (squared Mahalanobis distances to the class
means under one shrunk covariance, with closed-form leave-one-out).
"""

import numpy as np

from .templates import leave_one_out_factor, weighted_templates

__all__ = ["SharedCovariance", "class_locations", "ledoit_wolf_shrinkage"]


def class_locations(scores, y_encoded, n_classes, min_class_size=5):
    """Median of every class's held-out scores and their pooled spread.

    The location of a class is the median of its finite scores when it has
    at least ``min_class_size`` of them, else the median of all classes'
    scores; the spread is the median absolute deviation of every score from
    its class's location, pooled over the classes (1 when it is 0 or there
    is no finite score).

    Parameters
    ----------
    scores : ndarray of shape (n_motions,)
        Held-out scores; NaN or ``inf`` where there is none.
    y_encoded : ndarray of shape (n_motions,)
        Class indices ``0 .. n_classes - 1``.
    n_classes : int
        Number of classes.
    min_class_size : int, default=5
        Scores a class needs for a location of its own.

    Returns
    -------
    locations : ndarray of shape (n_classes,)
    spread : float
    own : ndarray of shape (n_classes,) of bool
        Whether each class's location is its own (not pooled).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._covariance import class_locations
    >>> scores = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 10.0, 12.0])
    >>> locations, spread, own = class_locations(scores, np.array([0] * 5 + [1] * 2), 2)
    >>> locations.tolist(), spread, own.tolist()
    ([3.0, 4.0], 2.0, [True, False])
    """
    scores = np.asarray(scores, dtype=np.float64)
    finite = np.isfinite(scores)
    locations = np.zeros(n_classes)
    own = np.zeros(n_classes, dtype=bool)
    if not finite.any():
        return locations, 1.0, own
    values, labels = scores[finite], y_encoded[finite]
    locations[:] = np.median(values)
    for k in range(n_classes):
        mine = values[labels == k]
        if mine.size >= min_class_size:
            locations[k] = np.median(mine)
            own[k] = True
    spread = float(np.median(np.abs(values - locations[labels])))
    return locations, spread if spread > 0 else 1.0, own


def ledoit_wolf_shrinkage(R, gram=None):
    """Ledoit-Wolf shrinkage weight of centred rows ``R``, in the smaller space.

    The weight of :func:`sklearn.covariance.ledoit_wolf_shrinkage` with
    ``assume_centered=True``, from the same two sums, each computed from the
    smaller of the ``p x p`` scatter ``R^T R`` and the ``n x n`` Gram matrix
    ``R R^T``, whose squared Frobenius norms are equal: ``sum (R^T R)^2``,
    and ``sum (R^2)^T R^2 = sum_i |r_i|^4``. The cost grows with
    ``min(n, p)^2 max(n, p)``; scikit-learn's blocks always form ``p x p``
    products, ``n p^2``, which for a few hundred motions of tens of
    thousands of features is most of the fit.

    Parameters
    ----------
    R : ndarray of shape (n_rows, n_features)
        Centred rows (within-class residuals).
    gram : ndarray, default=None
        ``R R^T`` or ``R^T R`` when the caller has one (either: only its
        Frobenius norm is used); by default the smaller is computed.

    Returns
    -------
    shrinkage : float
        In ``[0, 1]``.

    Examples
    --------
    >>> import numpy as np
    >>> from sklearn import covariance
    >>> from skcopula._covariance import ledoit_wolf_shrinkage
    >>> R = np.random.default_rng(0).normal(size=(5, 40))
    >>> expected = covariance.ledoit_wolf_shrinkage(R, True)
    >>> bool(np.isclose(ledoit_wolf_shrinkage(R), expected))
    True
    """
    n, p = R.shape
    if p == 1:  # one feature: the weight changes nothing
        return 0.0
    squared_norms = np.einsum("ij,ij->i", R, R)
    trace = squared_norms.sum() / n  # trace of the scatter R^T R / n
    mu = trace / p
    if gram is None:
        gram = R @ R.T if n <= p else R.T @ R
    frobenius = float(np.einsum("ij,ij->", gram, gram)) / n**2  # |R^T R / n|^2
    fourth = float(np.dot(squared_norms, squared_norms))
    beta = (fourth / n - frobenius) / (p * n)
    delta = (frobenius - 2.0 * mu * trace + p * mu**2) / p
    beta = min(beta, delta)
    return 0.0 if beta == 0 else float(beta / delta)


class SharedCovariance:
    """Squared Mahalanobis distances to class means, one shrunk covariance.

    The covariance is that of the within-class residuals of all classes
    pooled, shrunk towards a multiple of the identity with the Ledoit-Wolf
    weight: ``C = (1 - s) R^T R / n + s mu I``, ``R`` the ``n`` residuals
    (every row minus its class mean), ``mu = trace(R^T R) / (n p)`` and
    ``s`` the weight of :func:`sklearn.covariance.ledoit_wolf_shrinkage`
    (computed by :func:`ledoit_wolf_shrinkage`). With fewer rows than
    features it is inverted in the dual (Woodbury), so the cost grows with
    ``n^2 p``, never ``p^2`` or ``p^3``.

    ``held_out_`` gives the closed-form leave-one-out distance of every
    training row to its own class: the class mean and the covariance are
    rebuilt without the row (``s`` and ``mu`` kept), which removes from the
    pooled scatter exactly ``n_k / (n_k - 1) r r^T`` (Sherman-Morrison); a
    class of one row has none (NaN).

    Parameters
    ----------
    Z : ndarray of shape (n_rows, n_features)
        Training rows.
    y_encoded : ndarray of shape (n_rows,)
        Class indices ``0 .. n_classes - 1``, every class present.

    Attributes
    ----------
    means_ : ndarray of shape (n_classes, n_features)
    shrinkage_ : float
    held_out_ : ndarray of shape (n_rows,)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._covariance import SharedCovariance
    >>> rng = np.random.default_rng(0)
    >>> Z = np.concatenate([rng.normal(c, 1.0, size=(10, 3)) for c in (0, 5)])
    >>> model = SharedCovariance(Z, np.repeat([0, 1], 10))
    >>> D = model.distances(np.array([[0.0, 0.0, 0.0], [5.0, 5.0, 5.0]]))
    >>> D.argmin(axis=1).tolist()
    [0, 1]
    """

    def __init__(self, Z, y_encoded):
        Z = np.asarray(Z, dtype=np.float64)
        y_encoded = np.asarray(y_encoded)
        n, p = Z.shape
        n_classes = int(y_encoded.max()) + 1
        counts = np.bincount(y_encoded, minlength=n_classes)
        self.means_ = weighted_templates(Z, y_encoded, n_classes)
        R = Z - self.means_[y_encoded]
        self._dual = n < p
        # The one Gram matrix of the residuals, in the smaller space: for the
        # shrinkage weight and for both inverses below.
        gram = R @ R.T if self._dual else R.T @ R
        mu = float(np.einsum("ij,ij->", R, R)) / (n * p)
        if mu > 0:
            s = min(max(ledoit_wolf_shrinkage(R, gram), 0.0), 1.0)
        else:  # no residual (one row per class): Euclidean distances
            mu, s = 1.0, 1.0
        self.shrinkage_ = s
        self._lam = s * mu
        self._R = R
        self._K = self._inverse(gram, n, s)
        # Leave-one-out: C0 from n - 1 rows, q = r^T C0^-1 r, then
        # Sherman-Morrison for the rank-one removal of b r r^T.
        K0 = self._inverse(gram, max(n - 1, 1), s)
        q = self._squared_norms(R, K0, R, self._lam, self._dual)
        own = counts[y_encoded]
        # n_k / (n_k - 1); a row alone in its class has no distance (NaN below).
        b = np.where(own > 1, leave_one_out_factor(y_encoded, n_classes), 1.0)
        beta = (1.0 - s) * b / max(n - 1, 1)
        with np.errstate(divide="ignore", invalid="ignore"):
            held = b**2 * q / (1.0 - beta * q)
        self.held_out_ = np.where((own > 1) & (held >= 0), held, np.nan)

    def _inverse(self, gram, n_rows, s):
        """The matrix of the quadratic form, for a covariance of ``n_rows`` rows.

        ``gram`` is ``R R^T`` in the dual, ``R^T R`` otherwise.
        """
        if s >= 1.0:
            return None
        eye = np.eye(gram.shape[0])
        if self._dual:
            c = n_rows * self._lam / (1.0 - s)
            return np.linalg.inv(c * eye + gram)
        return np.linalg.inv((1.0 - s) * gram / n_rows + self._lam * eye)

    @staticmethod
    def _squared_norms(D, K, R, lam, dual):
        """Row-wise ``d^T C^-1 d`` of the rows of ``D``.

        ``K`` is the matrix of :meth:`_inverse` (None: ``C = lam I``), in the
        dual (Woodbury, with the residuals ``R``) or not.
        """
        plain = np.einsum("ij,ij->i", D, D)
        if K is None:
            return plain / lam
        if dual:
            P = D @ R.T
            return (plain - np.einsum("ij,jk,ik->i", P, K, P)) / lam
        return np.einsum("ij,jk,ik->i", D, K, D)

    def state(self):
        """What :meth:`distances_of` needs: plain arrays and numbers.

        Returns
        -------
        state : dict
        """
        return {
            "means": self.means_,
            "residuals": self._R,
            "inverse": self._K,
            "ridge": self._lam,
            "dual": self._dual,
        }

    def distances(self, Z):
        """Squared Mahalanobis distance of every row to every class mean.

        Parameters
        ----------
        Z : ndarray of shape (n_rows, n_features)

        Returns
        -------
        D : ndarray of shape (n_rows, n_classes)
        """
        return self.distances_of(self.state(), Z)

    @staticmethod
    def distances_of(state, Z):
        """:meth:`distances` from a :meth:`state` (kept by a fitted model).

        Parameters
        ----------
        state : dict
        Z : ndarray of shape (n_rows, n_features)

        Returns
        -------
        D : ndarray of shape (n_rows, n_classes)
        """
        Z = np.asarray(Z, dtype=np.float64)
        K, R, lam = state["inverse"], state["residuals"], state["ridge"]
        out = np.empty((Z.shape[0], state["means"].shape[0]))
        for k, mean in enumerate(state["means"]):
            out[:, k] = SharedCovariance._squared_norms(
                Z - mean, K, R, lam, state["dual"]
            )
        return np.maximum(out, 0.0)
