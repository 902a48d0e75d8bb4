"""The README's worked example of ``exactchiral audit``: writes a small COLMAP text model and audits it.

The model (``examples/audit_model/``, exact decimals):

* image 1: the non-unit quaternion q = (2, 1, 0, 0) (the rotation of q / |q| about x), t = 0: its principal plane
  is 4 Y + 3 Z = 0; point 1 = (0, 3, -4) lies exactly on it and point 2 = (0, 3.00000000000000001, -4) 1e-17
  in front of it (the nearest double of 3.00000000000000001 is 3: float code cannot see the difference);
* image 2: identity at (0, 0, -10); image 4: turned 90 degrees about y, at (-10, 0, 0), looking at the scene;
* image 3: a mirrored pose — at the centre of image 2 but turned by 180 degrees about y: it looks away from the
  scene, and every point it observes is behind it;
* points 3..6: in front of images 1, 2, 4.

    python examples/audit_example.py [DIR]          # writes DIR (default examples/audit_model) and audits it
"""

from __future__ import annotations

import sys
from fractions import Fraction as Fr
from pathlib import Path

import numpy as np

from exactchiral.cli import main
from exactchiral.sfm import write_colmap_text
from exactchiral.sfm.model import SfMModel

POSES = [[2, 1, 0, 0, 0, 0, 0],            # qw qx qy qz tx ty tz
         [1, 0, 0, 0, 0, 0, 10],
         [0, 0, 1, 0, 0, 0, -10],
         [1, 0, -1, 0, 0, 0, 10]]
POINTS = [[0, 3, -4], [0, Fr("3.00000000000000001"), -4], [1, 2, 3], [Fr(1, 4), Fr(1, 2), 1], [-1, 1, 2],
          [2, -1, Fr(5, 2)]]
TRACKS = [[0, 1, 3], [0, 1, 3], [0, 1, 2, 3], [0, 1, 2, 3], [0, 1, 2], [0, 1, 2, 3]]


def model() -> SfMModel:
    poses = [[Fr(v) for v in p] for p in POSES]
    pts = [[Fr(v) for v in p] for p in POINTS]
    oi = np.array([i for tr in TRACKS for i in tr])
    op = np.array([k for k, tr in enumerate(TRACKS) for _ in tr])
    return SfMModel("example", "example", "colmap", np.arange(1, 5), [f"view{i}.jpg" for i in range(1, 5)],
                    np.array(poses, dtype=float), lambda i: poses[i], np.arange(1, len(pts) + 1),
                    np.array(pts, dtype=float), lambda k: pts[k], oi, op, np.full((4, 4), np.nan), ["colmap"] * 4, [])


def write(d: Path) -> None:
    m = model()
    write_colmap_text(d, m, exact=([[Fr(v) for v in p] for p in POSES], [[Fr(v) for v in p] for p in POINTS]))


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent / "audit_model"
    write(out)
    print(f"$ exactchiral audit {out.name}")
    main(["audit", str(out)])
