#include "records/pour_curve.hpp"

#include <cmath>

#include "geometry/geometry.hpp"

namespace pourlab::records {
namespace {

double rounded(double x, double unit) { return std::round(x / unit) * unit; }
constexpr double kPi = 3.14159265358979323846;

}  // namespace

void PourCurveSampler::observe(const script::SceneBinding& scene) {
  if (!scene.world) return;
  const long slot = static_cast<long>(std::floor(scene.world->time() * kCurveHz + 1e-9));
  if (slot > last_slot_) keep(scene);
}

void PourCurveSampler::finish(const script::SceneBinding& scene) {
  if (!scene.world) return;
  if (!t_.empty() && t_.back() == rounded(scene.world->time(), 1e-3)) return;
  keep(scene);
}

void PourCurveSampler::keep(const script::SceneBinding& scene) {
  const liquid::World& w = *scene.world;
  last_slot_ = static_cast<long>(std::floor(w.time() * kCurveHz + 1e-9));
  t_.push_back(rounded(w.time(), 1e-3));
  double tilt = 0;
  if (scene.held >= 0) tilt = geometry::tilt_angle(w.vessel(scene.vessel_id(scene.held)).pose.orientation) * 180.0 / kPi;
  tilt_.push_back(rounded(tilt, 0.01));
  spilled_.push_back(rounded(liquid::to_cc(w.ledger().total.spilled), 1e-3));
  volume_.resize(w.vessel_count());
  for (std::size_t v = 0; v < w.vessel_count(); ++v) {
    const auto st = w.vessel(w.vessel_id(v));
    auto& by_kind = volume_[v];
    by_kind.resize(std::max(by_kind.size(), w.kinds().size()));
    for (std::size_t k = 0; k < by_kind.size(); ++k) {
      by_kind[k].resize(t_.size() - 1, 0.0);  // a kind added late reads 0 before it
      by_kind[k].push_back(k < st.volume_by_kind_cc.size() ? rounded(st.volume_by_kind_cc[k], 1e-3) : 0.0);
    }
  }
}

nlohmann::json PourCurveSampler::json(const script::SceneBinding& scene) const {
  nlohmann::json j = {{"hz", kCurveHz}, {"t", t_}, {"tilt_deg", tilt_}, {"spilled_cc", spilled_}};
  nlohmann::json kinds = nlohmann::json::array(), vessels = nlohmann::json::object(), marks = nlohmann::json::array();
  if (scene.world) {
    const liquid::World& w = *scene.world;
    for (const auto& k : w.kinds()) kinds.push_back(k.name);
    for (std::size_t v = 0; v < volume_.size() && v < w.vessel_count(); ++v) {
      nlohmann::json by_kind = nlohmann::json::object();
      for (std::size_t k = 0; k < volume_[v].size() && k < w.kinds().size(); ++k) {
        auto series = volume_[v][k];
        series.resize(t_.size(), series.empty() ? 0.0 : series.back());
        by_kind[w.kinds()[k].name] = series;
      }
      vessels[w.vessel(w.vessel_id(v)).name] = std::move(by_kind);
    }
    for (const auto& m : scene.marks)
      if (m.vessel >= 0 && static_cast<std::size_t>(m.vessel) < w.vessel_count())
        marks.push_back({{"vessel", w.vessel(w.vessel_id(static_cast<std::size_t>(m.vessel))).name},
                         {"volume_cc", m.volume_cc},
                         {"label", m.label}});
    j["held"] = scene.held >= 0 ? w.vessel(scene.vessel_id(scene.held)).name : std::string();
  }
  j["kinds"] = std::move(kinds);
  j["vessels"] = std::move(vessels);
  j["marks"] = std::move(marks);
  return j;
}

}  // namespace pourlab::records
