"""Synthetic 4D humans with exact ground truth, built on the ``anny`` body model.

The only stage that imports ``anny``. Subjects (:func:`sample_subjects`), poses
(:data:`POSE_LIBRARY`, :func:`random_poses`), motions (:data:`MOTIONS`), scan simulation
(:func:`simulate_scan`), ground truth (:class:`GroundTruth`) and data sets on disk.
"""

from pano4d.synth.body import BodyModel, get_body_model
from pano4d.synth.datasets import color_truth, make_faust, make_motion, make_training_set
from pano4d.synth.groundtruth import (
    GroundTruth,
    correspondence_error,
    ground_truth_map,
    load_ground_truth,
    scan_ground_truth,
)
from pano4d.synth.humans import Subject, pose_bodies, sample_subjects
from pano4d.synth.motions import MOTIONS, Motion, get_motion, motion_poses
from pano4d.synth.poses import DOFS, LIMITS, POSE_LIBRARY, POSES, NamedPose, get_pose, poses_in_split, random_poses
from pano4d.synth.scan import METHODS, Scan, ScanOptions, simulate_scan

__all__ = [
    "DOFS", "LIMITS", "METHODS", "MOTIONS", "POSES", "POSE_LIBRARY", "BodyModel", "GroundTruth", "Motion",
    "NamedPose", "Scan", "ScanOptions", "Subject", "correspondence_error", "get_body_model", "get_motion",
    "color_truth", "get_pose", "ground_truth_map", "load_ground_truth", "make_faust", "make_motion", "make_training_set",
    "motion_poses", "pose_bodies", "poses_in_split", "random_poses", "sample_subjects", "scan_ground_truth",
    "simulate_scan",
]
