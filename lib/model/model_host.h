// The chapter-3 equations of cl/model.cl compiled for the host, in double precision.
#pragma once
#include <cmath>
#include <cstdint>

#define PLB_REAL double
#define PLB_LONG int64_t
#define PLB_INLINE inline
// fmin/fmax without the library call: the model never sees NaN (inputs are validated), and
// for numbers these agree with OpenCL's fmin/fmax.
inline double plb_host_fmin(double a, double b) { return b < a ? b : a; }
inline double plb_host_fmax(double a, double b) { return a < b ? b : a; }
#define PLB_FMIN plb_host_fmin
#define PLB_FMAX plb_host_fmax
#include "cl/shared.h"
#include "cl/model.cl"
