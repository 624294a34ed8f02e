"""Datasets: a synthetic glove generator, readers and public-archive fetchers."""

from ._generator import CHANNELS, GRASPS, IN_HAND_MANIPULATIONS, make_hand_motions

__all__ = ["CHANNELS", "GRASPS", "IN_HAND_MANIPULATIONS", "make_hand_motions"]
