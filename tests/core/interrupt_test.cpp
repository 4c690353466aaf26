// SIGINT/SIGTERM/SIGHUP end the process with 128 + signal and leave no temporary file. Each test
// forks a child that installs the handling and stops in the middle of a write.
#include "core/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace fs = std::filesystem;

namespace {

fs::path freshInterruptDir(const std::string& name) {
    fs::path dir =
        fs::temp_directory_path() / ("pbr_interrupt_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Forks a child that writes `target` atomically and, with half the bytes on disk, tells the parent
// and waits to be signalled. Returns the child's wait status after `signal` was sent.
int interruptMidWrite(const fs::path& target, int signal) {
    int ready[2];
    EXPECT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    if (child == 0) {
        pbr::installInterruptHandling();
        pbr::writeAtomically(target, [&](const fs::path& temp) {
            std::ofstream(temp) << "half of the bytes";
            const char byte = 1;
            (void)!::write(ready[1], &byte, 1);
            ::pause();  // the signal arrives here; the watcher thread exits the process
        });
        ::_exit(0);  // not reached when interrupted
    }
    char byte = 0;
    EXPECT_EQ(::read(ready[0], &byte, 1), 1);
    ::kill(child, signal);
    int status = 0;
    ::waitpid(child, &status, 0);
    ::close(ready[0]);
    ::close(ready[1]);
    return status;
}

void expectInterruptedCleanly(int signal, int exitCode) {
    const fs::path dir = freshInterruptDir(std::to_string(signal));
    const int status = interruptMidWrite(dir / "frame.png", signal);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), exitCode);
    EXPECT_TRUE(fs::is_empty(dir)) << "the temporary file was left behind";
}

TEST(Interrupt, SigtermMidWriteExits143AndLeavesNoTemporaryFile) {
    expectInterruptedCleanly(SIGTERM, 143);
}
TEST(Interrupt, SigintMidWriteExits130AndLeavesNoTemporaryFile) {
    expectInterruptedCleanly(SIGINT, 130);
}
TEST(Interrupt, SighupMidWriteExits129AndLeavesNoTemporaryFile) {
    expectInterruptedCleanly(SIGHUP, 129);
}

// An output renamed into place before the interruption stays.
TEST(Interrupt, FinishedOutputsStay) {
    const fs::path dir = freshInterruptDir("finished");
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    if (child == 0) {
        pbr::installInterruptHandling();
        pbr::writeAtomically(dir / "frame_0001.png",
                             [](const fs::path& temp) { std::ofstream(temp) << "done"; });
        pbr::writeAtomically(dir / "frame_0002.png", [&](const fs::path& temp) {
            std::ofstream(temp) << "half";
            const char byte = 1;
            (void)!::write(ready[1], &byte, 1);
            ::pause();
        });
        ::_exit(0);
    }
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::kill(child, SIGTERM);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 143);
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir)) left.push_back(entry.path().filename());
    EXPECT_EQ(left, std::vector<std::string>{"frame_0001.png"});
}

// A file-size limit (ulimit -f) is a write error that removes the temporary file, not a kill by
// SIGXFSZ that leaves it behind.
TEST(Interrupt, AFileSizeLimitIsAWriteErrorNotAKill) {
    const fs::path dir = freshInterruptDir("xfsz");
    const pid_t child = ::fork();
    if (child == 0) {
        pbr::installInterruptHandling();
        const rlimit limit{4096, RLIM_INFINITY};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        try {
            pbr::writeAtomically(dir / "big.exr", [](const fs::path& temp) {
                std::ofstream out(temp, std::ios::binary);
                const std::string block(65536, 'x');
                out << block << std::flush;
                if (!out) throw pbr::InputError(temp.string(), "write failed");
            });
        } catch (const pbr::InputError&) {
            ::_exit(2);
        }
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
