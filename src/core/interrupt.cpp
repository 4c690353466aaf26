#include "core/interrupt.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <thread>

namespace fs = std::filesystem;

namespace pbr {
namespace {

// What an interruption must undo, guarded by one mutex so that a rename into place and the
// cleanup never interleave: an output is either renamed whole or removed.
struct InFlight {
    std::mutex mutex;
    std::set<std::string> temporaries;
    std::set<pid_t> children;
};

InFlight& inFlight() {
    static InFlight* state = new InFlight;  // never destroyed: the watcher may outlive main()
    return *state;
}

sigset_t interruptSignals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    return set;
}

[[noreturn]] void cleanUpAndExit(int signal) {
    InFlight& state = inFlight();
    std::lock_guard lock(state.mutex);  // held until exit: nothing new starts or gets renamed
    for (pid_t child : state.children) ::kill(child, SIGKILL);
    for (pid_t child : state.children) ::waitpid(child, nullptr, 0);  // gone before its files are
    for (const std::string& temp : state.temporaries) ::unlink(temp.c_str());
    const char* name = sigabbrev_np(signal);
    std::fprintf(stderr, "pbrender: interrupted by SIG%s; removed %zu unfinished output file(s)\n",
                 name ? name : "?", state.temporaries.size());
    std::fflush(stderr);
    ::_exit(128 + signal);
}

}  // namespace

void installInterruptHandling() {
    ::signal(SIGXFSZ, SIG_IGN);
    const sigset_t set = interruptSignals();
    ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
        int signal = 0;
        while (::sigwait(&set, &signal) != 0) {
        }
        cleanUpAndExit(signal);
    }).detach();
}

InterruptibleTemporary::InterruptibleTemporary(fs::path temp) : temp_(std::move(temp)) {
    std::lock_guard lock(inFlight().mutex);
    inFlight().temporaries.insert(temp_.string());
}

InterruptibleTemporary::~InterruptibleTemporary() {
    std::lock_guard lock(inFlight().mutex);
    inFlight().temporaries.erase(temp_.string());
}

void InterruptibleTemporary::renameTo(const fs::path& target) {
    std::lock_guard lock(inFlight().mutex);
    fs::rename(temp_, target);
    inFlight().temporaries.erase(temp_.string());
}

InterruptibleChild::InterruptibleChild(const std::function<pid_t()>& spawn) {
    std::lock_guard lock(inFlight().mutex);
    pid_ = spawn();
    if (pid_ > 0) inFlight().children.insert(pid_);
}

InterruptibleChild::~InterruptibleChild() {
    std::lock_guard lock(inFlight().mutex);
    inFlight().children.erase(pid_);
}

void resetSignalsForChild(posix_spawnattr_t& attr) {
    sigset_t none;
    sigemptyset(&none);
    sigset_t defaults = interruptSignals();
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGXFSZ);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
}

}  // namespace pbr
