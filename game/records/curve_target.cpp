// The target vessel's series of a stored pour curve (curve_target.hpp).
#include "records/curve_target.hpp"

namespace pourlab::records {

std::vector<double> curve_numbers(const nlohmann::json& j) {
  std::vector<double> v;
  if (j.is_array())
    for (const auto& x : j) v.push_back(x.is_number() ? x.get<double>() : 0.0);
  return v;
}

TargetSeries target_series(const nlohmann::json& curve) {
  TargetSeries s;
  if (!curve.is_object()) return s;
  const bool has_marks = curve.contains("marks") && curve["marks"].is_array();
  const bool has_vessels = curve.contains("vessels") && curve["vessels"].is_object();
  if (has_marks && !curve["marks"].empty() && curve["marks"][0].is_object())
    s.vessel = curve["marks"][0].value("vessel", "");
  else if (curve.value("held", "") != "")
    s.vessel = curve.value("held", "");
  else if (has_vessels && !curve["vessels"].empty())
    s.vessel = curve["vessels"].begin().key();
  s.t = curve_numbers(curve.value("t", nlohmann::json::array()));
  s.volume.assign(s.t.size(), 0.0);
  if (has_vessels && curve["vessels"].contains(s.vessel) && curve["vessels"][s.vessel].is_object())
    for (const auto& [kind, series] : curve["vessels"][s.vessel].items()) {
      const auto v = curve_numbers(series);
      for (std::size_t i = 0; i < s.volume.size() && i < v.size(); ++i) s.volume[i] += v[i];
    }
  if (has_marks)
    for (const auto& m : curve["marks"])
      if (m.is_object() && m.value("vessel", "") == s.vessel)
        s.marks.emplace_back(m.value("volume_cc", 0.0), m.value("label", std::string()));
  return s;
}

}  // namespace pourlab::records
