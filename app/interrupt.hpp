#pragma once
// SIGINT and SIGTERM end a subcommand cleanly. The handler only records the signal (async-
// signal-safe: a lock-free atomic store); the long-running steps call throwIfInterrupted()
// between units of work (each payload of the sweep, each output file), and the Interrupted it
// throws unwinds to main: the StagingDir destructors remove the staging folder on the way,
// main prints one line and exits with 128 + signal (130 SIGINT, 143 SIGTERM). A second
// signal takes its default action at once (SA_RESETHAND), should a step not return soon.
#include <signal.h>

#include <atomic>

namespace hdmm::app {

// Deliberately not a std::exception: the subcommands' catch (const std::exception&), which
// reports I/O errors, lets it through.
struct Interrupted {
  int signal = 0;
};

namespace detail {
inline std::atomic<int> g_interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");
inline void recordSignal(int signal) { g_interrupt_signal.store(signal); }
}  // namespace detail

// Once, at the start of main. A signal ignored at startup (e.g. SIGINT of a background job)
// stays ignored.
inline void installInterruptHandlers() {
  for (const int signal : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (sigaction(signal, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = detail::recordSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(signal, &action, nullptr);
  }
}

// The signal received (SIGINT or SIGTERM), or 0.
inline int interruptSignal() { return detail::g_interrupt_signal.load(); }

inline void throwIfInterrupted() {
  if (const int signal = interruptSignal()) throw Interrupted{signal};
}

}  // namespace hdmm::app
