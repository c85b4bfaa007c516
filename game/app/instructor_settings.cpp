#include "app/instructor_settings.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"
#include "view/ui_words.hpp"

namespace pourlab::app {

InstructorSettings parse_settings(const std::string& text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(at(name, "byte " + std::to_string(e.byte) + ": not valid JSON (the settings are one JSON object)"));
  } catch (const nlohmann::json::out_of_range&) {  // 1e999: valid JSON, but no double
    throw InputError(at(name, "holds a number too large for a double (over 1.8e308)"));
  }
  if (!j.is_object()) throw InputError(at(name, "the settings must be one JSON object, e.g. {\"allow_pause\": false}"));
  InstructorSettings s;
  for (const auto& [key, value] : j.items()) {
    const auto bad = [&](const std::string& want) { return InputError(at(name, "key " + quote(key) + ": " + want)); };
    if (key == "hide_volumes" || key == "allow_pause") {
      if (!value.is_boolean()) throw bad("must be true or false");
      (key == "hide_volumes" ? s.hide_volumes : s.allow_pause) = value.get<bool>();
    } else if (key == "max_attempts") {
      if (!value.is_number_integer() || value.get<long long>() < 0 || value.get<long long>() > kMaxAttemptsLimit)
        throw bad("must be a whole number from 0 (no limit) to " + std::to_string(kMaxAttemptsLimit));
      s.max_attempts = static_cast<int>(value.get<long long>());
    } else {
      throw bad("unknown setting (the settings are hide_volumes, allow_pause, max_attempts)");
    }
  }
  return s;
}

InstructorSettings load_settings(const std::filesystem::path& file) {
  const std::string name = escaped(file.string(), 200);
  return parse_settings(read_file(file, 64 * 1024, "settings file"), name);
}

std::vector<std::string> hide_volumes(const std::vector<std::string>& lines, const std::vector<view::Mark>& marks) {
  const auto is_mark = [&](double v) {
    for (const auto& m : marks)
      if (std::abs(m.volume - v) < 0.5) return true;
    return false;
  };
  std::vector<std::string> out;
  for (const auto& line : lines) {
    std::string o;
    std::size_t i = 0;
    while (i < line.size()) {
      const bool starts = std::isdigit(static_cast<unsigned char>(line[i])) &&
                          (i == 0 || !std::isalnum(static_cast<unsigned char>(line[i - 1])));
      if (!starts) {
        o += line[i++];
        continue;
      }
      std::size_t j = i;
      while (j < line.size() && (std::isdigit(static_cast<unsigned char>(line[j])) || line[j] == '.')) ++j;
      std::size_t k = j;
      while (k < line.size() && line[k] == ' ') ++k;
      const bool volume = line.compare(k, 2, "cc") == 0 || line.compare(k, 2, "ml") == 0;
      const std::string number = line.substr(i, j - i);
      o += volume && !is_mark(std::strtod(number.c_str(), nullptr)) ? "--" : number;
      i = j;
    }
    out.push_back(std::move(o));
  }
  return out;
}

void hide_card_volumes(render::Card& card, const std::vector<view::Mark>& marks, const std::string& language) {
  card.paragraphs = hide_volumes(card.paragraphs, marks);
  for (auto& row : card.table) row = hide_volumes(row, marks);
  card.hints = hide_volumes(card.hints, marks);
  card.notes = hide_volumes(card.notes, marks);
  if (card.plot) card.plot->hide_scale = true;
  card.notes.push_back(view::tr(view::Word::volumes_hidden, language));
}

}  // namespace pourlab::app
