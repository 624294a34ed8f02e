"""Spotting motions in whole recordings: the spotter beside a sliding-window peer.

Run::

    python benchmarks/bench_spotting.py [--datasets vmg30,natops,...] [--repeats 1]
                                        [--reject-rate 0.02] [--max-test 300]
                                        [--max-train 1000] [--no-peer] [--no-novel]
                                        [--spotter JSON] [--idle-model drift]
                                        [--no-idle] [--idle-count 1.0]
                                        [--idle-iou 0.25] [--idle-coverage 1.0]
                                        [--hard-idle 8]

On every development-panel set (``benchmarks/_peer_data.py``; an absent set
is skipped), for each repeat ``r`` (seed ``r``): the motions of every class
are cut into four parts (stratified, shuffled); one part trains, the other
three make the test stream (:func:`skcopula.datasets.make_stream`, idle
stretches of 0.5-1.5 median motion lengths between motions, seeded). At most
``--max-train`` training and ``--max-test`` test motions are drawn (random,
seeded; PenDigits has 10 992). Examples of "nothing" for the idle class are
windows of a second stream made of the *training* motions (another seed),
cut where no training motion is (:func:`skcopula.spotting.idle_windows`,
as many as training motions, at the 10/50/90% training lengths), and the
hard ones (:func:`skcopula.spotting.hard_idle_windows`: the false alarms
of clones of the spotter, each fitted on three folds of the training
motions in four, on ``--hard-idle`` streams of the fourth; 0 leaves them
out). The ``hard`` column is their number, a mean over the seeds.

Methods, scored alike (:func:`skcopula.metrics.spotting_report`, IoU 0.5):

* ``spotter``: :class:`~skcopula.MotionSpotter` over
  ``CopulaRecognizer(reject_rate=...)`` with its defaults, fitted on the
  training motions and the idle examples.
* ``peer``: a fixed sliding window (the median training length, hop a tenth
  of it) labelled by MiniRocket + ridge (``_harness.minirocket_ridge``) in an
  :class:`~skcopula.OpenSetClassifier` with the same ``reject_rate``,
  trained on the same motions and idle examples; every window's label holds
  for the hop of frames at its centre, and a run of frames of one label
  (not idle, not rejected) is an event. Needs aeon (the ``peers`` extra);
  skipped otherwise.

The reference is the closed-set recognition rate of ``CopulaRecognizer()``
trained on the same motions, on the test motions cut by hand. Columns:
event F1 (and its ratio to the reference), false alarms per ten minutes of
idle frames at 100 Hz, the largest emission delay of a matched event over
the median training length (the online latency, must be <= 1), seconds of
``find_events`` per hour of recording at 100 Hz (process CPU seconds, one
thread: the wall clock of a shared machine moves with the other jobs).
``gate FR`` is the false rejection of the spotter's activity gate on the
test motions cut by hand (the fraction it would refuse at their own
class's thresholds). The second table adds never-trained classes: a quarter of the classes (at
least one, seeded) do not train, and their motions (three parts in four)
join the test stream; ``novel det.`` is the fraction of them on which an
event was found.

Ablations and checks: ``--spotter '{"activity_rate": null}'`` passes more
:class:`~skcopula.MotionSpotter` parameters (JSON; here the activity gate
off); ``--no-idle`` fits the spotter without examples of nothing (and skips
the peer, which trains on them); ``--idle-count``, ``--idle-iou`` and
``--idle-coverage`` set the number of idle examples (a multiple of the
training motions) and :func:`~skcopula.spotting.idle_windows`' ``max_iou``
and ``max_coverage``. ``--idle-model drift`` rebuilds the test stream's
idle stretches with another model than :func:`~skcopula.datasets.make_stream`'s
(:func:`drift_idle`: a straight drift from the frame before to the frame
after, a Brownian bridge of 5% of each channel's standard deviation at its
midpoint, white jitter of 1%; no held frames) while the idle examples still
come from ``make_stream`` on the training motions: a check that the
spotter is not tuned to the generator's exact form of rest.

``--speed`` times ``find_events`` on a VMG30 stream of 30 channels (the 23
glove sensors and 7 of the 8 quaternion components; the three parts in four
that did not train) and prints its real-time factor at 100 Hz, in process
CPU seconds and wall-clock seconds. ``--stride`` sets the spotter's stride
in both (default 0.2, the spotter's), ``--spotter`` its other parameters.
"""

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _harness  # noqa: E402

_harness.pin_threads()

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sklearn.model_selection import StratifiedKFold  # noqa: E402

from skcopula import CopulaRecognizer, MotionSpotter, OpenSetClassifier  # noqa: E402
from skcopula.datasets import make_stream  # noqa: E402
from skcopula.metrics import spotting_report  # noqa: E402
from skcopula.spotting import hard_idle_windows, idle_windows  # noqa: E402

FRAME_RATE = 100.0


def sliding_window_events(classifier, recording, window, hop, silent):
    """Events of a fixed sliding window: runs of frames of one label."""
    n = len(recording)
    starts = np.arange(0, n - window + 1, hop)
    view = np.lib.stride_tricks.sliding_window_view(recording, window, axis=0)
    W = np.ascontiguousarray(view[starts].transpose(0, 2, 1))
    labels = classifier.predict(W)
    frames = np.full(n, None, dtype=object)
    for s, lab in zip(starts, labels, strict=True):
        c = s + window // 2
        frames[max(c - hop // 2, 0) : c - hop // 2 + hop] = lab
    rows, i = [], 0
    while i < n:
        j = i
        while j < n and frames[j] == frames[i]:
            j += 1
        if frames[i] is not None and frames[i] not in silent:
            rows.append((i, j, frames[i], 1.0))
        i = j
    return pd.DataFrame(rows, columns=["start", "end", "label", "score"])


def drift_idle(stream, wander, jitter, seed):
    """The stream with its idle stretches rebuilt by another model than make_stream's.

    Every stretch between two motions (and before the first, after the last)
    becomes a straight drift from the frame before it to the frame after it,
    plus a Brownian bridge per channel whose midpoint has a standard
    deviation of ``wander`` channel standard deviations, plus white jitter
    of ``jitter`` of them: no held frames, no half-cosine. The motions are
    unchanged (their frames are not touched).
    """
    rng = np.random.default_rng(seed)
    data = np.asarray(stream.data, dtype=np.float64).copy()
    on = np.zeros(len(data), bool)
    for s, e in zip(stream.events["start"], stream.events["end"], strict=True):
        on[s:e] = True
    scale = data[on].std(axis=0)
    edges = np.flatnonzero(np.diff(np.r_[0, (~on).astype(int), 0]))
    for a, b in zip(edges[::2], edges[1::2], strict=True):
        n = b - a
        left = data[a - 1] if a > 0 else data[b]
        right = data[b] if b < len(data) else left
        t = (np.arange(1, n + 1) / (n + 1))[:, None]
        walk = np.cumsum(rng.normal(size=(n + 1, data.shape[1])), axis=0)
        bridge = walk[:-1] - t * walk[-1]
        bridge *= wander * scale / (0.5 * np.sqrt(n + 1))
        noise = jitter * scale * rng.normal(size=(n, data.shape[1]))
        data[a:b] = left + (right - left) * t + bridge + noise
    return type(stream)(**{**stream, "data": data})


def _subsample(index, y, limit, rng):
    if len(index) <= limit:
        return index
    return np.sort(rng.choice(index, limit, replace=False))


def run_set(name, X, y, seed, args, novel):
    rng = np.random.default_rng(seed)
    classes = np.unique(y)
    unknown = np.array([], dtype=classes.dtype)
    if novel:
        unknown = rng.choice(classes, max(1, len(classes) // 4), replace=False)
    part = next(
        StratifiedKFold(4, shuffle=True, random_state=seed).split(np.zeros(len(y)), y)
    )[1]
    train = np.setdiff1d(part, np.flatnonzero(np.isin(y, unknown)))
    rest = np.setdiff1d(np.arange(len(y)), part)
    train = _subsample(train, y, args.max_train, rng)
    test = _subsample(rest, y, args.max_test, rng)
    test_known = test[~np.isin(y[test], unknown)]
    test_novel = test[np.isin(y[test], unknown)]
    Xtr, ytr = [X[i] for i in train], y[train]
    stream = make_stream(
        [X[i] for i in test_known],
        y[test_known],
        X_novel=[X[i] for i in test_novel] if novel else None,
        y_novel=y[test_novel] if novel else None,
        random_state=seed,
    )
    if args.idle_model == "drift":
        stream = drift_idle(stream, 0.05, 0.01, seed)
    lengths = np.array([len(m) for m in Xtr])
    train_stream = make_stream(Xtr, ytr, random_state=seed + 1000)
    idle = idle_windows(
        train_stream.data,
        train_stream.events,
        np.quantile(lengths, [0.1, 0.5, 0.9]).round().astype(int),
        max(1, int(round(args.idle_count * len(Xtr)))),
        max_iou=args.idle_iou,
        max_coverage=args.idle_coverage,
        random_state=seed,
    )
    spotter = MotionSpotter(
        CopulaRecognizer(reject_rate=args.reject_rate),
        stride=args.stride,
        **args.spotter,
    )
    n_hard = 0
    if args.hard_idle and not args.no_idle:
        # Hard examples of nothing: the false alarms of clones of the
        # spotter on streams of held-out training motions.
        hard = hard_idle_windows(
            spotter,
            Xtr,
            ytr,
            idle,
            n_streams=args.hard_idle,
            max_iou=args.idle_iou,
            max_coverage=args.hard_coverage,
            random_state=seed,
        )
        idle, n_hard = idle + hard, len(hard)
    reference = CopulaRecognizer().fit(Xtr, ytr)
    closed = float(
        np.mean(reference.predict([X[i] for i in test_known]) == y[test_known])
    )
    out = {"closed": closed, "minutes": len(stream.data) / FRAME_RATE / 60}
    median = float(np.median(lengths))

    spotter.fit(Xtr, ytr, idle=None if args.no_idle else idle)
    found, _, seconds = _harness.timed(lambda: spotter.find_events(stream.data))
    report = spotting_report(
        stream.events, found, len(stream.data), frame_rate=FRAME_RATE
    )
    out["spotter"] = _row(report, found, stream, seconds, median)
    out["spotter"]["hard"] = n_hard
    if spotter.activity_threshold_ is not None:
        # False rejection of the activity gate on the test motions cut by
        # hand (each at its own class's thresholds).
        gate = [
            spotter._active(
                spotter._activity(np.asarray(X[i], dtype=np.float64)[None])[0],
                spotter.activity_threshold_[y[i]],
            )
            for i in test_known
        ]
        out["spotter"]["gate_fr"] = 1.0 - float(np.mean(gate))
    if not (args.no_peer or args.no_idle) and _harness.has_aeon():
        window = int(round(median))
        hop = max(1, int(round(0.1 * window)))
        peer = OpenSetClassifier(
            _harness.minirocket_ridge(), reject_rate=args.reject_rate
        )
        # np.array of the list, not ytr's dtype: "idle" must not be cut to
        # the width of the class names.
        y_peer = np.array(ytr.tolist() + [spotter.idle_label_] * len(idle))
        peer.fit(Xtr + idle, y_peer)
        silent = {peer.unknown_label_, spotter.idle_label_}
        found, _, seconds = _harness.timed(
            lambda: sliding_window_events(peer, stream.data, window, hop, silent)
        )
        report = spotting_report(
            stream.events, found, len(stream.data), frame_rate=FRAME_RATE
        )
        out["peer"] = _row(report, found, stream, seconds, median)
    return out


def _row(report, found, stream, seconds, median):
    from skcopula.metrics import match_events

    pairs = match_events(stream.events, found)
    if "emitted" in found and len(pairs):
        delays = (
            found["emitted"].to_numpy()[pairs[:, 1]]
            - stream.events["end"].to_numpy()[pairs[:, 0]]
        )
        latency = float(delays.max()) / median
    else:
        latency = float("nan")
    hours = len(stream.data) / FRAME_RATE / 3600
    return {
        "f1": report["f1"],
        "fa10": 10 * report["false_alarms_per_minute"],
        "novel": report["novel_detection_rate"],
        "latency": latency,
        "s_per_h": seconds / hours,
    }


def table(results, novel):
    head = f"{'set':<14}{'closed':>7}{'spot F1':>9}{'ratio':>7}{'FA/10min':>9}"
    head += f"{'lat/med':>8}{'s/h':>7}{'peer F1':>9}{'peer FA':>8}"
    if novel:
        head += f"{'novel det.':>11}{'peer nov.':>10}"
    head += f"{'gate FR':>8}{'hard':>6}"
    print(head)
    for name, runs in results.items():

        def mean(who, key, runs=runs):
            return np.nanmean([r[who][key] for r in runs if who in r])

        closed = np.mean([r["closed"] for r in runs])
        f1 = mean("spotter", "f1")
        line = f"{name:<14}{closed:7.3f}{f1:9.3f}{f1 / closed:7.3f}"
        line += f"{mean('spotter', 'fa10'):9.2f}{mean('spotter', 'latency'):8.2f}"
        line += f"{mean('spotter', 's_per_h'):7.1f}"
        has_peer = any("peer" in r for r in runs)
        line += (
            f"{mean('peer', 'f1'):9.3f}{mean('peer', 'fa10'):8.2f}"
            if has_peer
            else f"{'-':>9}{'-':>8}"
        )
        if novel:
            line += f"{mean('spotter', 'novel'):11.2f}"
            line += f"{mean('peer', 'novel'):10.2f}" if has_peer else f"{'-':>10}"
        gated = [r["spotter"]["gate_fr"] for r in runs if "gate_fr" in r["spotter"]]
        line += f"{np.mean(gated):8.3f}" if gated else f"{'-':>8}"
        line += f"{mean('spotter', 'hard'):6.1f}"
        print(line, flush=True)


def speed(args):
    from skcopula.datasets import read_trials

    folder = _harness.DATA / "vmg30-grasp"
    X, y = read_trials(folder, pattern="*.txt", usecols=slice(2, 32), return_X_y=True)
    X = [np.asarray(m, dtype=np.float64) for m in X]
    y = np.asarray(y)
    part = next(
        StratifiedKFold(4, shuffle=True, random_state=0).split(np.zeros(len(y)), y)
    )[1]
    rest = np.setdiff1d(np.arange(len(y)), part)
    spotter = MotionSpotter(
        CopulaRecognizer(reject_rate=0.02), stride=args.stride, **args.spotter
    )
    spotter.fit([X[i] for i in part], y[part])
    stream = make_stream([X[i] for i in rest], y[rest], random_state=0)
    _, wall, cpu = _harness.timed(lambda: spotter.find_events(stream.data))
    recorded = len(stream.data) / FRAME_RATE
    print(
        f"speed (stride {args.stride}): {stream.data.shape[1]} channels, "
        f"{recorded / 60:.1f} min at 100 Hz: {recorded / cpu:.0f}x real time in CPU "
        f"seconds ({3600 * cpu / recorded:.0f} s per hour), {recorded / wall:.0f}x "
        "in wall-clock seconds"
    )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--datasets", default=",".join(_harness.PANEL))
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--reject-rate", type=float, default=0.02)
    parser.add_argument("--max-test", type=int, default=300)
    parser.add_argument("--max-train", type=int, default=1000)
    parser.add_argument("--no-peer", action="store_true")
    parser.add_argument("--no-novel", action="store_true")
    parser.add_argument("--speed", action="store_true")
    parser.add_argument("--stride", type=float, default=0.2)
    parser.add_argument("--no-idle", action="store_true")
    parser.add_argument("--idle-coverage", type=float, default=1.0)
    parser.add_argument("--idle-count", type=float, default=1.0)
    parser.add_argument("--idle-iou", type=float, default=0.25)
    parser.add_argument("--hard-idle", type=int, default=8)
    parser.add_argument("--hard-coverage", type=float, default=1.0)
    parser.add_argument(
        "--idle-model", choices=("make_stream", "drift"), default="make_stream"
    )
    parser.add_argument(
        "--spotter",
        type=json.loads,
        default={},
        help="more MotionSpotter parameters, as JSON: '{\"activity_rate\": null}'",
    )
    args = parser.parse_args(argv)
    if args.speed:
        speed(args)
        return
    names = [n.strip() for n in args.datasets.split(",") if n.strip()]
    for novel in (False, True) if not args.no_novel else (False,):
        results = {}
        print(
            f"\n{'with never-trained classes' if novel else 'idle stretches'} "
            f"(reject_rate={args.reject_rate}, repeats={args.repeats})"
        )
        for name in names:
            data = _harness.load(name)
            if data is None:
                print(f"{name}: absent, skipped")
                continue
            X, y = data[0], np.asarray(data[1])
            results[name] = [
                run_set(name, X, y, r, args, novel) for r in range(args.repeats)
            ]
            table({name: results[name]}, novel)
        print("-- all sets")
        table(results, novel)


if __name__ == "__main__":
    main()
