#include "Modules/Perception/Features/BinaryIo.h"

#include <fstream>
#include <iterator>

namespace cuefusion::features {

void ByteWriter::writeWithChecksum(const std::string& file) {
  const std::uint64_t checksum = fnv1a(bytes.data(), bytes.size());
  put(checksum);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(file + ": cannot open for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(file + ": write failed");
}

ByteReader::ByteReader(const std::string& file, const std::string& magic) : file_(file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file + ": cannot open (missing file?)");
  bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (bytes_.size() < magic.size() + sizeof(std::uint64_t))
    throw error("truncated (" + std::to_string(bytes_.size()) + " bytes)");
  if (std::memcmp(bytes_.data(), magic.data(), magic.size()) != 0)
    throw error("not a " + magic + " file (wrong magic)");
  end_ = bytes_.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, bytes_.data() + end_, sizeof(stored));
  if (stored != fnv1a(bytes_.data(), end_)) throw error("checksum mismatch (corrupt file)");
  offset_ = magic.size();
}

std::string ByteReader::getString(const char* what, std::size_t max_length) {
  const auto length = get<std::uint32_t>(what);
  if (length > max_length) throw error(std::string(what) + ": implausible length");
  const std::uint8_t* p = getBytes(length, what);
  return {reinterpret_cast<const char*>(p), length};
}

void ByteReader::need(std::size_t size, const char* what) const {
  if (offset_ + size > end_) throw error(std::string("truncated while reading ") + what);
}

void ByteReader::expectEnd() const {
  if (offset_ != end_)
    throw error(std::to_string(end_ - offset_) + " unexpected bytes after the data");
}

}  // namespace cuefusion::features
