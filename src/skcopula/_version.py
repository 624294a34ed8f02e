"""The version of skcopula, in one place (read by the build and the pickles).

Between releases it is a development version of the next one (PEP 440
``X.Y.Z.devN``, e.g. ``0.3.0.dev0`` after 0.2.0), so that a model saved by
unreleased code is never stamped with the release before it.
"""

__version__ = "0.3.0.dev0"
