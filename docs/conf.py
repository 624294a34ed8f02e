"""Sphinx configuration of the skcopula documentation.

Build with ``docs/build.sh`` (warnings are errors, ``nitpicky``: every
reference to a name must resolve). The build is offline: the intersphinx
inventories of scikit-learn, NumPy, SciPy and pandas are files in
``docs/inventories`` (written by ``docs/inventories/make_inventories.py``,
which says how), and the built pages load no remote script, stylesheet or
font (MathJax is bundled by ``sphinx-mathjax-offline``).
``docs/check_offline.py``, run by ``docs/build.sh``, fails the build when an
inventory is a URL or a page loads anything from the network.
"""

import inspect
import os
import re
from pathlib import Path

import skcopula

DOCS = Path(__file__).resolve().parent
os.environ.setdefault("MPLBACKEND", "Agg")

project = "skcopula"
author = "The skcopula developers"
copyright = "2026, The skcopula developers"  # noqa: A001
version = release = skcopula.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    # Copies MathJax 3 into _static/mathjax: equations render without network.
    "sphinx-mathjax-offline",
    "sphinx.ext.viewcode",
    "sphinx.ext.intersphinx",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
    "myst_parser",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = [
    "_build",
    "**.ipynb_checkpoints",
    "auto_examples/*.ipynb",
    "auto_examples/*.py",
    "auto_examples/*.zip",
    "auto_examples/*.json",
    "auto_examples/*.md5",
    "sg_execution_times.rst",
    "_static/results/**",
]
templates_path = ["_templates"]
# Every cross-reference must resolve: the package's own names to their API
# pages, the four projects below through their inventories.
nitpicky = True
default_role = "literal"
pygments_style = "sphinx"

# -- autodoc / autosummary / numpydoc ---------------------------------------
autosummary_generate = True
# Every API page names the user-guide page of its topic, by the module that
# defines the object (the API page lists the names; class.rst, function.rst
# and data.rst print the link).
_USER_GUIDE = {
    "skcopula.preprocessing": "user_guide/method",
    "skcopula.dependence": "user_guide/method",
    "skcopula.marginals": "user_guide/beyond_the_paper",
    "skcopula.distances": "user_guide/method",
    "skcopula.templates": "user_guide/method",
    "skcopula.classification": "user_guide/method",
    "skcopula.matrices": "user_guide/beyond_the_paper",
    "skcopula.nearest": "user_guide/beyond_the_paper",
    "skcopula.features": "user_guide/beyond_the_paper",
    "skcopula.baselines": "user_guide/baselines",
    "skcopula.recognizer": "recognizer",
    "skcopula.rejection": "user_guide/open_set",
    "skcopula.streaming": "user_guide/live",
    "skcopula.model_selection": "user_guide/protocols",
    "skcopula.datasets": "user_guide/data",
    "skcopula.convert": "user_guide/data",
    "skcopula.persistence": "getting_started",
    "skcopula.experiments": "results",
    "skcopula.exceptions": "user_guide/data",
}


def _user_guide_pages():
    import importlib

    pages = {}
    text = (DOCS / "api.rst").read_text(encoding="utf-8")
    for dotted in re.findall(r"^[ \t]+(skcopula(?:\.\w+)+)[ \t]*$", text, flags=re.M):
        module_name, _, attr = dotted.rpartition(".")
        obj = getattr(importlib.import_module(module_name), attr, None)
        home = getattr(obj, "__module__", None) or module_name
        if not isinstance(home, str) or not home.startswith("skcopula"):
            home = module_name
        for prefix in sorted(_USER_GUIDE, key=len, reverse=True):
            if home == prefix or home.startswith(prefix + "."):
                pages[dotted] = _USER_GUIDE[prefix]
                break
    return pages


autosummary_context = {"user_guide": _user_guide_pages()}

# The API tables show each docstring's first sentence; "(eq. 5)" is not
# where a sentence ends (tests/test_docs.py checks every summary).
from sphinx.ext import autosummary as _autosummary  # noqa: E402

_autosummary.WELL_KNOWN_ABBREVIATIONS = (
    *_autosummary.WELL_KNOWN_ABBREVIATIONS,
    *("eq.", "eqs.", "Eq.", "Fig.", "Figs.", "Sec.", "cf."),
)
# Signatures show defaults as written (alphas=DEFAULT_ALPHAS), not the
# expanded tuple of floats.
autodoc_preserve_defaults = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "member-order": "groupwise"}
autodoc_typehints = "none"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_attributes_as_param_list = True
numpydoc_xref_param_type = True
# numpydoc's default aliases point into the Python and NumPy inventories;
# the site is built offline, so they are mapped to plain names here.
numpydoc_xref_aliases = {
    "None": "None",
    "True": "True",
    "False": "False",
    "bool": "bool",
    "boolean": "bool",
    "list": "list",
    "tuple": "tuple",
    "str": "str",
    "string": "str",
    "dict": "dict",
    "float": "float",
    "int": "int",
    "callable": "callable",
    "iterable": "iterable",
    "sequence": "sequence",
    "generator": "generator",
    "array-like": "array-like",
    "array_like": "array-like",
    "scalar": "scalar",
    "np.inf": "numpy.inf",
    "np.nan": "numpy.nan",
    "numpy": "numpy",
    "ndarray": "numpy.ndarray",
    "DataFrame": "pandas.DataFrame",
    "Series": "pandas.Series",
    "Bunch": "sklearn.utils.Bunch",
    "RandomState": "numpy.random.RandomState",
}
# Only the aliases above become links; other words of a type stay text.
numpydoc_xref_ignore = "all"

# -- intersphinx (offline) -------------------------------------------------
# Links go to each project's stable documentation; the inventories are read
# from the repository, never downloaded (docs/check_offline.py checks this).
INVENTORIES = DOCS / "inventories"
intersphinx_mapping = {
    "sklearn": ("https://scikit-learn.org/stable/", str(INVENTORIES / "sklearn.inv")),
    "numpy": ("https://numpy.org/doc/stable/", str(INVENTORIES / "numpy.inv")),
    "scipy": (
        "https://docs.scipy.org/doc/scipy/",
        str(INVENTORIES / "scipy.inv"),
    ),
    "pandas": (
        "https://pandas.pydata.org/docs/",
        str(INVENTORIES / "pandas.inv"),
    ),
}
intersphinx_timeout = 1
# Projects without an inventory in docs/inventories: their names stay plain
# text (the package's own names and the four projects above must resolve).
nitpick_ignore_regex = [
    ("py:.*", r"(hmmlearn|joblib|aeon|tslearn|pyriemann|skops|dask|pooch)(\..*)?"),
    ("py:mod", r"(tracemalloc|pickle|zipfile|csv|pathlib)"),
]
intersphinx_disabled_reftypes = ["std:doc"]

# -- Math ---------------------------------------------------------------------
# The bundled MathJax (a path under _static, never a URL; the extension above
# sets the same path, stated here so that no default URL can come back).
mathjax_path = "mathjax/tex-chtml.js"

# -- MyST (the Markdown pages of results and benchmarks) --------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# -- sphinx-gallery ---------------------------------------------------------
sphinx_gallery_conf = {
    "examples_dirs": "../examples",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "backreferences_dir": "gen_modules/backreferences",
    "doc_module": ("skcopula",),
    "reference_url": {"skcopula": None},
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "ExampleTitleSortKey",
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
    "show_memory": False,
    "write_computation_times": False,
}

# -- HTML -------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"skcopula {release}"
html_static_path = ["_static"]
html_css_files = ["custom.css"]
html_show_sourcelink = False
html_theme_options = {
    "navbar_align": "left",
    "show_toc_level": 2,
    "navigation_with_keys": False,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
}
html_sidebars = {"index": [], "getting_started": [], "choosing_an_estimator": []}
html_context = {"default_mode": "light"}

# -- Pages written alongside the code ---------------------------------------
# Some pages (benchmark results, comparisons) are written by the experiment
# scripts and may be absent from a checkout. A toctree line
# ``.. optional:: a b c`` lists, in that order, those of the named documents
# that exist, so the site builds warning-free either way.
_OPTIONAL = re.compile(r"^(?P<indent>[ \t]*)\.\. optional:: (?P<names>.+)$", re.M)


def _existing(docname, names):
    """The documents among ``names`` that exist, in order, each once.

    A name is relative to the page (or to the docs root with a leading
    ``/``) and may be a glob such as ``benchmarks/*``.
    """
    base = (DOCS / docname).parent
    seen = set()
    for name in names:
        root = DOCS if name.startswith("/") else base
        pattern = name.lstrip("/")
        if any(c in pattern for c in "*?["):
            found = sorted(
                p.with_suffix("")
                for s in (".rst", ".md")
                for p in root.glob(pattern + s)
            )
        else:
            path = root / pattern
            found = (
                [path]
                if any(path.with_suffix(s).is_file() for s in (".rst", ".md"))
                else []
            )
        for path in found:
            entry = ("/" if name.startswith("/") else "") + str(path.relative_to(root))
            if path not in seen:
                seen.add(path)
                yield entry


def _optional_pages(app, docname, source):
    def replace(match):
        names = match.group("names").split()
        return "\n".join(match.group("indent") + n for n in _existing(docname, names))

    source[0] = _OPTIONAL.sub(replace, source[0])


_BACKTICKS = re.compile(r"(`[^`]*`)")
_TRAILING_UNDERSCORE = re.compile(r"\b([A-Za-z]\w*?)_(?=[,)])")


def _escape_fitted_names(app, what, name, obj, options, lines):
    """Escape ``name_`` in shapes such as ``(n_features_in_,)``.

    reST reads a trailing underscore as a hyperlink reference.
    """
    for k, line in enumerate(lines):
        if "_," in line or "_)" in line:
            parts = _BACKTICKS.split(line)
            parts[::2] = [_TRAILING_UNDERSCORE.sub(r"\1\\_", p) for p in parts[::2]]
            lines[k] = "".join(parts)


def _always_reread_optional(app, env, added, changed, removed):
    """Re-read the pages with optional entries: the set of pages may change."""
    return [
        doc
        for doc in env.found_docs
        if (path := Path(env.doc2path(doc))).suffix == ".rst"
        and ".. optional::" in path.read_text(encoding="utf-8")
    ]


_REQUEST_METHOD = re.compile(r"^set_\w+_request$")


def _skip_member(app, what, name, obj, skip, options):
    """Document only the members skcopula defines.

    Methods inherited from scikit-learn (``get_params``, ``set_output``, the
    generated ``set_*_request`` setters) and from Python's builtins are
    documented by their own projects; their docstrings refer to pages of
    those projects.
    """
    if _REQUEST_METHOD.match(name):
        return True
    if what in ("class", "exception"):
        module = getattr(obj, "__module__", None)
        if module is None:
            module = getattr(getattr(obj, "__objclass__", None), "__module__", None)
        if module is not None and not module.startswith("skcopula"):
            return True
    return skip


def _own_object(dotted):
    """The object that the dotted ``skcopula...`` name names, or None."""
    import importlib

    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        try:
            for attr in parts[cut:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return None
        return obj
    return None


_DOCUMENTED = {}


def _documented_names(env):
    """``id(object) -> documented name`` for the package's documented names.

    Filled once per build process, when the first reference is resolved (all
    pages have been read by then); kept out of ``env``, which is pickled.
    """
    if not _DOCUMENTED:
        for name in sorted(env.get_domain("py").objects, key=len):
            if name.startswith("skcopula."):
                obj = _own_object(name)
                if obj is not None:
                    _DOCUMENTED.setdefault(id(obj), name)
    return _DOCUMENTED


def _resolve_own_names(app, env, node, contnode):
    """Resolve a reference to one of the package's names by what it imports.

    Docstrings name an object where it is imported from
    (``skcopula.CopulaRecognizer``) or by its short name inside its own
    module (``spearman_matrix`` in ``skcopula.dependence``); the API page
    documents it once, under the module that defines it. The reference goes
    to that page when the name imports to the documented object; a name that
    imports to nothing documented stays a warning (``nitpicky``), and so
    does a short name that two documented names end in.
    """
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "").lstrip("~.")
    module = node.get("py:module") or ""
    candidates = [target]
    parts = module.split(".")
    candidates += [".".join(parts[:cut] + [target]) for cut in range(len(parts), 0, -1)]
    candidates.append(f"skcopula.{target}")
    documented = _documented_names(env)
    for candidate in candidates:
        if not candidate.startswith("skcopula"):
            continue
        obj = _own_object(candidate)
        if obj is None:
            continue
        if inspect.ismodule(obj):
            # A module is a section of the API page.
            return env.get_domain("std").resolve_xref(
                env,
                node["refdoc"],
                app.builder,
                "ref",
                "api-" + obj.__name__.replace(".", "-"),
                node,
                contnode,
            )
        name = documented.get(id(obj))
        if name is None and "." in candidate:
            # A method made on access (scikit-learn's available_if) is a new
            # object each time: go through its class.
            parent, _, attr = candidate.rpartition(".")
            owner = documented.get(id(_own_object(parent)))
            if owner is not None and f"{owner}.{attr}" in env.get_domain("py").objects:
                name = f"{owner}.{attr}"
        if name is not None:
            return env.get_domain("py").resolve_xref(
                env, node["refdoc"], app.builder, "obj", name, node, contnode
            )
    # A short name without a module around it (the summaries of the API
    # page's tables): the one documented name of the package ending in it.
    if "." not in target:
        names = {n for n in documented.values() if n.rsplit(".", 1)[-1] == target}
        if len(names) > 1:
            # A function of a module wins over methods of the same name.
            names = {
                n for n in names if inspect.ismodule(_own_object(n.rsplit(".", 1)[0]))
            }
        if len(names) == 1:
            return env.get_domain("py").resolve_xref(
                env, node["refdoc"], app.builder, "obj", names.pop(), node, contnode
            )
    return None


def setup(app):
    app.connect("missing-reference", _resolve_own_names)
    app.connect("source-read", _optional_pages)
    app.connect("env-get-outdated", _always_reread_optional)
    app.connect("autodoc-skip-member", _skip_member)
    app.connect("autodoc-process-docstring", _escape_fitted_names)
