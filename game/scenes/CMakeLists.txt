# game/scenes: built-in scenes of pourlab sim (issue 3); filled in by its owner.
