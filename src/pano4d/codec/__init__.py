"""Compression of mesh animations: the paper's trajectory autoencoder in a ``.p4d`` stream."""

from pano4d.codec.codec import Decoded, EncodeOptions, EncodeReport, RateWarning, decode, encode
from pano4d.io.animation import Animation, load_animation, save_animation, validate_animation

__all__ = ["Animation", "Decoded", "EncodeOptions", "EncodeReport", "RateWarning", "decode", "encode", "load_animation",
           "save_animation", "validate_animation"]
