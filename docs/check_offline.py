"""Check that a built HTML site loads nothing from the network.

Usage::

    python docs/check_offline.py docs/_build/html [--conf docs/conf.py]

With ``--conf``, the Sphinx configuration is read first and every
intersphinx inventory it names must be a file on this machine: an inventory
given as a URL (or as ``None``, which means "download objects.inv from the
target") would make the build itself touch the network.

Every page (``*.html``) and stylesheet (``*.css``) under the directory is
read. A *load* is what a browser fetches by itself to show a page: the
``src`` of a script, image, frame or media element, the ``href`` of a
``<link>`` that is not mere navigation (stylesheets, fonts, icons,
preloads), the ``data`` of an ``<object>``, and ``url(...)`` and ``@import``
in stylesheets, ``<style>`` blocks and ``style`` attributes, and any quoted
URL with a host in an inline ``<script>`` (what a script does with it cannot
be told without running it, so it counts as a load). Links that the reader
follows (``<a href>``) are not loads.

A load is a problem when it is *remote* (it names a host: ``https://...``,
``//host/...``) or when it is local and its file is not in the site (a
bundled script that was never copied shows as raw TeX just like a remote one
that cannot be fetched). The exit status is 1 when there is a problem, with
one line per problem naming the file and the reference.
"""

import re
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

# <link rel=...> values that only describe navigation; the browser fetches
# nothing for them.
NAVIGATION_RELS = frozenset(
    {
        "alternate",
        "author",
        "bookmark",
        "canonical",
        "contents",
        "copyright",
        "first",
        "glossary",
        "help",
        "index",
        "last",
        "license",
        "me",
        "next",
        "prev",
        "search",
        "start",
        "top",
        "up",
    }
)
# Attributes that make the browser fetch, by tag ("*": any tag but <a>/<area>).
LOAD_ATTRIBUTES = {
    "*": ("src", "srcset", "poster"),
    "object": ("data",),
    "image": ("href", "xlink:href"),
    "use": ("href", "xlink:href"),
    "feimage": ("href", "xlink:href"),
}
TEMPLATE_DIRS = frozenset({"_static", "_sources"})
REMOTE_SCHEMES = frozenset({"http", "https", "ftp", "ws", "wss"})
LOCAL_SCHEMES = frozenset({"", "file"})
CSS_URL = re.compile(
    r"""url\(\s*(?P<q>['"]?)(?P<url>[^'")]*)(?P=q)\s*\)"""
    r"""|@import\s+(?P<q2>['"])(?P<url2>[^'"]*)(?P=q2)""",
    re.IGNORECASE,
)
CSS_COMMENT = re.compile(r"/\*.*?\*/", re.DOTALL)
# A quoted URL with a host in a script: "https://h/x", '//h/x', `wss://h`.
SCRIPT_URL = re.compile(
    r"""(?P<q>['"`])(?P<url>(?:[a-zA-Z][\w+.-]*:)?//[^'"`\s]+)(?P=q)"""
)


def is_remote(url):
    """Whether ``url`` names a host (so a browser fetches it from the network).

    Parameters
    ----------
    url : str
        A reference as written in a page or a stylesheet.

    Returns
    -------
    bool
        True for ``https://host/...``, ``//host/...`` and other URLs with a
        network location or a network scheme.

    Examples
    --------
    >>> is_remote("https://cdn.example.org/x.js"), is_remote("//cdn.example.org/x.js")
    (True, True)
    >>> is_remote("_static/mathjax/tex-chtml.js"), is_remote("data:font/woff2;base64,AA")
    (False, False)
    """
    parts = urlsplit(url.strip())
    return bool(parts.netloc) or parts.scheme.lower() in REMOTE_SCHEMES


def _srcset_urls(value):
    # "a.png 1x, b.png 2x": the URL is the first word of every candidate.
    return [c.split()[0] for c in value.split(",") if c.strip()]


def css_references(text):
    """The URLs a stylesheet loads: ``url(...)`` and ``@import "..."``.

    Parameters
    ----------
    text : str
        CSS source.

    Returns
    -------
    list of str
        The referenced URLs in order, comments left out.

    Examples
    --------
    >>> css_references('@import "a.css"; b { background: url(x.png) } /* url(y) */')
    ['a.css', 'x.png']
    """
    text = CSS_COMMENT.sub("", text)
    return [m.group("url") or m.group("url2") or "" for m in CSS_URL.finditer(text)]


class _LoadCollector(HTMLParser):
    """Collect ``(description, url)`` of everything an HTML page loads."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.loads = []
        self._in_style = False
        self._in_script = False

    def handle_starttag(self, tag, attrs):
        attrs = [(name.lower(), value or "") for name, value in attrs]
        values = dict(attrs)
        if tag == "link":
            rels = set(values.get("rel", "").lower().split())
            if "href" in values and not (rels and rels <= NAVIGATION_RELS):
                self.loads.append(
                    (f"<link rel={values.get('rel', '')!r}>", values["href"])
                )
        if tag not in ("a", "area"):
            names = LOAD_ATTRIBUTES["*"] + LOAD_ATTRIBUTES.get(tag, ())
            for name, value in attrs:
                if name not in names or not value:
                    continue
                urls = _srcset_urls(value) if name == "srcset" else [value]
                self.loads.extend((f"<{tag} {name}>", url) for url in urls)
        if values.get("style"):
            self.loads.extend(
                (f"<{tag} style>", url) for url in css_references(values["style"])
            )
        self._in_style = tag == "style"
        self._in_script = tag == "script" and "src" not in values

    def handle_endtag(self, tag):
        if tag == "style":
            self._in_style = False
        if tag == "script":
            self._in_script = False

    def handle_data(self, data):
        if self._in_style:
            self.loads.extend(("<style>", url) for url in css_references(data))
        if self._in_script:
            self.loads.extend(
                ("<script> body", m.group("url")) for m in SCRIPT_URL.finditer(data)
            )


def page_loads(html):
    """Everything an HTML page makes the browser fetch, as ``(what, url)``.

    Parameters
    ----------
    html : str
        The page's source.

    Returns
    -------
    list of tuple of (str, str)
        One pair per load: a description of where it is (tag and
        attribute) and the URL as written.

    Examples
    --------
    >>> page_loads('<script src="https://cdn.example.org/m.js"></script>'
    ...            '<a href="https://example.org">a link is not a load</a>')
    [('<script src>', 'https://cdn.example.org/m.js')]
    """
    collector = _LoadCollector()
    collector.feed(html)
    collector.close()
    return collector.loads


def _local_target(url, base):
    """The file a local URL points to, or None when nothing is to be checked."""
    parts = urlsplit(url.strip())
    if parts.scheme.lower() not in LOCAL_SCHEMES or not parts.path:
        return None  # data:, blob:, about:, a fragment alone
    path = unquote(parts.path)
    return Path(path) if parts.scheme.lower() == "file" else base / path


def check_site(root):
    """The remote and the missing loads of every page and stylesheet of a site.

    Parameters
    ----------
    root : str or pathlib.Path
        The directory of the built site (``docs/_build/html``).

    Returns
    -------
    problems : list of str
        One line per problem: ``file: what url (remote)`` or ``(missing)``.
    n_files : int
        How many pages and stylesheets were read.

    Examples
    --------
    >>> import tempfile
    >>> site = Path(tempfile.mkdtemp())
    >>> _ = (site / "page.html").write_text('<link rel="stylesheet" href="s.css">')
    >>> _ = (site / "s.css").write_text('@import url("https://fonts.example.org/f");')
    >>> check_site(site)
    (['s.css: url() https://fonts.example.org/f (remote)'], 2)
    """
    root = Path(root)
    problems = []
    # HTML under _static is theme templates copied as they are, not pages.
    pages = [
        p
        for p in sorted(root.rglob("*.html"))
        if p.relative_to(root).parts[0] not in TEMPLATE_DIRS
    ]
    files = pages + sorted(root.rglob("*.css"))
    for path in files:
        text = path.read_text(encoding="utf-8", errors="replace")
        if path.suffix == ".html":
            loads = page_loads(text)
        else:
            loads = [("url()", url) for url in css_references(text)]
        for what, url in loads:
            name = path.relative_to(root).as_posix()
            if is_remote(url):
                problems.append(f"{name}: {what} {url} (remote)")
                continue
            target = _local_target(url, path.parent)
            if target is not None and not target.is_file():
                problems.append(f"{name}: {what} {url} (missing)")
    return problems, len(files)


def remote_inventories(mapping, root="."):
    """The intersphinx inventories of ``mapping`` that are not local files.

    Parameters
    ----------
    mapping : dict
        Sphinx's ``intersphinx_mapping``: name -> ``(target URL, inventory)``,
        where the inventory is a path, a URL, ``None`` or a tuple of those.
    root : str or Path, default="."
        The directory relative paths are read from (the docs directory).

    Returns
    -------
    list of str
        One line per inventory that would be downloaded or is missing.

    Examples
    --------
    >>> remote_inventories({"numpy": ("https://numpy.org/doc/stable/", None)})
    ['intersphinx numpy: inventory None (downloaded from the target)']
    >>> remote_inventories({"x": ("https://x.org/", "https://x.org/objects.inv")})
    ['intersphinx x: inventory https://x.org/objects.inv (remote)']
    """
    problems = []
    for name, (_target, inventories) in mapping.items():
        if not isinstance(inventories, tuple):
            inventories = (inventories,)
        for inventory in inventories:
            if inventory is None:
                problems.append(
                    f"intersphinx {name}: inventory None (downloaded from the target)"
                )
            elif is_remote(str(inventory)):
                problems.append(f"intersphinx {name}: inventory {inventory} (remote)")
            elif not (Path(root) / inventory).is_file():
                problems.append(f"intersphinx {name}: inventory {inventory} (missing)")
    return problems


def _conf_inventories(conf):
    import runpy

    namespace = runpy.run_path(str(conf))
    return remote_inventories(
        namespace.get("intersphinx_mapping", {}), Path(conf).parent
    )


def main(argv=None):
    """Check the site named on the command line; the exit status says the result.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (the site's directory); ``sys.argv[1:]`` by default.

    Returns
    -------
    int
        0 when nothing is remote or missing, 1 otherwise, 2 on bad usage.

    Examples
    --------
    >>> main(["/nonexistent-site"])
    2
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    conf = None
    if "--conf" in argv:
        at = argv.index("--conf")
        conf = argv[at + 1] if at + 1 < len(argv) else None
        del argv[at : at + 2]
        if conf is None or not Path(conf).is_file():
            print("--conf needs the path of a Sphinx conf.py", file=sys.stderr)
            return 2
    if len(argv) != 1 or not Path(argv[0]).is_dir():
        print(
            "usage: python docs/check_offline.py BUILT_HTML_DIR [--conf CONF_PY]",
            file=sys.stderr,
        )
        return 2
    if not any(Path(argv[0]).glob("*.html")):
        print(f"{argv[0]} holds no HTML page", file=sys.stderr)
        return 2
    problems, n_files = check_site(argv[0])
    if conf is not None:
        problems = _conf_inventories(conf) + problems
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(
            f"offline check: {len(problems)} remote or missing loads "
            f"in {n_files} files",
            file=sys.stderr,
        )
        return 1
    inventories = ", intersphinx inventories are local files" if conf else ""
    print(
        f"offline check: {n_files} pages and stylesheets load nothing remote"
        + inventories
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
