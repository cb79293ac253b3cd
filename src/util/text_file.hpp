#pragma once
#include <filesystem>
#include <string>

namespace ecosim {

// Whole file as text; throws InputError naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace ecosim
