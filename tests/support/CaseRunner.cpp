#include "CaseRunner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace fvp::test {

namespace fs = std::filesystem;

TempCase::TempCase(const std::string& name) {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("openfvp-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    fs::create_directories(dir_);
}

TempCase::~TempCase() {
    if (!std::getenv("OPENFVP_KEEP_TEST_CASES")) {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
}

void TempCase::write(const std::string& relative, const std::string& text) const {
    const fs::path p = dir_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream out(p);
    out << text;
}

std::string TempCase::read(const std::string& relative) const {
    return fileBytes(dir_ / relative);
}

void TempCase::copyFrom(const fs::path& source) const {
    fs::copy(source, dir_, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

std::string fileBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string application(const std::string& name) {
    return std::string(OPENFVP_BIN_DIR) + "/" + name;
}

int startProcess(const std::string& program, const std::vector<std::string>& args,
                 const fs::path& workDir, const fs::path& logFile) {
    std::vector<std::string> argvStore{program};
    argvStore.insert(argvStore.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argvStore)
        argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_addchdir_np(&actions, workDir.c_str());
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        throw std::runtime_error("cannot start " + program);
    return pid;
}

int waitProcess(int pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status))
        return WEXITSTATUS(status);
    if (WIFSIGNALED(status))
        return 128 + WTERMSIG(status);
    return -1;
}

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const fs::path& workDir, double timeoutSeconds) {
    const fs::path log =
        fs::temp_directory_path() / ("openfvp-proc-" + std::to_string(::getpid()) + "-" +
                                     std::to_string(std::random_device{}()) + ".log");
    const int pid = startProcess(program, args, workDir, log);
    const auto start = std::chrono::steady_clock::now();
    int status = 0;
    ProcessResult r;
    while (true) {
        const pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid)
            break;
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            timeoutSeconds) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.output = fileBytes(log);
    std::error_code ec;
    fs::remove(log, ec);
    return r;
}

} // namespace fvp::test
