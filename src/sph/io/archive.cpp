#include "sph/io/archive.hpp"

#include "sph/io/file_output.hpp"

namespace sph::io {

namespace {

constexpr std::string_view magic = "sph2d checkpoint\n";
constexpr std::uint32_t format_version = 6;

// FNV-1a, 64 bits: enough to tell a damaged file from a whole one.
std::uint64_t checksum(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return hash;
}

template <class T>
void append(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

Archive::Archive(std::string bytes, std::string source)
    : loading_(true), data_(std::move(bytes)), source_(std::move(source)) {}

void Archive::section(std::string_view name) {
  std::string stored(name);
  value(stored);
  if (loading_ && stored != name) fail("expected the section '" + std::string(name) + "', found '" + stored + "'");
  section_ = name;
}

void Archive::value(std::string& s) {
  std::uint64_t n = s.size();
  value(n);
  if (loading_) s.resize(checked_count(n, 1));
  if (n) bytes(s.data(), n);
}

void Archive::value(bool& b) {
  std::uint8_t byte = b ? 1 : 0;
  bytes(&byte, 1);
  if (loading_ && byte > 1) refuse("a truth value of " + std::to_string(byte));
  b = byte == 1;
}

void Archive::bytes(void* data, std::size_t size) {
  if (!loading_) {
    data_.append(static_cast<const char*>(data), size);
    return;
  }
  if (size > data_.size() - position_) fail("it ends early");
  std::memcpy(data, data_.data() + position_, size);
  position_ += size;
}

std::size_t Archive::checked_count(std::uint64_t count, std::size_t item_size) const {
  if (count > (data_.size() - position_) / item_size) fail("a length of " + std::to_string(count) + " runs past its end");
  return static_cast<std::size_t>(count);
}

void Archive::expect_end() const {
  if (loading_ && position_ != data_.size())
    fail(std::to_string(data_.size() - position_) + " bytes are left unread (written by another version?)");
}

void Archive::refuse(const std::string& what) const {
  fail("it holds " + what + ", which no run of this sph can have saved");
}

void Archive::fail(const std::string& what) const {
  throw ArchiveError(source_ + (section_.empty() ? "" : ", section '" + section_ + "'") + ": " + what);
}

Checkpoint Checkpoint::read(const std::filesystem::path& path, std::uint64_t max_bytes) {
  std::string file;
  try {
    file = read_file(path, max_bytes, Links::refuse);
  } catch (const std::runtime_error& e) {
    throw ArchiveError("cannot read the checkpoint (" + std::string(e.what()) +
                       "; a run writes it with --checkpoint-every, and when it is interrupted)");
  }
  return parse(file, "the checkpoint '" + path.string() + "'");
}

Checkpoint Checkpoint::parse(const std::string& file, const std::string& name) {
  const std::size_t header = magic.size() + sizeof(std::uint32_t), footer = sizeof(std::uint64_t);
  if (file.size() < header + footer || std::string_view(file).substr(0, magic.size()) != magic)
    throw ArchiveError(name + " is not an sph2d checkpoint");
  std::uint32_t version = 0;
  std::memcpy(&version, file.data() + magic.size(), sizeof version);
  if (version != format_version)
    throw ArchiveError(name + " has format version " + std::to_string(version) + "; this sph reads version " +
                       std::to_string(format_version));
  std::uint64_t stored = 0;
  std::memcpy(&stored, file.data() + file.size() - footer, footer);
  Archive contents(file.substr(header, file.size() - header - footer), name);
  if (checksum(contents.bytes()) != stored) throw ArchiveError(name + " is damaged (its checksum does not match)");
  std::map<std::string, std::string> parts;
  contents.value(parts);
  contents.expect_end();
  Checkpoint c;
  c.loading_ = true;
  c.source_ = name;
  for (auto& [part, bytes] : parts) c.parts_.emplace(part, Archive(std::move(bytes), name + ", part '" + part + "'"));
  return c;
}

std::string Checkpoint::frame(std::string_view contents) {
  std::string file(magic);
  append(file, format_version);
  file += contents;
  append(file, checksum(contents));
  return file;
}

void Checkpoint::write(const std::filesystem::path& path) const {
  std::map<std::string, std::string> parts;
  for (const auto& [name, archive] : parts_) parts.emplace(name, archive.bytes());
  Archive contents;
  contents.value(parts);
  write_file_atomic(path, frame(contents.bytes()));
}

Archive& Checkpoint::part(const std::string& name) {
  if (!loading_) return parts_[name];
  const auto found = parts_.find(name);
  if (found == parts_.end()) throw ArchiveError(source_ + " has no part '" + name + "' (written by another version?)");
  return found->second;
}

}  // namespace sph::io
