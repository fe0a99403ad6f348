#include "cli/graphviz.h"

#include "cli/common.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <vector>

extern char** environ;

namespace fsg::cli {

void render_with_graphviz(const std::string& dot_text, const std::string& format, const std::string& out_path) {
  std::vector<std::string> args{"dot", "-T" + format};
  if (out_path != "-") args.insert(args.end(), {"-o", out_path});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int in[2];
  if (pipe(in) != 0) throw CommandError(std::string("cannot start Graphviz: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, in[1]);
  std::cout.flush();  // dot writes to the same standard output after what is already there
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "dot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  if (rc != 0) {
    close(in[1]);
    if (rc == ENOENT)
      throw CommandError("--format " + format +
                         " needs Graphviz's `dot` on PATH (Debian: apt install graphviz); --format dot writes the "
                         "DOT text without it");
    throw CommandError("cannot run Graphviz's dot: " + std::string(std::strerror(rc)));
  }
  // dot may stop reading early (a bad output path): a write error, not SIGPIPE.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);
  std::size_t done = 0;
  while (done < dot_text.size()) {
    const ssize_t n = write(in[1], dot_text.data() + done, dot_text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  close(in[1]);
  sigaction(SIGPIPE, &old, nullptr);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw CommandError("Graphviz's dot failed rendering " + format + " (its message is above)");
  if (done < dot_text.size()) throw CommandError("Graphviz's dot stopped reading its input");
}

}  // namespace fsg::cli
