from __future__ import annotations

import warnings

import numpy as np
import pytest
import trimesh

from pano4d.errors import InputError
from pano4d.io import UnitsWarning, list_mesh_files, load_mesh, load_sequence, save_mesh, save_sequence, validate_mesh
from pano4d.io.mesh import Mesh


@pytest.mark.parametrize("suffix", [".ply", ".obj", ".off", ".glb"])
def test_round_trip_every_format(tmp_path, sphere, suffix):
    p = save_mesh(tmp_path / f"m{suffix}", sphere.vertices, sphere.faces)
    m = load_mesh(p)
    assert m.n_faces == len(sphere.faces)
    # same geometry (glb/obj may reorder nothing here since we never merge)
    assert np.allclose(np.sort(m.vertices, axis=0), np.sort(sphere.vertices, axis=0), atol=1e-5)
    assert m.name == f"m{suffix}"


def test_polygons_are_triangulated(tmp_path):
    (tmp_path / "quad.obj").write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnitsWarning)
        m = load_mesh(tmp_path / "quad.obj")
    assert m.faces.shape == (2, 3)


def test_natural_sort(tmp_path, sphere):
    for i in (10, 2, 1):
        save_mesh(tmp_path / f"frame{i}.ply", sphere.vertices, sphere.faces)
    (tmp_path / "notes.txt").write_text("x")
    assert [p.name for p in list_mesh_files(tmp_path)] == ["frame1.ply", "frame2.ply", "frame10.ply"]
    seq = load_sequence(tmp_path)
    assert len(seq) == 3 and seq.names[-1] == "frame10.ply"


def test_save_sequence_writes_frames(tmp_path, sphere):
    paths = save_sequence(tmp_path / "s", [Mesh(sphere.vertices, sphere.faces)] * 2)
    assert [p.name for p in paths] == ["frame_0000.ply", "frame_0001.ply"]


def test_bad_inputs_name_the_file(tmp_path, sphere):
    with pytest.raises(InputError, match="no such file"):
        load_mesh(tmp_path / "missing.ply")
    (tmp_path / "empty.ply").write_bytes(b"")
    with pytest.raises(InputError, match="empty.ply: file is empty"):
        load_mesh(tmp_path / "empty.ply")
    (tmp_path / "junk.ply").write_bytes(b"ply\nformat nonsense\n\x00\x01garbage")
    with pytest.raises(InputError, match="junk.ply"):
        load_mesh(tmp_path / "junk.ply")
    (tmp_path / "m.stl").write_text("solid")
    with pytest.raises(InputError, match="unsupported mesh format"):
        load_mesh(tmp_path / "m.stl")
    trimesh.PointCloud(sphere.vertices).export(tmp_path / "cloud.ply")
    with pytest.raises(InputError, match="cloud.ply: .*no triangles"):
        load_mesh(tmp_path / "cloud.ply")
    (tmp_path / "nan.obj").write_text("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(InputError, match="nan.obj: .*NaN"):
        load_mesh(tmp_path / "nan.obj")
    (tmp_path / "emptydir").mkdir()
    with pytest.raises(InputError, match="emptydir: folder holds no mesh files"):
        load_sequence(tmp_path / "emptydir")
    with pytest.raises(InputError, match="no such folder"):
        load_sequence(tmp_path / "nowhere")


def test_validate_mesh_errors():
    v = np.zeros((3, 3))
    with pytest.raises(InputError, match="no triangles"):
        validate_mesh(v, np.zeros((0, 3), int))
    with pytest.raises(InputError, match="triangular"):
        validate_mesh(v, np.zeros((1, 4), int))
    with pytest.raises(InputError, match="out of range"):
        validate_mesh(v, np.array([[0, 1, 7]]))
    with pytest.raises(InputError, match="shape"):
        validate_mesh(np.zeros((0, 3)), np.array([[0, 1, 2]]))


def test_units_warning_for_millimetres(tmp_path, sphere):
    save_mesh(tmp_path / "mm.ply", sphere.vertices * 1700, sphere.faces)
    with pytest.warns(UnitsWarning, match="mm.ply: .*millimetres"):
        load_mesh(tmp_path / "mm.ply")


def test_atomic_write_leaves_nothing_on_failure(tmp_path, sphere):
    with pytest.raises(InputError):
        save_mesh(tmp_path / "bad.ply", sphere.vertices, np.array([[0, 1, 10**9]]))
    assert list(tmp_path.iterdir()) == []


def test_outputs_get_the_permissions_of_the_users_umask(tmp_path, sphere):
    import os
    import stat

    from pano4d import _atomic

    save_mesh(tmp_path / "a.ply", sphere.vertices, sphere.faces)
    _atomic.write_text(tmp_path / "b.txt", "x")
    for name in ("a.ply", "b.txt"):
        mode = stat.S_IMODE(os.stat(tmp_path / name).st_mode)
        assert mode == 0o666 & ~_atomic._umask(), oct(mode)  # not mkstemp's 0600
        assert mode & stat.S_IRGRP or _atomic._umask() & stat.S_IRGRP  # readable by others unless umask says no


def test_save_npz_writes_what_numpy_reads_stored_or_deflated(tmp_path):
    """``save_npz`` writes numpy's own ``.npz`` (read back by ``np.load`` without pickles),
    deflated or stored (the tracker's per-frame files); object arrays are refused and leave
    no file."""
    from pano4d._atomic import load_npz, save_npz

    rng = np.random.default_rng(0)
    arrays = {"a": rng.normal(size=(300, 3)).astype(np.float32), "b": np.arange(7, dtype=np.int64),
              "s": np.array('{"k": 1}'), "e": np.zeros((0, 3))}
    sizes = {}
    for name, kw in {"deflated": {}, "stored": {"compressed": False}}.items():
        save_npz(tmp_path / f"{name}.npz", **kw, **arrays)
        with np.load(tmp_path / f"{name}.npz", allow_pickle=False) as z:
            assert sorted(z.files) == sorted(arrays)
            for k, v in arrays.items():
                assert z[k].dtype == v.dtype and np.array_equal(z[k], v)
        sizes[name] = (tmp_path / f"{name}.npz").stat().st_size
    assert sizes["stored"] > sizes["deflated"]
    assert load_npz(tmp_path / "stored.npz", ["b"])["b"].tolist() == list(range(7))
    with pytest.raises(TypeError, match="refusing to pickle"):
        save_npz(tmp_path / "obj.npz", o=np.array([{}, 1], dtype=object))
    assert not (tmp_path / "obj.npz").exists() and not list(tmp_path.glob(".obj*"))
