#include "app/course_menu.hpp"

#include <cmath>
#include <cstdio>

namespace pourlab::app {
namespace {

std::string whole(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", std::round(v));
  return buf;
}

}  // namespace

std::vector<CourseMenuEntry> course_menu(const records::Course& course, const records::CourseStanding* standing) {
  std::vector<CourseMenuEntry> out;
  for (std::size_t i = 0; i < course.steps.size(); ++i) {
    const records::CourseStep& step = course.steps[i];
    CourseMenuEntry e;
    e.task = step.task_path;
    const std::string mark = whole(step.pass_mark) + " to pass";
    if (standing == nullptr || i >= standing->steps.size()) {
      e.stats = mark;
      out.push_back(std::move(e));
      continue;
    }
    const records::StepStanding& s = standing->steps[i];
    e.passed = s.passed;
    e.locked = !s.unlocked;
    if (e.locked) {
      // What opens it: the step the trainee is on (the first unlocked one not passed yet).
      const std::size_t on = standing->next.value_or(i == 0 ? 0 : i - 1);
      const records::CourseStep& first = course.steps[on];
      e.stats = "locked: pass " + first.task_name + " first";
      e.locked_why = "Pass " + first.task_name + " with " + whole(first.pass_mark) +
                     " or more first: the exercises of \"" + course.title + "\" open one at a time, in order.";
    } else if (s.attempts == 0) {
      e.stats = "not tried yet, " + mark;
    } else {
      e.stats = (s.best ? "best " + whole(*s.best) + " / 100" : std::string("no finished attempt")) + " in " +
                std::to_string(s.attempts) + (s.attempts == 1 ? " attempt" : " attempts") +
                (e.passed ? ", passed" : ", " + mark);
    }
    out.push_back(std::move(e));
  }
  return out;
}

render::Card locked_card(const std::string& title, const CourseMenuEntry& entry) {
  render::Card c;
  c.kicker = title;
  c.headline = "Locked";
  c.tone = render::Tone::neutral;
  c.paragraphs = {entry.locked_why};
  return c;
}

}  // namespace pourlab::app
