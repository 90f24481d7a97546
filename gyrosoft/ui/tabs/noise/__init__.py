"""The Spectra & noise tab (manual tasks 5–14 and the Allan deviation): :mod:`.tab` builds it."""
