# engine/tracker: filled in by its issue.
