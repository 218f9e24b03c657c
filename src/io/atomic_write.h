#pragma once
// Outputs are written to a temporary name beside the target and renamed, so a
// failure never leaves a partial file.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hairlod {

// Throws Error naming the path when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// A command's files that go together (a table and its summary): all written
// to temporary names first, then all renamed, so an error or an
// interruption while writing leaves every one of them as it was.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// The same for a file written piece by piece (frames as they are made): the
// pieces go to a temporary name, commit() renames it into place, and a file
// never committed (an error, an exception) is removed.
class AtomicFile {
 public:
  explicit AtomicFile(const std::filesystem::path& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);  // throws Error naming the path when it cannot
  std::uint64_t size() const { return size_; }
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  std::uint64_t size_ = 0;
  bool committed_ = false;
};

}  // namespace hairlod
