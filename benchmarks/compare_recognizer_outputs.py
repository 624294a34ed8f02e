"""CopulaRecognizer's outputs on the panel, saved by one version, compared by another.

A refactoring must not change what the recogniser gives. This script fits
four recognisers on a stratified half of every development-panel set
(``benchmarks/_peer_data.py``; PenDigits and UWaveGestureLibrary
subsampled, an absent set skipped) and records, on the other half, the
feature table (the fitted pipeline's views), ``decision_function``,
``predict``, ``predict_proba`` and, for the open-set model,
``unknown_score``, with the fitted ``coef_`` and ``feature_names_out_``:

* ``default``: ``CopulaRecognizer()``;
* ``trees``: ``CopulaRecognizer(experts=EXPERTS)``;
* ``reject``: ``CopulaRecognizer(reject_rate=0.05)``;
* ``cutoff``: ``CopulaRecognizer(cutoff=0.5)`` (the low-pass filter).

``--save FILE.npz`` writes them; ``--compare FILE.npz`` computes them with
the package on the path and prints, for every set, the largest absolute
difference of every output (``0`` is bit for bit; predictions and names
print the number of entries that differ). Save with the old package on the
path, compare with the new one::

    git archive OLD src | tar -x -C /tmp/old
    PYTHONPATH=/tmp/old/src python benchmarks/compare_recognizer_outputs.py --save old.npz
    PYTHONPATH=src python benchmarks/compare_recognizer_outputs.py --compare old.npz
"""

import argparse
import warnings

import numpy as np
from _harness import PANEL, load, pin_threads
from sklearn.model_selection import StratifiedKFold

from skcopula._sequences import validate_motions
from skcopula.recognizer import EXPERTS, CopulaRecognizer

pin_threads()

#: Most motions kept of a set (a stratified subsample, seeded).
MAX_MOTIONS = {"pendigits": 1500, "uwave": 300}
#: The recognisers compared: name -> parameters.
MODELS = {
    "default": {},
    "trees": {"experts": EXPERTS},
    "reject": {"reject_rate": 0.05},
    "cutoff": {"cutoff": 0.5},
}
OUTPUTS = (
    "features",
    "decision_function",
    "predict",
    "predict_proba",
    "unknown_score",
    "coef_",
    "feature_names_out_",
)


def _subsample(X, y, n_max):
    if n_max is None or len(y) <= n_max:
        return X, y
    _, keep = next(
        StratifiedKFold(len(y) // n_max + 1, shuffle=True, random_state=0).split(X, y)
    )
    return [X[i] for i in keep], y[keep]


def outputs():
    """``{"set/model/output": array}`` of the package on the path."""
    out = {}
    present = {name: load(name) for name in PANEL}
    print("absent:", [name for name, data in present.items() if data is None])
    for name, data in present.items():
        if data is None:
            continue
        X, y = _subsample(
            data[0], np.asarray(data[1]).astype(str), MAX_MOTIONS.get(name)
        )
        train, test = next(StratifiedKFold(2, shuffle=True, random_state=0).split(X, y))
        X_train, y_train = [X[i] for i in train], y[train]
        X_test = [X[i] for i in test]
        for model_name, params in MODELS.items():
            model = CopulaRecognizer(**params).fit(X_train, y_train)
            motions = validate_motions(model, X_test, reset=False)
            key = f"{name}/{model_name}/"
            out[key + "features"] = model.pipeline_[:-1].transform(motions)
            out[key + "decision_function"] = model.decision_function(X_test)
            out[key + "predict"] = model.predict(X_test).astype(str)
            out[key + "predict_proba"] = model.predict_proba(X_test)
            if params.get("reject_rate") is not None:
                out[key + "unknown_score"] = model.unknown_score(X_test)
            out[key + "coef_"] = model.coef_
            out[key + "feature_names_out_"] = model.feature_names_out_.astype(str)
        print(f"{name}: {len(train)} train / {len(test)} test motions", flush=True)
    return out


def _difference(old, new):
    if old.shape != new.shape:
        return f"shape {old.shape} != {new.shape}"
    if old.dtype.kind in "US":
        return f"{int(np.sum(old != new))} differ"
    both_inf = np.isinf(old) & (old == new)
    diff = np.where(both_inf, 0.0, np.abs(old - new))
    return f"{np.nanmax(diff, initial=0.0):.3g}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--save", metavar="FILE.npz")
    action.add_argument("--compare", metavar="FILE.npz")
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")
    new = outputs()
    if args.save:
        np.savez_compressed(args.save, **new)
        print(f"saved {len(new)} arrays to {args.save}")
        return
    old = dict(np.load(args.compare))
    missing = sorted(set(old) ^ set(new))
    if missing:
        print("only in one of the two:", ", ".join(missing))
    print("largest absolute difference, old vs new (0: bit for bit)")
    print(f"{'set/model':<22}" + "".join(f" {o[:12]:>12}" for o in OUTPUTS))
    identical = True
    for prefix in sorted({k.rsplit("/", 1)[0] for k in old}):
        row = f"{prefix:<22}"
        for output in OUTPUTS:
            key = f"{prefix}/{output}"
            if key not in old or key not in new:
                row += f" {'-':>12}"
                continue
            same = np.array_equal(
                old[key], new[key], equal_nan=old[key].dtype.kind == "f"
            )
            identical &= same
            row += f" {'0' if same else _difference(old[key], new[key]):>12}"
        print(row)
    print("bit for bit: " + ("yes" if identical and not missing else "NO"))


if __name__ == "__main__":
    main()
