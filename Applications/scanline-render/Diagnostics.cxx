#include "Diagnostics.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <iostream>
#include <mutex>

#include <unistd.h>

namespace
{
// "ERROR: In /path/file.cxx, line 12\nvtkClass (0x1234): text\n\n"
//   -> "vtkClass: text"
std::string Condense(const std::string& raw)
{
  std::string text = raw;
  if (text.rfind("ERROR", 0) == 0 || text.rfind("Warning", 0) == 0 ||
      text.rfind("Generic Warning", 0) == 0)
  {
    const auto nl = text.find('\n');
    if (nl != std::string::npos)
    {
      text = text.substr(nl + 1);
    }
  }
  const auto open = text.find(" (0x");
  const auto close = text.find("): ");
  if (open != std::string::npos && close != std::string::npos && open < close)
  {
    text = text.substr(0, open) + ": " + text.substr(close + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  // Indent continuation lines of multi-line messages.
  for (std::string::size_type pos = text.find('\n'); pos != std::string::npos;
       pos = text.find('\n', pos + 1))
  {
    text.insert(pos + 1, "    ");
  }
  return text;
}

class ScanlineOutputWindow : public vtkOutputWindow
{
public:
  static ScanlineOutputWindow* New();
  vtkTypeMacro(ScanlineOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { this->Print(text); }
  void DisplayErrorText(const char* text) override
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      const std::string message = Condense(text ? text : "");
      // Readers often repeat the same error once per pass: keep one copy.
      if (std::find(this->Errors.begin(), this->Errors.end(), message) == this->Errors.end())
      {
        this->Errors.push_back(message);
      }
    }
    if (this->Echo)
    {
      this->Print(text);
    }
  }
  void DisplayWarningText(const char* text) override { this->Warning(text); }
  void DisplayGenericWarningText(const char* text) override { this->Warning(text); }
  void DisplayDebugText(const char* text) override { this->Print(text); }

  // For the crash guard only: no locking (called from a signal handler).
  const std::vector<std::string>& Peek() const { return this->Errors; }

  void Warning(const char* text)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Warnings.push_back(Condense(text ? text : ""));
    }
    if (this->Echo)
    {
      this->Print(text);
    }
  }

  std::vector<std::string> TakeWarnings()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    std::vector<std::string> out;
    out.swap(this->Warnings);
    return out;
  }

  std::vector<std::string> Take()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    std::vector<std::string> out;
    out.swap(this->Errors);
    return out;
  }

  bool Echo = true;

protected:
  ScanlineOutputWindow() = default;
  ~ScanlineOutputWindow() override = default;

private:
  void Print(const char* text)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    std::cerr << (text ? text : "");
    std::cerr.flush();
  }

  std::mutex Mutex;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};
vtkStandardNewMacro(ScanlineOutputWindow);

ScanlineOutputWindow* Window()
{
  return ScanlineOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance());
}

// Crash guard state: the message prefix and the exit status.
std::string GuardWhat;
ScanlineOutputWindow* GuardWindow = nullptr;
const int GuardSignals[] = { SIGABRT, SIGSEGV, SIGBUS, SIGFPE };

void WriteRaw(const char* text)
{
  ssize_t ignored = ::write(2, text, std::strlen(text));
  (void)ignored;
}

extern "C" void CrashGuardHandler(int sig)
{
  // Not strictly async-signal-safe (it reads strings that nothing is
  // modifying at this point); the process ends right after.
  WriteRaw("scanline-render: error: ");
  WriteRaw(GuardWhat.c_str());
  WriteRaw(sig == SIGABRT ? ": VTK aborted" : ": VTK crashed");
  WriteRaw(" (the file is corrupt or the reader settings do not match it)");
  if (GuardWindow)
  {
    for (const std::string& e : GuardWindow->Peek())
    {
      WriteRaw("\n  ");
      WriteRaw(e.c_str());
    }
  }
  WriteRaw("\n");
  ::_exit(2);
}
}

namespace scanline
{
void InstallOutputWindow()
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  ScanlineOutputWindow* window = ScanlineOutputWindow::New();
  vtkOutputWindow::SetInstance(window);
  window->Delete();
}

std::vector<std::string> TakeVtkErrors()
{
  ScanlineOutputWindow* window = Window();
  return window ? window->Take() : std::vector<std::string>();
}

std::vector<std::string> TakeVtkWarnings()
{
  ScanlineOutputWindow* window = Window();
  return window ? window->TakeWarnings() : std::vector<std::string>();
}

void SetEchoVtkMessages(bool echo)
{
  if (ScanlineOutputWindow* window = Window())
  {
    window->Echo = echo;
  }
}

#if defined(__SANITIZE_ADDRESS__)
#define SCANLINE_CRASH_GUARD 0 // leave SIGSEGV/SIGABRT to AddressSanitizer's reports
#else
#define SCANLINE_CRASH_GUARD 1
#endif

void BeginCrashGuard(const std::string& what)
{
  if (!SCANLINE_CRASH_GUARD)
  {
    return;
  }
  GuardWhat = what;
  GuardWindow = Window();
  for (int sig : GuardSignals)
  {
    std::signal(sig, CrashGuardHandler);
  }
}

void EndCrashGuard()
{
  if (!SCANLINE_CRASH_GUARD)
  {
    return;
  }
  for (int sig : GuardSignals)
  {
    std::signal(sig, SIG_DFL);
  }
}
}
