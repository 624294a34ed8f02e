"""The layers of the package, in one place.

A module imports modules of its own layer or of lower ones, never of a higher
one. ``tests/test_common.py`` checks the import graph against this table and
``tests/test_docs.py`` checks that the layer table of ``docs/architecture.md``
is this table, row for row, so the two cannot drift apart.
"""

from typing import NamedTuple


class Layer(NamedTuple):
    """One layer: its number, its name, its top-level modules, what it owns."""

    number: int
    name: str
    modules: tuple[str, ...]
    owns: str


LAYERS = (
    Layer(
        0,
        "compat",
        (
            "_version",
            "_layers",
            "_compat",
            "_pipelines",
            "_messages",
            "exceptions",
            "_persistence",
            "_atomic",
            "_memory",
        ),
        "the version and this layer table; every scikit-learn private import and "
        "`MotionInputMixin` (the 3-D input tags); `final_estimator` and "
        "`through_steps` (`_pipelines`: the estimator inside fitted pipelines and "
        "searches); `shown` (`_messages`: values as messages print them); the "
        "warnings; version-stamped pickles; atomic "
        "writes (a unique temporary file, then a rename); the memory available, "
        "and a clear refusal of what cannot fit",
    ),
    Layer(
        1,
        "data contract",
        ("_sequences", "_labels", "convert", "_scores", "_unknown"),
        "the one validator of motions (`check_motions`, `validate_motions`); the "
        "one label check of every estimator (`_labels`: `check_sequence_labels` / "
        "`encode_sequence_labels`); conversions to and from other "
        "conventions; the scores of a fitted classifier to every class "
        "(`score_matrix`, `rejection_matrix`), shared by the rejection and the "
        "metrics; the unknown label of open-set predictions (`_unknown`: "
        "`resolve_unknown_label`, `with_unknown`, `nearest_labels`, "
        "`open_set_correct`; public in `templates`)",
    ),
    Layer(
        2,
        "plain maths",
        (
            "_ranks",
            "dependence",
            "marginals",
            "_segments",
            "_resampling",
            "distances",
            "templates",
            "_covariance",
            "metrics",
        ),
        "centred mid-ranks and the one constant-channel rule (`_ranks`); the "
        "measures (eq. 5-8, Kendall, Gini, Blomqvist, lagged Spearman); "
        "marginal quantiles; segments, velocity and time channels, the block "
        "machinery and the pyramid's block weights (`pyramid_weights`); linear re-sampling of many motions at once (`_resampling`); "
        "the t-norm (eq. 10), eq. 11, the SPD geometry and the one metric "
        "table; templates (eq. 9, Frechet), the closed-form leave-one-out "
        "factor and distances; class "
        "locations of held-out scores, the Ledoit-Wolf weight and one shrunk "
        "covariance shared by the classes (`SharedCovariance`); the metrics "
        "(`metrics._recognition`: recognition and open-set scores of motions and "
        "their scorers; `metrics._events`: the event metrics of whole "
        "recordings)",
    ),
    Layer(
        3,
        "estimators",
        (
            "preprocessing",
            "classification",
            "matrices",
            "nearest",
            "fusion",
            "rejection",
            "features",
            "recognizer",
            "baselines",
        ),
        "`LowPassResampler`; `CopulaTemplateClassifier` (the paper only); "
        "`CopulaMatrices`, `MarginalQuantiles`; `NearestTemplate` and the "
        "template protocol; `DistanceFusion` (`fusion`); `OpenSetClassifier`; `DependenceFeatures`; "
        "`CopulaRecognizer` (the `recognizer` package: its view table, views "
        "transformer, leave-one-out ridge, pooled vote and estimator, a module "
        "each); the paper's baselines",
    ),
    Layer(
        4,
        "glue",
        ("streaming", "spotting", "model_selection", "persistence", "datasets"),
        "live recognition over any classifier of motions (template estimators "
        "from their distances); spotting the motions of whole recordings "
        "(`MotionSpotter`); the paper's splitters (the recognition scores "
        "re-exported from `metrics` for one release); saving models; data sets "
        "and readers",
    ),
    Layer(
        5,
        "experiments",
        ("experiments", "__main__"),
        "the method registry, the benchmark runner, tables, figures and the "
        "command line (`python -m skcopula`)",
    ),
)
