# counterexample to: every signed reconstruction with m = 3 cameras can be made chiral by a homography
from exactchiral import Camera
from exactchiral.chirality.reconstruction import Reconstruction
cameras = [Camera(M) for M in [[[0, -1, 0, 0], [0, 0, -1, 0], [1, 0, -1, 1]], [[0, -1, 0, 0], [0, 0, -1, 0], [1, 0, -1, -1]], [[-2, 0, -1, 0], [2, -1, 1, 0], [0, 0, 1, 2]]]]
points = [[0, 0, 0, -1], [1, 0, 1, -1], [-1, 0, -1, -1], [0, 0, 0, -1], [0, 0, 0, -1]]
reconstruction = Reconstruction(cameras, points)
