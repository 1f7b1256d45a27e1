"""Faults that hold today, kept holding: processes started and stopped by the tests on
127.0.0.1 (no network beyond the loopback).

- a Dask cluster of separate processes (``dask scheduler`` and two ``dask worker`` from the
  project's environment, each in its own directory), one worker killed with SIGKILL in the
  middle of tracking: the animation equals the serial run's;
- ``pano4d run`` killed with SIGKILL during tracking and during compression resumes to a
  bit-identical ``anim.npz`` and ``sequence.p4d``; at every kill, no file under a final
  name is partial;
- two ``pano4d run`` started 3 s apart into one folder both end with the correct stream;
- ``pano4d batch`` killed in its first sequence resumes and finishes both.

Small frames (a ~3,000-vertex body, 3 frames), no neighbour maps (half the per-frame stage;
they are tested in ``test_track.py``) and a short codec training keep this within CI.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

PANO4D = [sys.executable, "-c", "from pano4d.cli import main; main()"]
DASK = str(Path(sys.executable).with_name("dask"))
ARGS = ["--bpvf", "40", "--fps", "10", "--iterations", "60", "--device", "cpu"]
#: the tracking settings of every run (a file beside the scans: ``run_args``)
SETTINGS = {"frame": {"neighbour_map": False}}
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def scans(small_body, tmp_path_factory) -> Path:
    """3 remeshed (vertex order permuted) rigidly moving copies of a small body."""
    from conftest import _rigid

    from pano4d.io import save_mesh

    v, f = small_body
    d = tmp_path_factory.mktemp("faults") / "scans"
    rng = np.random.default_rng(1)
    for k in range(3):
        perm = rng.permutation(len(v))
        save_mesh(d / f"frame_{k:03d}.ply", _rigid(v, k)[perm], np.argsort(perm)[f])
    return d


@pytest.fixture(scope="module")
def run_args(scans) -> list[str]:
    """:data:`ARGS` and the :data:`SETTINGS` file."""
    path = scans.parent / "track.json"
    path.write_text(json.dumps(SETTINGS))
    return [*ARGS, "--track-settings", str(path)]


@pytest.fixture(scope="module")
def reference_run(scans, run_args, tmp_path_factory) -> Path:
    """One uninterrupted ``pano4d run --scheduler serial``: what every trial must reproduce."""
    out = tmp_path_factory.mktemp("faults") / "reference"
    r = subprocess.run([*PANO4D, "run", str(scans), "--out", str(out), "--scheduler", "serial", *run_args],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    return out


def _wait_for(cond, proc: subprocess.Popen, timeout: float = 600.0) -> bool:
    """Poll ``cond()`` every 50 ms until it holds (True) or ``proc`` ends (False)."""
    t = time.monotonic()
    while time.monotonic() - t < timeout:
        if cond():
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.05)
    raise AssertionError("timed out waiting")


def _work_files(out: Path) -> list[Path]:
    return list((out / "work").rglob("frame_*.npz")) if (out / "work").exists() else []


def _assert_final_files_complete(out: Path) -> None:
    """Every file under a final name (not a dot-named temporary) is whole: archives load,
    the stream decodes, JSON parses, pages end, glb lengths match their headers."""
    from pano4d._atomic import incomplete_outputs

    assert incomplete_outputs(out) == []


def _same_outputs(a: Path, b: Path) -> None:
    assert (a / "sequence.p4d").read_bytes() == (b / "sequence.p4d").read_bytes()
    with np.load(a / "anim.npz") as x, np.load(b / "anim.npz") as y:
        for k in ("faces", "vertices", "reference", "frame_face", "frame_bary", "confidence", "outlier"):
            np.testing.assert_array_equal(x[k], y[k], err_msg=k)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _kill(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=60)


def test_separate_process_cluster_with_a_worker_killed_mid_run(scans, run_args, reference_run, tmp_path):
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    env = {k: v for k, v in os.environ.items() if k != "MALLOC_TRIM_THRESHOLD_"} | {"OMP_NUM_THREADS": "1"}
    procs = []
    try:
        for name in ("scheduler", "w1", "w2"):
            (tmp_path / name).mkdir()
        procs.append(subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                       "--no-dashboard"], cwd=tmp_path / "scheduler", env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        workers = [subprocess.Popen([DASK, "worker", addr, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                                     "--name", name], cwd=tmp_path / name, env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for name in ("w1", "w2")]
        procs += workers
        from distributed import Client

        with Client(addr, timeout=60) as c:
            c.wait_for_workers(2, timeout=120)
        out = tmp_path / "out"
        run = subprocess.Popen([*PANO4D, "run", str(scans), "--out", str(out), "--scheduler", addr, *run_args],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        procs.append(run)
        # kill one worker once the first frame's result is back: the others are in flight
        started = _wait_for(lambda: len(_work_files(out)) >= 1, run)
        assert started and not (out / "anim.npz").exists(), "the run ended before the worker could be killed"
        _kill(workers[0])
        _, err = run.communicate(timeout=900)
        assert run.returncode == 0, err[-3000:]
        with np.load(out / "anim.npz") as x, np.load(reference_run / "anim.npz") as y:
            for k in ("vertices", "outlier", "reference"):
                np.testing.assert_array_equal(x[k], y[k], err_msg=k)
    finally:
        for p in procs:
            _kill(p)


def test_run_killed_at_two_moments_resumes_bit_identical(scans, run_args, reference_run, tmp_path):
    out = tmp_path / "out"
    cmd = [*PANO4D, "run", str(scans), "--out", str(out), "--scheduler", "serial", *run_args]
    moments = [lambda: len(_work_files(out)) >= 1,  # during tracking
               lambda: (out / "anim.npz").exists()]  # tracking done: during compression
    for moment in moments:
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        hit = _wait_for(moment, p)
        _kill(p)
        assert hit, "the run ended before the kill"
        _assert_final_files_complete(out)
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    _assert_final_files_complete(out)
    _same_outputs(out, reference_run)


def test_two_runs_into_one_folder_both_end_with_the_correct_stream(scans, run_args, reference_run, tmp_path):
    out = tmp_path / "out"
    cmd = [*PANO4D, "run", str(scans), "--out", str(out), "--scheduler", "serial", *run_args]
    a = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(3.0)
    b = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    for p in (a, b):
        _, err = p.communicate(timeout=900)
        assert p.returncode == 0, err[-3000:]
    _assert_final_files_complete(out)
    _same_outputs(out, reference_run)


def test_batch_killed_and_resumed(scans, run_args, reference_run, tmp_path):
    listing = tmp_path / "takes.txt"
    second = tmp_path / "second"
    second.mkdir()
    for p in sorted(scans.glob("*.ply"))[:2]:
        (second / p.name).symlink_to(p)
    listing.write_text(f"{scans}\n{second}\n")
    out = tmp_path / "out"
    cmd = [*PANO4D, "batch", str(listing), "--out", str(out), "--scheduler", "serial", *run_args]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    hit = _wait_for(lambda: len(_work_files(out / scans.name)) >= 1, p)
    _kill(p)
    assert hit, "the batch ended before the kill"
    _assert_final_files_complete(out)
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "2 sequences run" in r.stdout, r.stdout
    _same_outputs(out / scans.name, reference_run)
    assert json.loads((out / second.name / "run.json").read_text())["figures"]["frames"] == 2


def test_broadcast_is_tried_again_while_a_dead_worker_is_still_listed(monkeypatch):
    """The race CI met: the scheduler's replicate raises ``KeyError`` naming a worker that was
    just killed; the broadcast waits and tries again, and gives up (raising) after its tries."""
    from pano4d.track import tracker

    monkeypatch.setattr(tracker.time, "sleep", lambda s: None)

    class Client:
        def __init__(self, fails):
            self.fails, self.calls = fails, []

        def scatter(self, value, broadcast, hash):
            self.calls.append((broadcast, hash))
            if len(self.calls) <= self.fails:
                raise KeyError("tcp://127.0.0.1:41567")
            return f"future of {value}"

    c = Client(2)
    assert tracker._broadcast(c, "ctx") == "future of ctx" and c.calls == [(True, False)] * 3
    with pytest.raises(KeyError, match="41567"):
        tracker._broadcast(Client(9), "ctx", tries=3)
