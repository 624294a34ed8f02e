"""Tests of the documentation: docstrings of the public API and the API page."""

import importlib
import importlib.util
import inspect
import pkgutil
import re
import textwrap
from pathlib import Path

import pytest

import skcopula

DOCS = Path(__file__).resolve().parents[1] / "docs"
API_PAGE = DOCS / "api.rst"

# The experiments package is checked through its package-level names (the
# ones on the API page); its submodules (command line, runner, plots, tables,
# registry) are implementation and not walked separately.
_NOT_API = ("skcopula.__main__", "skcopula.experiments.")


def _public_modules():
    names = ["skcopula"]
    for info in pkgutil.walk_packages(skcopula.__path__, "skcopula."):
        parts = info.name.split(".")
        if any(p.startswith("_") for p in parts) or info.name.startswith(_NOT_API):
            continue
        names.append(info.name)
    return names


def _public_names():
    pairs = []
    for module_name in _public_modules():
        module = importlib.import_module(module_name)
        for name in getattr(module, "__all__", ()):
            if not name.startswith("__"):
                pairs.append((module_name, name))
    return pairs


PUBLIC = _public_names()
CALLABLES = [
    (m, n)
    for m, n in PUBLIC
    if inspect.isclass(getattr(importlib.import_module(m), n))
    or inspect.isfunction(getattr(importlib.import_module(m), n))
]


def _documented_objects():
    """Every object named in an autosummary list of the API page."""
    text = API_PAGE.read_text(encoding="utf-8")
    objects = []
    for dotted in re.findall(r"^[ \t]+(skcopula(?:\.\w+)+)[ \t]*$", text, flags=re.M):
        module_name, _, attr = dotted.rpartition(".")
        module = importlib.import_module(module_name)
        objects.append((dotted, getattr(module, attr)))
    return objects


def _doc(obj):
    docscrape = pytest.importorskip(
        "numpydoc.docscrape", reason="docstrings are parsed with numpydoc (docs extra)"
    )
    if inspect.isclass(obj):
        return docscrape.ClassDoc(obj, config={"show_class_members": False})
    return docscrape.FunctionDoc(obj)


def test_public_modules_found():
    """The walk over the package finds its public modules and names."""
    assert {"skcopula", "skcopula.dependence", "skcopula.model_selection"} <= set(
        _public_modules()
    )
    assert ("skcopula", "CopulaTemplateClassifier") in PUBLIC


def test_api_page_names_resolve():
    """Every name listed on the API page imports."""
    documented = _documented_objects()
    assert len(documented) > 10


@pytest.mark.parametrize(("module_name", "name"), PUBLIC)
def test_api_page_lists_public_name(module_name, name):
    """Every public name appears on the API page (under some public path)."""
    obj = getattr(importlib.import_module(module_name), name)
    listed = [dotted for dotted, o in _documented_objects() if o is obj]
    assert listed, f"{module_name}.{name} is not listed in docs/api.rst"


@pytest.mark.parametrize(("module_name", "name"), CALLABLES)
def test_docstring_numpydoc_sections(module_name, name):
    """Public classes and functions have numpydoc Parameters/Returns/Examples."""
    obj = getattr(importlib.import_module(module_name), name)
    doc = _doc(obj)
    missing = []
    if not doc["Summary"]:
        missing.append("a summary line")
    if not doc["Examples"] and not (issubclass_warning(obj) or is_record(obj)):
        missing.append("Examples")
    if inspect.isfunction(obj):
        has_params = any(
            p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
            for p in inspect.signature(obj).parameters.values()
        )
        if has_params and not doc["Parameters"]:
            missing.append("Parameters")
        if not (doc["Returns"] or doc["Yields"]):
            missing.append("Returns")
    elif is_record(obj):
        if list(obj._fields) != [a.name for a in doc["Attributes"]]:
            missing.append("Attributes naming its fields in order")
    elif not issubclass_warning(obj):
        init_params = [
            p
            for p in inspect.signature(obj).parameters.values()
            if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
        ]
        if init_params and not doc["Parameters"]:
            missing.append("Parameters")
    assert not missing, f"{module_name}.{name} lacks {', '.join(missing)}"


def issubclass_warning(obj):
    """Warning classes are documented by a summary alone."""
    return inspect.isclass(obj) and issubclass(obj, Warning)


def is_record(obj):
    """Named tuples of results document their fields as Attributes."""
    return inspect.isclass(obj) and issubclass(obj, tuple) and hasattr(obj, "_fields")


@pytest.mark.parametrize(("module_name", "name"), CALLABLES)
def test_docstring_parameters_match_signature(module_name, name):
    """The documented parameters are the signature's, in order."""
    obj = getattr(importlib.import_module(module_name), name)
    if issubclass_warning(obj) or is_record(obj):
        return
    doc = _doc(obj)
    signature = inspect.signature(obj)
    expected = [
        p.name
        for p in signature.parameters.values()
        if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]
    documented = []
    for param in doc["Parameters"]:
        documented.extend(n.strip() for n in param.name.split(","))
    if not expected and not documented:
        return
    assert documented == expected, (
        f"{module_name}.{name}: docstring documents {documented}, signature has "
        f"{expected}"
    )


def test_optional_pages_exist_when_listed():
    """Every page the site's toctrees name explicitly exists."""
    missing = []
    for page in DOCS.rglob("*.rst"):
        if any(
            part.startswith(("_", "auto_examples", "gen_modules"))
            for part in page.relative_to(DOCS).parts
        ):
            continue
        text = page.read_text(encoding="utf-8")
        for block in re.findall(r"\.\. toctree::\n((?:[ \t]+.*\n|\n)+)", text):
            for line in block.splitlines():
                entry = line.strip()
                if not entry or entry.startswith((":", "..")):
                    continue
                base = DOCS if entry.startswith("/") else page.parent
                target = base / entry.lstrip("/")
                if entry.startswith("auto_examples") or entry.startswith(
                    "../auto_examples"
                ):
                    continue
                if not any(target.with_suffix(s).is_file() for s in (".rst", ".md")):
                    missing.append(f"{page.relative_to(DOCS)}: {entry}")
    assert not missing, missing


def _code_blocks(page):
    text = (DOCS / page).read_text(encoding="utf-8")
    blocks = re.findall(r"\.\. code-block:: python\n\n((?:[ \t]+.*\n|\n)+)", text)
    return [textwrap.dedent(b) for b in blocks]


@pytest.mark.slow
def test_getting_started_example_runs(capsys):
    """The first example of the getting-started page runs and prints a rate."""
    example = _code_blocks("getting_started.rst")[0]
    exec(compile(example, "getting_started.rst", "exec"), {})
    printed = capsys.readouterr().out
    rate = float(re.search(r"recognition rate ([\d.]+)%", printed).group(1))
    assert 30 < rate <= 100  # chance is 1 in 13


@pytest.mark.parametrize(
    "page",
    sorted(
        str(p.relative_to(DOCS))
        for p in DOCS.glob("**/*.rst")
        if ">>> " in p.read_text(encoding="utf-8")
        and not p.relative_to(DOCS).parts[0].startswith(("_", "auto_", "gen_"))
    ),
)
def test_docs_page_doctests(page):
    """The interactive examples of the documentation pages give their output."""
    import doctest

    result = doctest.testfile(
        str(DOCS / page),
        module_relative=False,
        optionflags=doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS,
    )
    assert result.failed == 0


@pytest.mark.parametrize(
    "page",
    sorted(
        str(p.relative_to(DOCS))
        for p in DOCS.glob("**/*.rst")
        if ".. code-block:: python" in p.read_text(encoding="utf-8")
        and not p.relative_to(DOCS).parts[0].startswith(("_", "auto_", "gen_"))
    ),
)
def test_docs_page_code_compiles(page):
    """Every Python example of the documentation pages is valid Python."""
    for k, block in enumerate(_code_blocks(page)):
        compile(block, f"{page}, block {k + 1}", "exec")


def test_api_page_names_top_level_imports():
    """The API page's list of top-level imports is the package's ``__all__``."""
    text = API_PAGE.read_text(encoding="utf-8")
    listed = re.search(r"``from skcopula import ([^`]+)``", text).group(1)
    names = {n.strip() for n in listed.replace("\n", " ").split(",")}
    assert names == set(skcopula.__all__) - {"__version__"}


# -- The site loads nothing from the network ---------------------------------


def _offline_checker():
    """The checker that docs/build.sh runs on the built site."""
    spec = importlib.util.spec_from_file_location(
        "check_offline", DOCS / "check_offline.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _site(tmp_path, pages):
    for name, text in pages.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return tmp_path


def test_offline_check_flags_remote_script(tmp_path):
    """A page loading a script from a CDN is reported with its file and URL."""
    check = _offline_checker()
    url = "https://cdn.jsdelivr.net/npm/mathjax@4/tex-mml-chtml.js"
    site = _site(tmp_path, {"a/page.html": f'<script defer src="{url}"></script>'})
    problems, n_files = check.check_site(site)
    assert problems == [f"a/page.html: <script src> {url} (remote)"]
    assert n_files == 1


@pytest.mark.parametrize(
    "html",
    [
        '<link rel="stylesheet" href="https://fonts.example.org/css?family=Lato">',
        '<link rel="preload" as="font" href="//fonts.example.org/lato.woff2">',
        '<link rel="icon" href="http://example.org/favicon.ico">',
        "<style>@import 'https://fonts.example.org/lato.css';</style>",
        '<div style="background: url(https://example.org/bg.png)"></div>',
        '<img src="x.png" srcset="x.png 1x, https://example.org/x2.png 2x">',
        '<iframe src="https://example.org/embed"></iframe>',
        "<script>window.MathJax = {loader: {paths: {mathjax: '//cdn.example.org/mj'}}}"
        "</script>",
    ],
)
def test_offline_check_flags_remote_stylesheet_font_image(tmp_path, html):
    """Stylesheets, fonts, icons, images and frames from a host are reported."""
    check = _offline_checker()
    site = _site(tmp_path, {"page.html": html, "x.png": ""})
    problems, _ = check.check_site(site)
    assert len(problems) == 1
    assert problems[0].startswith("page.html: ")
    assert problems[0].endswith("(remote)")


def test_offline_check_flags_remote_font_in_stylesheet(tmp_path):
    """A stylesheet of the site whose font comes from a host is reported."""
    check = _offline_checker()
    css = "@font-face { src: url('https://fonts.example.org/lato.woff2'); }"
    site = _site(tmp_path, {"index.html": "<p>text</p>", "_static/theme.css": css})
    problems, _ = check.check_site(site)
    assert problems == [
        "_static/theme.css: url() https://fonts.example.org/lato.woff2 (remote)"
    ]


def test_offline_check_accepts_links_and_bundled_files(tmp_path):
    """Links to follow, navigation links and bundled files are not problems."""
    check = _offline_checker()
    page = (
        '<a href="https://www.sphinx-doc.org/">Sphinx</a>'
        '<link rel="canonical" href="https://example.org/page.html">'
        '<link rel="stylesheet" href="_static/theme.css?digest=1">'
        '<script src="_static/mathjax/tex-chtml.js"></script>'
        '<img src="data:image/png;base64,AAAA">'
    )
    site = _site(
        tmp_path,
        {
            "page.html": page,
            "_static/theme.css": "a { background: url(img/bg.png) } b { fill: url(#g) }",
            "_static/img/bg.png": "",
            "_static/mathjax/tex-chtml.js": "",
            "_static/webpack-macros.html": "<script src=\"{{ pathto('x') }}\">",
        },
    )
    assert check.check_site(site) == ([], 2)


def test_offline_check_flags_missing_bundled_script(tmp_path):
    """A local script that is not in the site is reported as missing."""
    check = _offline_checker()
    site = _site(
        tmp_path, {"page.html": '<script src="_static/mathjax/tex-chtml.js"></script>'}
    )
    assert check.check_site(site)[0] == [
        "page.html: <script src> _static/mathjax/tex-chtml.js (missing)"
    ]


def test_offline_check_main_exit_status(tmp_path, capsys):
    """The command exits 1 on a remote load, 0 on a clean site, 2 on bad usage."""
    check = _offline_checker()
    bad = _site(tmp_path / "bad", {"index.html": '<script src="//h/x.js"></script>'})
    good = _site(tmp_path / "good", {"index.html": "<p>text</p>"})
    assert check.main([str(bad)]) == 1
    assert "index.html: <script src> //h/x.js (remote)" in capsys.readouterr().err
    assert check.main([str(good)]) == 0
    assert check.main([str(tmp_path / "absent")]) == 2
    assert check.main([str(tmp_path)]) == 2  # no page at the top


def test_offline_check_doctests():
    """The examples of the checker's docstrings give their output."""
    import doctest

    result = doctest.testmod(_offline_checker(), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0
    assert result.failed == 0


@pytest.mark.slow
def test_docs_math_builds_offline(tmp_path):
    """A page of equations, built with the site's theme and math settings,
    loads the bundled MathJax and nothing remote."""
    sphinx_cmd = pytest.importorskip(
        "sphinx.cmd.build", reason="builds a page with Sphinx (docs extra)"
    )
    pytest.importorskip("pydata_sphinx_theme", reason="the site's theme (docs extra)")
    import runpy

    conf = runpy.run_path(str(DOCS / "conf.py"))
    for name in conf["extensions"]:
        if name in ("sphinx-mathjax-offline", "myst_parser"):
            pytest.importorskip(name, reason="an extension of the site (docs extra)")
    keep = (
        "html_theme",
        "html_theme_options",
        "mathjax_path",
        "myst_enable_extensions",
    )
    settings = {k: conf[k] for k in keep if k in conf}
    settings["extensions"] = [
        e
        for e in conf["extensions"]
        if e in ("sphinx.ext.mathjax", "sphinx-mathjax-offline", "myst_parser")
    ]
    src = tmp_path / "src"
    src.mkdir()
    (src / "conf.py").write_text(
        "".join(f"{k} = {v!r}\n" for k, v in settings.items()), encoding="utf-8"
    )
    (src / "index.rst").write_text(
        "Math\n====\n\n.. math::\n\n   D_t = \\left(\\sum_{ij} |u_{ij} - p_{ij}|^t"
        "\\right)^{1/t}\n\n.. toctree::\n\n   notes\n",
        encoding="utf-8",
    )
    (src / "notes.md").write_text("# Notes\n\n$$\\rho \\le 1$$\n", encoding="utf-8")
    out = tmp_path / "html"
    status = sphinx_cmd.build_main(["-q", "-W", "-b", "html", str(src), str(out)])
    assert status == 0
    page = (out / "index.html").read_text(encoding="utf-8")
    scripts = re.findall(r'<script[^>]*src="([^"]*mathjax[^"]*)"', page)
    assert scripts, "the page of equations loads no MathJax"
    problems, _ = _offline_checker().check_site(out)
    assert problems == []


# -- The README ----------------------------------------------------------------

README = DOCS.parent / "README.md"


def _table_cell(table, method, column):
    """The cell of a Markdown table in the row of ``method`` under ``column``."""
    rows = [
        [c.strip() for c in line.strip().strip("|").split("|")]
        for line in table.splitlines()
        if line.startswith("|")
    ]
    header = rows[0]
    index = next(k for k, name in enumerate(header) if column in name)
    row = next(r for r in rows[2:] if r[0] == method)
    return row[index]


@pytest.mark.slow
def test_readme_example_matches_benchmark_table(capsys):
    """The README's and getting-started examples print the table's EC rate at k=15."""
    from skcopula.experiments import cli

    text = README.read_text(encoding="utf-8")
    example = re.search(r"```python\n(.*?)```", text, flags=re.S).group(1)
    exec(compile(example, "README.md", "exec"), {})
    printed = capsys.readouterr().out
    rate = re.search(r"recognition rate ([\d.]+)% ± ([\d.]+)%", printed)
    assert rate, printed
    argv = ["benchmark", "--methods", "EC", "--n-points", "15", "--quiet"]
    assert cli.main([*argv, "--n-jobs", "1"]) == 0
    table = capsys.readouterr().out
    assert _table_cell(table, "EC", "rate at k=15") == f"{rate[1]} ± {rate[2]}"
    # The first example of the getting-started page says it prints the same.
    exec(compile(_code_blocks("getting_started.rst")[0], "getting_started", "exec"), {})
    assert rate[0] in capsys.readouterr().out


def test_readme_commands_name_existing_extras():
    """The install commands of the README name extras that pyproject defines."""
    import tomllib

    extras = tomllib.loads(
        (DOCS.parent / "pyproject.toml").read_text(encoding="utf-8")
    )["project"]["optional-dependencies"]
    text = README.read_text(encoding="utf-8")
    named = re.findall(r'pip install (?:-e )?"\.\[([\w,]+)\]"', text)
    assert named
    for group in named:
        assert set(group.split(",")) <= set(extras), group


CHANGELOG = DOCS.parent / "CHANGELOG.md"


def _releases():
    """The CHANGELOG's dated versions, newest first: [(version, date), ...]."""
    text = CHANGELOG.read_text(encoding="utf-8")
    return re.findall(r"^## \[(\d[^\]]*)\] - (\d{4}-\d\d-\d\d)$", text, flags=re.M)


def _unreleased_entries():
    """The entries (list items) of the CHANGELOG's [Unreleased] section."""
    text = CHANGELOG.read_text(encoding="utf-8")
    parts = re.split(r"^## \[Unreleased\]$", text, flags=re.M)
    body = re.split(r"^## \[", parts[1], flags=re.M)[0] if len(parts) > 1 else ""
    return re.findall(r"^- ", body, flags=re.M)


def test_version_is_a_development_version_while_changes_are_unreleased():
    """__version__ is the newest release while [Unreleased] is empty, and a
    development version of a later one (PEP 440 X.Y.Z.devN) once it lists a
    change: code after a release never carries the release's version."""
    from packaging.version import Version

    newest = Version(_releases()[0][0])
    version = Version(skcopula.__version__)
    assert str(version) == skcopula.__version__  # normalised PEP 440
    if _unreleased_entries():
        assert version.is_devrelease, skcopula.__version__
        assert version.release > newest.release, (skcopula.__version__, newest)
    else:
        assert version == newest


def test_citation_matches_package():
    """CITATION.cff names the newest release (its version and date), the one
    the package is or develops after, its license, and LICENSE exists."""
    from packaging.version import Version

    root = DOCS.parent
    citation = (root / "CITATION.cff").read_text(encoding="utf-8")
    assert re.search(r"^cff-version: 1\.2\.0$", citation, flags=re.M)
    version = re.search(r"^version: (.+)$", citation, flags=re.M).group(1)
    released = re.search(r"^date-released: (.+)$", citation, flags=re.M).group(1)
    cited = version.strip("'\"")
    assert (cited, released.strip("'\"")) == _releases()[0]
    assert Version(Version(skcopula.__version__).base_version) >= Version(cited)
    license_id = re.search(r"^license: (.+)$", citation, flags=re.M).group(1)
    pyproject = (root / "pyproject.toml").read_text(encoding="utf-8")
    assert f'license = "{license_id}"' in pyproject
    assert "BSD 3-Clause License" in (root / "LICENSE").read_text(encoding="utf-8")


# -- One definition per protocol name ----------------------------------------

PROTOCOLS_PAGE = DOCS / "user_guide" / "protocols.rst"


def _doc_pages():
    """Every page of the site's sources, the README and the gallery."""
    pages = [
        p
        for p in DOCS.rglob("*")
        if p.suffix in (".rst", ".md")
        and not p.relative_to(DOCS).parts[0].startswith(("_", "auto_", "gen_"))
    ]
    pages.append(DOCS.parent / "README.md")
    pages += sorted((DOCS.parent / "examples").glob("*.py"))
    return sorted(pages)


def _defined_names(section):
    """The names the first column of a table of the protocols page defines."""
    text = PROTOCOLS_PAGE.read_text(encoding="utf-8")
    body = re.split(rf"^{section}\n=+\n", text, flags=re.M)[1]
    body = re.split(r"^\S.*\n=+\n", body, flags=re.M)[0]  # up to the next section
    names = []
    for cell in re.findall(r"^   \* - (.+(?:\n       ``.+)*)$", body, flags=re.M):
        names += re.findall(r"``([^`]+)``", cell)
    return names


def test_protocols_page_defines_each_protocol_name_once():
    """The protocols page defines every protocol and dataset name exactly once."""
    protocols = _defined_names("Protocols")
    datasets = _defined_names("Dataset names")
    assert {"tenth", "tenth-unshuffled", "pooled", "loso"} <= set(protocols)
    assert {"vmg30-31", "vmg30-23"} <= set(datasets)
    for names in (protocols, datasets):
        assert len(names) == len(set(names)), names


def test_no_page_defines_a_protocol_name_again():
    """No page but the protocols page has a definition row of a protocol name."""
    names = _defined_names("Protocols") + _defined_names("Dataset names")
    again = []
    for page in _doc_pages():
        if page == PROTOCOLS_PAGE:
            continue
        text = page.read_text(encoding="utf-8")
        for name in names:
            row = rf"^\| `{re.escape(name)}` \||^\s*\* - ``{re.escape(name)}``\s*$"
            if re.search(row, text, flags=re.M):
                again.append(f"{page.name}: {name}")
    assert not again, again


def _protocol_labels(text):
    """The protocol and dataset names a page uses in tables and commands.

    The rows of every table headed ``| dataset (protocol) |``, the
    ``--protocol`` of every command, and every ``protocol `name` `` or
    ```name` protocol`` of the text.
    """
    labels = []
    for table in re.findall(
        r"^\| dataset \(protocol\) \|.*\n((?:\|.*\n)+)", text, flags=re.M
    ):
        for dataset, protocol in re.findall(
            r"^\| ([\w-]+) \(([\w -]+)\) \|", table, flags=re.M
        ):
            labels += [("dataset", dataset), ("protocol", protocol)]
    labels += [("protocol", p) for p in re.findall(r"--protocol[ =](\w+)", text)]
    labels += [
        ("protocol", p)
        for pair in re.findall(r"protocol `+([\w -]+?)`+|`+([\w -]+?)`+ protocol", text)
        for p in pair
        if p
    ]
    return labels


def test_protocol_labels_used_in_the_docs_are_defined():
    """Every protocol or dataset label of a table or a command is defined once."""
    defined = {
        "protocol": set(_defined_names("Protocols")),
        "dataset": set(_defined_names("Dataset names")),
    }
    undefined = []
    used = 0
    for page in _doc_pages():
        for kind, label in _protocol_labels(page.read_text(encoding="utf-8")):
            used += 1
            if label not in defined[kind]:
                undefined.append(f"{page.name}: {kind} {label!r}")
    assert used > 20  # the recogniser's tables and the commands are read
    assert not undefined, undefined


def test_protocol_labels_catch_an_undefined_name():
    """The label reader finds a table row's dataset and protocol."""
    table = "| dataset (protocol) | rate |\n|---|---|\n| vmg30 (tenth) | 1 |\n"
    labels = _protocol_labels(table + "run `--protocol pooled`\n")
    assert labels == [
        ("dataset", "vmg30"),
        ("protocol", "tenth"),
        ("protocol", "pooled"),
    ]


def test_command_line_protocols_are_defined():
    """Every choice of ``benchmark --protocol`` is a defined protocol name."""
    from skcopula.experiments.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command").choices["benchmark"]
    choices = next(a for a in sub._actions if a.dest == "protocol").choices
    assert set(choices) <= set(_defined_names("Protocols"))


# -- Developer paths only in source-checkout steps ---------------------------

_SOURCE_CHECKOUT = (
    # MyST: ":::{admonition} Source checkout" ... ":::"
    re.compile(r"^:::\{admonition\} Source checkout\n.*?^:::$", re.M | re.S),
    # reST: ".. admonition:: Source checkout" and its indented body
    re.compile(r"^\.\. admonition:: Source checkout\n(?:[ \t]+.*\n|\n)+", re.M),
)
DEVELOPER_PATHS = ("../shared", "PYTHONPATH=src")


def _outside_source_checkout(text):
    for pattern in _SOURCE_CHECKOUT:
        text = pattern.sub("", text)
    return text


def test_pages_show_developer_paths_only_in_source_checkout_steps():
    """No page shows ``../shared`` or ``PYTHONPATH=src`` outside a marked step."""
    found = []
    for page in _doc_pages():
        text = _outside_source_checkout(page.read_text(encoding="utf-8"))
        found += [f"{page.name}: {p}" for p in DEVELOPER_PATHS if p in text]
    assert not found, found


def test_source_checkout_marker_keeps_its_body_only():
    """A marked step may show a developer path; the text around it may not."""
    text = (
        "before\n:::{admonition} Source checkout\nPYTHONPATH=src python x.py\n:::\n"
        "after ../shared/data\n"
    )
    kept = _outside_source_checkout(text)
    assert "PYTHONPATH=src" not in kept
    assert "../shared" in kept


# -- API summaries, inventories ----------------------------------------------


def test_api_summaries_end_at_a_sentence_end():
    """No summary of the API tables stops inside a parenthesis such as "(eq."."""
    pytest.importorskip("sphinx", reason="the summaries are Sphinx's (docs extra)")
    import runpy

    from docutils.frontend import get_default_settings
    from docutils.parsers.rst import Parser
    from sphinx.ext import autosummary

    runpy.run_path(str(DOCS / "conf.py"))  # adds the abbreviations it declares
    settings = get_default_settings(Parser)
    cut = []
    for dotted, obj in _documented_objects():
        doc = inspect.getdoc(obj)
        if not doc:
            continue
        summary = autosummary.extract_summary(doc.splitlines(), settings)
        if summary.count("(") != summary.count(")"):
            cut.append(f"{dotted}: {summary}")
    assert not cut, cut


def _inventory_names(path):
    import zlib

    data = path.read_bytes()
    at = 0
    for _ in range(4):
        at = data.index(b"\n", at) + 1
    header = data[:at].decode()
    lines = zlib.decompress(data[at:]).decode().splitlines()
    return header, [line.split(" ", 1)[0] for line in lines]


@pytest.mark.parametrize("project", ["sklearn", "numpy", "scipy", "pandas"])
def test_inventory_names_exist_in_the_installed_package(project):
    """Every name of a shipped inventory is an object of the installed package."""
    module = importlib.import_module(project)
    header, names = _inventory_names(DOCS / "inventories" / f"{project}.inv")
    assert f"# Version: {module.__version__}" in header or "# Version:" in header
    assert len(names) > 100
    missing = []
    for name in names:
        parts = name.split(".")
        for cut in range(len(parts), 0, -1):
            try:
                obj = importlib.import_module(".".join(parts[:cut]))
                break
            except ImportError:
                continue
        try:
            for attr in parts[cut:]:
                obj = getattr(obj, attr)
        except (AttributeError, ImportError):
            missing.append(name)
    assert not missing, missing[:10]


def test_conf_inventories_are_local_files():
    """The docs' intersphinx inventories are files, so the build stays offline."""
    spec = importlib.util.spec_from_file_location(
        "check_offline", DOCS / "check_offline.py"
    )
    check_offline = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(check_offline)
    assert check_offline._conf_inventories(DOCS / "conf.py") == []
    remote = {"numpy": ("https://numpy.org/doc/stable/", None)}
    assert check_offline.remote_inventories(remote)


# -- The own-data journey of the getting-started page -------------------------


def _own_recordings_section():
    text = (DOCS / "getting_started.rst").read_text(encoding="utf-8")
    return text.split(".. _own-recordings:")[1]


def _blocks(text, language):
    blocks = re.findall(rf"\.\. code-block:: {language}\n\n((?:[ \t]+.*\n|\n)+)", text)
    return [textwrap.dedent(b) for b in blocks]


def _write_recordings(root):
    """A subject/class folder of CSV files with a header of channel names."""
    import pandas as pd

    from skcopula.datasets import make_hand_motions

    data = make_hand_motions("grasp", n_subjects=2, n_repeats=5, random_state=0)
    keep = ["large_diameter", "medium_wrap", "lateral_pinch", "tripod"]
    files = []
    for k, (motion, label, subject) in enumerate(
        zip(data.data, data.target, data.groups, strict=True)
    ):
        if label in keep:
            folder = root / f"subject{subject}" / label
            folder.mkdir(parents=True, exist_ok=True)
            path = folder / f"trial{k:03d}.csv"
            pd.DataFrame(motion, columns=data.channel_names).to_csv(path, index=False)
            files.append(path)
    return files, keep


@pytest.mark.slow
def test_getting_started_own_recordings_run_as_written(tmp_path, monkeypatch, capsys):
    """The page's fit / predict / open-set commands and Python run on a folder."""
    import os
    import shlex
    import shutil
    import subprocess
    import sys

    import pandas as pd

    section = _own_recordings_section()
    commands = [
        line
        for block in _blocks(section, "bash")
        for line in block.splitlines()
        if line.strip()
    ]
    assert [c.split()[:2] for c in commands] == [
        ["skcopula", "fit"],
        ["skcopula", "predict"],
        ["skcopula", "fit"],
        ["skcopula", "predict"],
    ]
    assert any("--reject-rate" in c for c in commands)
    files, classes = _write_recordings(tmp_path / "my_recordings")
    (tmp_path / "new").mkdir()
    for k, name in enumerate(sorted(set(re.findall(r"new/(\S+\.csv)", section)))):
        shutil.copy(files[k * 7], tmp_path / "new" / name)
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env["PATH"]
    outputs = []
    for command in commands:
        done = subprocess.run(
            shlex.split(command),
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert done.returncode == 0, (command, done.stderr)
        outputs.append(done.stdout)
    from io import StringIO

    table = pd.read_csv(StringIO(outputs[1]))
    assert list(table.columns) == ["file", "label", "score", "rejected"]
    assert set(table["label"]) <= set(classes)
    written = pd.read_csv(tmp_path / "labels.csv")
    assert list(written.columns) == ["file", "label", "score", "rejected"]
    assert written["rejected"].dtype == bool
    # The Python version of the same journey.
    monkeypatch.chdir(tmp_path)
    (tmp_path / "grasps.skops").unlink()
    (python,) = _blocks(section, "python")
    exec(compile(python, "getting_started.rst", "exec"), {})
    printed = capsys.readouterr().out
    assert "subject/class 40 motions" in printed
    assert re.search(r"recognition rate [\d.]+% ± [\d.]+%", printed)
    assert (tmp_path / "grasps.skops").is_file()


def test_architecture_layer_table_is_the_one_table():
    """docs/architecture.md's layer table is skcopula._layers.LAYERS, row for row."""
    from skcopula._layers import LAYERS

    text = (DOCS / "architecture.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| (\d+)\. (.+?) \| (.+?) \| (.+) \|$", text, re.MULTILINE)
    documented = [
        (
            int(number),
            name,
            tuple(m.strip().strip("`") for m in modules.split(",")),
            owns,
        )
        for number, name, modules, owns in rows
    ]
    assert documented == [tuple(layer) for layer in LAYERS]


def test_architecture_view_example_adds_a_view_in_one_entry(capsys):
    """The architecture page's new view is one VIEW_TABLE entry: the
    recogniser accepts its name, and its columns are the channel ranges of
    the re-sampled motions, divided by their spread in training."""
    import numpy as np

    from skcopula.recognizer import VIEW_TABLE

    text = (DOCS / "architecture.md").read_text(encoding="utf-8")
    section = text.split("**A view of the recogniser**", 1)[1]
    (python,) = re.findall(r"```python\n(.*?)```", section, re.DOTALL)[:1]
    namespace = {}
    try:
        exec(compile(python, "architecture.md", "exec"), namespace)
        model, data = namespace["model"], namespace["data"]
        assert "['range[ch19]' 'range[ch20]']" in capsys.readouterr().out
        views = model.pipeline_["views"]
        columns = views.view_slices_[1]
        Z = views.resampler_.transform(data.data)
        ranges = Z.max(axis=1) - Z.min(axis=1)
        np.testing.assert_allclose(views.scale_[columns], ranges.std(axis=0))
        F = views.transform(data.data)
        np.testing.assert_allclose(F[:, columns], ranges / ranges.std(axis=0))
        assert model.score(data.data, data.target) > 0.5
    finally:
        VIEW_TABLE.pop("range", None)
    assert "range" not in VIEW_TABLE
