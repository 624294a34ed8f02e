"""Download-once fetchers of public motion archives (UEA multivariate)."""

import hashlib
import os
import zipfile
from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

from ._readers import read_ts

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


def _download(name, folder, url, known_hash):
    """Download the zip of ``name`` into ``folder``; return the zip's path."""
    pooch = _import_pooch()
    stored = folder / f"{name}.zip.sha256"
    if known_hash is None and stored.is_file():
        known_hash = stored.read_text().strip()
    if known_hash is not None and ":" not in known_hash:
        known_hash = f"sha256:{known_hash}"
    try:
        zip_path = pooch.retrieve(
            url,
            known_hash=known_hash,
            fname=f"{name}.zip",
            path=folder,
            progressbar=False,
        )
    except ValueError:
        raise  # pooch's hash mismatch message names both hashes
    except Exception as exc:  # connection errors come from requests
        raise OSError(
            f"Could not download {url} ({type(exc).__name__}: {exc}). Without a "
            f"network, download that file by hand and put {name}_TRAIN.ts and "
            f"{name}_TEST.ts (or the zip as {name}.zip) in {folder}."
        ) from exc
    if not stored.is_file():
        stored.write_text(_sha256(zip_path) + "\n")
    return Path(zip_path)


def _extract(name, zip_path, folder):
    """Extract ``{name}_TRAIN.ts`` and ``{name}_TEST.ts`` from the zip."""
    wanted = {
        f"{name.lower()}_train.ts": f"{name}_TRAIN.ts",
        f"{name.lower()}_test.ts": f"{name}_TEST.ts",
    }
    try:
        archive = zipfile.ZipFile(zip_path)
    except zipfile.BadZipFile as exc:
        raise ValueError(
            f"{zip_path} is not a zip archive; is {name!r} a UEA problem name?"
        ) from exc
    with archive:
        for member in archive.namelist():
            base = member.rsplit("/", 1)[-1].lower()
            if base in wanted:
                (folder / wanted[base]).write_bytes(archive.read(member))


def fetch_uea(
    name,
    *,
    split=None,
    data_home=None,
    download_if_missing=True,
    known_hash=None,
    base_url=None,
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
        zip (``{name}.zip.sha256``) and later downloads are checked against it.
    base_url : str, default=None
        Base URL of the archive; None uses the environment variable
        ``SKCOPULA_UEA_URL`` or :data:`UEA_BASE_URL`.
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
    ImportError
        If a download is needed and pooch is not installed.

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
        missing = [p.name for p in paths if not p.is_file()]
        if missing:
            raise ValueError(f"{zip_path} does not contain {missing}.")

    data, target, which, target_names, problem = [], [], [], None, None
    for part, path in zip(parts, paths, strict=True):
        bunch = read_ts(path)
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
