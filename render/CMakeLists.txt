# The render library: filled in by its issue.
