#pragma once
// A binary archive of a run's state, for checkpoint and restart. Each stateful part of a run has
// one persist(Archive&) function that both saves and restores it, so that what is written and
// what is read cannot drift apart (a part that owns files restores in its constructor, from the
// archive, and saves with save()). Values are stored as their bytes, so a restored double is the
// same double: a resumed run continues bitwise.
//
// A Checkpoint file holds named archives, one per part of the run, so that the parts are read in
// whatever order the run is assembled. It is framed by a magic line, a format version and a
// checksum, and named sections inside each archive locate a mismatch, so that a file from another
// version, a truncated or a corrupted one is refused naming what is wrong, not read as garbage.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace sph::io {

class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Archive;
template <class T>
concept Persistent = requires(T& t, Archive& a) { t.persist(a); };

class Archive {
 public:
  // An empty archive to save into.
  Archive() = default;
  // An archive to load from; `source` names it in messages.
  Archive(std::string bytes, std::string source);

  bool loading() const { return loading_; }
  const std::string& bytes() const { return data_; }

  // Saving writes the name; loading checks it and names the section and the file on a mismatch.
  void section(std::string_view name);

  template <class T>
    requires std::is_trivially_copyable_v<T> && (!Persistent<T>)
  void value(T& v) {
    bytes(&v, sizeof v);
  }
  // A type with its own persist(Archive&), e.g. an element of a vector.
  template <Persistent T>
  void value(T& v) {
    v.persist(*this);
  }
  void value(std::string& s);
  template <class T>
  void value(std::vector<T>& v) {
    std::uint64_t n = v.size();
    value(n);
    if (loading_) v.resize(checked_count(n, std::is_trivially_copyable_v<T> && !Persistent<T> ? sizeof(T) : 1));
    if constexpr (std::is_trivially_copyable_v<T> && !Persistent<T>) {
      if (n) bytes(v.data(), n * sizeof(T));
    } else {
      for (T& item : v) value(item);
    }
  }
  template <class T>
  void value(std::optional<T>& v) {
    bool engaged = v.has_value();
    value(engaged);
    if (loading_ && engaged && !v) v.emplace();
    if (loading_ && !engaged) v.reset();
    if (engaged) value(*v);
  }
  template <class K, class V>
  void value(std::map<K, V>& m) {
    std::vector<std::pair<K, V>> items(m.begin(), m.end());
    value(items);
    if (loading_) m = std::map<K, V>(items.begin(), items.end());
  }
  template <class K, class V>
  void value(std::unordered_map<K, V>& m) {
    std::map<K, V> ordered(m.begin(), m.end());  // a file that does not depend on the hash order
    value(ordered);
    if (loading_) m = std::unordered_map<K, V>(ordered.begin(), ordered.end());
  }
  template <class A, class B>
  void value(std::pair<A, B>& p) {
    value(p.first);
    value(p.second);
  }
  template <class... T>
  void operator()(T&... values) {
    (value(values), ...);
  }

  // Loading: throws unless every byte has been read (a file with more than its reader expects).
  void expect_end() const;

 private:
  void bytes(void* data, std::size_t size);
  std::size_t checked_count(std::uint64_t count, std::size_t item_size) const;
  [[noreturn]] void fail(const std::string& what) const;

  bool loading_ = false;
  std::string data_;
  std::size_t position_ = 0;  // loading
  std::string source_;        // loading: the file, for messages
  std::string section_;       // the section being read, for messages
};

// The named archives of one run's state, as one file.
class Checkpoint {
 public:
  Checkpoint() = default;
  // Reads a file written by write(); throws ArchiveError naming the file when it is missing, not a
  // checkpoint, of another format version, truncated or corrupted.
  static Checkpoint read(const std::filesystem::path& path);
  // Writes every part atomically (a temporary file renamed over `path`).
  void write(const std::filesystem::path& path) const;

  // The part to save into (created), or, read from a file, to load from (ArchiveError when the
  // file has no such part).
  Archive& part(const std::string& name);

 private:
  bool loading_ = false;
  std::string source_;
  std::map<std::string, Archive> parts_;
};

}  // namespace sph::io
