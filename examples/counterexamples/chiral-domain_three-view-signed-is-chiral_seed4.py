# counterexample to: every signed reconstruction with m = 3 cameras can be made chiral by a homography
from exactchiral import Camera
from exactchiral.chirality.reconstruction import Reconstruction
cameras = [Camera(M) for M in [[[0, 1, 0, 0], [-5, 0, 3, -1], [6, -3, 2, 3]], [[0, 1, 0, -1], [0, 1, 1, 0], [-1, 0, 0, 2]], [[4, 4, 4, 6], [-4, 0, -1, -2], [-3, 1, 3, 1]]]]
points = [[0, 3, 0, 2], [-1, 0, 0, 0], [-1, 0, 0, 0], [-1, 0, 0, 0], [-9, -15, 0, 0]]
reconstruction = Reconstruction(cameras, points)
