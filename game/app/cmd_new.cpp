// pourlab new NAME: writes a commented starting task, NAME.lua (in the current folder, or at
// the path given: scripts/tasks/NAME), that passes
// `pourlab check`: a cup to pour into a beaker, a demo that does it, and a fair score. It
// refuses to overwrite a file, and a NAME that is not a plain file name.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"

namespace pourlab::app {
namespace {

constexpr const char* kTemplate = R"(-- %NAME%.lua: a new exercise (scripts/README.md is the guide; scripts/types/pourlab.lua
-- lets an editor complete the API). Check it with `pourlab check %NAME%.lua`, play it with
-- `pourlab play %NAME%.lua --input demo`, and see what an idle trainee gets with --input still.
local scoring = require("scoring")
local poses = require("poses")

local TARGET = 150  -- cc the trainee should pour into the beaker

---@type Task
local task = {
  title = "%NAME%",
  brief = "Pour " .. TARGET .. " cc from the cup into the beaker.",
  time_limit = 15,  -- seconds
}

-- Build the scene: the beaker on the table, the cup the trainee holds.
function task.setup(scene)
  scene:add_vessel { name = "beaker", shape = "cylinder:r=4.5,h=14,wall=0.2", position = { 0, 0, 0 } }
  local beaker = scene:vessel("beaker")
  beaker:add_mark(TARGET, TARGET .. " cc")
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10,wall=0.3", position = { -9, 14, 0 },
                     held = true, contents = { water = 200 }, pour_model = "weir" }
end

-- After every step (1/120 s): keep the HUD current. print() goes to the terminal.
function task.update(scene, dt)
  scene:hud(string.format("Beaker: %.0f of %d cc", scene:vessel("beaker"):volume(), TARGET))
end

-- Score what the trainee did: no spill only counts as far as the beaker was filled, so an
-- idle trainee scores nothing (pourlab check insists on 10 or less).
function task.score(scene)
  local v = scene:vessel("beaker"):volume()
  local spilled = scene:ledger().spilled
  local items = {
    scoring.graded("distance from the target", math.abs(v - TARGET), "cc", 70, 3, 50,
      scoring.describe_error(v, TARGET) .. " the target"),
    scoring.scaled(scoring.graded("spilled", spilled, "cc", 30, 0, 20,
      string.format("%.0f cc missed the beaker", spilled)), v / TARGET),
  }
  scoring.hint(items[1], v < TARGET and "keep pouring up to the mark" or "tip back sooner as the level nears the mark")
  scoring.hint(items[2], spilled > 0.5 and "bring the cup's lip over the beaker before tilting"
    or "fill the beaker: these points count as much as you poured")
  return scoring.result(items, math.abs(v - TARGET) <= 10 and spilled <= 10)
end

-- A demonstration that passes: the held vessel's pose at time t.
local pour = poses.pourer { vessel = "cup", over = { 0, 0 }, y = 14, amount = TARGET,
                            start = 0.5, travel = 1.5, fast = 40, slow = 10, near = 30 }
function task.demo(scene, t) return pour(scene, t) end

return task
)";

struct NewArgs {
  std::string name;
};

int run_new(const NewArgs& a) {
  std::filesystem::path path(a.name);
  if (path.extension() != ".lua") path += ".lua";
  const std::string stem = path.stem().string();
  bool ok = !stem.empty() && stem.size() <= 64;
  for (char c : stem) ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
  if (!ok || !(stem[0] >= 'a' && stem[0] <= 'z'))
    throw InputError("new: " + quote(a.name, 200) +
                     ": the name must be a lowercase letter then lowercase letters, digits or _ (at most 64), "
                     "e.g. fill_three_glasses");
  std::error_code ec;
  if (std::filesystem::exists(path, ec) || ec)
    throw InputError("new: " + quote(path.string(), 200) + " exists already; it is left as it is (choose another name)");
  std::string text = kTemplate;
  for (std::size_t at = text.find("%NAME%"); at != std::string::npos; at = text.find("%NAME%", at))
    text.replace(at, 6, stem);
  write_file_atomically(path, text, "task file");
  std::cout << "wrote " << path.string() << " (check it: pourlab check " << path.string() << ")\n";
  return 0;
}

}  // namespace

void register_new(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<NewArgs>();
  auto* cmd = app.add_subcommand("new", "Write a commented starting task NAME.lua that passes `pourlab check`\n"
                                        "(refuses to overwrite a file). Exit 0, or 2 for a bad or taken name.");
  cmd->add_option("name", args->name, "The task's name, or a path ending in it: fill_glasses, scripts/tasks/fill_glasses")
      ->required();
  cmd->callback([args, &selected] { selected.run = [args] { return run_new(*args); }; });
}

}  // namespace pourlab::app
