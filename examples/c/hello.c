/* The README's C example: one pencil stroke of 2B on semi-rough paper, saved as a PNG. */
#include <plumbago/plumbago.h>
#include <stdio.h>

int main(int argc, char** argv) {
  const char* out = argc > 1 ? argv[1] : "hello.png";
  const char* msg = NULL;
  PlbDevice dev = plbNewDevice(NULL); /* $PLUMBAGO_DEVICE, else the best OpenCL device */
  PlbPaper paper;
  PlbPencil pencil;
  PlbBatch batch;
  float x;
  if (!dev) {
    plbGetDeviceError(NULL, &msg);
    fprintf(stderr, "no device: %s\n", msg);
    return 1;
  }
  paper = plbNewPaper(dev, 256, 64);
  plbSetPaperString(paper, "texture", "semi-rough");
  plbSetPaperFloat(paper, "dpi", 150.0f);
  plbCommitPaper(paper);

  pencil = plbNewPencil(dev);
  plbSetPencilString(pencil, "grade", "2B");
  plbCommitPencil(pencil);

  batch = plbNewBatch(dev);
  for (x = 16.0f; x < 240.0f; x += 1.0f) /* pressure rises along the stroke */
    plbBatchAddDab(batch, pencil, x, 32.0f, (x - 16.0f) / 224.0f, 30.0f, 0.0f);
  plbApplyBatch(paper, batch);

  if (plbSavePaperImage(paper, out) != PLB_ERROR_NONE) {
    plbGetDeviceError(dev, &msg);
    fprintf(stderr, "cannot save: %s\n", msg);
  } else {
    printf("wrote %s\n", out);
  }
  plbReleaseBatch(batch);
  plbReleasePencil(pencil);
  plbReleasePaper(paper);
  plbReleaseDevice(dev);
  return 0;
}
