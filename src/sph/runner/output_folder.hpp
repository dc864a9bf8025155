#pragma once
// The run's output folder, held for the run's duration: locked, so that a second run into the
// same folder is refused instead of mixing its files in; an earlier run's files refused unless
// they are to be overwritten (then removed first, so that no stale frame or picture survives) or
// the run resumes them; and watched, so that a folder deleted under a running run stops it
// instead of being silently recreated.

#include <sys/types.h>

#include <filesystem>
#include <stdexcept>

namespace sph {

class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a run may do with files an earlier run left in its folder.
enum class EarlierOutput {
  refuse,     // a fresh run into a used folder is a mistake until the user says otherwise
  overwrite,  // removed before the run starts
  resume,     // the run continues them (sph resume)
};

class OutputFolder {
 public:
  // Creates the folder if missing; throws OutputFolderError when another run holds it, or when it
  // holds an earlier run's output and `earlier` is refuse.
  OutputFolder(std::filesystem::path dir, EarlierOutput earlier);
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
