#include "process_pool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>

extern char** environ;

namespace rotorwake::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> ChildEnvironment(const std::vector<std::string>& drop_prefixes) {
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string_view entry(*e);
    bool drop = false;
    for (const std::string& prefix : drop_prefixes) {
      if (entry.substr(0, prefix.size()) == prefix) drop = true;
    }
    if (!drop) env.emplace_back(entry);
  }
  return env;
}

std::vector<char*> CStrings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  out.reserve(strings.size() + 1);
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Starts `command` with stdout and stderr appended to `log_path`; returns the pid or -1.
pid_t Spawn(const ProcessCommand& command, const std::filesystem::path& log_path,
            std::vector<std::string> env, std::string* error) {
  if (command.argv.empty()) {
    *error = "empty command";
    return -1;
  }
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) {
    *error = "cannot open log " + log_path.string() + ": " + std::strerror(errno);
    return -1;
  }
  const std::string header = "$ " + QuoteCommand(command.argv) + "\n";
  [[maybe_unused]] const ssize_t written = ::write(log, header.data(), header.size());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> argv_strings = command.argv;
  std::vector<char*> argv = CStrings(argv_strings);
  std::vector<char*> envp = CStrings(env);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(log);
  if (rc != 0) {
    *error = "cannot start " + command.argv[0] + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

int ExitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

std::string QuoteCommand(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& a : argv) {
    if (!out.empty()) out += ' ';
    const bool plain = !a.empty() && a.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_./=:,+@%") == std::string::npos;
    if (plain) {
      out += a;
      continue;
    }
    out += '\'';
    for (char ch : a) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    out += '\'';
  }
  return out;
}

std::filesystem::path SelfExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("rotorwake") : self;
}

std::vector<ProcessJobResult> RunProcessJobs(const std::vector<ProcessJob>& jobs,
                                             const ProcessPoolOptions& options) {
  struct Running {
    std::size_t job = 0;
    std::size_t command = 0;
    Clock::time_point start;
  };
  std::vector<ProcessJobResult> results(jobs.size());
  const std::vector<std::string> env = ChildEnvironment(options.drop_env_prefixes);
  const int max_parallel = std::max(1, options.max_parallel);
  std::map<pid_t, Running> running;
  std::size_t next_job = 0;

  // Starts command `command` of `job`, or finishes the job when there is none left or it fails.
  auto start = [&](std::size_t job, std::size_t command, Clock::time_point job_start) {
    while (command < jobs[job].commands.size()) {
      std::string error;
      const pid_t pid = Spawn(jobs[job].commands[command], jobs[job].log_path, env, &error);
      if (pid > 0) {
        running[pid] = {job, command, job_start};
        return;
      }
      results[job].exit_code = 1;
      results[job].failed_command = command;
      results[job].error = error;
      break;
    }
    results[job].wall_s = std::chrono::duration<double>(Clock::now() - job_start).count();
    if (options.on_finish) options.on_finish(job, results[job]);
  };

  while (next_job < jobs.size() || !running.empty()) {
    while (next_job < jobs.size() && static_cast<int>(running.size()) < max_parallel) {
      const std::size_t job = next_job++;
      if (options.on_start) options.on_start(job);
      start(job, 0, Clock::now());
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;  // no children left: cannot happen while `running` is non-empty
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // a child that is not ours
    const Running r = it->second;
    running.erase(it);
    const int code = ExitCodeOf(status);
    if (code != 0) {
      results[r.job].exit_code = code;
      results[r.job].failed_command = r.command;
      results[r.job].wall_s = std::chrono::duration<double>(Clock::now() - r.start).count();
      if (options.on_finish) options.on_finish(r.job, results[r.job]);
      continue;
    }
    start(r.job, r.command + 1, r.start);
  }
  return results;
}

}  // namespace rotorwake::cli
