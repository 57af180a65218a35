/* The installed library as a user's C program takes it (tests/install_test.cmake): the header's
   version against the library's, then one stroke drawn on the host reference and read back. */
#include <plumbago/plumbago.h>
#include <stdio.h>

int main(void) {
  printf("plumbago %s\n", plbGetVersionString());
  if (plbGetVersion() != PLB_VERSION) return 1;
  PlbDevice dev = plbNewDevice("reference");
  PlbPencil pen = plbNewPencil(dev);
  PlbPaper paper = plbNewPaper(dev, 64, 32);
  PlbBatch batch = plbNewBatch(dev);
  float I[64 * 32];
  float darkest = 1.f;
  int ok = dev && pen && paper && batch && plbSetPencilString(pen, "grade", "4B") == PLB_ERROR_NONE &&
           plbCommitPencil(pen) == PLB_ERROR_NONE && plbCommitPaper(paper) == PLB_ERROR_NONE &&
           plbBatchAddStrokeJSON(batch, pen, "{\"points\": [[4, 16], [60, 16]]}") == PLB_ERROR_NONE &&
           plbApplyBatch(paper, batch) == PLB_ERROR_NONE &&
           plbReadPaperField(paper, PLB_FIELD_INTENSITY, I, 64 * 32) == PLB_ERROR_NONE;
  for (int i = 0; ok && i < 64 * 32; ++i)
    if (I[i] < darkest) darkest = I[i];
  if (!ok) {
    const char* msg = "";
    plbGetDeviceError(dev, &msg);
    fprintf(stderr, "consumer: %s\n", msg);
  }
  printf("a 4B stroke on the reference: darkest intensity %.3f\n", (double)darkest);
  plbReleaseBatch(batch);
  plbReleasePaper(paper);
  plbReleasePencil(pen);
  plbReleaseDevice(dev);
  return ok && darkest < 0.9f ? 0 : 1;
}
