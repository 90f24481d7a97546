"""Pure functions over recorded samples: they take arrays and return dataclasses or arrays."""
