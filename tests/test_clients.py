"""The exports in the tools people open them with: the Khronos glTF-Validator (npm
``gltf-validator``, ``tests/clients/package.json``), Debian's Blender (``blender -b``) and
``usd-core``.

``.ci/run`` installs Blender and the validator and sets ``PANO4D_REQUIRE_CLIENTS=1``, so
there these tests fail rather than skip when a client is missing.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

CLIENTS = Path(__file__).parent / "clients"
VALIDATOR = CLIENTS / "node_modules" / "gltf-validator"


def _need(ok: bool, what: str) -> None:
    if not ok:
        if os.environ.get("PANO4D_REQUIRE_CLIENTS"):
            pytest.fail(f"{what} is missing (.ci/run installs it)")
        pytest.skip(f"{what} is not installed")


def validate_glb(path: Path) -> dict:
    """The Khronos glTF-Validator's counts for one ``.glb``."""
    _need(shutil.which("node") is not None and VALIDATOR.is_dir(),
          "node + gltf-validator (npm ci --prefix tests/clients)")
    r = subprocess.run(["node", str(CLIENTS / "validate_gltf.js"), str(path)], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _tracked(out: Path):
    from pano4d.codec import load_animation

    z = np.load(out / "anim.npz")
    return load_animation(out / "anim.npz"), int(z["reference"])


def test_every_glb_passes_the_khronos_validator(finished_run, tmp_path):
    """The run's glbs (plain and meshopt) and the export command's (from the tracked .npz and
    from the stream, both up axes): 0 errors, 0 warnings."""
    from typer.testing import CliRunner

    from pano4d.cli import app

    out, _ = finished_run
    paths = [out / "sequence.glb", out / "sequence.meshopt.glb"]
    for src, up in ((out / "anim.npz", "z"), (out / "sequence.p4d", "y")):
        for to in ("glb", "meshopt-glb"):
            p = tmp_path / f"{src.stem}_{up}_{to}.glb"
            r = CliRunner().invoke(app, ["export", str(src), "--to", to, "--out", str(p), "--up", up])
            assert r.exit_code == 0, r.output
            paths.append(p)
    for p in paths:
        rep = validate_glb(p)
        assert (rep["errors"], rep["warnings"]) == (0, 0), (p.name, rep["messages"])


def test_blender_imports_the_exports_upright_and_in_time(finished_run, tmp_path):
    """Blender's own importers with their defaults, as a user clicks them: ``sequence.glb``
    (glTF importer) and ``sequence.obj`` + ``sequence.pc2`` (OBJ importer + Mesh Cache
    modifier) stand up (Blender is Z up: the height is the Z extent), keep the frame count
    and the sequence's timing, and give the tracked positions at three frames within 1 mm."""
    blender = shutil.which("blender")
    _need(blender is not None, "Debian's blender")
    out, info = finished_run
    anim, ref = _tracked(out)
    frames = [0, 1, anim.n_frames - 1]
    res = tmp_path / "blender.json"
    r = subprocess.run([blender, "-b", "--factory-startup", "--python", str(CLIENTS / "blender_check.py"), "--",
                        str(out), str(res), json.dumps(frames)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and res.exists(), r.stdout[-2000:] + r.stderr[-2000:]
    rep = json.loads(res.read_text())
    height = np.ptp(anim.vertices[0], axis=0)
    assert np.argmax(height) == 2  # the run is Z up: the fixture's body stands along Z
    # glTF: one key per frame, key n at n / fps seconds on Blender's clock
    g = rep["glb"]
    assert g["shape_keys"] == anim.n_frames + 1  # the basis and one target per frame
    t = np.asarray(g["key_frames"]) / g["fps"]
    np.testing.assert_allclose(t - t[0], np.arange(anim.n_frames) / anim.fps, atol=1e-3)
    for fmt in ("glb", "pc2"):
        for n in frames:
            P = np.asarray(rep[fmt]["positions"][str(n)])
            assert np.argmax(np.ptp(P, axis=0)) == 2, (fmt, n, np.ptp(P, axis=0))  # upright
            assert P.shape == anim.vertices[n].shape, (fmt, P.shape)
            err = np.abs(P - anim.vertices[n]).max()
            assert err < 1e-3, (fmt, n, err)
    # pc2: scene frame n is sample n with the modifier's defaults (frame start 0)
    assert rep["pc2"]["frame_start"] == 0.0


def test_usd_has_every_frame_as_a_time_sample(finished_run, tmp_path):
    """``sequence.usdc`` read back with usd-core: a ``UsdGeom.Mesh`` with one ``points``
    sample per frame (within 0.1 mm), ``upAxis``, ``metersPerUnit`` and
    ``timeCodesPerSecond`` set; ``pano4d export --to usd`` writes the same from a stream."""
    from pxr import Usd, UsdGeom
    from typer.testing import CliRunner

    from pano4d.cli import app
    from pano4d.codec import load_animation
    from pano4d.io.export import load_usd

    out, _ = finished_run
    anim, _ = _tracked(out)
    stage = Usd.Stage.Open(str(out / "sequence.usdc"))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert stage.GetTimeCodesPerSecond() == anim.fps
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (0, anim.n_frames - 1)
    mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/pano4d/sequence"))
    assert len(mesh.GetPointsAttr().GetTimeSamples()) == anim.n_frames
    for n in range(anim.n_frames):
        P = np.asarray(mesh.GetPointsAttr().Get(Usd.TimeCode(n)))
        assert np.abs(P - anim.vertices[n]).max() < 1e-4
    back, up = load_usd(out / "sequence.usdc")
    np.testing.assert_array_equal(back.faces, anim.faces)
    assert up == "z"
    p = tmp_path / "s.usda"
    r = CliRunner().invoke(app, ["export", str(out / "sequence.p4d"), "--to", "usd", "--out", str(p), "--up", "y"])
    assert r.exit_code == 0, r.output
    back, up = load_usd(p)
    dec = load_animation(out / "decoded.npz")
    assert up == "y" and np.abs(back.vertices - dec.vertices).max() < 1e-4
