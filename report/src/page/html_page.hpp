// The frame of the report's HTML pages (a run's or a sweep's report, a suite's page): one head,
// and one look for what they have in common, so that a verdict, a list of facts or a table of
// pass and fail rows reads the same on each.
#pragma once

#include <string>

namespace mrtsltp::report {

// The page up to and including its heading: the doctype, UTF-8, the viewport for small screens,
// `title` (escaped) as the title and the h1, and the style sheet: the rules every page shares,
// then `style`, the page's own (after them, so that they override).
std::string html_page_start(const std::string& title, const std::string& style);

// The page's verdict badge: PASS or FAIL, coloured by the shared rules.
std::string html_verdict(bool passed);

}  // namespace mrtsltp::report
