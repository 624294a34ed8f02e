"""Warnings raised by skcopula."""

__all__ = ["SkcopulaWarning", "DegenerateModelWarning"]


class SkcopulaWarning(UserWarning):
    """Base class of every warning that skcopula itself raises."""


class DegenerateModelWarning(SkcopulaWarning, RuntimeWarning):
    """A per-class model had to fall back to a degenerate but finite solution.

    Raised, for example, when a class has too few frames for the requested
    number of mixture components or hidden states.
    """
