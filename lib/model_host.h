// The chapter-3 equations of cl/plumbago_common.cl compiled for the host, in double precision.
#pragma once
#include <cmath>
#include <cstdint>

#define PLB_REAL double
#define PLB_LONG int64_t
#define PLB_INLINE inline
#define PLB_FMIN std::fmin
#define PLB_FMAX std::fmax
#include "../cl/plumbago_common.cl"
