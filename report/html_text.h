// Text pieces for HTML: escaping, base64 for inlined images, and number formats the tables share.
#pragma once

#include <string>
#include <string_view>

#include "scenario/text.h"

namespace polywall::report {

// Escapes & < > " ' so any text (scenario names, descriptions, file names) shows as written.
std::string html_escape(std::string_view text);

// RFC 4648 base64, for data: URLs.
std::string base64(std::string_view bytes);

// A number for a table cell (sim/text.h).
using polywall::format_number;

}  // namespace polywall::report
