#include "io/precheck_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace hairlod {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string head_text(const std::filesystem::path& path, size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string text(bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  text.resize(static_cast<size_t>(in.gcount()));
  return text;
}

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& what,
                         double need, std::uintmax_t size) {
  std::ostringstream msg;
  msg << "header declares " << what << ", which needs at least " << need
      << " bytes but the file has " << size << "; refused before parsing (corrupt or hostile file)";
  fail(path, msg.str());
}

// OFF: "OFF" (or COFF, NOFF, ...) then "#vertices #faces #edges", comments allowed.
void check_off(const std::filesystem::path& path, std::uintmax_t size) {
  std::istringstream in(head_text(path, 4096));
  std::string token, line;
  std::vector<double> counts;
  bool binary = false;
  while (counts.size() < 2 && in >> token) {
    if (token[0] == '#') { std::getline(in, line); continue; }
    if (token.find("OFF") != std::string::npos) continue;
    if (token == "BINARY") { binary = true; continue; }
    try {
      counts.push_back(std::stod(token));
    } catch (...) {
      fail(path, "OFF header: expected vertex and face counts, found '" + token + "'");
    }
  }
  if (counts.size() < 2) fail(path, "OFF header: missing vertex and face counts");
  if (counts[0] < 0 || counts[1] < 0) fail(path, "OFF header: negative element count");
  // Smallest text records: "0 0 0\n" (6 bytes) and "3 0 1 2\n" (8 bytes).
  const double need = binary ? counts[0] * 12 + counts[1] * 16 : counts[0] * 6 + counts[1] * 8;
  if (need > static_cast<double>(size)) {
    std::ostringstream what;
    what << static_cast<long long>(counts[0]) << " vertices and "
         << static_cast<long long>(counts[1]) << " faces";
    refuse(path, what.str(), need, size);
  }
}

int binary_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "double" || type == "float64") return 8;
  return 4;
}

// PLY: the smallest body its "element NAME COUNT" and "property" lines allow.
void check_ply(const std::filesystem::path& path, std::uintmax_t size) {
  std::istringstream in(head_text(path, 65536));
  std::string line;
  bool ascii = true;
  double need = 0, count = 0, per_element = 0;
  std::ostringstream what;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (key == "element") {
      need += count * per_element;
      std::string name;
      words >> name >> count;
      if (!words || count < 0) fail(path, "PLY header: bad element line '" + line + "'");
      what << (what.tellp() > 0 ? ", " : "") << static_cast<long long>(count) << " " << name;
      per_element = 0;
    } else if (key == "property") {
      std::string type, count_type;
      words >> type;
      if (type == "list") words >> count_type;
      per_element += ascii ? 2 : binary_size(type == "list" ? count_type : type);
    } else if (key == "end_header") {
      break;
    }
  }
  need += count * per_element;
  if (need > static_cast<double>(size)) refuse(path, what.str(), need, size);
}

}  // namespace

bool ends_with_newline(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() <= 0) return false;
  in.seekg(-1, std::ios::end);
  return in.get() == '\n';
}

std::vector<std::string> precheck_mesh_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) fail(path, "cannot read its size: " + ec.message());
  if (size == 0) fail(path, "file is empty (0 bytes)");
  if (!std::ifstream(path, std::ios::binary)) fail(path, "cannot open for reading");

  std::vector<std::string> warnings;
  const std::string ext = lower_extension(path);
  if (ext == ".off") check_off(path, size);
  if (ext == ".ply") check_ply(path, size);
  return warnings;
}

}  // namespace hairlod
