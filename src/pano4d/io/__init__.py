"""Mesh and mesh-sequence I/O (trimesh underneath)."""

from pano4d.io.mesh import (
    MESH_SUFFIXES,
    Mesh,
    Sequence,
    UnitsWarning,
    list_mesh_files,
    load_mesh,
    load_sequence,
    save_mesh,
    save_sequence,
    validate_mesh,
)

__all__ = [
    "MESH_SUFFIXES",
    "Mesh",
    "Sequence",
    "UnitsWarning",
    "list_mesh_files",
    "load_mesh",
    "load_sequence",
    "save_mesh",
    "save_sequence",
    "validate_mesh",
]
