# Filled in by the adapter of this area.
