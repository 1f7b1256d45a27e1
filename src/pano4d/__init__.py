"""pano4d: 4D human capture toolkit.

Pipeline stages, each importable alone::

    io -> synth -> pdm -> net -> match -> track -> codec -> eval

The command line (:mod:`pano4d.cli`) is a thin layer on top.
"""

from pano4d.errors import InputError, Pano4dError

__version__ = "0.1.0"
__all__ = ["InputError", "Pano4dError", "__version__"]
