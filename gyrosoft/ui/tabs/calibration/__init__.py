"""The calibration tab: positions (guided plans on the dividing head, recordings, tables), the
methods of the lab manual on them, the frequency check, and what is kept in the session."""
