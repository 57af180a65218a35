/*
 * Numbers the host and the kernels must agree on, defined once. Valid C++ and OpenCL C: the host
 * includes it (lib/model/model_host.h, lib/model/tip.h, lib/device/visibility.h) and
 * lib/device/opencl prepends it to every program.
 */
#ifndef PLB_SHARED_H
#define PLB_SHARED_H

/* Tool kinds of a dab (di[PLB_DI_KIND]); lib/model/tip.h's ToolKind. */
#define PLB_TOOL_PENCIL 0
#define PLB_TOOL_TORTILLON 1
#define PLB_TOOL_STUMP 2
#define PLB_TOOL_ERASER 3

/* Tip vertices are snapped to 1/256 of a cell so that the inside test is exact integer
 * arithmetic, identical on every device and in the reference. */
#define PLB_FIXED_ONE 256

/* Per-dab record: 16 integers and 12 reals (see lib/model/dab.h). Real 1 is unused. */
#define PLB_DI_BX0 0
#define PLB_DI_BY0 1
#define PLB_DI_BX1 2
#define PLB_DI_BY1 3
#define PLB_DI_VFIRST 4
#define PLB_DI_NVERTS 5
#define PLB_DI_CX 6
#define PLB_DI_CY 7
#define PLB_DI_KIND 8    /* a PLB_TOOL_* */
#define PLB_DI_BUF 9     /* first float of the tool's buffer */
#define PLB_DI_BUFR 10   /* buffer half-size R: entries (u, v) in [-R, R]^2 */
#define PLB_DI_BASEX 11  /* the cell holding the tool's centre: local (0, 0) */
#define PLB_DI_BASEY 12
#define PLB_DI_SHA 13    /* rotation as three shears, 16.16 fixed point */
#define PLB_DI_SHB 14
#define PLB_DI_FLIP 15   /* 1: a half turn before the shears */
#define PLB_DF_CVAL 0
#define PLB_DF_GP 2
#define PLB_DF_CP 3
#define PLB_DF_WP 4
#define PLB_DF_BA 5
#define PLB_DF_DA 6
#define PLB_DF_MSAT 7
#define PLB_DF_LIFT 8
#define PLB_DF_DEPOSIT 9
#define PLB_DF_T 10
#define PLB_DAB_INTS 16
#define PLB_DAB_REALS 12

/* Floats per entry of a blender's or eraser's buffer: G, C, W. */
#define PLB_TOOL_ENTRY_FLOATS 3

/* Scratch floats per cell of a lane's box (per dab of a group): the pressure ps, then the
   grain's L[4], B[4], E[4]. */
#define PLB_GRAIN_FLOATS 12
#define PLB_SCRATCH_FLOATS (1 + PLB_GRAIN_FLOATS)

/* Visibility: floats per projected triangle (x, y, z of three vertices), the side of a raster
   tile (cells), the depth of empty cells, the shadow codes. */
#define PLB_TRIANGLE_FLOATS 9
#define PLB_TILE 16
#define PLB_FAR_DEPTH 3.0e38f
#define PLB_SHADOW_LIT 0
#define PLB_SHADOW_CAST 1
#define PLB_SHADOW_FACING_AWAY 2
#define PLB_SHADOW_EMPTY 3

/* plb_shadow's p: two views (camera, light) of PLB_SP_VIEW_SIZE numbers each, then the
   direction towards the light, the absolute bias and the light's texel size. */
#define PLB_SP_EYE 0
#define PLB_SP_RIGHT 3
#define PLB_SP_UP 6
#define PLB_SP_FORWARD 9
#define PLB_SP_U0 12
#define PLB_SP_U1 13
#define PLB_SP_V0 14
#define PLB_SP_V1 15
#define PLB_SP_VIEW_SIZE 16
#define PLB_SP_CAMERA 0
#define PLB_SP_LIGHT 16
#define PLB_SP_TO_LIGHT 32
#define PLB_SP_BIAS 35
#define PLB_SP_TEXEL 36
#define PLB_SP_COUNT 37

#endif
