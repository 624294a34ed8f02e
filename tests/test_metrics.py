"""Event metrics: known answers worked out by hand from the definitions."""

import numpy as np
import pandas as pd
import pytest

from skcopula.metrics import (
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


def _events(rows, known=None):
    frame = pd.DataFrame(rows, columns=["start", "end", "label"])
    if known is not None:
        frame["known"] = known
    return frame


TRUE = _events([(0, 100, "a"), (200, 300, "b"), (400, 500, "c")])


def test_match_events_needs_label_and_iou():
    """[0,100) vs [20,100): IoU 0.8 matches; [200,300) vs [260,360): IoU 0.25 does not."""
    found = _events([(20, 100, "a"), (260, 360, "b"), (400, 500, "a")])
    assert match_events(TRUE, found).tolist() == [[0, 0]]


def test_match_events_iou_exactly_half_matches():
    """[0,100) vs [0,50): intersection 50, union 100, IoU 0.5 >= 0.5."""
    assert match_events(TRUE, _events([(0, 50, "a")])).tolist() == [[0, 0]]
    assert match_events(TRUE, _events([(0, 49, "a")])).tolist() == []


def test_match_events_one_to_one_best_iou_first():
    """Two found events on one true event: the larger IoU matches, the other not."""
    found = _events([(0, 60, "a"), (0, 90, "a")])  # IoU 0.6 and 0.9
    assert match_events(TRUE, found).tolist() == [[0, 1]]


def test_event_scores_known_answer():
    """2 of 4 found match, 2 of 3 true found: P 0.5, R 2/3, F1 4/7."""
    found = _events([(0, 100, "a"), (200, 290, "b"), (420, 500, "b"), (600, 650, "a")])
    p, r, f1 = event_scores(TRUE, found)
    assert (p, r) == (0.5, 2 / 3)
    assert f1 == pytest.approx(2 * 0.5 * (2 / 3) / (0.5 + 2 / 3))
    assert f1 == pytest.approx(4 / 7)


def test_event_scores_novel_not_in_recall_and_a_hit_on_it_is_false():
    """A never-trained true event leaves recall's denominator; a find on it is a FP."""
    truth = _events([(0, 100, "a"), (200, 300, "z")], known=[True, False])
    found = _events([(0, 100, "a"), (200, 300, "z")])
    assert event_scores(truth, found) == (0.5, 1.0, pytest.approx(2 / 3))


def test_event_scores_empty_conventions():
    """No found event: precision 1, recall 0, F1 0."""
    assert event_scores(TRUE, _events([])) == (1.0, 0.0, 0.0)


def test_false_alarms_per_minute_known_answer():
    """30 000 frames, 300 busy: 29 700 idle frames = 4.95 min at 100 Hz; 2 alarms."""
    found = _events(
        [
            (0, 100, "a"),  # match
            (1000, 1100, "a"),  # on idle: alarm
            (280, 330, "b"),  # 20 of 50 frames busy (60% idle), unmatched: alarm
            (420, 520, "b"),  # 80% busy, unmatched: not an alarm
        ]
    )
    rate = false_alarms_per_minute(TRUE, found, 30_000, frame_rate=100)
    assert rate == pytest.approx(2 / (29_700 / 100 / 60))


def test_novel_detection_rate_known_answer():
    """Two novel motions, one found with IoU 0.5 (any label): 0.5."""
    truth = _events(
        [(0, 100, "a"), (200, 300, "y"), (400, 500, "z")], known=[True, False, False]
    )
    found = _events([(200, 250, "a"), (400, 440, "a")])  # IoU 0.5 and 0.4
    assert novel_detection_rate(truth, found) == 0.5
    assert np.isnan(novel_detection_rate(TRUE, found))


def test_mean_delay_uses_emitted_else_end():
    """Delays 10 and 30 frames: mean 20; without 'emitted' the ends (0 and 0)."""
    found = _events([(0, 100, "a"), (200, 300, "b")])
    assert mean_delay(TRUE, found) == 0.0
    found["emitted"] = [110, 330]
    assert mean_delay(TRUE, found) == 20.0


def test_frame_accuracy_known_answer():
    """10 frames, true a on [2,6), found a on [3,8): frames 2, 6, 7 wrong: 0.7."""
    truth = _events([(2, 6, "a")])
    assert frame_accuracy(truth, _events([(3, 8, "a")]), 10) == pytest.approx(0.7)


def test_frame_accuracy_novel_frames_should_be_silent():
    """A novel true event's frames are right when nothing is found on them."""
    truth = _events([(0, 5, "z")], known=[False])
    assert frame_accuracy(truth, _events([]), 10) == 1.0
    assert frame_accuracy(truth, _events([(0, 5, "a")]), 10) == 0.5


def test_events_to_frames_higher_score_wins_overlap():
    """Frames shared by two events take the label of the larger score."""
    ev = pd.DataFrame(
        {"start": [0, 2], "end": [4, 6], "label": ["a", "b"], "score": [2.0, 1.0]}
    )
    assert events_to_frames(ev, 7, "-").tolist() == ["a"] * 4 + ["b"] * 2 + ["-"]


def test_spotting_report_counts_pool():
    """The report's counts are the matches, found and known true events."""
    found = _events([(0, 100, "a"), (600, 650, "a")])
    report = spotting_report(TRUE, found, 1000)
    assert (report["n_matches"], report["n_found"], report["n_true"]) == (1, 2, 3)
    assert report["false_alarms"] == 1


def test_event_f1_scorer_pools_recordings():
    """Two recordings: 1 match of 1 found and 0 of 1 found, 2 true: F1 0.5."""

    class Fixed:
        def __init__(self, tables):
            self.tables = iter(tables)

        def find_events(self, recording):
            return next(self.tables)

    truth = [_events([(0, 10, "a")]), _events([(0, 10, "b")])]
    spotter = Fixed([_events([(0, 10, "a")]), _events([(50, 60, "b")])])
    assert event_f1_scorer(spotter, [None, None], truth) == pytest.approx(0.5)


@pytest.mark.parametrize(
    "bad, match",
    [
        (pd.DataFrame({"start": [5], "end": [5], "label": ["a"]}), "end=5 <= start=5"),
        (pd.DataFrame({"begin": [0]}), "columns start, end and label"),
    ],
)
def test_metrics_reject_bad_tables(bad, match):
    """A malformed events table gets a ValueError naming the defect."""
    with pytest.raises(ValueError, match=match):
        event_scores(TRUE, bad)


def test_metrics_reject_bad_iou():
    """iou outside (0, 1] is refused."""
    with pytest.raises(ValueError, match="iou must be"):
        event_scores(TRUE, TRUE, iou=0)
