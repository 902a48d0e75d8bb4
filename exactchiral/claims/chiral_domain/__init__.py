"""Claims of seed 000, Agarwal, Pryhuber, Sinn, Thomas, "The chiral domain of a camera arrangement": one module per
section (ids ``chiral-domain/...``)."""
