// `fsg view DB [--scene S] [--port 8765] [--host 127.0.0.1] [--poll-ms MS]`: the 3D web viewer (web/README.md).
#include "cli/command.h"
#include "web/server.h"

#include <pthread.h>

#include <csignal>
#include <iostream>
#include <thread>

namespace fsg::cli {

Command view_command() {
  CommandSpec spec{"view",
                   "DB [--scene S] [--port 8765] [--host 127.0.0.1] [--poll-ms MS]",
                   "Serve a 3D viewer of DB on a local web page and print its URL: points, boxes and\n"
                   "edges with their posteriors, live FSGQL queries, node details; it follows an ingest\n"
                   "writing DB. Read-only; the page works offline. Stop with Ctrl-C.",
                   {{"scene", "S", "scene (name or id) the page opens first"},
                    {"port", "P", "TCP port (default 8765; 0 picks a free one)"},
                    {"host", "H", "address to listen on (default 127.0.0.1: this machine only)"},
                    {"poll-ms", "MS", "how often the page checks for new commits (default 1000)"}},
                   1,
                   1};
  return {spec, [](const Args& a) {
            web::ViewerOptions o;
            o.db_path = a.positional(0);
            o.scene = a.value("scene");
            o.host = a.value_or("host", "127.0.0.1");
            const long long port = a.int_or("port", 8765);
            if (port < 0 || port > 65535) throw UsageError("fsg view: --port must be from 0 to 65535");
            o.port = static_cast<int>(port);
            const long long poll = a.int_or("poll-ms", 1000);
            if (poll < 50 || poll > 600000) throw UsageError("fsg view: --poll-ms must be from 50 to 600000");
            o.poll_ms = static_cast<int>(poll);

            // Ctrl-C / kill stop the server from a thread of its own (sigwait), so
            // the process exits 0; every server thread inherits the blocked set.
            sigset_t stop_signals;
            sigemptyset(&stop_signals);
            sigaddset(&stop_signals, SIGINT);
            sigaddset(&stop_signals, SIGTERM);
            pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
            std::signal(SIGPIPE, SIG_IGN);  // a browser that hangs up must not end the server

            if (!web::is_loopback_host(o.host))
              std::cerr << "fsg view: warning: --host " << o.host << " is not loopback: anyone who can reach it"
                        << " can read '" << o.db_path << "' (no authentication)\n";
            web::ViewerServer server(o);
            server.bind();
            std::cout << "fsg view: serving " << o.db_path << " read-only at " << server.url() << std::endl;
            std::thread waiter([&server, stop_signals] {
              int sig = 0;
              sigwait(&stop_signals, &sig);
              server.stop();
            });
            server.run();
            pthread_kill(waiter.native_handle(), SIGTERM);  // wakes the waiter if run() ended otherwise
            waiter.join();
            return kExitOk;
          }};
}

}  // namespace fsg::cli
