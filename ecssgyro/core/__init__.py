"""What every layer stands on: errors, units and quantities, the YAML reader with positions,
array types, reference frames, physical constants and atomic file writes. Imports nothing
else of ecssgyro."""
