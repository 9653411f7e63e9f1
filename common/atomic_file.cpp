#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/error.hpp"

namespace ob {
namespace {

void writeAll(int fd, std::string_view data, const std::string& path) {
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

void createOutputFolder(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw UserError(path + ": cannot create the output folder: " + ec.message());
}

void expectNewOutputFolder(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return;
  if (!std::filesystem::is_directory(path, ec) || !std::filesystem::is_empty(path, ec))
    throw UserError(path + ": already exists and is not an empty folder (expected a new output folder)");
}

void writeFileAtomic(const std::string& path, std::string_view content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) createOutputFolder(target.parent_path().string());
  std::string tmpl = (target.has_parent_path() ? target.parent_path().string() + "/" : "") + "." +
                     target.filename().string() + ".tmpXXXXXX";
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw UserError(path + ": cannot create the output file: " + std::strerror(errno));
  try {
    writeAll(fd, content, path);
    if (::fsync(fd) != 0) throw std::runtime_error("cannot sync " + path + ": " + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw;
  }
  ::close(fd);
  ::chmod(tmpl.c_str(), 0644);
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    ::unlink(tmpl.c_str());
    throw std::runtime_error("cannot rename onto " + path + ": " + std::strerror(errno));
  }
}

void appendLineAtomic(const std::string& path, std::string_view line) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) createOutputFolder(target.parent_path().string());
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw UserError(path + ": cannot open the output file: " + std::strerror(errno));
  std::string buf(line);
  buf.push_back('\n');
  try {
    writeAll(fd, buf, path);
    ::fsync(fd);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace ob
