#include "util/binary_io.hpp"

#include <zlib.h>

#include <fstream>

#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {

std::uint32_t crc32_of(const char* p, std::size_t n) {
  return static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(p), static_cast<uInt>(n)));
}

void ByteWriter::put_string(const std::string& s) {
  put(static_cast<std::uint32_t>(s.size()));
  out_ += s;
}

void ByteWriter::write_with_checksum(const std::filesystem::path& path) {
  put(crc32_of(out_.data(), out_.size()));
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(out_.data(), static_cast<std::streamsize>(out_.size()));
    f.flush();
    if (!f) throw Error(tmp + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

ByteReader::ByteReader(const std::filesystem::path& path, const char* kind, const char magic[8])
    : data_(read_text_file(path)), file_(path.string()), kind_(kind) {
  if (data_.size() < 8 || std::memcmp(data_.data(), magic, 8) != 0) {
    throw InputError(file_ + ": not an ecosim " + kind_ + " (expected the magic bytes " +
                     std::string(magic, 8) + ")");
  }
  if (data_.size() < 12) fail("truncated " + kind_ + ": no checksum");
  end_ = data_.size() - 4;
  std::uint32_t stored;
  std::memcpy(&stored, data_.data() + end_, 4);
  pos_ = 8;
  if (stored != crc32_of(data_.data(), end_)) {
    throw InputError(file_ + ": checksum mismatch: the " + kind_ + " is truncated or corrupt (" +
                     std::to_string(data_.size()) + " bytes)");
  }
}

std::string ByteReader::get_string(const char* what) {
  const auto n = get<std::uint32_t>(what);
  need(n, what);
  std::string s = data_.substr(pos_, n);
  pos_ += n;
  return s;
}

void ByteReader::need(std::size_t n, const char* what) const {
  if (end_ - pos_ < n) {
    fail("truncated " + kind_ + ": expected " + what + " at byte " + std::to_string(pos_) +
         ", found the end of the data");
  }
}

void ByteReader::expect_end() const {
  if (pos_ != end_) {
    fail(std::to_string(end_ - pos_) + " unexpected bytes before the checksum");
  }
}

void ByteReader::fail(const std::string& what) const { throw InputError(file_ + ": " + what); }

}  // namespace ecosim
