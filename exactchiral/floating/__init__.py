"""The float backend: the exact API's functions over numpy float64 arrays (numpy in, numpy out).

It exists so that every exact answer can be compared with what ordinary floating-point code would have said.
Exact code never imports it.
"""
