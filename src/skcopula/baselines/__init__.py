"""The paper's baselines: Time Clustering, GMM and HMM sequence classifiers.

All three fit one generative model per class and share the data contract and
the fit/predict machinery of one private base class.
"""

from .gmm import GMMSequenceClassifier
from .hmm import PAPER_HMM_PARAMS, HMMSequenceClassifier
from .time_clustering import TimeClusteringClassifier

__all__ = [
    "PAPER_HMM_PARAMS",
    "GMMSequenceClassifier",
    "HMMSequenceClassifier",
    "TimeClusteringClassifier",
]
