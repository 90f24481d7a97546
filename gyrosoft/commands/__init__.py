"""The headless sub-commands of ``gyrosoft``: each takes parsed arguments and its parser."""
