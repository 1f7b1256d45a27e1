"""Hardening benchmark: what ``pano4d run`` does with input a studio's folder can really hold,
with a damaged stream, and when it is killed or runs out of disk.

1. **Frames with wrong content** (valid files): 8 held-out dance frames (``mc`` scans,
   ~15-20k vertices, 30 fps) with frame 4 replaced by another person (a heavy man among an
   average woman's frames), the frame moved 10 m, lying down (90° about x), a gap in the
   numbering, two people, each mesh defect, and a frame subdivided past a million vertices.
   Each case is one fresh ``pano4d run`` process (peak resident memory measured): its exit
   code, the flags of every frame, the frame's tracked Hausdorff distance to its scan.
2. **Bad files** (nine kinds): one line naming the file and exit 2, or ignored.
3. **Damaged streams**: ``--streams`` mutations of the clean run's ``sequence.p4d`` (bit flips,
   truncations, insertions, extreme header fields with a valid header CRC, duplicated and
   overwritten sections, section payloads changed with their CRC recomputed, sections
   reordered), each decoded
   with a 2 s limit: refused with the decoder's own error, crashed (another exception), hung,
   decoded; and the largest allocation (tracemalloc peak) against the clean stream's.
4. **Kill and resume**: ``pano4d run`` killed with SIGKILL 20 s and 45 s in, then rerun: the
   outputs against an uninterrupted run's (bit for bit); two runs started 3 s apart into one
   folder.
5. **Disk full** (root only: a 40 MB tmpfs): the error, what is left, and the rerun once the
   tmpfs is grown.

Writes ``docs/benchmarks/hardening.{json,md}``.

Usage::

    python bench/hardening.py                  # everything (about 40 minutes on 2 cores)
    python bench/hardening.py --parts streams --streams 2000
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import signal
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
PANO4D = [sys.executable, "-c", "from pano4d.cli import main; main()"]
WRAPPER = ("import json, resource, subprocess, sys, time; t = time.perf_counter(); "
           "r = subprocess.run(sys.argv[1:], capture_output=True, text=True); "
           "print(json.dumps({'rc': r.returncode, 'seconds': time.perf_counter() - t, 'stderr': r.stderr[-4000:], "
           "'maxrss_kb': resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}))")
RUN_ARGS = ["--scheduler", "serial", "--fps", "30", "--device", "cpu"]
BAD_FRAME = 4


# ----------------------------------------------------------------------------- data

def ensure_data(work: Path) -> tuple[Path, Path]:
    """The 8-frame dance (seed 21) and the same motion by a heavy man (seed 22)."""
    from pano4d.synth import make_motion
    from pano4d.synth.humans import Subject
    from pano4d.synth.scan import ScanOptions

    opts = ScanOptions(method="mc", vertices=(15_000, 20_000))
    base, other = work / "dance", work / "dance_other"
    if not (base / "groundtruth.npz").exists():
        make_motion(base, "dance", 8, 30.0, options=opts, seed=21)
    if not (other / "groundtruth.npz").exists():
        ph = json.loads(str(np.load(base / "groundtruth.npz")["meta"]))["subject"]["phenotypes"]
        heavy = Subject("heavy-man", "male", 45.0, 1.86, {**ph, "gender": 0.02, "weight": 0.95, "muscle": 0.6})
        make_motion(other, "dance", 8, 30.0, subject=heavy, options=opts, seed=22)
    return base, other


def _frames(folder: Path) -> list[Path]:
    return sorted(folder.glob("frame_*.ply"))


def _copy_with(base: Path, dst: Path, replace) -> Path:
    """``base``'s frames into ``dst`` with frame :data:`BAD_FRAME` replaced by
    ``replace(vertices, faces) -> (vertices, faces)`` (or the files renamed when ``replace``
    is a dict of old -> new names)."""
    from pano4d.io import load_mesh, save_mesh

    if dst.exists():
        shutil.rmtree(dst)
    dst.mkdir(parents=True)
    for k, p in enumerate(_frames(base)):
        if isinstance(replace, dict):
            shutil.copy(p, dst / replace.get(p.name, p.name))
        elif k == BAD_FRAME:
            m = load_mesh(p, check_units=False)
            v, f = replace(np.asarray(m.vertices, np.float64), np.asarray(m.faces, np.int64))
            save_mesh(dst / p.name, v, f)
        else:
            shutil.copy(p, dst / p.name)
    return dst


def wrong_content_cases(base: Path, other: Path) -> dict:
    """name -> (what, replace)."""
    from scipy.spatial.transform import Rotation

    from pano4d.io import load_mesh

    def person(v, f):
        m = load_mesh(_frames(other)[BAD_FRAME], check_units=False)
        return np.asarray(m.vertices), np.asarray(m.faces)

    def lying(v, f):
        c = v.mean(0)
        return (v - c) @ Rotation.from_euler("x", 90, degrees=True).as_matrix().T + c, f

    def two(v, f):
        return np.concatenate([v, v + [0.0, 1.0, 0.0]]), np.concatenate([f, f + len(v)])

    def zero_area(v, f):
        rng = np.random.default_rng(0)
        i = rng.integers(0, len(f), 50)
        return v, np.concatenate([f, np.stack([f[i, 0], f[i, 0], f[i, 1]], 1)])

    def duplicates(v, f):
        rng = np.random.default_rng(1)
        dup = rng.choice(len(v), 300, replace=False)
        v2 = np.concatenate([v, v[dup]])
        f2 = f.copy()
        remap = {int(d): len(v) + k for k, d in enumerate(dup)}
        hit = np.isin(f2, dup) & (rng.random(f2.shape) < 0.5)
        f2[hit] = [remap[int(x)] for x in f2[hit]]
        return v2, f2

    def non_manifold(v, f):
        rng = np.random.default_rng(2)
        i = rng.choice(len(f), 20, replace=False)
        tip = v[f[i]].mean(1) + 0.003
        return np.concatenate([v, tip]), np.concatenate([f, np.stack([f[i, 0], f[i, 1], len(v) + np.arange(20)], 1)])

    def unreferenced(v, f):
        rng = np.random.default_rng(3)
        return np.concatenate([v, v.mean(0) + rng.normal(0, 0.2, (500, 3))]), f

    def winding(v, f):
        rng = np.random.default_rng(4)
        f2 = f.copy()
        i = rng.random(len(f)) < 0.05
        f2[i] = f2[i][:, ::-1]
        return v, f2

    def subdivided(levels: int):
        def make(v, f):
            import trimesh

            m = trimesh.Trimesh(v, f, process=False)
            for _ in range(levels):
                m = m.subdivide()
            return np.asarray(m.vertices), np.asarray(m.faces)

        return make

    names = [p.name for p in _frames(base)]
    gap = {n: f"frame_{int(n[6:10]) + 10:04d}.ply" for n in names[BAD_FRAME:]}
    return {"clean": ("the 8 frames as they are", None),
            "other_person": ("frame 4 from a heavy man doing the same dance", person),
            "teleported_10m": ("frame 4 moved 10 m along x", lambda v, f: (v + [10.0, 0, 0], f)),
            "lying_down": ("frame 4 rotated 90 deg about x (lying down)", lying),
            "numbering_gap": ("frames 4-7 renumbered 14-17 (10 missing)", gap),
            "two_people": ("frame 4 plus a copy 1 m beside it", two),
            "zero_area_faces": ("50 degenerate faces added to frame 4", zero_area),
            "duplicate_vertices": ("300 vertices of frame 4 duplicated, half their faces moved to the copies", duplicates),
            "non_manifold_edges": ("20 extra faces on existing edges of frame 4", non_manifold),
            "unreferenced_vertices": ("500 stray vertices in frame 4", unreferenced),
            "inconsistent_winding": ("5 % of frame 4's faces flipped", winding),
            "large": ("frame 4 subdivided 3 times (1.1 million vertices)", subdivided(3)),
            "very_large": ("frame 4 subdivided 4 times (4.4 million vertices)", subdivided(4))}


def _messages(stderr: str, starts: tuple[str, ...] = ("pano4d:",)) -> list[str]:
    """The program's own lines on stderr (progress bars' carriage-return segments apart)."""
    segs = (seg.strip() for line in stderr.splitlines() for seg in line.split("\r"))
    return [x for x in segs if x.startswith(starts)]


def run_case(scans: Path, out: Path, extra: list[str] | None = None) -> dict:
    if out.exists():
        shutil.rmtree(out)
    cmd = [sys.executable, "-c", WRAPPER, *PANO4D, "run", str(scans), "--out", str(out), *RUN_ARGS, *(extra or [])]
    r = subprocess.run(cmd, capture_output=True, text=True)
    info = json.loads(r.stdout.strip().splitlines()[-1])
    row = {"rc": info["rc"], "seconds": info["seconds"], "peak_mb": info["maxrss_kb"] / 1024.0,
           "stderr_lines": _messages(info["stderr"], ("pano4d:", "flagged"))}
    if (out / "run.json").exists():
        run = json.loads((out / "run.json").read_text())
        pf = run["per_frame"]
        row.update({"flags": [r["flags"] for r in pf], "reference": run["figures"]["reference"],
                    "bad_frame_tracked_hausdorff_mm": pf[BAD_FRAME]["tracked_hausdorff_mm"],
                    "bad_frame_confidence": pf[BAD_FRAME]["confidence"],
                    "others_tracked_hausdorff_mm_max": max(r["tracked_hausdorff_mm"] for n, r in enumerate(pf)
                                                           if n != BAD_FRAME),
                    "vertices_bad_frame": pf[BAD_FRAME]["vertices"]})
    return row


def part_content(work: Path, only: str = "") -> dict:
    base, other = ensure_data(work)
    rows = {}
    keep = {x for x in only.split(",") if x}
    for name, (what, replace) in wrong_content_cases(base, other).items():
        if keep and name not in keep:
            continue
        scans = base if replace is None else _copy_with(base, work / "cases" / name, replace)
        t = time.perf_counter()
        row = run_case(scans, work / "runs" / name)
        row["what"] = what
        rows[name] = row
        print(f"{name:24s} rc {row['rc']}, {time.perf_counter() - t:.0f} s, peak {row['peak_mb']:.0f} MB, "
              f"flags {row.get('flags', [None] * 5)[BAD_FRAME] if 'flags' in row else row['stderr_lines'][-1:]}",
              flush=True)
    return rows


# ----------------------------------------------------------------------------- bad files

def part_files(work: Path) -> dict:
    base, _ = ensure_data(work)
    from pano4d.io import load_mesh, save_mesh

    m = load_mesh(_frames(base)[0], check_units=False)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    good = _frames(base)[1:4]

    def write(name: str, fn) -> Path:
        d = work / "bad" / name
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)
        for p in good:
            shutil.copy(p, d / p.name)
        fn(d)
        return d

    def raw_ply(path: Path, x: np.ndarray, g: np.ndarray) -> None:  # as another tool writes it: no checks
        import trimesh

        trimesh.Trimesh(x, g, process=False, validate=False).export(path)

    def nan(d):
        x = v.copy()
        x[5] = np.nan
        raw_ply(d / "frame_0000.ply", x, f)

    def inf(d):
        x = v.copy()
        x[7, 1] = np.inf
        raw_ply(d / "frame_0000.ply", x, f)

    def truncated(d):
        raw = _frames(base)[0].read_bytes()
        (d / "frame_0000.ply").write_bytes(raw[: len(raw) // 2])

    def cloud(d):
        (d / "frame_0000.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")

    def mm(d):
        save_mesh(d / "frame_0000.ply", v * 1000.0, f)

    def out_of_range(d):
        g = f.copy()
        g[3, 1] = len(v) + 10
        (d / "frame_0000.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in v)
                                          + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in g))

    cases = {"nan": nan, "inf": inf, "truncated_ply": truncated,
             "empty_file": lambda d: (d / "frame_0000.ply").write_bytes(b""),
             "text_named_ply": lambda d: (d / "frame_0000.ply").write_text("these are my notes\n"),
             "point_cloud": cloud, "millimetres_among_metres": mm, "face_index_out_of_range": out_of_range,
             "stray_txt": lambda d: (d / "notes.txt").write_text("take 3, good\n")}
    rows = {}
    for name, fn in cases.items():
        d = write(name, fn)
        out = work / "bad_out" / name
        if out.exists():
            shutil.rmtree(out)
        r = subprocess.run([*PANO4D, "run", str(d), "--out", str(out), *RUN_ARGS, "--iterations", "100"],
                           capture_output=True, text=True)
        lines = _messages(r.stderr)
        rows[name] = {"rc": r.returncode, "error": lines[-1] if lines else "", "traceback": "Traceback" in r.stderr,
                      "names_the_file": any("frame_0000" in x for x in lines), "finished": (out / "run.json").exists()}
        print(f"{name:28s} rc {r.returncode} {rows[name]['error'][:110]}", flush=True)
    return rows


# ----------------------------------------------------------------------------- streams

def _mutations(stream: bytes, n: int, seed: int = 0):
    """``n`` damaged copies of ``stream``, (kind, bytes)."""
    from pano4d.codec.container import _HEADER, _SECTION, Header

    rng = np.random.default_rng(seed)
    hl = _HEADER.size
    head_end = 8 + hl + 4
    secs = []  # (start of the 12-byte section header, payload start, payload end)
    pos = head_end
    while pos < len(stream):
        tag, length, _ = _SECTION.unpack_from(stream, pos)
        secs.append((pos, pos + _SECTION.size, pos + _SECTION.size + length))
        pos += _SECTION.size + length
    hdr = Header(*_HEADER.unpack_from(stream, 8))
    fields = list(hdr.__dataclass_fields__)
    extremes = [0, 1, 2, 255, 65535, 2**31 - 1, 2**32 - 1]

    def forge(**kw) -> bytes:
        vals = {k: getattr(hdr, k) for k in fields}
        vals.update(kw)
        try:
            head = _HEADER.pack(*vals.values())
        except struct.error:
            return b""
        pre = stream[:8] + head
        return pre + struct.pack("<I", zlib.crc32(pre)) + stream[head_end:]

    def fix_crc(buf: bytearray, k: int) -> None:
        a, b, c = secs[k]
        struct.pack_into("<I", buf, a + 8, zlib.crc32(bytes(buf[b:c])))

    kinds = ["flip", "flip_fixed_crc", "truncate", "insert", "header_field", "duplicate_section",
             "overwrite_section", "payload_fixed_crc", "reordered_sections"]
    for i in range(n):
        kind = kinds[i % len(kinds)]
        buf = bytearray(stream)
        if kind == "flip":
            for _ in range(int(rng.integers(1, 9))):
                j = int(rng.integers(0, len(buf)))
                buf[j] ^= int(rng.integers(1, 256))
        elif kind == "flip_fixed_crc":  # a forged payload: the section CRC recomputed
            k = int(rng.integers(0, len(secs)))
            a, b, c = secs[k]
            for _ in range(int(rng.integers(1, 5))):
                j = int(rng.integers(b, max(b + 1, c)))
                if j < c:
                    buf[j] ^= 1 << int(rng.integers(0, 8))
            fix_crc(buf, k)
        elif kind == "truncate":
            buf = buf[: int(rng.integers(0, len(buf)))]
        elif kind == "insert":
            j = int(rng.integers(0, len(buf) + 1))
            buf[j:j] = rng.integers(0, 256, int(rng.integers(1, 64))).astype(np.uint8).tobytes()
        elif kind == "header_field":
            f = fields[int(rng.integers(0, len(fields)))]
            buf = bytearray(forge(**{f: int(rng.choice(extremes))})) or buf
        elif kind == "duplicate_section":
            a, _, c = secs[int(rng.integers(0, len(secs)))]
            buf = bytearray(stream[:c] + stream[a:c] + stream[c:])
            if rng.random() < 0.5:  # and a header that agrees on the count
                buf = bytearray(forge(n_sections=hdr.n_sections + 1)[:head_end]) + buf[head_end:]
        elif kind == "overwrite_section":  # one section's payload replaced by another's (CRC fixed)
            k, m = rng.choice(len(secs), 2, replace=len(secs) < 2)
            a, b, c = secs[int(k)]
            _, b2, c2 = secs[int(m)]
            tag = stream[a:a + 4]
            payload = stream[b2:c2]
            buf = bytearray(stream[:a] + tag + struct.pack("<II", len(payload), zlib.crc32(payload)) + payload
                            + stream[c:])
        elif kind == "payload_fixed_crc":  # extreme values written into a payload, CRC fixed
            k = int(rng.integers(0, len(secs)))
            a, b, c = secs[k]
            if c - b >= 8:
                j = int(rng.integers(b, c - 7))
                buf[j:j + 8] = struct.pack("<Q", int(rng.choice([0, 2**63 - 1, 2**40, 2**32 + 7])))
            fix_crc(buf, k)
        else:  # two sections swapped: still a valid stream (sections are found by tag)
            if len(secs) >= 2:
                k, m = sorted(rng.choice(len(secs), 2, replace=False))
                s1 = stream[secs[k][0]:secs[k][2]]
                s2 = stream[secs[m][0]:secs[m][2]]
                buf = bytearray(stream[:secs[k][0]] + s2 + stream[secs[k][2]:secs[m][0]] + s1 + stream[secs[m][2]:])
        yield kind, bytes(buf)


def _segment_mutations(stream: bytes, n: int, seed: int = 1):
    """``n`` damaged copies of a version-4 stream (several segments), (kind, bytes): raw damage,
    forged head and table fields (CRCs recomputed), and one segment's stream damaged as
    :func:`_mutations` damages a stream (the table's length and CRC made to agree)."""
    from pano4d.codec.container import segments_of

    rng = np.random.default_rng(seed)
    segs = segments_of(stream)
    count = len(segs)
    t0, t1 = 22, 22 + 12 * count
    inner = {k: list(_mutations(segs[k].data, max(1, n // (5 * count)), seed + k)) for k in range(count)}
    extremes = [0, 1, 2, 255, 65535, 2**31 - 1, 2**32 - 1]

    def recrc(b: bytearray) -> bytes:
        b[18:22] = struct.pack("<I", zlib.crc32(bytes(b[:18])))
        b[t1:t1 + 4] = struct.pack("<I", zlib.crc32(bytes(b[t0:t1])))
        return bytes(b)

    kinds = ["seg_flip", "seg_truncate", "seg_insert", "seg_table_field", "seg_inner"]
    for i in range(n):
        kind = kinds[i % len(kinds)]
        buf = bytearray(stream)
        if kind == "seg_flip":
            for _ in range(int(rng.integers(1, 9))):
                j = int(rng.integers(0, len(buf)))
                buf[j] ^= int(rng.integers(1, 256))
        elif kind == "seg_truncate":
            buf = buf[: int(rng.integers(0, len(buf)))]
        elif kind == "seg_insert":
            j = int(rng.integers(0, len(buf) + 1))
            buf[j:j] = rng.integers(0, 256, int(rng.integers(1, 64))).astype(np.uint8).tobytes()
        elif kind == "seg_table_field":  # count, frames, fps, or a table entry set to an extreme
            j = int(rng.choice([8, 10, 14] + list(range(t0, t1, 4))))
            width = 2 if j == 8 else 4
            if j == 14:
                buf[j:j + 4] = struct.pack("<f", float(rng.choice([0.0, -1.0, 1e30, float("nan")])))
            else:
                buf[j:j + width] = int(rng.choice(extremes)).to_bytes(8, "little")[:width]
            buf = bytearray(recrc(buf))
        else:  # one segment's stream damaged, the table agreeing with its new length
            k = int(rng.integers(0, count))
            _, bad = inner[k][int(rng.integers(0, len(inner[k])))]
            pos = t1 + 4 + sum(len(segs[m].data) for m in range(k))
            buf = bytearray(stream[:pos] + bad + stream[pos + len(segs[k].data):])
            struct.pack_into("<I", buf, t0 + 12 * k + 8, len(bad))
            buf = bytearray(recrc(buf))
        yield kind, bytes(buf)


def _decode_worker(conn) -> None:
    """Child process: decode what it is sent, report (outcome, seconds, tracemalloc peak)."""
    import tracemalloc

    from pano4d.codec import decode_segments
    from pano4d.errors import InputError

    while True:
        data = conn.recv_bytes()
        tracemalloc.start()
        t = time.perf_counter()
        try:
            decode_segments(data)  # every frame of every segment (a version 3 stream: one)
            outcome = "decoded"
        except InputError:
            outcome = "refused"
        except MemoryError:
            outcome = "crashed: MemoryError"
        except Exception as exc:  # noqa: BLE001 - the benchmark counts every other exception as a crash
            outcome = f"crashed: {type(exc).__name__}: {str(exc)[:80]}"
        sec = time.perf_counter() - t
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        conn.send((outcome, sec, peak))


def part_streams(work: Path, n: int, segments: bool = False) -> dict:
    """``n`` damaged copies of the clean run's stream (``segments``: of a version-4 stream of
    that stream's two halves as two segments) through the decoder in a child process."""
    import multiprocessing as mp

    clean = work / "runs" / "clean" / "sequence.p4d"
    if not clean.exists():
        base, _ = ensure_data(work)
        run_case(base, work / "runs" / "clean")
    stream = clean.read_bytes()
    mutations = _mutations(stream, n)
    if segments:
        from pano4d.codec import EncodeOptions, decode, encode, pack_segments

        anim = decode(stream).animation
        h = anim.n_frames // 2
        halves = [encode(type(anim)(anim.faces, anim.vertices[a:b], anim.fps), EncodeOptions(bpvf=3.0, seed=0))[0]
                  for a, b in ((0, h), (h, anim.n_frames))]
        stream = pack_segments(halves, anim.fps)
        mutations = _segment_mutations(stream, n)
    ctx = mp.get_context("spawn")

    def start():
        a, b = ctx.Pipe()
        p = ctx.Process(target=_decode_worker, args=(b,), daemon=True)
        p.start()
        return p, a

    proc, conn = start()
    for _ in range(2):  # the second: without the first decode's imports
        conn.send_bytes(stream)
        _, clean_sec, clean_peak = conn.recv()
    counts: dict[str, dict[str, int]] = {}
    crashes, decoded_raw = [], 0
    worst_sec, worst_peak = 0.0, 0
    for kind, data in mutations:
        conn.send_bytes(data)
        if conn.poll(2.0):
            outcome, sec, peak = conn.recv()
        else:
            outcome, sec, peak = "hung", 2.0, 0
            proc.kill()
            proc, conn = start()
        key = outcome.split(":")[0]
        counts.setdefault(kind, {}).setdefault(key, 0)
        counts[kind][key] += 1
        worst_sec, worst_peak = max(worst_sec, sec), max(worst_peak, peak)
        if key == "crashed":
            crashes.append(f"{kind}: {outcome}")
        if key == "decoded" and kind in ("flip", "truncate", "insert", "seg_flip", "seg_truncate", "seg_insert"):
            decoded_raw += 1
    proc.kill()
    total = {k: sum(c.get(k, 0) for c in counts.values()) for k in ("refused", "crashed", "hung", "decoded")}
    print(f"{n} damaged streams: {total}, slowest {worst_sec:.3f} s, peak allocation {worst_peak / 1e6:.1f} MB "
          f"(clean stream {clean_peak / 1e6:.1f} MB)", flush=True)
    return {"n": n, "stream_bytes": len(stream), "by_kind": counts, "total": total, "crashes": crashes[:20],
            "decoded_without_error_from_raw_damage": decoded_raw, "slowest_s": worst_sec,
            "peak_alloc_mb": worst_peak / 1e6, "clean_peak_alloc_mb": clean_peak / 1e6, "clean_decode_s": clean_sec}


# ----------------------------------------------------------------------------- kill and resume

def _outputs_equal(a: Path, b: Path) -> dict:
    same_p4d = (a / "sequence.p4d").exists() and (a / "sequence.p4d").read_bytes() == (b / "sequence.p4d").read_bytes()
    same_anim = False
    if (a / "anim.npz").exists():
        with np.load(a / "anim.npz") as x, np.load(b / "anim.npz") as y:
            same_anim = all(np.array_equal(x[k], y[k]) for k in ("faces", "vertices", "frame_face", "frame_bary",
                                                                 "confidence", "outlier"))
    return {"anim_identical": bool(same_anim), "stream_identical": bool(same_p4d)}


def _partial_final_files(out: Path) -> list[str]:
    from pano4d._atomic import incomplete_outputs

    return [Path(x).name for x in incomplete_outputs(out)]


def part_kill(work: Path) -> dict:
    base, _ = ensure_data(work)
    ref = work / "kill" / "uninterrupted"  # measured now, by this code (a stale one differs for other reasons)
    if ref.exists():
        shutil.rmtree(ref)
    run_case(base, ref)
    rows = {}
    for after in (20.0, 45.0):
        out = work / "kill" / f"after_{after:.0f}s"
        if out.exists():
            shutil.rmtree(out)
        p = subprocess.Popen([*PANO4D, "run", str(base), "--out", str(out), *RUN_ARGS],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(after)
        alive = p.poll() is None
        p.send_signal(signal.SIGKILL)
        p.wait()
        partial = _partial_final_files(out)
        left = sorted(x.name for x in out.iterdir()) if out.exists() else []
        r = subprocess.run([*PANO4D, "run", str(base), "--out", str(out), *RUN_ARGS], capture_output=True, text=True)
        rows[f"killed after {after:.0f} s"] = {"was_running": alive, "outputs_at_kill": left,
                                               "partial_final_files": partial, "rerun_rc": r.returncode,
                                               **_outputs_equal(out, ref)}
        print(f"killed after {after:.0f} s: {rows[f'killed after {after:.0f} s']}", flush=True)
    out = work / "kill" / "two_runs"
    if out.exists():
        shutil.rmtree(out)
    a = subprocess.Popen([*PANO4D, "run", str(base), "--out", str(out), *RUN_ARGS], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE)
    time.sleep(3.0)
    b = subprocess.Popen([*PANO4D, "run", str(base), "--out", str(out), *RUN_ARGS], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE)
    rcs = [a.wait(), b.wait()]
    rows["two runs 3 s apart into one folder"] = {"rcs": rcs, "partial_final_files": _partial_final_files(out),
                                                  **_outputs_equal(out, ref)}
    print(f"two runs: {rows['two runs 3 s apart into one folder']}", flush=True)
    return rows


# ----------------------------------------------------------------------------- disk full

def part_disk(work: Path) -> dict:
    if os.geteuid() != 0 or not shutil.which("mount"):
        return {"skipped": "needs root to mount a tmpfs"}
    base, _ = ensure_data(work)
    mnt = work / "tmpfs"
    mnt.mkdir(parents=True, exist_ok=True)
    subprocess.run(["umount", str(mnt)], capture_output=True)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=40m", "tmpfs", str(mnt)], capture_output=True).returncode:
        return {"skipped": "mount -t tmpfs failed here"}
    try:
        out = mnt / "out"
        r = subprocess.run([*PANO4D, "run", str(base), "--out", str(out), *RUN_ARGS], capture_output=True, text=True)
        lines = _messages(r.stderr)
        row = {"rc": r.returncode, "error": lines[-1] if lines else r.stderr[-300:], "traceback": "Traceback" in r.stderr,
               "left": sorted(x.name for x in out.iterdir()) if out.exists() else [],
               "partial_final_files": _partial_final_files(out) if out.exists() else []}
        subprocess.run(["mount", "-o", "remount,size=2g", str(mnt)], check=True)
        r2 = subprocess.run([*PANO4D, "run", str(base), "--out", str(out), *RUN_ARGS], capture_output=True, text=True)
        ref = work / "kill" / "uninterrupted"
        if not (ref / "run.json").exists():
            run_case(base, ref)
        row.update({"rerun_rc": r2.returncode, **_outputs_equal(out, ref)})
        print(f"disk full: {row}", flush=True)
        return row
    finally:
        subprocess.run(["umount", str(mnt)], capture_output=True)


# ----------------------------------------------------------------------------- report

def _outcome_table(s: dict) -> list[str]:
    """A damaged-streams part's outcomes by mutation, then a blank line."""
    lines = ["| mutation | refused | crashed | hung (> 2 s) | decoded |", "|---|---|---|---|---|"]
    for kind, c in s["by_kind"].items():
        lines.append(f"| {kind} | {c.get('refused', 0)} | {c.get('crashed', 0)} | {c.get('hung', 0)} | "
                     f"{c.get('decoded', 0)} |")
    t = s["total"]
    return [*lines, f"| **all** | {t['refused']} | {t['crashed']} | {t['hung']} | {t['decoded']} |", ""]


def _md(res: dict) -> str:
    lines = ["# Hardening", "", f"`python bench/hardening.py` on {res['machine']}, {res['date']}.", ""]
    if res.get("note"):  # how the parts were measured when not in one run (kept in the JSON)
        lines += [f"> {res['note']}", ""]
    if "content" in res:
        lines += ["## Frames with wrong content (8 dance frames, frame 4 replaced; one fresh `pano4d run` each)", "",
                  "| case | what | exit | frame 4 flags | other frames flagged | reference | frame 4 tracked Hausdorff mm | "
                  "worst other frame mm | peak MB | s |", "|---|---|---|---|---|---|---|---|---|---|"]
        for name, r in res["content"].items():
            fl = r.get("flags")
            bad = ", ".join(fl[BAD_FRAME]) if fl else (r["stderr_lines"][-1] if r["stderr_lines"] else "")
            others = sorted({x for n, f in enumerate(fl) if n != BAD_FRAME for x in f}) if fl else []
            lines.append(f"| {name} | {r['what']} | {r['rc']} | {bad or '—'} | {', '.join(others) or '—'} | "
                         f"{r.get('reference', '—')} | {r.get('bad_frame_tracked_hausdorff_mm', float('nan')):.1f} | "
                         f"{r.get('others_tracked_hausdorff_mm_max', float('nan')):.1f} | {r['peak_mb']:.0f} | "
                         f"{r['seconds']:.0f} |")
        lines.append("")
        big = [res["content"][k] for k in ("large", "very_large") if "vertices_bad_frame" in res["content"].get(k, {})]
        if len(big) == 2:  # the peak's slope in the large frame's vertex count: the largest frame a machine takes
            (v0, m0), (v1, m1) = ((r["vertices_bad_frame"] / 1e6, r["peak_mb"]) for r in big)
            slope = (m1 - m0) / (v1 - v0)
            lines += [f"Peak memory with one large frame: {m0:,.0f} MB at {v0:.1f} million vertices, {m1:,.0f} MB at "
                      f"{v1:.1f} million, {slope:,.0f} MB per million; the frame is tracked decimated to the sequence's "
                      "median, so the growth is in what reads the whole frame (loading, checks, the evaluation "
                      "against it). A 24 GB machine "
                      f"(about 22 GB free) takes a frame of about {(22_000 - (m0 - slope * v0)) / slope:.0f} million "
                      "vertices (extrapolated along that line, not run).", ""]
    if "files" in res:
        lines += ["## Bad files (one per case among 3 good frames)", "", "| case | exit | message | names the file | "
                  "traceback |", "|---|---|---|---|---|"]
        for name, r in res["files"].items():
            lines.append(f"| {name} | {r['rc']} | {r['error'] or ('ignored: the run finished' if r['finished'] else '')}"
                         f" | {r['names_the_file']} | {r['traceback']} |")
        lines.append("")
    if "streams" in res:
        s = res["streams"]
        lines += [f"## Damaged streams ({s['n']} mutations of a {s['stream_bytes']}-byte stream)", "",
                  *_outcome_table(s),
                  f"Slowest refusal or decode {s['slowest_s']:.3f} s; largest allocation {s['peak_alloc_mb']:.1f} MB "
                  f"(the clean stream's decode: {s['clean_peak_alloc_mb']:.1f} MB). Raw damage (flips, cuts, "
                  f"insertions) decoded without an error: {s['decoded_without_error_from_raw_damage']}. "
                  "`decoded` under a *fixed CRC* or *header field* mutation is a forged but well-formed file "
                  "(CRCs recomputed, a header value still inside its limits), which no checksum can tell from a "
                  "real one; reordered sections are a valid stream (sections are found by their tags).", ""]
    if "segment_streams" in res:
        s = res["segment_streams"]
        lines += [f"## Damaged streams in segments ({s['n']} mutations of a {s['stream_bytes']}-byte version-4 stream: "
                  "the clean run's frames in two segments)", "", *_outcome_table(s),
                  f"Slowest refusal or decode {s['slowest_s']:.3f} s; largest allocation {s['peak_alloc_mb']:.1f} MB "
                  f"(the clean stream's decode: {s['clean_peak_alloc_mb']:.1f} MB). Raw damage decoded without an "
                  f"error: {s['decoded_without_error_from_raw_damage']}. `seg_table_field`: a head or table field set "
                  "to an extreme value, CRCs recomputed (those that decode were set to the value they had: the "
                  "same bytes, checked on a small stream). `seg_inner`: one segment's stream damaged as above with "
                  "the table made to agree (its forged but well-formed mutations decode, as above).", ""]
    if "kill" in res:
        lines += ["## Kill and resume", "", "| trial | outputs identical to an uninterrupted run (anim, stream) | "
                  "partial files under a final name |", "|---|---|---|"]
        for name, r in res["kill"].items():
            lines.append(f"| {name} | {r['anim_identical']}, {r['stream_identical']} | "
                         f"{', '.join(r['partial_final_files']) or 'none'} |")
        lines.append("")
    if "disk" in res:
        d = res["disk"]
        lines += ["## Disk full (a 40 MB tmpfs)", ""]
        if "skipped" in d:
            lines.append(f"skipped: {d['skipped']}")
        else:
            lines += [f"exit {d['rc']}: `{d['error']}`; traceback {d['traceback']}; left {', '.join(d['left'])}; "
                      f"partial final files: {', '.join(d['partial_final_files']) or 'none'}. After growing the "
                      f"tmpfs the rerun exits {d['rerun_rc']}, outputs identical to an uninterrupted run: "
                      f"{d['anim_identical']}, {d['stream_identical']}."]
        lines.append("")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--work", type=Path, default=ROOT / "bench" / "work" / "hardening")
    ap.add_argument("--parts", default="content,files,streams,segment_streams,kill,disk")
    ap.add_argument("--streams", type=int, default=10_000)
    ap.add_argument("--segment-streams", type=int, default=2_000)
    ap.add_argument("--cases", default="", help="content part: only these cases (comma-separated), the others kept")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    args.work.mkdir(parents=True, exist_ok=True)
    path = args.out / "hardening.json"
    res = json.loads(path.read_text()) if path.exists() else {}
    res.update({"machine": f"{platform.node()} ({os.cpu_count()} cores)", "date": time.strftime("%Y-%m-%d")})
    parts = args.parts.split(",")
    from pano4d._atomic import atomic_path

    args.out.mkdir(parents=True, exist_ok=True)

    def save() -> None:  # after every part: a run stopped later keeps what it measured
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(res, indent=1, default=str))
        with atomic_path(args.out / "hardening.md") as tmp:
            tmp.write_text(_md(res))

    for name, fn in (("content", lambda: part_content(args.work, args.cases)), ("files", lambda: part_files(args.work)),
                     ("streams", lambda: part_streams(args.work, args.streams)),
                     ("segment_streams", lambda: part_streams(args.work, args.segment_streams, segments=True)),
                     ("kill", lambda: part_kill(args.work)),
                     ("disk", lambda: part_disk(args.work))):
        if name in parts:
            got = fn()
            if name == "content" and args.cases and isinstance(res.get("content"), dict):
                res["content"].update(got)  # the other cases keep their last measurement
            else:
                res[name] = got
            save()
    if not any(p for p in parts):  # --parts "": the tables rebuilt from the JSON
        save()
    print(_md(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
