// The state of a run as named blocks of bytes, for checkpoint and restart (docs/restart.md).
// Every owner of state has one visit function, `template <class Archive> void checkpoint(Archive&
// ar)`, which names its members in order: ar("velocity", velocity); the same function writes
// (ArchiveWriter) and reads (ArchiveReader), so that what is saved and what is restored cannot
// drift apart. A block is [u32 name length][name][u64 byte count][bytes]; values are stored as
// their bytes (this machine's layout: a checkpoint is for a restart here, not an exchange format).
#pragma once

#include <cstdint>
#include <cstring>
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
  const std::string& bytes() const { return bytes_; }
  // Empties the archive and keeps its memory (a run writes many checkpoints of one size).
  void clear() { bytes_.clear(); }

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
  std::string bytes_;
};

class ArchiveReader {
 public:
  // `where`: what the bytes are (the checkpoint file), for the errors.
  ArchiveReader(std::string_view bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}

  template <class T>
  void operator()(std::string_view name, T& value) {
    if constexpr (archive_detail::is_raw<T>) {
      const std::string_view b = block(name);
      if (b.size() != sizeof(T)) mismatch(name, b.size(), sizeof(T));
      std::memcpy(static_cast<void*>(&value), b.data(), sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      value = std::string(block(name));
    } else if constexpr (requires(T & t) { t.checkpoint(*this); }) {
      block(name);
      value.checkpoint(*this);
    } else if constexpr (archive_detail::is_pair<T>::value) {
      (*this)(name, value.first), (*this)(name, value.second);
    } else {
      read_vector(name, value);
    }
  }
  bool done() const { return offset_ == bytes_.size(); }

 private:
  template <class T, class A>
  void read_vector(std::string_view name, std::vector<T, A>& v) {
    if constexpr (archive_detail::is_raw<T>) {
      const std::string_view b = block(name);
      if (b.size() % sizeof(T) != 0) mismatch(name, b.size(), sizeof(T));
      v.resize(b.size() / sizeof(T));
      if (!b.empty()) std::memcpy(static_cast<void*>(v.data()), b.data(), b.size());
    } else {
      std::uint64_t count = 0;
      (*this)(name, count);
      v.resize(count);
      for (auto& e : v) (*this)(name, e);
    }
  }
  std::string_view block(std::string_view name);
  [[noreturn]] void mismatch(std::string_view name, std::size_t got, std::size_t unit) const;
  std::string_view bytes_;
  std::string where_;
  std::size_t offset_ = 0;
};

}  // namespace muppm
