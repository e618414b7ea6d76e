"""flexarm: rest-to-rest motion planning for a one-link flexible arm, after De Luca & Di Giovanni (2001).

The planner, the modal model and (where they were built) the simulator, the optimal profiles and the
identification of the C++ library, with NumPy arrays in and out. See docs/python.md.
"""

from . import _flexarm
from ._flexarm import *  # noqa: F401,F403 -- the compiled API is the package's API
from ._flexarm import InvalidInput, NumericalLimit, features

__all__ = [name for name in dir(_flexarm) if not name.startswith("_")]
__version__ = _flexarm.__version__

# The exceptions and classes say they are flexarm's, not the extension's.
for _name in __all__:
    _value = getattr(_flexarm, _name)
    if isinstance(_value, type):
        _value.__module__ = "flexarm"
del _name, _value
