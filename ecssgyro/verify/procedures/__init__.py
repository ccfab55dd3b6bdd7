"""Procedures, one module per family of clause 5.4; `base` holds what they share and
`verify.registry` is the table of which metric each family verifies."""
