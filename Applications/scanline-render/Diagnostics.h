// VTK's error and warning messages in scanline-render: warnings go to
// stderr as they come; errors are collected so the caller can turn them
// into one clear message (and exit status) of its own.
#ifndef scanline_render_Diagnostics_h
#define scanline_render_Diagnostics_h

#include <string>
#include <vector>

namespace scanline
{
/// Installs the output window (all VTK text to stderr, never stdout) and
/// silences vtkLogger's duplicate copy on stderr.
void InstallOutputWindow();

/// The VTK errors reported since the last call, each condensed to
/// "vtkClass: message". Clears the list.
std::vector<std::string> TakeVtkErrors();

/// Likewise for warnings.
std::vector<std::string> TakeVtkWarnings();

/// While a reader runs: Debian's ParaView VTK is built without NDEBUG, so
/// vtkDataArray aborts on a failed allocation (e.g. a corrupt header asking
/// for 10^18 values). Between Begin and End, SIGABRT/SIGSEGV/SIGBUS/SIGFPE
/// print "scanline-render: error: <what>: ..." with the VTK errors seen so
/// far and exit with status 2 instead of crashing.
void BeginCrashGuard(const std::string& what);
void EndCrashGuard();

/// Whether VTK errors and warnings are also printed to stderr when they
/// happen (default true; the readers turn it off and report them themselves).
void SetEchoVtkMessages(bool echo);
}

#endif
