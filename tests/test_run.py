"""The main job: exports, evaluation against the input scans, `pano4d run` / `batch` / `export`, Dask."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
import trimesh

from pano4d.io.animation import Animation


def _wobble(n_frames: int = 5) -> Animation:
    m = trimesh.creation.icosphere(subdivisions=2)
    v = np.asarray(m.vertices)
    frames = [v * [1 + 0.2 * np.sin(t), 1.0, 1 - 0.1 * t] + [0.05 * t, 0, 0] for t in range(n_frames)]
    return Animation(np.asarray(m.faces), np.stack(frames).astype(np.float32), fps=12.0)


def _accessor(g, blob: bytes, i: int) -> np.ndarray:
    import pygltflib

    a = g.accessors[i]
    bv = g.bufferViews[a.bufferView]
    dt = {pygltflib.FLOAT: np.float32, pygltflib.UNSIGNED_INT: np.uint32}[a.componentType]
    width = {"SCALAR": 1, "VEC3": 3}[a.type]
    return np.frombuffer(blob, dt, count=a.count * width, offset=bv.byteOffset + (a.byteOffset or 0)).reshape(a.count, width)


def test_glb_morph_targets_give_back_every_frame(tmp_path):
    import pygltflib

    from pano4d.io.export import save_glb

    a = _wobble()
    p = save_glb(tmp_path / "s.glb", a, base=2, names=[f"f{n}" for n in range(5)], up="z")
    g = pygltflib.GLTF2().load(str(p))
    blob = g.binary_blob()
    prim = g.meshes[0].primitives[0]
    base = _accessor(g, blob, prim.attributes.POSITION)
    # glTF is +Y up: a Z-up animation's (x, y, z) is written (x, z, -y)
    y_up = np.stack([a.vertices[..., 0], a.vertices[..., 2], -a.vertices[..., 1]], axis=-1)
    np.testing.assert_array_equal(base, y_up[2])
    assert len(prim.targets) == 5 and g.meshes[0].extras["targetNames"] == ["f0", "f1", "f2", "f3", "f4"]
    for n, t in enumerate(prim.targets):  # base + target n is frame n
        np.testing.assert_allclose(base + _accessor(g, blob, t["POSITION"]), y_up[n], atol=1e-6)
        acc = g.accessors[t["POSITION"]]
        assert acc.min is not None and acc.max is not None  # glTF requires bounds on morph positions
    np.testing.assert_array_equal(_accessor(g, blob, prim.indices).reshape(-1, 3), a.faces)
    s = g.animations[0].samplers[0]
    assert s.interpolation == "LINEAR" and g.animations[0].channels[0].target.path == "weights"
    np.testing.assert_allclose(_accessor(g, blob, s.input).ravel(), np.arange(5) / 12.0, rtol=1e-6)
    np.testing.assert_array_equal(_accessor(g, blob, s.output).reshape(5, 5), np.eye(5))
    assert g.meshes[0].weights == [1.0, 0, 0, 0, 0]
    # a Y-up animation is written as it is, and a standing body stands (its height along +Y)
    g2 = pygltflib.GLTF2().load(str(save_glb(tmp_path / "y.glb", a, up="y")))
    np.testing.assert_array_equal(_accessor(g2, g2.binary_blob(), g2.meshes[0].primitives[0].attributes.POSITION),
                                  a.vertices[0])
    tall = Animation(a.faces, (a.vertices * [0.3, 0.2, 1.7]).astype(np.float32), a.fps)  # a Z-up "body"
    g3 = pygltflib.GLTF2().load(str(save_glb(tmp_path / "t.glb", tall)))
    acc = g3.accessors[g3.meshes[0].primitives[0].attributes.POSITION]
    extent = np.subtract(acc.max, acc.min)
    assert np.argmax(extent) == 1  # height along glTF's +Y


def test_pc2_round_trip_and_mesh_beside_it(tmp_path):
    """pc2 and its OBJ are written +Y up (OBJ's convention; tests/test_clients.py opens them in
    Blender), from a Z-up animation by default and unchanged from a Y-up one."""
    from pano4d.io.export import load_pc2, save_obj_sequence, save_pc2, to_y_up
    from pano4d.io.mesh import load_mesh

    a = _wobble()
    p = save_pc2(tmp_path / "s.pc2", a)
    raw = p.read_bytes()
    assert raw[:12] == b"POINTCACHE2\0" and len(raw) == 32 + 5 * a.n_vertices * 12
    pts, start, rate = load_pc2(p)
    np.testing.assert_array_equal(pts, to_y_up(a.vertices, "z"))
    assert (start, rate) == (0.0, 1.0)
    m = load_mesh(tmp_path / "s.obj", check_units=False)  # the Mesh Cache modifier's mesh: same vertex order
    np.testing.assert_allclose(m.vertices, to_y_up(a.vertices[0], "z"), atol=1e-6)
    pts, _, _ = load_pc2(save_pc2(tmp_path / "y.pc2", a, mesh_frame=2, up="y"))
    np.testing.assert_array_equal(pts, a.vertices)
    m = load_mesh(tmp_path / "y.obj", check_units=False)
    np.testing.assert_allclose(m.vertices, a.vertices[2], atol=1e-6)
    seq = save_obj_sequence(tmp_path / "objs", a)
    m = load_mesh(seq / "frame_0003.obj", check_units=False)
    np.testing.assert_allclose(m.vertices, to_y_up(a.vertices[3], "z"), atol=1e-6)
    bad = tmp_path / "bad.pc2"
    bad.write_bytes(raw[:40])
    from pano4d.errors import InputError

    with pytest.raises(InputError, match="Point Cache 2"):
        load_pc2(bad)


def test_export_command_reads_animations_and_streams(tmp_path, capsys):
    from pano4d.codec import EncodeOptions, encode
    from pano4d.io.animation import save_animation
    from pano4d.io.export import load_pc2, to_y_up

    a = _wobble(6)
    save_animation(tmp_path / "a.npz", a)
    stream, _ = encode(a, EncodeOptions(code_size=4, iterations=40, finetune_iterations=10))
    (tmp_path / "a.p4d").write_bytes(stream)
    code, _ = _main(["export", str(tmp_path / "a.npz"), "--to", "pc2", "--out", str(tmp_path / "x.pc2")], capsys)
    assert code == 0
    np.testing.assert_array_equal(load_pc2(tmp_path / "x.pc2")[0], to_y_up(a.vertices, "z"))
    code, _ = _main(["export", str(tmp_path / "a.npz"), "--to", "pc2", "--up", "y", "--out", str(tmp_path / "y.pc2")],
                    capsys)
    assert code == 0
    np.testing.assert_array_equal(load_pc2(tmp_path / "y.pc2")[0], a.vertices)
    code, _ = _main(["export", str(tmp_path / "a.p4d"), "--to", "glb", "--out", str(tmp_path / "x.glb")], capsys)
    assert code == 0 and (tmp_path / "x.glb").read_bytes()[:4] == b"glTF"
    code, _ = _main(["export", str(tmp_path / "a.npz"), "--to", "obj-seq", "--out", str(tmp_path / "objs")], capsys)
    assert code == 0 and len(list((tmp_path / "objs").glob("*.obj"))) == 6
    (tmp_path / "junk.p4d").write_bytes(b"not a stream")
    code, err = _main(["export", str(tmp_path / "junk.p4d"), "--to", "glb", "--out", str(tmp_path / "j.glb")], capsys)
    assert code == 2 and "junk.p4d" in err and err.count("\n") == 1 and not (tmp_path / "j.glb").exists()


def _main(args: list[str], capsys) -> tuple[int, str]:
    import sys

    from pano4d.cli import main

    old = sys.argv
    sys.argv = ["pano4d", *args]
    try:
        main()
        code = 0
    except SystemExit as e:
        code = int(e.code or 0)
    finally:
        sys.argv = old
    return code, capsys.readouterr().err


def test_scan_distances_measure_both_directions():
    from pano4d.eval import scan_distances

    s = trimesh.creation.icosphere(subdivisions=4)
    big = (np.asarray(s.vertices) * 1.01, np.asarray(s.faces))
    d = scan_distances(np.asarray(s.vertices), s.faces, big)
    assert d["to_scan_mean"] == pytest.approx(0.01, rel=0.02)
    assert d["from_scan_mean"] == pytest.approx(0.01, rel=0.05)
    # a scan with an extra blob far away: only the scan -> frame direction sees it
    blob = trimesh.creation.icosphere(subdivisions=1, radius=0.05)
    bv = np.concatenate([big[0], np.asarray(blob.vertices) + [3.0, 0, 0]])
    bf = np.concatenate([big[1], np.asarray(blob.faces) + len(big[0])])
    d2 = scan_distances(np.asarray(s.vertices), s.faces, (bv, bf))
    assert d2["to_scan_max"] == pytest.approx(d["to_scan_max"], rel=1e-6)
    assert d2["hausdorff"] > 1.9 and d2["from_scan_max"] == d2["hausdorff"]


def test_rate_below_the_smallest_stream_warns_and_stays_usable():
    from pano4d.codec import EncodeOptions, RateWarning, decode, encode

    a = _wobble(6)
    with pytest.warns(RateWarning, match="below the smallest stream"):
        stream, rep = encode(a, EncodeOptions(bpvf=0.5, iterations=150, finetune_iterations=30))
    assert not rep.rate_met and rep.bpvf > 0.5
    assert decode(stream).header.q_code == rep.q_code
    # where the connectivity alone is over the budget but the motion has room, the budget goes to
    # the motion, the connectivity on top (the smallest plan, 2 functions at 8 bits, left a 6-frame
    # 16k-vertex segment 40-60 mm off): not the smallest plan
    from pano4d.codec.encode import _normalise_values
    from pano4d.codec.predict import Predictor
    from pano4d.codec.rate import plan_rate

    b = _wobble(12)
    x = _normalise_values(b.vertices)[0]
    pred = Predictor.in_stream_order(b.faces, np.arange(b.n_vertices))
    budget = 20.0 * b.n_vertices * b.n_frames / 8  # a 162-vertex sphere: the decoder alone is ~1.5 KB
    k_free, _, q_free, met_free = plan_rate(x, budget, 0.0, 8, 14, pred)
    k, _, q, met = plan_rate(x, budget, 10 * budget, 8, 14, pred)
    assert met_free and not met and (k, q) == (k_free, q_free) and k > 2
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _, rep2 = encode(a, EncodeOptions(bpvf=200.0, iterations=30, finetune_iterations=5))
    assert rep2.rate_met


def test_batch_list_parsing(tmp_path):
    from pano4d.errors import InputError
    from pano4d.pipeline import batch_folders

    for d in ("a/take", "b/take", "c"):
        (tmp_path / d).mkdir(parents=True)
    lst = tmp_path / "list.txt"
    lst.write_text(f"# sequences\na/take\n\n{tmp_path / 'b/take'}  # absolute\nc\n")
    jobs = batch_folders(lst, tmp_path / "out")
    assert [j[1].name for j in jobs] == ["take", "take_2", "c"]
    assert jobs[0][0] == tmp_path / "a/take"
    lst.write_text("a/take\nmissing\n")
    with pytest.raises(InputError, match="line 2: 'missing' is not a folder"):
        batch_folders(lst, tmp_path / "out")


# ----------------------------------------------------------------------------- whole runs (body model)

@pytest.mark.slow
def test_run_writes_everything_and_resumes(scan_folder, finished_run, tmp_path, monkeypatch):
    import shutil

    from pano4d.pipeline import RUN_OUTPUTS, run_sequence

    out, info = finished_run
    for name in RUN_OUTPUTS:
        assert (out / name).stat().st_size > 100, name
    assert len(list((out / "viewer_scans").glob("*.js"))) == 4
    run = json.loads((out / "run.json").read_text())
    f = run["figures"]
    assert f["frames"] == 4 and len(run["per_frame"]) == 4
    assert f["tracked_mean_mm"] < 2.0, f  # rigid motion: the tracked frames lie on the scans
    assert f["mean_mm"] < 5.0 and f["hausdorff_mm_mean"] >= f["mean_mm"]
    assert run["versions"]["pano4d"] and run["settings"]["scheduler"] == "serial"
    assert {"track", "compress", "decode", "evaluate", "report", "total"} <= set(run["seconds"])
    page = (out / "report.html").read_text()
    assert page.count("data:image/png;base64,") >= 5 and "http://" not in page and "https://" not in page
    # a rerun resumes: no frame is matched again and the stream is not re-encoded
    import pano4d.codec
    import pano4d.track.tracker as tracker

    def boom(*a, **k):
        raise AssertionError("recomputed")

    monkeypatch.setattr(tracker, "match_frame", boom)
    monkeypatch.setattr(pano4d.codec, "encode", boom)
    stream = (out / "sequence.p4d").read_bytes()
    again = run_sequence(scan_folder, out, bpvf=40.0, fps=10.0, progress=False, iterations=200)
    assert again["figures"] == info["figures"] and (out / "sequence.p4d").read_bytes() == stream
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    with pytest.raises(AssertionError, match="recomputed"):  # --force starts over
        run_sequence(scan_folder, copy, bpvf=40.0, fps=10.0, progress=False, iterations=200, force=True)


@pytest.mark.slow
def test_two_dask_workers_give_the_serial_animation(scan_folder, monkeypatch):
    """The frames read from their files as the tasks go out (fewer in flight than frames),
    the same animation as in order here."""
    from pano4d.match import Matcher
    from pano4d.parallel import close_client, local_client
    from pano4d.surface import Surface, SurfaceFiles
    from pano4d.track import track, tracker

    paths = sorted(scan_folder.glob("*.ply"))
    frames = [Surface.load(p) for p in paths]
    m = Matcher(None, device="cpu")
    serial = track(frames, m, fps=10.0)
    client = local_client(2)
    monkeypatch.setattr(tracker, "IN_FLIGHT_PER_THREAD", 1)  # 2 tasks in flight for the 3 frames to match
    try:
        assert sum(client.nthreads().values()) == 2
        par = track(SurfaceFiles(paths), m, fps=10.0, client=client)
    finally:
        close_client(client)
    np.testing.assert_array_equal(par.vertices, serial.vertices)
    np.testing.assert_array_equal(par.outlier, serial.outlier)
    # a point on an edge may be named by either triangle: compare the points the faces name
    from pano4d.ops.closest import barycentric_to_points

    for n, s in enumerate(frames):
        a = barycentric_to_points(s.vertices, s.faces, serial.frame_face[n], serial.frame_bary[n])
        b = barycentric_to_points(s.vertices, s.faces, par.frame_face[n], par.frame_bary[n])
        np.testing.assert_allclose(a, b, atol=1e-6)


@pytest.mark.slow
def test_run_command_bad_inputs_are_one_line(tmp_path, capsys):
    code, err = _main(["run", str(tmp_path / "nowhere"), "--out", str(tmp_path / "o"), "--scheduler", "serial"], capsys)
    assert code == 2 and "nowhere" in err and err.count("\n") == 1
    (tmp_path / "empty").mkdir()
    code, err = _main(["run", str(tmp_path / "empty"), "--out", str(tmp_path / "o"), "--scheduler", "serial"], capsys)
    assert code == 2 and "empty" in err and err.count("\n") == 1
    code, err = _main(["run", str(tmp_path / "empty"), "--out", str(tmp_path / "o"), "--scheduler",
                       "tcp://127.0.0.1:1"], capsys)
    assert code == 2 and "scheduler" in err and err.count("\n") == 1
