"""Files as Windows treats them: names it refuses, and files another program holds open.

Plain Python below :mod:`gyrosoft.settings`, so that the settings file, the exports and the
sessions all refuse and report the same things in the same words.
"""
