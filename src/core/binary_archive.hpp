#pragma once
// Raw binary streams of trivially copyable values and arrays, for checkpoints: the exact bits of
// the state, so that a restart continues bit-identically on the same build and machine.
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace spreadsim {

class BinaryWriter {
 public:
  explicit BinaryWriter(std::ostream& out) : out_(out) {}
  template <typename T> void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T> void array(const std::vector<T>& values) {
    value(static_cast<std::uint64_t>(values.size()));
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(T)));
  }

 private:
  std::ostream& out_;
};

class BinaryReader {
 public:
  // `source` names the stream in errors.
  BinaryReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  template <typename T> T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    read(&v, sizeof(T));
    return v;
  }
  template <typename T> void value(T& v) { v = value<T>(); }
  template <typename T> void array(std::vector<T>& values) {
    const auto count = value<std::uint64_t>();
    if (count > (std::uint64_t{1} << 40) / sizeof(T)) throw Error(source_ + ": corrupt array length");
    values.resize(count);
    read(values.data(), count * sizeof(T));
  }
  const std::string& source() const { return source_; }

 private:
  void read(void* into, std::size_t bytes) {
    in_.read(static_cast<char*>(into), static_cast<std::streamsize>(bytes));
    if (static_cast<std::size_t>(in_.gcount()) != bytes) throw Error(source_ + ": truncated checkpoint");
  }
  std::istream& in_;
  std::string source_;
};

}  // namespace spreadsim
