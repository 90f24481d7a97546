"""The window: the only package that imports Qt. A thin view over the plain-Python model."""
