#include "scenario/json_text.h"

#include <fmt/format.h>

#include "scenario/scenario.h"

namespace polywall {

namespace {

using nlohmann::json;

// JSON syntax errors carry a byte offset; people want a line and a column.
[[noreturn]] void fail_syntax(const std::string& text, const std::string& source,
                              const json::parse_error& e) {
  size_t end = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
  int line = 1, col = 1;
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n')
      line++, col = 1;
    else
      col++;
  }
  std::string what = e.what();
  if (auto at = what.find("syntax error"); at != std::string::npos) what = what.substr(at);
  throw ScenarioError(fmt::format("{}:{}:{}: invalid JSON: {}", source, line, col, what));
}

// A literal such as 1e999 overflows to infinity; the parser stops before any path exists, so the
// literal's place in the text stands in for it.
[[noreturn]] void fail_overflow(const std::string& text, const std::string& source,
                                const json::out_of_range& e) {
  std::string what = e.what();
  size_t q0 = what.find('\''), q1 = what.rfind('\'');
  std::string literal = q0 != std::string::npos && q1 > q0 ? what.substr(q0 + 1, q1 - q0 - 1) : "";
  size_t at = literal.empty() ? std::string::npos : text.find(literal);
  int line = 1, col = 1;
  for (size_t i = 0; at != std::string::npos && i < at; ++i) {
    if (text[i] == '\n')
      line++, col = 1;
    else
      col++;
  }
  throw ScenarioError(fmt::format("{}:{}:{}: the number {} is not finite (expected a finite number)", source,
                                  line, col, literal));
}

template <typename Json>
Json parse_text(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const json::parse_error& e) {
    fail_syntax(text, source, e);
  } catch (const json::out_of_range& e) {
    fail_overflow(text, source, e);
  }
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  return parse_text<nlohmann::json>(text, source);
}

nlohmann::ordered_json parse_ordered_json_text(const std::string& text, const std::string& source) {
  return parse_text<nlohmann::ordered_json>(text, source);
}

}  // namespace polywall
