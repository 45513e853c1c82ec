#pragma once
// Little helpers for the learned binary files: append/read plain values and strings, and an
// FNV-1a checksum so corrupt files are caught.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "Framework/Error.h"

namespace cuefusion::features {

/// FNV-1a 64-bit hash of a byte range.
inline std::uint64_t fnv1a(const std::uint8_t* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= data[i];
    hash *= 1099511628211ull;
  }
  return hash;
}

/// Appends values to a byte buffer.
class ByteWriter {
 public:
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void put(const T& value) { putBytes(reinterpret_cast<const std::uint8_t*>(&value), sizeof(T)); }
  void putString(const std::string& text) {
    put(static_cast<std::uint32_t>(text.size()));
    putBytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  }
  void putBytes(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return;
    const std::size_t offset = bytes.size();
    bytes.resize(offset + size);
    std::memcpy(bytes.data() + offset, data, size);
  }
  /// Appends the checksum of everything so far and writes the file.
  void writeWithChecksum(const std::string& file);
  std::vector<std::uint8_t> bytes;
};

/// Reads values from a file's bytes; every read past the end throws Error("<file>: ...").
class ByteReader {
 public:
  /// Loads the file and verifies its trailing checksum.
  ByteReader(const std::string& file, const std::string& magic);
  template <class T>
  requires std::is_trivially_copyable_v<T> T get(const char* what) {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  std::string getString(const char* what, std::size_t max_length = 1 << 20);
  const std::uint8_t* getBytes(std::size_t size, const char* what) {
    need(size, what);
    const std::uint8_t* p = bytes_.data() + offset_;
    offset_ += size;
    return p;
  }
  /// Throws unless every byte before the checksum was read.
  void expectEnd() const;
  [[nodiscard]] Error error(const std::string& what) const { return Error(file_ + ": " + what); }

 private:
  void need(std::size_t size, const char* what) const;
  std::string file_;
  std::vector<std::uint8_t> bytes_;
  std::size_t offset_ = 0;
  std::size_t end_ = 0;  ///< where the checksum starts
};

}  // namespace cuefusion::features
