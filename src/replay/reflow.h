// Re-flow: a painting's gestures again, under other parameters (File > Re-flow in the app,
// `waterpaint-cli replay IN --params P -o NEW`). The one place both do it.
#pragma once

#include "model/document.h"

#include <functional>
#include <string>

namespace wp {

// `d`'s history with every parameter (the start's and each change) mapped by `adjust`,
// replayed to its end: the water, parameters and step become the replay's, the history the
// new one. On failure returns false with one sentence (the history, as it is or with the
// new parameters, cannot be replayed: checkHistory names the event) and leaves `d` as it is.
bool reflow(Document& d, const std::function<Params(const Params&)>& adjust, std::string& error,
            unsigned threads = 1);

}  // namespace wp
