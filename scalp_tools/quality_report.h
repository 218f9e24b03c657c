#pragma once
// `preprocess --report`: DIR/quality.png (min-angle histograms before and
// after remeshing, roots on the scalp from the top and the back) from
// DIR/quality_data.json, drawn by src/plot/plot.py.
#include <filesystem>

#include "scalp_tools/preprocess.h"

namespace hairlod {

void write_quality_report(const std::filesystem::path& dir, const PreprocessResult& result, const std::string& title);

}  // namespace hairlod
