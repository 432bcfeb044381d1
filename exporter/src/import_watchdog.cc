// The bounded run of an Assimp import (assimp_internal.h, RunBounded).
// Why a child process: Assimp 5.2.5 has no hook inside its converters (its
// ProgressHandler is called between stages), so neither a loop nor an
// allocation inside it can be stopped in-process; a child under RLIMIT_AS and
// a timer can be killed and leaves the host intact. The child does the whole
// import and leaves its result (rig_wire.h: the Rig, not the Assimp scene,
// which holds pointers) in a memfd the parent maps after the child exits, so
// the file is parsed once and the result is not copied through a pipe (on a
// VM with shadow page tables, 0.5 MB through a pipe costs ~4 ms). The pipe
// carries an error's message and the end of the child.
#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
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

void WriteAll(int fd, const std::string& bytes) {
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
}

// The work's result buffer: `result_fd` sized to n bytes and mapped shared.
char* MapResult(int result_fd, size_t n) {
  if (n == 0 || ::ftruncate(result_fd, static_cast<off_t>(n)) != 0) return nullptr;
  void* p = ::mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_SHARED, result_fd, 0);
  return p == MAP_FAILED ? nullptr : static_cast<char*>(p);
}

// Runs the work (its result in result_fd, exit 0) or sends its error message
// (exit: its code).
[[noreturn]] void RunChild(int fd, int result_fd, const BoundedWork& work, long memory_bytes) {
#ifndef KEYANIM_ASAN
  const rlimit limit{static_cast<rlim_t>(AddressSpaceBytes() + memory_bytes),
                     static_cast<rlim_t>(AddressSpaceBytes() + memory_bytes)};
  ::setrlimit(RLIMIT_AS, &limit);
#else
  (void)memory_bytes;
#endif
  // Large blocks from the heap, kept when freed: Assimp's big buffers are
  // reused instead of mapped afresh, each page costing a new fault (~90 of
  // ~760 for a 350 KB glb). The child is short-lived, so nothing is trimmed.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  Status s;
  int code = 0;
  try {
    s = work([result_fd](size_t n) { return MapResult(result_fd, n); });
    code = static_cast<int>(s.code());
    // Assimp catches std::bad_alloc itself and reports it as its error text.
    if (s.message().find("bad_alloc") != std::string::npos) code = kExitOutOfMemory;
  } catch (const std::bad_alloc&) {
    code = kExitOutOfMemory;
  } catch (...) {
    code = static_cast<int>(StatusCode::kInternal);
  }
  if (code != 0) WriteAll(fd, s.message());
  // _exit: no static destructors, no flush of buffers copied from the parent.
  ::_exit(code);
}

std::string Mib(long bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// Appends what arrives on `fd` to *message until EOF (true) or the deadline
// (false).
bool ReadUntilEof(int fd, double timeout_s, std::string* message) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buffer[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long>(left.count(), 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;  // EOF: the child is done
    message->append(buffer, static_cast<size_t>(n));
  }
}

// Maps the child's result and hands it to `consume`.
Status ConsumeResult(const std::string& path, int result_fd, const BoundedResult& consume) {
  struct stat st {};
  if (::fstat(result_fd, &st) != 0 || st.st_size <= 0)
    return Internal(path + ": the bounded import left no result");
  const size_t size = static_cast<size_t>(st.st_size);
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_SHARED, result_fd, 0);
  if (p == MAP_FAILED) return Internal(path + ": cannot map the bounded import's result");
  // Decoding allocates what the result describes: its bad_alloc, like every
  // exception of the in-process path, becomes the file's error.
  Status s = Status::Ok();
  try {
    s = consume(static_cast<const char*>(p), size);
  } catch (const std::exception& e) {
    s = DataLoss(path + ": cannot read the bounded import's result: " + e.what());
  }
  ::munmap(p, size);
  return s;
}

// The Status of a child that ended with wait `status` after sending `message`.
Status ChildStatus(const std::string& path, int status, bool timed_out, double timeout_s,
                   long memory, const std::string& message) {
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
  if (code == 0) return Status::Ok();
  if (code > static_cast<int>(StatusCode::kInternal) || message.empty())
    return Internal(path + ": the bounded import failed (exit " + std::to_string(code) + ")");
  return Status(static_cast<StatusCode>(code), message);
}

}  // namespace

Status RunBounded(const std::string& path, const BoundedWork& work, const BoundedResult& consume,
                  double timeout_s, long memory_mib) {
  struct stat st {};
  const long file_bytes = ::stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : 0;
  const long memory = memory_mib > 0 ? memory_mib << 20 : (2048L << 20) + 256 * file_bytes;
  const int result_fd = ::memfd_create("keyanim-import", MFD_CLOEXEC);
  if (result_fd < 0) return Internal(path + ": cannot create the import's result buffer");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::close(result_fd);
    return Internal(path + ": cannot create a pipe for the import");
  }
  std::fflush(nullptr);  // the child must not flush the parent's buffers again
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]), ::close(result_fd);
    return Internal(path + ": cannot fork the bounded import");
  }
  if (pid == 0) {
    ::close(fds[0]);
    RunChild(fds[1], result_fd, work, memory);
  }
  ::close(fds[1]);
  std::string message;
  const bool timed_out = !ReadUntilEof(fds[0], timeout_s, &message);
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  pid_t waited;
  while ((waited = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  if (waited < 0) {  // e.g. a host that ignores SIGCHLD: the child's end is unknown
    ::close(result_fd);
    return Internal(path + ": cannot wait for the bounded import: " + std::strerror(errno));
  }
  Status s = ChildStatus(path, status, timed_out, timeout_s, memory, message);
  if (s.ok()) s = ConsumeResult(path, result_fd, consume);
  ::close(result_fd);
  return s;
}

}  // namespace keyanim::assimp_internal
