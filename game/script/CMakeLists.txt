# game/script: filled in by its issue.
