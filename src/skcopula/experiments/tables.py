"""The comparison table: one row per method, as Markdown.

The table reports, per method, the recognition rate (mean +- sample standard
deviation, ``ddof=1``, over the folds of every repeat) at the method's best number of
re-sampled points and at the paper's ``k = 15`` (the value Section IV.B
quotes for the modelling time of Fig. 9), with the modelling (fit) and
recognition (predict) time per fold at that ``k``.
"""

import numpy as np
import pandas as pd

__all__ = ["PAPER_K", "markdown_table", "reference_k", "summarize"]

#: The number of re-sampled points the paper quotes (Section IV.B, Fig. 9).
PAPER_K = 15


def reference_k(ks, paper_k=PAPER_K):
    """The swept k nearest to the paper's (the smaller one on a tie).

    Parameters
    ----------
    ks : array-like of int
        The swept numbers of re-sampled points.
    paper_k : int, default=15

    Returns
    -------
    k : int

    Examples
    --------
    >>> from skcopula.experiments.tables import reference_k
    >>> reference_k([5, 10, 15, 20]), reference_k([4, 8, 12, 18])
    (15, 12)
    """
    ks = np.unique(np.asarray(ks, dtype=int))
    return int(ks[np.argmin(np.abs(ks - paper_k))])


def summarize(results, *, paper_k=PAPER_K):
    """Summarise tidy per-fold results into one row per method.

    Parameters
    ----------
    results : DataFrame
        Columns ``method``, ``k``, ``rate``, ``fit_s``, ``predict_s`` (one
        row per fold), as ``BenchmarkResult.results``.
    paper_k : int, default=15
        The reference k; the nearest swept k is used (see
        ``reference_k``).

    Returns
    -------
    summary : DataFrame
        Indexed by method, in the order of first appearance, with columns
        ``best_k``, ``best_mean``, ``best_std``, ``ref_k``, ``ref_mean``,
        ``ref_std``, ``fit_s`` and ``predict_s`` (mean per fold at ``ref_k``).
        The best k is the smallest k of the highest mean rate; failed folds
        (NaN rates) are left out of the means.

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.experiments.tables import summarize
    >>> df = pd.DataFrame({"method": ["A"] * 4, "k": [5, 5, 15, 15],
    ...                    "rate": [0.5, 0.7, 0.9, 0.9],
    ...                    "fit_s": [1.0, 1.0, 2.0, 2.0], "predict_s": 0.1})
    >>> row = summarize(df).loc["A"]
    >>> int(row.best_k), float(row.best_mean), int(row.ref_k), float(row.fit_s)
    (15, 0.9, 15, 2.0)
    """
    rows = {}
    ref = reference_k(results["k"], paper_k)
    for method, df in results.groupby("method", sort=False):
        rates = df.groupby("k")["rate"]
        by_k = pd.DataFrame({"mean": rates.mean(), "std": rates.std(ddof=1)})
        failed = by_k["mean"].isna().all()  # failed at every k: report NaN
        best = ref if failed else int(by_k["mean"].idxmax())
        at_ref = df[df["k"] == ref]
        rows[method] = {
            "best_k": best,
            "best_mean": float(by_k.loc[best, "mean"]),
            "best_std": float(by_k.loc[best, "std"]),
            "ref_k": ref,
            "ref_mean": float(at_ref["rate"].mean()),
            "ref_std": float(at_ref["rate"].std(ddof=1)),
            "fit_s": float(at_ref["fit_s"].mean()),
            "predict_s": float(at_ref["predict_s"].mean()),
        }
    return pd.DataFrame.from_dict(rows, orient="index")


def _pct(mean, std):
    if np.isnan(mean):
        return "failed"
    std = 0.0 if np.isnan(std) else std
    return f"{100 * mean:.1f} ± {100 * std:.1f}"


def _seconds(value):
    return "-" if np.isnan(value) else f"{value:.3f}"


def markdown_table(summary, *, caption=None):
    """Format a :func:`summarize` table as Markdown.

    Parameters
    ----------
    summary : DataFrame
        The output of :func:`summarize`.
    caption : str, default=None
        A line printed above the table.

    Returns
    -------
    text : str
        Rates in percent, times in seconds.

    Examples
    --------
    >>> import pandas as pd
    >>> from skcopula.experiments.tables import markdown_table, summarize
    >>> df = pd.DataFrame({"method": ["EC", "EC"], "k": [15, 15],
    ...                    "rate": [0.8, 1.0], "fit_s": 0.01, "predict_s": 0.02})
    >>> print(markdown_table(summarize(df)))
    | method | best k | rate at best k (%) | rate at k=15 (%) | fit at k=15 (s) | predict at k=15 (s) |
    |---|---:|---:|---:|---:|---:|
    | EC | 15 | 90.0 ± 14.1 | 90.0 ± 14.1 | 0.010 | 0.020 |
    """
    ref = int(summary["ref_k"].iloc[0]) if len(summary) else PAPER_K
    lines = [] if caption is None else [caption, ""]
    lines.append(
        f"| method | best k | rate at best k (%) | rate at k={ref} (%) "
        f"| fit at k={ref} (s) | predict at k={ref} (s) |"
    )
    lines.append("|---|---:|---:|---:|---:|---:|")
    for method, row in summary.iterrows():
        lines.append(
            f"| {method} | {int(row.best_k)} | {_pct(row.best_mean, row.best_std)} "
            f"| {_pct(row.ref_mean, row.ref_std)} | {_seconds(row.fit_s)} "
            f"| {_seconds(row.predict_s)} |"
        )
    return "\n".join(lines)
