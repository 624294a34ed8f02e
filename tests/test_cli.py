"""Tests of the ``skcopula benchmark`` command line."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from skcopula.experiments.cli import main, parse_n_points

#: A tiny built-in configuration: subject 0, 3 trials per grasp, 3 parts.
TINY = ["benchmark", "--n-repeats", "3", "--n-splits", "3", "--n-jobs", "1"]


@pytest.mark.slow
def test_cli_benchmark_end_to_end(tmp_path, capsys):
    """A tiny run exits 0, prints the table and writes results and figures."""
    out = tmp_path / "out"
    argv = [*TINY, "--methods", "EC,HMM", "--n-points", "4,8", "--out", str(out)]
    assert main([*argv, "--quiet"]) == 0
    captured = capsys.readouterr()
    assert "| method | best k |" in captured.out
    assert "| EC |" in captured.out and "| HMM |" in captured.out
    assert "subject 0: 39 motions, 13 classes" in captured.out
    assert captured.err == ""  # --quiet: no progress bar, no messages
    results = pd.read_csv(out / "results.csv")
    assert list(results.columns[:7]) == [
        "method",
        "k",
        "repeat",
        "fold",
        "rate",
        "fit_s",
        "predict_s",
    ]
    assert len(results) == 2 * 2 * 3
    records = json.loads((out / "results.json").read_text())["results"]
    assert pd.DataFrame(records)[["method", "k", "fold"]].equals(
        results[["method", "k", "fold"]]
    )
    assert (out / "table.md").read_text().strip() in captured.out
    if pytest.importorskip("matplotlib"):
        for name in ("rates", "fit_times", "templates", "confusion"):
            assert (out / f"{name}.png").stat().st_size > 1000


def test_cli_benchmark_progress_on_stderr(capsys):
    """Without --quiet a progress bar goes to stderr, never to stdout."""
    assert main([*TINY, "--methods", "EC", "--n-points", "5"]) == 0
    captured = capsys.readouterr()
    assert "EC k=5" in captured.err
    assert "EC k=5" not in captured.out


def test_cli_benchmark_loso(capsys):
    """loso runs one fold per subject of the built-in data."""
    argv = ["benchmark", "--n-repeats", "2", "--protocol", "loso", "--n-jobs", "1"]
    assert main([*argv, "--methods", "EC", "--n-points", "5", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "all subjects: 104 motions" in out and "4 folds" in out


def test_cli_benchmark_subject_all_pools(capsys):
    """--subject all pools the motions of every subject."""
    argv = [*TINY, "--subject", "all", "--methods", "EC", "--n-points", "5"]
    assert main([*argv, "--quiet"]) == 0
    assert "all subjects pooled: 156 motions" in capsys.readouterr().out


def test_cli_benchmark_reads_trial_folder(tmp_path, capsys):
    """A folder of per-trial text files is read, dropping leading columns."""
    rng = np.random.default_rng(0)
    for label, sign in (("open", 1.0), ("close", -1.0)):
        (tmp_path / label).mkdir()
        for i in range(3):
            base = rng.normal(size=(40, 2)).cumsum(axis=0)
            x = np.column_stack([base[:, 0], sign * base[:, 0], base[:, 1]])
            lead = np.column_stack([np.arange(40), np.arange(40) / 100])
            np.savetxt(
                tmp_path / label / f"{i}.txt", np.hstack([lead, x]), delimiter=","
            )
    argv = ["benchmark", "--dataset", str(tmp_path), "--drop-columns", "2"]
    argv += ["--n-splits", "3", "--methods", "EC", "--n-points", "10", "--quiet"]
    argv += ["--n-jobs", "1"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "6 motions, 2 classes" in out
    assert "| EC | 10 | 100.0 ± 0.0 |" in out


def _write_ts(path, cases):
    lines = [
        "@problemName toy",
        "@timeStamps false",
        "@univariate false",
        "@dimensions 2",
        "@equalLength true",
        "@seriesLength 30",
        "@classLabel true a b",
        "@data",
    ]
    for x, label in cases:
        channels = ":".join(",".join(f"{v:.5f}" for v in x[:, j]) for j in range(2))
        lines.append(f"{channels}:{label}")
    path.write_text("\n".join(lines) + "\n")


def test_cli_benchmark_pools_ts_folder(tmp_path, capsys):
    """A folder of .ts files (train and test) is read and pooled."""
    rng = np.random.default_rng(1)

    def case(label):
        t = rng.normal(size=30).cumsum()
        return np.column_stack([t, t if label == "a" else -t]), label

    _write_ts(tmp_path / "toy_TRAIN.ts", [case(c) for c in "aabb"])
    _write_ts(tmp_path / "toy_TEST.ts", [case(c) for c in "ab"])
    argv = ["benchmark", "--dataset", str(tmp_path), "--n-splits", "3", "--n-jobs", "1"]
    assert main([*argv, "--methods", "EC", "--n-points", "10", "--quiet"]) == 0
    assert "6 motions, 2 classes" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--methods", "EC,NOPE"], "Unknown method 'NOPE'"),
        (["--dataset", "no_such_dataset"], "unknown dataset"),
        (["--n-points", "2:x"], "invalid n-points"),
        (["--n-points", "1,5"], "must be >= 2"),
        (["--protocol", "half"], "invalid choice"),
        (["--subject", "99"], "no such subject"),
        (["--repeats", "0"], "expected an int >= 1"),
        (["--n-jobs", "0"], "non-zero int"),
        (["--protocol", "loso", "--subject", "0"], "drop --subject"),
        (["--n-splits", "4", "--n-repeats", "3"], "has only 3 motions"),
        (["--scheduler", "tcp://127.0.0.1:1"], "only used with --backend dask"),
    ],
)
def test_cli_bad_arguments_are_usage_errors(args, message, capsys):
    """Bad arguments exit with status 2 and a usage message, no traceback."""
    with pytest.raises(SystemExit) as exc:
        main(["benchmark", *args])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "usage: skcopula benchmark" in err and message in err
    assert "Traceback" not in err


def test_cli_dask_missing_is_usage_error(monkeypatch, capsys):
    """--backend dask without dask installed is a usage error naming the extra."""
    monkeypatch.setitem(sys.modules, "dask.distributed", None)
    with pytest.raises(SystemExit) as exc:
        main(["benchmark", "--backend", "dask"])
    assert exc.value.code == 2
    assert "skcopula[distributed]" in capsys.readouterr().err


@pytest.mark.slow
def test_cli_module_entry_point_usage_error():
    """``python -m skcopula`` exits 2 without a traceback on a bad method."""
    proc = subprocess.run(
        [sys.executable, "-m", "skcopula", "benchmark", "--methods", "NOPE"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    assert "Unknown method" in proc.stderr and "Traceback" not in proc.stderr


def test_cli_list_methods(capsys):
    """--list-methods prints every registered method, the default rows starred."""
    assert main(["benchmark", "--list-methods"]) == 0
    lines = capsys.readouterr().out.splitlines()
    starred = [line.split()[1] for line in lines if line.startswith("*")]
    assert starred == ["EC", "TC", "GMM", "HMM", "CopulaRecognizer"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("5,10,15", [5, 10, 15]),
        ("2:30:7", [2, 9, 16, 23, 30]),
        ("2:10:4", [2, 6, 10]),
        ("3:5", [3, 4, 5]),
        ("10, 5:7, 5", [5, 6, 7, 10]),
    ],
)
def test_parse_n_points_lists_and_ranges(text, expected):
    """Lists and inclusive ranges give the sorted, unique k values."""
    assert parse_n_points(text) == expected


@pytest.mark.parametrize("text", ["", "a", "5,,6", "2:1", "2:10:0", "1:3", "2:4:1:1"])
def test_parse_n_points_rejects_bad_syntax(text):
    """Anything but ints >= 2 in lists or ranges is refused."""
    with pytest.raises(ValueError, match="invalid n-points"):
        parse_n_points(text)


def test_cli_benchmark_dask_backend(capsys):
    """--backend dask without a scheduler runs on an in-process cluster, same table."""
    pytest.importorskip("dask.distributed")
    argv = [*TINY, "--methods", "EC", "--n-points", "5", "--quiet"]
    assert main(argv) == 0
    expected = capsys.readouterr().out
    assert main([*argv, "--backend", "dask", "--n-jobs", "-1"]) == 0
    got = capsys.readouterr().out

    def rates(text):  # method, best k and both rates; not the times
        row = next(line for line in text.splitlines() if line.startswith("| EC"))
        return row.split("|")[1:5]

    assert rates(got) == rates(expected)


def _write_trials(root, *, n=3, header=None, lead=0, subjects=None):
    """Write ``root/[<subject>/]<class>/<i>.csv``: two classes, 3 channels."""
    rng = np.random.default_rng(0)
    for subject in subjects or [None]:
        for label, sign in (("open", 1.0), ("close", -1.0)):
            folder = root / label if subject is None else root / subject / label
            folder.mkdir(parents=True)
            for i in range(n):
                base = rng.normal(size=(40, 2)).cumsum(axis=0)
                x = np.column_stack([base[:, 0], sign * base[:, 0], base[:, 1]])
                if lead:
                    x = np.column_stack([np.arange(40) / 100, x])
                text = "" if header is None else header + "\n"
                text += "\n".join(",".join(f"{v:.6f}" for v in row) for row in x)
                (folder / f"{i}.csv").write_text(text + "\n")
    return root


def test_cli_version(capsys):
    """--version prints the package version and exits 0."""
    from skcopula import __version__

    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip() == f"skcopula {__version__}"


def test_cli_protocol_has_help(capsys):
    """benchmark --help explains every protocol."""
    with pytest.raises(SystemExit):
        main(["benchmark", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "tenth: the paper's protocol" in out
    assert "pooled: tenth on the motions of all subjects" in out
    assert "loso: leave one subject out" in out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--n-splits", "1"], "expected an int >= 2 (one part trains"),
        (["--confusion-method", "NOPE"], "Unknown method 'NOPE'"),
        (["--methods", "EC", "--confusion-method", "TC"], "is not in --methods"),
        (["--protocol", "pooled", "--subject", "0"], "drop --subject"),
        (["--header", "first"], "expected infer, none or a row number"),
        (["--format", "jpg"], "invalid choice"),
    ],
)
def test_cli_more_bad_arguments_are_usage_errors(args, message, capsys):
    """The newer options fail as usage errors (exit 2), never with a traceback."""
    with pytest.raises(SystemExit) as exc:
        main(["benchmark", *args])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_cli_ts_with_missing_values_is_usage_error(tmp_path, capsys):
    """A .ts dataset with '?' gives one clear message naming the file, exit 2."""
    rng = np.random.default_rng(1)
    cases = [(rng.normal(size=(30, 2)), c) for c in "aabb"]
    _write_ts(tmp_path / "toy_TRAIN.ts", cases)
    text = (tmp_path / "toy_TRAIN.ts").read_text().splitlines()
    text[-1] = "?," + text[-1].split(",", 1)[1]
    (tmp_path / "toy_TRAIN.ts").write_text("\n".join(text) + "\n")
    with pytest.raises(SystemExit) as exc:
        main(["benchmark", "--dataset", str(tmp_path / "toy_TRAIN.ts")])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "toy_TRAIN.ts" in err and "missing value" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("kind", ["file", "under_file"])
def test_cli_out_unusable_fails_before_running(tmp_path, kind, capsys, monkeypatch):
    """An --out that is a file or cannot be created exits 2 before any work."""
    import skcopula.experiments.cli as cli

    (tmp_path / "f").write_text("x")
    out = tmp_path / "f" if kind == "file" else tmp_path / "f" / "sub"
    monkeypatch.setattr(cli, "run_benchmark", None)  # any call would fail
    with pytest.raises(SystemExit) as exc:
        main([*TINY, "--out", str(out)])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert f"--out {out}" in err and "Traceback" not in err


@pytest.mark.slow
def test_cli_out_never_overwrites_earlier_run(tmp_path, capsys):
    """A second run into the same --out goes to a new sub-folder; --force writes in place."""
    out = tmp_path / "out"
    argv = [*TINY, "--methods", "EC", "--n-points", "5", "--quiet", "--out", str(out)]
    assert main(argv) == 0
    first = (out / "results.csv").read_bytes()
    assert main(argv) == 0
    subs = [p for p in out.iterdir() if p.is_dir()]
    assert len(subs) == 1 and (subs[0] / "results.csv").exists()
    assert (out / "results.csv").read_bytes() == first
    (out / "table.md").write_text("old")
    assert main([*argv, "--force"]) == 0
    assert (out / "table.md").read_text() != "old"
    capsys.readouterr()


@pytest.mark.slow
def test_cli_out_interrupted_write_leaves_old_files(tmp_path, monkeypatch, capsys):
    """Ctrl-C while writing the figures leaves the earlier files whole, no temp files."""
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    out = tmp_path / "out"
    argv = [*TINY, "--methods", "EC", "--n-points", "5", "--quiet", "--out", str(out)]
    assert main(argv) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    calls = []

    def interrupted(self, fname, **kwargs):
        calls.append(fname)
        if len(calls) == 2:
            Path(fname).write_bytes(b"\x89PNG truncated")
            raise KeyboardInterrupt
        return original(self, fname, **kwargs)

    original = Figure.savefig
    monkeypatch.setattr(Figure, "savefig", interrupted)
    with pytest.raises(KeyboardInterrupt):
        main([*argv, "--force", "--seed", "1"])
    after = {p.name: p.read_bytes() for p in out.iterdir()}
    assert after == before
    capsys.readouterr()


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["png", "pdf", "svg"])
def test_cli_figures_format_and_dpi(tmp_path, fmt, capsys):
    """--format picks the figure format; PNGs are 200 dpi, 8.5 cm wide."""
    pytest.importorskip("matplotlib")
    out = tmp_path / "out"
    argv = [*TINY, "--methods", "EC,TC", "--n-points", "4,8", "--quiet"]
    assert main([*argv, "--out", str(out), "--format", fmt]) == 0
    for name in ("rates", "fit_times", "templates", "confusion"):
        assert (out / f"{name}.{fmt}").stat().st_size > 1000
    if fmt == "png":
        from PIL import Image

        image = Image.open(out / "rates.png")
        assert round(image.info["dpi"][0]) == 200
        assert image.size[0] == round(8.5 / 2.54 * 200)
    capsys.readouterr()


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (None, "holds no"),
        (b"1,2\n3,4\n", "2.csv"),
        (b"\x00\xff\x89PNG\x00\x01", "2.csv"),
    ],
    ids=["empty", "mixed-columns", "binary"],
)
def test_cli_bad_folder_names_the_file(tmp_path, extra, message, capsys):
    """An empty folder, mixed column counts or a binary file: one clear error, exit 2."""
    root = tmp_path / "data"
    root.mkdir()
    if extra is not None:
        (root / "a").mkdir()
        (root / "a" / "1.csv").write_text("1,2,3\n4,5,6\n")
        (root / "a" / "2.csv").write_bytes(extra)
    with pytest.raises(SystemExit) as exc:
        main(["benchmark", "--dataset", str(root)])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def _run(*args):
    """Run ``python -m skcopula`` in a fresh process."""
    return subprocess.run(
        [sys.executable, "-m", "skcopula", *args],
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_cli_benchmark_loso_on_subject_class_folder(tmp_path, capsys):
    """loso runs on root/<subject>/<class>/*.csv with a header and a time column."""
    root = _write_trials(
        tmp_path / "rec", header="time,a,b,c", lead=1, subjects=["s1", "s2", "s3"]
    )
    argv = ["benchmark", "--dataset", str(root), "--protocol", "loso"]
    argv += ["--time-column", "time", "--methods", "EC,TC", "--n-points", "10"]
    assert main([*argv, "--n-jobs", "1"]) == 0
    captured = capsys.readouterr()
    assert "all subjects: 18 motions, 2 classes" in captured.out
    assert "Protocol loso (leave one subject out), 3 folds" in captured.out
    assert "| EC | 10 | 100.0 ± 0.0 |" in captured.out
    assert "as subject/class (detected)" in captured.err


@pytest.mark.slow
def test_cli_fit_predict_round_trip_fresh_process(tmp_path):
    """fit then predict in fresh processes give the in-process model's labels."""
    from skcopula.datasets import load_dataset, read_recordings
    from skcopula.experiments.cli import DEFAULT_FIT_METHOD
    from skcopula.experiments.registry import make_method

    root = _write_trials(
        tmp_path / "rec", header="time,a,b,c", lead=1, subjects=["s1", "s2"]
    )
    model = tmp_path / "model.skops"
    proc = _run("fit", "--dataset", str(root), "--model", str(model),
                "--time-column", "time", "--n-points", "10")  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert f"fitted {DEFAULT_FIT_METHOD} (k=10) on 12 motions of 2 classes" in (
        proc.stdout
    )
    csv = tmp_path / "pred.csv"
    proc = _run("predict", "--model", str(model), str(root), "--out", str(csv))
    assert proc.returncode == 0, proc.stderr
    got = pd.read_csv(csv)
    assert list(got.columns) == ["file", "label", "score", "rejected"]
    train = load_dataset(root, time_column="time")
    est = make_method(DEFAULT_FIT_METHOD, n_points=10, random_state=0)
    est.fit(train.data, train.target)
    rec = read_recordings([root], time_column="time")
    assert got.file.tolist() == rec.filenames
    assert got.label.tolist() == est.predict(rec.data).tolist()
    assert_allclose(got.score, est.decision_function(rec.data).max(axis=1) if
                    len(est.classes_) > 2 else np.abs(est.decision_function(rec.data)),
                    rtol=1e-6)  # fmt: skip
    assert not got.rejected.any()


def test_cli_fit_refuses_existing_model(tmp_path, capsys):
    """fit does not replace an existing model file without --force."""
    model = tmp_path / "m.skops"
    model.write_text("keep")
    with pytest.raises(SystemExit) as exc:
        main(["fit", "--dataset", "grasp", "--model", str(model)])
    assert exc.value.code == 2
    assert "pass --force" in capsys.readouterr().err
    assert model.read_text() == "keep"


def test_cli_predict_bad_model_is_usage_error(tmp_path, capsys):
    """predict with a file that is not a model exits 2 naming it."""
    model = tmp_path / "m.skops"
    model.write_text("not a zip")
    with pytest.raises(SystemExit) as exc:
        main(["predict", "--model", str(model), str(tmp_path)])
    assert exc.value.code == 2
    assert "not a model file" in capsys.readouterr().err


def test_cli_failed_run_leaves_no_empty_out_folder(tmp_path, capsys):
    """A run that fails after --out was created removes the empty folder."""
    out = tmp_path / "out"
    with pytest.raises(SystemExit):
        main(["benchmark", "--dataset", str(tmp_path / "nope"), "--out", str(out)])
    assert not out.exists()
    assert "unknown dataset" in capsys.readouterr().err


def test_cli_spot_writes_events_and_refuses_overwrite(tmp_path, capsys):
    """``skcopula spot`` writes one row per event of every recording; no overwrite."""
    from skcopula import CopulaRecognizer, MotionSpotter
    from skcopula.persistence import save_model

    rng = np.random.default_rng(0)

    def motion(k):
        n = int(rng.integers(50, 70))
        t = np.linspace(0, 1, n)[:, None]
        return np.sin(2 * np.pi * (k + 1) * t + [0.0, 1.0, 2.0]) + 0.05 * rng.normal(
            size=(n, 3)
        )

    X = [motion(k) for k in range(3) for _ in range(8)]
    y = np.repeat(np.array(["a", "b", "c"]), 8)
    spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02)).fit(X, y)
    model = save_model(spotter, tmp_path / "spotter.skops")
    recording = np.vstack([motion(1), np.tile(X[0][-1], (60, 1)), motion(2)])
    path = tmp_path / "rec.csv"
    np.savetxt(path, recording, delimiter=",")
    out = tmp_path / "events.csv"
    assert main(["spot", "--model", str(model), str(path), "--out", str(out)]) == 0
    events = pd.read_csv(out)
    assert list(events.columns) == ["file", "start", "end", "label", "score"]
    expected = spotter.find_events(recording)
    assert events["start"].tolist() == expected["start"].tolist()
    assert events["label"].tolist() == expected["label"].tolist()
    with pytest.raises(SystemExit):
        main(["spot", "--model", str(model), str(path), "--out", str(out)])
    assert "exists; pass --force" in capsys.readouterr().err


def test_cli_spot_matches_named_channels_and_guards_its_inputs(tmp_path, capsys):
    """``spot`` matches a header to the spotter's names; never overwrites its inputs."""
    from skcopula import CopulaRecognizer, MotionSpotter
    from skcopula.persistence import save_model

    rng = np.random.default_rng(1)
    names = ["x", "y", "z"]

    def motion(k):
        n = int(rng.integers(50, 70))
        t = np.linspace(0, 1, n)[:, None]
        wave = np.sin(2 * np.pi * (k + 1) * t + [0.0, 1.0, 2.0])
        return wave + 0.05 * rng.normal(size=(n, 3))

    X = [pd.DataFrame(motion(k), columns=names) for k in range(3) for _ in range(8)]
    y = np.repeat(np.array(["a", "b", "c"]), 8)
    spotter = MotionSpotter(CopulaRecognizer(reject_rate=0.02)).fit(X, y)
    model = save_model(spotter, tmp_path / "spotter.skops")
    recording = pd.DataFrame(
        np.vstack([motion(1), np.tile(X[0].to_numpy()[-1], (60, 1)), motion(2)]),
        columns=names,
    )
    expected = spotter.find_events(recording)
    shuffled = tmp_path / "shuffled.csv"
    recording[["z", "x", "y"]].to_csv(shuffled, index=False)
    out = tmp_path / "events.csv"
    args = ["spot", "--model", str(model), str(shuffled), "--header", "infer"]
    assert main([*args, "--out", str(out)]) == 0
    found = pd.read_csv(out)
    assert found["start"].tolist() == expected["start"].tolist()
    assert found["label"].tolist() == expected["label"].tolist()
    renamed = tmp_path / "renamed.csv"
    recording.rename(columns={"z": "w"}).to_csv(renamed, index=False)
    with pytest.raises(SystemExit):
        main(["spot", "--model", str(model), str(renamed), "--header", "infer"])
    assert "renamed.csv" in capsys.readouterr().err
    for target in (model, shuffled):
        with pytest.raises(SystemExit):
            main([*args, "--out", str(target), "--force"])
        assert "never overwritten" in capsys.readouterr().err


def test_cli_spot_refuses_a_model_that_is_no_spotter(tmp_path, capsys):
    """A saved classifier is not a spotter: a usage error naming its type."""
    from skcopula import CopulaTemplateClassifier
    from skcopula.persistence import save_model

    rng = np.random.default_rng(0)
    clf = CopulaTemplateClassifier().fit(rng.normal(size=(4, 20, 2)), [0, 0, 1, 1])
    model = save_model(clf, tmp_path / "clf.skops")
    path = tmp_path / "rec.csv"
    np.savetxt(path, rng.normal(size=(50, 2)), delimiter=",")
    with pytest.raises(SystemExit):
        main(["spot", "--model", str(model), str(path)])
    assert "not a MotionSpotter" in capsys.readouterr().err
