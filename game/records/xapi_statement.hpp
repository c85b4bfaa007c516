#pragma once
// An attempt as an xAPI 1.0.3 statement (docs/records.md, "xAPI"): the trainee as an account
// on the school's home page, a verb of the ADL vocabulary (passed or failed for an attempt
// that ran to its end, attempted for one left early), the exercise as an activity with a
// stable IRI, the result (score scaled/raw/min/max, success, completion, duration) with the
// breakdown and the spill in cc as extensions. The statement's id is the attempt's UUID, so
// sending it twice is one statement to a Learning Record Store.
#include <nlohmann/json.hpp>

#include <string>

#include "records/attempt.hpp"

namespace pourlab::records {

/// The home page when none is given: the reserved .invalid domain says "configure me".
inline constexpr const char* kDefaultXapiHomePage = "https://pourlab.invalid";

nlohmann::json xapi_statement(const Attempt& attempt, const std::string& home_page);

/// The exercise's activity IRI: HOME/exercises/STEM (the task file's stem, percent-encoded).
std::string xapi_activity_iri(const std::string& task, const std::string& home_page);

/// Seconds as an ISO 8601 duration: 14.25 -> "PT14.25S".
std::string iso8601_duration(double seconds);

}  // namespace pourlab::records
