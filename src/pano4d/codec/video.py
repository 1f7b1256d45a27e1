"""Atlas frames as video (PyAV's FFmpeg: the encoders its wheels carry).

A tracked segment's texture is one atlas re-filled every frame (:mod:`pano4d.track.texture`):
the same texel shows the same body point in every frame, so a video encoder's motion search
finds almost nothing but the lighting changing. The video file lies inside the ``.p4d``
stream's ``TXTR`` section (``docs/format.md``): WebM for AV1 (the default) and VP9,
which a browser's ``<video>`` plays as it is, MP4 for H.264 and HEVC.

The codec is chosen by measurement (``bench/texture_codec.py`` ->
``docs/benchmarks/texture_codec.md``); rate control searches the encoder's constant-quality
parameter for the best quality whose file meets a bit rate (:func:`smallest_meeting`), so a
short clip meets its rate as well as a long one.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from pano4d.errors import InputError

#: Encoders and their constant-quality option and range (best quality first), pixel format.
CODECS: dict[str, tuple[str, int, int]] = {
    "libx264": ("crf", 0, 51),
    "libx265": ("crf", 0, 51),
    "libsvtav1": ("crf", 1, 63),
    "libvpx-vp9": ("crf", 0, 63),
}
#: The default (``docs/benchmarks/texture_codec.md``).
DEFAULT_CODEC = "libsvtav1"
#: Fixed encoder settings: single thread count so the bytes are the same on every machine
#: with the same FFmpeg build (deterministic), a slow-enough preset.
_OPTIONS: dict[str, dict[str, str]] = {
    # no macroblock tree: with it x264 (core 165, PyAV 18.1.1's wheel) reads memory it never
    # wrote, so two encodes of the same frames differ once the heap holds old data (sides 64,
    # 80-112, 160, 192 px after a heap filled with garbage: 2-8 distinct files in 6-8 encodes;
    # with mbtree=0, or with rc-lookahead=0 or bframes=0, one). It failed the project's CI.
    # The cost: 1598 against 1284 kbit/s at 35.5 dB on the wave atlas (20 frames, 1024^2; a dev
    # run of bench/texture_codec.py's measure with each setting), 1.24x; AV1 stays the default.
    "libx264": {"preset": "medium", "threads": "2", "x264-params": "log-level=error:mbtree=0"},
    "libx265": {"preset": "medium", "x265-params": "log-level=error:pools=2:frame-threads=1"},
    # no temporal filtering: with it one frame in a mini-GOP came out 2-3 dB below the rest
    # (wave atlas, 20 frames: worst frame 33.9 -> 35.6 dB at 5 % more rate, equal mean)
    "libsvtav1": {"preset": "8", "svtav1-params": "lp=2:enable-tf=0"},
    "libvpx-vp9": {"deadline": "good", "cpu-used": "4", "threads": "2", "row-mt": "1", "b:v": "0"},
}
MAX_SIDE = 8192
#: The file each codec's video goes in: WebM for the open codecs (what every browser's
#: ``<video>`` plays: the viewer's), MP4 for H.264 / HEVC.
CONTAINERS = {"libx264": "mp4", "libx265": "mp4", "libsvtav1": "webm", "libvpx-vp9": "webm"}
#: Seconds between key frames (a player seeks to any frame by decoding at most this much).
KEY_INTERVAL_S = 2.0


@dataclass
class VideoReport:
    """What :func:`encode_video` did: codec, the quality parameter it settled on, bytes,
    kbit/s at the frame rate, and the encodes it took."""

    codec: str
    quality: int
    n_bytes: int
    kbps: float
    tries: int


def _encode_once(frames: Callable[[], Iterable[np.ndarray]], size: int, fps: float, codec: str, quality: int) -> bytes:
    import os

    import av

    os.environ.setdefault("SVT_LOG", "1")  # SVT-AV1 prints its configuration at level 3 (info)

    buf = io.BytesIO()
    # bitexact: the muxer writes no random segment UID and no date (the same bytes every run)
    with av.open(buf, "w", format=CONTAINERS[codec], options={"fflags": "+bitexact"}) as box:
        st = box.add_stream(codec, rate=Fraction(fps).limit_denominator(1001))
        st.width = st.height = size
        st.pix_fmt = "yuv420p"
        cc = st.codec_context
        cc.gop_size = max(1, round(KEY_INTERVAL_S * fps))
        # FFmpeg converts RGB with BT.601 in limited range: the stream says so, so a browser
        # (which assumes BT.709 for untagged HD video) converts back the same way
        cc.colorspace = cc.color_primaries = cc.color_trc = 6  # SMPTE 170M (BT.601)
        cc.color_range = 1  # limited ("MPEG")
        opts = dict(_OPTIONS.get(codec, {}))
        opts[CODECS[codec][0]] = str(quality)
        st.options = opts
        for img in frames():
            fr = av.VideoFrame.from_ndarray(np.ascontiguousarray(img, np.uint8), format="rgb24")
            for pkt in st.encode(fr):
                box.mux(pkt)
        for pkt in st.encode():
            box.mux(pkt)
    return buf.getvalue()


#: The rate's fall per step of the constant-quality parameter before two files measure it:
#: ``d ln(rate) / d q``. On the wave atlas (``docs/benchmarks/texture_codec.json``) SVT-AV1
#: falls by 0.06-0.09 a step, VP9 by 0.10-0.11, HEVC and H.264 by 0.14-0.21.
PRIOR_LOG_SLOPE = -0.1


def smallest_meeting(rate_at: Callable[[int], float], lo: int, hi: int, target: float) -> int:
    """The smallest integer ``q`` in ``[lo, hi]`` with ``rate_at(q) <= target``, for a rate that
    falls with ``q`` (``hi`` when none meets): a search that interpolates ``ln(rate)`` linearly
    in ``q`` between the files it has (regula falsi on integers, the bracket always shrinking)
    and stops once it holds a meeting ``q`` whose neighbour below does not. On random falling
    rate curves (its test) it takes 3.9 encodes on average, on the 20-frame wave atlas 5,
    where bisection over SVT-AV1's 63 steps takes 6.

    Parameters
    ----------
    rate_at
        The rate of the file at ``q`` (each call may encode: the search calls it once per ``q``
        and never for a ``q`` it already knows).
    lo, hi
        The parameter's range (best quality first).
    target
        The rate to meet.
    """
    import math

    seen: dict[int, float] = {}

    def r(q: int) -> float:
        if q not in seen:
            seen[q] = rate_at(q)
        return seen[q]

    ok, bad = hi + 1, lo - 1  # smallest q known to meet, largest known not to
    q = (lo + hi) // 2
    sides: list[bool] = []
    while True:
        sides.append(r(q) <= target)
        if sides[-1]:
            ok = min(ok, q)
        else:
            bad = max(bad, q)
        if bad >= hi:
            return hi
        if ok == bad + 1:
            return ok
        two_sided = ok <= hi and bad >= lo
        if two_sided and len(sides) >= 3 and sides[-1] == sides[-2] == sides[-3]:
            # the interpolation keeps landing on one side (regula falsi's slow end): halve
            nxt = (bad + ok) // 2
        else:
            # where ln(rate) crosses ln(target): through the bracket's two ends once both are
            # measured, else extrapolated from the two files nearest it (the prior slope
            # while there is one), and at least as far as the last step
            if two_sided:
                a, b = bad, ok
            else:
                near = sorted(seen, key=lambda x: abs(x - (ok if ok <= hi else bad)))[:2]
                a, b = near[0], (near[1] if len(near) > 1 else None)
            ra = math.log(max(seen[a], 1e-9))
            slope = PRIOR_LOG_SLOPE if b is None else (math.log(max(seen[b], 1e-9)) - ra) / (b - a)
            nxt = int(math.ceil(a + (math.log(target) - ra) / min(slope, -1e-6) - 1e-9))
            if not two_sided and b is not None:
                last = abs(a - b)
                nxt = min(nxt, a - last) if ok <= hi else max(nxt, a + last)
        q = min(max(nxt, bad + 1, lo), ok - 1, hi)  # strictly inside the bracket: it shrinks


def encode_video(frames: Callable[[], Iterable[np.ndarray]], n_frames: int, size: int, fps: float,
                 codec: str = DEFAULT_CODEC, kbps: float | None = None, quality: int | None = None
                 ) -> tuple[bytes, VideoReport]:
    """Encode square RGB frames as a video file (:data:`CONTAINERS`).

    Parameters
    ----------
    frames
        A function returning an iterable of the ``n_frames`` ``(size, size, 3) uint8`` frames
        (called once per rate-control try, so the frames may come from a file).
    n_frames, size
        Frame count and side (even, at most :data:`MAX_SIDE`).
    fps
        Frame rate.
    codec
        One of :data:`CODECS`.
    kbps
        Target bit rate, kbit/s: the best quality whose file is within it
        (:func:`smallest_meeting` over the constant-quality parameter; the lowest quality when
        none is).
    quality
        The constant-quality parameter itself (``kbps`` must be ``None``); default the middle
        of the range.

    Returns
    -------
    (the file's bytes, VideoReport)
    """
    if codec not in CODECS:
        raise InputError(f"unknown texture codec {codec!r} (one of {', '.join(CODECS)})")
    if size % 2 or not 2 <= size <= MAX_SIDE:
        raise InputError(f"texture side {size} must be even and at most {MAX_SIDE}")
    _, lo, hi = CODECS[codec]
    seconds = n_frames / fps

    def rate(b: bytes) -> float:
        return 8.0 * len(b) / seconds / 1000.0

    if kbps is None:
        q = (lo + hi) // 2 if quality is None else int(np.clip(quality, lo, hi))
        data = _encode_once(frames, size, fps, codec, q)
        return data, VideoReport(codec, q, len(data), rate(data), 1)
    files: dict[int, bytes] = {}  # smallest_meeting asks for each q once

    def at(q: int) -> float:
        files[q] = _encode_once(frames, size, fps, codec, q)
        return rate(files[q])

    q = smallest_meeting(at, lo, hi, kbps)
    data, tries = files[q], len(files)
    return data, VideoReport(codec, q, len(data), rate(data), tries)


def _open_video(data: bytes, size: int, source: str | None) -> tuple:
    """``(container, its video stream)`` of a video file whose pictures are ``size x size``;
    :class:`InputError` (one line) if it does not open, has no video stream or another size.
    The caller closes the container."""
    import av

    try:
        box = av.open(io.BytesIO(data), "r")
    except Exception as exc:  # av.error.* (FFmpeg): one line
        raise InputError(f"corrupt TXTR section (the video does not open: {exc})", source) from None
    if not box.streams.video:
        box.close()
        raise InputError("corrupt TXTR section (no video stream)", source)
    st = box.streams.video[0]
    if st.codec_context.width != size or st.codec_context.height != size:
        box.close()
        raise InputError(f"corrupt TXTR section (video {st.codec_context.width}x{st.codec_context.height}, "
                         f"the atlas {size}x{size})", source)
    return box, st


def check_video(data: bytes, n_frames: int, size: int, source: str | None = None) -> None:
    """Check a video file's container without decoding a picture: it opens, holds one video
    stream of ``size x size`` and ``n_frames`` packets (demuxed only: a file cut short or
    padded is refused here, a corrupt picture only when :func:`decode_video` reaches it).

    Raises
    ------
    InputError
        As :func:`decode_video`.
    """
    box, st = _open_video(data, size, source)
    with box:
        try:
            count = sum(1 for p in box.demux(st) if p.size > 0)
        except Exception as exc:
            raise InputError(f"corrupt TXTR section (the video does not demux: {exc})", source) from None
    if count != n_frames:
        raise InputError(f"corrupt TXTR section ({count} video frames, the stream has {n_frames})", source)


def decode_video(data: bytes, n_frames: int, size: int, source: str | None = None) -> Iterable[np.ndarray]:
    """Frames of a video file (WebM or MP4): ``(size, size, 3) uint8`` each, in order.

    Raises
    ------
    InputError
        Not a video, another size, or a frame count other than ``n_frames``.
    """
    box, st = _open_video(data, size, source)
    with box:
        count = 0
        try:
            for fr in box.decode(st):
                if count >= n_frames:
                    raise InputError(f"corrupt TXTR section (more than {n_frames} video frames)", source)
                yield fr.to_ndarray(format="rgb24")
                count += 1
        except InputError:
            raise
        except Exception as exc:
            raise InputError(f"corrupt TXTR section (video frame {count}: {exc})", source) from None
    if count != n_frames:
        raise InputError(f"corrupt TXTR section ({count} video frames, the stream has {n_frames})", source)
