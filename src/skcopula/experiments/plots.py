"""The paper's figures from benchmark results (needs matplotlib, ``plot`` extra).

Every function returns a :class:`matplotlib.figure.Figure` built without
``pyplot`` (no display, no global state), ready for ``fig.savefig``:

- :func:`plot_rates`: recognition rate vs re-sampled points per method
  (the paper's Figs. 7, 8, 10 and 11);
- :func:`plot_fit_times`: modelling time vs re-sampled points (Fig. 9);
- :func:`plot_templates`: the copula templates of a fitted
  :class:`~skcopula.CopulaTemplateClassifier` as heatmaps (Fig. 3);
- :func:`plot_confusion`: a confusion matrix.

matplotlib is imported when a function is called, never at package import.
"""

import numpy as np

__all__ = ["plot_confusion", "plot_fit_times", "plot_rates", "plot_templates"]


def _figure(**kwargs):
    try:
        from matplotlib.figure import Figure
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise ImportError(
            "The figures need matplotlib: pip install 'skcopula[plot]'."
        ) from exc
    return Figure(**kwargs)


def _per_method(results, column):
    """Yield (method, ks, mean, std) of ``column`` over folds, per method."""
    for method, df in results.groupby("method", sort=False):
        stats = df.groupby("k")[column].agg(["mean", "std"]).fillna(0.0)
        yield (
            method,
            stats.index.to_numpy(),
            stats["mean"].to_numpy(),
            stats["std"].to_numpy(),
        )


_MARKERS = "osD^v<>ph*"


def _method_lines(results, column):
    """Per method: (method, ks, mean, std, style), styles distinct for 20 lines.

    Colours come from ``tab10`` (``tab20`` beyond ten methods) and markers
    cycle, so no two methods share both colour and marker.
    """
    from matplotlib import colormaps

    lines = list(_per_method(results, column))
    cmap = colormaps["tab10" if len(lines) <= 10 else "tab20"]
    for i, (method, ks, mean, std) in enumerate(lines):
        style = {"color": cmap(i % cmap.N), "marker": _MARKERS[i % len(_MARKERS)]}
        yield method, ks, mean, std, style


def _finish(fig, ax, n_lines, title):
    """Legend beside the axes when there are many lines; title."""
    if n_lines > 5:
        ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize="small")
        fig.set_size_inches(8.5, 4.5)
    else:
        ax.legend()
    if title:
        ax.set_title(title)


def plot_rates(results, *, title=None):
    """Recognition rate vs number of re-sampled points, one line per method.

    Parameters
    ----------
    results : DataFrame
        Tidy per-fold results (columns ``method``, ``k``, ``rate``).
    title : str, default=None

    Returns
    -------
    fig : matplotlib.figure.Figure
        Mean rate in percent with a band of +- one standard deviation over
        the folds.

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.experiments.plots import plot_rates
    >>> df = pd.DataFrame({"method": "EC", "k": [5, 5, 10, 10],
    ...                    "rate": [0.7, 0.8, 0.9, 0.85]})
    >>> plot_rates(df).axes[0].get_ylabel()
    'recognition rate (%)'
    """
    fig = _figure(figsize=(6, 4), layout="constrained")
    ax = fig.add_subplot()
    lines = list(_method_lines(results, "rate"))
    for method, ks, mean, std, style in lines:
        ax.plot(ks, 100 * mean, label=method, **style)
        if len(lines) <= 5:  # more bands hide the lines
            ax.fill_between(
                ks,
                100 * (mean - std),
                100 * (mean + std),
                alpha=0.15,
                lw=0,
                color=style["color"],
            )
    ax.set_xlabel("re-sampled points k")
    ax.set_ylabel("recognition rate (%)")
    ax.set_ylim(0, 100)
    ax.grid(alpha=0.3)
    _finish(fig, ax, len(lines), title)
    return fig


def plot_fit_times(results, *, title=None):
    """Modelling (fit) time per fold vs number of re-sampled points.

    Parameters
    ----------
    results : DataFrame
        Tidy per-fold results (columns ``method``, ``k``, ``fit_s``).
    title : str, default=None

    Returns
    -------
    fig : matplotlib.figure.Figure
        Mean fit time in seconds, log scale.

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.experiments.plots import plot_fit_times
    >>> df = pd.DataFrame({"method": "EC", "k": [5, 10], "fit_s": [0.01, 0.02]})
    >>> plot_fit_times(df).axes[0].get_yscale()
    'log'
    """
    fig = _figure(figsize=(6, 4), layout="constrained")
    ax = fig.add_subplot()
    lines = list(_method_lines(results, "fit_s"))
    for method, ks, mean, _, style in lines:
        ax.plot(ks, mean, label=method, **style)
    ax.set_xlabel("re-sampled points k")
    ax.set_ylabel("modelling time per fold (s)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    _finish(fig, ax, len(lines), title)
    return fig


def plot_templates(classifier, *, channel_names=None, max_classes=4):
    """Heatmaps of the templates of a fitted copula classifier.

    Parameters
    ----------
    classifier : CopulaTemplateClassifier or Pipeline ending in one
        Fitted; its ``templates_`` are drawn.
    channel_names : list of str, default=None
        Axis labels.
    max_classes : int, default=4
        Number of classes drawn (the first ones of ``classes_``).

    Returns
    -------
    fig : matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula import CopulaTemplateClassifier
    >>> from skcopula.experiments.plots import plot_templates
    >>> rng = np.random.default_rng(0)
    >>> clf = CopulaTemplateClassifier().fit(rng.normal(size=(4, 30, 3)), [0, 0, 1, 1])
    >>> len(plot_templates(clf).axes)
    3
    """
    clf = classifier[-1] if hasattr(classifier, "steps") else classifier
    templates, classes = clf.templates_, clf.classes_
    n = min(max_classes, len(classes))
    fig = _figure(figsize=(3.2 * n + 0.8, 3.4), layout="constrained")
    axes = fig.subplots(1, n, squeeze=False)[0]
    image = None
    for ax, template, label in zip(axes, templates[:n], classes[:n], strict=False):
        image = ax.imshow(template, vmin=-1, vmax=1, cmap="RdBu_r")
        ax.set_title(str(label), fontsize=9)
        if channel_names is not None:
            ticks = np.arange(len(channel_names))
            ax.set_xticks(ticks, channel_names, rotation=90, fontsize=5)
            ax.set_yticks(ticks, channel_names, fontsize=5)
    fig.colorbar(image, ax=list(axes), shrink=0.8, label="Spearman's rho")
    return fig


def plot_confusion(matrix, labels, *, title=None):
    """A confusion matrix with counts, rows = true class.

    Parameters
    ----------
    matrix : ndarray of shape (n_classes, n_classes)
    labels : list of str
    title : str, default=None

    Returns
    -------
    fig : matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.experiments.plots import plot_confusion
    >>> fig = plot_confusion(np.array([[3, 1], [0, 4]]), ["a", "b"])
    >>> fig.axes[0].get_xlabel()
    'predicted'
    """
    matrix = np.asarray(matrix)
    n = len(labels)
    size = max(4.0, 0.35 * n + 2)
    fig = _figure(figsize=(size + 1, size), layout="constrained")
    ax = fig.add_subplot()
    image = ax.imshow(matrix, cmap="Blues")
    ticks = np.arange(n)
    ax.set_xticks(ticks, [str(s) for s in labels], rotation=90, fontsize=7)
    ax.set_yticks(ticks, [str(s) for s in labels], fontsize=7)
    if n <= 25:
        high = matrix.max() / 2 if matrix.size else 0
        for i in range(n):
            for j in range(n):
                if matrix[i, j]:
                    ax.text(
                        j,
                        i,
                        int(matrix[i, j]),
                        ha="center",
                        va="center",
                        fontsize=6,
                        color="white" if matrix[i, j] > high else "black",
                    )
    ax.set_xlabel("predicted")
    ax.set_ylabel("true")
    fig.colorbar(image, ax=ax, shrink=0.8, label="motions")
    if title:
        ax.set_title(title)
    return fig
