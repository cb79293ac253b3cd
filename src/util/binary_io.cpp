#include "util/binary_io.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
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

namespace {

void make_parent(const std::filesystem::path& path) {
  if (!path.has_parent_path()) return;
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) {
    throw Error(path.parent_path().string() + ": cannot create the directory: " + ec.message());
  }
}

// Writes `bytes` to `tmp` and syncs it; on failure removes `tmp` and throws with errno's reason.
void write_whole(const std::string& tmp, const std::string& bytes) {
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(tmp + ": cannot create: " + std::strerror(errno));
  std::size_t done = 0;
  int err = 0;
  while (done < bytes.size() && err == 0) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno != EINTR) err = errno;
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  if (err == 0 && fsync(fd) != 0) err = errno;
  if (close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    unlink(tmp.c_str());
    throw Error(tmp + ": cannot write: " + std::strerror(err));
  }
}

}  // namespace

void check_can_write(const std::filesystem::path& path, const std::string& what) {
  try {
    make_parent(path);
    const std::string probe = path.string() + ".tmp";
    write_whole(probe, "");
    unlink(probe.c_str());
  } catch (const Error& e) {
    throw Error("cannot write the " + what + " " + path.string() +
                " (checked before any work): " + e.what());
  }
}

void ByteWriter::write_with_checksum(const std::filesystem::path& path) {
  put(crc32_of(out_.data(), out_.size()));
  make_parent(path);
  const auto tmp = path.string() + ".tmp";
  write_whole(tmp, out_);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    unlink(tmp.c_str());
    throw Error(path.string() + ": cannot replace: " + std::strerror(e));
  }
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
