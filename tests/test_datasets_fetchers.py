"""Tests of the UEA fetcher and the data home (skcopula.datasets._fetchers)."""

import functools
import hashlib
import http.server
import shutil
import threading
import zipfile

import pytest
from _trees import DATA

from skcopula.datasets import fetch_uea, get_data_home


def _zip_problem(folder, name="Tiny"):
    """Write ``{name}.zip`` holding the tiny problem as train and test."""
    path = folder / f"{name}.zip"
    text = (DATA / "ts" / "equal.ts").read_text()
    with zipfile.ZipFile(path, "w") as z:
        z.writestr(f"{name}/{name}_TRAIN.ts", text)
        z.writestr(f"{name}/{name}_TEST.ts", text)
    return path


@pytest.fixture
def server(tmp_path):
    """A loopback HTTP server over a folder holding Tiny.zip."""
    root = tmp_path / "www"
    root.mkdir()
    _zip_problem(root)

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(root))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}", root
    httpd.shutdown()
    httpd.server_close()


def test_fetch_uea_downloads_once_and_caches(server, tmp_path):
    """The zip is downloaded, its hash stored, and later loads work offline."""
    pytest.importorskip("pooch")
    url, root = server
    home = tmp_path / "home"
    b = fetch_uea("Tiny", data_home=home, base_url=url)
    assert len(b.data) == 6 and b.split.tolist() == ["train"] * 3 + ["test"] * 3
    stored = (home / "uea" / "Tiny" / "Tiny.zip.sha256").read_text().strip()
    assert stored == hashlib.sha256((root / "Tiny.zip").read_bytes()).hexdigest()
    (root / "Tiny.zip").unlink()  # the server no longer has it
    X, y = fetch_uea(
        "Tiny", split="test", data_home=home, base_url=url, return_X_y=True
    )
    assert len(X) == 3 and y.tolist() == ["up", "down", "up"]


def test_fetch_uea_checks_known_hash(server, tmp_path):
    """A wrong known_hash is refused."""
    pytest.importorskip("pooch")
    url, _ = server
    with pytest.raises(ValueError, match="(?i)hash"):
        fetch_uea("Tiny", data_home=tmp_path / "h", base_url=url, known_hash="0" * 64)


def test_fetch_uea_offline_says_where_to_put_files(server, tmp_path):
    """A download failure names the folder where the files go by hand."""
    pytest.importorskip("pooch")
    url, _ = server
    with pytest.raises(OSError, match=r"put Absent_TRAIN.ts and Absent_TEST.ts"):
        fetch_uea("Absent", data_home=tmp_path / "h", base_url=url)
    with pytest.raises(OSError, match="is not in the cache"):
        fetch_uea("Absent", data_home=tmp_path / "h", download_if_missing=False)


def test_fetch_uea_reads_files_put_by_hand(tmp_path):
    """Files placed by hand in the cache folder are read without a download."""
    folder = tmp_path / "uea" / "Tiny"
    folder.mkdir(parents=True)
    for part in ("TRAIN", "TEST"):
        shutil.copy(DATA / "ts" / "equal.ts", folder / f"Tiny_{part}.ts")
    b = fetch_uea("Tiny", data_home=tmp_path, download_if_missing=False)
    assert len(b.data) == 6


def test_get_data_home_env(tmp_path, monkeypatch):
    """SKCOPULA_DATA sets the default cache folder."""
    monkeypatch.setenv("SKCOPULA_DATA", str(tmp_path / "cache"))
    assert get_data_home() == tmp_path / "cache"
    assert (tmp_path / "cache").is_dir()


def test_fetch_uea_bad_arguments(tmp_path):
    """Bad names and splits raise ValueError."""
    with pytest.raises(ValueError, match="split must be"):
        fetch_uea("Tiny", split="valid", data_home=tmp_path)
    with pytest.raises(ValueError, match="UEA problem name"):
        fetch_uea("../x", data_home=tmp_path)


def test_fetch_uea_html_error_page_not_pinned(server, tmp_path):
    """An HTML error page is refused and not cached; a later call then works."""
    pytest.importorskip("pooch")
    url, root = server
    good = (root / "Tiny.zip").read_bytes()
    (root / "Tiny.zip").write_text(
        "<!DOCTYPE html><html>503 Service Unavailable</html>"
    )
    home = tmp_path / "home"
    with pytest.raises(ValueError, match=r"not a zip archive.*<!DOCTYPE html"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    folder = home / "uea" / "Tiny"
    assert sorted(p.name for p in folder.iterdir()) == []  # nothing pinned or kept
    (root / "Tiny.zip").write_bytes(good)  # the server is fixed
    assert len(fetch_uea("Tiny", data_home=home, base_url=url).data) == 6


def test_fetch_uea_truncated_download_not_pinned(server, tmp_path):
    """A truncated zip is refused and not cached; a later call then works."""
    pytest.importorskip("pooch")
    url, root = server
    good = (root / "Tiny.zip").read_bytes()
    (root / "Tiny.zip").write_bytes(good[: len(good) // 2])
    home = tmp_path / "home"
    with pytest.raises(ValueError, match="not a zip archive"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    assert not (home / "uea" / "Tiny" / "Tiny.zip.sha256").exists()
    (root / "Tiny.zip").write_bytes(good)
    assert len(fetch_uea("Tiny", data_home=home, base_url=url).data) == 6


def test_fetch_uea_stored_hash_mismatch_names_sha256_file(server, tmp_path):
    """A download that differs from the pinned hash names the .sha256 file."""
    pytest.importorskip("pooch")
    url, root = server
    home = tmp_path / "home"
    fetch_uea("Tiny", data_home=home, base_url=url)
    folder = home / "uea" / "Tiny"
    for f in folder.iterdir():
        if f.suffix != ".sha256":
            f.unlink()
    with zipfile.ZipFile(root / "Tiny.zip", "a") as z:  # the archive changed
        z.writestr("Tiny/README.txt", "new")
    with pytest.raises(ValueError, match=r"Tiny.zip.sha256.*delete that file"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    assert not (folder / "Tiny.zip").exists()  # the unverified file is not kept


def test_fetch_uea_extraction_is_atomic(server, tmp_path, monkeypatch):
    """A failure while extracting leaves no partial .ts file under its name."""
    pytest.importorskip("pooch")
    import skcopula.datasets._fetchers as fetchers

    url, _ = server
    home = tmp_path / "home"
    real = fetchers._copy_member
    calls = []

    def fail_second(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise OSError("disk full")
        return real(*args, **kwargs)

    monkeypatch.setattr(fetchers, "_copy_member", fail_second)
    with pytest.raises(OSError, match="disk full"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    names = sorted(p.name for p in (home / "uea" / "Tiny").iterdir())
    assert not [n for n in names if n.endswith(".ts")]  # neither half is visible
    assert not [n for n in names if n.startswith(".")]  # temporaries cleaned up
    monkeypatch.setattr(fetchers, "_copy_member", real)
    assert len(fetch_uea("Tiny", data_home=home, base_url=url).data) == 6


def test_fetch_uea_zip_bomb_refused(tmp_path):
    """A zip that expands far beyond its size is refused before it is written."""
    folder = tmp_path / "uea" / "Bomb"
    folder.mkdir(parents=True)
    with zipfile.ZipFile(folder / "Bomb.zip", "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("Bomb_TRAIN.ts", "0," * 2_500_000)  # 5 MB of one pattern
        z.writestr("Bomb_TEST.ts", "0," * 10)
    assert (folder / "Bomb.zip").stat().st_size < 20_000
    with pytest.raises(ValueError, match=r"expand to .* refused"):
        fetch_uea("Bomb", data_home=tmp_path, download_if_missing=False)
    assert not (folder / "Bomb_TRAIN.ts").exists()


def test_fetch_uea_duplicate_basenames_refused(tmp_path):
    """Two members with one basename are an error, not last-wins."""
    folder = tmp_path / "uea" / "Tiny"
    folder.mkdir(parents=True)
    text = (DATA / "ts" / "equal.ts").read_text()
    with zipfile.ZipFile(folder / "Tiny.zip", "w") as z:
        z.writestr("Tiny/Tiny_TRAIN.ts", text)
        z.writestr("old/Tiny_TRAIN.ts", text)
        z.writestr("Tiny/Tiny_TEST.ts", text)
    with pytest.raises(ValueError, match=r"two members named Tiny_TRAIN.ts"):
        fetch_uea("Tiny", data_home=tmp_path, download_if_missing=False)
