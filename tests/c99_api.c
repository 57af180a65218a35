/* Compiled as C99 with -pedantic -Werror: the public header must stay plain C. */
#include <plumbago/plumbago.h>
#include <stdio.h>

/* A PlbStrokesFunction: counts the strokes and dabs a render hands out. */
static int count_strokes(void* user, const char* step, const PlbStroke* strokes, size_t count, const PlbDab* dabs,
                         size_t dabCount) {
  size_t* seen = (size_t*)user;
  (void)step;
  (void)dabs;
  seen[0] += count;
  seen[1] += dabCount;
  return strokes != NULL || count == 0;
}

int main(void) {
  PlbDevice dev = plbNewDevice("reference");
  PlbPaper paper;
  PlbPencil pencil;
  PlbBatch batch;
  float intensity[16 * 16];
  const char* msg = NULL;
  PlbDab dab;
  PlbStroke stroke;
  PlbSaveOptions save;
  PlbSvgOptions svg;
  PlbRenderOptions render;
  PlbRenderReport report;
  PlbPaper drawing = NULL;
  size_t seen[2] = {0, 0};
  if (!dev) return 1;
  paper = plbNewPaper(dev, 16, 16);
  pencil = plbNewPencil(dev);
  batch = plbNewBatch(dev);
  plbSetPencilString(pencil, "grade", "6B");
  plbCommitPencil(pencil);
  plbCommitPaper(paper);
  plbBatchAddDab(batch, pencil, 8.0f, 8.0f, 1.0f, 0.0f, 0.0f);
  plbApplyBatch(paper, batch);
  if (plbReadPaperField(paper, PLB_FIELD_INTENSITY, intensity, 16 * 16) != PLB_ERROR_NONE) return 2;
  if (!(intensity[8 * 16 + 8] < 1.0f)) return 3;
  if (plbSetPencilFloat(pencil, "c", 2.0f) != PLB_ERROR_OUT_OF_RANGE) return 4;
  if (plbGetDeviceError(dev, &msg) != PLB_ERROR_OUT_OF_RANGE || !msg[0]) return 5;
  /* strokes as data */
  if (plbGetBatchDabs(batch, 0, &dab, 1) != PLB_ERROR_NONE || dab.tool != PLB_PENCIL || dab.grade[0] != '6') return 6;
  if (plbBatchAddStrokeJSON(batch, pencil, "{\"points\": [[2, 2], [12, 2]]}") != PLB_ERROR_NONE) return 7;
  if (plbGetBatchStrokeCount(batch) != 1 || plbGetBatchStrokes(batch, 0, &stroke, 1) != PLB_ERROR_NONE) return 8;
  if (stroke.firstDab != 1 || stroke.kind != PLB_STROKE_LINE) return 9;
  plbDefaultSvgOptions(&svg);
  if (plbWriteStrokesSVG("c99.svg", 16, 16, 150.0f, &stroke, 1, &dab, 1, &svg) != PLB_ERROR_INVALID_ARGUMENT) return 10;
  plbGetDeviceError(NULL, NULL);
  /* images for compositing */
  plbDefaultSaveOptions(&save);
  save.alpha = 1;
  if (plbSavePaperImageWithOptions(paper, "c99_alpha.png", &save) != PLB_ERROR_NONE) return 11;
  if (plbSavePaperFields(paper, "c99_fields.exr") != PLB_ERROR_NONE) return 12;
  if (plbWriteImage("c99.jpg", 16, 16, intensity, NULL) != PLB_ERROR_NONE) return 13;
  /* a render's strokes through the callback */
  if (plbWriteDemoModels(".") != PLB_ERROR_NONE) return 14;
  plbDefaultRenderOptions(&render);
  render.paperMm = 9.6; /* 48 cells */
  render.strokes = count_strokes;
  render.strokesUserPtr = seen;
  report.size = sizeof report;
  if (plbRenderScene(dev, "cube.obj", &render, &drawing, &report) != PLB_ERROR_NONE) return 15;
  if (seen[0] != report.outlineStrokes + report.shadingStrokes || seen[1] != report.outlineDabs + report.shadingDabs)
    return 16;
  plbReleasePaper(drawing);
  plbReleaseBatch(batch);
  plbReleasePencil(pencil);
  plbReleasePaper(paper);
  plbReleaseDevice(dev);
  printf("c99 ok: centre intensity %.3f; a render of %lu strokes\n", (double)intensity[8 * 16 + 8],
         (unsigned long)seen[0]);
  return 0;
}
