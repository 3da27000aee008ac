#pragma once
// SHA-256 for stage keys and artifact checks, by libcrypto (OpenSSL's EVP interface, Debian's
// libssl): 3-4x the hand-written loop it replaced (0.08 s against 0.27 s for the quickstart's
// 68 MB), which matters when a resume checks tens of GB. Not used for anything security-related.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

struct evp_md_ctx_st;

namespace gsx::util {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, std::size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  // Finishes the hash and returns it as 64 lowercase hex digits; the object is spent afterwards.
  std::string hex_digest();

 private:
  evp_md_ctx_st* context_;
};

std::string sha256_hex(std::string_view text);
// Hashes a file's bytes; throws std::runtime_error if it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace gsx::util
