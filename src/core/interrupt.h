// Interrupted runs leave no temporary files: SIGINT, SIGTERM and SIGHUP end the process with exit
// code 128 + signal (130, 143, 129) after removing every temporary output still being written and
// stopping every child process (ffmpeg). Finished outputs stay; they were renamed into place whole.
#pragma once

#include <spawn.h>
#include <sys/types.h>

#include <filesystem>
#include <functional>

namespace pbr {

// Call first in main(), before any thread exists: blocks the signals in every thread (threads
// inherit the mask) and starts the one thread that waits for them, so the cleanup runs as
// ordinary code rather than in a signal handler. Also ignores SIGXFSZ, so that a file-size limit
// becomes a write error (and a removed temporary file) instead of a kill.
void installInterruptHandling();

// A temporary file registered for removal on interruption for as long as this object lives.
// The file itself is created (and removed on failure) by the caller.
class InterruptibleTemporary {
  public:
    explicit InterruptibleTemporary(std::filesystem::path temp);
    ~InterruptibleTemporary();
    InterruptibleTemporary(const InterruptibleTemporary&) = delete;
    InterruptibleTemporary& operator=(const InterruptibleTemporary&) = delete;

    // Renames the temporary file to `target`, atomically with respect to an interruption: the
    // output is either complete at `target` or absent. Throws std::filesystem::filesystem_error.
    void renameTo(const std::filesystem::path& target);

  private:
    std::filesystem::path temp_;
};

// A child process killed (SIGKILL) on interruption for as long as this object lives. `spawn`
// starts it and returns its pid (or -1); it runs under the cleanup's lock, so an interruption
// cannot fall between the start and the registration.
class InterruptibleChild {
  public:
    explicit InterruptibleChild(const std::function<pid_t()>& spawn);
    ~InterruptibleChild();
    InterruptibleChild(const InterruptibleChild&) = delete;
    InterruptibleChild& operator=(const InterruptibleChild&) = delete;

    pid_t pid() const { return pid_; }

  private:
    pid_t pid_;
};

// Sets `attr` so that a spawned child starts with an empty signal mask and default dispositions:
// a blocked or ignored signal would otherwise be inherited through exec.
void resetSignalsForChild(posix_spawnattr_t& attr);

}  // namespace pbr
