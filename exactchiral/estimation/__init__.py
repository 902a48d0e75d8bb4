"""The estimation layer (beside chirality, above tensors): seed 002 Parts I-II — the camera model and its
KR decomposition, the theory of the fundamental matrix, the 8-point family with normalisation, triangulation (the
certified optimum and the report's other methods), the algebra of bundle adjustment.  Exact where the statement is
algebraic; float versions beside them in numpy; float optimisers come from scipy (an optional package, see
:mod:`exactchiral.optional`), never written by hand."""
