"""What every layer stands on: errors, units, quantities, the safe YAML reader, files."""
