"""MotionSpotter: events of whole recordings, online and offline, and its errors."""

import warnings

import numpy as np
import pandas as pd
import pytest
from sklearn.base import BaseEstimator, ClassifierMixin, clone
from sklearn.exceptions import NotFittedError

from skcopula import CopulaRecognizer, MotionSpotter
from skcopula.datasets import make_stream
from skcopula.metrics import event_scores, events_to_frames, false_alarms_per_minute
from skcopula.spotting import hard_idle_windows, idle_windows


def _motion(rng, k, n):
    t = np.linspace(0, 1, n)[:, None]
    return np.sin(2 * np.pi * (k + 1) * t + [0.0, 1.0, 2.0]) + 0.05 * rng.normal(
        size=(n, 3)
    )


def _training_idle(X, y):
    """Idle examples cut from a stream of the training motions (another seed)."""
    train_stream = make_stream(X, y, random_state=1)
    return idle_windows(
        train_stream.data, train_stream.events, [50, 60, 70], 30, random_state=0
    )


def _documented_unknown(model, W):
    """Class scores and OpenSetClassifier's documented unknown score, every class.

    ``S`` are the template distances of the windows ``W``; the unknown score
    is ``(S - o) / (th - o)``, or ``1 + (S - th) / d`` with the location rule.
    """
    S = model.estimator_.transform(W)
    if model.threshold_rule_ == "location":
        return S, 1 + (S - model.thresholds_) / model.class_scales_
    o = model.score_offset_
    return S, (S - o) / (model.thresholds_ - o)


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(0)
    X = [
        _motion(rng, k, int(rng.integers(50, 70))) for k in range(3) for _ in range(10)
    ]
    y = np.repeat(np.array(["a", "b", "c"]), 10)
    test = [
        _motion(rng, k, int(rng.integers(50, 70))) for k in range(3) for _ in range(3)
    ]
    y_test = np.repeat(np.array(["a", "b", "c"]), 3)
    stream = make_stream(test, y_test, random_state=0)
    idle = _training_idle(X, y)
    spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02)).fit(X, y, idle=idle)
    return X, y, stream, spotter


def test_spotter_finds_the_motions_of_a_stream(data):
    """Nine well-separated motions between idle stretches: event F1 >= 0.8."""
    _, _, stream, spotter = data
    found = spotter.find_events(stream.data)
    assert list(found.columns[:4]) == ["start", "end", "label", "score"]
    assert event_scores(stream.events, found)[2] >= 0.8


def _assert_online_equals_offline(spotter, recording):
    """Frames fed in uneven chunks, then flush: the events of find_events."""
    offline = spotter.find_events(recording)
    spotter.reset()
    parts, i = [], 0
    for size in [1, 7, 50, 3, 200, 33] * 100:
        if i >= len(recording):
            break
        parts.append(spotter.update(recording[i : i + size]))
        i += size
    parts.append(spotter.flush())
    online = pd.concat(parts, ignore_index=True)
    pd.testing.assert_frame_equal(
        online.sort_values("start").reset_index(drop=True), offline
    )


def test_spotter_update_in_chunks_equals_find_events(data):
    """Frames fed online in uneven chunks give the events of find_events."""
    _, _, stream, spotter = data
    _assert_online_equals_offline(spotter, stream.data)


def test_spotter_latency_within_delay(data):
    """Every event is emitted at most delay_ plus one decision hop after its end."""
    _, _, stream, spotter = data
    found = spotter.find_events(stream.data)
    lag = found["emitted"] - found["end"]
    last = found["emitted"] == len(stream.data)  # closed by the end of the stream
    assert (lag[~last] <= spotter.delay_ + spotter.hops_.min()).all()
    assert (lag[~last] >= spotter.delay_).all()


def test_spotter_predict_frames_is_its_events(data):
    """predict_frames labels the frames of find_events' events, unknown elsewhere."""
    _, _, stream, spotter = data
    frames = spotter.predict_frames(stream.data)
    expected = events_to_frames(
        spotter.find_events(stream.data), len(stream.data), spotter.unknown_label_
    )
    np.testing.assert_array_equal(frames, expected)
    assert spotter.unknown_label_ in set(frames.tolist())


def test_spotter_silent_on_idle(data):
    """A recording of held frames with jitter gives no event."""
    _, _, stream, spotter = data
    rng = np.random.default_rng(3)
    rest = np.tile(stream.data[0], (600, 1)) + 0.01 * rng.normal(size=(600, 3))
    assert len(spotter.find_events(rest)) == 0


def _sorted_part_activity(motion, scale, n_parts):
    """Mean channel range over scale of each of n_parts equal parts, sorted."""
    edges = np.linspace(0, len(motion), n_parts + 1).round().astype(int)
    parts = [
        ((motion[a:b].max(0) - motion[a:b].min(0)) / scale).mean()
        for a, b in zip(edges[:-1], edges[1:], strict=True)
    ]
    return np.sort(parts)


def test_activity_gate_rate_on_training_motions(data):
    """At most activity_rate of the training motions and their half-hop shifts fail.

    The activities are recomputed here from their definition (mean over the
    channels of each part's range in channel standard deviations), not by
    the spotter's code; the shifts move a motion by stride / 2 of its length
    either way, its first (last) frame held in the frames it leaves.
    """
    X, y, _, _ = data
    rate = 0.2
    spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02), activity_rate=rate)
    spotter.fit(X, y)
    frames = np.concatenate(X)
    np.testing.assert_allclose(spotter.channel_scale_, frames.std(axis=0))
    k = spotter.activity_segments_
    assert k == 6
    failed = []
    for m, lab in zip(X, y, strict=True):
        d = int(spotter.stride / 2 * len(m))
        early = np.vstack([np.repeat(m[:1], d, axis=0), m[:-d]])
        late = np.vstack([m[d:], np.repeat(m[-1:], d, axis=0)])
        for view in (m, early, late):
            act = _sorted_part_activity(view, spotter.channel_scale_, k)[: k // 2]
            failed.append(bool((act < spotter.activity_threshold_[lab]).any()))
    assert 0 < np.mean(failed) <= rate


def test_activity_gate_silences_rest_without_rejection(data):
    """A classifier that cannot reject labels rest; the gate keeps it silent.

    ``CopulaRecognizer()`` without ``reject_rate`` gives every window a
    class, so ungated (activity_rate=None) and without idle examples the
    spotter finds events on held, jittered frames; with the gate none.
    """
    X, y, stream, _ = data
    rng = np.random.default_rng(5)
    rest = np.tile(stream.data[0], (900, 1)) + 0.02 * rng.normal(size=(900, 3))
    ungated = MotionSpotter(CopulaRecognizer(), activity_rate=None).fit(X, y)
    gated = MotionSpotter(CopulaRecognizer()).fit(X, y)
    assert len(ungated.find_events(rest)) > 0
    assert len(gated.find_events(rest)) == 0
    f1_ungated = event_scores(stream.events, ungated.find_events(stream.data))[2]
    f1_gated = event_scores(stream.events, gated.find_events(stream.data))[2]
    assert f1_gated > f1_ungated


def test_spotter_scales_from_training_lengths(data):
    """scales_ are the rounded quantiles of the training lengths; hops a stride."""
    X, y, _, _ = data
    spotter = MotionSpotter(
        CopulaRecognizer(reject_rate=0.02), scales=(0.0, 1.0), stride=0.5
    ).fit(X, y)
    lengths = [len(m) for m in X]
    assert spotter.scales_.tolist() == [min(lengths), max(lengths)]
    assert spotter.hops_.tolist() == [min(lengths) // 2, max(lengths) // 2]
    assert spotter.delay_ == int(np.median(lengths)) // 2


@pytest.mark.parametrize(
    "lengths, expected",
    [
        # numpy's linear quantiles of 20..30 at 0.1, 0.3, ... sit on the
        # 2nd, 4th, ... lengths: 21, 23, 25, 27, 29.
        (list(range(20, 31)), [21, 23, 25, 27, 29]),
        # Motions of one length: one window length.
        ([30] * 8, [30]),
    ],
)
def test_spotter_default_scales_are_five_deciles(lengths, expected):
    """By default the windows are the 10, 30, 50, 70 and 90% training lengths."""
    X = [np.zeros((n, 2)) for n in lengths]
    y = np.array(["a", "b"] * (len(lengths) // 2) + ["a"] * (len(lengths) % 2))
    spotter = MotionSpotter(_TableClassifier({}), activity_rate=None).fit(X, y)
    assert spotter.scales_.tolist() == expected


@pytest.mark.parametrize("label, length", [("a", 10), ("b", 20)])
def test_spotter_duration_prior_refuses_windows_of_other_lengths(label, length):
    """A window is a candidate only at a length its class's motions admit.

    ``a`` trains on 10-frame motions, ``b`` on 20-frame ones; the windows
    are 10 and 20 frames long and every one is labelled ``label``. The
    duration ranges are ``[10 / 1.25, 10 * 1.25]`` and ``[16, 25]``, so
    only the windows of the class's own length can become events.
    """
    X = [np.zeros((10, 2)), np.zeros((10, 2)), np.zeros((20, 2)), np.zeros((20, 2))]
    y = np.array(["a", "a", "b", "b"])
    spotter = MotionSpotter(
        _TableClassifier({}, default=(label, 0.9)),
        scales=(0.0, 1.0),
        activity_rate=None,
    ).fit(X, y)
    assert spotter.scales_.tolist() == [10, 20]
    recording = np.column_stack([np.arange(200.0), np.zeros(200)])
    found = spotter.find_events(recording)
    assert len(found) > 0
    assert set(found["label"]) == {label}
    assert set((found["end"] - found["start"]).tolist()) == {length}


@pytest.mark.parametrize("label, found_any", [("still", True), ("busy", False)])
def test_spotter_activity_gate_is_the_windows_class(label, found_any):
    """The gate holds a window to the thresholds of the class it is labelled.

    ``still`` motions move 0.1, ``busy`` ones 10 (sine waves over the
    whole motion); a recording that moves 1 passes the least thresholds
    (``still``'s), so windows labelled ``still`` can be events and those
    labelled ``busy`` cannot.
    """
    t = np.linspace(0, 2 * np.pi, 30)

    def wave(amplitude, phase=0.0):
        return amplitude * np.column_stack([np.sin(t + phase), np.cos(t + phase)])

    X = [wave(0.1, p) for p in (0, 0.1, 0.2)] + [wave(10.0, p) for p in (0, 0.1, 0.2)]
    y = np.array(["still"] * 3 + ["busy"] * 3)
    spotter = MotionSpotter(
        _TableClassifier({}, default=(label, 0.9)), activity_segments=3
    ).fit(X, y)
    lows = spotter.activity_threshold_
    assert (lows["still"] < lows["busy"]).all()
    recording = np.tile(wave(1.0), (6, 1))
    # Channel 0 is read as the start frame by the table classifier; every
    # window gets the default label whatever it holds.
    found = spotter.find_events(recording)
    assert (len(found) > 0) is found_any
    if found_any:
        assert set(found["label"]) == {"still"}


def test_spotter_idle_label_never_an_event(data):
    """The idle class trains the classifier but never labels an event."""
    _, _, stream, spotter = data
    assert spotter.idle_label_ in spotter.classifier_.classes_
    assert spotter.idle_label_ not in spotter.classes_
    assert spotter.idle_label_ not in set(spotter.find_events(stream.data)["label"])


def test_spotter_errors_short_recording(data):
    """A recording shorter than the shortest training motion is refused."""
    X, _, _, spotter = data
    with pytest.raises(ValueError, match="fewer than the shortest training motion"):
        spotter.find_events(np.zeros((min(len(m) for m in X) - 1, 3)))


def test_spotter_errors_channel_count(data):
    """A recording with another number of channels is refused."""
    _, _, _, spotter = data
    with pytest.raises(ValueError, match=r"shape \(n_frames, 3\)"):
        spotter.find_events(np.zeros((300, 4)))


def test_spotter_errors_nan_frames(data):
    """NaN frames are refused, naming the first one."""
    _, _, stream, spotter = data
    bad = np.array(stream.data, copy=True)
    bad[120, 1] = np.nan
    with pytest.raises(ValueError, match="the first at frame 120"):
        spotter.find_events(bad)
    with pytest.raises(ValueError, match="NaN"):
        spotter.update(bad[100:130])


def test_spotter_channels_matched_by_name(data):
    """With named channels, reordered columns are matched; other names refused."""
    X, y, stream, _ = data
    names = ["x", "y", "z"]
    frames = [pd.DataFrame(m, columns=names) for m in X]
    spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02)).fit(frames, y)
    recording = pd.DataFrame(np.asarray(stream.data), columns=names)
    expected = spotter.find_events(recording)
    pd.testing.assert_frame_equal(
        spotter.find_events(recording[["z", "x", "y"]]), expected
    )
    with pytest.raises(ValueError, match=r"missing \['z'\], not in the model \['w'\]"):
        spotter.find_events(recording.rename(columns={"z": "w"}))


def test_spotter_needs_rejection_or_probabilities(data):
    """A classifier with neither unknown_score nor predict_proba is refused."""

    class FirstClass(ClassifierMixin, BaseEstimator):
        def fit(self, X, y):
            self.classes_ = np.unique(y)
            return self

        def predict(self, X):
            return np.repeat(self.classes_[:1], len(X))

    X, y, _, _ = data
    with pytest.raises(TypeError, match="neither reject motions"):
        MotionSpotter(FirstClass()).fit(X, y)


class _TableClassifier(ClassifierMixin, BaseEstimator):
    """Labels a window by its first frame's channel 0 (the frame index).

    ``table`` maps a start frame to ``(label, probability)``; any other
    window is ``default``.
    """

    def __init__(self, table=None, default=("idle", 0.9)):
        self.table = table
        self.default = default

    def fit(self, X, y):
        self.classes_ = np.unique(y)
        return self

    def predict_proba(self, X):
        W = np.asarray(X)
        proba = []
        for start in W[:, 0, 0].round().astype(int).tolist():
            label, p = self.table.get(start, self.default)
            row = np.full(len(self.classes_), (1 - p) / (len(self.classes_) - 1))
            row[self.classes_.tolist().index(label)] = p
            proba.append(row)
        return np.array(proba)


@pytest.mark.parametrize("agreement, expected", [(0.0, "b"), (0.1, "b"), (0.5, "a")])
def test_spotter_agreement_adds_the_matching_candidates(agreement, expected):
    """With agreement, candidates of one label that match the same motion add up.

    Windows of 10 frames every 2: the window at frame 8 is ``b`` (0.9) and
    its neighbours at 4 and 6 are ``a`` (0.7, 0.75; everything else idle).
    Windows 4 and 6 have intersection over union 8/12 >= 1/2, window 4 and
    8 only 6/14. By the definition the support of window 6 is 0.75 +
    agreement * 0.7, of window 4 0.7 + agreement * 0.75, of window 8 0.9
    (no ``b`` neighbour): window 8 wins below agreement 0.15/0.7 = 0.214
    and window 6 above; the event keeps its own window's score.
    """
    X = [np.zeros((10, 2)) for _ in range(4)]
    y = np.array(["a", "a", "b", "b"])
    idle = [np.zeros((10, 2)), np.ones((10, 2))]
    table = {4: ("a", 0.7), 6: ("a", 0.75), 8: ("b", 0.9)}
    spotter = MotionSpotter(
        _TableClassifier(table), activity_rate=None, agreement=agreement
    ).fit(X, y, idle=idle)
    assert spotter.scales_.tolist() == [10] and spotter.hops_.tolist() == [2]
    recording = np.column_stack([np.arange(40.0), np.zeros(40)])
    found = spotter.find_events(recording)
    start, score = {"a": (6, 0.75), "b": (8, 0.9)}[expected]
    assert found[["start", "end", "label"]].values.tolist() == [
        [start, start + 10, expected]
    ]
    assert found["score"].tolist() == pytest.approx([score])


def test_spotter_idle_margin_is_the_smaller_margin(data):
    """With rejection and an idle class an event's score is its smaller margin.

    The margins of an event's window, from OpenSetClassifier's documented
    unknown score ``(s - o) / (th - o)`` (location rule: ``1 + (s - th) /
    d``) computed here for every class from the class scores ``s`` (the
    distances to the templates): to rejection ``1 - u_c`` and to the idle class
    ``u_idle - u_c``, ``c`` the nearest class; without ``idle_margin`` the
    first alone.
    """
    from skcopula import CopulaTemplateClassifier, OpenSetClassifier

    X, y, stream, _ = data
    idle = _training_idle(X, y)
    open_set = OpenSetClassifier(CopulaTemplateClassifier(), reject_rate=0.1)
    for idle_margin in (True, False):
        spotter = MotionSpotter(open_set, idle_margin=idle_margin)
        spotter.fit(X, y, idle=idle)
        found = spotter.find_events(stream.data)
        assert len(found) >= 3
        model = spotter.classifier_
        W = [
            stream.data[s:e] for s, e in zip(found["start"], found["end"], strict=True)
        ]
        S, u = _documented_unknown(model, W)
        c = S.argmin(axis=1)
        assert model.classes_[c].tolist() == found["label"].tolist()
        own = u[np.arange(len(c)), c]
        idle_column = model.classes_.tolist().index(spotter.idle_label_)
        expected = 1 - own
        if idle_margin:
            expected = np.minimum(expected, u[:, idle_column] - own)
        np.testing.assert_allclose(found["score"], expected, rtol=1e-9, atol=1e-12)


def test_spotter_idle_margin_drops_windows_closer_to_idle(data):
    """With the idle margin, a window at least as close to idle is no candidate.

    Every window of every scale and hop is scored here from the documented
    unknown score (as above): it is a candidate exactly when its nearest
    class ``c`` is not idle, ``u_c <= 1``, its length suits ``c`` and, with
    ``idle_margin``, ``u_idle - u_c > 0``. The stream has windows of the
    last kind (so the rule is seen to act), and without ``idle_margin``
    they are candidates.
    """
    from skcopula import CopulaTemplateClassifier, OpenSetClassifier

    X, y, stream, _ = data
    idle = _training_idle(X, y)
    open_set = OpenSetClassifier(CopulaTemplateClassifier(), reject_rate=0.1)
    n = len(stream.data)
    closer_to_idle = {}
    for idle_margin in (True, False):
        spotter = MotionSpotter(open_set, activity_rate=None, idle_margin=idle_margin)
        spotter.fit(X, y, idle=idle)
        model = spotter.classifier_
        classes = model.classes_.tolist()
        idle_column = classes.index(spotter.idle_label_)
        expected, closer = set(), set()
        for L, hop in zip(
            spotter.scales_.tolist(), spotter.hops_.tolist(), strict=True
        ):
            starts = np.arange(0, n - L + 1, hop)
            W = [stream.data[s : s + L] for s in starts]
            S, u = _documented_unknown(model, W)
            for s, row, c in zip(
                starts.tolist(), u, S.argmin(axis=1).tolist(), strict=True
            ):
                label = classes[c]
                lo, hi = spotter.duration_range_.get(label, (np.inf, -np.inf))
                if c == idle_column or row[c] > 1 or not lo <= L <= hi:
                    continue
                if row[idle_column] - row[c] > 0:
                    expected.add((s, s + L, label))
                else:
                    closer.add((s, s + L, label))
        rows = spotter._candidates(stream.data, 0, 0, n)
        found = {(s, e, str(lab)) for s, e, lab, _ in rows}
        closer_to_idle[idle_margin] = closer
        assert found == (expected if idle_margin else expected | closer)
    assert closer_to_idle[True] and closer_to_idle[True] == closer_to_idle[False]


@pytest.mark.parametrize(
    "params, match",
    [
        ({"scales": ()}, "scales must be"),
        ({"scales": (1.5,)}, "scales must be"),
        ({"stride": 0}, "stride must be"),
        ({"max_overlap": 1.0}, "max_overlap must be"),
        ({"duration_tolerance": -1}, "duration_tolerance must be"),
        ({"delay": -3}, "delay must be"),
        ({"activity_rate": 1.0}, "activity_rate must be"),
        ({"activity_rate": "low"}, "activity_rate must be"),
        ({"activity_segments": 0}, "activity_segments must be"),
        ({"activity_segments": 2.5}, "activity_segments must be"),
        ({"agreement": -0.5}, "agreement must be"),
        ({"agreement": float("nan")}, "agreement must be"),
        ({"idle_margin": "yes"}, "idle_margin must be"),
        ({"train_shift": 0}, "train_shift must be"),
        ({"train_shift": 1.5}, "train_shift must be"),
        ({"train_shift": "half"}, "train_shift must be"),
    ],
)
def test_spotter_rejects_bad_parameters(data, params, match):
    """Bad parameters get a ValueError naming them, in fit."""
    X, y, _, _ = data
    with pytest.raises(ValueError, match=match):
        MotionSpotter(**params).fit(X, y)


def test_spotter_sklearn_contract(data):
    """Clone, get_params, no work in __init__, NotFittedError before fit."""
    spotter = MotionSpotter(stride=0.2)
    assert clone(spotter).get_params()["stride"] == 0.2
    assert not any(k.endswith("_") for k in vars(spotter))
    with pytest.raises(NotFittedError):
        spotter.find_events(np.zeros((100, 3)))


def test_idle_windows_stay_off_events():
    """Every idle window has an IoU below max_iou with every event."""
    rec = np.arange(1000.0)[:, None]
    ev = pd.DataFrame({"start": [100, 500], "end": [200, 650], "label": ["a", "b"]})
    windows = idle_windows(rec, ev, [50, 100], 40, max_iou=0.25, random_state=0)
    assert len(windows) == 40
    for w in windows:
        s, e = int(w[0, 0]), int(w[-1, 0]) + 1
        for a, b in zip(ev.start, ev.end, strict=True):
            inter = max(0, min(b, e) - max(a, s))
            assert inter / ((b - a) + (e - s) - inter) < 0.25


def test_spotter_integer_labels_with_idle(data):
    """Integer classes: the idle class is -1 and events keep integer labels."""
    X, y, stream, _ = data
    y_int = np.searchsorted(np.unique(y), y)
    idle = [np.tile(m[-1], (60, 1)) for m in X[:10]]
    spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02)).fit(X, y_int, idle=idle)
    assert spotter.idle_label_ == -1
    assert spotter.classifier_.classes_.tolist() == [-1, 0, 1, 2]
    labels = set(spotter.find_events(stream.data)["label"].tolist())
    assert labels <= {0, 1, 2}


def _held(m, d):
    """``m`` delayed and advanced by ``d`` frames, its end frames held (by hand)."""
    m = np.asarray(m, dtype=np.float64)
    later = np.vstack([m[:1]] * d + [m[: len(m) - d]])
    earlier = np.vstack([m[d:]] + [m[-1:]] * d)
    return later, earlier


class _KeepsTraining(ClassifierMixin, BaseEstimator):
    """Keeps what it was fitted on; uniform probabilities."""

    def fit(self, X, y):
        self.X_ = [np.asarray(m) for m in X]
        self.y_ = np.asarray(y)
        self.classes_ = np.unique(y)
        return self

    def predict_proba(self, X):
        return np.full((len(X), len(self.classes_)), 1.0 / len(self.classes_))


def test_spotter_train_shift_trains_on_shifted_copies(data):
    """train_shift: the motions, then each one's two copies, then the idle examples."""
    X, y, _, _ = data
    idle = [np.tile(m[-1], (60, 1)) for m in X[:4]]
    spotter = MotionSpotter(_KeepsTraining(), train_shift=0.5, stride=0.2)
    spotter.fit(X, y, idle=idle)
    expected = [np.asarray(m) for m in X]
    labels = list(y)
    for m, label in zip(X, y, strict=True):
        expected.extend(_held(m, int(0.5 * 0.2 * len(m))))
        labels.extend([label, label])
    expected += idle
    labels += [spotter.idle_label_] * len(idle)
    fitted = spotter.classifier_
    assert len(fitted.X_) == len(expected)
    for got, want in zip(fitted.X_, expected, strict=True):
        np.testing.assert_array_equal(got, want)
    assert fitted.y_.tolist() == labels
    # No rejection to calibrate: the cut stays the classifier's own.
    assert spotter.unknown_cut_ == 1.0
    plain = MotionSpotter(_KeepsTraining()).fit(X, y, idle=idle)
    assert len(plain.classifier_.X_) == len(X) + len(idle)
    assert plain.unknown_cut_ == 1.0


def test_spotter_train_shift_cut_from_motions_held_out_with_their_copies(data):
    """unknown_cut_ is the quantile of scores of motions held out with their copies.

    Recomputed here from the documented procedure: folds of whole motions,
    the j-th motion of every class (and the j-th idle example) in fold j mod 5;
    every fold's motions and copies scored for their own class by the model
    fitted on the other folds, with OpenSetClassifier's documented unknown
    score; the ``1 - reject_rate`` quantile at Weibull's position. The
    events' scores are then the margins ``unknown_cut_ - u_c`` (at most the
    margin to idle).
    """
    from skcopula import CopulaTemplateClassifier, OpenSetClassifier

    X, y, stream, _ = data
    idle = _training_idle(X, y)
    open_set = OpenSetClassifier(CopulaTemplateClassifier(), reject_rate=0.1)
    spotter = MotionSpotter(open_set, train_shift=0.5).fit(X, y, idle=idle)

    copies = [_held(m, int(0.5 * 0.2 * len(m))) for m in X]
    held = []
    # the j-th motion of every class in fold j mod 5
    fold = np.array([list(y[:i]).count(y[i]) % 5 for i in range(len(y))])
    for f in range(5):
        train, test = np.flatnonzero(fold != f), np.flatnonzero(fold == f)
        W = [X[i] for i in train] + [c for i in train for c in copies[i]]
        labels = list(y[train]) + [y[i] for i in train for _ in range(2)]
        W += [w for j, w in enumerate(idle) if j % 5 != f]
        labels += [spotter.idle_label_] * (len(W) - len(labels))
        model = clone(open_set).fit(W, np.array(labels))
        V = [X[i] for i in test] + [c for i in test for c in copies[i]]
        own = list(y[test]) + [y[i] for i in test for _ in range(2)]
        u = _documented_unknown(model, V)[1]
        held.extend(u[np.arange(len(V)), np.searchsorted(model.classes_, own)])
    cut = np.quantile(held, 0.9, method="weibull")
    np.testing.assert_allclose(spotter.unknown_cut_, cut, rtol=1e-12)
    assert spotter.unknown_cut_ > 1.0  # the copies made the thresholds too tight

    found = spotter.find_events(stream.data)
    assert len(found) >= 3
    W = [stream.data[s:e] for s, e in zip(found["start"], found["end"], strict=True)]
    S, u = _documented_unknown(spotter.classifier_, W)
    c = S.argmin(axis=1)
    own = u[np.arange(len(c)), c]
    idle_column = spotter.classifier_.classes_.tolist().index(spotter.idle_label_)
    expected = np.minimum(cut - own, u[:, idle_column] - own)
    assert (own <= cut).all()
    np.testing.assert_allclose(found["score"], expected, rtol=1e-9, atol=1e-12)
    # Without the idle margin the score is the margin to the cut alone.
    spotter.set_params(idle_margin=False).fit(X, y, idle=idle)
    found = spotter.find_events(stream.data)
    W = [stream.data[s:e] for s, e in zip(found["start"], found["end"], strict=True)]
    S, u = _documented_unknown(spotter.classifier_, W)
    own = u[np.arange(len(W)), S.argmin(axis=1)]
    np.testing.assert_allclose(found["score"], cut - own, rtol=1e-9, atol=1e-12)


def test_spotter_train_shift_update_in_chunks_equals_find_events(data):
    """With shifted copies too, online updates give the events of find_events."""
    X, y, stream, _ = data
    spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02), train_shift=0.5)
    _assert_online_equals_offline(spotter.fit(X, y), stream.data)


def test_spotter_saved_before_train_shift_finds_the_same_events(data):
    """A spotter pickled before ``unknown_cut_`` existed scores with the cut 1."""
    import pickle

    _, _, stream, spotter = data
    state = pickle.loads(pickle.dumps(spotter))
    del state.unknown_cut_
    pd.testing.assert_frame_equal(
        state.find_events(stream.data), spotter.find_events(stream.data)
    )


# ----------------------------------------------------------------------
# hard_idle_windows


def _two_classes(rng, n=8):
    X = [_motion(rng, k, 50) for k in (0, 1) for _ in range(n)]
    return X, np.repeat(np.array(["a", "b"]), n)


def _loud_spotter():
    """No rejection, no gate, no idle class: rest becomes events."""
    return MotionSpotter(CopulaRecognizer(), activity_rate=None)


@pytest.mark.parametrize("coverage", [1.0, 0.2])
def test_hard_idle_windows_are_the_clones_false_alarms(monkeypatch, coverage):
    """Every event of a clone that is off every motion (IoU < max_iou, at most
    ``coverage`` of it on motions) and only those: the windows of the
    recorded streams, checked by hand."""
    import skcopula.spotting as spotting

    rng = np.random.default_rng(3)
    X, y = _two_classes(rng)
    streams, found = [], []
    make, find = spotting.make_stream, MotionSpotter.find_events

    def recording_make(*args, **kwargs):
        streams.append(make(*args, **kwargs))
        return streams[-1]

    def recording_find(self, recording):
        found.append(find(self, recording))
        return found[-1]

    monkeypatch.setattr(spotting, "make_stream", recording_make)
    monkeypatch.setattr(MotionSpotter, "find_events", recording_find)
    hard = spotting.hard_idle_windows(
        _loud_spotter(),
        X,
        y,
        n_folds=2,
        n_streams=2,
        max_iou=0.3,
        max_coverage=coverage,
        random_state=0,
    )
    assert len(streams) == len(found) == 4
    expected, off_iou = [], 0
    for stream, events in zip(streams, found, strict=True):
        for s, e in zip(events.start, events.end, strict=True):
            ious, on = [], 0
            for a, b in zip(stream.events.start, stream.events.end, strict=True):
                inter = max(0, min(b, e) - max(a, s))
                ious.append(inter / ((b - a) + (e - s) - inter))
                on += inter
            off_iou += max(ious) < 0.3
            if max(ious) < 0.3 and on <= coverage * (e - s):
                expected.append(np.asarray(stream.data)[s:e])
    assert len(expected) > 0
    if coverage < 1:
        assert len(expected) < off_iou  # the coverage refuses some
    assert len(hard) == len(expected)
    for w, x in zip(hard, expected, strict=True):
        np.testing.assert_array_equal(w, x)


def test_idle_windows_coverage_bounds_the_frames_on_events():
    """Five 10-frame events 2 frames apart: a 60-frame window over them has
    an IoU of 1/6 with each; at most half its frames may be on events."""
    rec = np.arange(400.0)[:, None]
    starts = np.arange(100, 160, 12)
    ev = pd.DataFrame({"start": starts, "end": starts + 10, "label": "a"})

    def on_events(w):
        s = int(w[0, 0])
        pairs = zip(ev.start, ev.end, strict=True)
        return sum(max(0, min(b, s + 60) - max(a, s)) for a, b in pairs)

    loose = idle_windows(rec, ev, [60], 300, max_iou=0.25, random_state=0)
    tight = idle_windows(
        rec, ev, [60], 300, max_iou=0.25, max_coverage=0.5, random_state=0
    )
    assert max(on_events(w) for w in loose) > 30
    assert max(on_events(w) for w in tight) <= 30


def test_hard_idle_windows_quiet_the_spotter():
    """Trained on its hard windows, a loud spotter raises fewer false alarms on
    a new stream."""
    rng = np.random.default_rng(4)
    X, y = _two_classes(rng)
    test, y_test = _two_classes(rng, 4)
    stream = make_stream(test, y_test, random_state=9)
    hard = hard_idle_windows(_loud_spotter(), X, y, n_streams=2, random_state=0)
    assert len(hard) > 0

    def false_alarms(spotter):
        found = spotter.find_events(stream.data)
        return false_alarms_per_minute(stream.events, found, len(stream.data))

    before = false_alarms(_loud_spotter().fit(X, y))
    after = false_alarms(_loud_spotter().fit(X, y, idle=hard))
    assert after < before


def test_hard_idle_windows_leave_the_spotter_alone_and_repeat():
    rng = np.random.default_rng(5)
    X, y = _two_classes(rng)
    spotter = _loud_spotter()
    a = hard_idle_windows(spotter, X, y, n_folds=2, n_streams=1, random_state=1)
    b = hard_idle_windows(spotter, X, y, n_folds=2, n_streams=1, random_state=1)
    assert not hasattr(spotter, "classifier_")
    assert len(a) == len(b) > 0
    for u, v in zip(a, b, strict=True):
        np.testing.assert_array_equal(u, v)
    assert {len(w) for w in a} == {50}  # the one window length


def test_hard_idle_windows_keep_channel_names():
    rng = np.random.default_rng(5)
    X, y = _two_classes(rng)
    named = [pd.DataFrame(m, columns=["x", "y", "z"]) for m in X]
    hard = hard_idle_windows(_loud_spotter(), named, y, n_folds=2, random_state=1)
    assert hard and all(list(w.columns) == ["x", "y", "z"] for w in hard)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no feature-name warning either
        _loud_spotter().fit(named, y, idle=hard)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"n_folds": 1}, "n_folds must be an integer >= 2"),
        ({"n_folds": 2.0}, "n_folds must be an integer >= 2"),
        ({"n_streams": 0}, "n_streams must be an integer >= 1"),
        ({"n_streams": True}, "n_streams must be an integer >= 1"),
        ({"max_iou": 0}, r"max_iou must be a number in \(0, 1\]"),
        ({"max_iou": 1.5}, r"max_iou must be a number in \(0, 1\]"),
        ({"max_coverage": -0.1}, r"max_coverage must be a number in \[0, 1\]"),
        ({"max_coverage": np.nan}, r"max_coverage must be a number in \[0, 1\]"),
    ],
)
def test_hard_idle_windows_refuse_bad_parameters(kwargs, message):
    rng = np.random.default_rng(5)
    X, y = _two_classes(rng, 2)
    with pytest.raises(ValueError, match=message):
        hard_idle_windows(_loud_spotter(), X, y, **kwargs)


def test_hard_idle_windows_refuse_what_is_no_spotter_or_too_few_motions():
    rng = np.random.default_rng(5)
    X, y = _two_classes(rng, 1)
    with pytest.raises(TypeError, match="spotter must be a MotionSpotter"):
        hard_idle_windows(CopulaRecognizer(), X, y)
    with pytest.raises(ValueError, match="a class with at least 2 motions"):
        hard_idle_windows(_loud_spotter(), X, y)
