#pragma once
// One plausibility gate's verdict (plausibility.h).
#include <string>

namespace hairlod {

struct Gate {
  std::string measure;  // "scalp area", ...
  double value = 0;
  double low = 0, high = 0;  // the range the value must lie in
  std::string unit;
  std::string cause;    // the likely cause when it fails
  bool pass = true;
  std::string message() const;  // "scalp area 1650 cm2 outside 300-1400 cm2: <cause>"
};

}  // namespace hairlod
