// The rule for names that become folders (sim/names.h), and the sanitising of a file's stem.
#include "scenario/names.h"

#include <gtest/gtest.h>

#include <string>

namespace polywall {
namespace {

// The problem's first clause: what was wrong, before the rule that every message repeats.
std::string problem_head(const std::string& name) {
  const std::string p = path_name_problem(name);
  return p.substr(0, p.find(';'));
}

TEST(PathName, AcceptsTheAllowedAlphabet) {
  for (const char* ok : {"paper-diamond", "a", "A.b_c-9", "v1.2", "...a", "a..b", "_x", ".hidden"})
    EXPECT_EQ(path_name_problem(ok), "") << ok;
  EXPECT_EQ(path_name_problem(std::string(kMaxPathNameLength, 'x')), "");
}

TEST(PathName, RefusesTraversalAndSeparators) {
  EXPECT_EQ(problem_head("../../escaped"), "'/' (character 3) is not allowed");
  EXPECT_EQ(problem_head("a/b"), "'/' (character 2) is not allowed");
  EXPECT_EQ(problem_head("/tmp/abs"), "'/' (character 1) is not allowed");
  EXPECT_EQ(problem_head("a\\b"), "'\\' (character 2) is not allowed");
  EXPECT_EQ(problem_head(".."), "\"..\" names a folder, not a run");
  EXPECT_EQ(problem_head("."), "\".\" names a folder, not a run");
}

TEST(PathName, RefusesOptionsEmptyAndLongNames) {
  EXPECT_EQ(problem_head("-rf"), "the name starts with '-'");
  EXPECT_EQ(problem_head(""), "the name is empty");
  EXPECT_EQ(problem_head(std::string(kMaxPathNameLength + 1, 'x')), "the name has 101 characters");
}

TEST(PathName, ShowsControlAndNonAsciiBytesByValueNeverRaw) {
  EXPECT_EQ(problem_head("a\x1b[2Jb"), "byte 0x1b (character 2) is not allowed");
  EXPECT_EQ(problem_head(std::string("a\0b", 3)), "byte 0x00 (character 2) is not allowed");
  EXPECT_EQ(problem_head("caf\xc3\xa9"), "byte 0xc3 (character 4) is not allowed");
  EXPECT_EQ(problem_head("a b"), "a space (character 2) is not allowed");
  EXPECT_EQ(problem_head("a$(x)"), "'$' (character 2) is not allowed");
}

TEST(PathName, EveryMessageSaysWhatIsAllowed) {
  for (const char* bad : {"a/b", "..", "-x", ""}) {
    const std::string p = path_name_problem(bad);
    EXPECT_NE(p.find("ASCII letters, digits, '.', '_' and '-'"), std::string::npos) << p;
    EXPECT_NE(p.find("1 to 100 characters"), std::string::npos) << p;
    EXPECT_NE(p.find("does not start with '-'"), std::string::npos) << p;
  }
}

TEST(PathName, SanitisedStemsKeepToTheRule) {
  EXPECT_EQ(sanitized_path_name("paper-diamond"), "paper-diamond");
  EXPECT_EQ(sanitized_path_name("my scenario (v2)"), "my_scenario_v2_");
  EXPECT_EQ(sanitized_path_name("Str\xc3\xb6mung"), "Str_mung");  // one '_' for a two-byte letter
  EXPECT_EQ(sanitized_path_name("-rf"), "_rf");
  EXPECT_EQ(sanitized_path_name(".."), "__");
  EXPECT_EQ(sanitized_path_name(""), "scenario");
  EXPECT_EQ(sanitized_path_name(std::string(300, 'y')), std::string(kMaxPathNameLength, 'y'));
  for (const char* stem : {"a/b", "..", ".", "-", "\x1b", "  ", "a\\..\\b", "$(touch x)"})
    EXPECT_EQ(path_name_problem(sanitized_path_name(stem)), "") << stem;
}

}  // namespace
}  // namespace polywall
