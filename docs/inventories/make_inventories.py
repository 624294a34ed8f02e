"""Write the intersphinx inventories of scikit-learn, NumPy, SciPy and pandas.

Usage (from the repository root, in the environment that builds the docs)::

    python docs/inventories/make_inventories.py

Why this script exists
----------------------
The documentation links into the API references of scikit-learn, NumPy,
SciPy and pandas through Sphinx's intersphinx, which needs each project's
``objects.inv``: the list of its documented names and the page of each. The
site is built without network (``docs/build.sh``; ``docs/check_offline.py``
refuses an inventory given as a URL), so the inventories are files in the
repository, ``docs/inventories/<project>.inv``, written by this script.

The machine that builds the docs reaches package registries only, and no
registry package ships the current upstream ``objects.inv`` of these four
projects (Debian ships old documentation builds of three of them, none of
NumPy). So the inventories are generated here from what is installed:

* the names are the public names of the installed package: the ``__all__``
  of each public module this script lists (or, where a module has no
  ``__all__``, its names not starting with ``_``), and the public methods and
  properties of each public class;
* the page of each name follows the URL scheme that project uses for its
  generated API reference (below, one function each), relative to the base
  URL given in ``docs/conf.py``'s ``intersphinx_mapping``;
* the inventory's version is the installed version, so a reader can tell
  which release the names were read from.

A name outside these schemes (a glossary term, a tutorial section) is not in
the inventories and stays plain text. Rerun the script after upgrading one of
the four packages; the files are deterministic for given versions.
"""

import importlib
import inspect
import sys
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _public(module):
    """``__all__`` and the public names the module itself defines."""
    names = list(getattr(module, "__all__", ()))
    for name in dir(module):
        value = getattr(module, name, None) if not name.startswith("_") else None
        if getattr(value, "__module__", None) == module.__name__ and name not in names:
            names.append(name)
    if not hasattr(module, "__all__"):
        names += [n for n in dir(module) if n not in names]
    return [n for n in names if not n.startswith("_")]


def _members(cls):
    """Public methods and properties that ``cls`` or its bases define."""
    out = []
    for name, value in inspect.getmembers(cls):
        if name.startswith("_"):
            continue
        if isinstance(inspect.getattr_static(cls, name, None), property):
            out.append((name, "py:attribute"))
        elif callable(value):
            out.append((name, "py:method"))
    return out


def _objects(module_names, page, with_members=True):
    """``(name, role, uri)`` for the public classes and functions."""
    rows = {}
    for module_name in module_names:
        module = importlib.import_module(module_name)
        for name in _public(module):
            try:
                obj = getattr(module, name, None)
            except ImportError:  # experimental names need an explicit import
                continue
            if obj is None or inspect.ismodule(obj):
                continue
            full = f"{module_name}.{name}"
            if module_name == "sklearn" and name == "clone":
                continue
            if inspect.isclass(obj):
                role = "py:exception" if issubclass(obj, BaseException) else "py:class"
            elif callable(obj):
                role = "py:function"
            else:
                continue
            uri = page(module_name, name)
            rows.setdefault(full, (role, uri + "#" + full))
            if role == "py:class" and with_members:
                for member, mrole in _members(obj):
                    target = f"{full}.{member}"
                    rows.setdefault(target, (mrole, uri + "#" + target))
    return rows


def sklearn_objects():
    """scikit-learn: ``modules/generated/<module>.<name>.html``."""
    import sklearn

    # The top-level functions (set_config, ...) have pages of their own;
    # clone is documented under sklearn.base, which is walked too.
    modules = ["sklearn"] + [
        f"sklearn.{m}" for m in sklearn.__all__ if not m.startswith("_")
    ]
    modules += [
        "sklearn.base",
        "sklearn.utils",
        "sklearn.utils.validation",
        "sklearn.utils.multiclass",
    ]
    modules = [m for m in modules if _importable(m)]
    return _objects(modules, lambda m, n: f"modules/generated/{m}.{n}.html")


def numpy_objects():
    """NumPy: ``reference/generated/numpy.<name>.html``; the random classes
    and constants have their own pages."""
    rows = _objects(
        ["numpy", "numpy.linalg", "numpy.fft"],
        lambda m, n: f"reference/generated/{m}.{n}.html",
        with_members=False,
    )
    rows["numpy.ndarray"] = (
        "py:class",
        "reference/generated/numpy.ndarray.html#numpy.ndarray",
    )
    for name in ("inf", "nan", "pi", "e", "newaxis"):
        rows[f"numpy.{name}"] = ("py:data", f"reference/constants.html#numpy.{name}")
    rows["numpy.random.RandomState"] = (
        "py:class",
        "reference/random/legacy.html#numpy.random.RandomState",
    )
    rows["numpy.random.Generator"] = (
        "py:class",
        "reference/random/generator.html#numpy.random.Generator",
    )
    rows["numpy.random.default_rng"] = (
        "py:function",
        "reference/random/generator.html#numpy.random.default_rng",
    )
    return rows


def scipy_objects():
    """SciPy: ``reference/generated/scipy.<module>.<name>.html``."""
    modules = [
        "scipy.stats",
        "scipy.signal",
        "scipy.linalg",
        "scipy.special",
        "scipy.spatial",
        "scipy.spatial.distance",
        "scipy.optimize",
        "scipy.interpolate",
        "scipy.sparse",
        "scipy.ndimage",
        "scipy.cluster.vq",
        "scipy.fft",
    ]
    return _objects(
        modules,
        lambda m, n: f"reference/generated/{m}.{n}.html",
        with_members=False,
    )


def pandas_objects():
    """pandas: ``reference/api/pandas.<name>.html``, methods on their own
    page ``reference/api/pandas.<Class>.<method>.html``."""
    import pandas

    rows = {}
    for name in _public(pandas):
        obj = getattr(pandas, name, None)
        if obj is None or inspect.ismodule(obj) or not callable(obj):
            continue
        full = f"pandas.{name}"
        role = "py:class" if inspect.isclass(obj) else "py:function"
        rows[full] = (role, f"reference/api/{full}.html#{full}")
        if inspect.isclass(obj) and name in ("DataFrame", "Series", "Index"):
            for member, mrole in _members(obj):
                target = f"{full}.{member}"
                rows[target] = (mrole, f"reference/api/{target}.html#{target}")
    return rows


def _importable(name):
    try:
        importlib.import_module(name)
    except ImportError:
        return False
    return True


def write_inventory(path, project, version, rows):
    """Write a Sphinx inventory (format version 2) of ``rows``."""
    header = (
        "# Sphinx inventory version 2\n"
        f"# Project: {project}\n"
        f"# Version: {version}\n"
        "# The remainder of this file is compressed using zlib.\n"
    ).encode()
    lines = []
    for name in sorted(rows):
        role, uri = rows[name]
        # "$" abbreviates the name at the end of the URI (the Sphinx format).
        if uri.endswith("#" + name):
            uri = uri[: -len(name)] + "$"
        lines.append(f"{name} {role} 1 {uri} -\n")
    path.write_bytes(header + zlib.compress("".join(lines).encode(), 9))
    return len(lines)


PROJECTS = {
    "sklearn": ("scikit-learn", sklearn_objects),
    "numpy": ("NumPy", numpy_objects),
    "scipy": ("SciPy", scipy_objects),
    "pandas": ("pandas", pandas_objects),
}


def main():
    for key, (project, build) in PROJECTS.items():
        version = importlib.import_module(key).__version__
        count = write_inventory(HERE / f"{key}.inv", project, version, build())
        print(f"{key}.inv: {project} {version}, {count} names")
    return 0


if __name__ == "__main__":
    # Silence the deprecation warnings that walking public names may raise.
    import warnings

    warnings.simplefilter("ignore")
    sys.exit(main())
