// Bit-for-bit comparison of two run folders: every VTU frame byte for byte, every dataset of
// series.h5 value for value, and the summary's figures (not its timings).
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "contract/run_folder.hpp"
#include "summary_file.hpp"

namespace sphwall::testing {

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::vector<double> series_dataset(const std::filesystem::path& h5,
                                          const std::string& name) {
  std::vector<double> out;
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return out;
  const hid_t set = H5Dopen2(file, ("series/" + name).c_str(), H5P_DEFAULT);
  if (set >= 0) {
    const hid_t space = H5Dget_space(set);
    out.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    if (!out.empty()) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(space);
    H5Dclose(set);
  }
  H5Fclose(file);
  return out;
}

inline std::vector<std::string> series_columns(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start < header.size()) {
    std::size_t end = header.find(',', start);
    if (end == std::string::npos) end = header.size();
    const std::string col = header.substr(start, end - start);
    names.push_back(col.substr(0, col.find('[')));
    start = end + 1;
  }
  return names;
}

// Expects `b` to hold exactly the results of `a`.
inline void expect_identical_runs(const std::filesystem::path& a, const std::filesystem::path& b) {
  namespace fs = std::filesystem;
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(a / contract::kVtuFolder)) {
    const fs::path other = b / contract::kVtuFolder / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    const std::string frame_a = file_bytes(e.path()), frame_b = file_bytes(other);
    if (frame_a != frame_b) {
      const auto mismatch = std::mismatch(frame_a.begin(), frame_a.end(), frame_b.begin(),
                                          frame_b.end());
      ADD_FAILURE() << "frame differs: " << other << " (" << frame_b.size() << " bytes) from "
                    << e.path() << " (" << frame_a.size() << " bytes), first at byte "
                    << (mismatch.first - frame_a.begin());
    }
    ++frames;
  }
  EXPECT_GT(frames, 2u);
  EXPECT_EQ(file_bytes(a / contract::kParticles), file_bytes(b / contract::kParticles));
  const auto columns = series_columns(a / contract::kSeriesCsv);
  EXPECT_GT(columns.size(), 5u);
  for (const auto& c : columns) {
    const auto va = series_dataset(a / contract::kSeriesHdf5, c);
    const auto vb = series_dataset(b / contract::kSeriesHdf5, c);
    EXPECT_FALSE(va.empty()) << c;
    EXPECT_TRUE(va == vb) << "series column " << c << " differs";
  }
  const auto sa = read_summary(a), sb = read_summary(b);
  namespace keys = contract::summary;
  for (const char* key : {keys::kStatus, keys::kSteps, keys::kSimulatedTime, keys::kFrames,
                          keys::kHealth, keys::kValidation, keys::kWall, keys::kParticles,
                          keys::kScene}) {
    EXPECT_EQ(sa.value(key, nlohmann::json()), sb.value(key, nlohmann::json())) << key;
  }
}

}  // namespace sphwall::testing
