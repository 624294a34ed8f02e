"""Download-once fetchers of public motion archives (UEA multivariate)."""

import hashlib
import os
import zipfile
from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

from .._atomic import temporary_path, write_atomic
from ._ts import read_ts

__all__ = ["fetch_uea", "get_data_home"]

#: Where UEA problems are downloaded from: ``{UEA_BASE_URL}/{name}.zip``.
UEA_BASE_URL = "https://www.timeseriesclassification.com/aeon-toolkit"


def get_data_home(data_home=None):
    """Return the folder where fetched data are cached, creating it.

    Parameters
    ----------
    data_home : str or Path, default=None
        The folder. None uses the environment variable ``SKCOPULA_DATA``, or
        ``~/skcopula_data`` when it is not set.

    Returns
    -------
    data_home : Path
        The folder.

    Examples
    --------
    >>> import tempfile
    >>> from skcopula.datasets import get_data_home
    >>> get_data_home(tempfile.mkdtemp()).is_dir()
    True
    """
    if data_home is None:
        data_home = os.environ.get("SKCOPULA_DATA", Path("~") / "skcopula_data")
    data_home = Path(data_home).expanduser()
    data_home.mkdir(parents=True, exist_ok=True)
    return data_home


def _sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _import_pooch():
    try:
        import pooch
    except ImportError as exc:
        raise ImportError(
            "Downloading needs the optional dependency pooch: "
            "pip install 'skcopula[data]' (or pip install pooch)."
        ) from exc
    return pooch


#: A member of a downloaded zip may expand to at most this many times the
#: size of the zip, and all members together to at most ``MAX_EXTRACTED_BYTES``
#: (text ``.ts`` files compress about 3-10 times; a zip bomb, 1000 times).
MAX_EXPANSION_RATIO = 200
MAX_EXTRACTED_BYTES = 4 << 30


def _write_atomic(path, text):
    """Write ``text`` to ``path`` through a temporary file and a rename."""
    write_atomic(path, lambda tmp: Path(tmp).write_text(text))


def _verify_zip(path, url):
    """Raise a ValueError unless ``path`` is a whole, readable zip archive."""
    with open(path, "rb") as f:
        head = f.read(64)
    problem = None
    try:
        with zipfile.ZipFile(path) as archive:
            bad = archive.testzip()  # reads every member, checks its CRC
            if bad is not None:
                problem = f"its member {bad!r} is corrupt (CRC mismatch)"
    except (zipfile.BadZipFile, EOFError, OSError) as exc:
        problem = f"{exc}"
    if problem is not None:
        raise ValueError(
            f"The download of {url} is not a zip archive, or not a whole one "
            f"({problem}; it starts with {head[:40]!r}). An HTML error page or "
            "an interrupted download? Nothing was cached: call again later, or "
            "check the problem name and base_url."
        )


def _download(name, folder, url, known_hash):
    """Download, verify and cache the zip of ``name``; return the zip's path.

    The download goes to a temporary name and becomes ``{name}.zip`` only
    once it is a whole zip whose SHA-256 matches ``known_hash`` or the hash
    stored at the first download; only then is that hash stored.
    """
    pooch = _import_pooch()
    stored = folder / f"{name}.zip.sha256"
    expected, source = known_hash, "known_hash"
    if expected is None and stored.is_file():
        expected, source = stored.read_text().strip(), str(stored)
    if expected is not None:
        expected = expected.split(":", 1)[-1].lower()
    tmp = temporary_path(folder, f"{name}.zip")
    tmp.unlink()  # pooch would take an existing file for a finished download
    try:
        try:
            pooch.retrieve(
                url, known_hash=None, fname=tmp.name, path=folder, progressbar=False
            )
        except Exception as exc:  # connection errors come from requests
            raise OSError(
                f"Could not download {url} ({type(exc).__name__}: {exc}). Without "
                f"a network, download that file by hand and put {name}_TRAIN.ts "
                f"and {name}_TEST.ts (or the zip as {name}.zip) in {folder}."
            ) from exc
        got = _sha256(tmp)
        if expected is not None and got != expected:
            if source == "known_hash":
                how = "pass the right known_hash"
            else:
                how = (
                    f"if the archive changed on purpose, delete that file "
                    f"({stored}) and call again to pin the new one"
                )
            raise ValueError(
                f"The download of {url} has SHA-256 {got}, but {source} expects "
                f"{expected}; the file was not kept. The download is corrupt or "
                f"the archive changed: {how}."
            )
        _verify_zip(tmp, url)
        zip_path = folder / f"{name}.zip"
        os.replace(tmp, zip_path)
    finally:
        tmp.unlink(missing_ok=True)
    if not stored.is_file():
        _write_atomic(stored, got + "\n")
    return zip_path


def _copy_member(archive, info, target, limit):
    """Copy one zip member to ``target``, refusing more than ``limit`` bytes."""
    written = 0
    with archive.open(info) as src, open(target, "wb") as dst:
        for block in iter(lambda: src.read(1 << 20), b""):
            written += len(block)
            if written > limit:
                raise ValueError(
                    f"{info.filename} expands to more than {limit} bytes; refused "
                    "as a possible zip bomb."
                )
            dst.write(block)
    return written


def _extract(name, zip_path, folder):
    """Extract ``{name}_TRAIN.ts`` and ``{name}_TEST.ts`` from the zip.

    Each member is written to a temporary name and renamed once both are
    complete, so a reader never sees a half-written ``.ts`` file. A member
    that would expand beyond :data:`MAX_EXPANSION_RATIO` times the zip's
    size (or :data:`MAX_EXTRACTED_BYTES` in all) and two members with one
    file name are refused.
    """
    wanted = {
        f"{name.lower()}_train.ts": f"{name}_TRAIN.ts",
        f"{name.lower()}_test.ts": f"{name}_TEST.ts",
    }
    try:
        archive = zipfile.ZipFile(zip_path)
    except zipfile.BadZipFile as exc:
        raise ValueError(
            f"{zip_path} is not a zip archive; is {name!r} a UEA problem name? "
            "Delete the file and call again to download it anew."
        ) from exc
    limit = min(
        MAX_EXTRACTED_BYTES,
        MAX_EXPANSION_RATIO * max(Path(zip_path).stat().st_size, 1 << 12),
    )
    chosen = {}
    with archive:
        for info in archive.infolist():
            base = info.filename.rsplit("/", 1)[-1].lower()
            if base not in wanted or info.is_dir():
                continue
            if base in chosen:
                raise ValueError(
                    f"{zip_path} holds two members named {wanted[base]} "
                    f"({chosen[base].filename!r} and {info.filename!r}); which one "
                    "is meant is unknown. Extract the right one by hand into "
                    f"{folder}."
                )
            chosen[base] = info
        declared = sum(info.file_size for info in chosen.values())
        if declared > limit:
            raise ValueError(
                f"{zip_path}: its members expand to {declared} bytes from a "
                f"{Path(zip_path).stat().st_size}-byte zip; refused as a possible "
                "zip bomb (limits: MAX_EXPANSION_RATIO, MAX_EXTRACTED_BYTES in "
                "skcopula.datasets._fetchers). Extract it by hand if you trust it."
            )
        temporaries = {}
        try:
            for base, info in chosen.items():
                tmp = temporary_path(folder, wanted[base])
                temporaries[base] = tmp
                limit -= _copy_member(archive, info, tmp, limit)
            for base, tmp in temporaries.items():
                os.replace(tmp, folder / wanted[base])
        finally:
            for tmp in temporaries.values():
                tmp.unlink(missing_ok=True)


def fetch_uea(
    name,
    *,
    split=None,
    data_home=None,
    download_if_missing=True,
    known_hash=None,
    base_url=None,
    missing="raise",
    return_X_y=False,
):
    """Load a problem of the UEA/UCR archive, downloading it once.

    The archive's zip ``{base_url}/{name}.zip`` is downloaded with pooch into
    ``data_home/uea/{name}/``, its ``{name}_TRAIN.ts`` and ``{name}_TEST.ts``
    are extracted and read with :func:`read_ts`. Files already there are read
    without any network access, so the problem can also be installed by hand.

    Parameters
    ----------
    name : str
        Problem name as spelled by the archive, for example ``"NATOPS"``.
    split : {None, "train", "test"}, default=None
        Which part to return; None returns train then test.
    data_home : str or Path, default=None
        Cache folder; see :func:`get_data_home`.
    download_if_missing : bool, default=True
        Whether to download a problem that is not in the cache.
    known_hash : str, default=None
        SHA-256 of the zip. The archive publishes no checksums: without
        ``known_hash`` the hash of the first download is stored beside the
        zip (``{name}.zip.sha256``) and later downloads are checked against
        it. A download is kept and its hash stored only once it is verified:
        a whole zip archive (every member's CRC checked) that matches the
        expected hash, so an HTML error page or an interrupted download is
        refused and never pinned. A mismatch with a stored hash names the
        ``.sha256`` file: delete it to accept a changed archive.
    base_url : str, default=None
        Base URL of the archive; None uses the environment variable
        ``SKCOPULA_UEA_URL`` or :data:`UEA_BASE_URL`.
    missing : {"raise", "nan"}, default="raise"
        Missing values ``?`` in the files; see :func:`read_ts`.
    return_X_y : bool, default=False
        Return ``(data, target)`` instead of a Bunch.

    Returns
    -------
    data : :class:`~sklearn.utils.Bunch`
        With ``data`` (list of ``(T_i, m)`` arrays), ``target`` (str labels),
        ``split`` (``"train"`` or ``"test"`` per motion), ``target_names``,
        ``problem_name`` and ``filenames``.
    (X, y) : tuple
        With ``return_X_y=True``.

    Raises
    ------
    OSError
        If the problem is not cached and cannot be downloaded (offline, or
        ``download_if_missing=False``); the message says where to put the
        files by hand.
    ValueError
        If the download is not a whole zip, does not match the expected
        hash, or its zip is refused at extraction: two members with one file
        name, or members that expand beyond ``MAX_EXPANSION_RATIO`` times the
        zip (a zip bomb). Also for malformed ``.ts`` files (see
        :func:`read_ts`).
    ImportError
        If a download is needed and pooch is not installed.

    Notes
    -----
    Extraction is atomic: each ``.ts`` file is written under a temporary
    name in the cache folder and renamed once complete, so that a reader
    running at the same time never sees a half-written file.

    Examples
    --------
    >>> import tempfile
    >>> from skcopula.datasets import fetch_uea
    >>> try:
    ...     fetch_uea("NATOPS", data_home=tempfile.mkdtemp(),
    ...               download_if_missing=False)
    ... except OSError as exc:
    ...     print(str(exc)[:38])
    NATOPS is not in the cache: put NATOPS
    """
    if split not in (None, "train", "test"):
        raise ValueError(f"split must be None, 'train' or 'test'; got {split!r}.")
    if not isinstance(name, str) or not name or "/" in name or "\\" in name:
        raise ValueError(f"name must be a UEA problem name; got {name!r}.")
    folder = get_data_home(data_home) / "uea" / name
    parts = ["train", "test"] if split is None else [split]
    paths = [folder / f"{name}_{part.upper()}.ts" for part in parts]
    if not all(p.is_file() for p in paths):
        if (folder / f"{name}.zip").is_file() and known_hash is None:
            zip_path = folder / f"{name}.zip"
        elif not download_if_missing:
            raise OSError(
                f"{name} is not in the cache: put {name}_TRAIN.ts and "
                f"{name}_TEST.ts in {folder}, or allow download_if_missing."
            )
        else:
            folder.mkdir(parents=True, exist_ok=True)
            base = base_url or os.environ.get("SKCOPULA_UEA_URL", UEA_BASE_URL)
            zip_path = _download(
                name, folder, f"{base.rstrip('/')}/{name}.zip", known_hash
            )
        _extract(name, zip_path, folder)
        absent = [p.name for p in paths if not p.is_file()]
        if absent:
            raise ValueError(f"{zip_path} does not contain {absent}.")

    data, target, which, target_names, problem = [], [], [], None, None
    for part, path in zip(parts, paths, strict=True):
        bunch = read_ts(path, missing=missing)
        data += bunch.data
        target += [] if bunch.target is None else list(bunch.target)
        which += [part] * len(bunch.data)
        target_names = target_names or bunch.target_names
        problem = problem or bunch.problem_name
    target = np.asarray(target) if target else None
    if return_X_y:
        return data, target
    return Bunch(
        data=data,
        target=target,
        split=np.asarray(which),
        target_names=target_names,
        problem_name=problem,
        filenames=[str(p) for p in paths],
    )
