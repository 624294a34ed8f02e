"""skcopula: hand-motion recognition with empirical copulas, scikit-learn style.

The paper's method (a template of pairwise Spearman's rho per class, nearest
template under a t-norm distance) is :class:`CopulaTemplateClassifier`; its
pre-processing is :class:`LowPassResampler`. Beyond the paper, pieces with one
job each compose: :class:`CopulaMatrices` and :class:`MarginalQuantiles`
(motions to stacks of blocks), :class:`NearestTemplate` (nearest template of
the stacks), :class:`DistanceFusion` (a sum of template distances) and
:class:`OpenSetClassifier` (rejection at a stated false-rejection rate).
:class:`MotionSpotter` finds the motions of a whole recording.
:class:`CopulaRecognizer` is the recommended recogniser built from copula
views. The paper's baselines are
:class:`TimeClusteringClassifier`, :class:`GMMSequenceClassifier` and
:class:`HMMSequenceClassifier`; its protocol is
:class:`~skcopula.model_selection.InvertedStratifiedKFold`.
"""

# Submodules reachable as attributes (``skcopula.datasets.make_hand_motions``).
from . import convert as convert
from . import datasets as datasets
from . import dependence as dependence
from . import metrics as metrics
from . import model_selection as model_selection
from ._segments import pyramid_weights
from ._version import __version__
from .baselines import (
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    TimeClusteringClassifier,
)
from .classification import CopulaTemplateClassifier
from .dependence import dependence_matrix, spearman_matrix
from .features import DependenceFeatures
from .fusion import DistanceFusion
from .matrices import CopulaMatrices, MarginalQuantiles
from .model_selection import InvertedStratifiedKFold
from .nearest import NearestTemplate
from .preprocessing import LowPassResampler
from .recognizer import CopulaRecognizer
from .rejection import OpenSetClassifier
from .spotting import MotionSpotter
from .streaming import StreamingRecognizer

__all__ = [
    "CopulaMatrices",
    "CopulaRecognizer",
    "CopulaTemplateClassifier",
    "DependenceFeatures",
    "DistanceFusion",
    "GMMSequenceClassifier",
    "HMMSequenceClassifier",
    "InvertedStratifiedKFold",
    "LowPassResampler",
    "MarginalQuantiles",
    "MotionSpotter",
    "NearestTemplate",
    "OpenSetClassifier",
    "StreamingRecognizer",
    "TimeClusteringClassifier",
    "__version__",
    "dependence_matrix",
    "pyramid_weights",
    "spearman_matrix",
]
