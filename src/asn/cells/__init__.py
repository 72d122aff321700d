"""The listing's cell rules, and the 1982 step compiled (:mod:`asn.cells.compiled`)."""
