/* The calls of fuzz_capi.cpp that pass a field outside PlbField, made from C as a C caller makes
   them: in C an enum holds any int, while C++ may not load such a value into the enum type. */
#include "plumbago/plumbago.h"

PlbError plbfuzz_read_paper_field(PlbPaper paper, int field, float* dst, size_t count) {
  return plbReadPaperField(paper, (PlbField)field, dst, count);
}

PlbError plbfuzz_read_tool_buffer(PlbPaper paper, PlbPencil tool, int field, float* dst, size_t count) {
  return plbReadToolBuffer(paper, tool, (PlbField)field, dst, count);
}
