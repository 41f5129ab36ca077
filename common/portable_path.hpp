#pragma once
// How an input file is named inside a result file (report.md, summary and study YAML): never by an
// absolute path of the machine that ran it, so results can be shared and compared.
#include <filesystem>
#include <string>

namespace jointload {

// data/REL for a file of the bundled data folder (data_dir()); the path relative to the working
// folder for a file under it; otherwise the file's name alone (report.md puts its size and
// SHA-256 beside it, which identify it).
std::string portable_path(const std::filesystem::path& file);

}  // namespace jointload
