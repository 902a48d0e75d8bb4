"""Claims of seed 002, Hartley & Mundy, "Invariant and Calibration-Free Methods in Scene Reconstruction and Object
Recognition": one module per part and section (ids ``hartley-mundy/...``)."""
