# tests/task: filled in by its issue.
