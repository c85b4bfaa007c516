# tests/replays: filled in by its issue.
