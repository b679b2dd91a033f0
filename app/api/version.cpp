#include "tarmac/tarmac.h"

namespace tarmac {

const char* version() { return TARMAC_VERSION_STRING; }

} // namespace tarmac
