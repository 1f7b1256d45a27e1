"""Mesh, mesh-sequence and animation I/O (trimesh underneath)."""

from pano4d.io.animation import Animation, load_animation, save_animation, validate_animation
from pano4d.io.mesh import (
    MESH_SUFFIXES,
    ColorWarning,
    Mesh,
    Sequence,
    UnitsWarning,
    list_mesh_files,
    load_mesh,
    load_sequence,
    save_mesh,
    save_sequence,
    save_textured_obj,
    validate_mesh,
)

__all__ = [
    "Animation",
    "load_animation",
    "save_animation",
    "validate_animation",
    "MESH_SUFFIXES",
    "ColorWarning",
    "Mesh",
    "Sequence",
    "UnitsWarning",
    "list_mesh_files",
    "load_mesh",
    "load_sequence",
    "save_mesh",
    "save_sequence",
    "save_textured_obj",
    "validate_mesh",
]
