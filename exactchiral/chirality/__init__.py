"""Chirality: the chiral domain, the chiral joint image, signed and chiral reconstructions (seed 000; seed 002
Part IV)."""
