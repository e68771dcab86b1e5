#include "html_page.hpp"

#include "html_text.hpp"

namespace mrtsltp::report {

namespace {

// Each page adds its width and what only it has.
constexpr const char* kSharedStyle = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:2em auto;
padding:0 1em;color:#1a1a1a;background:#fff}
h1{margin-bottom:.2em}
.verdict{display:inline-block;padding:.25em .8em;border-radius:4px;font-weight:bold;color:#fff}
.verdict.pass{background:#1e7e34}.verdict.fail{background:#c62828}
dl.facts{display:grid;grid-template-columns:max-content auto;gap:.2em 1.2em;margin:1em 0}
dl.facts dt{color:#555}dl.facts dd{margin:0}
table{border-collapse:collapse;margin:1em 0}
th,td{border:1px solid #ccc;padding:.35em .8em;text-align:left}
th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}
tr.pass td{background:#e8f5e9}tr.fail td{background:#ffebee}td.status{font-weight:bold}
tr.pass td.status{color:#1b5e20}tr.fail td.status{color:#b71c1c}
)";

}  // namespace

std::string html_page_start(const std::string& title, const std::string& style) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         html_escape(title) + "</title>\n<style>" + kSharedStyle + style +
         "</style>\n</head>\n<body>\n<h1>" + html_escape(title) + "</h1>\n";
}

std::string html_verdict(bool passed) {
  return passed ? "<span class=\"verdict pass\">PASS</span>"
                : "<span class=\"verdict fail\">FAIL</span>";
}

}  // namespace mrtsltp::report
