// The atlas's sandbox: every (regime, integrator) runs in a forked child
// process so that a crash or a hang in an integrator or a mapper becomes a
// recorded outcome ("crash SIGSEGV 2/12", "timeout") instead of the end of the
// sweep. Owns the child runner (fork, pipe, alarm, default signal
// dispositions, output to /dev/null and VTK's messages into a string window),
// the records the child writes, and their collection into an Outcome,
// including the restart after the ray a child died on.
#include "PiecewiseAtlasSandbox.h"

#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSMPTools.h"
#include "vtkStringOutputWindow.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace PiecewiseAtlas
{
std::string SignalName(int s)
{
  switch (s)
  {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGABRT:
      return "SIGABRT";
    case SIGILL:
      return "SIGILL";
    case SIGALRM:
      return "timeout";
    default:
      return "signal " + std::to_string(s);
  }
}

Record MakeRecord(int kind, int index, const float* rgba, const MessageCounter* e,
  const MessageCounter* w, vtkStringOutputWindow* stray, const MessageCounter* fe)
{
  Record r;
  std::memset(&r, 0, sizeof(r));
  r.Kind = kind;
  r.Index = index;
  if (rgba)
  {
    std::copy(rgba, rgba + 4, r.Rgba);
  }
  r.Errors = e ? e->Count : 0;
  r.Warnings = w ? w->Count : 0;
  r.FilterErrors = fe ? fe->Count : 0;
  std::string message = e && !e->First.empty() ? e->First : (w ? w->First : std::string());
  if (stray)
  {
    const std::string s = stray->GetOutput();
    r.Stray = s.empty() ? 0 : 1;
    if (message.empty())
    {
      message = s;
    }
  }
  if (message.empty() && fe)
  {
    message = fe->First;
  }
  // Keep the message itself ("vtkClass (0x...): text"), one line.
  const size_t colon = message.find("): ");
  if (colon != std::string::npos)
  {
    message = message.substr(colon + 3);
  }
  const size_t nl = message.find('\n');
  if (nl != std::string::npos)
  {
    message = message.substr(0, nl);
  }
  std::strncpy(r.Message, message.c_str(), sizeof(r.Message) - 1);
  return r;
}

namespace
{
/// The child's side of RunInChild: runs `body` and writes its records to
/// `out`, then RECORD_DONE; never returns.
[[noreturn]] void ChildMain(const Body& body, int out, int timeoutSeconds)
{
  // Default signal dispositions: the test driver's stack-trace handlers
  // would turn a segfault into an abort and print to the test's output.
  for (int s : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM })
  {
    signal(s, SIG_DFL);
  }
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0)
  {
    dup2(null, 1);
    dup2(null, 2);
  }
  alarm(static_cast<unsigned>(timeoutSeconds));
  // The parent's thread pool does not exist in the child.
  vtkSMPTools::SetBackend("Sequential");
  vtkNew<vtkStringOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  body(
    [out](const Record& r) {
      const char* p = reinterpret_cast<const char*>(&r);
      size_t left = sizeof(r);
      while (left > 0)
      {
        const ssize_t w = write(out, p, left);
        if (w <= 0)
        {
          _exit(3);
        }
        p += w;
        left -= static_cast<size_t>(w);
      }
    },
    vtkStringOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance()));
  Record done;
  std::memset(&done, 0, sizeof(done));
  done.Kind = RECORD_DONE;
  const ssize_t ignored = write(out, &done, sizeof(done));
  (void)ignored;
  _exit(0);
}

/// Runs `body` in a forked child that reports through its Emit; returns 0
/// when the child finished, its signal when it died (SIGALRM: timeout;
/// SIGABRT also for a non-zero exit), -2 when pipe or fork failed.
int RunInChild(const Body& body, std::vector<Record>& records, int timeoutSeconds)
{
  int fd[2];
  if (pipe(fd) != 0)
  {
    return -2;
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0)
  {
    close(fd[0]);
    close(fd[1]);
    return -2;
  }
  if (pid == 0)
  {
    close(fd[0]);
    ChildMain(body, fd[1], timeoutSeconds);
  }
  close(fd[1]);
  std::vector<char> buffer;
  char chunk[8192];
  for (;;)
  {
    const ssize_t n = read(fd[0], chunk, sizeof(chunk));
    if (n > 0)
    {
      buffer.insert(buffer.end(), chunk, chunk + n);
      continue;
    }
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    break;
  }
  close(fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  for (size_t off = 0; off + sizeof(Record) <= buffer.size(); off += sizeof(Record))
  {
    Record r;
    std::memcpy(&r, buffer.data() + off, sizeof(r));
    records.push_back(r);
  }
  if (WIFSIGNALED(status))
  {
    return WTERMSIG(status);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
  {
    return SIGABRT;
  }
  return 0;
}

/// Collects records into an outcome (the counts are cumulative in the
/// child, so the largest wins); returns the index after the last ray seen.
size_t Collect(const std::vector<Record>& records, Outcome& o, bool& initialized)
{
  size_t next = 0;
  for (const Record& r : records)
  {
    if (r.Kind == RECORD_INITIALIZED)
    {
      initialized = true;
      o.Valid = r.Valid != 0;
    }
    if (r.Kind == RECORD_INITIALIZED || r.Kind == RECORD_RAY)
    {
      o.Errors = std::max(o.Errors, r.Errors);
      o.Warnings = std::max(o.Warnings, r.Warnings);
      o.Stray = std::max(o.Stray, r.Stray);
      o.FilterErrors = std::max(o.FilterErrors, r.FilterErrors);
      if (o.FirstMessage.empty() && r.Message[0])
      {
        o.FirstMessage = r.Message;
      }
    }
    if (r.Kind == RECORD_TWIN && r.Index >= 0)
    {
      o.TwinColors.resize(std::max(o.TwinColors.size(), static_cast<size_t>(r.Index) + 1));
      o.TwinColors[r.Index] = { r.Rgba[0], r.Rgba[1], r.Rgba[2], r.Rgba[3] };
    }
    if (r.Kind == RECORD_RAY && r.Index >= 0 && static_cast<size_t>(r.Index) < o.Colors.size())
    {
      o.Colors[r.Index] = { r.Rgba[0], r.Rgba[1], r.Rgba[2], r.Rgba[3] };
      o.Status[r.Index] = 0;
      next = static_cast<size_t>(r.Index) + 1;
    }
  }
  return next;
}
} // namespace

Outcome RunRestarting(size_t n, const RestartableBody& body, int timeoutSeconds)
{
  Outcome o;
  o.Colors.assign(n, { 0, 0, 0, 0 });
  o.Status.assign(n, -1);
  size_t first = 0;
  int restarts = 0;
  while (first < n || (n == 0 && restarts == 0))
  {
    std::vector<Record> records;
    const int sig = RunInChild(
      [&](const Emit& emit, vtkStringOutputWindow* stray) { body(first, emit, stray); }, records,
      timeoutSeconds);
    bool initialized = false;
    const size_t next = std::max(first, Collect(records, o, initialized));
    ++restarts;
    if (sig == 0)
    {
      break;
    }
    o.CrashSignal = o.CrashSignal ? o.CrashSignal : sig;
    if (!initialized)
    {
      o.CrashInInitialize = true;
      for (size_t i = first; i < n; ++i)
      {
        o.Status[i] = sig;
        ++o.CrashCount;
      }
      break;
    }
    if (next < n)
    {
      o.Status[next] = sig;
      ++o.CrashCount;
    }
    first = next + 1;
    if (restarts > 64)
    {
      break;
    }
  }
  return o;
}

Outcome RunPixels(int n, const Body& body, int timeoutSeconds)
{
  Outcome o;
  o.Colors.assign(n, { 0, 0, 0, 0 });
  o.Status.assign(n, -1);
  std::vector<Record> records;
  const int sig = RunInChild(body, records, timeoutSeconds);
  bool initialized = false;
  Collect(records, o, initialized);
  if (sig)
  {
    o.CrashSignal = sig;
    o.CrashCount = n;
    for (int p = 0; p < n; ++p)
    {
      o.Status[p] = o.Status[p] != 0 ? sig : 0;
    }
  }
  return o;
}
} // namespace PiecewiseAtlas
