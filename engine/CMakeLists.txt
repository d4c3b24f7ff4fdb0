# The engine library: filled in by its issue.
