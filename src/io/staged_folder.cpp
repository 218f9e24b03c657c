#include "io/staged_folder.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include "core/error.h"
#include "core/interrupt.h"

namespace hairlod {
namespace {

namespace fs = std::filesystem;

// DIR.partial-PID and DIR.old-PID of processes that are gone.
void remove_stale(const fs::path& target) {
  std::error_code ec;
  const std::string base = target.filename().string();
  for (const auto& e : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    for (const std::string tag : {".partial-", ".old-"}) {
      if (name.rfind(base + tag, 0) != 0) continue;
      const std::string pid = name.substr(base.size() + tag.size());
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      const long p = std::stol(pid);
      if (p != ::getpid() && ::kill(pid_t(p), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
    }
  }
}

}  // namespace

StagedFolder::StagedFolder(const fs::path& target, const std::string& kind, const std::vector<std::string>& markers)
    : target_(fs::absolute(target).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec)) fail(target_, "exists and is not a folder; choose another output folder");
    bool ours = fs::is_empty(target_, ec);
    for (const auto& m : markers) ours = ours || fs::exists(target_ / m, ec);
    if (!ours)
      fail(target_, "exists and is not a " + kind + " (it holds none of its files), so it is not replaced; "
                    "choose another output folder or remove this one");
  }
  fs::create_directories(target_.parent_path(), ec);
  if (ec) fail(target_.parent_path(), "cannot create the output's parent folder: " + ec.message());
  remove_stale(target_);
  staging_ = target_.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) fail(staging_, "cannot create the output folder: " + ec.message());
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedFolder::commit() {
  throw_if_interrupted();  // an interruption that came while writing: keep the previous output
  std::error_code ec;
  const fs::path old = target_.string() + ".old-" + std::to_string(::getpid());
  fs::remove_all(old, ec);
  if (fs::exists(target_)) {
    fs::rename(target_, old, ec);
    if (ec) fail(target_, "cannot move the previous output aside: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) fail(target_, "cannot move the new output into place: " + ec.message());
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace hairlod
