#pragma once
// SHA-256 (FIPS 180-4) of a file, as lowercase hex: the package's provenance.
#include <filesystem>
#include <string>
#include <string_view>

namespace hairlod {

std::string sha256_hex(std::string_view data);
std::string sha256_file_hex(const std::filesystem::path& path);  // throws Error if unreadable

}  // namespace hairlod
