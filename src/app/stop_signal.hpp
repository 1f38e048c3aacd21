// SIGINT and SIGTERM ask a run to stop: the time loop finishes its step, writes a checkpoint
// and the summary (status "interrupted") and exits with 128 + the signal number.
#pragma once

namespace sphwall {

// Installs the handlers (once per process). A second signal of the same kind ends the process
// at once (the handler resets itself); files stay whole as each is written and renamed.
void install_stop_handlers();
// The signal that asked to stop, or 0.
int stop_requested();

}  // namespace sphwall
