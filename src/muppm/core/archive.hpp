// The state of a run as named blocks of bytes, for checkpoint and restart (docs/restart.md).
// Every owner of state has one visit function, `template <class Archive> void checkpoint(Archive&
// ar)`, which names its members in order: ar("velocity", velocity); the same function writes
// (ArchiveWriter) and reads (ArchiveReader), so that what is saved and what is restored cannot
// drift apart. A block is [u32 name length][name][u64 byte count][bytes]; values are stored as
// their bytes (this machine's layout: a checkpoint is for a restart here, not an exchange format).
// Both ends can stream: a writer with a sink hands its bytes on in parts (a large array straight
// from its memory), a reader with a source takes each block's bytes into their destination, so a
// checkpoint of gigabytes is never held whole in memory.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "muppm/core/error.hpp"

namespace muppm {

namespace archive_detail {
// Values stored as their bytes: trivially copyable types and fixed-size Eigen matrices (plain
// arrays of doubles, though Eigen declares its own copy constructors).
template <class T, class = void>
struct is_fixed_eigen : std::false_type {};
template <class T>
struct is_fixed_eigen<T, std::void_t<typename T::Scalar, decltype(T::SizeAtCompileTime)>>
    : std::bool_constant<(T::SizeAtCompileTime > 0) && sizeof(T) == sizeof(typename T::Scalar) * T::SizeAtCompileTime> {};
template <class T>
inline constexpr bool is_raw = std::is_trivially_copyable_v<T> || is_fixed_eigen<T>::value;
template <class T>
struct is_pair : std::false_type {};
template <class A, class B>
struct is_pair<std::pair<A, B>> : std::true_type {};
}  // namespace archive_detail

// FNV-1a, 64 bits: the checkpoint's checksum (catches a flipped byte or a torn write); `seed`
// continues the hash of what came before.
inline constexpr std::uint64_t fnv1a64_start = 14695981039346656037ull;
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = fnv1a64_start);

class ArchiveWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  ArchiveWriter() = default;  // the bytes kept in memory (bytes())
  explicit ArchiveWriter(Sink sink) : sink_(std::move(sink)) {}
  template <class T>
  void operator()(std::string_view name, const T& value) {
    if constexpr (archive_detail::is_raw<T>) {
      block(name, &value, sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      block(name, value.data(), value.size());
    } else if constexpr (requires(T & t) { t.checkpoint(*this); }) {
      block(name, nullptr, 0);  // an owner's section: its name, then its members
      const_cast<T&>(value).checkpoint(*this);
    } else if constexpr (archive_detail::is_pair<T>::value) {
      (*this)(name, value.first), (*this)(name, value.second);
    } else {
      write_vector(name, value);
    }
  }
  const std::string& bytes() const { return bytes_; }  // without a sink
  void flush();                                        // with a sink: hands on what is left

  // A block written in parts (an array gathered piece by piece): its name and byte count, then
  // append() of exactly that many bytes.
  void begin_block(std::string_view name, std::uint64_t size);
  void append(const void* data, std::size_t size);

 private:
  template <class T, class A>
  void write_vector(std::string_view name, const std::vector<T, A>& v) {
    if constexpr (archive_detail::is_raw<T>) {
      block(name, v.data(), v.size() * sizeof(T));
    } else {  // a list of lists or strings: the count, then each element
      (*this)(name, static_cast<std::uint64_t>(v.size()));
      for (const auto& e : v) (*this)(name, e);
    }
  }
  void block(std::string_view name, const void* data, std::size_t size);
  void hand_on();  // the buffered bytes to the sink
  std::string bytes_;
  Sink sink_;
  std::uint64_t open_left_ = 0;  // bytes begin_block() announced that append() has not given yet
};

class ArchiveReader {
 public:
  // Fills `n` bytes at `to` with the next bytes of the archive.
  using Source = std::function<void(char* to, std::size_t n)>;
  // `where`: what the bytes are (the checkpoint file), for the errors.
  ArchiveReader(std::string_view bytes, std::string where);
  // The `size` bytes that `source` gives.
  ArchiveReader(Source source, std::uint64_t size, std::string where)
      : source_(std::move(source)), remaining_(size), where_(std::move(where)) {}

  template <class T>
  void operator()(std::string_view name, T& value) {
    if constexpr (archive_detail::is_raw<T>) {
      const std::uint64_t size = open_block(name);
      if (size != sizeof(T)) mismatch(name, size, sizeof(T));
      take(&value, sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      value.resize(open_block(name));
      take(value.data(), value.size());
    } else if constexpr (requires(T & t) { t.checkpoint(*this); }) {
      open_block(name);
      value.checkpoint(*this);
    } else if constexpr (archive_detail::is_pair<T>::value) {
      (*this)(name, value.first), (*this)(name, value.second);
    } else {
      read_vector(name, value);
    }
  }
  bool done() const { return remaining_ == 0; }

  // For a reader that keeps only parts of a block: its name checked, its byte count; then take()
  // and skip() through exactly that many bytes.
  std::uint64_t open_block(std::string_view name);
  void take(void* to, std::size_t n);
  void skip(std::uint64_t n);
  [[noreturn]] void mismatch(std::string_view name, std::size_t got, std::size_t unit) const;

 private:
  template <class T, class A>
  void read_vector(std::string_view name, std::vector<T, A>& v) {
    if constexpr (archive_detail::is_raw<T>) {
      const std::uint64_t size = open_block(name);
      if (size % sizeof(T) != 0) mismatch(name, size, sizeof(T));
      v.resize(size / sizeof(T));
      take(v.data(), size);
    } else {
      std::uint64_t count = 0;
      (*this)(name, count);
      v.resize(count);
      for (auto& e : v) (*this)(name, e);
    }
  }
  void take_known(void* to, std::size_t n, std::string_view block_name);  // throws past the end
  [[noreturn]] void ends_inside(std::string_view block_name) const;
  Source source_;
  std::uint64_t remaining_;
  std::string where_;
  std::string block_name_;  // the block being read, for the errors
};

}  // namespace muppm
