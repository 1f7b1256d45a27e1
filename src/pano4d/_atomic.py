"""Atomic file writes: write to a temporary file in the same folder, then rename.

A crash or an error never leaves a half-written output behind.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np


def _umask() -> int:
    """The process's umask (read by setting it and setting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: permissions of every output: what ``open()`` would give under the user's umask (a
#: temporary file from ``mkstemp`` is ``0600``, which a web server or a colleague cannot read)
_MODE = 0o666 & ~_umask()


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; rename it onto ``path`` on success.

    The temporary name keeps the final suffix so that suffix-driven writers
    (trimesh, numpy, PIL) pick the right format; the file gets the permissions the user's
    umask gives a new file.
    """
    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{final.stem}.", suffix=f".tmp{final.suffix}", dir=final.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        os.chmod(tmp_path, _MODE)
        os.replace(tmp_path, final)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp_path.unlink()
        raise


def save_npz(path: str | os.PathLike[str], compressed: bool = True, **arrays: Any) -> None:
    """Write arrays to an ``.npz`` atomically (never pickled: object arrays are refused)."""
    for k, v in arrays.items():
        if np.asarray(v).dtype == object:
            raise TypeError(f"array {k!r} has dtype object; refusing to pickle")
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            (np.savez_compressed if compressed else np.savez)(fh, **arrays)


def load_npz(path: str | os.PathLike[str], keys: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """Read an ``.npz`` without ever unpickling (``allow_pickle=False``): every array, or only
    ``keys`` (the others are not decompressed; a missing key is an :class:`InputError`)."""
    from pano4d.errors import InputError

    p = Path(path)
    if not p.is_file():
        raise InputError("no such file", p)
    try:
        with np.load(p, allow_pickle=False) as z:
            return {k: z[k] for k in (z.files if keys is None else keys)}
    except Exception as exc:  # zipfile.BadZipFile, EOFError, ValueError (pickled data), ...
        raise InputError(f"not a readable .npz file ({exc.__class__.__name__}: {exc})", p) from None


def write_text(path: str | os.PathLike[str], text: str) -> None:
    """Write a text file atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def incomplete_outputs(folder: str | os.PathLike[str]) -> list[str]:
    """Files under a final name (not a dot-named temporary) in ``folder`` (recursively) that are
    not whole: an archive that does not load, a stream that does not decode, JSON that does
    not parse, a page that does not end, a glb whose length is not its header's. Every writer
    of pano4d writes a temporary and renames it, so after any interruption this is empty
    (``tests/test_faults.py`` and ``bench/hardening.py`` check it at several moments)."""
    import json

    from pano4d.codec import decode

    bad = []
    for p in sorted(Path(folder).rglob("*")):
        if not p.is_file() or p.name.startswith("."):
            continue
        try:
            if p.suffix == ".npz":
                with np.load(p) as z:
                    for k in z.files:
                        z[k]
            elif p.suffix == ".p4d":
                decode(p.read_bytes(), source=str(p))
            elif p.suffix == ".json":
                json.loads(p.read_text())
            elif p.suffix == ".html":
                if not p.read_text().rstrip().endswith("</html>"):
                    bad.append(str(p))
            elif p.suffix == ".glb":
                raw = p.read_bytes()
                if len(raw) < 12 or int.from_bytes(raw[8:12], "little") != len(raw):
                    bad.append(str(p))
        except Exception:  # noqa: BLE001 - any failure to read back means the file is not whole
            bad.append(str(p))
    return bad
