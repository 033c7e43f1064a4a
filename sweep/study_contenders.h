// Contenders in a sweep (docs/sweeps.md, "Contenders"): a study may run one contender of its base
// scenario instead of a method, and an axis `contender` may run several. Each run is then the base
// written as that contender alone (its patch merged over `control`, no `contenders`, only its method),
// so it equals, to the byte, the run `polywall run` makes of that contender.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/json_reader.h"
#include "sweep/study.h"

namespace polywall::sweep {

using SweepReader = JsonReader<nlohmann::ordered_json>;

// Every contender `base` (a scenario's JSON, overrides applied) has, in its order: the entries of its
// `contenders`, or, without them, its methods, each named after itself. Fails at `path` (the study's
// base) when an entry cannot be read or is a run of the user's own method, which a sweep cannot vary.
std::vector<StudyContender> base_contenders(const SweepReader& rd, const std::string& path,
                                            const std::string& base_file, const nlohmann::json& base);

// The study's choice of what it runs, from its `method`, `contender` and a `contender` axis (`axes`):
// exactly one of them. Sets study.method, study.contender and study.contenders (the named one); a
// contender axis is read by read_contender_axis. Fails with the JSON path otherwise.
void read_study_runs(const SweepReader& rd, const nlohmann::ordered_json& j, const std::string& path,
                     Study& study);

// The axis `contender` at `path`: a non-empty list of distinct names of the base's contenders, each
// taken in the axis's order into study.contenders.
Axis read_contender_axis(const SweepReader& rd, const std::string& path, const nlohmann::ordered_json& v,
                         Study& study);

// The contender run with the axis `values` of a study (the study's own, or its contender axis's value),
// or nullptr for a study of a method.
const StudyContender* run_contender(const Study& study, const std::vector<nlohmann::json>& values);
// The method of that run: its contender's, else the study's.
Method run_method(const Study& study, const std::vector<nlohmann::json>& values);
// The contender name of that run for tables and records, "" for a study of a method.
std::string run_contender_name(const Study& study, const std::vector<nlohmann::json>& values);

// The methods the study's runs use: its method, or its contenders' (each once, in order).
std::vector<Method> study_methods(const Study& study);

}  // namespace polywall::sweep
