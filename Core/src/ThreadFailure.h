// An exception thrown on an OpenMP thread must not leave its parallel
// region (the runtime would terminate the process, taking ParaView or
// pvserver with it): each thread runs its work through one ThreadFailure,
// which keeps the first exception, and the caller rethrows it after the
// region, where the mapper's boundary can catch it.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>

namespace slv
{

class ThreadFailure
{
public:
  /// Runs f(), keeping what it throws instead of letting it escape.
  template<class F>
  void run(F&& f) noexcept
  {
    try
    {
      f();
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(Mutex);
      if (!First)
        First = std::current_exception();
      Failed.store(true, std::memory_order_relaxed);
    }
  }
  /// Has any thread failed (the others may skip what is left)?
  bool failed() const { return Failed.load(std::memory_order_relaxed); }
  /// After the region: throws the first exception kept, if any.
  void rethrow()
  {
    if (First)
      std::rethrow_exception(First);
  }

private:
  std::mutex Mutex;
  std::exception_ptr First;
  std::atomic<bool> Failed{ false };
};

} // namespace slv
