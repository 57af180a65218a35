#include <plumbago/plumbago.h>
#include <stdio.h>
int main(void) {
  printf("plumbago %s\n", plbGetVersionString());
  return plbGetVersion() == PLB_VERSION ? 0 : 1;
}
