// The fuzz build compiles tinyobjloader's implementation from Debian's header (the same release
// as the shared library the library links), so that libFuzzer sees its branches and
// AddressSanitizer checks its accesses; these definitions take the place of the library's.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
