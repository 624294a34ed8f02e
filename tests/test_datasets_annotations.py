"""Tests of read_events and read_annotated_recording (datasets._annotations)."""

import numpy as np
import pytest

from skcopula.datasets import read_annotated_recording, read_events


def test_read_events_sorted_and_typed(tmp_path):
    """Rows come back sorted by start, start and end as integers."""
    path = tmp_path / "ev.csv"
    path.write_text("start,end,label,who\n50,80,b,x\n10,40,a,y\n")
    ev = read_events(path)
    assert ev[["start", "end", "label"]].to_numpy().tolist() == [
        [10, 40, "a"],
        [50, 80, "b"],
    ]
    assert ev.start.dtype == np.int64 and list(ev.columns) == [
        "start",
        "end",
        "label",
        "who",
    ]


@pytest.mark.parametrize(
    "text, match",
    [
        ("begin,end,label\n1,2,a\n", r"missing \['start'\]"),
        ("start,end,label\n1,x,a\n", "line 2: start and end must be integer"),
        ("start,end,label\n1,2,a\n5,5,b\n", "line 3: an event needs 0 <= start < end"),
        ("start,end,label\n1,2,\n", "line 2: the label is empty"),
    ],
)
def test_read_events_errors_name_the_line(tmp_path, text, match):
    """A bad events file gets a ValueError naming the file and the line."""
    path = tmp_path / "ev.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=match):
        read_events(path)


def test_read_annotated_recording_checks_events_inside(tmp_path):
    """An event beyond the recording's frames is refused."""
    (tmp_path / "rec.csv").write_text("".join(f"{i},{i}\n" for i in range(30)))
    (tmp_path / "ev.csv").write_text("start,end,label\n5,31,a\n")
    with pytest.raises(ValueError, match="after the recording's 30 frames"):
        read_annotated_recording(tmp_path / "rec.csv", tmp_path / "ev.csv")
