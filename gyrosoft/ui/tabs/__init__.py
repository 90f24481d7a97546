"""The window's analysis tabs, each a package or module of its own that knows only the Workspace,
the job runner and the window's public methods."""
