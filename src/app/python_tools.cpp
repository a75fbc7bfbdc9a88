#include "app/python_tools.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace ibdem::app {

namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

std::string self_path() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("ibdem") : p.string();
}

}  // namespace

std::string python_package_dir() { return env_or("IBDEM_PYTHON_PATH", IBDEM_PYTHON_DIR); }

int run_python_module(const std::vector<std::string>& args, bool quiet) {
  const std::string python = env_or("IBDEM_PYTHON", "/usr/bin/python3");
  std::string path = python_package_dir();
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
  const std::string exe = self_path();
  std::vector<std::string> argv_s = {python, "-m", "ibdem"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    // The child: only async-signal-safe calls and exec.
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("IBDEM_EXE", exe.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    if (quiet) {
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) {
        dup2(null, 1);
        dup2(null, 2);
      }
    }
    execv(python.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace ibdem::app
