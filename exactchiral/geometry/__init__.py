"""Cameras, centres, principal rays, depth, epipoles, arrangements and homographies (exact, over Q)."""

from .arrangement import Arrangement, epipole
from .camera import N_INF, Camera, as_camera, as_point, camera_from_blocks, camera_from_ray
from .homography import apply, as_homography, delta, last_row

__all__ = ["Arrangement", "Camera", "N_INF", "apply", "as_camera", "as_homography", "as_point",
           "camera_from_blocks", "camera_from_ray", "delta", "epipole", "last_row"]
