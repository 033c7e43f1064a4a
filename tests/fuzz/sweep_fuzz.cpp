// Fuzz target: sweep files, parsed and checked (load_sweep), then planned (make_plan), which resolves
// and validates the scenario of every run. The input is the sweep file; the base scenario it may name,
// "tiny.json" (the sweep tests' own), sits beside it. Any input must give either a ScenarioError or a
// plan whose runs are the product of each study's axes.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/names.h"
#include "sweep/plan.h"
#include "sweep/sweep_file.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/scratch_dir.h"

namespace {

namespace fs = std::filesystem;

// The sweep file's folder, with the base scenario it may name.
const fs::path& sweep_dir() {
  static const ScratchDir dir("sweep");
  static const bool ready = [] {
    fs::copy_file(POLYWALL_FUZZ_SWEEP_BASE, dir.path / "tiny.json", fs::copy_options::overwrite_existing);
    return true;
  }();
  FUZZ_CHECK(ready);
  return dir.path;
}

}  // namespace

// Larger sweeps are refused before they are planned (sweep_file.h): each input stays fast.
constexpr long long kMaxRuns = 10000;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path file = sweep_dir() / "fuzz-sweep.json";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    FUZZ_CHECK(out.good());
  }
  polywall::sweep::SweepDef def;
  polywall::sweep::Plan plan;
  try {
    def = polywall::sweep::load_sweep(file.string(), kMaxRuns);
    plan = polywall::sweep::make_plan(def);
  } catch (const polywall::ScenarioError&) {
    return 0;
  }
  FUZZ_CHECK(!def.studies.empty() && polywall::path_name_problem(def.name).empty());
  std::size_t expected = 0;
  for (const auto& st : def.studies) {
    std::size_t runs = 1;
    for (const auto& axis : st.axes) runs *= axis.values.size();
    expected += runs;
  }
  FUZZ_CHECK(plan.size() == expected);
  for (size_t i = 0; i < plan.size(); ++i) {
    const polywall::sweep::PlannedRun run = polywall::sweep::planned_run(def, plan, i);
    FUZZ_CHECK(run.run_id == polywall::sweep::run_id_text(plan.ids[i]) &&
               run.scenario.has_method(run.method));
  }
  return 0;
}
