# engine/liquid: filled in by its issue.
