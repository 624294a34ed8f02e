"""Ridge regression whose penalty is chosen by its closed-form leave-one-out error."""

import numpy as np

__all__ = ["DEFAULT_ALPHAS", "loo_ridge"]

#: Default ridge penalties (leave-one-out choice among them).
DEFAULT_ALPHAS = tuple(float(a) for a in np.logspace(-2, 4, 13))


def loo_ridge(X, Y, alphas):
    """Ridge regression with an intercept, the penalty chosen by leave-one-out.

    The leave-one-out predictions of every penalty come in closed form from
    one eigendecomposition (of the Gram matrix when there are fewer motions
    than features, of the covariance otherwise): with the hat matrix ``H``,
    the prediction of motion ``i`` by a model fitted without it is
    ``y_i - (y_i - (H y)_i) / (1 - H_ii)``. The penalty with the least mean
    squared leave-one-out error is kept (the largest one among equals), as
    :class:`sklearn.linear_model.RidgeCV` does.

    Parameters
    ----------
    X : ndarray of shape (n_samples, n_features)
    Y : ndarray of shape (n_samples, n_targets)
    alphas : sequence of float
        Penalties, all positive.

    Returns
    -------
    alpha : float
        The chosen penalty.
    coef : ndarray of shape (n_features, n_targets)
    intercept : ndarray of shape (n_targets,)
    loo : ndarray of shape (n_samples, n_targets)
        Leave-one-out predictions at the chosen penalty.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.recognizer import loo_ridge
    >>> rng = np.random.default_rng(0)
    >>> X = rng.normal(size=(20, 3))
    >>> Y = X @ np.array([[1.0], [2.0], [0.0]]) + 0.1 * rng.normal(size=(20, 1))
    >>> alpha, coef, intercept, loo = loo_ridge(X, Y, [0.01, 1.0, 100.0])
    >>> alpha, coef.round(1).ravel().tolist()
    (0.01, [1.0, 2.0, -0.0])
    """
    X = np.asarray(X, dtype=np.float64)
    Y = np.asarray(Y, dtype=np.float64)
    n, p = X.shape
    x_mean = X.mean(axis=0)
    y_mean = Y.mean(axis=0)
    Xc = X - x_mean
    Yc = Y - y_mean
    if n <= p:
        s, Q = np.linalg.eigh(Xc @ Xc.T)
        s = np.clip(s, 0.0, None)
        V = None
    else:
        Q, sv, Vt = np.linalg.svd(Xc, full_matrices=False)
        s = sv**2
        V = Vt.T
    QtY = Q.T @ Yc
    Q2 = Q**2
    best = None
    for alpha in sorted(float(a) for a in alphas):
        f = s / (s + alpha)
        fitted = Q @ (f[:, None] * QtY) + y_mean
        # The intercept adds 1/n to every leverage (the columns of Q are
        # orthogonal to the constant for the centred X).
        leverage = Q2 @ f + 1.0 / n
        residual = (Y - fitted) / np.maximum(1.0 - leverage, 1e-12)[:, None]
        error = float(np.mean(residual**2))
        if best is None or error <= best[0]:
            best = (error, alpha, Y - residual)
    _, alpha, loo = best
    if V is None:
        coef = Xc.T @ (Q @ (QtY / (s + alpha)[:, None]))
    else:
        coef = V @ ((np.sqrt(s) / (s + alpha))[:, None] * QtY)
    intercept = y_mean - x_mean @ coef
    return alpha, coef, intercept, loo
