// KHR_debug output: on in debug builds and in every test. Errors are counted so
// a test can fail when the GL reported any.
#pragma once
#include <functional>
#include <string>

namespace eyetooth {

// Installs a synchronous debug callback on the current context. Messages of
// type ERROR (and high severity) go to `sink` (stderr when empty) and are
// counted. Returns false when the context has no KHR_debug.
bool enableGlDebug(std::function<void(const std::string&)> sink = {});

// GL errors reported through the callback (plus glGetError) since the last reset.
int glErrorCount();
void resetGlErrorCount();

}  // namespace eyetooth
