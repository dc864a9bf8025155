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

// The fewest bytes a T takes in an archive, so that a count read from a file is checked against
// the bytes its elements need, not one byte each: a crafted count cannot make a reader allocate
// far more than the file holds (a string's 32 bytes for its 8-byte length is the most, 4x).
template <class T>
struct ArchivedSize {
  static constexpr std::size_t min = std::is_trivially_copyable_v<T> && !Persistent<T> ? sizeof(T) : 1;
};
template <class C, class Tr, class A>
struct ArchivedSize<std::basic_string<C, Tr, A>> {
  static constexpr std::size_t min = sizeof(std::uint64_t);
};
template <class T, class A>
struct ArchivedSize<std::vector<T, A>> {
  static constexpr std::size_t min = sizeof(std::uint64_t);
};
template <class K, class V, class C, class A>
struct ArchivedSize<std::map<K, V, C, A>> {
  static constexpr std::size_t min = sizeof(std::uint64_t);
};
template <class T>
struct ArchivedSize<std::optional<T>> {
  static constexpr std::size_t min = sizeof(bool);
};
template <class A, class B>
struct ArchivedSize<std::pair<A, B>> {
  static constexpr std::size_t min = ArchivedSize<A>::min + ArchivedSize<B>::min;
};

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
  void value(bool& b);  // a byte that must be 0 or 1: any other is no bool
  template <class T>
  void value(std::vector<T>& v) {
    std::uint64_t n = v.size();
    value(n);
    if (loading_) v.resize(checked_count(n, ArchivedSize<T>::min));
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
  // A restored value that its reader finds impossible (a size that is not its buffer's, a time
  // that is not finite): ArchiveError naming the file, the part and the section.
  [[noreturn]] void refuse(const std::string& what) const;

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
  // regular file (a link is refused too), larger than `max_bytes`, not a checkpoint, of another
  // format version, truncated or corrupted.
  static Checkpoint read(const std::filesystem::path& path, std::uint64_t max_bytes);
  // The same from the file's bytes; `source` names it in messages.
  static Checkpoint parse(const std::string& file, const std::string& source);
  // A checkpoint file around `contents` (the parts, as an Archive of a map of names to bytes):
  // what write() writes, and what a test or the fuzzer crafts.
  static std::string frame(std::string_view contents);
  // Writes every part atomically (a temporary file renamed over `path`).
  void write(const std::filesystem::path& path) const;

  // The part to save into (created), or, read from a file, to load from (ArchiveError when the
  // file has no such part).
  Archive& part(const std::string& name);
  bool has_part(const std::string& name) const { return parts_.contains(name); }

 private:
  bool loading_ = false;
  std::string source_;
  std::map<std::string, Archive> parts_;
};

}  // namespace sph::io
