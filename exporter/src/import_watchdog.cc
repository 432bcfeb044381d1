// The bounded run of an Assimp import (assimp_internal.h, RunBounded).
// Why a child process: Assimp 5.2.5 has no hook inside its converters (its
// ProgressHandler is called between stages), so neither a loop nor an
// allocation inside it can be stopped in-process; a child under RLIMIT_AS and
// a timer can be killed and leaves the host intact. The child does the whole
// import and sends its result over a pipe as bytes (rig_wire.h: the Rig, not
// the Assimp scene, which holds pointers), so the file is parsed once.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "assimp_internal.h"

#if defined(__SANITIZE_ADDRESS__)
#define KEYANIM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KEYANIM_ASAN 1
#endif
#endif

namespace keyanim::assimp_internal {
namespace {

// The child's exit codes beyond a Status code.
constexpr int kExitOutOfMemory = 100;

long AddressSpaceBytes() {
  long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return pages * ::sysconf(_SC_PAGESIZE);
}

// The reply's length goes first, so the parent sizes its buffer once (each
// page a growing buffer touches costs a page fault).
using ReplyLength = uint64_t;
// The parent reserves at most this much ahead of the bytes arriving.
constexpr ReplyLength kMaxReserve = ReplyLength{1} << 30;

void WriteAll(int fd, const char* data, size_t size) {
  for (size_t done = 0; done < size;) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
}

void WriteReply(int fd, const std::string& reply) {
  const ReplyLength length = reply.size();
  WriteAll(fd, reinterpret_cast<const char*>(&length), sizeof(length));
  WriteAll(fd, reply.data(), reply.size());
}

// Sends the work's bytes (exit 0) or its error message (exit: its code).
[[noreturn]] void RunChild(int fd, const std::function<Status(std::string*)>& work,
                           long memory_bytes) {
#ifndef KEYANIM_ASAN
  const rlimit limit{static_cast<rlim_t>(AddressSpaceBytes() + memory_bytes),
                     static_cast<rlim_t>(AddressSpaceBytes() + memory_bytes)};
  ::setrlimit(RLIMIT_AS, &limit);
#else
  (void)memory_bytes;
#endif
  Status s;
  std::string bytes;
  int code = 0;
  try {
    s = work(&bytes);
    code = static_cast<int>(s.code());
    // Assimp catches std::bad_alloc itself and reports it as its error text.
    if (s.message().find("bad_alloc") != std::string::npos) code = kExitOutOfMemory;
  } catch (const std::bad_alloc&) {
    code = kExitOutOfMemory;
  } catch (...) {
    code = static_cast<int>(StatusCode::kInternal);
  }
  WriteReply(fd, code == 0 ? bytes : s.message());
  // _exit: no static destructors, no flush of buffers copied from the parent.
  ::_exit(code);
}

std::string Mib(long bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

Status RunBounded(const std::string& path, const std::function<Status(std::string*)>& work,
                  double timeout_s, long memory_mib, std::string* result) {
  struct stat st {};
  const long file_bytes = ::stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : 0;
  const long memory = memory_mib > 0 ? memory_mib << 20 : (2048L << 20) + 256 * file_bytes;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return Internal(path + ": cannot create a pipe for the import");
  std::fflush(nullptr);  // the child must not flush the parent's buffers again
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    return Internal(path + ": cannot fork the bounded import");
  }
  if (pid == 0) {
    ::close(fds[0]);
    RunChild(fds[1], work, memory);
  }
  ::close(fds[1]);
  std::string received;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool timed_out = false;
  char buffer[1 << 16];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long>(left.count(), 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof(buffer));
    if (n <= 0) break;  // EOF: the child is done
    const bool had_length = received.size() >= sizeof(ReplyLength);
    received.append(buffer, static_cast<size_t>(n));
    if (!had_length && received.size() >= sizeof(ReplyLength)) {
      ReplyLength length = 0;
      std::memcpy(&length, received.data(), sizeof(length));
      received.reserve(sizeof(length) + static_cast<size_t>(std::min(length, kMaxReserve)));
    }
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  char limit[64];
  std::snprintf(limit, sizeof(limit), "%g s", timeout_s);
  if (timed_out)
    return DataLoss(path + ": import stopped after " + limit +
                    " (Assimp did not finish: a corrupt or pathological file)");
  if (WIFSIGNALED(status))
    return DataLoss(path + ": import crashed (signal " + std::to_string(WTERMSIG(status)) +
                    ") or exceeded " + Mib(memory) + " of memory: a corrupt file");
  const int code =
      WIFEXITED(status) ? WEXITSTATUS(status) : static_cast<int>(StatusCode::kInternal);
  if (code == kExitOutOfMemory)
    return DataLoss(path + ": import needs more than " + Mib(memory) +
                    " of memory (a corrupt file, or raise RigImportOptions::memory_mib)");
  ReplyLength length = 0;
  if (received.size() >= sizeof(length)) std::memcpy(&length, received.data(), sizeof(length));
  if (received.size() < sizeof(length) || received.size() - sizeof(length) != length)
    return Internal(path + ": the bounded import's reply is incomplete (exit " +
                    std::to_string(code) + ")");
  received.erase(0, sizeof(length));  // in place: no second buffer
  if (code == 0) {
    *result = std::move(received);
    return Status::Ok();
  }
  if (code > static_cast<int>(StatusCode::kInternal) || length == 0)
    return Internal(path + ": the bounded import failed (exit " + std::to_string(code) + ")");
  return Status(static_cast<StatusCode>(code), received);
}

}  // namespace keyanim::assimp_internal
