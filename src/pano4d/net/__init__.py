"""Stage ``net``: the per-pixel descriptor network on PDMs (torch lives here)."""

from pano4d.net.hourglass import DescriptorNet, NetConfig
from pano4d.net.inputs import input_of, stack_to_input
from pano4d.net.loss import data_loss, reg_loss, segment_means
from pano4d.net.segmentation import fps_segmentation, make_segmentations

__all__ = [
           "DescriptorNet",
           "NetConfig",
           "data_loss",
           "fps_segmentation",
           "input_of",
           "make_segmentations",
           "reg_loss",
           "segment_means",
           "stack_to_input",
]
