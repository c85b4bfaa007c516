# game/task: filled in by its issue.
