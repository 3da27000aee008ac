#pragma once
// Little-endian byte encoding for checkpoint sections: a writer that appends plain values and a
// reader that takes them back in the same order, refusing to read past the end of its section.
#include <Eigen/Core>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gsx::dem {

static_assert(std::endian::native == std::endian::little,
              "checkpoints are stored little-endian; add byte swapping for this platform");

// A checkpoint that cannot be read: wrong magic or version, bad checksum, truncation, missing or
// malformed section. The message names the file or section and the reason.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Bytes = std::vector<std::byte>;

class ByteWriter {
 public:
  template <class T>
  requires std::is_arithmetic_v<T>
  void put(T value) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  void put(const Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a) put(v[a]);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    append(s.data(), s.size());
  }
  void append(const void* data, std::size_t size) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + size);
    if (size > 0) std::memcpy(bytes_.data() + at, data, size);
  }
  const Bytes& bytes() const { return bytes_; }
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

class ByteReader {
 public:
  // `what` names the section in error messages.
  ByteReader(const Bytes& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  template <class T>
  requires std::is_arithmetic_v<T> T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  Eigen::Vector3d get_vector3() {
    Eigen::Vector3d v;
    for (int a = 0; a < 3; ++a) v[a] = get<double>();
    return v;
  }
  std::string get_string() {
    const auto size = get<std::uint64_t>();
    check_count(size, 1);
    const std::byte* p = take(static_cast<std::size_t>(size));
    return std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(size));
  }
  // A count of items of `item_size` bytes each that must still fit in the section; guards the
  // allocation a corrupt count would otherwise cause.
  std::size_t get_count(std::size_t item_size) {
    const auto n = get<std::uint64_t>();
    check_count(n, item_size);
    return static_cast<std::size_t>(n);
  }
  void read_into(void* out, std::size_t size) {
    const std::byte* p = take(size);
    if (size > 0) std::memcpy(out, p, size);
  }
  void skip(std::size_t size) { take(size); }
  bool at_end() const { return at_ == bytes_.size(); }
  // Throws unless every byte of the section was read.
  void expect_end() const {
    if (!at_end()) throw CheckpointError("checkpoint section '" + what_ + "': trailing bytes");
  }

 private:
  const std::byte* take(std::size_t size) {
    if (size > bytes_.size() - at_) {
      throw CheckpointError("checkpoint section '" + what_ + "': truncated");
    }
    const std::byte* p = bytes_.data() + at_;
    at_ += size;
    return p;
  }
  void check_count(std::uint64_t n, std::size_t item_size) const {
    if (item_size > 0 && n > (bytes_.size() - at_) / item_size) {
      throw CheckpointError("checkpoint section '" + what_ + "': count " + std::to_string(n) +
                            " exceeds the section's size");
    }
  }

  const Bytes& bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

}  // namespace gsx::dem
