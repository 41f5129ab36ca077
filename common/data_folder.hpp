#pragma once
// Where the bundled inputs (models, parameters, subjects, references ...: the repository's data/)
// are found at run time. data_dir() takes the first of:
//   1. $JOINTLOAD_DATA, when set and not empty (the override; any folder laid out as data/);
//   2. the installed data of a program built against an installed jointload: the imported target
//      jointload::jointload (find_package(jointload)) defines JOINTLOAD_INSTALLED_DATA_DIR as
//      <prefix>/share/jointload/data, computed by jointloadConfig.cmake from where the package
//      lies, so a moved install tree works once the program is configured against it again;
//   3. <folder of the running program>/../share/jointload/data when that folder exists: the
//      installed `jointload` command (<prefix>/bin/jointload), wherever the prefix was moved;
//   4. the source tree's data/ the library was built from (a build tree, the tests).
// No folder is checked for the files it should hold: a missing file is reported by its reader,
// naming the path tried.
#include <filesystem>

namespace jointload {

std::filesystem::path data_dir();

// Step 2 above, called by the header line below in programs built against an installed tree:
// remembers `folder` (the first call wins) and returns true.
bool register_installed_data_dir(const char* folder);

}  // namespace jointload

#ifdef JOINTLOAD_INSTALLED_DATA_DIR
namespace {
// One registration per translation unit of the consumer, before main (idempotent).
[[maybe_unused]] const bool jointload_installed_data_dir_registered =
    jointload::register_installed_data_dir(JOINTLOAD_INSTALLED_DATA_DIR);
}  // namespace
#endif
