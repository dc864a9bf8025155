#include "sph/runner/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <regex>
#include <string>
#include <vector>

#include "sph/io/file_output.hpp"

namespace sph {

namespace {

constexpr const char* lock_name = ".sph_run.lock";

// A run's own files: what `sph run` writes, and nothing a user might keep beside them.
const std::regex& output_pattern() {
  static const std::regex pattern(
      R"((particles(_\d+\.vtp|\.pvd)|(diagnostics|probes|analysis)\.(csv|gp|png)|summary\.json|scene_as_run\.yaml|checkpoint\.bin|dam_break\.gp|)"
      R"(front\.png|height\.png|dam_break_validation\.csv|martin_moyce_(front|height)\.csv|movie\.gif(\.part)?|)"
      R"(pictures\.png|[A-Za-z0-9_+-]+_t\d+\.\d{3}\.png)(\.tmp)?)");
  return pattern;
}

}  // namespace

bool is_run_output(const std::string& name) { return std::regex_match(name, output_pattern()); }

OutputFolder::OutputFolder(std::filesystem::path dir, EarlierOutput earlier_output) : dir_(std::move(dir)) {
  io::ensure_directory(dir_);
  const std::filesystem::path lock_path = dir_ / lock_name;
  lock_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_ < 0) io::throw_os_error("create the lock file", lock_path, errno);
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t n = ::pread(lock_, holder, sizeof holder - 1, 0);
    ::close(lock_);
    lock_ = -1;
    throw OutputFolderError("the output folder '" + dir_.string() + "' is in use by another run" +
                            (n > 0 ? " (process " + std::string(holder, static_cast<std::size_t>(n)) + ")" : std::string()) +
                            ": wait for it, or choose another --out");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(lock_, 0) != 0 || ::pwrite(lock_, pid.data(), pid.size(), 0) < 0) io::throw_os_error("write", lock_path, errno);

  std::vector<std::filesystem::path> earlier;
  if (earlier_output != EarlierOutput::resume)
    for (const auto& entry : std::filesystem::directory_iterator(dir_))
      if (entry.is_regular_file() && is_run_output(entry.path().filename().string())) earlier.push_back(entry.path());
  if (!earlier.empty() && earlier_output == EarlierOutput::refuse) {
    ::close(lock_);
    lock_ = -1;
    throw OutputFolderError("the output folder '" + dir_.string() + "' holds an earlier run's output (" +
                            earlier.front().filename().string() + " and " + std::to_string(earlier.size() - 1) +
                            " more): pass --overwrite to replace it, or choose another --out");
  }
  for (const auto& file : earlier) std::filesystem::remove(file);

  struct stat st {};
  if (::stat(dir_.c_str(), &st) != 0) io::throw_os_error("stat", dir_, errno);
  device_ = st.st_dev;
  inode_ = st.st_ino;
}

// The lock file stays (empty of meaning once unlocked): removing it would let a run that opened it
// just before and one that creates it anew both hold "the" lock.
OutputFolder::~OutputFolder() {
  if (lock_ >= 0) ::close(lock_);
}

void OutputFolder::check_intact() const {
  struct stat st {};
  if (::stat(dir_.c_str(), &st) != 0 || st.st_dev != device_ || st.st_ino != inode_)
    throw OutputFolderError("the output folder '" + dir_.string() +
                            "' was removed or replaced during the run: what it held is lost, the run stops");
}

}  // namespace sph
