// Files from someone else, through the real binary: a scenario name that would leave the output folder
// is refused before anything is written, and an image header claiming more than fits is refused before
// it is allocated.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/claimed_png.h"
#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::Args;
using polywall::testing::ProcessResult;
using polywall::testing::read_file;
using polywall::testing::run_polywall;
using polywall::testing::run_process;

// Caps what one polywall process may allocate, so that a reader allocating what a header claims fails
// (exit 1 or a crash) instead of passing: under ASan through its own allocation limit, since ASan's
// shadow memory does not fit in an address-space limit; otherwise through that limit.
polywall::testing::ProcessOptions memory_cap() {
#ifdef POLYWALL_TEST_ASAN
  const char* own = std::getenv("ASAN_OPTIONS");
  return {.env = {{"ASAN_OPTIONS", std::string(own && *own ? own + std::string(":") : "") +
                                       "max_allocation_size_mb=512:allocator_may_return_null=0"}}};
#else
  return {.limits = {{RLIMIT_AS, 2000000ul * 1024}}};  // about 2 GB of address space
#endif
}

class UntrustedFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = polywall::testing::fresh_test_dir("polywall-untrusted");
    cwd_ = root_ / "w" / "x" / "y";
    fs::create_directories(cwd_);
    fs::create_directories(root_ / "in");
  }
  void TearDown() override { fs::remove_all(root_); }

  // Every path under the test's folder, relative to it.
  std::set<std::string> tree() const {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root_))
      out.insert(fs::relative(e.path(), root_).string());
    return out;
  }

  std::string scenario_named(const std::string& name) const {
    json j = json::parse(read_file(fs::path(POLYWALL_TEST_DIR) / "small.json"));
    j["name"] = name;
    const fs::path p = root_ / "in" / "evil.json";
    std::ofstream(p) << j.dump(2);
    return p.string();
  }

  ProcessResult polywall_in_cwd(const Args& args) const { return run_polywall(args, {.cwd = cwd_}); }

  fs::path root_, cwd_;
};

// Exit 2 with the file, the JSON path and the rule in the message.
void expect_refused(const ProcessResult& r, const std::string& file) {
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find(file + ": name: "), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("a name holds only ASCII letters, digits, '.', '_' and '-'"), std::string::npos)
      << r.output();
}

TEST_F(UntrustedFiles, NamesThatLeaveTheOutputFolderAreRefusedAndNothingIsWritten) {
  const std::string file = scenario_named("../../escaped");
  const std::set<std::string> before = tree();
  // From w/x/y, out/../../escaped is w/x/escaped, and the absolute name is inside the test's folder too:
  // whatever escaped would show in the tree.
  const std::vector<std::string> names = {"../../escaped", "a/b", (root_ / "absolute").string(), ".."};
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    scenario_named(name);
    expect_refused(polywall_in_cwd({"run", file, "--steps", "5"}), file);
    expect_refused(polywall_in_cwd({"run", file, "--steps", "5", "--out", "o"}), file);
    EXPECT_EQ(tree(), before);
  }
  // The other commands that make folders from the name stop at the same check.
  for (const Args& command :
       {Args{"render", file}, Args{"report", file, "--no-video"}, Args{"validate", file}}) {
    SCOPED_TRACE(command[0].text);
    expect_refused(polywall_in_cwd(command), file);
  }
  EXPECT_EQ(tree(), before);
}

TEST_F(UntrustedFiles, TheFileStemIsSanitisedNotRefused) {
  json j = json::parse(read_file(fs::path(POLYWALL_TEST_DIR) / "small.json"));
  j.erase("name");
  const fs::path file = root_ / "in" / "-my run (v2).json";
  std::ofstream(file) << j.dump(2);
  const auto r = polywall_in_cwd({"run", file, "--steps", "5", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_TRUE(fs::exists(cwd_ / "out" / "_my_run_v2_" / "summary.json"));
  EXPECT_EQ(json::parse(read_file(cwd_ / "out" / "_my_run_v2_" / "summary.json"))["scenario"], "_my_run_v2_");
}

TEST_F(UntrustedFiles, DiffRefusesAPngHeaderOf100000x100000BeforeAllocating) {
  const fs::path big = root_ / "in" / "big.png";
  std::ofstream(big, std::ios::binary) << polywall::testing::png_claiming(100000, 100000);
  const std::string golden = std::string(POLYWALL_TEST_DIR) + "/../golden/snapshot_potential.png";
  // The cap lets an ordinary diff through...
  const auto ok = run_polywall({"diff", golden, golden}, memory_cap());
  EXPECT_EQ(ok.code, 0) << ok.output();
  // ...and the 40 GB header is refused by what it claims, whichever side it is on.
  for (const Args& args : {Args{"diff", big, golden}, Args{"diff", golden, big}}) {
    const auto r = run_polywall(args, memory_cap());
    EXPECT_EQ(r.code, 2) << r.output();
    EXPECT_NE(r.output().find(big.string() + ": its header claims 100000x100000 pixels"), std::string::npos)
        << r.output();
  }
}

// NumPy format 1.0's header for a float64 C-order array of `shape` (the format's own rule: the dict,
// padded with spaces and a newline so that the data starts at a multiple of 64).
std::string npy_header(const std::string& shape) {
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': " + shape + ", }";
  dict.append((64 - (10 + dict.size() + 1) % 64) % 64, ' ');
  dict += '\n';
  return std::string("\x93NUMPY\x01\x00", 8) + static_cast<char>(dict.size() & 0xff) +
         static_cast<char>(dict.size() >> 8) + dict;
}

TEST_F(UntrustedFiles, ReusedTrajectoryClaiming10To12ElementsIsRefusedBeforeAllocating) {
  // 400 robots: 1.25e9 frames x 400 x 2 is 10^12 float64 values (8 TB), with steps still an int.
  json j = json::parse(read_file(fs::path(POLYWALL_TEST_DIR) / "small.json"));
  j["swarm"]["rows"] = 20, j["swarm"]["cols"] = 20;
  const fs::path file = root_ / "in" / "claim.json", out = root_ / "o";
  std::ofstream(file) << j.dump(2);
  const auto run =
      run_polywall({"run", file, "--steps", "1", "--method", "polygon_wall", "--quiet", "--out", out});
  ASSERT_EQ(run.code, 0) << run.output();
  // The same scenario's run, as a file from elsewhere might describe it: metrics.json and the array's
  // header agree on 1.25e9 frames, and the data is not there.
  const fs::path metrics = out / "polygon_wall" / "metrics.json",
                 npy = out / "polygon_wall" / "trajectory.npy";
  json m = json::parse(read_file(metrics));
  m["steps"] = 1'249'999'999, m["save_every"] = 1;
  std::ofstream(metrics) << m.dump(2);
  std::ofstream(npy, std::ios::binary) << npy_header("(1250000000, 400, 2)") << std::string(64, '\0');

  const auto r =
      run_polywall({"render", file, "--method", "polygon_wall", "--quiet", "--out", out}, memory_cap());
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find(npy.string() + ": its header claims 1000000000000 float64 elements (8000.0 GB)"),
            std::string::npos)
      << r.output();
}

// A sweep of the sweep tests' tiny scenario, copied beside it into `dir`.
fs::path write_sweep(const fs::path& dir, const json& sweep, const std::string& file = "sweep.json") {
  fs::create_directories(dir);
  fs::copy_file(fs::path(POLYWALL_TEST_DIR) / "../sweep/tiny.json", dir / "tiny.json");
  std::ofstream(dir / file) << sweep.dump(2);
  return dir / file;
}

json tiny_sweep(const std::string& name, const std::string& study) {
  return {{"name", name},
          {"base", "tiny.json"},
          {"overrides", {{"steps", 10}}},
          {"studies",
           {{{"name", study},
             {"method", "polygon_wall"},
             {"axes", {{"methods.polygon_wall.k_w", {0.2, 0.4}}}}}}}};
}

TEST_F(UntrustedFiles, SweepAndStudyNamesKeepToTheNameRule) {
  const fs::path file = write_sweep(root_ / "in" / "s", tiny_sweep("../escaped", "ok"));
  const std::set<std::string> before = tree();
  auto r = polywall_in_cwd({"sweep", file, "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find(file.string() + ": name: '/' (character 3) is not allowed"), std::string::npos)
      << r.output();
  std::ofstream(file) << tiny_sweep("ok", "a/b").dump(2);
  r = polywall_in_cwd({"sweep", file, "--quiet", "--slurm", "1"});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find(file.string() + ": studies[0].name: '/' (character 2) is not allowed"),
            std::string::npos)
      << r.output();
  EXPECT_EQ(tree(), before);
  // Without a name, the stem is made to fit: "-my sweep" becomes "_my_sweep".
  json unnamed = tiny_sweep("x", "ok");
  unnamed.erase("name");
  const fs::path stem = write_sweep(root_ / "in" / "t", unnamed, "-my sweep.json");
  r = polywall_in_cwd({"sweep", stem, "--quiet", "--slurm", "1"});
  EXPECT_EQ(r.code, 0) << r.output();
  EXPECT_TRUE(fs::exists(cwd_ / "out" / "sweeps" / "_my_sweep" / "sweep.sbatch"));
}

// Text that a shell would run if it ever reached one unquoted: command substitution both ways, a quote
// that would end single quoting, and a command after ';'.
constexpr const char* kInjection =
    "x $(touch pwned-1) `touch pwned-2` '; touch pwned-3; rm -f canary; \"$(touch pwned-4)\"";

TEST_F(UntrustedFiles, TheSlurmScriptNeverLetsFileTextReachTheShell) {
  // The sweep file, its scenario and the output folder all live in folders named with the injection,
  // and the description holds it too.
  json sweep = tiny_sweep("inject", "study");
  sweep["description"] = kInjection;
  const fs::path file = write_sweep(root_ / "in" / kInjection, sweep);
  const fs::path out = root_ / (std::string("out ") + kInjection);
  auto r = polywall_in_cwd({"sweep", file, "--quiet", "--slurm", "1", "--out", out});
  ASSERT_EQ(r.code, 0) << r.output();
  const fs::path script = out / "sweep.sbatch";
  const std::string text = read_file(script);
  ASSERT_FALSE(text.empty());
  // #SBATCH lines cannot be quoted: they hold only validated option values.
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#SBATCH", 0) == 0) {
      EXPECT_EQ(line.find_first_not_of("#SBATCH abcdefghijklmnopqrstuvwxyz0123456789=-_.:,"),
                std::string::npos)
          << line;
    }
  }

  // One shard, as Slurm would start it, then the merge: both must work on these paths, and run nothing.
  std::ofstream(cwd_ / "canary") << "still here";
  r = run_process({"bash", script, "shard"},
                  {.cwd = cwd_, .env = {{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_CPUS_PER_TASK", "1"}}});
  EXPECT_EQ(r.code, 0) << r.output();
  r = run_process({"bash", script, "merge"}, {.cwd = cwd_});
  EXPECT_EQ(r.code, 0) << r.output();
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  EXPECT_TRUE(fs::exists(cwd_ / "canary"));
  for (const std::string& p : tree())
    EXPECT_EQ(fs::path(p).filename().string().rfind("pwned", 0), std::string::npos) << p;
}

}  // namespace
