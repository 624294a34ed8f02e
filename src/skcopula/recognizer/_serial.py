"""Rank correlations of every channel with itself later, from one ranking.

The kernel of the recogniser's ``"autocorrelation"`` view, which also gives
the ``"dependence"`` view's Spearman matrices from the same ranks.
"""

import numpy as np

from .._ranks import centred_midranks_rows, chunks, normalised_gram
from .._segments import with_velocity

__all__ = ["SERIAL_MAX_POINTS", "serial_lags"]

#: Longest re-sampled length of the "autocorrelation" view (frames).
SERIAL_MAX_POINTS = 256


def serial_lags(n_frames):
    """Lags of the "autocorrelation" view: 1, 2, 4, ... up to ``n_frames / 2``.

    Parameters
    ----------
    n_frames : int
        Frames of the re-sampled motions (at least 2).

    Returns
    -------
    lags : tuple of int

    Examples
    --------
    >>> from skcopula.recognizer import serial_lags
    >>> serial_lags(64), serial_lags(206)
    ((1, 2, 4, 8, 16, 32), (1, 2, 4, 8, 16, 32, 64))
    """
    return tuple(2**k for k in range(int(np.log2(n_frames / 2.0)) + 1))


def _serial_points(lengths, n_points):
    """Re-sampled length of the "autocorrelation" view, from training lengths."""
    median = int(np.rint(np.median(lengths)))
    return int(np.clip(median, n_points, max(n_points, SERIAL_MAX_POINTS)))


def _serial_ranks(S, lags, spearman=False):
    """Serial rank correlations of positions and velocities, from one ranking.

    ``S`` are re-sampled motions ``(n, T, m)``; the channels are their
    positions and velocities over the last ``T - 1`` frames
    (:func:`~skcopula._segments.with_velocity`), ranked once per channel a
    cache-sized chunk of motions at a time. Returns the features of
    :func:`_rank_autocorrelation` and, with ``spearman``, the Spearman
    matrices ``(n, 2 m + 1, 2 m + 1)`` of the channels and time (the frame
    index, last) that
    ``DependenceFeatures(time_channel=True, velocity=True)`` computes from the
    same ranks (None otherwise). Every sum is of products of half-integers,
    exact in any order, so either equals its own computation bit for bit.
    """
    n, T, m = S.shape
    frames = T - 1
    out = np.empty((n, 2 * m, len(lags)))
    gram = np.empty((n, 2 * m + 1, 2 * m + 1)) if spearman else None
    time = np.arange(frames) - (frames - 1) / 2  # the time channel's ranks
    for part in chunks(n, 8 * 2 * m * frames):
        c = centred_midranks_rows(
            with_velocity(S[part], channel_major=True).reshape(-1, frames)
        )
        if lags:
            block = out[part].reshape(-1, len(lags))
            for j, d in enumerate(lags):  # a dot product per row (matmul's loop)
                block[:, j] = np.matmul(c[:, None, :-d], c[:, d:, None])[:, 0, 0]
            norm = np.einsum("rt,rt->r", c, c)
            block /= np.where(norm > 0, norm, 1.0)[:, None]
            block[norm == 0] = 0.0  # a constant channel
        if spearman:
            c = c.reshape(-1, 2 * m, frames)
            g = gram[part]
            g[:, : 2 * m, : 2 * m] = np.matmul(c, c.transpose(0, 2, 1))
            g[:, : 2 * m, -1] = g[:, -1, : 2 * m] = c @ time
            g[:, -1, -1] = time @ time
    if spearman:
        gram = normalised_gram(gram, np.einsum("nii->ni", gram))
    return out.transpose(0, 2, 1).reshape(n, -1), gram


def _rank_autocorrelation(S, lags):
    """Serial rank correlation of every channel and velocity at every lag.

    ``S`` are re-sampled motions ``(n, T, m)``; the channels are their
    positions and velocities over the last ``T - 1`` frames
    (:func:`~skcopula._segments.with_velocity`). With ``c`` the centred
    mid-ranks of a channel over the whole motion,
    ``r_d = sum_t c[t] c[t + d] / sum_t c[t]^2`` (the classic rank
    autocorrelation coefficient: one ranking per channel serves every lag,
    in frames); a constant channel has 0. Columns lag by lag, channels
    within (see :func:`_serial_ranks`).
    """
    return _serial_ranks(S, lags)[0]
