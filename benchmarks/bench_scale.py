"""Time and memory of every classifier as the number of motions and channels grows.

Motions are 300 frames of 21 channels (10 classes: a smooth class trajectory
plus noise), for 1k / 10k / 50k motions; then 1k motions of 100 and 300
channels. For every model of ``BUILDERS`` it prints:

- fit and predict seconds: wall time and, in brackets, the CPU time of this
  process (``time.process_time``, all its threads), which the other
  processes of a shared machine disturb much less; both without tracing. A
  cell whose first fit + predict took at most ``--repeat-seconds`` CPU
  seconds is run ``--repeats`` times and keeps the fastest fit and predict
  (``runs`` says how many); larger cells run once, so a disturbance can only
  raise a ratio, never hide a cost;
- the peak memory that fit and predict allocate above what was held before
  them (:mod:`tracemalloc`, in a second, traced run) and that peak as a
  multiple of the input size (``X.nbytes``). A fit is traced only when it
  took at most ``--trace-fit-seconds`` CPU seconds (tracing nearly doubles
  hmmlearn's fit);
- the time ratio per 10x motions: the growth of the CPU time between two
  sizes scaled to a factor 10 (``(t2 / t1) ** (1 / log10(n2 / n1))``), 10
  meaning linear;
- for the iterative models (``n_iter_``: the baselines' EM or clustering
  iterations, summed over classes) the iterations and the same ratio of the
  CPU time per iteration: how the cost of one iteration grows, apart from
  how many iterations the data take to converge (which varies with the
  data and the seeds, not with the implementation's scaling).

BLAS keeps its own threads unless ``--blas-threads`` limits them: with
several BLAS threads the CPU time also counts their waiting, which a busy
machine lengthens, so ``--blas-threads 1`` gives the cleanest ratios of the
models that call BLAS on large matrices (``CopulaRecognizer``'s fit; the
baselines hold BLAS to one thread themselves).

After the motion sweep, a check fits the copula classifier with and without
learned thresholds at 16k motions (best of ``--repeats``).

Targets: every predict within 1x the input in extra memory; the learned
thresholds' fit within 3x of the plain fit at 16k motions; times linear in
the motions (ratio per 10x at most 12).

A cell whose fit + predict CPU time, extrapolated from the previous sizes of
its sweep (motions, or channels from the 1k x 21 cell on, with the growth
exponent seen between the last two sizes, at least linear), would exceed
``--max-seconds`` is skipped with a note; so is one whose fit's peak memory,
extrapolated the same way from the traced fits, would exceed ``--max-gib``.
Run (it takes about an hour on two cores; the full run holds a 2.5 GB input
at 50k motions)::

    nice python benchmarks/bench_scale.py
    python benchmarks/bench_scale.py --quick   # 1k and 10k motions only
    python benchmarks/bench_scale.py --sizes 1000 --channels --models copula

The reading row (``--reading-sizes``, in MB; default 1, 50 and 500):
:func:`~skcopula.datasets.read_trials` and
:func:`~skcopula.datasets.read_recordings` on one CSV file of that size (a
header and 21 channels of 6-decimal numbers, written to a temporary folder
and deleted after), each in a fresh process: wall seconds, MB/s, and the
peak resident memory above the process's own before the call
(``ru_maxrss`` less ``VmRSS`` after the imports) as a multiple of the file
size. Target: at most 3x. ``--only-reading`` runs this row alone::

    python benchmarks/bench_scale.py --only-reading --reading-sizes 1 50

Adding a model is one entry of ``BUILDERS``: a name, a function returning a
fresh estimator (or raising ImportError when it does not exist yet), and the
largest number of motions to run it on.
"""

import argparse
import math
import platform
import tracemalloc
from functools import partial

import numpy as np
from _harness import registered, timed
from sklearn.base import clone


def _registry_model(name):
    """The estimator of the registry's method ``name``, on the raw motions.

    The registry's methods re-sample the motions first; the sweep measures
    the classifier itself, so it takes the method's last step (a fresh
    :class:`~skcopula.recognizer.CopulaRecognizer` is one step already).
    """
    model = registered(name)
    return model.steps[-1][1] if hasattr(model, "steps") else model


def _copula():
    return _registry_model("EC")


def _copula_learned():
    # Thresholds from the closed-form leave-one-out distances.
    from skcopula import OpenSetClassifier

    return OpenSetClassifier(_copula(), reject_rate=0.05)


#: (name, builder, largest number of motions). One line per model.
BUILDERS = [
    ("copula", _copula, None),
    ("copula learned-alpha", _copula_learned, None),
    ("CopulaRecognizer", partial(_registry_model, "CopulaRecognizer"), None),
    ("TimeClustering", partial(_registry_model, "TC"), 10_000),
    ("GMM", partial(_registry_model, "GMM"), 10_000),
    ("HMM", partial(_registry_model, "HMM"), 10_000),
]

N_CLASSES = 10


def make_motions(n_motions, n_frames=300, n_channels=21, seed=0):
    """Return ``(X, y)``: class trajectories plus noise, filled in place.

    Every class has a smooth random trajectory (a cumulative sum of noise,
    smoothed); a motion is its class's trajectory plus white noise. The 3-D
    array is filled in blocks so that building it needs no second copy.
    """
    rng = np.random.default_rng(seed)
    steps = rng.normal(size=(N_CLASSES, n_frames, n_channels))
    templates = np.cumsum(steps, axis=1) / np.sqrt(n_frames)
    y = np.arange(n_motions) % N_CLASSES
    X = np.empty((n_motions, n_frames, n_channels))
    block = 1000
    for start in range(0, n_motions, block):
        part = X[start : start + block]
        rng.standard_normal(out=part)
        part *= 0.3
        part += templates[y[start : start + block]]
    return X, y


def _traced(func):
    """Return ``func()`` and the peak bytes it allocated above the start."""
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        before = tracemalloc.get_traced_memory()[0]
        out = func()
        peak = tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()
    return out, peak


def _iterations(model):
    """Total iterations of the fit (``n_iter_`` summed over classes), or None."""
    n_iter = getattr(model, "n_iter_", None)
    return None if n_iter is None else int(np.sum(n_iter))


def measure(estimator, X, y, trace_fit_seconds, repeat_seconds=20.0, repeats=3):
    """Fit and predict seconds and peak extra bytes of ``estimator`` on X.

    Times are the process CPU time (``time.process_time``: every thread of
    this process, not the other processes of a shared machine) and the wall
    time. A cell whose first fit + predict took at most ``repeat_seconds``
    CPU seconds is timed ``repeats`` times and keeps the fastest run of
    each, so that the small sizes, which carry the ratios' denominators,
    are not inflated by a single disturbed run; larger cells run once (a
    disturbance there can only raise their ratio, never hide a cost).

    The fit is traced again (for its memory) only when the untraced fit took
    at most ``trace_fit_seconds`` CPU seconds: tracing nearly doubles the
    time of Python-heavy fits (hmmlearn's), and the fits' memory does not
    depend on the number of motions (about 2x the input for the baselines).
    """
    fit_s = predict_s = fit_cpu = predict_cpu = math.inf
    runs = 0
    while True:
        model, wall, cpu = timed(lambda: clone(estimator).fit(X, y))
        fit_s, fit_cpu = min(fit_s, wall), min(fit_cpu, cpu)
        pred, wall, cpu = timed(partial(model.predict, X))
        predict_s, predict_cpu = min(predict_s, wall), min(predict_cpu, cpu)
        runs += 1
        if runs >= repeats or fit_cpu + predict_cpu > repeat_seconds:
            break
        del model, pred
    accuracy = float(np.mean(pred == y))
    iterations = _iterations(model)
    del pred
    _, predict_mem = _traced(lambda: model.predict(X))
    fit_mem = None
    if fit_cpu <= trace_fit_seconds:
        del model
        _, fit_mem = _traced(lambda: clone(estimator).fit(X, y))
    return {
        "fit_s": fit_s,
        "predict_s": predict_s,
        "fit_cpu": fit_cpu,
        "predict_cpu": predict_cpu,
        "fit_mem": fit_mem,
        "predict_mem": predict_mem,
        "accuracy": accuracy,
        "iterations": iterations,
        "runs": runs,
    }


def _per_10x(t1, t2, n1, n2):
    return (t2 / t1) ** (1.0 / math.log10(n2 / n1))


def _projected_seconds(history, size):
    """CPU seconds of one fit + predict at ``size``, extrapolated from ``history``.

    The growth exponent is the one seen between the last two sizes (at
    least 1, linear); with one size it is linear.
    """
    s_last, t_last, _ = history[-1]
    exponent = 1.0
    if len(history) >= 2:
        s_prev, t_prev, _ = history[-2]
        exponent = max(1.0, math.log(t_last / t_prev) / math.log(s_last / s_prev))
    return t_last * (size / s_last) ** exponent


def _print_row(name, shape, res, nbytes, prev):
    n, frames, channels = shape
    fit_mem = "not traced"
    if res["fit_mem"] is not None:
        fit_mem = f"{res['fit_mem'] / 2**20:.0f} ({res['fit_mem'] / nbytes:.2f}x)"
    ratio_fit = ratio_pred = ratio_iter = "-"
    iterations = "-" if res["iterations"] is None else str(res["iterations"])
    if prev is not None:
        n_prev, _, before = prev
        ratio_fit = f"{_per_10x(before['fit_cpu'], res['fit_cpu'], n_prev, n):.1f}"
        ratio_pred = (
            f"{_per_10x(before['predict_cpu'], res['predict_cpu'], n_prev, n):.1f}"
        )
        if res["iterations"] and before["iterations"]:
            per_iter = res["fit_cpu"] / res["iterations"]
            per_iter_before = before["fit_cpu"] / before["iterations"]
            ratio_iter = f"{_per_10x(per_iter_before, per_iter, n_prev, n):.1f}"
    print(
        f"| {name} | {n} x {frames} x {channels} | {nbytes / 2**20:.0f} "
        f"| {res['fit_s']:.2f} ({res['fit_cpu']:.2f}) "
        f"| {res['predict_s']:.2f} ({res['predict_cpu']:.2f}) | {res['runs']} "
        f"| {fit_mem} "
        f"| {res['predict_mem'] / 2**20:.0f} ({res['predict_mem'] / nbytes:.2f}x) "
        f"| {ratio_fit} | {ratio_pred} | {iterations} | {ratio_iter} "
        f"| {res['accuracy']:.3f} |",
        flush=True,
    )


def _projected_gib(history, size):
    """Peak extra GiB of the next fit, extrapolated like _projected_seconds.

    From the traced fit peaks of the last two cells (their growth exponent,
    at least 1); None when the last cell's fit was not traced.
    """
    peaks = [(s, res["fit_mem"]) for s, _, res in history if res["fit_mem"]]
    if not peaks or peaks[-1][0] != history[-1][0]:
        return None
    s_last, m_last = peaks[-1]
    exponent = 1.0
    if len(peaks) >= 2:
        s_prev, m_prev = peaks[-2]
        exponent = max(1.0, math.log(m_last / m_prev) / math.log(s_last / s_prev))
    return m_last * (size / s_last) ** exponent / 2**30


def _sweep(estimators, shapes, axis, history, opts):
    """Measure every model on every shape; ``axis`` is the dimension that grows.

    ``history[name]`` holds ``(size, cpu seconds, result)`` of the cells run
    so far along this sweep; it projects the next cell's time (see
    _projected_seconds) and fit memory (_projected_gib), and a cell beyond
    ``--max-seconds`` or ``--max-gib`` is skipped with a note.
    """
    for shape in shapes:
        X, y = make_motions(*shape)
        for name, estimator, limit in estimators:
            if limit is not None and shape[0] > limit:
                continue
            past = history.setdefault(name, [])
            where = " x ".join(map(str, shape))
            if past:
                projected = _projected_seconds(past, shape[axis])
                gib = _projected_gib(past, shape[axis])
                if projected > opts.max_seconds:
                    print(
                        f"<!-- {name} at {where}: skipped, about {projected:.0f} "
                        "cpu s projected for one fit and predict (--max-seconds "
                        f"{opts.max_seconds:g}) -->",
                        flush=True,
                    )
                    continue
                if gib is not None and gib > opts.max_gib:
                    print(
                        f"<!-- {name} at {where}: skipped, about {gib:.1f} GiB "
                        f"projected for the fit's peak (--max-gib {opts.max_gib:g})"
                        " -->",
                        flush=True,
                    )
                    continue
            res = measure(
                estimator,
                X,
                y,
                opts.trace_fit_seconds,
                opts.repeat_seconds,
                opts.repeats,
            )
            prev = past[-1] if past and axis == 0 else None
            _print_row(name, shape, res, X.nbytes, prev)
            past.append((shape[axis], res["fit_cpu"] + res["predict_cpu"], res))
        del X, y


def _header():
    print(
        "\n| model | motions x frames x channels | input MiB | fit s (cpu s) "
        "| predict s (cpu s) | runs | fit peak extra MiB (x input) "
        "| predict peak extra MiB (x input) | fit cpu per 10x "
        "| predict cpu per 10x | fit iterations | fit cpu per iteration per 10x "
        "| training accuracy |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|", flush=True)


def _best_fit(builder, X, y, repeats):
    """Fastest of ``repeats`` fits: wall and CPU seconds."""
    runs = [timed(lambda: builder().fit(X, y))[1:] for _ in range(repeats)]
    return min(w for w, _ in runs), min(c for _, c in runs)


def run(sizes, channel_sizes, learned_check, opts):
    _header()
    estimators = []
    for name, builder, limit in BUILDERS:
        if opts.models and name not in opts.models:
            continue
        try:
            estimators.append((name, builder(), limit))
        except ImportError as exc:
            print(f"<!-- {name}: skipped, it cannot be imported ({exc}) -->")
    by_motions = {}
    _sweep(estimators, [(n, 300, 21) for n in sizes], 0, by_motions, opts)
    if learned_check:
        X, y = make_motions(learned_check)
        plain_s, plain_cpu = _best_fit(_copula, X, y, opts.repeats)
        learned_s, learned_cpu = _best_fit(_copula_learned, X, y, opts.repeats)
        del X, y
        print(
            f"\nlearned-alpha fit at {learned_check} motions (best of "
            f"{opts.repeats}): {learned_s:.2f} s ({learned_cpu:.2f} cpu s), plain "
            f"fit {plain_s:.2f} s ({plain_cpu:.2f} cpu s), ratio "
            f"{learned_s / plain_s:.1f}x wall, {learned_cpu / plain_cpu:.1f}x cpu "
            "(target <= 3x)",
            flush=True,
        )
    # The channel sweep starts from the 1k x 21 cell when there is one.
    if channel_sizes:
        _header()
    by_channels = {
        name: [(21, cpu, res) for n, cpu, res in past if n == 1000]
        for name, past in by_motions.items()
    }
    _sweep(estimators, [(1000, 300, m) for m in channel_sizes], 2, by_channels, opts)


_READ_CHILD = """
import json, resource, sys, time
from pathlib import Path
from skcopula.datasets import read_recordings, read_trials
def rss():
    for line in open("/proc/self/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
reader, root = sys.argv[1], Path(sys.argv[2])
before = rss()
start = time.perf_counter()
if reader == "read_trials":
    data = read_trials(root).data
else:
    data = read_recordings(root / "a").data
seconds = time.perf_counter() - start
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"seconds": seconds, "extra": peak - before, "shape": data[0].shape}))
"""


def _write_csv(path, n_bytes, n_channels=21, seed=0):
    """A CSV of about ``n_bytes``: a header, then a 1 MB block of rows repeated."""
    rng = np.random.default_rng(seed)
    rows = rng.normal(size=(2000, n_channels))
    block = "\n".join(",".join(f"{v:.6f}" for v in row) for row in rows) + "\n"
    block = block * max(1, round(2**20 / len(block)))
    with open(path, "w") as f:
        f.write(",".join(f"ch{j}" for j in range(n_channels)) + "\n")
        written = 0
        while written + len(block) <= max(n_bytes, len(block)):
            f.write(block)
            written += len(block)
    return path.stat().st_size


def reading_row(sizes_mb):
    """Print the reading table: seconds, MB/s and peak memory per file size."""
    import json
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    print(
        "\n| reader | file MB | seconds | MB/s | peak extra MB | peak / file |\n"
        "|---|---:|---:|---:|---:|---:|",
        flush=True,
    )
    for mb in sizes_mb:
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            (root / "a").mkdir()
            size = _write_csv(root / "a" / "0.csv", int(mb * 2**20))
            for reader in ("read_trials", "read_recordings"):
                proc = subprocess.run(
                    [sys.executable, "-c", _READ_CHILD, reader, str(root)],
                    capture_output=True,
                    text=True,
                )
                if proc.returncode:
                    print(f"| {reader} | {size / 2**20:.0f} | failed: "
                          f"{proc.stderr.strip().splitlines()[-1]} | | | |")  # fmt: skip
                    continue
                got = json.loads(proc.stdout)
                print(
                    f"| {reader} | {size / 2**20:.1f} | {got['seconds']:.2f} | "
                    f"{size / 2**20 / got['seconds']:.1f} | "
                    f"{got['extra'] / 2**20:.0f} | {got['extra'] / size:.2f} |",
                    flush=True,
                )


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="1k and 10k motions")
    parser.add_argument(
        "--sizes", type=int, nargs="+", default=None, help="motion counts (21 ch)"
    )
    parser.add_argument(
        "--channels", type=int, nargs="*", default=None, help="channel counts (1k)"
    )
    parser.add_argument(
        "--models",
        nargs="+",
        default=None,
        choices=[name for name, _, _ in BUILDERS],
        help="models to run (default: all)",
    )
    parser.add_argument(
        "--max-seconds",
        type=float,
        default=300.0,
        help="skip a cell projected above this many CPU s for fit + predict",
    )
    parser.add_argument(
        "--max-gib",
        type=float,
        default=8.0,
        help="skip a cell whose fit is projected above this many GiB extra",
    )
    parser.add_argument(
        "--trace-fit-seconds",
        type=float,
        default=60.0,
        help="trace a fit's memory only when it took at most this many CPU s",
    )
    parser.add_argument(
        "--repeats",
        type=int,
        default=3,
        help="timed runs of a cell that takes at most --repeat-seconds (best kept)",
    )
    parser.add_argument(
        "--repeat-seconds",
        type=float,
        default=20.0,
        help="repeat a cell only when its first fit + predict took at most this",
    )
    parser.add_argument(
        "--blas-threads",
        type=int,
        default=None,
        help="BLAS threads of every model (threadpoolctl); default: the library's",
    )
    parser.add_argument(
        "--learned-check",
        type=int,
        default=None,
        help="motions of the learned-vs-plain fit check (default 16000; 0 skips)",
    )
    parser.add_argument(
        "--reading-sizes",
        type=float,
        nargs="*",
        default=[1, 50, 500],
        help="CSV sizes in MB of the reading row (none: skip it)",
    )
    parser.add_argument(
        "--only-reading", action="store_true", help="run the reading row alone"
    )
    args = parser.parse_args()
    if args.only_reading:
        reading_row(args.reading_sizes)
        return
    sizes = args.sizes or ([1000, 10_000] if args.quick else [1000, 10_000, 50_000])
    channels = args.channels if args.channels is not None else [100, 300]
    if args.quick and args.channels is None:
        channels = []
    check = args.learned_check
    if check is None:
        check = 0 if args.quick else 16_000
    print(
        f"# bench_scale: {platform.processor() or platform.machine()}, numpy "
        f"{np.__version__}, Python {platform.python_version()}\n"
    )
    if args.blas_threads is None:
        run(sizes, channels, check, args)
    else:
        from threadpoolctl import threadpool_limits

        print(f"BLAS limited to {args.blas_threads} thread(s)\n")
        with threadpool_limits(limits=args.blas_threads, user_api="blas"):
            run(sizes, channels, check, args)
    if args.reading_sizes:
        reading_row(args.reading_sizes)


if __name__ == "__main__":
    main()
