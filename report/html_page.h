// The report page: every scenario's header, tables, verdict, figures and video, then the phase times.
// Valid HTML5 with the styles inline; nothing is fetched from the network, so it works from file://.
#pragma once

#include <string>
#include <vector>

#include "report/phase_times.h"
#include "report/section.h"

namespace polywall::report {

// A section made elsewhere, such as a sweep's robustness section: its anchor, its entry in the page's
// contents, and its HTML (a whole <section>).
struct RawSection {
  std::string id, title, html;
};

// One <figure>: the image (a link to itself when it is a file), its caption and its SVG link.
std::string figure_html(const Figure& f);

// With more than one scenario, the page opens with the summary table (report/html_summary.h). `more`
// follows the scenarios' sections; `scripts` goes last in the body (player_script()).
std::string html_page(const std::vector<ScenarioSection>& sections, const PhaseTimes& times,
                      const std::vector<RawSection>& more = {}, const std::string& scripts = "");

}  // namespace polywall::report
