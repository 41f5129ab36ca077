#pragma once
// A run's output folder as one unit. Every file of a run is written into a private staging
// folder beside the destination (created with mkdtemp: unpredictable name, mode 0700, no fixed
// names that another run could share or a symlink could redirect), and commit() puts the whole
// set in place at once:
//  - no destination yet: the staging folder is renamed to it;
//  - a destination holding an earlier jointload run (it has the marker file `.jointload-run`) or
//    an empty folder: the two are exchanged atomically (renameat2 RENAME_EXCHANGE) and the old
//    set is deleted, so stale files of the earlier run (other figures, audit tables) never mix
//    with the new ones;
//  - any other non-empty folder: refused (InputError), so `-o ~` cannot wipe a home folder.
// Two runs into one destination each stage privately; the folder ends up holding the complete set
// of whichever committed last. A run that fails or is killed leaves the previous set untouched;
// its staging folder (hidden, ".NAME.jointload-PID-XXXXXX") is removed by the destructor, or by the
// next run into the same destination when the process died.
//
//   OutputFolder out(options.output);          // throws InputError when it cannot be staged
//   write_csv(out.path("loads.csv"), loads);   // files go into the staging folder
//   out.commit();                              // the set appears (or replaces the old one)
#include <filesystem>
#include <string>
#include <vector>

namespace jointload {

class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path destination);
  // Throws the InputError the constructor would, without staging anything: commands call it
  // before a long computation so an unusable -o is refused at once.
  static void require_usable(const std::filesystem::path& destination);
  ~OutputFolder();  // removes the staging folder when commit() was never reached
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Refuses (InputError) when `input` lies inside the destination: committing would delete it.
  // Call for every input file of the run before writing anything.
  void protect_input(const std::filesystem::path& input) const;

  // staging folder / relative (sub-folders are created).
  std::filesystem::path path(const std::string& relative) const;
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }

  // Puts the set in place (see the top of this file). Throws InputError when the destination is
  // not a folder this run may replace, or the rename fails.
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// Name of the marker file that identifies a jointload results folder.
inline constexpr const char* kRunMarkerFile = ".jointload-run";

}  // namespace jointload
