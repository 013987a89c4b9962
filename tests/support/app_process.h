// The real app as a child process, for GUI tests: start it, read its stdout line by line
// (with a timeout that only guards against a hang), send it input with xdotool.
#pragma once
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace rs::test {

class AppProcess {
public:
    // Runs RIGSTUDIO_BINARY with args; `env` entries are "NAME=value".
    AppProcess(const std::vector<std::string>& args, const std::vector<std::string>& env);
    ~AppProcess();  // kills the app if it is still running

    // The next stdout line, or nullopt after `timeout_s` seconds without one (or at exit).
    std::optional<std::string> next_line(double timeout_s = 30.0);
    // Reads lines until one starts with `prefix`; returns it (nullopt on timeout).
    std::optional<std::string> wait_for(const std::string& prefix, double timeout_s = 30.0);
    // The first line read so far that starts with `prefix`, else waits for one.
    std::optional<std::string> seen_or_wait(const std::string& prefix, double timeout_s = 30.0);
    // The n-th line (from 1, counting those read already) that starts with `prefix`, waiting
    // for it when fewer have come (nullopt on timeout).
    std::optional<std::string> nth_line(const std::string& prefix, size_t n, double timeout_s = 30.0);
    // Waits until the app has drawn `frames` more frames (it prints "frame N" with test hooks):
    // every input sent before the call has then been handled.
    bool wait_frames(int frames = 2, double timeout_s = 30.0);
    int wait_exit(double timeout_s = 30.0);  // exit status, -1 on timeout
    bool running() const { return pid_ > 0; }  // not yet reaped by wait_exit
    pid_t pid() const { return pid_; }
    const std::vector<std::string>& lines() const { return lines_; }

private:
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string buffer_;
    std::vector<std::string> lines_;
};

// Runs xdotool with the given arguments; returns its stdout (trimmed).
std::string xdotool(const std::string& args);

}  // namespace rs::test
