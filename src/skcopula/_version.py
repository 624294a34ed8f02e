"""The version of skcopula, in one place (read by the build and the pickles)."""

__version__ = "0.2.0"
