#pragma once
// The run's output folder, held for the run's duration: locked, so that a second run into the
// same folder is refused instead of mixing its files in; an earlier run's files refused unless
// `overwrite` (then removed first, so that no stale frame or picture survives); and watched, so
// that a folder deleted under a running run stops it instead of being silently recreated.

#include <sys/types.h>

#include <filesystem>
#include <stdexcept>

namespace sph {

class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFolder {
 public:
  // Creates the folder if missing; throws OutputFolderError when another run holds it, or when it
  // holds an earlier run's output and `overwrite` is false.
  OutputFolder(std::filesystem::path dir, bool overwrite);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Throws OutputFolderError when the folder has been removed or replaced since the run began.
  void check_intact() const;

 private:
  std::filesystem::path dir_;
  int lock_ = -1;  // the open, flock()ed lock file
  dev_t device_ = 0;
  ino_t inode_ = 0;
};

// Whether `name` is a file `sph run` writes (the patterns a reused folder is cleaned of).
bool is_run_output(const std::string& name);

}  // namespace sph
