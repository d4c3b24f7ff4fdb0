# The assets library: filled in by its issue.
