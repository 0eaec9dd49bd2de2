// The parallel runs of `runStatistics` with more than one job: threads when the leader's solver is
// vleader's SQP or SLSQP, worker processes when it is Ipopt (MUMPS, Ipopt's linear solver, keeps
// global state, so a process runs one Ipopt solve at a time). Processes: POSIX fork + one socket
// pair per worker; a worker asks for the next task by answering the last one, so slow runs do not
// hold up the others. Threads take the next task index from a shared counter.

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <atomic>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>
#include <functional>
#include <stdexcept>
#include <system_error>
#include <string>
#include <vector>

#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/statistics.hpp"

namespace vleader::detail {

namespace {

constexpr std::uint64_t kStop = ~std::uint64_t{0};

bool sendAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool readAll(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

[[noreturn]] void workerMain(int fd, const std::function<std::string(std::size_t, LeaderPlanner&)>& solve) {
  int code = 0;
  try {
    LeaderPlanner planner;
    for (;;) {
      std::uint64_t task = kStop;
      if (!readAll(fd, &task, sizeof task) || task == kStop) break;
      std::string reply;
      try {
        reply = "R " + std::to_string(task) + " " + solve(static_cast<std::size_t>(task), planner) + "\n";
      } catch (const std::exception& e) {
        reply = "E " + std::to_string(task) + " " + e.what() + "\n";
        code = 3;
      }
      if (!sendAll(fd, reply.data(), reply.size()) || code != 0) break;
    }
  } catch (...) {
    code = 4;
  }
  ::_exit(code);  // no atexit handlers or stdio flushes of the parent's state
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
  bool busy = false;
  std::size_t task = 0;
};

void stopAll(std::vector<Worker>& workers, bool kill_them) {
  for (auto& w : workers) {
    if (w.fd >= 0) {
      if (!kill_them) sendAll(w.fd, &kStop, sizeof kStop);
      ::close(w.fd);
      w.fd = -1;
    }
    if (w.pid > 0 && kill_them) ::kill(w.pid, SIGTERM);
  }
  for (auto& w : workers) {
    if (w.pid <= 0) continue;
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    w.pid = -1;
  }
}

using SolveTask = std::function<std::string(std::size_t, LeaderPlanner&)>;
using TaskResult = std::function<void(std::size_t, const std::string&)>;

// The forked workers and the tasks handed to them; any failure stops (kills) every worker and
// throws.
class WorkerPool {
 public:
  WorkerPool(std::size_t tasks, const TaskResult& result) : tasks_(tasks), result_(result) {}

  [[noreturn]] void fail(const std::string& what) {
    stopAll(workers_, true);
    throw std::runtime_error("stats: " + what);
  }

  void start(int count, const SolveTask& solve) {
    for (int i = 0; i < count; ++i) {
      int sv[2];
      if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
        fail(std::string("socketpair failed: ") + std::strerror(errno));
      const pid_t pid = ::fork();
      if (pid < 0) {
        ::close(sv[0]);
        ::close(sv[1]);
        fail(std::string("fork failed: ") + std::strerror(errno));
      }
      if (pid == 0) {
        ::close(sv[0]);
        for (const auto& w : workers_) ::close(w.fd);
        workerMain(sv[1], solve);
      }
      ::close(sv[1]);
      Worker w;
      w.pid = pid;
      w.fd = sv[0];
      workers_.push_back(std::move(w));
    }
    for (auto& w : workers_) assign(w);
  }

  // Polls until every task has its result.
  void run() {
    while (done_ < tasks_) {
      std::vector<pollfd> fds;
      for (const auto& w : workers_) fds.push_back({w.fd, POLLIN, 0});
      if (::poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        fail(std::string("poll failed: ") + std::strerror(errno));
      }
      for (std::size_t i = 0; i < workers_.size(); ++i)
        if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) read(workers_[i]);
    }
  }

  void stop(bool kill_them) { stopAll(workers_, kill_them); }

 private:
  void assign(Worker& w) {
    if (next_ >= tasks_) return;
    const std::uint64_t t = next_;
    if (!sendAll(w.fd, &t, sizeof t)) fail("a worker process stopped before task " + std::to_string(t));
    w.busy = true;
    w.task = next_++;
  }

  // What worker w sent: every complete line is one task's result ("R task text" or "E task why").
  void read(Worker& w) {
    char buf[4096];
    const ssize_t k = ::read(w.fd, buf, sizeof buf);
    if (k < 0 && errno == EINTR) return;
    if (k <= 0) {
      if (!w.busy) return;
      int status = 0;
      ::waitpid(w.pid, &status, 0);
      w.pid = -1;
      const std::string how = WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                                  : "exited with code " + std::to_string(WEXITSTATUS(status));
      fail("a worker process " + how + " while solving task " + std::to_string(w.task));
    }
    w.buffer.append(buf, static_cast<std::size_t>(k));
    for (auto nl = w.buffer.find('\n'); nl != std::string::npos; nl = w.buffer.find('\n')) {
      const std::string line = w.buffer.substr(0, nl);
      w.buffer.erase(0, nl + 1);
      const auto sp = line.find(' ', 2);
      if (line.size() < 2 || sp == std::string::npos) fail("malformed worker reply '" + line + "'");
      const std::size_t task = std::stoull(line.substr(2, sp - 2));
      if (line[0] == 'E') fail("run task " + std::to_string(task) + " failed: " + line.substr(sp + 1));
      w.busy = false;
      ++done_;
      result_(task, line.substr(sp + 1));
      assign(w);
    }
  }

  std::vector<Worker> workers_;
  std::size_t tasks_, next_ = 0, done_ = 0;
  const TaskResult& result_;
};

}  // namespace

void runInWorkers(int count, std::size_t tasks, const SolveTask& solve, const TaskResult& result) {
  WorkerPool pool(tasks, result);
  pool.start(count, solve);
  try {
    pool.run();
  } catch (...) {
    pool.stop(true);
    throw;
  }
  pool.stop(false);
}

void runInThreads(int workers, std::size_t tasks,
                  const std::function<StatsRunResult(std::size_t, LeaderPlanner&)>& solve,
                  const std::function<void(std::size_t, const StatsRunResult&)>& result) {
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::exception_ptr failure;
  const auto work = [&]() {
    LeaderPlanner planner;
    for (std::size_t i = next++; i < tasks; i = next++) {
      try {
        const StatsRunResult r = solve(i, planner);
        const std::lock_guard<std::mutex> g(lock);
        if (!failure) result(i, r);
      } catch (...) {
        const std::lock_guard<std::mutex> g(lock);
        if (!failure) failure = std::current_exception();
        next = tasks;  // the others take no new task
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running share the tasks
    }
  }
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace vleader::detail
