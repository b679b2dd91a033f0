// libtarmac.so is the API layer whole (app/api, with every layer below it it uses); a
// shared library needs a source of its own, and this is it. Nothing else belongs here.
#include "tarmac/tarmac.h"
