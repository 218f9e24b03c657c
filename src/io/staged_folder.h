#pragma once
// An output folder written as a whole (a package, a run's frames): its files
// go to DIR.partial-PID beside it, and commit() puts that in DIR's place
// (the previous DIR moved aside, the new one renamed in, the old removed).
// A folder never committed (an error, an interruption) is removed; one left
// by a killed process (its PID gone) is removed by the next writer of DIR.
// So a reader finds the previous DIR whole, the new one whole, or (killed
// between the two renames) none.
#include <filesystem>
#include <string>
#include <vector>

namespace hairlod {

class StagedFolder {
 public:
  // Refuses (Error naming DIR) to replace a DIR that is not empty and holds
  // none of `markers` (the files that say it is one of `kind`): a user's
  // --out pointed at a folder of theirs is never replaced.
  StagedFolder(const std::filesystem::path& target, const std::string& kind, const std::vector<std::string>& markers);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& dir() const { return staging_; }  // write here
  const std::filesystem::path& target() const { return target_; }
  void commit();  // throws Interrupted (core/interrupt.h) rather than commit after a Ctrl-C

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace hairlod
