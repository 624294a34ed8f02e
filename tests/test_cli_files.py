"""The command line never misreads a recording nor overwrites a file."""

import os
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import skcopula.datasets
from skcopula import CopulaRecognizer
from skcopula.experiments import cli
from skcopula.experiments.cli import main
from skcopula.persistence import load_model

CHANNELS = ["a", "b", "c", "d"]


def _motion(rng, label):
    """Four channels whose dependence pattern tells the class."""
    base = rng.normal(size=(60, 2)).cumsum(axis=0)
    noise = 0.3 * rng.normal(size=(60, 4))
    if label == "open":
        x = np.column_stack([base[:, 0], base[:, 0], base[:, 1], -base[:, 1]])
    else:
        x = np.column_stack([base[:, 0], base[:, 1], -base[:, 0], base[:, 1]])
    return x + noise


def _write(path, x, names):
    path.parent.mkdir(parents=True, exist_ok=True)
    text = ",".join(names) + "\n"
    text += "\n".join(",".join(f"{v:.6f}" for v in row) for row in x)
    path.write_text(text + "\n")


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A model fitted by ``skcopula fit`` on a folder with a header."""
    tmp = tmp_path_factory.mktemp("cli")
    rng = np.random.default_rng(0)
    for label in ("open", "close"):
        for i in range(6):
            _write(tmp / "train" / label / f"{i}.csv", _motion(rng, label), CHANNELS)
    recordings = {}
    for i in range(8):
        label = ("open", "close")[i % 2]
        recordings[f"{i}.csv"] = _motion(rng, label)
        _write(tmp / "new" / f"{i}.csv", recordings[f"{i}.csv"], CHANNELS)
    model = tmp / "model.skops"
    assert main(["fit", "--dataset", str(tmp / "train"), "--model", str(model)]) == 0
    return tmp, model, recordings


def _predict(capsys, model, *paths, out=None, force=False):
    argv = ["predict", "--model", str(model), *map(str, paths)]
    if out is not None:
        argv += ["--out", str(out)]
    if force:
        argv.append("--force")
    capsys.readouterr()
    assert main(argv) == 0
    if out is None:
        return pd.read_csv(__import__("io").StringIO(capsys.readouterr().out))
    return pd.read_csv(out)


def _usage_error(capsys, argv):
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    return capsys.readouterr().err


# -- point 1: the model keeps its channel names --------------------------------


def test_cli_model_keeps_channel_names(trained):
    _, model, _ = trained
    assert list(load_model(model).feature_names_in_) == CHANNELS


def test_cli_predict_shuffled_columns_gives_the_same_labels(trained, tmp_path, capsys):
    """Every file's columns in another order: the same labels, none rejected."""
    tmp, model, recordings = trained
    expected = _predict(capsys, model, tmp / "new")
    assert sorted(set(expected.label)) == ["close", "open"]
    rng = np.random.default_rng(1)
    for name, x in recordings.items():
        order = rng.permutation(4)
        while (order == np.arange(4)).all():
            order = rng.permutation(4)
        _write(tmp_path / name, x[:, order], [CHANNELS[j] for j in order])
    got = _predict(capsys, model, tmp_path)
    assert got.label.tolist() == expected.label.tolist()
    assert not got.rejected.any()


def test_cli_predict_one_odd_file_does_not_mislabel_the_others(
    trained, tmp_path, capsys
):
    """The first file alone in another order leaves the others' labels alone."""
    tmp, model, recordings = trained
    expected = _predict(capsys, model, tmp / "new")
    for name, x in recordings.items():
        if name == "0.csv":
            _write(tmp_path / name, x[:, ::-1], CHANNELS[::-1])
        else:
            _write(tmp_path / name, x, CHANNELS)
    assert _predict(capsys, model, tmp_path).label.tolist() == expected.label.tolist()


@pytest.mark.parametrize(
    "names, message",
    [
        (["a", "b", "c"], r"2.csv: the header \['a', 'b', 'c'\] lacks the channel"
         r"\(s\) \['d'\]"),
        (["a", "b", "c", "d", "e"], r"2.csv: .* has the channel\(s\) \['e'\]"),
        (["sensor0", "sensor1", "sensor2", "sensor3"], r"2.csv: .*lacks the "
         r"channel\(s\) \['a', 'b', 'c', 'd'\]"),
    ],
)  # fmt: skip
def test_cli_predict_refuses_missing_extra_or_renamed_channels(
    trained, tmp_path, capsys, names, message
):
    tmp, model, recordings = trained
    for name, x in recordings.items():
        _write(tmp_path / name, x, CHANNELS)
    x = recordings["2.csv"]
    x = np.column_stack([x, x[:, :1]])[:, : len(names)]
    _write(tmp_path / "2.csv", x, names)
    err = _usage_error(capsys, ["predict", "--model", str(model), str(tmp_path)])
    assert __import__("re").search(message, err), err


def test_cli_predict_nameless_model_reads_by_position(tmp_path, capsys):
    """No header in training nor at predict: channels matched by position."""
    rng = np.random.default_rng(0)
    for label in ("open", "close"):
        for i in range(4):
            x = _motion(rng, label)
            path = tmp_path / "train" / label / f"{i}.csv"
            path.parent.mkdir(parents=True, exist_ok=True)
            np.savetxt(path, x, delimiter=",", fmt="%.6f")
    model = tmp_path / "m.skops"
    assert (
        main(["fit", "--dataset", str(tmp_path / "train"), "--model", str(model)]) == 0
    )
    assert not hasattr(load_model(model), "feature_names_in_")
    got = _predict(capsys, model, tmp_path / "train")
    assert len(got) == 8


# -- point 2: fit trains the recommended model as it is --------------------------


def test_cli_fit_default_is_the_class_default(trained):
    _, model, _ = trained
    fitted = load_model(model)
    assert isinstance(fitted, CopulaRecognizer)
    assert fitted.get_params() == CopulaRecognizer().get_params()
    assert fitted.n_points == CopulaRecognizer().n_points == 64


# -- point 8: --out and --model are checked before any work -------------------


@pytest.fixture
def no_work(monkeypatch):
    """Fail the test if the data are read."""

    def refuse(*args, **kwargs):
        raise AssertionError("data were read before the destination was checked")

    monkeypatch.setattr(skcopula.datasets, "read_recordings", refuse)
    monkeypatch.setattr(skcopula.datasets, "load_dataset", refuse)


def test_cli_predict_out_refuses_existing_file_without_force(trained, tmp_path, capsys):
    tmp, model, _ = trained
    out = tmp_path / "labels.csv"
    out.write_text("keep")
    err = _usage_error(
        capsys, ["predict", "--model", str(model), str(tmp / "new"), "--out", str(out)]
    )
    assert "exists; pass --force" in err and out.read_text() == "keep"
    assert len(_predict(capsys, model, tmp / "new", out=out, force=True)) == 8


def test_cli_predict_out_never_the_model_nor_an_input(trained, tmp_path, capsys):
    tmp, model, recordings = trained
    copy = tmp_path / "m.skops"
    shutil.copy(model, copy)
    before = copy.read_bytes()
    for name, x in recordings.items():
        _write(tmp_path / "in" / name, x, CHANNELS)
    argv = ["predict", "--model", str(copy), str(tmp_path / "in")]
    err = _usage_error(capsys, [*argv, "--out", str(copy)])
    assert "is the model file" in err and copy.read_bytes() == before
    argv.append("--force")
    err = _usage_error(capsys, [*argv, "--out", str(copy)])
    assert "is the model file" in err and copy.read_bytes() == before
    one = tmp_path / "in" / "3.csv"
    text = one.read_text()
    err = _usage_error(capsys, [*argv, "--out", str(one)])
    assert "one of the recordings read" in err and one.read_text() == text
    err = _usage_error(
        capsys,
        ["predict", "--model", str(copy), str(one), "--out", str(one), "--force"],
    )
    assert "one of the recordings read" in err and one.read_text() == text


def test_cli_predict_out_folder_checked_before_work(trained, tmp_path, capsys, no_work):
    tmp, model, _ = trained
    argv = ["predict", "--model", str(model), str(tmp / "new"), "--out"]
    err = _usage_error(capsys, [*argv, str(tmp_path / "x\ud800.csv")])
    assert "cannot be encoded" in err
    err = _usage_error(capsys, [*argv, str(tmp_path / "nope" / "x.csv")])
    assert "does not exist" in err


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux's /proc")
def test_cli_predict_out_unwritable_folder_checked_before_work(
    trained, capsys, no_work
):
    """/proc takes no new file, even from root: refused before any work."""
    tmp, model, _ = trained
    argv = ["predict", "--model", str(model), str(tmp / "new"), "--out"]
    err = _usage_error(capsys, [*argv, "/proc/skcopula-labels.csv"])
    assert "cannot write to /proc" in err


def test_cli_fit_model_folder_refused_up_front(tmp_path, capsys, no_work):
    err = _usage_error(
        capsys, ["fit", "--dataset", "grasp", "--model", str(tmp_path), "--force"]
    )
    assert "is a folder" in err


# -- point 10: unique temporary files, cleaned up ------------------------------


def _overlap(monkeypatch, nested):
    """Run ``nested()`` when a write is about to rename its temporary file."""
    rename = os.replace
    calls = []

    def replace(src, dst):
        if not calls:
            calls.append(src)
            nested()
        rename(src, dst)

    monkeypatch.setattr(os, "replace", replace)


def test_overlapping_writes_use_distinct_temporary_files(tmp_path, monkeypatch):
    """A second write of the same file between another's write and rename."""
    _overlap(
        monkeypatch,
        lambda: cli._write_all({"x.csv": lambda p: Path(p).write_text("b")}, tmp_path),
    )
    cli._write_all({"x.csv": lambda p: Path(p).write_text("a")}, tmp_path)
    assert (tmp_path / "x.csv").read_text() == "a"  # the last rename wins
    assert os.listdir(tmp_path) == ["x.csv"]


def test_failed_write_leaves_old_file_and_no_temporary(tmp_path):
    (tmp_path / "x.csv").write_text("old")

    def fail(p):
        Path(p).write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        cli._write_all({"x.csv": fail}, tmp_path)
    assert os.listdir(tmp_path) == ["x.csv"]
    assert (tmp_path / "x.csv").read_text() == "old"


def test_save_model_overlapping_saves(tmp_path, monkeypatch):
    """Two saves of one path at once: a whole model, no leftover temporary."""
    from skcopula import persistence

    X = np.random.default_rng(0).normal(size=(4, 20, 3))
    model = CopulaRecognizer(n_points=10).fit(X, [0, 0, 1, 1])
    path = tmp_path / "m.skops"
    _overlap(monkeypatch, lambda: persistence.save_model(model, path))
    persistence.save_model(model, path)
    assert (load_model(path).predict(X) == model.predict(X)).all()
    assert os.listdir(tmp_path) == ["m.skops"]


# -- point 11: non-UTF-8 class folder names -------------------------------------


def test_cli_non_utf8_class_folder_predicts_to_out(tmp_path, capsys):
    rng = np.random.default_rng(0)
    name = os.fsdecode(b"caf\xe9")
    for label in (name, "open"):
        for i in range(4):
            _write(tmp_path / "train" / label / f"{i}.csv", _motion(rng, "open" if
                   label == "open" else "close"), CHANNELS)  # fmt: skip
    model = tmp_path / "m.skops"
    assert (
        main(["fit", "--dataset", str(tmp_path / "train"), "--model", str(model)]) == 0
    )
    out = tmp_path / "labels.csv"
    assert main(["predict", "--model", str(model), str(tmp_path / "train"),
                 "--out", str(out)]) == 0  # fmt: skip
    assert b"caf\xe9," in out.read_bytes()


# -- point 14: help texts ------------------------------------------------------


@pytest.mark.parametrize("command", ["fit", "predict"])
def test_cli_every_option_has_help(command):
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command").choices[command]
    for action in sub._actions:
        assert action.help, f"{command} {action.option_strings or action.dest}"
