"""How a value prints in a message: numpy scalars as plain Python values."""

import numpy as np

__all__ = ["shown"]


def shown(value):
    """``value`` as a message prints it: numpy scalars as Python values.

    numpy 2 writes the ``repr`` of its scalars with their type
    (``np.float64(0.5)``); a message about a parameter or a label should say
    ``0.5`` whether it came from a list or from ``np.linspace``.

    Parameters
    ----------
    value : object
        Any value.

    Returns
    -------
    value : object
        ``value.item()`` for a numpy scalar, ``value.tolist()`` for an
        array, else ``value`` itself.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._messages import shown
    >>> f"got {shown(np.float64(0.5))!r}, {shown(np.array([1, 2]))!r}"
    'got 0.5, [1, 2]'
    """
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value
