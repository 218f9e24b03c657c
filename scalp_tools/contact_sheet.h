#pragma once
// A contact sheet of preprocessed heads: each head's package drawn from the
// front and the side (head lit, scalp tinted, roots as points), its name and
// one line of figures under it; a head that failed gets a grey cell with its
// reason. One PNG for a whole batch.
#include <filesystem>
#include <string>
#include <vector>

namespace hairlod {

struct SheetEntry {
  std::string name;
  std::filesystem::path package;  // folder with head.glb, or empty for a failed head
  std::string caption;            // figures, or the failure's reason
};

struct SheetParams {
  int cell = 200;   // pixels per view, square
  int columns = 4;  // heads per row (two views each)
};

// Renders through offscreen OpenGL; throws Error when no OpenGL context can be made.
void write_contact_sheet(const std::vector<SheetEntry>& entries, const std::filesystem::path& png,
                         const SheetParams& params = {});

}  // namespace hairlod
