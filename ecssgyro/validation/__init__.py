"""FMM validation (5.5c, 5.5i): the model's predictions set against measured records.

This room sits above `verify` and `sim` because it needs both: the model's parameters and
the record analyses. `report` lays its results out; nothing below imports it.
"""
