// The report templates of report_templates/, compiled into the command (see
// cmake/embed_templates.cmake), and the one call that fills them.
#pragma once

#include <filesystem>
#include <map>
#include <mstch/mstch.hpp>
#include <string>

namespace sphwall::report {

// File name ("case.mustache", "report.css", ...) → text.
const std::map<std::string, std::string>& embedded_templates();

// The text of one template file; throws std::logic_error when the build has no such file.
const std::string& template_text(const std::string& name);

// Fills `page` ("case" or "sweep") with `context`; every "*.mustache" file is a partial by its
// name without the extension.
std::string render_page(const std::string& page, const mstch::map& context);

// Writes folder/report.html rendered from `page` with `context`, and the stylesheet beside it
// (each atomically); returns the page's path. It adds what every page shows of itself:
// "version", "git_sha" (of this build), "generated" (UTC) and "stylesheet".
std::filesystem::path write_report_page(const std::filesystem::path& folder,
                                        const std::string& page, const mstch::map& context);

}  // namespace sphwall::report
