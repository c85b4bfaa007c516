// Standings in a course (course.hpp has the rules).
#include "records/course.hpp"

#include <algorithm>
#include <map>

namespace pourlab::records {
namespace {

// Fills each step's numbers from `attempts` (all of one trainee), then unlocks in order.
CourseStanding standing_of(const Course& course, const std::string& trainee, const std::vector<const Attempt*>& attempts) {
  CourseStanding s;
  s.trainee = trainee;
  s.steps.resize(course.steps.size());
  std::map<std::string, std::size_t> step_of;
  for (std::size_t i = 0; i < course.steps.size(); ++i) step_of.emplace(course.steps[i].task_name, i);
  for (const Attempt* a : attempts) {
    const auto it = step_of.find(std::filesystem::path(a->task).stem().string());
    if (it == step_of.end()) continue;
    StepStanding& st = s.steps[it->second];
    ++st.attempts;
    if (a->outcome == kAbandoned) continue;  // no verdict: neither best nor passed
    if (!st.best || a->score > *st.best) st.best = a->score;
  }
  bool previous_passed = true;
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    StepStanding& st = s.steps[i];
    st.passed = st.best && *st.best >= course.steps[i].pass_mark;
    st.unlocked = previous_passed;
    if (st.unlocked && !st.passed && !s.next) s.next = i;
    previous_passed = st.passed && st.unlocked;
  }
  return s;
}

}  // namespace

CourseStanding course_standing(const RecordsStore& store, const Course& course, const std::string& trainee) {
  AttemptFilter f;
  f.trainee = trainee;
  const auto attempts = store.attempts(f);
  std::vector<const Attempt*> mine;
  for (const auto& a : attempts) mine.push_back(&a);
  return standing_of(course, trainee, mine);
}

std::vector<CourseStanding> course_standings(const RecordsStore& store, const Course& course, const std::string& trainee) {
  AttemptFilter f;
  f.trainee = trainee;
  const auto attempts = store.attempts(f);
  std::map<std::string, std::vector<const Attempt*>> by_trainee;
  if (!trainee.empty()) by_trainee[trainee];  // a named trainee stands somewhere even with no attempts
  for (const auto& a : attempts) by_trainee[a.trainee].push_back(&a);
  std::vector<CourseStanding> out;
  for (const auto& [name, list] : by_trainee) out.push_back(standing_of(course, name, list));
  return out;
}

nlohmann::json course_json(const Course& course) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : course.steps)
    steps.push_back({{"task", s.task_name}, {"task_file", s.task_path.string()}, {"pass_mark", s.pass_mark}});
  return {{"name", course.name}, {"title", course.title}, {"brief", course.brief}, {"file", course.file.string()},
          {"steps", std::move(steps)}};
}

nlohmann::json standings_json(const Course& course, const std::vector<CourseStanding>& standings) {
  nlohmann::json trainees = nlohmann::json::array();
  for (const auto& s : standings) {
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t i = 0; i < s.steps.size() && i < course.steps.size(); ++i) {
      const StepStanding& st = s.steps[i];
      steps.push_back({{"task", course.steps[i].task_name},
                       {"best", st.best ? nlohmann::json(*st.best) : nlohmann::json(nullptr)},
                       {"attempts", st.attempts},
                       {"passed", st.passed},
                       {"unlocked", st.unlocked}});
    }
    trainees.push_back({{"trainee", s.trainee},
                        {"completed", s.completed()},
                        {"next", s.next ? nlohmann::json(course.steps[*s.next].task_name) : nlohmann::json(nullptr)},
                        {"steps", std::move(steps)}});
  }
  return {{"course", course_json(course)}, {"trainees", std::move(trainees)}};
}

}  // namespace pourlab::records
