"""Tests of the ``skcopula benchmark`` command line."""

import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from skcopula.experiments.cli import main, parse_n_points

#: A tiny built-in configuration: subject 0, 3 trials per grasp, 3 parts.
TINY = ["benchmark", "--n-repeats", "3", "--n-splits", "3", "--n-jobs", "1"]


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
    """--list-methods prints every registered method, paper ones starred."""
    assert main(["benchmark", "--list-methods"]) == 0
    lines = capsys.readouterr().out.splitlines()
    starred = [line.split()[1] for line in lines if line.startswith("*")]
    assert starred == ["EC", "TC", "GMM", "HMM"]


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
