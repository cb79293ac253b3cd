#pragma once
// Little-endian binary records with a CRC-32 (zlib) trailer, for policy files and training
// checkpoints. Every read error names the file and what was expected where.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

namespace ecosim {

// Throws Error (naming `what`, the path and the system's reason) unless a file can be written at
// `path`: its directory is made if missing, and a temporary file is created and removed there.
// Lets a long job find an unwritable output before its work, not after.
void check_can_write(const std::filesystem::path& path, const std::string& what);

class ByteWriter {
 public:
  template <typename T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // every target ecosim builds for is little-endian
    out_.append(b, sizeof(T));
  }
  void put_string(const std::string& s);
  void put_bytes(const char* p, std::size_t n) { out_.append(p, n); }
  // Appends the CRC-32 of everything so far and writes the file atomically (temp + rename). On
  // failure throws Error with the system's reason and leaves no temporary file; an existing file
  // at `path` is then unchanged.
  void write_with_checksum(const std::filesystem::path& path);

 private:
  std::string out_;
};

class ByteReader {
 public:
  // Reads the whole file and checks its trailing CRC-32; `kind` names it in errors
  // ("policy file", "checkpoint").
  ByteReader(const std::filesystem::path& path, const char* kind, const char magic[8]);

  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string get_string(const char* what);
  std::size_t remaining() const { return end_ - pos_; }
  // Throws unless every byte before the checksum was read.
  void expect_end() const;
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void need(std::size_t n, const char* what) const;
  std::string data_;
  std::string file_;
  std::string kind_;
  std::size_t pos_ = 0, end_ = 0;
};

std::uint32_t crc32_of(const char* p, std::size_t n);

}  // namespace ecosim
