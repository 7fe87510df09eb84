#pragma once
// Writes a file so that it appears whole or not at all: to a temporary name, then renamed;
// and checks, before a run, that its outputs can be written where they are to go.
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace hdmm::app {

inline void writeAtomically(const std::filesystem::path& path,
                            const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path tmp = path.string() + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(path.string() + ": cannot write, expected a writable folder");
    write(out);
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp);
      throw std::runtime_error(path.string() + ": write failed (disk full?)");
    }
  }
  fs::rename(tmp, path);
}

// "12.3 MB"
inline std::string megabytes(std::uintmax_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB", static_cast<double>(bytes) / 1e6);
  return buf;
}

// Throws std::runtime_error (one line) unless `target` (a folder or file to be created, with
// any missing parent folders) can be created: its nearest existing ancestor must be a
// writable folder on a file system with at least `bytes` free for unprivileged users.
inline void checkOutputSpace(const std::filesystem::path& target, std::uintmax_t bytes) {
  namespace fs = std::filesystem;
  std::string text = target.string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  fs::path folder = fs::absolute(fs::path(text)).parent_path();
  std::error_code ec;
  while (!fs::exists(folder, ec) && folder.has_relative_path()) folder = folder.parent_path();
  if (!fs::is_directory(folder, ec))
    throw std::runtime_error(target.string() + ": " + folder.string() +
                             " is not a folder, expected a writable folder for the outputs");
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error(target.string() + ": cannot write in " + folder.string() + " (" +
                             std::strerror(errno) + "), expected a writable folder");
  struct statvfs fsinfo {};
  if (statvfs(folder.c_str(), &fsinfo) != 0) return;  // no figure: the writes will tell
  const std::uintmax_t free_bytes =
      static_cast<std::uintmax_t>(fsinfo.f_bavail) * static_cast<std::uintmax_t>(fsinfo.f_frsize);
  if (free_bytes < bytes)
    throw std::runtime_error(target.string() + ": the outputs need about " + megabytes(bytes) +
                             ", only " + megabytes(free_bytes) + " free in " + folder.string());
}

}  // namespace hdmm::app
