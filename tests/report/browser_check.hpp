// Loads a report in headless Chromium (Debian's `chromium`) and reports what a reader would
// meet: console messages, failed loads, images that did not decode, and a screenshot.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sphwall::testing {

struct BrowserResult {
  bool ran = false;                      // chromium found and the page loaded
  std::string failure;                   // why not, when !ran
  std::vector<std::string> errors;       // console errors, script errors, failed resources
  std::vector<std::string> console;      // every console line Chromium logged for the page
  std::vector<std::string> broken_images;
  int images = 0;
  std::vector<std::string> links;        // every <a href> as written
};

// Runs Chromium twice on `report`: once on a copy with a probe script that records errors and
// undecoded images into the DOM (read back with --dump-dom), once on the report itself for its
// console log and a full-page screenshot written to `screenshot`.
BrowserResult load_in_chromium(const std::filesystem::path& report,
                               const std::filesystem::path& screenshot);

// Fails the current test for a load that did not run, and for every error, console line,
// undecoded image and link that does not resolve inside `folder`.
void expect_clean_load(const BrowserResult& result, const std::filesystem::path& folder);

}  // namespace sphwall::testing
