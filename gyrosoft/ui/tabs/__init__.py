"""The window's analysis tabs, each a package of its own that knows only the Workspace, the job
runner and the window's public methods; a tab never imports another."""
