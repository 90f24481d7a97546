"""Devices, the acquisition engine, and the buffers that carry raw codes between threads."""
