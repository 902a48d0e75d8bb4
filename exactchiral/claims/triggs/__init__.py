"""Claims of seed 001, Triggs, "The Geometry of Projective Reconstruction I" (ids ``triggs/...``)."""
