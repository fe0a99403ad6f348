#include "tests/ingest/stopped_ingest.h"

#include "ingest/pipeline/ingest_run.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <exception>

namespace fsg::test {

pid_t start_ingest_stopped_after(const std::string& db, const std::string& seq, std::size_t batch,
                                 FrameIndex stop_after, int timeout_seconds) {
  int fds[2];
  if (pipe(fds) != 0) {
    ADD_FAILURE() << "pipe() failed";
    return -1;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    ADD_FAILURE() << "fork() failed";
    close(fds[0]);
    close(fds[1]);
    return -1;
  }
  if (pid == 0) {
    close(fds[0]);
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    int code = 4;  // finished without reaching the frame
    try {
      OpenOptions open;  // as cli/cmd_ingest.cpp opens it
      open.mode = OpenOptions::Mode::Create;
      open.verify = true;
      Store store = Store::open(db, open);
      IngestRunOptions o;
      o.sequence = seq;
      o.batch_frames = batch;
      // The progress callback runs on the ingest thread after each frame is
      // fed (and its batch committed, when the frame completed one).
      run_ingest(
          store, o,
          [&](const IngestProgress& p) {
            if (p.frames_done != static_cast<std::size_t>(stop_after) + 1) return;
            const char m = 'M';
            (void)!write(fds[1], &m, 1);
            for (;;) pause();  // killed here
          },
          [](const std::string&) {});
    } catch (const std::exception& e) {
      const std::string why = std::string("E") + e.what();  // for the parent's failure message
      (void)!write(fds[1], why.data(), why.size());
      code = 3;
    } catch (...) {
      code = 3;
    }
    _exit(code);
  }
  close(fds[1]);
  pollfd ready{fds[0], POLLIN, 0};
  char c = 0;
  const bool stopped = ::poll(&ready, 1, timeout_seconds * 1000) > 0 && read(fds[0], &c, 1) == 1 && c == 'M';
  std::string error;  // what the child failed with, if it did (it has ended: the pipe is at its end)
  if (c == 'E') {
    char buf[512];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) error.append(buf, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  if (stopped) return pid;
  ::kill(pid, SIGKILL);
  const int status = wait_for_child(pid, 60, "the ingest");
  ADD_FAILURE() << "the ingest did not stop after frame " << stop_after << " within " << timeout_seconds << " s ("
                << (status >= 0 && WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) +
                                                           " (3: it failed, 4: it finished)"
                                                     : std::string("killed"))
                << ")" << (error.empty() ? "" : ": " + error);
  return -1;
}

}  // namespace fsg::test
