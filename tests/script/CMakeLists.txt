# tests/script: filled in by its issue.
