# The scenes library: filled in by its issue.
