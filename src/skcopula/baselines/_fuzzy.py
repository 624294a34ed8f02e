"""Fuzzy clustering: fuzzy c-means and Gustafson-Kessel, as plain functions.

Both minimise the fuzzy objective ``J = sum_k sum_i u_ki^m D_ki`` over the
memberships ``u`` (rows sum to 1) and the centres ``v``, by alternating the
two closed-form updates (Bezdek's fuzzy c-means):

- memberships ``u_ki = 1 / sum_j (D_ki / D_kj)^(1 / (m - 1))``;
- centres ``v_i = sum_k u_ki^m x_k / sum_k u_ki^m``.

Fuzzy c-means uses the squared Euclidean distance ``D_ki = |x_k - v_i|^2``.
Gustafson-Kessel gives each cluster its own norm-inducing matrix ``A_i =
det(F_i)^(1/d) F_i^-1`` from its fuzzy covariance ``F_i``, so clusters can be
elongated along any direction while their volumes stay fixed
(``det A_i = 1``); the covariances are regularised as in Babuska, van der Veen
and Kaymak (2002): eigenvalues are clipped at ``max_eigenvalue /
max_condition`` (and a small multiple of the identity is added) so a cluster
lying in a subspace (a constant channel, fewer points than dimensions) keeps
an invertible, finite norm.
"""

import numpy as np
from sklearn.utils import check_random_state

__all__ = ["fuzzy_c_means", "fuzzy_memberships", "gustafson_kessel"]


def fuzzy_memberships(sq_distances, fuzziness):
    """Return fuzzy c-means memberships from squared distances.

    Parameters
    ----------
    sq_distances : ndarray of shape (n_samples, n_clusters)
        Non-negative (squared) distances of every sample to every centre.
    fuzziness : float
        The fuzziness exponent ``m > 1``.

    Returns
    -------
    memberships : ndarray of shape (n_samples, n_clusters)
        ``u_ki = 1 / sum_j (D_ki / D_kj)^(1 / (m - 1))``; rows sum to 1. A
        sample that sits on one or more centres (distance 0) belongs to those
        centres only, in equal parts.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.baselines._fuzzy import fuzzy_memberships
    >>> fuzzy_memberships(np.array([[1.0, 1.0], [1.0, 3.0], [0.0, 2.0]]), 2.0)
    array([[0.5 , 0.5 ],
           [0.75, 0.25],
           [1.  , 0.  ]])
    """
    d = np.asarray(sq_distances, dtype=np.float64)
    d_min = d.min(axis=1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = (d_min / d) ** (1.0 / (fuzziness - 1.0))
    ratio = np.where(d == d_min, 1.0, ratio)
    ratio = np.nan_to_num(ratio, nan=0.0)
    return ratio / ratio.sum(axis=1, keepdims=True)


def _check_inputs(X, n_clusters, fuzziness):
    X = np.asarray(X, dtype=np.float64)
    if X.ndim != 2:
        raise ValueError(f"X must be 2-D (n_samples, n_features); got {X.ndim}-D.")
    if not 1 <= n_clusters <= X.shape[0]:
        raise ValueError(
            f"n_clusters must be between 1 and n_samples={X.shape[0]}; "
            f"got {n_clusters}."
        )
    if not fuzziness > 1.0:
        raise ValueError(f"fuzziness must be > 1; got {fuzziness}.")
    return X


def _initial_centres(X, n_clusters, init, random_state):
    """Return initial centres: given, or k-means++-style seeding."""
    if init is not None and not isinstance(init, str):
        centres = np.array(init, dtype=np.float64)
        if centres.shape != (n_clusters, X.shape[1]):
            raise ValueError(
                f"init must have shape {(n_clusters, X.shape[1])}; got {centres.shape}."
            )
        return centres
    rng = check_random_state(random_state)
    centres = [X[rng.randint(X.shape[0])]]
    closest = ((X - centres[0]) ** 2).sum(axis=1)
    for _ in range(1, n_clusters):
        total = closest.sum()
        if total > 0:
            index = rng.choice(X.shape[0], p=closest / total)
        else:  # every point coincides with a centre already
            index = rng.randint(X.shape[0])
        centres.append(X[index])
        closest = np.minimum(closest, ((X - X[index]) ** 2).sum(axis=1))
    return np.array(centres)


#: Samples per block of the fuzzy c-means update. The update is a few
#: passes over (n_samples, n_features) and (n_samples, n_clusters) arrays;
#: a block's temporaries stay in the CPU caches, so an iteration costs the
#: same per sample for any number of samples (measured on 22 features: 0.33
#: ms per 1000 samples at 30k samples and 0.43 ms at 300k unblocked, 0.23
#: ms at both in blocks of 8192).
_BLOCK_ROWS = 8192


def _row_blocks(n_rows):
    """Slices of ``_BLOCK_ROWS`` consecutive rows (the last one shorter)."""
    return [slice(s, s + _BLOCK_ROWS) for s in range(0, n_rows, _BLOCK_ROWS)]


def _membership_update(X, u, fuzziness, distances):
    """Memberships (into ``u``), block by block, and the next centres.

    ``distances(block, rows)`` gives the squared distances of the samples
    ``X[rows]`` (``block``) to every centre. Returns the centres of the new
    memberships (``sum_k u_ki^m x_k / sum_k u_ki^m``, summed over the
    blocks) and the largest change of a membership from the values ``u``
    held before.
    """
    num = np.zeros((u.shape[1], X.shape[1]))
    den = np.zeros(u.shape[1])
    change = 0.0
    for rows in _row_blocks(X.shape[0]):
        block = X[rows]
        d = distances(block, rows)
        np.maximum(d, 0.0, out=d)
        new = fuzzy_memberships(d, fuzziness)
        change = max(change, float(np.abs(new - u[rows]).max()))
        u[rows] = new
        um = new**fuzziness
        num += um.T @ block
        den += um.sum(axis=0)
    return num / den[:, None], change


def _fcm_update(X, x_sq, centres, u, fuzziness):
    """:func:`_membership_update` with squared Euclidean distances."""
    c_sq = (centres**2).sum(axis=1)

    def distances(block, rows):
        return x_sq[rows, None] - 2.0 * block @ centres.T + c_sq

    return _membership_update(X, u, fuzziness, distances)


def fuzzy_c_means(
    X,
    n_clusters,
    *,
    fuzziness=2.0,
    max_iter=100,
    tol=1e-6,
    init=None,
    random_state=None,
):
    """Cluster ``X`` with fuzzy c-means (Bezdek).

    Parameters
    ----------
    X : array-like of shape (n_samples, n_features)
        The samples.
    n_clusters : int
        Number of clusters, between 1 and ``n_samples``.
    fuzziness : float, default=2.0
        The exponent ``m > 1``; the larger, the softer the memberships.
    max_iter : int, default=100
        Largest number of alternating updates.
    tol : float, default=1e-6
        Stop when no membership changes by more than ``tol``.
    init : ndarray of shape (n_clusters, n_features) or None, default=None
        Initial centres; None draws them with k-means++ seeding.
    random_state : int, RandomState instance or None, default=None
        Seeds the k-means++ initialisation (unused when ``init`` is given).

    Returns
    -------
    centres : ndarray of shape (n_clusters, n_features)
        The cluster centres.
    memberships : ndarray of shape (n_samples, n_clusters)
        Fuzzy memberships; every row sums to 1.
    n_iter : int
        Number of updates run.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.baselines._fuzzy import fuzzy_c_means
    >>> X = np.array([[0.0], [0.1], [10.0], [10.1]])
    >>> centres, u, _ = fuzzy_c_means(X, 2, random_state=0)
    >>> np.sort(centres.ravel()).round(2)
    array([ 0.05, 10.05])
    """
    X = _check_inputs(X, n_clusters, fuzziness)
    centres = _initial_centres(X, n_clusters, init, random_state)
    x_sq = np.einsum("ij,ij->i", X, X)  # no (n_samples, n_features) temporary
    # Each pass computes the memberships to the centres and, from them, the
    # next centres (the two updates of an iteration, fused block by block).
    u = np.zeros((X.shape[0], n_clusters))
    following, _ = _fcm_update(X, x_sq, centres, u, fuzziness)
    n_iter = 0
    for n_iter in range(1, max_iter + 1):  # noqa: B007
        centres = following
        following, change = _fcm_update(X, x_sq, centres, u, fuzziness)
        if change <= tol:
            break
    return centres, u, n_iter


def _gk_norms(X, centres, u, fuzziness, reg_covar, max_condition):
    """Regularised fuzzy covariances and the GK norm of every cluster.

    The scatter matrices are summed block by block (see ``_BLOCK_ROWS``).
    Returns the covariances ``(c, d, d)``, their eigenvectors ``(c, d, d)``
    and the weight of every eigen-direction in the squared GK distance
    ``(c, d)``: ``A_i = det(F_i)^(1/d) F_i^-1``.
    """
    n_clusters, d = centres.shape
    scatter = np.zeros((n_clusters, d, d))
    total = np.zeros(n_clusters)
    for rows in _row_blocks(X.shape[0]):
        block = X[rows]
        um = u[rows] ** fuzziness
        for i in range(n_clusters):
            diff = block - centres[i]
            scatter[i] += (diff * um[:, i, None]).T @ diff
        total += um.sum(axis=0)
    covariances = np.empty((n_clusters, d, d))
    vectors = np.empty((n_clusters, d, d))
    weights = np.empty((n_clusters, d))
    for i in range(n_clusters):
        eigval, eigvec = np.linalg.eigh(scatter[i] / total[i])
        top = max(eigval.max(), 0.0)
        floor = max(top / max_condition, reg_covar)
        eigval = np.maximum(eigval, floor) + reg_covar
        covariances[i] = (eigvec * eigval) @ eigvec.T
        # A_i = det(F)^(1/d) F^-1: scale each eigen-direction accordingly.
        weights[i] = np.exp(np.log(eigval).sum() / d) / eigval
        vectors[i] = eigvec
    return covariances, vectors, weights


def _gk_update(X, centres, vectors, weights, u, fuzziness):
    """:func:`_membership_update` with the GK norms of :func:`_gk_norms`."""
    n_clusters = centres.shape[0]

    def distances(block, rows):
        d = np.empty((block.shape[0], n_clusters))
        for i in range(n_clusters):
            proj = (block - centres[i]) @ vectors[i]
            d[:, i] = (proj**2 * weights[i]).sum(axis=1)
        return d

    return _membership_update(X, u, fuzziness, distances)


def gustafson_kessel(
    X,
    n_clusters,
    *,
    fuzziness=2.0,
    max_iter=100,
    tol=1e-6,
    init=None,
    reg_covar=1e-6,
    max_condition=1e6,
    random_state=None,
):
    """Cluster ``X`` with the Gustafson-Kessel fuzzy algorithm.

    Parameters
    ----------
    X : array-like of shape (n_samples, n_features)
        The samples.
    n_clusters : int
        Number of clusters, between 1 and ``n_samples``.
    fuzziness : float, default=2.0
        The exponent ``m > 1``.
    max_iter : int, default=100
        Largest number of alternating updates.
    tol : float, default=1e-6
        Stop when no membership changes by more than ``tol``.
    init : ndarray of shape (n_clusters, n_features) or None, default=None
        Initial centres; None draws them with k-means++ seeding. The first
        memberships are those of fuzzy c-means around these centres.
    reg_covar : float, default=1e-6
        Added to the eigenvalues of every fuzzy covariance (and their least
        value), so each norm stays finite.
    max_condition : float, default=1e6
        Eigenvalues below ``max_eigenvalue / max_condition`` are raised to it
        (Babuska et al.'s condition-number constraint).
    random_state : int, RandomState instance or None, default=None
        Seeds the k-means++ initialisation.

    Returns
    -------
    centres : ndarray of shape (n_clusters, n_features)
        The cluster centres.
    memberships : ndarray of shape (n_samples, n_clusters)
        Fuzzy memberships; every row sums to 1.
    covariances : ndarray of shape (n_clusters, n_features, n_features)
        The regularised fuzzy covariance of every cluster.
    n_iter : int
        Number of updates run.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.baselines._fuzzy import gustafson_kessel
    >>> rng = np.random.default_rng(0)
    >>> t = rng.uniform(-5, 5, 100)
    >>> X = np.r_[np.c_[t, 0.05 * rng.normal(size=100)],
    ...           np.c_[t, 1 + 0.05 * rng.normal(size=100)]]
    >>> centres, u, cov, _ = gustafson_kessel(X, 2, init=[[0, 0], [0, 1]])
    >>> centres[:, 1].round(1)
    array([0., 1.])
    >>> bool((u[:100, 0] > 0.5).all() and (u[100:, 0] < 0.5).all())
    True
    """
    X = _check_inputs(X, n_clusters, fuzziness)
    centres = _initial_centres(X, n_clusters, init, random_state)
    u = np.zeros((X.shape[0], n_clusters))
    x_sq = np.einsum("ij,ij->i", X, X)
    following, _ = _fcm_update(X, x_sq, centres, u, fuzziness)
    n_iter = 0
    covariances = None
    for n_iter in range(1, max_iter + 1):  # noqa: B007
        centres = following
        covariances, vectors, weights = _gk_norms(
            X, centres, u, fuzziness, reg_covar, max_condition
        )
        following, change = _gk_update(X, centres, vectors, weights, u, fuzziness)
        if change <= tol:
            break
    return centres, u, covariances, n_iter
