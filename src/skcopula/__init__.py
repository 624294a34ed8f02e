"""skcopula: hand-motion recognition with empirical copulas, scikit-learn style.

The paper's method (a template of pairwise Spearman's rho per class, nearest
template under a t-norm distance) is :class:`CopulaTemplateClassifier`; its
pre-processing is :class:`LowPassResampler`.
"""

__version__ = "0.1.0"

from .classification import CopulaTemplateClassifier
from .dependence import dependence_matrix, spearman_matrix
from .preprocessing import LowPassResampler

__all__ = [
    "CopulaTemplateClassifier",
    "LowPassResampler",
    "__version__",
    "dependence_matrix",
    "spearman_matrix",
]
