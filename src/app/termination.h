// SIGTERM, SIGINT and SIGHUP: a desktop session ending, Ctrl+C in the terminal, the
// terminal closed. Caught, they make the app keep the open painting in its recovery file and
// quit without asking (App::frame); the next start offers the painting back. SDL's own
// handlers, which main() turns off, would make them a Quit, which asks about unsaved changes
// and waits for an answer nobody gives: a logout then hung on it, or killed the app.
#pragma once

namespace wp {

// Catches the three (`on`), or gives them back their default handling.
void catchTerminationSignals(bool on = true);
// Whether one has come since they were caught.
bool terminationRequested();

}  // namespace wp
