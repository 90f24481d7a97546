"""The lab report: a document model built from a session, and its HTML writer (no Qt).

The PDF writer paints the same document through Qt, so it lives in :mod:`gyrosoft.ui.report_pdf`.
"""
