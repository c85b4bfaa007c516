// The session loop (session.hpp). Wall-clock timing here only measures; it never decides
// what the world does (headless runs step a fixed number of slots per frame).
#include "task/session.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>

#include "task/data_dir.hpp"
#include "task/input_demo.hpp"
#include "task/task_script.hpp"
#include "core/text_quote.hpp"

namespace pourlab::task {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool finite(const geometry::Pose& p) {
  return std::isfinite(p.position.x()) && std::isfinite(p.position.y()) && std::isfinite(p.position.z()) &&
         std::isfinite(p.orientation.theta) && std::isfinite(p.orientation.phi) &&
         std::isfinite(p.orientation.psi);
}

}  // namespace

std::filesystem::path default_scripts_dir(const std::filesystem::path& task) {
  std::error_code ec;
  const auto abs = std::filesystem::weakly_canonical(task, ec);
  if (!ec && abs.parent_path().filename() == "tasks") return abs.parent_path().parent_path();
  return data_dir() / "scripts";
}

Session::Session(SessionOptions options) : options_(std::move(options)) {
  if (options_.scripts_dir.empty()) options_.scripts_dir = default_scripts_dir(options_.task);
  const TaskSource source = read_task_source(options_.task, options_.scripts_dir);
  task_file_ = source.chunk_name;
  task_hash_ = source.hash;

  script::SandboxOptions box;
  box.scripts_dir = options_.scripts_dir;
  box.task_dir = options_.task.has_parent_path() ? options_.task.parent_path() : std::filesystem::path(".");
  box.limits = options_.limits;
  // math.random: the world's script stream (World::script_random_bits), seeded by the
  // session's seed, so a script's random choices repeat with the seed and travel with the
  // world; a stream apart from the particles', so drawing numbers never moves the liquid.
  box.seed = options_.seed;
  box.random_bits = [this] { return scene_.script_random_bits(); };
  box.print = options_.print;
  scene_.def.seed = options_.seed;
  scene_.language = options_.language;
  script_ = std::make_unique<TaskScript>(source, std::move(box), scene_);
  script_->setup();
  scene_.ensure_world();  // a task with no vessels still gets its (empty) world
  scene_.in_setup = false;
  scene_.held_changed = false;  // a hold in setup is where the hand starts, not a hand-over
}

Session::~Session() = default;

const std::string& Session::task_file() const { return task_file_; }
const std::filesystem::path& Session::task_path() const { return options_.task; }
std::uint64_t Session::task_hash() const { return task_hash_; }
const std::string& Session::title() const { return script_->title(); }
const std::string& Session::brief() const { return script_->brief(); }
const std::string& Session::pass_rule() const { return script_->pass_rule(); }
const std::string& Session::set() const { return script_->set(); }
bool Session::bubble_level() const { return script_->bubble_level(); }
double Session::time_limit() const { return script_->time_limit(); }
bool Session::has_demo() const { return script_->has_demo(); }
const liquid::World& Session::world() const { return *scene_.world; }
const script::ScriptConsole& Session::console() const { return script_->console(); }
double Session::time() const { return scene_.world->time(); }

std::unique_ptr<PoseInput> Session::demo_input() {
  if (!script_->has_demo())
    throw script::ScriptError(script::Rule::task_api, task_file_, 0,
                              "the task has no demo(scene, t); give one, or choose another --input");
  return std::make_unique<DemoInput>(*script_);
}

void Session::set_input(std::unique_ptr<PoseInput> input) {
  input_ = std::move(input);
  if (input_) input_->declare_controls(controls());
}

std::vector<ControlDecl> Session::controls() const {
  std::vector<ControlDecl> out;
  for (const auto& c : scene_.controls) out.push_back({c.name, c.button});
  return out;
}

void Session::normalise_controls(InputSample& sample) const {
  sample.controls.resize(scene_.controls.size(), 0.0);
  for (std::size_t i = 0; i < sample.controls.size(); ++i) {
    double& v = sample.controls[i];
    if (!std::isfinite(v))
      throw InputError(at(input_ ? escaped(input_->name(), 200) : "input",
                          "gave control '" + scene_.controls[i].name + "' a value that is not finite"));
    v = scene_.controls[i].button ? (v >= 0.5 ? 1.0 : 0.0) : std::clamp(v, 0.0, 1.0);
  }
}

void Session::advance_moves(double t) {
  liquid::World& w = *scene_.world;
  for (const auto& m : scene_.moves) w.set_pose(scene_.vessel_id(m.vessel), m.at(t));
  std::erase_if(scene_.moves, [&](const script::VesselMove& m) { return t >= m.start + m.seconds; });
}

int Session::run_steps(int slots) {
  last_input_ms_ = last_sim_ms_ = last_script_ms_ = 0;
  int taken = 0;
  for (int i = 0; i < slots && !finished(); ++i)
    if (one_slot()) ++taken;
  return taken;
}

int Session::run_for(double wall_dt) {
  const double dt = scene_.world->def().dt;
  owed_ += std::max(0.0, wall_dt);
  int due = static_cast<int>(std::floor(owed_ / dt));
  const int cap = scene_.world->def().max_catch_up_steps;
  if (due > cap) {
    due = cap;
    owed_ = 0;  // a hitch is dropped, not owed (the world would otherwise race to catch up)
  } else {
    owed_ -= due * dt;
  }
  return run_steps(due);
}

bool Session::one_slot() {
  liquid::World& w = *scene_.world;
  const double dt = w.def().dt;
  const liquid::VesselId held = scene_.held >= 0 ? scene_.vessel_id(scene_.held) : liquid::VesselId{};

  auto t0 = Clock::now();
  InputSample sample;
  // A task with controls asks the input every step even when no vessel is held (a conveyor
  // of glasses under a tap the trainee opens): the pose is then unused.
  if (held.valid() || !scene_.controls.empty()) {
    if (held.valid()) sample.pose = w.vessel(held).pose;
    // scene:hold handed over: the hand now holds this vessel where it stands (no jump).
    if (scene_.held_changed && input_ && held.valid()) input_->re_anchor(sample.pose);
    scene_.held_changed = false;
    if (input_) sample = input_->sample(w.time() + dt, sample.pose);
  } else if (input_) {
    input_->skip();  // the recorder writes this slot's sample all the same: a replay steps past it
  }
  normalise_controls(sample);
  last_input_ms_ += ms_since(t0);
  if (hook_) hook_(steps_, sample);
  if (!sample.valid) {
    input_message_ = sample.message.empty() ? "the input has nothing to say" : sample.message;
    return false;
  }
  input_message_.clear();
  if (held.valid()) {
    if (!finite(sample.pose))
      throw InputError(at(input_ ? escaped(input_->name(), 200) : "input", "gave a pose that is not finite at t = " +
                                                               std::to_string(w.time() + dt) + " s"));
    w.set_pose(held, sample.pose);
  }
  scene_.control_values = sample.controls;
  advance_moves(w.time() + dt);
  for (std::size_t i = 0; i < scene_.schedules.size(); ++i)
    if (!scene_.schedules[i].intervals.empty())
      w.set_tap(w.tap_id(i), scene_.schedules[i].on_at(w.time()));

  t0 = Clock::now();
  try {
    w.step();
  } catch (const liquid::LimitError& e) {
    // The world's limit (particles in flight): named at the task line that made the tap or
    // the vessel whose liquid it was.
    const auto& lines = e.source == liquid::LimitError::Source::tap ? scene_.tap_lines : scene_.vessel_lines;
    const bool known = e.source != liquid::LimitError::Source::none && e.index < lines.size();
    throw script::ScriptError(script::Rule::runtime, known ? lines[e.index].file : task_file_,
                              known ? lines[e.index].line : 0, e.what());
  }
  const double sim = ms_since(t0);
  last_sim_ms_ += sim;
  sim_ms_total_ += sim;
  ++steps_;

  t0 = Clock::now();
  dispatch_events();
  script_->update(dt);
  check_finished();
  const double scr = ms_since(t0);
  last_script_ms_ += scr;
  script_ms_total_ += scr;
  return true;
}

void Session::dispatch_events() {
  liquid::World& w = *scene_.world;
  for (const auto& e : w.take_events()) {
    TaskEvent te;
    te.type = liquid::event_name(e.type);
    if (!script_->has_handler(te.type)) continue;
    if (e.vessel.valid()) te.vessel = w.vessel(e.vessel).name;
    if (e.other.valid()) te.other = w.vessel(e.other).name;
    te.volume_cc = e.volume_cc;
    te.time = e.time_s;
    script_->event(te);
  }
}

void Session::check_finished() {
  if (finished()) return;
  if (scene_.finish) end("task");
  else if (scene_.world->time() >= script_->time_limit() - 1e-9) end("time");
}

void Session::end(const std::string& reason) {
  if (finished()) return;
  finish_reason_ = reason;
  TaskEvent e;
  e.type = "finished";
  e.reason = reason;
  e.time = scene_.world->time();
  script_->event(e);
}

TaskScore Session::score() {
  if (!finished()) end("frames");
  return script_->score();
}

double Session::sim_ms_per_step() const { return steps_ > 0 ? sim_ms_total_ / static_cast<double>(steps_) : 0.0; }
double Session::script_ms_per_step() const { return steps_ > 0 ? script_ms_total_ / static_cast<double>(steps_) : 0.0; }

}  // namespace pourlab::task
