#pragma once
// SHA-256 (FIPS 180-4), for identities of user files (model weights): the hex digest is the one
// `sha256sum FILE` prints, so a user can check a report's hash by hand.

#include <cstddef>
#include <cstdint>
#include <string>

namespace ob {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t n);
  //! The digest as 64 lowercase hex digits; the object must not be updated afterwards.
  std::string hexDigest();

 private:
  void block(const std::uint8_t* p);
  std::uint32_t h_[8];
  std::uint8_t buf_[64];
  std::size_t buf_len_ = 0;
  std::uint64_t total_ = 0;  // [bytes]
};

//! sha256 of a string's bytes, hex.
std::string sha256Hex(const std::string& bytes);
//! sha256 of a file's bytes, hex, read in chunks. Throws UserError naming the file when it
//! cannot be read.
std::string sha256OfFile(const std::string& path);

}  // namespace ob
