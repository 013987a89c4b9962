#include "support/app_process.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace rs::test {

AppProcess::AppProcess(const std::vector<std::string>& args, const std::vector<std::string>& env) {
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
        dup2(pipe_fds[1], STDOUT_FILENO);
        close(pipe_fds[0]);
        close(pipe_fds[1]);
        for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
        std::vector<char*> argv{const_cast<char*>(RIGSTUDIO_BINARY)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(RIGSTUDIO_BINARY, argv.data());
        _exit(127);
    }
    close(pipe_fds[1]);
    fd_ = pipe_fds[0];
}

AppProcess::~AppProcess() {
    if (pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
}

std::optional<std::string> AppProcess::next_line(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
        const size_t nl = buffer_.find('\n');
        if (nl != std::string::npos) {
            std::string line = buffer_.substr(0, nl);
            buffer_.erase(0, nl + 1);
            lines_.push_back(line);
            return line;
        }
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0 || fd_ < 0) return std::nullopt;
        pollfd p{fd_, POLLIN, 0};
        if (poll(&p, 1, int(left)) <= 0) return std::nullopt;
        char chunk[4096];
        const ssize_t n = read(fd_, chunk, sizeof chunk);
        if (n <= 0) return std::nullopt;  // the app closed its stdout (exited)
        buffer_.append(chunk, size_t(n));
    }
}

std::optional<std::string> AppProcess::wait_for(const std::string& prefix, double timeout_s) {
    // One deadline for the whole wait: the app prints a line every frame, so a per-line
    // timeout would never expire.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
        const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0.0) return std::nullopt;
        const auto line = next_line(left);
        if (!line) return std::nullopt;
        if (line->rfind(prefix, 0) == 0) return line;
    }
}

std::optional<std::string> AppProcess::seen_or_wait(const std::string& prefix, double timeout_s) {
    for (const std::string& line : lines_)
        if (line.rfind(prefix, 0) == 0) return line;
    return wait_for(prefix, timeout_s);
}

std::optional<std::string> AppProcess::nth_line(const std::string& prefix, size_t n, double timeout_s) {
    size_t seen = 0;
    for (const std::string& line : lines_)
        if (line.rfind(prefix, 0) == 0 && ++seen == n) return line;
    for (; seen < n; ++seen)
        if (!wait_for(prefix, timeout_s)) return std::nullopt;
    return lines_.back();
}

bool AppProcess::wait_frames(int frames, double timeout_s) {
    // Lines already in the pipe were printed before the input was sent: skip them. Of the
    // frames after that, the first may have started before the input; the second did not.
    while (next_line(0.0)) {}
    for (int i = 0; i < frames; ++i)
        if (!wait_for("frame ", timeout_s)) return false;
    return true;
}

int AppProcess::wait_exit(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {
            pid_ = -1;
            return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        }
        next_line(0.05);  // keep draining stdout so the app never blocks on a full pipe
    }
    return -1;
}

std::string xdotool(const std::string& args) {
    const std::string cmd = "xdotool " + args + " 2>&1";
    FILE* f = popen(cmd.c_str(), "r");
    if (!f) return "";
    std::string out;
    char buf[256];
    while (fgets(buf, sizeof buf, f)) out += buf;
    pclose(f);
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out;
}

}  // namespace rs::test
