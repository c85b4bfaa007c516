# tests/tracker: filled in by its issue.
