// libtarmac.so's own source: the version it was built as (the rest is the API layer's).
#include "tarmac/tarmac.h"

namespace tarmac {

const char* version() { return TARMAC_VERSION_STRING; }

} // namespace tarmac
