/* Read-back: the reflected intensity of the lead (3.4.6) computed where the lead lives. */
__kernel void plb_intensity_field(__global const float* restrict G, __global float* restrict out,
                                  const int count, const float Ft) {
  int i = get_global_id(0);
  if (i < count) out[i] = plb_intensity(G[i], Ft);
}
