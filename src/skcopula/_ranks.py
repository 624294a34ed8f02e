"""Centred mid-ranks of many channels at once, and the constant-channel rule.

The rank engine of every rank-based measure (:mod:`skcopula.dependence`) and
of the recogniser's serial view: every channel of every motion ranked over
its frames with mid-ranks, minus their mean, a cache-sized chunk of motions
at a time (:func:`centred_midranks`, :func:`centred_midranks_rows`), and the
normalisation of a Gram matrix of such ranks into correlations, where a
channel without variation gets 0 (:func:`normalised_gram`), and the last
step of every correlation matrix, rounding clipped to [-1, 1] and the unit
diagonal (:func:`clip_correlation`). Every function
takes validated arrays.
"""

import numpy as np

from ._sequences import motion_slices

__all__ = [
    "centred_midranks",
    "centred_midranks_rows",
    "chunks",
    "clip_correlation",
    "normalised_gram",
]

# Size (bytes) of the temporary arrays of one chunk of motions. Batches are
# cut into chunks this small so that the temporaries stay in cache (measured
# faster than whole batches) and memory stays bounded for any batch.
_CHUNK_BYTES = 1 << 19


def chunks(n_motions, bytes_per_motion):
    """Slices of motions whose temporaries stay under ``_CHUNK_BYTES``."""
    return motion_slices(n_motions, bytes_per_motion, _CHUNK_BYTES)


def _is_integral(values):
    """Whether every value of an array is an integer.

    A strided sample of the values is checked first, so that real-valued
    data (the usual case after re-sampling) cost a few values, not a pass
    over the array.
    """
    flat = values.reshape(-1)
    sample = flat[:: max(1, flat.size // 64)]
    return bool(
        np.array_equal(sample, np.rint(sample))
        and np.array_equal(values, np.rint(values))
    )


def _sort_rows(values):
    """Sort every row of a 2-D array; return ``(order, sorted_values)``.

    ``order`` holds flat indices into ``values.ravel()``. When the values are
    integers of a small enough range (quantised sensors, the normal case)
    each one is packed with its frame index into one int64 key and a plain
    ``np.sort`` of the keys, which is faster than ``np.argsort``, gives both
    the order and the sorted values exactly. Otherwise ``np.argsort``.
    """
    n_frames = values.shape[1]
    row_start = np.arange(0, values.size, n_frames).reshape(-1, 1)
    bits = max(1, int(n_frames - 1).bit_length())
    sorted_values = None
    if _is_integral(values):
        low, high = values.min(), values.max()
        # Below 2**53 the shifted integers are exact in float64, and below
        # 2**(62 - bits) the packed keys fit in an int64.
        if high - low < 2.0 ** min(53, 62 - bits):
            keys = (values - low).astype(np.int64)
            keys <<= bits
            keys |= np.arange(n_frames)
            keys.sort(axis=-1)
            order = keys & ((1 << bits) - 1)
            keys >>= bits
            sorted_values = keys
    if sorted_values is None:
        order = np.argsort(values, axis=-1)
    order += row_start
    order = order.ravel()
    if sorted_values is None:
        sorted_values = values.ravel()[order]
    return order, sorted_values.ravel()


def _mend_ties(ranks, new_group):
    """Give every tie group of sorted ordinal ranks its mid-rank, in place.

    ``ranks`` are the centred ordinal ranks of a block in sorted order and
    ``new_group`` marks the first position of every run of equal values.
    The later members of the groups are consecutive positions; each run of
    them, with the position before it (the group's first member), is one
    group, whose mid-rank is its first member's rank plus half its size
    minus one. Only the tied positions are touched.
    """
    later = np.flatnonzero(~new_group)
    first = np.empty(later.size, dtype=bool)
    first[0] = True
    np.not_equal(later[1:], later[:-1] + 1, out=first[1:])
    run = np.flatnonzero(first)  # where each group's later members begin
    heads = later[run] - 1
    ends = np.empty_like(heads)
    ends[:-1] = later[run[1:] - 1]
    ends[-1] = later[-1]
    mids = ranks[heads] + (ends - heads) * 0.5
    sizes = np.empty_like(run)
    np.subtract(run[1:], run[:-1], out=sizes[:-1])
    sizes[-1] = later.size - run[-1]
    ranks[later] = np.repeat(mids, sizes)
    ranks[heads] = mids


def _midranks_block(values, out):
    """Centred mid-ranks of the rows of one small block, written into ``out``.

    ``values`` and ``out`` are C-contiguous ``(rows, T)``. One sort of every
    row (see :func:`_sort_rows`). In sorted order a run of equal values (a
    tie group) occupies positions ``start .. start + count - 1`` of its row
    and every member gets the mid-rank ``start + (count - 1) / 2``, here
    minus the mean rank ``(T - 1) / 2`` (0-based), then the ranks are
    scattered back to the frame order. With few ties (at most a quarter of
    the values after the first of their group) the ordinal ranks are
    mended group by group (:func:`_mend_ties`); otherwise one value per tie
    group is computed and repeated over the group. Mid-ranks are
    half-integers and so is their mean, hence every value is exact in
    float64, whichever way it is computed.
    """
    n_frames = values.shape[1]
    size = values.size
    flat = out.reshape(-1)
    order, sorted_values = _sort_rows(values)
    new_group = np.empty(size, dtype=bool)
    np.not_equal(sorted_values[1:], sorted_values[:-1], out=new_group[1:])
    new_group[::n_frames] = True
    n_groups = np.count_nonzero(new_group)
    centre = (n_frames - 1) / 2
    if 4 * (size - n_groups) <= size:
        ranks = np.tile(np.arange(n_frames) - centre, size // n_frames)
        if n_groups < size:
            _mend_ties(ranks, new_group)
        flat[order] = ranks
        return out
    starts = np.flatnonzero(new_group)
    counts = np.empty_like(starts)
    np.subtract(starts[1:], starts[:-1], out=counts[:-1])
    counts[-1] = size - starts[-1]
    # Positions in the row (every row starts a tie group), exact half-integers.
    mids = starts - (starts // n_frames) * n_frames
    mids = mids + ((counts - 1) * 0.5 - centre)
    flat[order] = np.repeat(mids, counts)
    return out


def centred_midranks_rows(values, out=None):
    """Centred mid-ranks of every row of a 2-D array ``(rows, T)``.

    The rows are ranked a cache-sized block at a time
    (:func:`_midranks_block`); ``out`` (C-contiguous float64 ``(rows, T)``)
    receives them when given.
    """
    values = np.ascontiguousarray(values, dtype=np.float64)
    if out is None:
        out = np.empty(values.shape)
    for part in chunks(len(values), 8 * values.shape[1]):
        _midranks_block(values[part], out[part])
    return out


def centred_midranks(batch):
    """Mid-ranks minus their mean, channel-major: ``(n, T, m)`` -> ``(n, m, T)``.

    Every channel of every motion is ranked over its frames with mid-ranks
    (average ranks of ties, as :func:`scipy.stats.rankdata`), minus their
    mean ``(T - 1) / 2`` (0-based); see :func:`_midranks_block`. The motions
    are transposed and ranked a cache-sized chunk at a time. Every value is
    a half-integer, exact in float64.
    """
    n, n_frames, m = batch.shape
    out = np.empty((n, m, n_frames))
    for part in chunks(n, 8 * n_frames * m):
        values = np.ascontiguousarray(batch[part].transpose(0, 2, 1))
        _midranks_block(values.reshape(-1, n_frames), out[part].reshape(-1, n_frames))
    return out


def clip_correlation(out, *, unit_diagonal=True):
    """Clip ``out`` (n, m, m') to [-1, 1] in place; with ``unit_diagonal``, 1 on it.

    The last step of every correlation matrix: rounding can carry an entry
    just beyond 1 in magnitude, and a channel's dependence on itself is 1.
    """
    np.clip(out, -1.0, 1.0, out=out)
    if unit_diagonal:
        diag = np.arange(out.shape[1])
        out[:, diag, diag] = 1.0
    return out


def normalised_gram(gram, weights, col_weights=None):
    """``gram_ij / sqrt(weights_i * col_weights_j)``: the constant-channel rule.

    The one place where a channel without variation is handled, for every
    measure built from a Gram matrix. ``weights`` is ``(n, m)`` (and
    ``col_weights``, for a non-symmetric product, ``(n, m')``): the sum of
    squares of a channel, exactly 0 for a channel that is constant (on the
    frames used) and at least 1/2 otherwise, since they are sums of products
    of half-integer centred mid-ranks (or of signs). Entries of a constant
    channel become 0, rounding is clipped to [-1, 1], and a symmetric Gram
    matrix (``col_weights`` None) gets the unit diagonal. ``gram`` (float64)
    is overwritten with the result.
    """
    symmetric = col_weights is None
    if symmetric:
        col_weights = weights
    rows, cols = weights <= 0, col_weights <= 0
    # Copies, taken before ``gram`` changes: the weights may be views of its
    # diagonal.
    row_w = np.where(rows, 1.0, weights)[:, :, np.newaxis]
    col_w = np.where(cols, 1.0, col_weights)[:, np.newaxis, :]
    # In place, the scale a chunk of motions at a time: the callers' Gram
    # matrices are their own temporaries, and the result holds no second or
    # third copy of them (the same divisions as ``gram / scale``).
    out = gram
    for part in chunks(len(out), 8 * out[0].size):
        out[part] /= np.sqrt(row_w[part] * col_w[part])
    motion, channel = np.nonzero(rows)
    out[motion, channel, :] = 0.0
    motion, channel = np.nonzero(cols)
    out[motion, :, channel] = 0.0
    return clip_correlation(out, unit_diagonal=symmetric)
