// The wall's outcome in the case report from a summary made up here (report/case_sections):
// overturned and at rest, overturned and still moving, not overturned (today's sentence), and
// the contact history as a table whose every number is the summary's.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "contract/run_folder.hpp"
#include "report/case_report.hpp"
#include "report/case_sections.hpp"
#include "report_checks.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
namespace w = keys::wall;
using contract::WallContactState;

nlohmann::json change(double time, WallContactState state) {
  return {{w::contact::kTime, time},
          {w::contact::kState, std::string(contract::wall_contact_state_name(state))},
          {w::contact::kCode, static_cast<int>(state)}};
}

// A completed run whose wall slid 12 mm at most and tilted 3° at most, ending 11 mm away and
// tilted 2.5°.
nlohmann::json sliding_wall() {
  return {{keys::kStatus, keys::status::kCompleted},
          {keys::kWall,
           {{w::kMaxAbsDisplacementX, 0.012},
            {w::kMaxAbsTilt, 3.0},
            {w::kFinalDisplacementX, 0.011},
            {w::kFinalTilt, 2.5}}}};
}

// A wall that tipped onto its face: past 45° at 0.43 s, lying on its face from 0.6 s.
nlohmann::json overturned_wall() {
  nlohmann::json s = sliding_wall();
  auto& wall = s[keys::kWall];
  wall[w::kMaxAbsTilt] = 91.0;
  wall[w::kFinalTilt] = 90.5;
  wall[w::kFinalDisplacementX] = 0.31;
  wall[w::kOverturnedTime] = 0.43;
  wall[w::kContactHistory] = {change(0.0, WallContactState::BaseSticking),
                              change(0.2, WallContactState::HeelLifted),
                              change(0.6, WallContactState::LyingOnFace)};
  wall[w::kFinalContactState] = change(0.6, WallContactState::LyingOnFace);
  wall[w::kContactDebounce] = 0.05;
  return s;
}

TEST(WallOutcome, OverturnedAndAtRestSaysWhenAndHowItLies) {
  nlohmann::json s = overturned_wall();
  s[keys::kWall][w::kRestTime] = 1.25;
  EXPECT_EQ(report::outcome_sentence(s, "1 g"),
            "With 1 g, the wall overturned at t = 0.43 s. It came to rest lying on its face at "
            "t = 1.25 s. It ends 310 mm from where it stood, tilted 90.5°.");
  // Lying on its back instead: the final state's name, not a fixed one.
  s[keys::kWall][w::kFinalContactState] = change(0.6, WallContactState::LyingOnBack);
  EXPECT_NE(report::outcome_sentence(s, "1 g").find("It came to rest lying on its back at t = 1.25 s."),
            std::string::npos);
}

TEST(WallOutcome, OverturnedAndStillMovingSaysItHadNotComeToRest) {
  const std::string text = report::outcome_sentence(overturned_wall(), "1 g");
  EXPECT_EQ(text,
            "With 1 g, the wall overturned at t = 0.43 s. It was still moving at the end of the "
            "run (lying on its face). It ends 310 mm from where it stood, tilted 90.5°.");
  EXPECT_EQ(text.find("came to rest"), std::string::npos);
}

TEST(WallOutcome, AtRestOnAnotherCornerNamesTheStateWithoutLying) {
  nlohmann::json s = overturned_wall();
  s[keys::kWall][w::kRestTime] = 2.0;
  s[keys::kWall][w::kFinalContactState] = change(1.0, WallContactState::OtherContact);
  EXPECT_NE(report::outcome_sentence(s, "1 g").find(
                "It came to rest at t = 2 s (on another edge or corner)."),
            std::string::npos);
}

// The sentences of a wall that did not overturn, each about one thing: a contact history does
// not change them; a rest time adds when it came to rest (the 5 mm/s criterion,
// run/wall_contact_history.hpp) and its speed at the end another.
TEST(WallOutcome, NotOverturnedKeepsTheSlidAndTiltedSentence) {
  const std::string expected =
      "With 1 g, the wall slid 12 mm and tilted 3°. It ends 11 mm from where it stood, tilted "
      "2.5°.";
  EXPECT_EQ(report::outcome_sentence(sliding_wall(), "1 g"), expected);
  nlohmann::json s = sliding_wall();
  s[keys::kWall][w::kRestTime] = 1.0;
  s[keys::kWall][w::kContactHistory] = {change(0.0, WallContactState::BaseSticking)};
  s[keys::kWall][w::kFinalContactState] = change(0.0, WallContactState::BaseSticking);
  EXPECT_EQ(report::outcome_sentence(s, "1 g"),
            expected + " It is at rest (every point slower than 5 mm/s) from t = 1 s.");
  s[keys::kWall][w::kDesignGravityTime] = 0.5;
  s[keys::kWall][w::kFinalVelocityX] = -2e-4;
  EXPECT_EQ(report::outcome_sentence(s, "1 g"),
            expected + " It is at rest (every point slower than 5 mm/s) from t = 1 s, 0.5 s after "
                       "g reached its largest value. Its speed at the end is 0.2 mm/s.");
}

// The whole report of a folder holding only the made-up summary and a scene: the wall section
// lists the three changes, and each shown time is the summary's.
TEST(WallOutcome, ReportListsTheContactHistoryFromTheSummary) {
  const auto folder = testing::scratch_dir("report/wall_outcome");
  std::filesystem::create_directories(folder);
  nlohmann::json s = overturned_wall();
  s[keys::kWall][w::kRestTime] = 1.25;
  std::ofstream(folder / contract::kSummary) << s.dump(1);
  std::ofstream(folder / contract::kResolvedScene) << "title = \"tipping wall\"\n";
  const std::string html = testing::read_text(report::write_case_report(folder));

  const std::size_t table = html.find("<table class=\"numbers contact-history\">");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = html.substr(table, html.find("</table>", table) - table);
  std::size_t at = 0;
  for (const char* state :
       {"base sticking", "heel lifted (rocking on its toe)", "lying on its face"}) {
    at = rows.find(std::string("class=\"text\">") + state + "</td>", at);
    EXPECT_NE(at, std::string::npos) << state << " missing or out of order";
  }
  EXPECT_NE(html.find("held for 0.05 s"), std::string::npos);
  const auto cells = testing::report_cells(html);
  int numbers = 0, values = 0;
  for (const auto& p : testing::mismatched_cells(folder, cells, numbers, values)) {
    ADD_FAILURE() << p;
  }
  int history_cells = 0;
  for (const auto& c : cells) history_cells += c.key.starts_with("wall.contact_history.") ? 1 : 0;
  EXPECT_EQ(history_cells, 3);
}

}  // namespace
}  // namespace sphwall
