#pragma once
// Ctrl-C (SIGINT) and SIGTERM ask the program to stop instead of killing it: the handler only sets a flag
// (async-signal-safe), and the stages look at it, finish what they hold and flush their files.
namespace ravon::pipeline {

// Installs the handlers for SIGINT and SIGTERM (once; later calls do nothing).
void install_stop_handlers();
bool stop_requested();
// The signal that asked to stop, 0 when none did.
int stop_signal_number();
// Asks to stop as a signal would (tests, and a program's own reasons such as a lost device).
void request_stop(int signal_number = 0);
// Back to running (a test that stopped one run before starting the next).
void clear_stop_request();

}  // namespace ravon::pipeline
