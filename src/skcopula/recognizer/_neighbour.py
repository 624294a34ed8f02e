"""The neighbour expert: the L1 distance of a motion to the nearest of each class.

A nearest-neighbour rule on the pool's standardised feature table (every
column centred and weighted as the template expert's, :func:`_view_weights`),
with every view scaled again so that its mean L1 norm is the same: the
distance of a motion to class ``k`` is its cityblock distance to the
nearest training motion of ``k``. With a couple of motions a class a class
mean (a template) and a ridge vote each rest on a few points; the nearest
motion keeps the shape of each of them.
"""

import numpy as np
from scipy.spatial.distance import cdist

from .._sequences import motion_slices

__all__ = ["NEIGHBOUR_BYTES", "neighbour_distances", "neighbour_weights"]

#: Working memory of one block of distances (rows times training motions).
NEIGHBOUR_BYTES = 16 * 2**20


def neighbour_weights(G, view_slices):
    """Per-column factors giving every view the same mean L1 norm of ``G``.

    ``G`` are standardised features ``(n_motions, n_features)``; the columns
    of a view get ``1 / (n_views * e)``, ``e`` the mean over the motions of
    the L1 norm of the view's part (at least ``1e-300``), so that every view
    adds about ``1 / n_views`` to the distance of two motions.

    Examples
    --------
    >>> import numpy as np
    >>> G = np.array([[1.0, -1.0, 4.0], [-1.0, 1.0, -4.0]])
    >>> neighbour_weights(G, [slice(0, 2), slice(2, 3)]).tolist()
    [0.25, 0.25, 0.125]
    """
    weights = np.ones(G.shape[1])
    for sl in view_slices:
        norm = np.mean(np.abs(G[:, sl]).sum(axis=1))
        weights[sl] = 1.0 / (max(norm, 1e-300) * len(view_slices))
    return weights


def neighbour_distances(A, table, starts, exclude_self=False):
    """L1 distance of every row of ``A`` to the nearest row of every class.

    Parameters
    ----------
    A : ndarray of shape (n, n_features)
        Rows to measure.
    table : ndarray of shape (n_train, n_features)
        Training rows, sorted by class.
    starts : ndarray of int of shape (n_classes,)
        Index in ``table`` of the first row of every class (every class has
        at least one row).
    exclude_self : bool, default=False
        ``A`` is ``table`` itself, and a row's distance to itself does not
        count: the distance of the one row of a class of one to its own
        class is ``inf``.

    Returns
    -------
    distances : ndarray of shape (n, n_classes)
        Every pair's distance is computed on its own (``cdist``), so a row's
        distances do not depend on the rows measured with it; blocks of
        rows bound the working memory to :data:`NEIGHBOUR_BYTES`.

    Examples
    --------
    >>> import numpy as np
    >>> table = np.array([[0.0, 0.0], [1.0, 0.0], [5.0, 5.0]])
    >>> neighbour_distances(np.array([[4.0, 4.0]]), table, np.array([0, 2])).tolist()
    [[7.0, 2.0]]
    >>> neighbour_distances(table, table, np.array([0, 2]), exclude_self=True)[2]
    array([ 9., inf])
    """
    out = np.empty((len(A), len(starts)))
    for block in motion_slices(len(A), 8 * max(len(table), 1), NEIGHBOUR_BYTES):
        d = cdist(A[block], table, "cityblock")
        if exclude_self:
            d[np.arange(len(d)), np.arange(len(table))[block]] = np.inf
        out[block] = np.minimum.reduceat(d, starts, axis=1)
    return out
