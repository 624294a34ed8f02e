"""Linear re-sampling of validated motions to any number of frames.

The one implementation of ``method="linear"`` of
:func:`skcopula.preprocessing.resample` (and so of
:class:`~skcopula.LowPassResampler`), which the recogniser's views use to
re-sample one batch to two lengths from the same tables.
"""

import numpy as np

from ._sequences import motion_slices

__all__ = ["TABLE_BYTES", "LinearResampling"]

#: Most bytes of a table of motions of different lengths that
#: :class:`LinearResampling` copies at once (a longer motion is its own
#: table, not copied).
TABLE_BYTES = 4 * 2**20


class LinearResampling:
    """Validated motions linearly re-sampled to any length, in one pass each.

    ``resample(n_points)`` interpolates linearly between the two frames
    around each of ``n_points`` equally spaced positions from the first
    frame to the last (the grid of :func:`numpy.linspace`), for many motions
    at once rather than one motion at a time: the motions are stacked in
    ``(frames, channels)`` tables (an equal-length batch is one table
    without a copy, motions of different lengths are copied into tables of
    at most ``TABLE_BYTES``, built once for every length) and every
    re-sampled frame is a pair of rows of its table.
    """

    def __init__(self, motions):
        self.n_motions = len(motions)
        if isinstance(motions, np.ndarray):
            n, T, m = motions.shape
            frames = np.full(n, T, dtype=np.intp)
            self.tables = [(slice(0, n), motions.reshape(n * T, m), frames)]
            return
        frames = np.array([len(x) for x in motions], dtype=np.intp)
        row_bytes = 8 * motions[0].shape[1]
        self.tables = []
        for part in motion_slices(len(motions), row_bytes * frames, TABLE_BYTES):
            if part.stop == part.start + 1:
                table = motions[part.start]
            else:
                table = np.concatenate(motions[part])
            self.tables.append((part, table, frames[part]))

    def resample(self, n_points):
        if len(self.tables) == 1:
            return self._resample(*self.tables[0][1:], n_points)
        m = self.tables[0][1].shape[1]
        out = np.empty((self.n_motions, n_points, m))
        for part, table, frames in self.tables:
            out[part] = self._resample(table, frames, n_points)
        return out

    @staticmethod
    def _resample(table, frames, n_points):
        grid = np.linspace(0.0, frames - 1.0, n_points, axis=1)  # (n, n_points)
        left = np.minimum(np.floor(grid).astype(np.intp), (frames - 2)[:, None])
        frac = (grid - left)[:, :, np.newaxis]
        left += (np.cumsum(frames) - frames)[:, None]
        out = np.take(table, left, axis=0)
        out *= 1.0 - frac
        right = np.take(table, left + 1, axis=0)
        right *= frac
        out += right
        return out
