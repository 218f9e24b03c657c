// The scene format's documentation comes from the tables that read scenes;
// here its rows are checked: every key spells its unit at its end, and a
// key without a unit does not end as if it had one.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

#include "sim/scene/scene.h"

using namespace hairlod;

TEST(SceneFormat, EveryKeyCarriesItsUnitInItsName) {
  const std::map<std::string, std::string> suffix = {
      {"m", "_m"},       {"s", "_s"},   {"kg", "_kg"}, {"N/m", "_n_per_m"}, {"N s/m", "_n_s_per_m"},
      {"m/s2", "_mps2"}, {"m/s", "_mps"}, {"deg", "_deg"}, {"Hz", "_hz"},     {"px", "_px"}};
  const auto ends_with = [](const std::string& s, const std::string& end) {
    return s.size() > end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
  };
  std::istringstream doc(scene_format_markdown());
  std::string line;
  int rows = 0, with_unit = 0;
  while (std::getline(doc, line)) {
    if (line.rfind("| `", 0) != 0) continue;  // a key's row: | `key` | type | unit | range | default | meaning |
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell.substr(1, cell.size() - 2));
    ASSERT_GE(cells.size(), 6u) << line;
    const std::string key = cells[0].substr(1, cells[0].size() - 2), unit = cells[2];
    ++rows;
    EXPECT_FALSE(cells[5].empty()) << key << " has no meaning documented";
    if (unit.empty()) {
      for (const auto& [u, end] : suffix) EXPECT_FALSE(ends_with(key, end)) << key << " ends like a key in " << u;
      continue;
    }
    ++with_unit;
    ASSERT_TRUE(suffix.count(unit)) << key << ": unit " << unit << " has no spelling";
    EXPECT_TRUE(ends_with(key, suffix.at(unit))) << key << " is in " << unit << " but does not say so";
  }
  EXPECT_GT(rows, 40);
  EXPECT_GT(with_unit, 25);
}
