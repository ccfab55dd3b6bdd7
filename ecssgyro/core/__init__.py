"""What every layer stands on: errors, units and quantities, the YAML reader with positions,
array types, reference frames and physical constants. Imports nothing else of ecssgyro."""
