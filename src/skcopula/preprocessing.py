"""Pre-processing of motions: zero-phase low-pass filtering and re-sampling.

This is Section III.A of the paper: each channel is low-pass filtered to
remove sensor noise, then ``k`` frames are taken at equal intervals (Fig. 2).
"""

from numbers import Integral, Real

import numpy as np
from scipy.signal import butter, sosfiltfilt
from sklearn import get_config
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.utils.validation import check_is_fitted

from ._compat import Interval, StrOptions
from ._persistence import VersionedPickleMixin
from ._resampling import LinearResampling
from ._sequences import (
    channel_names,
    check_motions,
    mark_time_major,
    validate_motions,
)

__all__ = ["LowPassResampler", "low_pass", "resample"]


def _butter_sos(cutoff, order, *, cutoff_hz=None, sampling_rate=None):
    """Second-order sections of a Butterworth low-pass filter.

    ``cutoff`` is always a fraction of the Nyquist frequency; a cut-off in Hz
    is ``cutoff_hz`` with ``sampling_rate``, never a reinterpretation of
    ``cutoff``.
    """
    if cutoff_hz is None:
        if sampling_rate is not None:
            raise ValueError(
                f"sampling_rate={sampling_rate!r} is only used with cutoff_hz (a "
                "cut-off in Hz); cutoff is a fraction of the Nyquist frequency "
                "whatever the sampling rate. Give cutoff=None, cutoff_hz=<Hz> "
                "with the sampling rate, or leave sampling_rate=None."
            )
        if cutoff is None:
            raise ValueError("No cut-off: give cutoff (or cutoff_hz).")
        if not 0.0 < cutoff < 1.0:
            raise ValueError(
                "cutoff is a fraction of the Nyquist frequency and must lie in "
                f"(0, 1); got {cutoff!r}. For a cut-off in Hz give cutoff=None, "
                "cutoff_hz=<Hz> and sampling_rate=<Hz>."
            )
        return butter(order, cutoff, btype="low", output="sos")
    if cutoff is not None:
        raise ValueError(
            f"Both cutoff={cutoff!r} (a fraction of Nyquist) and "
            f"cutoff_hz={cutoff_hz!r} (Hz) are set; give one: cutoff=None to "
            "filter at cutoff_hz."
        )
    if sampling_rate is None:
        raise ValueError(
            f"cutoff_hz={cutoff_hz!r} is in Hz and needs sampling_rate (the frame "
            "rate in Hz) to convert it."
        )
    nyquist = sampling_rate / 2.0
    if not 0.0 < cutoff_hz < nyquist:
        raise ValueError(
            f"cutoff_hz must lie in (0, {nyquist:g}) (the Nyquist frequency of "
            f"sampling_rate={sampling_rate:g} Hz); got {cutoff_hz!r}."
        )
    return butter(order, cutoff_hz, btype="low", output="sos", fs=sampling_rate)


def _default_padlen(sos):
    """The padding length :func:`scipy.signal.sosfiltfilt` uses by default."""
    zeros = min((sos[:, 2] == 0).sum(), (sos[:, 5] == 0).sum())
    return 3 * (2 * len(sos) + 1 - zeros)


def _filter_batch(batch, sos):
    """Filter a 3-D batch along frames; constant channels stay exactly constant."""
    n_frames = batch.shape[1]
    padlen = min(_default_padlen(sos), n_frames - 1)
    out = sosfiltfilt(sos, batch, axis=1, padlen=padlen)
    constant = np.ptp(batch, axis=1) == 0
    if constant.any():
        out = np.where(constant[:, np.newaxis, :], batch, out)
    return out


def low_pass(X, *, cutoff=0.2, order=4, cutoff_hz=None, sampling_rate=None):
    """Zero-phase Butterworth low-pass filter of every channel of every motion.

    Parameters
    ----------
    X : collection of motions
        A 3-D array ``(n_motions, n_frames, n_channels)`` or a list of 2-D
        ``(n_frames_i, n_channels)`` motions.
    cutoff : float or None, default=0.2
        Cut-off frequency as a fraction of the Nyquist frequency, in (0, 1),
        whatever the sampling rate. None when ``cutoff_hz`` is given.
    order : int, default=4
        Order of the Butterworth filter (the forward-backward pass doubles the
        effective order).
    cutoff_hz : float or None, default=None
        Cut-off frequency in Hz, in (0, ``sampling_rate / 2``); needs
        ``sampling_rate`` and ``cutoff=None``.
    sampling_rate : float or None, default=None
        Frame rate of the motions in Hz; used only to convert ``cutoff_hz``
        (giving it without ``cutoff_hz`` raises a ValueError rather than
        being ignored).

    Returns
    -------
    filtered : ndarray or list
        Same form and shapes as the validated input.

    Notes
    -----
    The filter runs forward and backward (:func:`scipy.signal.sosfiltfilt`),
    so it does not shift the motion in time. A motion with fewer frames than
    scipy's default padding (``3 * (2 * n_sections + 1)``, 27 frames for
    ``order=4``) is padded with ``n_frames - 1`` frames instead of failing.
    A channel that is constant in a motion is returned unchanged, so that it
    stays exactly constant (the filter would otherwise add rounding noise of
    order 1e-16 that turns ties into spurious ranks).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.preprocessing import low_pass
    >>> X = np.random.default_rng(0).normal(size=(2, 50, 3))
    >>> low_pass(X, cutoff=0.1).shape
    (2, 50, 3)
    >>> # 5 Hz at 100 frames per second is 0.1 of the Nyquist frequency (50 Hz)
    >>> bool(np.allclose(low_pass(X, cutoff=None, cutoff_hz=5.0, sampling_rate=100.0),
    ...                  low_pass(X, cutoff=0.1)))
    True
    """
    motions, _ = check_motions(X)
    sos = _butter_sos(cutoff, order, cutoff_hz=cutoff_hz, sampling_rate=sampling_rate)
    if isinstance(motions, np.ndarray):
        return _filter_batch(motions, sos)
    return [_filter_batch(m[np.newaxis], sos)[0] for m in motions]


def _equal_interval_positions(n_frames, n_points):
    """Indices of ``n_points`` frames at equal intervals over ``n_frames``."""
    return np.rint(np.linspace(0.0, n_frames - 1.0, n_points)).astype(np.intp)


def resample(X, n_points, *, method="equal_interval"):
    """Take ``n_points`` frames of every motion at equal intervals.

    Parameters
    ----------
    X : collection of motions
        A 3-D array or a list of 2-D motions.
    n_points : int
        Number of frames to keep, at least 2.
    method : {"equal_interval", "linear"}, default="equal_interval"
        ``"equal_interval"`` takes the frames nearest to ``n_points`` equally
        spaced positions from the first to the last frame (the paper's Fig. 2);
        ``"linear"`` interpolates linearly at those positions.

    Returns
    -------
    resampled : ndarray of shape (n_motions, n_points, n_channels)

    Notes
    -----
    A motion with fewer than ``n_points`` frames is up-sampled by the same
    rule: with ``"equal_interval"`` some frames are repeated (nearest-frame
    up-sampling), with ``"linear"`` new frames are interpolated. Neither adds
    information; the repeated frames create ties that mid-ranks handle.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.preprocessing import resample
    >>> motion = np.arange(10.0).reshape(10, 1)
    >>> np.asarray(resample([motion], 4))[0].ravel()
    array([0., 3., 6., 9.])
    """
    motions, _ = check_motions(X)
    if method not in ("equal_interval", "linear"):
        raise ValueError(
            f"method must be 'equal_interval' or 'linear'; got {method!r}."
        )
    if not isinstance(n_points, Integral) or isinstance(n_points, bool) or n_points < 2:
        raise ValueError(f"n_points must be an integer >= 2; got {n_points!r}.")
    # The output is time-major by construction, also when n_points is less
    # than the channel count: marked so that no channel-major warning follows.
    if method == "linear":
        out = LinearResampling(motions).resample(n_points)
    elif isinstance(motions, np.ndarray):
        out = motions[:, _equal_interval_positions(motions.shape[1], n_points)]
    else:
        out = np.stack(
            [m[_equal_interval_positions(len(m), n_points)] for m in motions]
        )
    return mark_time_major(out)


class LowPassResampler(
    VersionedPickleMixin, TransformerMixin, BaseEstimator, auto_wrap_output_keys=None
):
    """Low-pass filter every channel, then re-sample at equal intervals.

    The pre-processing of Section III.A of the paper: a zero-phase
    Butterworth low-pass filter removes high-frequency sensor noise, then
    ``n_points`` frames are taken at equal intervals (Fig. 2). The transformer
    is stateless: ``fit`` only validates its input.

    Parameters
    ----------
    n_points : int, default=None
        Number of re-sampled frames ``k`` per motion. None keeps every frame.
    cutoff : float or None, default=0.2
        Cut-off frequency of the low-pass filter as a fraction of the Nyquist
        frequency, in (0, 1), whatever the sampling rate of the motions. None
        disables the filter, or filters at ``cutoff_hz`` when that is set.
    order : int, default=4
        Order of the Butterworth filter.
    cutoff_hz : float or None, default=None
        Cut-off frequency in Hz instead of ``cutoff``: needs ``cutoff=None``
        and ``sampling_rate``.
    sampling_rate : float or None, default=None
        Frame rate of the motions in Hz, used only to convert ``cutoff_hz``;
        giving it without ``cutoff_hz`` raises a ValueError (it would change
        nothing).
    method : {"equal_interval", "linear"}, default="equal_interval"
        How frames are taken: the nearest frames to equally spaced positions
        (the paper), or linear interpolation at those positions.

    Attributes
    ----------
    n_features_in_ : int
        Number of channels seen in ``fit``.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.

    See Also
    --------
    low_pass : The filter as a function.
    resample : The re-sampling as a function.

    Notes
    -----
    Output: with ``n_points`` set, a float array ``(n_motions, n_points,
    n_channels)``. With ``n_points=None`` the output has the form of the
    validated input: a 3-D array when all motions have one length, otherwise
    a list of 2-D arrays.

    Channel names. The channels keep their names: :meth:`get_feature_names_out`
    gives them (``feature_names_in_``, or ``ch0, ch1, ...``), so a
    Pipeline's ``get_feature_names_out`` carries them to the next step.
    ``set_output(transform="pandas")`` (also through a Pipeline) returns a
    *list of DataFrames*, one motion each, frames as rows and the channel
    names as columns: the 3-D output has no single-table form, and a list of
    DataFrames is a collection of motions every skcopula estimator accepts
    (:class:`~skcopula.features.DependenceFeatures` then names its columns
    after the channels). ``"polars"`` output is not supported.

    Cut-off units. ``cutoff`` is a fraction of the Nyquist frequency, always:
    the same filter whatever ``sampling_rate``. A cut-off in Hz is the
    explicitly named ``cutoff_hz`` with ``sampling_rate``, e.g.
    ``LowPassResampler(cutoff=None, cutoff_hz=5.0, sampling_rate=100.0)``
    (0.1 of the 50 Hz Nyquist frequency). No combination is silently
    ignored: ``sampling_rate`` without ``cutoff_hz``, or both cut-offs, are
    refused in ``fit``.

    Short motions: a motion shorter than the filter's default padding is
    filtered with a padding of ``n_frames - 1`` frames; a motion shorter than
    ``n_points`` is up-sampled (see :func:`resample`). Constant channels stay
    exactly constant.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import LowPassResampler
    >>> rng = np.random.default_rng(0)
    >>> X = [rng.normal(size=(120, 5)), rng.normal(size=(90, 5))]
    >>> LowPassResampler(n_points=15).fit_transform(X).shape
    (2, 15, 5)
    >>> import pandas as pd
    >>> frames = [pd.DataFrame(m, columns=list("abcde")) for m in X]
    >>> out = LowPassResampler(n_points=15).set_output(transform="pandas")
    >>> [list(m.columns) for m in out.fit_transform(frames)][0]
    ['a', 'b', 'c', 'd', 'e']
    """

    _parameter_constraints: dict = {
        "n_points": [Interval(Integral, 2, None, closed="left"), None],
        "cutoff": [Interval(Real, 0, None, closed="neither"), None],
        "order": [Interval(Integral, 1, None, closed="left")],
        "cutoff_hz": [Interval(Real, 0, None, closed="neither"), None],
        "sampling_rate": [Interval(Real, 0, None, closed="neither"), None],
        "method": [StrOptions({"equal_interval", "linear"})],
    }

    def __init__(
        self,
        n_points=None,
        *,
        cutoff=0.2,
        order=4,
        cutoff_hz=None,
        sampling_rate=None,
        method="equal_interval",
    ):
        self.n_points = n_points
        self.cutoff = cutoff
        self.order = order
        self.cutoff_hz = cutoff_hz
        self.sampling_rate = sampling_rate
        self.method = method

    def _filters(self):
        """Whether a filter is configured; raise on an inconsistent cut-off."""
        if self.cutoff is None and self.cutoff_hz is None:
            if self.sampling_rate is not None:
                _butter_sos(None, self.order, sampling_rate=self.sampling_rate)
            return False
        _butter_sos(
            self.cutoff,
            self.order,
            cutoff_hz=self.cutoff_hz,
            sampling_rate=self.sampling_rate,
        )
        return True

    def fit(self, X, y=None):
        """Validate the parameters and ``X``; nothing is learned.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions (arrays or DataFrames).
        y : None
            Ignored.

        Returns
        -------
        self : LowPassResampler
        """
        self._validate_params()
        self._filters()
        validate_motions(self, X, reset=True)
        return self

    def transform(self, X):
        """Filter and re-sample every motion.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

        Returns
        -------
        Xt : ndarray of shape (n_motions, n_points, n_channels) or list
            See the class Notes for the form when ``n_points`` is None, and
            for the list of DataFrames of ``set_output(transform="pandas")``.
        """
        self._validate_params()
        if hasattr(self, "n_features_in_"):
            motions = validate_motions(self, X, reset=False)
        else:
            motions, _ = check_motions(X)
        if self._filters():
            motions = low_pass(
                motions,
                cutoff=self.cutoff,
                order=self.order,
                cutoff_hz=self.cutoff_hz,
                sampling_rate=self.sampling_rate,
            )
        if self.n_points is not None:
            motions = resample(motions, self.n_points, method=self.method)
        if self._output_container() == "pandas":
            import pandas as pd

            names = channel_names(self, motions[0].shape[1] if len(motions) else 0)
            return [pd.DataFrame(m, columns=names) for m in motions]
        return motions

    def get_feature_names_out(self, input_features=None):
        """Names of the output channels: the input channels' names.

        Parameters
        ----------
        input_features : array-like of str, default=None
            Channel names; default ``feature_names_in_`` or ``ch0, ch1, ...``
            (as :class:`~skcopula.features.DependenceFeatures` names them).

        Returns
        -------
        names : ndarray of str of shape (n_features_in_,)

        Raises
        ------
        ValueError
            If ``input_features`` does not hold one name per channel, or
            differs from ``feature_names_in_``.
        """
        check_is_fitted(self, "n_features_in_")
        if input_features is None:
            return np.asarray(channel_names(self, self.n_features_in_), dtype=object)
        names = np.asarray(input_features, dtype=object)
        if names.shape != (self.n_features_in_,):
            raise ValueError(
                f"input_features has {names.size} names, but the transformer was "
                f"fitted with {self.n_features_in_} channels."
            )
        known = getattr(self, "feature_names_in_", None)
        if known is not None and not np.array_equal(names, known):
            raise ValueError(
                f"input_features {names.tolist()} differ from the channel names "
                f"seen in fit {list(known)}."
            )
        return names

    def set_output(self, *, transform=None):
        """Choose the output container: arrays (default) or DataFrames.

        Parameters
        ----------
        transform : {"default", "pandas"} or None, default=None
            ``"pandas"``: ``transform`` returns a list of DataFrames (one per
            motion, the channel names as columns); ``"default"``: arrays
            (see the class Notes); None leaves the setting unchanged.

        Returns
        -------
        self : LowPassResampler
        """
        if transform is None:
            return self
        if transform not in ("default", "pandas"):
            raise ValueError(
                "LowPassResampler returns motions: set_output(transform=...) "
                "takes 'default' (arrays) or 'pandas' (a list of DataFrames); "
                f"got {transform!r}."
            )
        self._sklearn_output_config = {"transform": transform}
        return self

    def _output_container(self):
        """The configured output, this transformer's or the global one."""
        config = getattr(self, "_sklearn_output_config", {}).get("transform")
        if config is None:
            config = get_config().get("transform_output", "default")
        return config

    def __sklearn_is_fitted__(self):
        """The transformer is stateless and always ready to transform."""
        return True

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.requires_fit = False
        tags.input_tags.two_d_array = False
        tags.input_tags.three_d_array = True
        tags.transformer_tags.preserves_dtype = ["float64"]
        return tags
