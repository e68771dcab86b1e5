// Text in the HTML pages (the run's report, the suite's page): escaped for element content and
// attribute values, and relative file paths as URL paths.
#pragma once

#include <string>

namespace mrtsltp::report {

// &, <, >, " and ' as entities.
std::string html_escape(const std::string& text);

// Percent-encodes everything but unreserved characters and '/', so a file name with spaces or
// '#' still resolves to the file.
std::string html_url_path(const std::string& path);

}  // namespace mrtsltp::report
