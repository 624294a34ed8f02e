"""Distances and means of dependence matrices seen as SPD matrices.

A Spearman matrix is a correlation matrix of ranks: symmetric and positive
semi-definite, singular when a motion has fewer frames than channels or a
constant channel. Shrinkage towards the identity, ``(1 - e) P + e I``, makes
it positive definite, so the geometry of symmetric positive-definite (SPD)
matrices applies:

* log-Euclidean distance ``||log U - log P||_F`` and its Frechet mean
  ``exp(sum_i w_i log P_i / sum_i w_i)`` (closed form);
* affine-invariant (Riemannian) distance
  ``||log(P^{-1/2} U P^{-1/2})||_F = sqrt(sum_k log^2 lambda_k)`` with
  ``lambda_k`` the generalised eigenvalues of ``(U, P)``, and its Frechet
  (Karcher) mean by the usual fixed-point iteration.

Measures other than Spearman's rho (Gini's gamma, Blomqvist's beta) need not
give positive semi-definite matrices; eigenvalues below ``EIGEN_FLOOR`` are
raised to it before any logarithm, so the functions never return NaN.
"""

import numpy as np

__all__ = [
    "EIGEN_FLOOR",
    "log_euclidean_distances",
    "log_euclidean_mean",
    "riemann_distances",
    "riemann_mean",
    "shrink",
    "spd_function",
]

EIGEN_FLOOR = 1e-8
"""Least eigenvalue kept before a matrix logarithm or inverse square root."""


def _as_stack(M, name, *, finite=True):
    """``M`` as a float stack ``(n, m, m)`` of square matrices.

    With ``finite``, NaN and infinity are refused as well.
    """
    M = np.asarray(M, dtype=np.float64)
    if M.ndim == 2:
        M = M[np.newaxis]
    if M.ndim != 3 or M.shape[1] != M.shape[2]:
        raise ValueError(
            f"{name} must be a square matrix or a stack of square matrices "
            f"(n, m, m); got shape {M.shape}."
        )
    if finite and not np.isfinite(M).all():
        raise ValueError(f"{name} contains NaN or infinity.")
    return M


def _check_same_size(U, P):
    if U.shape[1] != P.shape[1]:
        raise ValueError(
            f"U holds {U.shape[1]}x{U.shape[1]} matrices but P holds "
            f"{P.shape[1]}x{P.shape[1]}."
        )


def shrink(M, shrinkage):
    """Shrink symmetric matrices towards the identity: ``(1 - e) M + e I``.

    Parameters
    ----------
    M : array-like of shape (n, m, m) or (m, m)
        Symmetric matrices (dependence matrices have a unit diagonal, which
        shrinkage keeps).
    shrinkage : float
        ``e`` in [0, 1].

    Returns
    -------
    shrunk : ndarray of the shape of ``M``

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.riemann import shrink
    >>> shrink(np.ones((2, 2)), 0.25)
    array([[1.  , 0.75],
           [0.75, 1.  ]])
    """
    arr = np.asarray(M, dtype=np.float64)
    if not 0.0 <= shrinkage <= 1.0:
        raise ValueError(f"shrinkage must lie in [0, 1]; got {shrinkage!r}.")
    out = (1.0 - shrinkage) * arr
    diag = np.arange(arr.shape[-1])
    out[..., diag, diag] += shrinkage
    return out


def spd_function(M, func, *, floor=True):
    """Apply ``func`` to the eigenvalues of symmetric matrices.

    With ``floor`` (for functions of SPD matrices such as the logarithm),
    eigenvalues are first raised to :data:`EIGEN_FLOOR`.

    Parameters
    ----------
    M : array-like of shape (n, m, m) or (m, m)
        Symmetric matrices.
    func : callable
        Elementwise function of an eigenvalue array, e.g. ``numpy.log``.
    floor : bool, default=True
        Whether to raise the eigenvalues to :data:`EIGEN_FLOOR` first; False
        for functions of any symmetric matrix, such as the exponential.

    Returns
    -------
    F : ndarray of the shape of ``M``
        ``V diag(func(max(lambda, floor))) V^T``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.riemann import spd_function
    >>> spd_function(np.diag([1.0, 4.0]), np.sqrt)
    array([[1., 0.],
           [0., 2.]])
    """
    arr = np.asarray(M, dtype=np.float64)
    vals, vecs = np.linalg.eigh(arr)
    vals = func(np.maximum(vals, EIGEN_FLOOR) if floor else vals)
    return np.matmul(vecs * vals[..., np.newaxis, :], np.swapaxes(vecs, -1, -2))


def _weights(weights, n):
    if weights is None:
        return np.full(n, 1.0 / n)
    w = np.asarray(weights, dtype=np.float64)
    if w.shape != (n,) or np.any(w < 0) or not np.isfinite(w).all() or w.sum() <= 0:
        raise ValueError(
            f"weights must be {n} non-negative finite numbers with a positive sum."
        )
    return w / w.sum()


def log_euclidean_distances(U, P):
    """Log-Euclidean distance between every matrix of ``U`` and of ``P``.

    Parameters
    ----------
    U : array-like of shape (n_motions, m, m) or (m, m)
        SPD matrices (shrink dependence matrices first).
    P : array-like of shape (n_templates, m, m) or (m, m)
        SPD templates.

    Returns
    -------
    D : ndarray of shape (n_motions, n_templates)
        ``||log U_i - log P_j||_F``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.riemann import log_euclidean_distances
    >>> log_euclidean_distances(np.eye(2) * np.e, np.eye(2)).round(6)
    array([[1.414214]])
    """
    U = _as_stack(U, "U")
    P = _as_stack(P, "P")
    _check_same_size(U, P)
    lu = spd_function(U, np.log).reshape(U.shape[0], -1)
    lp = spd_function(P, np.log).reshape(P.shape[0], -1)
    sq = (lu**2).sum(1)[:, np.newaxis] + (lp**2).sum(1)[np.newaxis] - 2.0 * lu @ lp.T
    return np.sqrt(np.maximum(sq, 0.0))


def riemann_distances(U, P):
    """Affine-invariant Riemannian distance between matrices of ``U`` and ``P``.

    Parameters
    ----------
    U : array-like of shape (n_motions, m, m) or (m, m)
        SPD matrices.
    P : array-like of shape (n_templates, m, m) or (m, m)
        SPD templates.

    Returns
    -------
    D : ndarray of shape (n_motions, n_templates)
        ``sqrt(sum_k log^2 lambda_k(P_j^{-1/2} U_i P_j^{-1/2}))``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.riemann import riemann_distances
    >>> riemann_distances(np.diag([np.e, 1.0]), np.eye(2))
    array([[1.]])
    """
    U = _as_stack(U, "U")
    P = _as_stack(P, "P")
    _check_same_size(U, P)
    U = spd_function(U, lambda v: v)  # floor the eigenvalues of U as well
    isq = spd_function(P, lambda v: 1.0 / np.sqrt(v))
    out = np.empty((U.shape[0], P.shape[0]))
    for j in range(P.shape[0]):
        inner = isq[j] @ U @ isq[j]
        vals = np.linalg.eigvalsh(inner)
        out[:, j] = np.sqrt((np.log(np.maximum(vals, EIGEN_FLOOR)) ** 2).sum(axis=1))
    return out


def log_euclidean_mean(M, weights=None):
    """Weighted log-Euclidean Frechet mean ``exp(sum_i w_i log M_i)``.

    Parameters
    ----------
    M : array-like of shape (n, m, m)
        SPD matrices.
    weights : array-like of shape (n,), default=None
        Non-negative weights (normalised to sum 1); None weighs equally.

    Returns
    -------
    mean : ndarray of shape (m, m)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.riemann import log_euclidean_mean
    >>> log_euclidean_mean(np.array([np.eye(2), 4 * np.eye(2)]))
    array([[2., 0.],
           [0., 2.]])
    """
    M = _as_stack(M, "M")
    w = _weights(weights, M.shape[0])
    logs = spd_function(M, np.log)
    return spd_function(np.tensordot(w, logs, axes=1), np.exp, floor=False)


def riemann_mean(M, weights=None, *, max_iter=50, tol=1e-10):
    """Weighted affine-invariant Frechet (Karcher) mean by fixed-point steps.

    Starting at the log-Euclidean mean ``G``, each step is
    ``G <- G^{1/2} exp(sum_i w_i log(G^{-1/2} M_i G^{-1/2})) G^{1/2}``, until
    the Frobenius norm of the tangent step is below ``tol``.

    Parameters
    ----------
    M : array-like of shape (n, m, m)
        SPD matrices.
    weights : array-like of shape (n,), default=None
        Non-negative weights (normalised to sum 1); None weighs equally.
    max_iter : int, default=50
        Most fixed-point steps.
    tol : float, default=1e-10
        Stopping tolerance on the norm of the mean tangent vector.

    Returns
    -------
    mean : ndarray of shape (m, m)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.riemann import riemann_mean
    >>> riemann_mean(np.array([np.diag([1.0, 4.0]), np.diag([4.0, 1.0])]))
    array([[2., 0.],
           [0., 2.]])
    """
    M = _as_stack(M, "M")
    w = _weights(weights, M.shape[0])
    G = log_euclidean_mean(M, w)
    if M.shape[0] == 1:
        return G
    for _ in range(max_iter):
        vals, vecs = np.linalg.eigh(G)
        vals = np.maximum(vals, EIGEN_FLOOR)
        sq = (vecs * np.sqrt(vals)) @ vecs.T
        isq = (vecs / np.sqrt(vals)) @ vecs.T
        tangent = np.tensordot(w, spd_function(isq @ M @ isq, np.log), axes=1)
        G = sq @ spd_function(tangent, np.exp, floor=False) @ sq
        if np.linalg.norm(tangent) < tol:
            break
    return (G + G.T) / 2.0
