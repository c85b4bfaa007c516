# tests/liquid: filled in by its issue.
