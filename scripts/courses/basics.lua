-- Pouring basics: the five exercises from the easiest motion to the finest control.
-- A course file (docs/records.md, "Courses"): each exercise{} names a task under
-- scripts/tasks/ and the score that passes it in this course; the next exercise unlocks once
-- the one before it is passed at its mark.
return course {
  title = "Pouring basics",
  brief = "Catch a falling stream, pour to a mark, skim with a ladle, share a saucepan "
    .. "by eye, and finish with a 1:4 dilution.",
  -- Catching asks only for a steady hand under the tap.
  exercise { task = "catch", pass_mark = 70 },
  -- Pouring to a mark adds slowing down as the level nears it.
  exercise { task = "pour_to_mark", pass_mark = 70 },
  -- The ladle: dipping, lifting full and pouring without a drip.
  exercise { task = "skim", pass_mark = 70 },
  -- Three equal shares by eye: pouring to a mark with no mark.
  exercise { task = "share_stock", pass_mark = 70 },
  -- Two liquids and a ratio: the finest control of the five.
  exercise { task = "dilution", pass_mark = 75 },
}
