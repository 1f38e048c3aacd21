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

// What the report's <video> did in headless Chromium: loaded (readyState, duration), and
// whether its currentTime moved on after play().
struct MoviePlayback {
  bool ran = false;         // chromium found and the probe reported
  std::string failure;      // why not, when !ran
  std::string outcome;      // "played", "error" (the media error code below), "no video", "stalled"
  int error_code = 0;       // MediaError.code: 4 is MEDIA_ERR_SRC_NOT_SUPPORTED
  int ready_state = 0;      // HTMLMediaElement.readyState once loaded (2: current data)
  double duration = 0.0;    // s
  double start_time = 0.0;  // currentTime when play() resolved
  double later_time = 0.0;  // currentTime when it had advanced (or when the probe gave up)
};

// Loads `report` in headless Chromium (driven over DevTools, devtools_browser.hpp) and runs a
// probe that takes the page's first <video> (its src replaced by `source` when that is not
// empty), waits for it to load, plays it muted and records what happened. `profile` is a
// scratch folder for Chromium's profile.
MoviePlayback play_movie_in_chromium(const std::filesystem::path& report,
                                     const std::filesystem::path& profile,
                                     const std::string& source = "");

// Fails the current test for a load that did not run, and for every error, console line,
// undecoded image and link that does not resolve inside `folder`.
void expect_clean_load(const BrowserResult& result, const std::filesystem::path& folder);

}  // namespace sphwall::testing
