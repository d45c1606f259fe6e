#include "isolated_read.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <chrono>
#include <cstring>
#include <exception>

#include "bhydro/error.h"

namespace bhydro {
namespace {

// The exit codes of the child: read without error, a bhydro::Error (message on the pipe),
// another exception.
constexpr int kReadOk = 0, kReadError = 3, kReadOtherException = 4;

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Reads until the writer closes the pipe; false if that takes longer than `limit_seconds`.
bool readAll(int fd, int limit_seconds, std::string& text) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(limit_seconds);
  char buffer[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return false;
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

void tryInChildProcess(const std::string& path, const std::string& format, const std::function<void()>& read,
                       int time_limit_seconds) {
  int message_pipe[2];
  if (::pipe(message_pipe) != 0) {  // no child possible: read in this process as before
    read();
    return;
  }
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(message_pipe[0]);
    ::close(message_pipe[1]);
    read();
    return;
  }
  if (child == 0) {
    // The child: _exit, never exit, so that no atexit handler (LeakSanitizer's leak check,
    // HDF5's library shutdown, stdio flushes of the parent's buffers) runs in it.
    ::close(message_pipe[0]);
    int code = kReadOk;
    try {
      read();
    } catch (const Error& e) {
      writeAll(message_pipe[1], e.what());
      code = kReadError;
    } catch (const std::exception& e) {
      writeAll(message_pipe[1], e.what());
      code = kReadOtherException;
    } catch (...) {
      code = kReadOtherException;
    }
    ::close(message_pipe[1]);
    ::_exit(code);
  }
  ::close(message_pipe[1]);
  std::string message;
  const bool finished = readAll(message_pipe[0], time_limit_seconds, message);
  ::close(message_pipe[0]);
  if (!finished) {
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    throw Error(format + " file '" + path + "' is malformed: reading it took longer than " +
                std::to_string(time_limit_seconds) + " s (stopped)");
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) throw Error(format + " file '" + path + "': cannot wait for the reading process");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kReadOk) {
    read();
    return;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kReadError) throw Error(message);
  if (WIFEXITED(status) && WEXITSTATUS(status) == kReadOtherException)
    throw Error(format + " file '" + path + "' could not be read: " + message);
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = ::strsignal(sig);
    throw Error(format + " file '" + path + "' is malformed: the " + format +
                " library crashed reading it (signal " + std::to_string(sig) + ", " + (name ? name : "?") + ")");
  }
  // Under AddressSanitizer a crash of the child is caught and reported by the sanitizer, which
  // then exits with status 1 instead of dying of the signal.
  throw Error(format + " file '" + path + "' is malformed: the reading process failed (exit status " +
              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ", a crash inside the " + format +
              " library; its report, if any, is on stderr)");
}

}  // namespace bhydro
