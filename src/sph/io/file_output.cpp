#include "sph/io/file_output.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace sph::io {

void throw_os_error(std::string_view what, const std::filesystem::path& path, int error) {
  throw std::runtime_error("sph::io: cannot " + std::string(what) + " '" + path.string() +
                           "': " + std::strerror(error));
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void ensure_directory(const std::filesystem::path& dir) {
  if (dir.empty()) return;  // the current directory
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw_os_error("create directory", dir, ec.value());
  // create_directories reports success when the path exists as a regular file.
  if (!std::filesystem::is_directory(dir, ec)) throw_os_error("create directory", dir, ENOTDIR);
}

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
  ensure_directory(path.parent_path());
  // Same directory as the target, so the rename stays on one file system and is atomic.
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(tmp.c_str(), "wb"));
    if (!f) throw_os_error("open for writing", tmp, errno);
    if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() || std::fflush(f.get()) != 0) {
      const int error = errno;
      f.reset();
      std::remove(tmp.c_str());
      throw_os_error("write", tmp, error);
    }
    // No fsync: this protects against a stopped run, not against a power cut, and an fsync per
    // output frame would cost more than the frame.
    if (std::fclose(f.release()) != 0) {
      const int error = errno;
      std::remove(tmp.c_str());
      throw_os_error("write", tmp, error);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw_os_error("write", path, error);
  }
}

std::string format_double(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace sph::io
