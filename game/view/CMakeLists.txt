# game/view: from the world and the task to the renderer's scene; display options; mouse/gamepad inputs (issue 5).
