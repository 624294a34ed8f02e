"""Per-frame cost of live recognition: incremental Spearman vs naive recompute.

Run: ``python benchmarks/bench_streaming.py [--window 300] [--channels 21]``,
or ``--hops 1,2,4,8,16,32,100`` for the cost of both modes at every hop and
the crossover that ``skcopula.streaming.INCREMENTAL_MAX_HOP`` is set from.

A classifier with 23 templates (the paper's 13 grasps + 10 manipulations) of
21 channels is fitted on random smooth motions; a stream is then fed frame by
frame to :class:`skcopula.streaming.StreamingRecognizer` with ``hop=1`` (a
decision at every frame), in incremental mode and in recompute mode
(``spearman_matrix`` of the whole window at every frame). The script prints
the mean cost per frame, the maximum sustainable frame rate and their ratio,
measured side by side in one run; "ranks only" is the incremental rank
upkeep alone (no decision), the floor of the per-frame cost.
"""

import argparse

import numpy as np
from _harness import best_time

from skcopula import CopulaTemplateClassifier
from skcopula.streaming import StreamingRecognizer


def _classifier(rng, n_classes, n_channels):
    X, y = [], []
    for k in range(n_classes):
        mix = rng.normal(size=(n_channels, n_channels))
        for _ in range(2):
            X.append(rng.normal(size=(400, n_channels)).cumsum(axis=0) @ mix)
            y.append(k)
    return CopulaTemplateClassifier().fit(X, y)


def _per_frame(live, stream):
    """Least wall seconds per frame of 3 runs over the stream after a full window."""
    rest = stream[live.window :]

    def fill():
        live.reset()
        live.update(stream[: live.window])  # fill the window first

    def run():
        for frame in rest:
            live.update(frame)

    return best_time(run, repeats=3, clock="wall", setup=fill)[0] / len(rest)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--window", type=int, default=300)
    parser.add_argument("--channels", type=int, default=21)
    parser.add_argument("--frames", type=int, default=2000)
    parser.add_argument("--hop", type=int, default=1)
    parser.add_argument("--hops", default=None, help="comma list: sweep the hop")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    clf = _classifier(rng, 23, args.channels)
    stream = np.round(
        rng.normal(size=(args.window + args.frames, args.channels)).cumsum(0)
    )
    if args.hops:
        return _sweep(clf, stream, args, [int(h) for h in args.hops.split(",")])
    rows = []
    modes = (
        ("incremental", True, args.hop),  # forced: the rank upkeep
        ("recompute", False, args.hop),
        ("ranks only", True, 10**9),  # rank upkeep without decisions
    )
    for mode, incremental, hop in modes:
        live = StreamingRecognizer(
            clf, window=args.window, hop=hop, incremental=incremental
        )
        cost = _per_frame(live, stream)
        rows.append((mode, cost))
    print(
        f"window={args.window} channels={args.channels} hop={args.hop} "
        f"templates=23 frames={args.frames} (best of 3)"
    )
    print(f"{'mode':<12} {'ms/frame':>9} {'max Hz':>9}")
    for mode, cost in rows:
        print(f"{mode:<12} {1e3 * cost:9.3f} {1.0 / cost:9.0f}")
    print(f"speed-up of incremental over recompute: {rows[1][1] / rows[0][1]:.1f}x")


def _sweep(clf, stream, args, hops):
    """Per-frame cost of both modes at every hop, and where they cross."""
    print(
        f"window={args.window} channels={args.channels} templates=23 "
        f"frames={args.frames} (best of 3); us/frame"
    )
    print(f"{'hop':>5} {'incremental':>12} {'recompute':>10} {'ratio':>6}")
    crossover = None
    for hop in hops:
        costs = []
        for incremental in (True, False):
            live = StreamingRecognizer(
                clf, window=args.window, hop=hop, incremental=incremental
            )
            costs.append(_per_frame(live, stream))
        ratio = costs[0] / costs[1]
        if crossover is None and ratio > 1:
            crossover = hop
        print(f"{hop:5d} {1e6 * costs[0]:12.1f} {1e6 * costs[1]:10.1f} {ratio:6.2f}")
    print(f"first hop where recomputing is faster: {crossover}")


if __name__ == "__main__":
    main()
