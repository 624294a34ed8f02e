"""The command line: ``skcopula`` (or ``python -m skcopula``).

``skcopula benchmark`` runs the paper's comparison (Section IV) and prints a
Markdown table; with ``--out DIR`` it also writes every fold's result
(``results.csv``, ``results.json``), the table (``table.md``) and, with
matplotlib, the figures (``rates``, ``fit_times``, ``templates``,
``confusion`` as PNG, PDF or SVG). ``skcopula fit`` trains one method on a
dataset and saves it (:func:`~skcopula.persistence.save_model`);
``skcopula predict`` loads it and recognises new recordings. Datasets are
read by :func:`~skcopula.datasets.load_dataset`; ``skcopula COMMAND --help``
lists the options.
"""

import argparse
import json
import os
import sys
import warnings
from contextlib import contextmanager, nullcontext
from datetime import datetime
from pathlib import Path

import numpy as np

from .._atomic import temporary_path, write_all, write_atomic
from ..datasets import READING_OPTIONS
from ..exceptions import UnreadFilesWarning
from .registry import available_methods, get_method, make_method
from .runner import PAPER_METHOD, PROTOCOLS, default_methods, run_benchmark
from .tables import markdown_table, reference_k, summarize

__all__ = ["DEFAULT_FIT_METHOD", "build_parser", "main", "parse_n_points"]

DEFAULT_N_POINTS = "5,10,15,20,30"
#: The re-sampled points ``skcopula fit`` gives a method other than
#: :data:`DEFAULT_FIT_METHOD` when ``--n-points`` is not given;
#: ``CopulaRecognizer`` keeps its class default (64), the model every panel
#: table measures.
FIT_N_POINTS = 15
#: The method ``skcopula fit`` trains when ``--method`` is not given.
DEFAULT_FIT_METHOD = "CopulaRecognizer"
PROTOCOL_HELP = (
    "tenth: the paper's protocol, one tenth of every class trains and nine "
    "tenths test, each tenth in turn (parts shuffled with --seed); on data "
    "with subjects it runs on one subject (--subject, default the first). "
    "pooled: tenth on the motions of all subjects pooled. loso: leave one "
    "subject out (default: tenth)"
)


def parse_n_points(text):
    """Parse ``--n-points``: a comma list ``5,10,15`` or a range ``2:30:2``.

    A range ``start:stop[:step]`` includes ``stop`` when the steps reach it
    (``2:30:2`` is 2, 4, ..., 30); ranges and values can be mixed
    (``5,10:20:5``). Every value must be an int >= 2.

    Parameters
    ----------
    text : str

    Returns
    -------
    ks : list of int
        Sorted, without duplicates.

    Raises
    ------
    ValueError
        On any other syntax, a value below 2 or an empty range.

    Examples
    --------
    >>> from skcopula.experiments.cli import parse_n_points
    >>> parse_n_points("5,10,15"), parse_n_points("2:10:4"), parse_n_points("3:5")
    ([5, 10, 15], [2, 6, 10], [3, 4, 5])
    """
    values = []
    for part in str(text).split(","):
        try:
            bounds = [int(p) for p in part.strip().split(":")]
            if len(bounds) == 1:
                values.extend(bounds)
                continue
            start, stop, step = (*bounds, 1)[:3]
            if len(bounds) > 3 or step < 1 or stop < start:
                raise ValueError
            values.extend(range(start, stop + 1, step))
        except ValueError:
            raise ValueError(
                f"invalid n-points {text!r}: expected ints >= 2 as a list "
                "'5,10,15' or a range 'start:stop[:step]' such as '2:30:2'."
            ) from None
    if not values or min(values) < 2:
        raise ValueError(
            f"invalid n-points {text!r}: every number of points must be >= 2."
        )
    return sorted(set(values))


def _arg_type(check):
    """An argparse type from a function that raises ValueError."""

    def convert(text):
        try:
            return check(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    return convert


def _int_at_least(low, what):
    def check(text):
        try:
            value = int(text)
        except ValueError:
            value = low - 1
        if value < low:
            raise ValueError(f"expected an int >= {low}{what}; got {text!r}.")
        return value

    return _arg_type(check)


def _n_jobs(text):
    if text.lstrip("-").isdigit() and int(text) != 0:
        return int(text)
    raise ValueError(f"expected a non-zero int (-1: all cores); got {text!r}.")


def _method(text):
    try:
        return get_method(text.strip()).name
    except KeyError as exc:
        raise ValueError(exc.args[0]) from None


def _methods(text):
    if text.strip().lower() == "all":
        return available_methods()
    names = [_method(name) for name in text.split(",") if name.strip()]
    if not names:
        raise ValueError("--methods needs at least one method name.")
    return list(dict.fromkeys(names))


def _header(text):
    if text in ("infer", "none"):
        return None if text == "none" else "infer"
    if text.isdigit():
        return int(text)
    raise ValueError(f"expected infer, none or a row number; got {text!r}.")


def _column(text):
    return int(text) if text.lstrip("-").isdigit() else text


#: The options of reading a folder of text files (``fit`` stores them).
_READING = [
    ("--layout", dict(choices=("auto", "class", "subject/class", "class/subject_"),
                      default="auto", help="root/<class>/*, root/<subject>/<class>/* "
                      "or root/<class>/<subject>_* (default: auto, detected, printed)")),
    ("--header", dict(type=_arg_type(_header), default="infer",
                      help="infer, none, or the row of the channel names")),
    ("--time-column", dict(type=_column, help="index or name of a time column, "
                           "dropped from the channels")),
    ("--drop-columns", dict(type=_int_at_least(0, ""), default=0,
                            help="leading columns to drop, such as a tick")),
    ("--pattern", dict(default="*", help="glob of the files (default: *)")),
    ("--delimiter", dict(help="default: detected")),
    ("--encoding", dict(default="utf-8", help="default: utf-8")),
]  # fmt: skip
_DATASET = (
    "grasp, in_hand or both (built-in synthetic data), a folder of per-trial "
    "text files, a .ts file, or a folder of .ts files"
)
_COMMANDS = {
    "benchmark": ("run the paper's comparison and print the table", [
        ("--dataset", dict(default="grasp", help=f"{_DATASET} (default: grasp)")),
        ("--protocol", dict(choices=PROTOCOLS, default="tenth", help=PROTOCOL_HELP)),
        ("--subject", dict(help="tenth: subject id or 'all'")),
        ("--methods", dict(type=_arg_type(_methods), help="comma list or 'all' "
                           "(default: the paper's; --list-methods lists them)")),
        ("--n-points", dict(type=_arg_type(parse_n_points),
                            default=parse_n_points(DEFAULT_N_POINTS),
                            help=f"k: '5,10,15' or '2:30:2' ({DEFAULT_N_POINTS})")),
        ("--repeats", dict(type=_int_at_least(1, ""), default=1)),
        ("--n-splits", dict(type=_int_at_least(2, " (one part trains, the others "
                            "test)"), default=10, help="parts of tenth and pooled")),
        ("--n-repeats", dict(type=_int_at_least(1, ""), default=10,
                             help="built-in data: trials per class and subject")),
        ("--n-jobs", dict(type=_arg_type(_n_jobs), default=-1)),
        ("--seed", dict(type=int, default=0, help="base seed (default: 0)")),
        ("--out", dict(type=Path, help="output folder (a new sub-folder when it "
                       "holds files, unless --force)")),
        ("--force", dict(action="store_true", help="write into --out as is")),
        ("--format", dict(choices=("png", "pdf", "svg"), default="png")),
        ("--confusion-method", dict(type=_arg_type(_method), help="method of the "
                                    f"confusion matrix (default: {PAPER_METHOD})")),
        ("--quiet", dict(action="store_true", help="no progress, no warnings")),
        ("--backend", dict(choices=("loky", "dask"), default="loky")),
        ("--scheduler", dict(help="dask scheduler address")),
        ("--list-methods", dict(action="store_true")),
        *_READING,
    ]),
    "fit": ("train a method on a dataset and save it", [
        ("--dataset", dict(required=True, help=_DATASET)),
        ("--model", dict(type=Path, required=True, help="file to write (.skops)")),
        ("--method", dict(type=_arg_type(_method), default=DEFAULT_FIT_METHOD,
                          help=f"registered method (default: {DEFAULT_FIT_METHOD})")),
        ("--n-points", dict(type=_int_at_least(2, ""), help="re-sampled points "
                            f"k (default: {DEFAULT_FIT_METHOD}'s own, 64 as the "
                            f"class; {FIT_N_POINTS} for the other methods)")),
        ("--subject", dict(help="train on one subject only (default: all)")),
        ("--seed", dict(type=int, default=0, help="seed of the method "
                        "(default: 0)")),
        ("--force", dict(action="store_true", help="replace an existing "
                         "--model file")),
        ("--reject-rate", dict(type=float, help="open set: the share of known "
                               "motions to reject (method's reject_rate)")),
        *_READING,
    ]),
    "predict": ("recognise recordings with a saved model", [
        ("paths", dict(nargs="+", type=Path, metavar="PATH", help="recording "
                       "files, or folders of them (read with the model's "
                       "options, matched to its channels by name)")),
        ("--model", dict(type=Path, required=True, help="a model file written "
                         "by skcopula fit")),
        ("--out", dict(type=Path, help="CSV to write (default: stdout); never "
                       "the model or a recording")),
        ("--force", dict(action="store_true", help="replace an existing --out")),
    ]),
    "spot": ("find the motions of whole recordings with a saved MotionSpotter", [
        ("paths", dict(nargs="+", type=Path, metavar="RECORDING", help="whole "
                       "recordings, one file each (matched to the model's "
                       "channels by name)")),
        ("--model", dict(type=Path, required=True, help="a fitted MotionSpotter "
                         "saved with skcopula.persistence.save_model")),
        ("--out", dict(type=Path, help="events CSV to write (default: stdout); "
                       "never the model or a recording")),
        ("--force", dict(action="store_true", help="replace an existing --out")),
        *_READING[1:],
    ]),
}  # fmt: skip


def build_parser():
    """Return the :class:`argparse.ArgumentParser` of ``skcopula``.

    Returns
    -------
    parser : argparse.ArgumentParser

    Examples
    --------
    >>> from skcopula.experiments.cli import build_parser
    >>> args = build_parser().parse_args(["benchmark", "--methods", "EC,TC"])
    >>> args.methods, args.protocol
    (['EC', 'TC'], 'tenth')
    """
    from .._version import __version__

    parser = argparse.ArgumentParser(
        prog="skcopula", description="Hand-motion recognition with empirical copulas."
    )
    parser.add_argument(
        "--version", action="version", version=f"skcopula {__version__}"
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, (text, options) in _COMMANDS.items():
        command = sub.add_parser(name, help=text, description=text)
        for flag, kwargs in options:
            command.add_argument(flag, **kwargs)
        command.set_defaults(command_parser=command)
    return parser


def _reading_options(args):
    return {name: getattr(args, name) for name in READING_OPTIONS}


def _load(args, parser, subject=None):
    """Load ``--dataset``; its warnings (unread files, ...) as one line each."""
    from ..datasets import load_dataset

    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            bunch = load_dataset(
                args.dataset,
                subject=subject,
                n_repeats=getattr(args, "n_repeats", 10),
                random_state=args.seed,
                **_reading_options(args),
            )
    except (ValueError, OSError) as exc:
        parser.error(f"cannot read dataset {args.dataset}: {exc}")
    for warning in caught:
        print(f"skcopula: warning: {warning.message}", file=sys.stderr)
    if bunch.get("layout") and not getattr(args, "quiet", False):
        how = "detected" if args.layout == "auto" else "given"
        print(
            f"skcopula: read {args.dataset} as {bunch.layout} ({how})", file=sys.stderr
        )
    return bunch


def _out_folder(out, force, parser):
    """Create the output folder before any work; a new sub-folder per run."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        parser.error(f"--out {out} is a file, not a folder.")
    if out.is_dir() and any(out.iterdir()) and not force:
        stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
        out, n = out / stamp, 1
        while out.exists():
            n += 1
            out = out.with_name(f"{stamp}-{n}")
    created = not out.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".skcopula-write-test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        parser.error(f"--out {out} cannot be written: {exc}")
    return out, created


def _write_all(files, folder):
    """Write ``{name: writer(path)}`` atomically into ``folder``; the names."""
    write_all({Path(folder) / name: write for name, write in files.items()})
    return list(files)


def _check_destination(path, parser, flag):
    """Before any work: ``path`` can be created (folder, permission, name)."""
    try:
        os.fsencode(path)
    except UnicodeError:
        parser.error(f"{flag} {path!r}: the name cannot be encoded as a file name.")
    if path.is_dir():
        parser.error(f"{flag} {path} is a folder; give a file name.")
    if not path.parent.is_dir():
        parser.error(f"{flag} {path}: the folder {path.parent} does not exist.")
    try:
        temporary_path(path.parent, path.name).unlink()
    except OSError as exc:
        parser.error(f"{flag} {path}: cannot write to {path.parent} ({exc}).")


def _text_writer(text):
    return lambda path: Path(path).write_text(text, encoding="utf-8")


def _outputs(args, result, table, bunch, X, y):
    """The files of ``--out``: ``{name: writer(path)}``."""
    records = {
        "info": {**result.info, "protocol": result.protocol},
        "best_k": result.best_k,
        "best_method": result.best_method,
        # through pandas' JSON writer: NaN (failed folds) becomes null
        "results": json.loads(result.results.to_json(orient="records")),
    }
    files = {
        "results.csv": lambda p: result.results.to_csv(p, index=False),
        "results.json": _text_writer(json.dumps(records, indent=1, default=str)),
        "table.md": _text_writer(table + "\n"),
    }
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        if not args.quiet:
            print("matplotlib is not installed: no figures.", file=sys.stderr)
        return files
    from . import plots

    title = f"{bunch.name}, {bunch.subjects}, {result.protocol}"
    figures = {
        "rates": plots.plot_rates(result.results, title=title),
        "fit_times": plots.plot_fit_times(result.results, title=title),
    }
    if result.confusion is not None:
        method = result.confusion_method
        figures["confusion"] = plots.plot_confusion(
            result.confusion,
            result.classes,
            title=f"{method}, k={result.best_k[method]}, summed over folds",
        )
    ec = make_method(PAPER_METHOD, n_points=reference_k(result.results["k"]))
    figures["templates"] = plots.plot_templates(
        ec.fit(X, y), channel_names=bunch.get("channel_names")
    )
    for name, fig in figures.items():
        files[f"{name}.{args.format}"] = lambda p, fig=fig: fig.savefig(
            p, format=args.format, dpi=200
        )
    return files


@contextmanager
def _dask_backend(address):
    import joblib
    from dask.distributed import Client

    client = Client(address, timeout="20s") if address else Client(processes=False)
    with client, joblib.parallel_config(backend="dask"):
        yield


def _check_benchmark_args(args, parser):
    if args.backend == "dask":
        try:
            import dask.distributed  # noqa: F401
        except ImportError:
            parser.error(
                "--backend dask needs dask.distributed: "
                "pip install 'skcopula[distributed]'."
            )
    elif args.scheduler is not None:
        parser.error("--scheduler is only used with --backend dask.")
    methods = args.methods or default_methods()
    if args.confusion_method not in (None, *methods):
        parser.error(f"--confusion-method {args.confusion_method} is not in --methods.")
    if args.protocol != "tenth" and args.subject is not None:
        parser.error(
            f"--protocol {args.protocol} runs over all subjects; drop --subject."
        )
    return methods


def _benchmark(args, parser):
    if args.list_methods:
        width = max(map(len, available_methods()))
        for name in available_methods():
            method = get_method(name)
            mark = "*" if name in default_methods() else " "
            print(f"{mark} {name:{width}s} {method.description}")
        return 0
    methods = _check_benchmark_args(args, parser)
    if args.out is None:
        return _run(args, parser, methods, None)
    out, created = _out_folder(args.out, args.force, parser)
    try:
        return _run(args, parser, methods, out)
    except BaseException:  # a failed or interrupted run leaves no empty folder
        if created and not any(out.iterdir()):
            out.rmdir()
        raise


def _run(args, parser, methods, out):
    subject = {"tenth": args.subject or "first", "pooled": "all"}.get(args.protocol)
    bunch = _load(args, parser, subject)
    X, y, groups = bunch.data, np.asarray(bunch.target), bunch.get("groups")
    protocol = "pooled" if subject == "all" else args.protocol
    if protocol == "loso" and (groups is None or np.unique(groups).size < 2):
        parser.error(f"--protocol loso needs subjects; dataset {bunch.name} has none.")
    labels, counts = np.unique(y, return_counts=True)
    if protocol != "loso" and counts.min() < args.n_splits:
        parser.error(
            f"--n-splits {args.n_splits}: class {labels[counts.argmin()]!r} has "
            f"only {counts.min()} motions ({bunch.subjects})."
        )
    context = _dask_backend(args.scheduler) if args.backend == "dask" else nullcontext()
    try:
        with context, warnings.catch_warnings():
            if args.quiet:  # scikit-learn passes these filters on to its workers
                from sklearn.exceptions import ConvergenceWarning

                from ..exceptions import SkcopulaWarning

                warnings.simplefilter("ignore", SkcopulaWarning)
                warnings.simplefilter("ignore", ConvergenceWarning)
                warnings.filterwarnings("ignore", module="hmmlearn")
            result = run_benchmark(
                X,
                y,
                groups=groups,
                methods=methods,
                n_points=args.n_points,
                protocol=protocol,
                n_splits=args.n_splits,
                repeats=args.repeats,
                random_state=args.seed,
                n_jobs=args.n_jobs,
                progress=not args.quiet,
                confusion_method=args.confusion_method,
            )
    except OSError as exc:
        if args.backend == "dask":
            parser.error(f"cannot use the dask scheduler {args.scheduler}: {exc}")
        raise
    except ValueError as exc:
        parser.error(str(exc))
    info = result.info
    for method, k, error in info["failures"]:
        print(f"skcopula: {method} failed at k={k}: {error}", file=sys.stderr)
    if protocol == "loso":
        how = "leave one subject out"
    else:
        how = f"1/{args.n_splits} of every class trains, the rest tests, parts "
        how += f"shuffled with seed {args.seed}"
    caption = (
        f"Dataset {bunch.name}, {bunch.subjects}: {info['n_motions']} motions, "
        f"{info['n_classes']} classes. Protocol {protocol} ({how}), "
        f"{info['n_splits']} folds x {info['repeats']} repeat(s); recognition "
        f"rate mean ± std over the {info['n_splits'] * info['repeats']} folds; "
        f"best k chosen on these folds; times per fold; k swept: "
        f"{','.join(map(str, info['n_points']))}."
    )
    table = markdown_table(summarize(result.results), caption=caption)
    print(table)
    if out is not None:
        written = _write_all(_outputs(args, result, table, bunch, X, y), out)
        if not args.quiet:
            print(f"wrote {', '.join(written)} to {out}", file=sys.stderr)
    return 0


def _fit(args, parser):
    from ..persistence import save_model

    _check_destination(args.model, parser, "--model")
    if args.model.exists() and not args.force:
        parser.error(f"--model {args.model} exists; pass --force to replace it.")
    bunch = _load(args, parser, args.subject)
    n_points = args.n_points
    if n_points is None and args.method != DEFAULT_FIT_METHOD:
        n_points = FIT_N_POINTS
    model = make_method(args.method, n_points=n_points, random_state=args.seed)
    if args.reject_rate is not None:
        if "reject_rate" not in model.get_params():
            parser.error(f"--reject-rate: {args.method} has no reject_rate parameter.")
        model.set_params(reject_rate=args.reject_rate)
    X = bunch.data
    names = bunch.get("channel_names")
    if names is not None:  # the model keeps them: feature_names_in_
        import pandas as pd

        X = [pd.DataFrame(m, columns=names) for m in X]
    try:
        model.fit(X, np.asarray(bunch.target))
    except ValueError as exc:
        parser.error(f"cannot fit {args.method} on {args.dataset}: {exc}")
    save_model(model, args.model, reading_options=_reading_options(args))
    print(
        f"fitted {args.method} (k={_n_points(model)}) on {len(bunch.data)} motions of "
        f"{len(np.unique(bunch.target))} classes ({bunch.name}, {bunch.subjects}); "
        f"saved to {args.model}"
    )
    return 0


def _n_points(model):
    """The re-sampled points of a fitted method (its first step's, in a pipeline)."""
    first = model.steps[0][1] if hasattr(model, "steps") else model
    k = getattr(first, "n_points", None)
    return "all frames" if k is None else k


def _check_out(args, parser):
    """Refuse an --out that would overwrite the model, a recording or a file."""
    out = args.out
    _check_destination(out, parser, "--out")
    target = out.resolve()
    if target == args.model.resolve():
        parser.error(f"--out {out} is the model file; it is never overwritten.")
    for path in args.paths:
        given = path.resolve()
        if target == given or (out.exists() and target.is_relative_to(given)):
            parser.error(
                f"--out {out} is one of the recordings read ({path}); it is "
                "never overwritten."
            )
    if out.exists() and not args.force:
        parser.error(f"--out {out} exists; pass --force to replace it.")


def _scores(model, X):
    """The score of every motion's recognised class (higher: more confident)."""
    if hasattr(model, "decision_function"):
        scores = np.asarray(model.decision_function(X), dtype=float)
        return np.abs(scores) if scores.ndim == 1 else scores.max(axis=1)
    if hasattr(model, "predict_proba"):
        return np.asarray(model.predict_proba(X)).max(axis=1)
    return np.full(len(X), np.nan)


def _predict(args, parser):
    import pandas as pd

    from ..datasets import read_recordings
    from ..persistence import load_model

    if args.out is not None:
        _check_out(args, parser)
    try:
        model, options = load_model(args.model, return_options=True)
        options = {k: v for k, v in options.items() if k != "layout"}
        names = getattr(model, "feature_names_in_", None)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", UnreadFilesWarning)
            rec = read_recordings(args.paths, channel_names=names, **options)
        for warning in caught:
            print(f"skcopula: warning: {warning.message}", file=sys.stderr)
        X = rec.data
        if names is not None:  # so that the model checks the names too
            X = [pd.DataFrame(m, columns=list(map(str, names))) for m in X]
        labels = model.predict(X)
        scores = _scores(model, X)
    except (ValueError, OSError) as exc:
        parser.error(str(exc))
    table = pd.DataFrame(
        {
            "file": rec.filenames,
            "label": labels,
            "score": scores,
            "rejected": ~np.isin(labels, model.classes_),
        }
    )
    # Labels from folder names that are not valid UTF-8 hold surrogate
    # escapes: written back as the folder's own bytes.
    data = table.to_csv(index=False).encode("utf-8", "surrogateescape")
    if args.out is None:
        sys.stdout.flush()
        stream = getattr(sys.stdout, "buffer", None)
        if stream is None:
            sys.stdout.write(data.decode("utf-8", "replace"))
        else:
            stream.write(data)
            stream.flush()
    else:
        write_atomic(args.out, lambda p: Path(p).write_bytes(data))
    return 0


def _spot(args, parser):
    """Events of every recording: file, start, end (exclusive), label, score."""
    import pandas as pd

    from ..datasets import read_recordings
    from ..persistence import load_model
    from ..spotting import MotionSpotter

    if args.out is not None:
        _check_out(args, parser)
    try:
        model = load_model(args.model)
    except (ValueError, OSError) as exc:
        parser.error(str(exc))
    if not isinstance(model, MotionSpotter):
        parser.error(
            f"--model {args.model} holds a {type(model).__name__}, not a "
            "MotionSpotter (fit one in Python and save it with save_model)."
        )
    options = {
        name: getattr(args, name) for name in READING_OPTIONS if name != "layout"
    }
    names = getattr(model, "feature_names_in_", None)
    tables = []
    for path in args.paths:
        try:
            # Matched to the model's channels by name where it has names.
            rec = read_recordings([path], channel_names=names, **options)
            recording = rec.data[0]
            if names is not None:  # so that the spotter checks the names too
                recording = pd.DataFrame(recording, columns=list(map(str, names)))
            events = model.find_events(recording)
        except (ValueError, OSError, TypeError) as exc:
            parser.error(f"{path}: {exc}")
        events.insert(0, "file", str(path))
        tables.append(events[["file", "start", "end", "label", "score"]])
    table = pd.concat(tables, ignore_index=True)
    if args.out is None:
        table.to_csv(sys.stdout, index=False)
    else:
        write_atomic(args.out, lambda p: table.to_csv(p, index=False))
    return 0


def main(argv=None):
    """Run the command line.

    Parameters
    ----------
    argv : list of str, default=None
        Arguments without the program name; None reads ``sys.argv``.

    Returns
    -------
    code : int
        0 on success. Bad arguments and unreadable data exit with status 2
        and a usage message naming the problem.

    Examples
    --------
    >>> from skcopula.experiments.cli import main
    >>> main(["benchmark", "--list-methods"])  # doctest: +ELLIPSIS
    * EC           Empirical copula templates ...
    0
    """
    args = build_parser().parse_args(argv)
    command = {
        "benchmark": _benchmark,
        "fit": _fit,
        "predict": _predict,
        "spot": _spot,
    }
    return command[args.command](args, args.command_parser)
