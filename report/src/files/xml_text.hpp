// Text in the JUnit XML files (a run's junit.xml, a suite's): one escaping for both writers.
#pragma once

#include <string>

namespace mrtsltp::report {

// `text` as XML 1.0 element content or a double-quoted attribute value (the writers quote every
// attribute with "): &, <, > and " as entities; tab, line feed and carriage return as character
// references, so that an attribute keeps them (a parser normalises them to spaces otherwise, and a
// failure message loses its line breaks); the other control characters, which XML 1.0 cannot hold
// even as references, as '?'. Other bytes (UTF-8) pass unchanged.
std::string xml_escape(const std::string& text);

}  // namespace mrtsltp::report
