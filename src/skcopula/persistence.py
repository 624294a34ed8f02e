"""Save a fitted model to a file and load it back, safely (skops).

:func:`save_model` writes scikit-learn's safe format, `skops
<https://skops.readthedocs.io>`_ (``skops.io``): a zip of JSON and arrays
that :func:`load_model` rebuilds without :mod:`pickle`. Loading trusts only
an explicit list of types: the classes of skcopula itself, the few
third-party classes its estimators hold (hmmlearn's HMM), and what skops
trusts by default (scikit-learn estimators, numpy and scipy containers). A
file that holds any other type is refused with a message naming it; it is
never built.

The file also keeps the options the training recordings were read with
(``reading_options``: header, time column, delimiter, ...), so that new
recordings are read the same way (``skcopula predict`` does this), and the
skcopula version that wrote it (every estimator also carries its version
and warns when another version loads it).

The version in a file is ``skcopula.__version__``: a release (``0.2.0``)
names the code of that release; the code between two releases is a
development version of the next one (``0.3.0.dev0``, PEP 440), so a file
written by unreleased code never carries the stamp of the release before
it. Loading a file whose version differs from the running one, in either
direction, warns :class:`~skcopula.exceptions.InconsistentVersionWarning`
from every skcopula estimator it holds (fitted members and the unfitted
estimators of their parameters alike), even when the model predicts as it
did; a file of the running version loads silently. The stamp names
a version, not a commit: two development checkouts of the same
``X.Y.Z.devN`` are not told apart, so a file saved by a development
version is for that checkout (re-fit, or keep the code that saved it).

The files (and pickles) 0.2.0 wrote load and predict as they did then,
with that warning: the classes that have moved since are still importable
where 0.2.0 saved them (and trusted there), and a 0.2.0 pipeline of
:class:`~skcopula.CopulaMatrices` with one block before a
:class:`~skcopula.NearestTemplate` still predicts, though the matrices now
come out as ``(n, d, d)`` instead of ``(n, 1, d, d)`` (the template takes
either form).

Alternative: ``joblib.dump(model, "model.joblib")`` and ``joblib.load``
work for every estimator of the package and are faster for large models,
but a joblib file is a pickle: loading one runs whatever code it holds, so
load only files you made yourself or whose source you trust.
"""

import importlib
import inspect
import pkgutil
from functools import cache
from pathlib import Path

from ._atomic import write_atomic
from .datasets import READING_OPTIONS

__all__ = ["load_model", "save_model", "trusted_types"]

#: Classes outside skcopula that its fitted estimators hold.
_THIRD_PARTY = (
    "collections.deque",
    "hmmlearn.base.ConvergenceMonitor",
    "hmmlearn.hmm.GaussianHMM",
    "sklearn.tree._tree.Tree",  # the trees of CopulaRecognizer's "trees" expert
)

#: The paths at which 0.2.0 defined classes that have moved since; the old
#: modules re-export them, so the files 0.2.0 saved name types that still load.
_MOVED = (
    "skcopula.nearest.DistanceFusion",
    "skcopula.recognizer.CopulaRecognizer",
    "skcopula.recognizer._CopulaViews",
    "skcopula.recognizer._PooledVote",
)

_FORMAT = "skcopula-model"


def _skops():
    try:
        import skops.io
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise ImportError(
            "Saving and loading models needs skops: pip install 'skops>=0.10'."
        ) from exc
    return skops.io


def _version():
    from ._version import __version__

    return __version__


def _is_estimator(model):
    # A classifier of motions predicts; a MotionSpotter finds events instead.
    return all(hasattr(model, name) for name in ("fit", "get_params")) and any(
        hasattr(model, name) for name in ("predict", "find_events")
    )


def _refused(found):
    """The type names among ``found`` that :func:`load_model` refuses."""
    return sorted(set(found) - set(trusted_types()))


@cache
def trusted_types():
    """The types :func:`load_model` accepts beyond skops' defaults.

    Every class defined in a module of skcopula (and, for a class that has
    moved since 0.2.0, the path at which 0.2.0 saved it), and the
    third-party classes its estimators hold (hmmlearn's ``GaussianHMM`` and
    its convergence monitor, scikit-learn's tree structure of
    ``CopulaRecognizer``'s trees expert).

    Returns
    -------
    names : tuple of str
        Fully qualified type names, sorted.

    Examples
    --------
    >>> from skcopula.persistence import trusted_types
    >>> "skcopula.classification.CopulaTemplateClassifier" in trusted_types()
    True
    """
    import skcopula

    names = set(_THIRD_PARTY) | set(_MOVED)
    for info in pkgutil.walk_packages(skcopula.__path__, "skcopula."):
        try:
            module = importlib.import_module(info.name)
        except ImportError:  # a module of an optional dependency
            continue
        for _, obj in inspect.getmembers(module, inspect.isclass):
            if obj.__module__ == module.__name__:
                names.add(f"{obj.__module__}.{obj.__qualname__}")
    return tuple(sorted(names))


def save_model(model, path, *, reading_options=None):
    """Save a fitted model (and how its data were read) with skops.

    Parameters
    ----------
    model : estimator
        Any fitted estimator or pipeline of the package (or of
        scikit-learn).
    path : str or Path
        The file to write; ``.skops`` is the usual suffix. Written to a
        temporary name first and renamed, so an interrupted save never
        leaves a truncated file.
    reading_options : dict, default=None
        The keyword arguments of :func:`~skcopula.datasets.load_dataset`
        the training recordings were read with (``header``,
        ``time_column``, ...): plain values (str, int, float, bool, None).

    Returns
    -------
    path : Path
        The file written.

    Raises
    ------
    TypeError
        If ``model`` is not an estimator, or a reading option is not a
        plain value.
    ValueError
        If a reading option is not one of
        :func:`~skcopula.datasets.load_dataset`'s, or the model holds a type
        that :func:`load_model` does not trust (a fitted ``GridSearchCV``
        holds its splitter and scorer: save its ``best_estimator_``). What
        ``save_model`` writes, ``load_model`` loads.

    See Also
    --------
    load_model : Load it back.

    Examples
    --------
    >>> import tempfile
    >>> import numpy as np
    >>> from skcopula import CopulaTemplateClassifier
    >>> from skcopula.persistence import load_model, save_model
    >>> rng = np.random.default_rng(0)
    >>> X, y = rng.normal(size=(6, 20, 3)), [0, 0, 0, 1, 1, 1]
    >>> clf = CopulaTemplateClassifier().fit(X, y)
    >>> path = save_model(clf, tempfile.mkdtemp() + "/model.skops")
    >>> bool((load_model(path).predict(X) == clf.predict(X)).all())
    True
    """
    from ._version import __version__

    if not _is_estimator(model):
        raise TypeError(
            f"save_model saves a fitted estimator (with fit, get_params and "
            f"predict or find_events); got a {type(model).__name__}."
        )
    options = {} if reading_options is None else dict(reading_options)
    for key, value in options.items():
        if not isinstance(value, str | int | float | bool | type(None)):
            raise TypeError(
                f"reading_options[{key!r}] must be a str, int, float, bool or "
                f"None; got {value!r}."
            )
    unknown = sorted(set(options) - set(READING_OPTIONS))
    if unknown:
        raise ValueError(
            f"reading_options {unknown} are not options of load_dataset; the "
            f"known ones are {list(READING_OPTIONS)}."
        )
    path = Path(path)
    content = {
        "format": _FORMAT,
        "skcopula_version": __version__,
        "reading_options": options,
        "model": model,
    }
    sio = _skops()
    data = sio.dumps(content)
    refused = _refused(sio.get_untrusted_types(data=data))
    if refused:  # never write a file that load_model would refuse
        raise ValueError(
            f"{type(model).__name__} holds types that load_model does not "
            f"trust: {', '.join(refused)}; the file would not load. Save a "
            "fitted estimator or pipeline of skcopula or scikit-learn (of a "
            "search such as GridSearchCV, its best_estimator_)."
        )
    write_atomic(path, lambda tmp: Path(tmp).write_bytes(data))
    return path


def load_model(path, *, return_options=False):
    """Load a model saved by :func:`save_model`, trusting only known types.

    Parameters
    ----------
    path : str or Path
        The file.
    return_options : bool, default=False
        Also return the reading options stored with the model.

    Returns
    -------
    model : estimator
        Predicts exactly as the saved one.
    reading_options : dict
        Only with ``return_options=True``.

    Raises
    ------
    ValueError
        If the file is not a skcopula model file, holds a type that is not
        trusted (the message names it; nothing from the file is built), lacks
        the model or its reading options, holds something other than an
        estimator, or a reading option unknown to this version. The message
        names the file.

    Warns
    -----
    InconsistentVersionWarning
        From every estimator of the file written by another skcopula
        version (the estimators carry their version, see
        :class:`~skcopula.exceptions.InconsistentVersionWarning`). A
        development version (``X.Y.Z.devN``, the code between two releases)
        is another version than the release before it and than its own.

    See Also
    --------
    save_model : Write such a file.

    Examples
    --------
    >>> import tempfile
    >>> import numpy as np
    >>> from skcopula import CopulaTemplateClassifier
    >>> from skcopula.persistence import load_model, save_model
    >>> rng = np.random.default_rng(0)
    >>> clf = CopulaTemplateClassifier().fit(rng.normal(size=(4, 20, 3)), [0, 0, 1, 1])
    >>> path = save_model(clf, tempfile.mkdtemp() + "/m.skops",
    ...                   reading_options={"header": "infer"})
    >>> model, options = load_model(path, return_options=True)
    >>> options
    {'header': 'infer'}
    """
    sio = _skops()
    path = Path(path)
    try:
        found = sio.get_untrusted_types(file=path)
    except Exception as exc:  # noqa: BLE001 - any unreadable file
        raise ValueError(f"{path} is not a model file saved by skops: {exc}") from None
    refused = _refused(found)
    if refused:
        raise ValueError(
            f"{path} holds types that skcopula does not trust: {', '.join(refused)}. "
            "If you trust the file's source, load it with "
            "skops.io.load(path, trusted=[...]) yourself."
        )
    try:
        content = sio.load(path, trusted=found)
    except Exception as exc:  # noqa: BLE001 - a damaged file, any error
        raise ValueError(f"{path}: the model file cannot be read: {exc!r}") from None
    if not isinstance(content, dict) or content.get("format") != _FORMAT:
        raise ValueError(f"{path} is a skops file but not a skcopula model file.")
    missing = [key for key in ("model", "reading_options") if key not in content]
    if missing:
        raise ValueError(
            f"{path}: this skcopula model file lacks {' and '.join(missing)}; it "
            "is damaged or was not written by save_model."
        )
    model, options = content["model"], content["reading_options"]
    if not _is_estimator(model):
        raise ValueError(
            f"{path}: the model is a {type(model).__name__}, not an estimator "
            "(with fit, get_params and predict or find_events)."
        )
    if not isinstance(options, dict):
        raise ValueError(
            f"{path}: reading_options is a {type(options).__name__}, not a dict."
        )
    unknown = sorted(set(options) - set(READING_OPTIONS))
    if unknown:
        raise ValueError(
            f"{path}: the reading option(s) {unknown} are unknown to this "
            f"skcopula ({_version()}; the file was written by skcopula "
            f"{content.get('skcopula_version')}); the known ones are "
            f"{list(READING_OPTIONS)}. Read the recordings yourself with "
            "read_recordings, or use the version that wrote the file."
        )
    if return_options:
        return model, dict(options)
    return model
