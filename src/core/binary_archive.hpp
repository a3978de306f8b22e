#pragma once
// Raw binary streams of trivially copyable values and arrays, for checkpoints: the exact bits of
// the state, so that a restart continues bit-identically on the same build and machine.
#include <algorithm>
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
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void array(const std::vector<T>& values) {
    value(static_cast<std::uint64_t>(values.size()));
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(values.data()),
               static_cast<std::streamsize>(values.size() * sizeof(T)));
  }

 private:
  std::ostream& out_;
};

class BinaryReader {
 public:
  // `source` names the stream in errors.
  BinaryReader(std::istream& in, std::string source)
      : in_(in), source_(std::move(source)), remaining_(bytes_left(in)) {}
  template <typename T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    read(&v, sizeof(T));
    return v;
  }
  template <typename T>
  void value(T& v) {
    v = value<T>();
  }
  template <typename T>
  void array(std::vector<T>& values) {
    const auto count = value<std::uint64_t>();
    // A damaged length must not allocate more than the stream could fill.
    if (count > remaining_ / sizeof(T))
      throw Error(source_ + ": corrupt checkpoint (an array of " + std::to_string(count) +
                  " values, " + std::to_string(remaining_) + " bytes left)");
    values.resize(count);
    read(values.data(), count * sizeof(T));
  }
  const std::string& source() const { return source_; }

 private:
  // What is left of a seekable stream; an unseekable one is bounded by 1 TiB.
  static std::uint64_t bytes_left(std::istream& in) {
    const std::istream::pos_type here = in.tellg();
    if (here == std::istream::pos_type(-1)) return std::uint64_t{1} << 40;
    in.seekg(0, std::ios::end);
    const std::istream::pos_type end = in.tellg();
    in.seekg(here);
    return end > here ? static_cast<std::uint64_t>(end - here) : 0;
  }
  void read(void* into, std::size_t bytes) {
    in_.read(static_cast<char*>(into), static_cast<std::streamsize>(bytes));
    if (static_cast<std::size_t>(in_.gcount()) != bytes)
      throw Error(source_ + ": truncated checkpoint");
    remaining_ -= std::min<std::uint64_t>(remaining_, bytes);
  }
  std::istream& in_;
  std::string source_;
  std::uint64_t remaining_;
};

}  // namespace spreadsim
