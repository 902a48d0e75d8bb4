"""The calibration layer: seed 002 Part VI — the absolute conic and its dual, the Kruppa equations, the Euclidean
upgrade from a quasi-affine reconstruction, focal lengths from F, rotating cameras.  Exact on scenes built with
known rational K, Cayley rotations and centres; float optimisation through scipy."""
