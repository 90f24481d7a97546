"""The window's analysis tabs, one package or module each; a tab never imports another."""
