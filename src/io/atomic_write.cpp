#include "io/atomic_write.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/interrupt.h"

namespace hairlod {
namespace {

// Why the last write failed, as the system says (a full disk, a file size limit).
std::string reason() { return errno ? std::strerror(errno) : "an I/O error"; }

}  // namespace

AtomicFile::AtomicFile(const std::filesystem::path& path) : path_(path), tmp_(path.string() + ".tmp" + std::to_string(::getpid())) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) fail(path, "cannot create its folder: " + ec.message());
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) fail(path, "cannot write (" + reason() + ")");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::write(std::string_view bytes) {
  throw_if_interrupted();
  errno = 0;
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) fail(path_, "cannot write (" + reason() + ")");
  size_ += bytes.size();
}

void AtomicFile::commit() {
  errno = 0;
  out_.close();
  if (!out_) fail(path_, "cannot write (" + reason() + ")");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) fail(path_, "cannot rename into place: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile out(path);
  out.write(content);
  out.commit();
}

void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::unique_ptr<AtomicFile>> out;
  for (const auto& [path, content] : files) {
    out.push_back(std::make_unique<AtomicFile>(path));
    out.back()->write(content);
  }
  for (auto& f : out) f->commit();  // renames only, no check for an interruption between them
}

}  // namespace hairlod
