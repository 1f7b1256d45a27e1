"""Compression of mesh animations: the paper's trajectory autoencoder in a ``.p4d`` stream.

Along the stream's seams: :mod:`~pano4d.codec.encode` (training, rate control, the
stream), :mod:`~pano4d.codec.decode` (NumPy), :mod:`~pano4d.codec.rate` (planning),
:mod:`~pano4d.codec.layout` (the decoder's tensors, shared by all of them),
:mod:`~pano4d.codec.bitstream` (integer coding of the codes),
:mod:`~pano4d.codec.connectivity` (Draco) and :mod:`~pano4d.codec.container` (sections).
"""

from pano4d.codec.container import StreamSegment, pack_segments, segments_of
from pano4d.codec.decode import Decoded, decode, decode_segments, save_decoded
from pano4d.codec.encode import EncodeOptions, EncodeReport, RateWarning, add_colors, encode
from pano4d.io.animation import Animation, load_animation, save_animation, validate_animation

__all__ = ["Animation", "Decoded", "EncodeOptions", "EncodeReport", "RateWarning", "StreamSegment", "add_colors",
           "decode", "decode_segments", "encode", "load_animation", "pack_segments", "save_animation", "save_decoded",
           "segments_of",
           "validate_animation"]
