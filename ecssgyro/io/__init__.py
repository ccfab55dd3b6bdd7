"""File formats the tool writes for other programs: one module per format family."""
