"""Datasets: a synthetic glove generator, whole-recording streams, readers and
public-archive fetchers."""

from ._annotations import read_annotated_recording, read_events
from ._fetchers import UEA_BASE_URL, fetch_uea, get_data_home
from ._generator import CHANNELS, GRASPS, IN_HAND_MANIPULATIONS, make_hand_motions
from ._loading import READING_OPTIONS, load_dataset
from ._recordings import read_recordings
from ._streams import make_stream
from ._trials import read_trials
from ._ts import read_ts

__all__ = [
    "CHANNELS",
    "GRASPS",
    "IN_HAND_MANIPULATIONS",
    "READING_OPTIONS",
    "UEA_BASE_URL",
    "fetch_uea",
    "get_data_home",
    "load_dataset",
    "make_hand_motions",
    "make_stream",
    "read_annotated_recording",
    "read_events",
    "read_recordings",
    "read_trials",
    "read_ts",
]
