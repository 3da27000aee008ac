#include "gsx/dem/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace gsx::dem {
namespace {

constexpr char kMagic[8] = {'G', 'S', 'X', 'C', 'K', 'P', 'T', '1'};
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8;
constexpr std::size_t kChecksumSize = 8;

std::string system_error(const std::string& what, const std::filesystem::path& path) {
  return "checkpoint " + path.string() + ": " + what + ": " + std::strerror(errno);
}

void write_all(int fd, const Bytes& bytes, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw CheckpointError(system_error("cannot write", path));
    done += static_cast<std::size_t>(n);
  }
}

void fsync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw CheckpointError(system_error("cannot open directory", dir));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw CheckpointError(system_error("cannot fsync directory", dir));
}

}  // namespace

std::uint64_t fnv1a64(const std::byte* data, std::size_t size) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<std::uint64_t>(data[i]);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

void CheckpointFile::add(std::string name, Bytes data) {
  if (has(name)) throw std::logic_error("checkpoint section '" + name + "' added twice");
  sections_.emplace_back(std::move(name), std::move(data));
}

bool CheckpointFile::has(const std::string& name) const {
  return std::any_of(sections_.begin(), sections_.end(),
                     [&](const auto& s) { return s.first == name; });
}

const Bytes& CheckpointFile::section(const std::string& name) const {
  for (const auto& s : sections_) {
    if (s.first == name) return s.second;
  }
  throw CheckpointError("checkpoint: missing section '" + name + "'");
}

Bytes CheckpointFile::encode() const {
  ByteWriter payload;
  for (const auto& [name, data] : sections_) {
    payload.put(name);
    payload.put(static_cast<std::uint64_t>(data.size()));
    payload.append(data.data(), data.size());
  }
  ByteWriter file;
  file.append(kMagic, sizeof kMagic);
  file.put(kCheckpointFormatVersion);
  file.put(static_cast<std::uint32_t>(sections_.size()));
  file.put(static_cast<std::uint64_t>(payload.bytes().size()));
  file.append(payload.bytes().data(), payload.bytes().size());
  file.put(fnv1a64(file.bytes().data(), file.bytes().size()));
  return file.take();
}

CheckpointFile CheckpointFile::decode(const Bytes& bytes, const std::string& source) {
  const std::string where = "checkpoint " + source + ": ";
  if (bytes.size() < kHeaderSize + kChecksumSize) {
    throw CheckpointError(where + "truncated (" + std::to_string(bytes.size()) +
                          " bytes, shorter than the header)");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw CheckpointError(where + "not a gsx checkpoint (bad magic)");
  }
  ByteReader header(bytes, "header");
  header.skip(sizeof kMagic);
  const auto version = header.get<std::uint32_t>();
  if (version != kCheckpointFormatVersion) {
    throw CheckpointError(where + "format version " + std::to_string(version) +
                          ", this gsx reads version " + std::to_string(kCheckpointFormatVersion));
  }
  const auto count = header.get<std::uint32_t>();
  const auto payload_size = header.get<std::uint64_t>();
  const std::size_t expected = kHeaderSize + payload_size + kChecksumSize;
  if (payload_size > bytes.size() || bytes.size() != expected) {
    throw CheckpointError(where + "truncated or padded (" + std::to_string(bytes.size()) +
                          " bytes, header says " + std::to_string(expected) + ")");
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - kChecksumSize, kChecksumSize);
  if (stored != fnv1a64(bytes.data(), bytes.size() - kChecksumSize)) {
    throw CheckpointError(where + "checksum mismatch (the file is corrupt)");
  }
  const Bytes payload(bytes.begin() + kHeaderSize, bytes.end() - kChecksumSize);
  ByteReader reader(payload, "payload");
  CheckpointFile file;
  for (std::uint32_t s = 0; s < count; ++s) {
    std::string name = reader.get_string();
    const std::size_t size = reader.get_count(1);
    Bytes data(size);
    reader.read_into(data.data(), size);
    if (file.has(name)) throw CheckpointError(where + "section '" + name + "' appears twice");
    file.sections_.emplace_back(std::move(name), std::move(data));
  }
  reader.expect_end();
  return file;
}

void CheckpointFile::write(const std::filesystem::path& path) const {
  const Bytes bytes = encode();
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw CheckpointError(system_error("cannot create", temp));
  try {
    write_all(fd, bytes, temp);
    if (::fsync(fd) != 0) throw CheckpointError(system_error("cannot fsync", temp));
  } catch (...) {
    ::close(fd);
    std::filesystem::remove(temp);
    throw;
  }
  if (::close(fd) != 0) {
    std::filesystem::remove(temp);
    throw CheckpointError(system_error("cannot close", temp));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string message = system_error("cannot rename to " + path.string(), temp);
    std::filesystem::remove(temp);
    throw CheckpointError(message);
  }
  fsync_directory(path.parent_path());
}

CheckpointFile CheckpointFile::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("checkpoint " + path.string() + ": cannot open for reading");
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw CheckpointError("checkpoint " + path.string() + ": read error");
  Bytes bytes(raw.size());
  std::memcpy(bytes.data(), raw.data(), raw.size());
  return decode(bytes, path.string());
}

}  // namespace gsx::dem
