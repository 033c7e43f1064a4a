// plan.json, streamed: the sweep's head, then one run a line (sweep/plan.h).
#include <fmt/format.h>

#include "store/output_file.h"
#include "sweep/plan.h"

namespace polywall::sweep {

using nlohmann::json;

void write_plan_json(const std::string& path, const SweepDef& def, const Plan& plan) {
  using ojson = nlohmann::ordered_json;
  ojson head;
  head["name"] = def.name;
  head["description"] = def.description;
  head["sweep_file"] = def.file;
  head["studies"] = ojson::array();
  for (const Study& st : def.studies) {
    ojson axes = ojson::array();
    for (const Axis& a : st.axes) {
      ojson values = ojson::array();
      for (const json& v : a.values) values.push_back(ojson::parse(v.dump()));
      axes.push_back({{"path", a.path},
                      {"scale", scale_name(a.scale)},
                      {"values", values},
                      {"base_value", ojson::parse(a.base_value.dump())}});
    }
    ojson study = {{"name", st.name}};
    // A study of one contender names it beside its method; a contender axis names each with its method.
    if (st.contender_axis < 0) study["method"] = method_name(st.method);
    if (!st.contender.empty()) study["contender"] = st.contender;
    if (st.contender_axis >= 0) {
      study["contenders"] = ojson::array();
      for (const StudyContender& c : st.contenders)
        study["contenders"].push_back({{"name", c.name}, {"method", method_name(c.method)}});
    }
    study["base"] = st.base_file;
    study["scenario"] = st.scenario;
    study["axes"] = axes;
    head["studies"].push_back(study);
  }
  head["runs"] = ojson::array();
  // The head as dump(2) spells it, up to the empty list of runs; the runs follow, one a line.
  std::string text = head.dump(2);
  text.resize(text.rfind("[]"));
  text += "[";
  AtomicFile out(path);
  std::vector<std::string> prefix;  // each study's `{"study": ..., "method": ...` part, and its keys
  for (const Study& st : def.studies) prefix.push_back(json(st.name).dump());
  for (size_t s = 0; s < def.studies.size(); ++s) {
    const Study& st = def.studies[s];
    std::vector<std::string> keys;
    for (const Axis& a : st.axes) keys.push_back(json(a.path).dump());
    std::vector<size_t> digit(st.axes.size(), 0);  // the odometer, the last axis fastest
    for (size_t i = plan.study_begin[s]; i < plan.study_begin[s + 1]; ++i) {
      text += i == 0 ? "\n    " : ",\n    ";
      const Method method =
          st.contender_axis < 0 ? st.method : st.contenders[digit[st.contender_axis]].method;
      fmt::format_to(std::back_inserter(text), R"({{"index": {}, "study": {}, "method": "{}", "values": {{)",
                     i, prefix[s], method_name(method));
      for (size_t a = 0; a < st.axes.size(); ++a)
        fmt::format_to(std::back_inserter(text), "{}{}: {}", a ? ", " : "", keys[a],
                       st.axes[a].values[digit[a]].dump());
      fmt::format_to(std::back_inserter(text), R"(}}, "run_id": "{}"}})", run_id_text(plan.ids[i]));
      for (size_t a = st.axes.size(); a-- > 0;) {
        if (++digit[a] < st.axes[a].values.size()) break;
        digit[a] = 0;
      }
      if (text.size() > (1 << 20)) out.write(text), text.clear();
    }
  }
  text += plan.size() ? "\n  ]\n}\n" : "]\n}\n";
  out.write(text);
  out.commit();
}

}  // namespace polywall::sweep
