// Text pieces for HTML: escaping, base64 for inlined images, and number formats the tables share.
#pragma once

#include <string>
#include <string_view>

namespace polywall::report {

// Escapes & < > " ' so any text (scenario names, descriptions, file names) shows as written.
std::string html_escape(std::string_view text);

// RFC 4648 base64, for data: URLs.
std::string base64(std::string_view bytes);

// A number for a table cell: up to `significant` digits, no trailing zeros, no exponent for the
// magnitudes polywall shows (1e-4 .. 1e6).
std::string format_number(double v, int significant = 4);

}  // namespace polywall::report
