"""Error types shared by every stage.

The CLI turns an :class:`InputError` into a one-line message naming the file and the
problem, with a non-zero exit status and no traceback.
"""

from __future__ import annotations

from os import PathLike


class Pano4dError(Exception):
    """Base class of the errors pano4d raises on purpose."""


class InputError(Pano4dError, ValueError):
    """Bad user input: an unreadable file, a degenerate mesh, an invalid parameter.

    Parameters
    ----------
    message
        What is wrong, in a few words.
    path
        The offending file or folder, if any; it leads the message.
    """

    def __init__(self, message: str, path: str | PathLike[str] | None = None) -> None:
        self.path = None if path is None else str(path)
        self.message = message
        super().__init__(f"{self.path}: {message}" if self.path else message)


class UnknownNameError(Pano4dError, KeyError):
    """A name not in a table (a motion, a pose, a degree of freedom, a bone); the message
    lists the known ones. A ``KeyError``, so ``except KeyError`` still catches it."""

    def __str__(self) -> str:  # KeyError would quote the whole message
        return str(self.args[0]) if self.args else ""
