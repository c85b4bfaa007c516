#pragma once
// Loading a course file (docs/records.md, "Courses") in the task sandbox (game/script): the
// same rules as a task (no io, budgets, memory cap). The file reads
//
//   return course {
//     title = "Pouring basics",
//     brief = "From catching a stream to a 1:4 dilution.",
//     exercise { task = "catch", pass_mark = 60 },          -- scripts/tasks/catch.lua
//     exercise { task = "pour_to_mark.lua", pass_mark = 70 },
//   }
//
// `task` is a file under scripts/tasks/ (with or without .lua). Everything is checked: an
// unknown key, a missing or unreadable task file, a task named twice, a pass mark that is not
// a number in 0..100, no exercise at all -- each a ScriptError (an InputError, exit 2)
// "scripts/courses/x.lua:LINE: message" at the line that says it.
#include <filesystem>
#include <string>

#include "records/course.hpp"

namespace pourlab::records {

/// Loads and checks the course file at `path`. `scripts_dir` holds tasks/ and courses/;
/// empty: the folder above the file's when it is in a folder named courses, else the source
/// tree's scripts/.
Course load_course(const std::filesystem::path& path, const std::filesystem::path& scripts_dir = {});

/// What `--course NAME|FILE` means: an existing file, a path ending in .lua, else
/// scripts_dir/courses/NAME.lua (scripts_dir empty: the source tree's scripts/). Throws
/// InputError naming the course when there is no such file.
std::filesystem::path course_file(const std::string& name_or_file, const std::filesystem::path& scripts_dir = {});

}  // namespace pourlab::records
