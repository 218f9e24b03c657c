#pragma once
namespace hairlod {
inline constexpr const char* kVersion = "0.1.0";
}
