"""Scores of recognised motions and of spotted events.

Two families, each in its own private module and re-exported here:

* the recognition and open-set metrics of classified motions and their
  scorers (:func:`recognition_rate`, :func:`open_set_accuracy`,
  :func:`unknown_auroc`, :func:`unknown_score`, :func:`make_open_set_scorer`
  and the ``*_scorer`` objects), in ``skcopula.metrics._recognition``; a
  rejected motion (one predicted as the estimator's unknown label) counts
  as wrong;
* the event metrics of whole recordings (:func:`match_events`,
  :func:`event_scores`, :func:`false_alarms_per_minute`,
  :func:`spotting_report`, :func:`event_f1_scorer` ...), in
  ``skcopula.metrics._events``.

The recognition metrics were in :mod:`skcopula.model_selection` before;
they are re-exported there for one release.
"""

from ._events import (
    event_f1_scorer,
    event_scores,
    events_to_frames,
    false_alarms_per_minute,
    frame_accuracy,
    match_events,
    mean_delay,
    novel_detection_rate,
    spotting_report,
)
from ._recognition import (
    known_rejection_rate,
    known_rejection_rate_scorer,
    make_open_set_scorer,
    open_set_accuracy,
    open_set_accuracy_scorer,
    recognised_accuracy,
    recognised_accuracy_scorer,
    recognition_rate,
    recognition_rate_scorer,
    rejection_rate,
    rejection_rate_scorer,
    unknown_auroc,
    unknown_auroc_scorer,
    unknown_rejection_at,
    unknown_rejection_at_scorer,
    unknown_rejection_rate,
    unknown_rejection_rate_scorer,
    unknown_score,
)

__all__ = [
    "event_f1_scorer",
    "event_scores",
    "events_to_frames",
    "false_alarms_per_minute",
    "frame_accuracy",
    "known_rejection_rate",
    "known_rejection_rate_scorer",
    "make_open_set_scorer",
    "match_events",
    "mean_delay",
    "novel_detection_rate",
    "open_set_accuracy",
    "open_set_accuracy_scorer",
    "recognised_accuracy",
    "recognised_accuracy_scorer",
    "recognition_rate",
    "recognition_rate_scorer",
    "rejection_rate",
    "rejection_rate_scorer",
    "spotting_report",
    "unknown_auroc",
    "unknown_auroc_scorer",
    "unknown_rejection_at",
    "unknown_rejection_at_scorer",
    "unknown_rejection_rate",
    "unknown_rejection_rate_scorer",
    "unknown_score",
]
