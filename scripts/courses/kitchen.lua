-- In the kitchen: the cooking exercises, from pouring by eye to carrying a full bowl.
-- A course file (docs/records.md, "Courses"): each exercise{} names a task under
-- scripts/tasks/ and the score that passes it in this course; the next exercise unlocks once
-- the one before it is passed at its mark.
return course {
  title = "In the kitchen",
  brief = "Share a saucepan of stock by eye, fill a line of glasses on a belt, carry a "
    .. "full bowl of soup to the table without spilling, and ladle two bowls from a stirred pot.",
  -- Three equal shares by eye: pouring to a mark with no mark.
  exercise { task = "share_stock", pass_mark = 70 },
  -- Timing a tap to a moving line of glasses.
  exercise { task = "fill_line", pass_mark = 70 },
  -- No pouring at all: the liquid moves with the bowl, and a hard start or stop spills it.
  exercise { task = "carry_soup", pass_mark = 70 },
  -- Ladling from a stirred pot: the soup moves (a flowing body), the ladle fills under it.
  exercise { task = "ladle_soup", pass_mark = 70 },
}
