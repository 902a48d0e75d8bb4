"""The invariants layer: seed 002 Part III, projective invariants of points and lines in P^3 (six points, four
lines, the transversal invariants, Gros-Quan's geometric approach, Carlsson's double algebra), computed exactly."""
