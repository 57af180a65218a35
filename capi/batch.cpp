// Dab batches: dabs, strokes and marks added with a pencil's committed state, then applied.
#include "strokes/stroke_json.h"
#include "entry.h"

using namespace plb;
using namespace plb::capi;

namespace {
void same_device(const PlbBatchImpl& b, const PlbPencilImpl& p) {
  if (b.owner != p.owner && b.owner->device != p.owner->device)
    fail(PLB_ERROR_INVALID_OPERATION, "the pencil and the batch belong to different devices");
}
}  // namespace

extern "C" {

PLB_API PlbBatch plbNewBatch(PlbDevice d) {
  return new_object<PlbBatchImpl>("plbNewBatch", d);
}
PLB_RETAIN_RELEASE(Batch)

PLB_API PlbError plbBatchAddDabs(PlbBatch hb, PlbPencil hp, const float* records, size_t count, size_t stride) {
  return code("plbBatchAddDabs", [&](PlbBatchImpl& b, PlbPencilImpl& p) {
    same_device(b, p);
    std::lock_guard<std::mutex> gp(p.mutex);
    std::lock_guard<std::mutex> gb(b.mutex);
    b.batch.add(p.pencil.state(), p.pencil.version(), records, count, stride);
  }, hb, hp);
}

PLB_API PlbError plbBatchAddDab(PlbBatch hb, PlbPencil hp, float x, float y, float pressure, float slant,
                                float rotation) {
  const float r[5] = {x, y, pressure, slant, rotation};
  return plbBatchAddDabs(hb, hp, r, 1, 5);
}

PLB_API PlbError plbBatchAddStrokeJSON(PlbBatch hb, PlbPencil hp, const char* json) {
  return code("plbBatchAddStrokeJSON", [&](PlbBatchImpl& b, PlbPencilImpl& p) {
    if (!json) fail(PLB_ERROR_INVALID_ARGUMENT, "the JSON text is NULL");
    same_device(b, p);
    PencilState pen;
    uint64_t version = 0;
    {
      std::lock_guard<std::mutex> gp(p.mutex);
      pen = p.pencil.state();
      version = p.pencil.version();
    }
    std::lock_guard<std::mutex> gb(b.mutex);
    add_stroke_json(b.batch, json, pen, version);
  }, hb, hp);
}

PLB_API size_t plbGetBatchSize(PlbBatch hb) {
  return locked_value("plbGetBatchSize", size_t(0), [](PlbBatchImpl& b) { return b.batch.dabs.size(); }, hb);
}

PLB_API PlbError plbClearBatch(PlbBatch hb) {
  return locked("plbClearBatch", [](PlbBatchImpl& b) { b.batch.clear(); }, hb);
}

PLB_API PlbError plbGetBatchDabs(PlbBatch hb, size_t first, PlbDab* dst, size_t count) {
  return locked("plbGetBatchDabs", [&](PlbBatchImpl& b) {
    if (!dst && count) fail(PLB_ERROR_INVALID_ARGUMENT, "plbGetBatchDabs: dst is NULL");
    if (first > b.batch.dabs.size() || count > b.batch.dabs.size() - first)
      fail(PLB_ERROR_INVALID_ARGUMENT, "plbGetBatchDabs: dabs " + std::to_string(first) + " + " + std::to_string(count) +
                                           " reach past the batch's " + std::to_string(b.batch.dabs.size()));
    for (size_t i = 0; i < count; ++i) dst[i] = public_dab(b.batch, first + i);
  }, hb);
}

PLB_API size_t plbGetBatchStrokeCount(PlbBatch hb) {
  return locked_value("plbGetBatchStrokeCount", size_t(0), [](PlbBatchImpl& b) { return b.batch.strokes.size(); }, hb);
}

PLB_API PlbError plbGetBatchStrokes(PlbBatch hb, size_t first, PlbStroke* dst, size_t count) {
  return locked("plbGetBatchStrokes", [&](PlbBatchImpl& b) {
    if (!dst && count) fail(PLB_ERROR_INVALID_ARGUMENT, "plbGetBatchStrokes: dst is NULL");
    const auto& strokes = b.batch.strokes;
    if (first > strokes.size() || count > strokes.size() - first)
      fail(PLB_ERROR_INVALID_ARGUMENT, "plbGetBatchStrokes: strokes " + std::to_string(first) + " + " +
                                           std::to_string(count) + " reach past the batch's " + std::to_string(strokes.size()));
    for (size_t i = 0; i < count; ++i) dst[i] = public_stroke(strokes[first + i]);
  }, hb);
}

PLB_API PlbError plbApplyBatch(PlbPaper h, PlbBatch hb) {
  return paper_call("plbApplyBatch", h, [](Paper& p, PlbBatchImpl& b, PlbPaperImpl& o) {
    if (b.owner->device != o.owner->device)
      fail(PLB_ERROR_INVALID_OPERATION, "the batch and the paper belong to different devices");
    std::lock_guard<std::mutex> gb(b.mutex);
    p.apply(b.batch);
  }, hb);
}

}  // extern "C"
