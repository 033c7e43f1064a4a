// JSON text in, a document out, or a ScenarioError that names the file, line and column: the one
// syntax check of every polywall input file (scenarios, sweep files).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace polywall {

// Parses `text`; `source` names it in messages. Throws ScenarioError for a syntax error (with its line
// and column) or a number literal that overflows a double.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);
// The same, keeping the keys of objects in the file's order (where order means something, as a
// sweep's axes do).
nlohmann::ordered_json parse_ordered_json_text(const std::string& text, const std::string& source);

}  // namespace polywall
