// ImportOptions::isolate: Assimp reads the file in a forked child process, so that a crash,
// an abort (Assimp 5.2.5 compiles its ai_assert in) or a hang inside one of its readers ends
// the child, not the program, and becomes a softgl::Error (docs/ROBUSTNESS.md). The child
// sends its Model, or its error, through a pipe in the format of model_serialization.hpp and
// exits; the parent reads until the pipe closes or the time limit passes, reaps the child and
// decodes the bytes, checking each length, since a child corrupted by the file may send
// anything.
//
// fork() in a process that already has threads (oneTBB's workers, a server's own): the child
// holds only the thread that forked, and POSIX promises only async-signal-safe functions
// there. glibc goes further (its malloc and stdio locks are reset in the child by its atfork
// handlers), which is what Assimp needs; the child touches nothing else of the parent's: it
// never returns into the caller's code and leaves with _exit, so no atexit handler, static
// destructor or stdio buffer flush of the parent's runs twice, and it does not use softgl's
// thread pool. A lock that another thread of the parent held at the fork and that Assimp
// needed would hang the child; the time limit is what ends that.
#include "scene/isolated_import.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include "scene/model_serialization.hpp"
#include "softgl/error.hpp"

// Sanitizer runtimes (ASan, UBSan) call a death callback before they end a process on a
// report; libFuzzer registers one that saves the current input as a crash of its own. Weak,
// so that it is null in builds without a sanitizer.
extern "C" __attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)(void));

namespace softgl::scene {

namespace {

using Clock = std::chrono::steady_clock;

std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw Error("cannot load model " + quoted(path) + ": " + why);
}

std::string signal_name(int signal) {
  if (const char* abbreviation = sigabbrev_np(signal)) return std::string("SIG") + abbreviation;
  return "signal " + std::to_string(signal);
}

// --- the child ------------------------------------------------------------------------------

// Writes all of `bytes`; gives up quietly when the parent has gone (EPIPE: SIGPIPE is
// ignored in the child, so that the write fails instead of killing it).
void write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

// The child dies of a crash as the kernel reports it, whatever handlers the parent installed
// (a sanitizer's, libFuzzer's, a server's crash reporter: none of them is the child's to
// run), writes no core file for a hostile input, and says nothing on the parent's terminal:
// its stdout and stderr (Assimp's and a sanitizer's chatter) go to /dev/null.
void prepare_child_process() {
  for (const int fatal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS}) {
    std::signal(fatal, SIG_DFL);
  }
  std::signal(SIGPIPE, SIG_IGN);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
  const int null = ::open("/dev/null", O_RDWR);
  if (null >= 0) {
    for (const int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO}) ::dup2(null, fd);
    if (null > STDERR_FILENO) ::close(null);
  }
}

// SOFTGL_TEST_IMPORT_CHILD_FAULT (isolated_import.hpp): faults that happen before the import.
void apply_test_fault(std::string_view fault, int answer_fd) {
  if (fault == "segv") std::raise(SIGSEGV);
  if (fault == "abort") std::abort();
  if (fault == "hang") {
    for (;;) ::pause();
  }
  if (fault == "exit-silently") ::_exit(0);
  if (fault == "garbage") {
    write_all(answer_fd, "SGLM\x07garbage that is not an answer");
    ::_exit(0);
  }
}

[[noreturn]] void run_child(int answer_fd, const std::filesystem::path& path,
                            const ImportOptions& options) noexcept {
  prepare_child_process();
  const char* fault_variable = std::getenv("SOFTGL_TEST_IMPORT_CHILD_FAULT");
  const std::string_view fault = fault_variable != nullptr ? fault_variable : "";
  apply_test_fault(fault, answer_fd);
  std::string answer;
  int status = 1;
  try {
    answer = encode_model_answer(read_with_assimp(path, options));
    status = 0;
  } catch (const Error& error) {
    answer = encode_error_answer(error.what());
  } catch (const std::bad_alloc&) {
    answer = encode_out_of_memory_answer();
  } catch (const std::exception& error) {
    answer = encode_error_answer("cannot load model " + quoted(path) + ": " + error.what());
  } catch (...) {
    ::_exit(2);
  }
  if (fault == "truncate") answer.resize(answer.size() / 2);
  write_all(answer_fd, answer);
  ::_exit(status);
}

// --- the parent -----------------------------------------------------------------------------

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd = -1) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { close(); }
  int get() const { return fd_; }
  void close() {
    if (fd_ >= 0) ::close(fd_);  // not retried on EINTR: Linux has closed the fd anyway
    fd_ = -1;
  }

 private:
  int fd_;
};

// The child until it is reaped; the destructor kills and reaps it if an exception (a
// bad_alloc while its answer grows) leaves before wait() did, so no zombie is left.
class ChildProcess {
 public:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (pid_ > 0) kill_and_reap();
  }

  struct End {
    bool timed_out = false;     // the deadline passed first: it has been killed and reaped
    std::optional<int> status;  // its wait status; none when it was reaped elsewhere
  };

  // Waits for it to end, until `deadline` when there is one.
  End wait(std::optional<Clock::time_point> deadline) {
    for (;;) {
      int status = 0;
      const pid_t done = ::waitpid(pid_, &status, deadline ? WNOHANG : 0);
      if (done == pid_) {
        pid_ = -1;
        return {false, status};
      }
      if (done < 0 && errno != EINTR) {
        // ECHILD: the system reaped it already (the program set SIGCHLD to SIG_IGN); its
        // answer is all there is to go by.
        pid_ = -1;
        return {false, std::nullopt};
      }
      if (deadline && Clock::now() >= *deadline) {
        kill_and_reap();
        return {true, std::nullopt};
      }
      // It closed the pipe and is exiting: this takes microseconds to milliseconds.
      if (deadline) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  void kill_and_reap() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }

 private:
  pid_t pid_;
};

enum class ReadEnd { Closed, TimedOut };

// Everything the child writes, until it closes the pipe (exits) or the deadline passes.
ReadEnd read_answer(int fd, std::optional<Clock::time_point> deadline, std::string& bytes) {
  char buffer[1 << 16];
  for (;;) {
    int timeout_ms = -1;
    if (deadline) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(*deadline - Clock::now());
      if (left.count() <= 0) return ReadEnd::TimedOut;
      timeout_ms = static_cast<int>(std::min<long long>(left.count(), 1 << 30));
    }
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, timeout_ms);
    if (polled < 0 && errno == EINTR) continue;
    if (polled < 0) throw std::system_error(errno, std::generic_category(), "poll");
    if (polled == 0) continue;  // the deadline check above ends the loop
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) throw std::system_error(errno, std::generic_category(), "read");
    if (n == 0) return ReadEnd::Closed;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

}  // namespace

Model read_in_child(const std::filesystem::path& path, const ImportOptions& options) {
  const double limit = options.time_limit_seconds;
  if (!(limit >= 0.0) || limit > 1e9) {
    throw Error("load_model: time_limit_seconds must be 0 (none) or a number of seconds, not " +
                seconds_text(limit));
  }
  std::optional<Clock::time_point> deadline;
  if (limit > 0.0) {
    deadline = Clock::now() +
               std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
  }
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) {
    fail(path, std::string("cannot start the importer (pipe: ") + std::strerror(errno) + ")");
  }
  FileDescriptor read_end(ends[0]);
  FileDescriptor write_end(ends[1]);
  const pid_t pid = ::fork();
  if (pid < 0) {
    fail(path, std::string("cannot start the importer (fork: ") + std::strerror(errno) + ")");
  }
  if (pid == 0) {
    ::close(ends[0]);
    run_child(ends[1], path, options);
  }
  ChildProcess child(pid);
  write_end.close();  // else the pipe never reports the child's end

  std::string bytes;
  ReadEnd end;
  try {
    end = read_answer(read_end.get(), deadline, bytes);
  } catch (const std::system_error& error) {
    fail(path, std::string("cannot read the importer's answer (") + error.what() + ")");
  }
  read_end.close();
  const ChildProcess::End child_end =
      end == ReadEnd::TimedOut ? ChildProcess::End{true, std::nullopt} : child.wait(deadline);
  if (child_end.timed_out) {
    child.kill_and_reap();
    fail(path, "the importer took longer than " + seconds_text(limit) + " s; stopped");
  }
  // Exit status 0 comes with a Model, 1 with an error (model_serialization.hpp); with the
  // status unknown, the answer alone decides.
  const std::optional<int> status = child_end.status;
  if (status && WIFSIGNALED(*status)) {
    const int signal = WTERMSIG(*status);
    fail(path, "the importer crashed (" + signal_name(signal) + ") while reading it" +
                   (signal == SIGKILL ? " (killed from outside: out of memory?)" : ""));
  }
  const std::optional<int> code =
      status ? std::optional<int>(WIFEXITED(*status) ? WEXITSTATUS(*status) : -1) : std::nullopt;
  const auto failed = [&] {
    fail(path, "the importer failed (exit status " + std::to_string(code.value_or(-1)) +
                   ") while reading it");
  };
  if (bytes.empty()) {
    if (code.value_or(0) == 0) fail(path, "the importer ended without an answer");
    failed();  // a sanitizer's report ends the child with exit status 1 before it answers
  }
  ImportAnswer answer;
  try {
    answer = decode_answer(bytes);
  } catch (const Error& error) {
    if (code.value_or(0) > 1) failed();
    fail(path, std::string("the importer's answer is unreadable (") + error.what() + ")");
  }
  const int expected_code = answer.kind == AnswerKind::Model ? 0 : 1;
  if (code.value_or(expected_code) != expected_code) failed();
  switch (answer.kind) {
    case AnswerKind::Model:
      answer.model.source = path;  // the caller's own, not what the child says
      return std::move(answer.model);
    case AnswerKind::Error:
      throw Error(answer.message);
    case AnswerKind::OutOfMemory:
      break;
  }
  throw std::bad_alloc();  // as load_model in this process would have ended
}

}  // namespace softgl::scene
