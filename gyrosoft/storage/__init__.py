"""Files: exports of recordings (and, later, the session file and imports)."""
