"""Access to the DESCR text files shipped with the datasets package."""

from importlib import resources

__all__ = ["load_descr"]


def load_descr(name):
    """Return the text of ``descr/<name>``.

    Examples
    --------
    >>> from skcopula.datasets._descr import load_descr
    >>> load_descr("hand_motions.rst").splitlines()[0]
    'Synthetic CyberGlove hand motions'
    """
    return resources.files(__package__).joinpath("descr", name).read_text("utf-8")
