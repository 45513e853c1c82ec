// The error models' training samples written as CSV.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "Modules/Modeling/ErrorModels/ErrorSampleCsv.h"

namespace cuefusion {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

TEST(ErrorSampleCsv, WritesOneRowPerSampleThatReadsBackBitForBit) {
  const std::vector<ErrorSample> samples{{0.4295306042123, -0.1, 0.2417}, {4.07, 0.4085, -1e-17}};
  std::ostringstream out;
  writeErrorSampleCsvHeader(out);
  writeErrorSampleCsvRows(out, "vc", "distance", samples);
  writeErrorSampleCsvRows(out, "vm", "bearing", {});
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "scheme,quantity,measured_distance_m,measured_bearing_rad,error");
  for (const auto& s : samples) {
    ASSERT_TRUE(std::getline(in, line));
    const auto fields = split(line);
    ASSERT_EQ(fields.size(), 5u) << line;
    EXPECT_EQ(fields[0], "vc");
    EXPECT_EQ(fields[1], "distance");
    EXPECT_EQ(std::strtod(fields[2].c_str(), nullptr), s.distance_m);
    EXPECT_EQ(std::strtod(fields[3].c_str(), nullptr), s.bearing_rad);
    EXPECT_EQ(std::strtod(fields[4].c_str(), nullptr), s.error);
  }
  EXPECT_FALSE(std::getline(in, line)) << "no rows for no samples";
}

}  // namespace
}  // namespace cuefusion
