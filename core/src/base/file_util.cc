#include "keyanim/base/file_util.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace keyanim {

namespace fs = std::filesystem;

Status WriteAtomically(const std::string& path,
                       const std::function<Status(const std::string& tmp_path)>& write) {
  const fs::path target(path);
  if (target.has_parent_path() && !fs::exists(target.parent_path()))
    return IoError(path + ": output folder " + target.parent_path().string() + " does not exist");
  const std::string tmp = (target.parent_path() / (".tmp." + std::to_string(getpid()) + "." +
                                                   target.filename().string())).string();
  Status status = write(tmp);
  if (!status.ok()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    return status;
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return IoError(path + ": cannot rename temporary file: " + ec.message());
  }
  return Status::Ok();
}

Status WriteFileAtomic(const std::string& path, const std::string& contents) {
  return WriteAtomically(path, [&](const std::string& tmp) -> Status {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return IoError(path + ": cannot open for writing: " + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) return IoError(path + ": write failed: " + std::strerror(errno));
    return Status::Ok();
  });
}

Result<std::string> ReadFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return NotFound(path + ": no such file");
  if (fs::is_directory(path, ec)) return InvalidArgument(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return IoError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string BaseName(const std::string& path) { return fs::path(path).filename().string(); }

}  // namespace keyanim
