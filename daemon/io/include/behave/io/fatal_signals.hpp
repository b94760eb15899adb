// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// On SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT (std::terminate too) or SIGXCPU: write a zero
// drive to the robot with async-signal-safe write(), then die by the same signal. On an
// exit() or quick_exit() that main did not ask for (a plugin's): the same stop, and status 70.
namespace behave::io {

inline constexpr int unasked_exit_status = 70;     // EX_SOFTWARE
inline constexpr int stuck_tick_exit_status = 75;  // EX_TEMPFAIL: a tick stuck past the limit

// The descriptor may change as the link reconnects; -1 disarms.
void arm_fatal_stop(int serial_fd);
// The descriptor armed now (-1: none), for the supervisor's stop thread.
int armed_serial_fd();
void install_fatal_signal_handlers();
// From the start of main: any exit before request_exit() is one nobody asked for. Call it
// again once everything is built, so that it runs before any later static's destructor.
void install_exit_guard();
void request_exit();
// The same stop, written now (async-signal-safe): for a way out that is none of the above.
void write_fatal_stop();

}  // namespace behave::io
