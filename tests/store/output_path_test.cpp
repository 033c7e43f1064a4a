// path_inside: an output path made from a name stays inside its folder, however the name is spelled.
#include "store/output_path.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "store/output_file.h"
#include "tests/common/files.h"

namespace polywall {
namespace {

namespace fs = std::filesystem;

class PathInside : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = polywall::testing::fresh_test_dir("polywall-path-inside");
    out_ = root_ / "out";
    fs::create_directories(out_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // The InputError's message, or "" when the path was accepted.
  std::string refusal(const std::string& relative) const {
    try {
      path_inside(out_.string(), relative);
    } catch (const InputError& e) {
      EXPECT_EQ(exit_code(e), kExitInput);  // exit 2: the name is at fault, not the disk
      return e.what();
    }
    return "";
  }

  fs::path root_, out_;
};

TEST_F(PathInside, NamesInsideTheFolderAreJoined) {
  EXPECT_EQ(path_inside(out_.string(), "run-1"), (out_ / "run-1").string());
  EXPECT_EQ(refusal("a/b.png"), "");
  EXPECT_EQ(refusal("a/../b"), "");  // climbs, but not out
  EXPECT_EQ(refusal("..hidden"), "");
}

TEST_F(PathInside, TraversalAbsoluteAndEmptyNamesAreRefused) {
  const std::string msg = refusal("../escaped");
  EXPECT_NE(msg.find("lies outside the output folder " + out_.string()), std::string::npos) << msg;
  for (const std::string& bad : std::vector<std::string>{"a/../../escaped", "..", ".", "", "a/..",
                                                         (root_ / "abs").string(), "/etc/passwd"})
    EXPECT_NE(refusal(bad), "") << bad;
  // A sibling whose name starts like the folder's is outside it.
  EXPECT_NE(refusal("../out2/x"), "");
}

TEST_F(PathInside, ALinkPointingAwayIsFollowed) {
  fs::create_directories(root_ / "elsewhere");
  fs::create_directory_symlink(root_ / "elsewhere", out_ / "link");
  EXPECT_NE(refusal("link/x.png"), "");
  fs::create_directory_symlink(out_ / "run-1", out_ / "inner-link");  // to a folder not made yet, inside
  EXPECT_EQ(refusal("inner-link/x.png"), "");
}

}  // namespace
}  // namespace polywall
