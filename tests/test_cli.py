from __future__ import annotations

import subprocess
import sys

import pytest


def run(*args: str):
    return subprocess.run([sys.executable, "-m", "pano4d.cli", *args], capture_output=True, text=True)


def test_help_lists_commands():
    r = run("--help")
    assert r.returncode == 0
    for c in ("demo", "synth"):
        assert c in r.stdout


def test_bad_input_is_one_line(tmp_path):
    r = run("synth", "motion", "moonwalk", "--out", str(tmp_path / "x"))
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "unknown motion 'moonwalk'" in r.stderr
    assert "Traceback" not in r.stderr


def test_demo_writes_its_outputs_and_shows_no_broken_limb(tmp_path):
    """``make demo`` as it is: 8 frames of jumping jacks at 10 fps, arms from overhead (the
    reference) to the sides. Before the deformation-graph registration its arms-down frames
    had 6 % of the triangles crumpled and the scan's hands 147 mm from the tracked surface."""
    import json

    r = run("demo", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    fig = json.loads((tmp_path / "run.json").read_text())["figures"]
    # measured (bench/track.py, demo, 8789e7e / f03d780): 0.30 / 0.33 % crumpled (the truth itself:
    # 0.79 %), 0.09 / 0.05 % of the scan beyond 1 cm and its farthest point 18 / 17 mm off
    # (fingertips); without the registration's detail step 0.28 % and 32 mm, which the last two
    # bounds refuse
    assert fig["crumpled_max"] < 0.005, fig["crumpled_max"]
    assert fig["uncovered_10mm_max"] < 0.002, fig["uncovered_10mm_max"]
    assert fig["scan_farthest_mm_max"] < 27.0, fig["scan_farthest_mm_max"]
    assert fig["gt_error_cm"] < 0.8, fig["gt_error_cm"]
    assert (tmp_path / "sequence.png").stat().st_size > 1000
    assert (tmp_path / "sequence" / "groundtruth.npz").exists()
    for name in ("anim.npz", "track.png", "sequence.p4d", "decoded.npz", "report.html", "viewer.html", "sequence.glb",
                 "sequence.meshopt.glb", "sequence.pc2", "run.json"):  # pano4d run's outputs
        assert (tmp_path / name).stat().st_size > 1000, name
    assert f"report: {tmp_path / 'report.html'}" in r.stdout and f"viewer: {tmp_path / 'viewer.html'}" in r.stdout


def test_usage_error_is_one_message_not_a_traceback():
    import subprocess
    import sys

    p = subprocess.run([sys.executable, "-m", "pano4d.cli", "synth", "train"], capture_output=True, text=True)
    assert p.returncode == 2
    assert "Missing option '--out'" in p.stderr and "Traceback" not in p.stderr


def test_a_bug_keeps_its_traceback_and_a_known_name_error_is_one_line(tmp_path, monkeypatch, capsys):
    """Only the errors pano4d raises on purpose become one-line messages: a KeyError from a bug
    propagates (its traceback shows), an unknown motion name is a message."""
    import pano4d.pipeline
    from pano4d.cli import main
    from pano4d.errors import UnknownNameError

    def bug(*a, **k):
        return {}["missing"]

    monkeypatch.setattr(pano4d.pipeline, "run_demo", bug)
    monkeypatch.setattr(sys, "argv", ["pano4d", "demo", "--out", str(tmp_path)])
    with pytest.raises(KeyError, match="missing"):
        main()
    from pano4d.synth.motions import get_motion

    with pytest.raises(KeyError, match="unknown motion"):  # still a KeyError for callers
        get_motion("moonwalk")
    assert isinstance(UnknownNameError("x"), KeyError) and str(UnknownNameError("a b")) == "a b"
