#pragma once
// On SIGSEGV, SIGBUS, SIGFPE, SIGILL or SIGABRT: write a zero drive to the robot with
// async-signal-safe write(), then die by the same signal.
namespace behave::io {

// The descriptor may change as the link reconnects; -1 disarms.
void arm_fatal_stop(int serial_fd);
void install_fatal_signal_handlers();

}  // namespace behave::io
