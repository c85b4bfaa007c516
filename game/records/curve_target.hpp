#pragma once
// What an exercise's pour curve is about (the JSON of pour_curve.hpp, as the records keep it):
// the target vessel's volume against time with its marks -- the plot of the report's attempt
// page and of the game's result screen. JSON only (no world), so both can read stored curves.
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace pourlab::records {

/// The vessel an exercise is about -- the first marked one, else the held one, else the
/// first -- with its total volume (all kinds) at each time and its marks.
struct TargetSeries {
  std::string vessel;
  std::vector<double> t, volume;
  std::vector<std::pair<double, std::string>> marks;  // volume (cc), label ("" = none)
};
TargetSeries target_series(const nlohmann::json& curve);

/// A JSON array of numbers as doubles (anything else in it reads 0; not an array: empty).
std::vector<double> curve_numbers(const nlohmann::json& j);

}  // namespace pourlab::records
