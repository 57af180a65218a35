/* Compiled as C99 with -pedantic -Werror: the public header must stay plain C. */
#include <plumbago/plumbago.h>
#include <stdio.h>

int main(void) {
  PlbDevice dev = plbNewDevice("reference");
  PlbPaper paper;
  PlbPencil pencil;
  PlbBatch batch;
  float intensity[16 * 16];
  const char* msg = NULL;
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
  plbReleaseBatch(batch);
  plbReleasePencil(pencil);
  plbReleasePaper(paper);
  plbReleaseDevice(dev);
  printf("c99 ok: centre intensity %.3f\n", (double)intensity[8 * 16 + 8]);
  return 0;
}
