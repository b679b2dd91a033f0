// The symbols libtarmac.so exports: the public API alone (everything else is built
// with hidden visibility, so a host's own libraries never collide with tarmac's insides).
#pragma once

#if defined(_WIN32)
#define TARMAC_API
#else
#define TARMAC_API __attribute__((visibility("default")))
#endif
