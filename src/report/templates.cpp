#include "report/templates.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "contract/run_folder.hpp"
#include "core/atomic_file.hpp"
#include "version.hpp"

namespace sphwall::report {

const std::string& template_text(const std::string& name) {
  const auto& files = embedded_templates();
  const auto it = files.find(name);
  if (it == files.end()) throw std::logic_error("no report template " + name);
  return it->second;
}

std::string render_page(const std::string& page, const mstch::map& context) {
  std::map<std::string, std::string> partials;
  const std::string extension = ".mustache";
  for (const auto& [name, text] : embedded_templates()) {
    if (name.size() > extension.size() && name.ends_with(extension)) {
      partials[name.substr(0, name.size() - extension.size())] = text;
    }
  }
  return mstch::render(template_text(page + extension), context, partials);
}

std::filesystem::path write_report_page(const std::filesystem::path& folder,
                                        const std::string& page, const mstch::map& context) {
  // What every page's head and footer show: the build that wrote it, when, its stylesheet.
  mstch::map full = context;
  full["version"] = std::string(kVersion);
  full["git_sha"] = std::string(kGitSha);
  full["generated"] =
      fmt::format("{:%Y-%m-%d %H:%M} UTC", fmt::gmtime(std::chrono::system_clock::now()));
  full["stylesheet"] = std::string(contract::kStylesheet);
  const std::filesystem::path html = folder / contract::kReport;
  write_text_atomically(folder / contract::kStylesheet, template_text(contract::kStylesheet));
  write_text_atomically(html, render_page(page, full));
  return html;
}

}  // namespace sphwall::report
