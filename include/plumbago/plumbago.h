/*
 * Plumbago: graphite pencil drawing on OpenCL devices (C99 API).
 *
 * Objects are opaque, reference-counted handles. Every object keeps its device alive, so the
 * order of releases never matters. A handle is a token, never reused: once its last
 * reference is released (plbRelease*), it is PLB_ERROR_INVALID_HANDLE for good, even while
 * objects made from it keep the object alive. An error callback may call the API.
 * Functions that can fail return a PlbError (or NULL for
 * constructors) and also record the error: the first error not yet queried on this thread is
 * kept with its message and returned by plbGetDeviceError(). An error callback, if set, sees
 * every error as it happens. Parameters are set by name with typed setters and take effect at
 * the next commit; docs/parameters.md lists them all.
 */
#ifndef PLUMBAGO_H
#define PLUMBAGO_H

#include <stddef.h>
#include <stdint.h>

#include "plumbago/plumbago_version.h"

#if defined(_WIN32)
#define PLB_API __declspec(dllimport)
#else
#define PLB_API __attribute__((visibility("default")))
#endif

/* C++ sees the enums with int beneath them, so that any int a C caller or binding passes is a
   value of the type there (and refused by the library) rather than undefined behaviour; C gives
   them an int-sized type, so the ABI is the same. */
#ifdef __cplusplus
#define PLB_ENUM_TYPE : int
#else
#define PLB_ENUM_TYPE
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Error codes; the values are stable across versions. */
typedef enum PlbError PLB_ENUM_TYPE {
  PLB_ERROR_NONE = 0,              /* no error */
  PLB_ERROR_UNKNOWN = 1,           /* an unexpected internal failure */
  PLB_ERROR_INVALID_ARGUMENT = 2,  /* a NULL pointer, a bad string or a wrong count */
  PLB_ERROR_INVALID_HANDLE = 3,    /* a NULL, released or wrong-type handle */
  PLB_ERROR_UNKNOWN_PARAMETER = 4, /* no parameter of that name on that object */
  PLB_ERROR_WRONG_TYPE = 5,        /* the parameter exists with another type */
  PLB_ERROR_OUT_OF_RANGE = 6,      /* a number outside its range, NaN or infinite */
  PLB_ERROR_INVALID_OPERATION = 7, /* not committed, objects of different devices, ... */
  PLB_ERROR_OUT_OF_MEMORY = 8,     /* host or device memory exhausted or too small */
  PLB_ERROR_NO_DEVICE = 9,         /* no OpenCL platform or no device matches the config */
  PLB_ERROR_BUILD_FAILED = 10,     /* an OpenCL program failed to build (message has the log) */
  PLB_ERROR_IO = 11,               /* a file could not be read or written */
  PLB_ERROR_DEVICE_FAILURE = 12,   /* the OpenCL runtime reported an error */
  PLB_ERROR_CANCELLED = 13         /* the caller cancelled a long operation */
} PlbError;

/* Fields of the paper that can be read back. */
typedef enum PlbField PLB_ENUM_TYPE {
  PLB_FIELD_INTENSITY = 0,  /* reflected intensity I in [0,1] (eq. 3.19) */
  PLB_FIELD_HEIGHT = 1,     /* paper height h in [0,1] */
  PLB_FIELD_GRAPHITE = 2,   /* graphite G (lead particle units) */
  PLB_FIELD_CLAY = 3,       /* clay C (lpu) */
  PLB_FIELD_WAX = 4,        /* wax W (lpu) */
  PLB_FIELD_SATURATION = 5  /* saturation factor S in (0,1] */
} PlbField;

typedef struct PlbDeviceImpl* PlbDevice;
typedef struct PlbPencilImpl* PlbPencil;
typedef struct PlbPaperImpl* PlbPaper;
typedef struct PlbBatchImpl* PlbBatch;

/* Receives every error as it is recorded; message is valid during the call only. */
typedef void (*PlbErrorFunction)(void* userPtr, PlbError code, const char* message);

/* Returns the library's version as major*10000 + minor*100 + patch. */
PLB_API int plbGetVersion(void);
/* Returns the library's version as "major.minor.patch". */
PLB_API const char* plbGetVersionString(void);

/*
 * Reads an image file's luminance (Rec. 709 weights for colour) through OpenImageIO. Call with
 * dst NULL to get *width and *height, then with count = width*height values. Missing, empty,
 * truncated, corrupt, volume or oversized (over 2^28 pixels or 65536 a side) files are
 * PLB_ERROR_IO; errors go to the NULL device.
 */
PLB_API PlbError plbReadImageLuminance(const char* path, int* width, int* height, float* dst,
                                       size_t count);

/*
 * Writes width*height grey values in [0,1] (row-major, row 0 at the top) to an image file in
 * any format OpenImageIO writes, as plbSavePaperImage does (.png 8-bit, .tif/.tiff 16-bit,
 * .exr float, ...). Unknown extensions are PLB_ERROR_INVALID_ARGUMENT, unwritable paths
 * PLB_ERROR_IO (NULL device).
 */
PLB_API PlbError plbWriteGreyImage(const char* path, int width, int height, const float* values);

/* ---- files, the library's one careful way (docs/architecture.md, "Files") --------------- */

/* Receives a file's bytes (plbReadFile); data is valid during the call only. */
typedef void (*PlbBytesFunction)(void* userPtr, const void* data, size_t size);

/*
 * Reads a whole file as every reader of the library does: a regular file only, checked on the
 * opened descriptor (a FIFO, a device, a folder or a /proc or /sys file is PLB_ERROR_IO at once),
 * of at most maxBytes (PLB_ERROR_OUT_OF_RANGE), its bytes handed to func once. Errors go to the
 * NULL device.
 */
PLB_API PlbError plbReadFile(const char* path, size_t maxBytes, PlbBytesFunction func, void* userPtr);
/*
 * Writes size bytes to path as every writer of the library does: into a temporary created
 * exclusively in the target's folder (no link followed), checked, flushed to the disk, given the
 * target's mode (a new file: 0666 less the umask) and renamed over the target, so that a full
 * disk or a failed write leaves the old file as it was. A path that names something other than a
 * regular file is PLB_ERROR_IO (NULL device).
 */
PLB_API PlbError plbWriteFile(const char* path, const void* data, size_t size);

/* ---- measuring a drawing (docs/look.md) ------------------------------------------------- */

/* What plbMeasureImage finds in an image of intensities (1 = white paper). */
typedef struct PlbImageMetrics {
  size_t size;                 /* sizeof(PlbImageMetrics), set by the caller */
  size_t specks;               /* compact dark blobs with a light ring (docs/look.md) */
  double drawnMegapixels;      /* pixels whose 5x5 mean is below 0.97, in millions */
  double specksPerMegapixel;   /* specks per drawn megapixel (0 when nothing is drawn) */
  double p5, p95;              /* 5th and 95th percentiles of the image blurred by sigma 3 px */
  /* with a reference of the same size (else 0): */
  double toneError, toneErrorMax;  /* mean and largest |blur(image) - blur(reference)| */
  double referenceP5, referenceP95;
} PlbImageMetrics;

/* Measures width*height intensities; reference (may be NULL) is the image the drawing renders,
   the same size. Errors go to the NULL device. */
PLB_API PlbError plbMeasureImage(const float* image, int width, int height, const float* reference,
                                 PlbImageMetrics* metrics);

/* The direction strokes show in the size x size window at (x0, y0) (size a power of two from 8
   to 1024, inside the image): the strongest directional bin of the window's power spectrum over
   the mean bin (ratio; 1 for isotropic texture), the strokes' direction in degrees [0, 180) from
   +x towards +y (rows grow downwards), and the strongest bin at least 30 degrees from it. */
PLB_API PlbError plbMeasureAnisotropy(const float* image, int width, int height, int x0, int y0,
                                      int size, double* ratio, double* strokeDegrees,
                                      double* secondRatio, double* secondDegrees);

/* The texture figures of a drawn tone in the size x size window at (x0, y0) (size a power of two
   from 32 to 1024, inside the image, finite values), which tell graphite on paper from an even
   grey with per-pixel noise (docs/look.md). With the window less its least-squares plane:
   contrast, its standard deviation; spectralSlope (beta), minus the slope of log radially
   averaged power against log frequency from 1/64 to 1/4 cycles per pixel (0 for white noise);
   blurRetention, the standard deviation left after a blur of sigma 4 px over contrast (about
   0.07 for white noise). A flat window (contrast under 1e-6) has beta and retention 0. */
PLB_API PlbError plbMeasureTexture(const float* image, int width, int height, int x0, int y0, int size,
                                   double* contrast, double* spectralSlope, double* blurRetention);

/* Returns the table of every object's parameters (name, type, range, default, meaning) as
   Markdown, the text of docs/parameters.md. */
PLB_API const char* plbGetParameterMarkdown(void);

/* The sets of names the library knows, each listed by one table in the library. */
typedef enum PlbNameSet PLB_ENUM_TYPE {
  PLB_NAMES_PAPER_TEXTURE = 0,   /* the paper's "texture": flat, the procedural presets, image */
  PLB_NAMES_PAPER_PRESET = 1,    /* the procedural presets alone (smooth, semi-rough, rough) */
  PLB_NAMES_GRADE = 2,           /* the pencil's "grade", 9H to 8B */
  PLB_NAMES_TOOL = 3,            /* the pencil's "tool", index = PlbTool */
  PLB_NAMES_BLENDER = 4,         /* the tools that blend (plbSmudgeImage's blender) */
  PLB_NAMES_TIP = 5,             /* the pencil's "tip" */
  PLB_NAMES_STROKE_KIND = 6,     /* index = PlbStrokeKind: line, hatching, ..., outline */
  PLB_NAMES_STROKE_TYPE = 7,     /* a stroke file item's "type": stroke and the mark kinds */
  PLB_NAMES_EDGE_KIND = 8,       /* index = PlbEdgeKind */
  PLB_NAMES_OUTLINE_METHOD = 9,  /* a scene outline's "method" (table 6.1) */
  PLB_NAMES_OUTLINE_ACCENT = 10, /* an accented outline's "accent" */
  PLB_NAMES_SHADING_METHOD = 11, /* a scene shading's "method" (table 6.2) */
  PLB_NAMES_CHART_APPROACH = 12  /* a tone value chart's "approach" (6.3.1) */
} PlbNameSet;

/* Returns how many names the set has; -1 (PLB_ERROR_OUT_OF_RANGE on the NULL device) for a
   value that is no PlbNameSet. */
PLB_API int plbGetNameCount(PlbNameSet set);
/* Returns name `index` of the set (a static string), or NULL (PLB_ERROR_OUT_OF_RANGE on the
   NULL device) for an index outside [0, plbGetNameCount(set)) or an unknown set. */
PLB_API const char* plbGetName(PlbNameSet set, int index);

/* Returns the range of a numeric field: object "pencil" or "paper" with a parameter name, or
   "scene" with a scene field's path ("paper.size", "repeat", "outline.pressure"; docs/scenes.md).
   Unknown names are PLB_ERROR_UNKNOWN_PARAMETER, string parameters PLB_ERROR_WRONG_TYPE. */
PLB_API PlbError plbGetFieldRange(const char* object, const char* name, double* minValue,
                                  double* maxValue);

/* ---- devices ------------------------------------------------------------------------------ */

/* Returns how many devices plbNewDevice can open ("reference" included). */
PLB_API int plbGetDeviceCount(void);
/* Returns the config string that opens device `index` (valid until the next call). */
PLB_API const char* plbGetDeviceConfig(int index);
/* Returns a one-line description of device `index` (valid until the next call). */
PLB_API const char* plbGetDeviceDescription(int index);

/*
 * Creates a device from a config string: "auto", "reference", "host" (the host loop: float, one
 * thread), "opencl", "opencl:platform=N,device=M", or a substring of an OpenCL device name. NULL or "" uses the
 * environment variable PLUMBAGO_DEVICE, else "auto". Returns NULL on failure; the error is then
 * read with plbGetDeviceError(NULL, ...).
 */
PLB_API PlbDevice plbNewDevice(const char* config);
/* Adds a reference to the device. */
PLB_API void plbRetainDevice(PlbDevice device);
/* Drops a reference; the device is freed when no handle or object refers to it. */
PLB_API void plbReleaseDevice(PlbDevice device);
/*
 * Returns and clears this thread's first unqueried error for the device (or for calls that had
 * no device, when device is NULL). *outMessage, if outMessage is not NULL, points to its message
 * (or "" when there is none), valid until the next call on this thread.
 */
PLB_API PlbError plbGetDeviceError(PlbDevice device, const char** outMessage);
/* Sets the function that receives the device's errors as they happen (NULL removes it). */
PLB_API void plbSetDeviceErrorFunction(PlbDevice device, PlbErrorFunction func, void* userPtr);
/* Returns a device property: "name", "kind" ("reference", "host" or "opencl"), "version",
   "notice" (why auto chose what it chose; may be ""). NULL on error. */
PLB_API const char* plbGetDeviceString(PlbDevice device, const char* name);
/* Returns an integer device property: "compute_units", "global_memory_mb",
   "max_allocation_mb", "program_builds" (OpenCL programs built so far), "last_build_us"
   (wall time of the latest program build, microseconds). -1 on error. */
PLB_API int64_t plbGetDeviceInt(PlbDevice device, const char* name);

/* ---- pencils (3.2) ------------------------------------------------------------------------ */

/* Creates a pencil with default parameters (HB, typical point), already committed. */
PLB_API PlbPencil plbNewPencil(PlbDevice device);
/* Adds a reference to the pencil. */
PLB_API void plbRetainPencil(PlbPencil pencil);
/* Drops a reference to the pencil. */
PLB_API void plbReleasePencil(PlbPencil pencil);
/* Sets an integer parameter of the pencil (takes effect at commit). */
PLB_API PlbError plbSetPencilInt(PlbPencil pencil, const char* name, int value);
/* Sets a float parameter of the pencil (takes effect at commit). */
PLB_API PlbError plbSetPencilFloat(PlbPencil pencil, const char* name, float value);
/* Sets a string parameter of the pencil, e.g. "grade" = "2B", "tip" = "broad". */
PLB_API PlbError plbSetPencilString(PlbPencil pencil, const char* name, const char* value);
/* Sets an array parameter of the pencil, e.g. "tip_polygon" (x0,y0,x1,y1,...) or "ci". */
PLB_API PlbError plbSetPencilFloats(PlbPencil pencil, const char* name, const float* values,
                                    size_t count);
/* Returns a float (or integer, as float) parameter's committed value; NaN on error. */
PLB_API float plbGetPencilFloat(PlbPencil pencil, const char* name);
/* Validates the pending parameters and makes them the pencil's state. */
PLB_API PlbError plbCommitPencil(PlbPencil pencil);

/* ---- paper (3.3) -------------------------------------------------------------------------- */

/* Creates a paper of width x height cells on the device; set parameters, then commit. */
PLB_API PlbPaper plbNewPaper(PlbDevice device, int width, int height);
/* Adds a reference to the paper. */
PLB_API void plbRetainPaper(PlbPaper paper);
/* Drops a reference to the paper; its device memory is freed with the last one. */
PLB_API void plbReleasePaper(PlbPaper paper);
/* Sets an integer parameter of the paper, e.g. "seed". */
PLB_API PlbError plbSetPaperInt(PlbPaper paper, const char* name, int value);
/* Sets a float parameter of the paper, e.g. "dpi", "weight", "Fs", "Fv", "M". */
PLB_API PlbError plbSetPaperFloat(PlbPaper paper, const char* name, float value);
/* Sets a string parameter of the paper, e.g. "texture" = "rough", "height_image" = path. */
PLB_API PlbError plbSetPaperString(PlbPaper paper, const char* name, const char* value);
/* Returns a committed parameter, or a property: "width", "height", "memory_mb" (state held),
   "last_apply_dabs", "last_apply_grains" (grains examined), "last_apply_seconds",
   "last_apply_launches" (kernel launches). NaN on error. */
PLB_API float plbGetPaperFloat(PlbPaper paper, const char* name);
/* Returns a committed string parameter, or "effects": the effects the device simulates for this
   paper and the buffers it holds (docs/accuracy.md). Valid until the next call on this thread;
   NULL on error. */
PLB_API const char* plbGetPaperString(PlbPaper paper, const char* name);
/*
 * Validates the pending parameters and applies them. The first commit, and any commit that
 * changes "texture", "seed" or "height_image", (re)makes the heights and clears the lead;
 * other parameters apply to the dabs that follow.
 */
PLB_API PlbError plbCommitPaper(PlbPaper paper);
/* Clears all lead and restores the paper's undamaged heights (tool buffers keep theirs). */
PLB_API PlbError plbClearPaper(PlbPaper paper);
/*
 * Copies a field into dst (count must be width*height, row-major, row 0 at the top).
 * PLB_FIELD_INTENSITY is eq. 3.19; the others are the raw state.
 */
PLB_API PlbError plbReadPaperField(PlbPaper paper, PlbField field, float* dst, size_t count);
/* Replaces the heights with values in [0,1] (count = width*height, row-major) and clears the
   lead; plbClearPaper returns to these heights. NaN or out-of-range heights are rejected. */
PLB_API PlbError plbSetPaperHeights(PlbPaper paper, const float* heights, size_t count);
/* Returns the side (entries) of the square buffer a blender or eraser keeps on this paper
   (4.3.2), 0 if the tool has not touched the paper yet, -1 on error. */
PLB_API int plbGetToolBufferSide(PlbPaper paper, PlbPencil tool);
/* Copies one component (PLB_FIELD_GRAPHITE, _CLAY or _WAX) of a tool's buffer into dst
   (count = side*side, tool-local rows; the tool's centre is the middle entry). */
PLB_API PlbError plbReadToolBuffer(PlbPaper paper, PlbPencil tool, PlbField field, float* dst,
                                   size_t count);
/* Empties a tool's buffer on this paper (its lead is discarded). */
PLB_API PlbError plbClearToolBuffer(PlbPaper paper, PlbPencil tool);
/* Copies the intensity quantised to 8 bits (0 = black) into dst (count = width*height). */
PLB_API PlbError plbReadPaperIntensity8(PlbPaper paper, uint8_t* dst, size_t count);
/* Copies the intensity quantised to 16 bits into dst (count = width*height). */
PLB_API PlbError plbReadPaperIntensity16(PlbPaper paper, uint16_t* dst, size_t count);
/* Writes the intensity to an image file in any format OpenImageIO writes, chosen by the
   extension, in the format's default depth: .png, .jpg, .webp, ... 8-bit, .tif/.tiff 16-bit,
   .exr float (as plbSavePaperImageWithOptions with the defaults). */
PLB_API PlbError plbSavePaperImage(PlbPaper paper, const char* path);

/* How plbSavePaperImageWithOptions and plbWriteImage write an image. Set size to
   sizeof(PlbSaveOptions) and start from plbDefaultSaveOptions(), so that later versions can add
   fields. Colours are RGB in [0,1], stored as given (no colour-space conversion). */
typedef struct PlbSaveOptions {
  size_t size;            /* sizeof(PlbSaveOptions) */
  int bits;               /* 0 (default): the format's depth (.tif 16, .exr 32 float, others 8);
                             8 or 16 (integers; .exr: 16 = half float), 32 (float formats). A
                             depth the format cannot store is PLB_ERROR_INVALID_ARGUMENT */
  int alpha;              /* nonzero: graphite over a transparent ground, alpha = 1 - I, in the
                             colour `graphite` (RGBA; unassociated, .exr premultiplied) */
  int tint;               /* nonzero: RGB, the paper in `paper` and the graphite in `graphite`:
                             colour = graphite + (paper - graphite) I (not with alpha) */
  float paper[3];         /* the paper's colour (default white) */
  float graphite[3];      /* the graphite's colour (default #33363b, a cool dark grey, docs/look.md) */
} PlbSaveOptions;

/* Fills options with the defaults (and its size field). */
PLB_API void plbDefaultSaveOptions(PlbSaveOptions* options);
/*
 * Writes the intensity I as plbSavePaperImage does, with options (NULL: the defaults): a bit
 * depth, graphite as alpha, or a tinted paper. The file is written beside the target, read back
 * and renamed over it. Unknown extensions and formats that cannot store what is asked (alpha in
 * a .jpg, 16 bits in a .webp) are PLB_ERROR_INVALID_ARGUMENT, unwritable paths PLB_ERROR_IO.
 */
PLB_API PlbError plbSavePaperImageWithOptions(PlbPaper paper, const char* path,
                                              const PlbSaveOptions* options);
/* As plbSavePaperImageWithOptions, for width*height intensities in [0,1] (row-major, row 0 at
   the top); errors go to the NULL device. */
PLB_API PlbError plbWriteImage(const char* path, int width, int height, const float* intensity,
                               const PlbSaveOptions* options);
/* Writes the paper's fields as float channels of one OpenEXR file (.exr): "intensity",
   "height", "graphite", "clay", "wax" and "saturation" (PlbField's values, docs/look.md). */
PLB_API PlbError plbSavePaperFields(PlbPaper paper, const char* path);

/* ---- dab batches (3.4) -------------------------------------------------------------------- */

/* Creates an empty batch of dabs. */
PLB_API PlbBatch plbNewBatch(PlbDevice device);
/* Adds a reference to the batch. */
PLB_API void plbRetainBatch(PlbBatch batch);
/* Drops a reference to the batch. */
PLB_API void plbReleaseBatch(PlbBatch batch);
/*
 * Appends one dab of the pencil (its committed state is copied): position (x, y) in cells
 * (cell centres at i + 0.5), pressure in [0,1], slant alpha and rotation beta in degrees
 * (slant in [0, 75]). NaN or infinite values are PLB_ERROR_OUT_OF_RANGE and add nothing.
 */
PLB_API PlbError plbBatchAddDab(PlbBatch batch, PlbPencil pencil, float x, float y,
                                float pressure, float slant, float rotation);
/*
 * Appends count dabs of the pencil from an array of records of `stride` floats (stride >= 5),
 * each starting x, y, pressure, slant, rotation, then optionally a point size scale in [0, 8]
 * (stride >= 6) and a pressure distribution coefficient scale in [0, 4] (stride >= 7). If any
 * record is invalid nothing is added.
 */
PLB_API PlbError plbBatchAddDabs(PlbBatch batch, PlbPencil pencil, const float* records,
                                 size_t count, size_t stride);
/* The deepest nesting of arrays and objects the JSON readers (strokes, scenes) accept: deeper
 * text is PLB_ERROR_INVALID_ARGUMENT, found while parsing. */
#define PLB_MAX_JSON_DEPTH 64
/* The largest JSON file (a scene, a stroke file) the readers open, in bytes (64 MiB): a larger
 * file is PLB_ERROR_OUT_OF_RANGE before it is read. */
#define PLB_MAX_JSON_FILE_BYTES (64u << 20)
/*
 * Appends a stroke (5.1) or a mark (5.2: hatching, zigzag, feathering) of the pencil, described
 * in JSON as docs/strokes.md says: the path, the character function C(t) and, for marks, the
 * mark-making parameters and an optional clip polygon. The stroke is expanded into dabs here,
 * deterministically from its seed. Malformed JSON or values are PLB_ERROR_INVALID_ARGUMENT or
 * PLB_ERROR_OUT_OF_RANGE with the element named, and add nothing.
 */
PLB_API PlbError plbBatchAddStrokeJSON(PlbBatch batch, PlbPencil pencil, const char* json);
/* Returns the number of dabs in the batch (0 on error). */
PLB_API size_t plbGetBatchSize(PlbBatch batch);
/* Removes all dabs from the batch. */
PLB_API PlbError plbClearBatch(PlbBatch batch);
/* Applies the batch's dabs to the paper in order (the batch is kept and can be reapplied). */
PLB_API PlbError plbApplyBatch(PlbPaper paper, PlbBatch batch);

/* ---- strokes as data (docs/strokes.md, "Strokes as data") ------------------------------- */

/* What a dab is laid with (PlbDab.tool). */
typedef enum PlbTool PLB_ENUM_TYPE {
  PLB_PENCIL = 0,     /* a pencil (3.2) */
  PLB_TORTILLON = 1,  /* blenders (4.3) */
  PLB_STUMP = 2,
  PLB_ERASER = 3      /* a kneaded eraser (4.3) */
} PlbTool;

/* One dab as a batch holds it. This struct never changes (later versions add new ones). */
typedef struct PlbDab {
  float x, y;            /* position in cells (cell centres at i + 0.5) */
  float pressure;        /* [0,1] */
  float slant, rotation; /* degrees */
  float size;            /* point size scale of its stroke (5.1; 1 for single dabs) */
  float coefficients;    /* scale of c and the c_i (5.1; 1 for single dabs) */
  float width;           /* the footprint's largest extent in mm: the tip's polygon at its point
                            size, lead thickness, size and slant (blenders and erasers: their
                            width at this pressure) */
  int32_t pencil;        /* which of the batch's pencil states it uses (0, 1, ... as first used) */
  int32_t tool;          /* PlbTool */
  char grade[4];         /* the pencil's grade ("HB", "2B"; "" for blenders and erasers) */
} PlbDab;

/* What drew a stroke (PlbStroke.kind). */
typedef enum PlbStrokeKind PLB_ENUM_TYPE {
  PLB_STROKE_LINE = 0,        /* a stroke (5.1) */
  PLB_STROKE_HATCHING = 1,    /* a stroke of a hatching, zigzag or feathering mark (5.2) */
  PLB_STROKE_ZIGZAG = 2,
  PLB_STROKE_FEATHERING = 3,
  PLB_STROKE_OUTLINE = 4      /* a render's outline stroke along visible edges (6.2) */
} PlbStrokeKind;

/* The edges an outline stroke follows (PlbStroke.edge; 6.1). */
typedef enum PlbEdgeKind PLB_ENUM_TYPE {
  PLB_EDGE_BOUNDARY = 0,
  PLB_EDGE_CREASE = 1,
  PLB_EDGE_SILHOUETTE = 2,
  PLB_EDGE_POLYGON = 3,
  PLB_EDGE_SHADOW = 4,        /* the outline of a cast shadow */
  PLB_EDGE_MATERIAL = 5       /* between faces of different materials (the OBJ file's usemtl) */
} PlbEdgeKind;

/* One stroke: consecutive dabs laid in one movement of the hand, a stroke (5.1) or one stroke of
   a mark (5.2) between the places where its clip lifts it. This struct never changes. */
typedef struct PlbStroke {
  uint64_t firstDab;  /* its first dab, an index into the dabs it came with */
  uint64_t dabCount;  /* its dabs, consecutive: the path's points */
  int kind;           /* PlbStrokeKind */
  int edge;           /* outlines: the PlbEdgeKind along most of its length; else -1 */
  int step, repeat;   /* renders: the drawing step (0-based) and its repetition; else -1 */
  int region;         /* render shading: the region it shades; else -1 */
  int shadow;         /* render shading: 1 where it shades the region's part in cast shadow */
} PlbStroke;

/* Copies count dabs from index first of the batch into dst (first + count <= plbGetBatchSize). */
PLB_API PlbError plbGetBatchDabs(PlbBatch batch, size_t first, PlbDab* dst, size_t count);
/* Returns the number of strokes in the batch: one per stroke added with plbBatchAddStrokeJSON,
   one per stroke of a mark (more where its clip lifts it); dabs added alone are in none. 0 on
   error. */
PLB_API size_t plbGetBatchStrokeCount(PlbBatch batch);
/* Copies count strokes from index first into dst; their firstDab index the batch's dabs. */
PLB_API PlbError plbGetBatchStrokes(PlbBatch batch, size_t first, PlbStroke* dst, size_t count);

/* Options of plbWriteStrokesSVG. Set size to sizeof(PlbSvgOptions) and start from
   plbDefaultSvgOptions(), so that later versions can add fields. */
typedef struct PlbSvgOptions {
  size_t size;                  /* sizeof(PlbSvgOptions) */
  int millimetres;              /* nonzero: the viewBox and coordinates in mm; 0: paper cells */
  const char* const* stepNames; /* NULL, or stepNameCount names of render steps (layer labels) */
  size_t stepNameCount;
} PlbSvgOptions;

/* Fills options with the defaults (and its size field). */
PLB_API void plbDefaultSvgOptions(PlbSvgOptions* options);
/*
 * Writes strokes as SVG: one <path> per stroke through its dabs, in Inkscape layers by render
 * step and by kind (outline edges, mark kinds, strokes; blenders and erasers apart), its width
 * from the dabs' width and pressure, its opacity from their pressure and grade, in the graphite
 * colour (erasers white). The paper is width x height cells at dpi: the width and height
 * attributes are in mm, the viewBox in cells or mm (options). Every stroke's dabs must lie in
 * dabs[0, dabCount). options may be NULL. Errors go to the NULL device.
 */
PLB_API PlbError plbWriteStrokesSVG(const char* path, int width, int height, float dpi,
                                    const PlbStroke* strokes, size_t strokeCount,
                                    const PlbDab* dabs, size_t dabCount,
                                    const PlbSvgOptions* options);

/* ---- image-based rendering (3.5.3, 4.4.2) ------------------------------------------------ */

/* Options of the automatic smudging stage. Set size to sizeof(PlbSmudgeOptions) and start from
   plbDefaultSmudgeOptions(), so that later versions can add fields. */
typedef struct PlbSmudgeOptions {
  size_t size;          /* sizeof(PlbSmudgeOptions) */
  float spacing;        /* cells between blender stroke seeds, 1 to 2^20 (default 6) */
  float length;         /* cells of one blender stroke along the isophote, 1 to 1000 (default 24) */
  float blendPressure;  /* blender pressure = intensity * this (default 0.3; 4.4.2: p = i) */
  float highlight;      /* the eraser lifts only where its whole footprint is this light (0.95) */
  float erasePressure;  /* eraser pressure = intensity * this (default 0.6) */
  uint32_t seed;        /* jitter of the stroke seeds (default 1) */
} PlbSmudgeOptions;

/* Fills options with the defaults (and its size field). */
PLB_API void plbDefaultSmudgeOptions(PlbSmudgeOptions* options);
/*
 * First stage, one pass: draws an image's tone with a one-cell point of the pencil (its grade, c
 * and c_i): at each cell p = (now - i) * extraPressure, scan line by scan line, where now is the
 * paper's intensity before the pass (blurred over one cell). On white paper this is the
 * thesis's p = (1 - i) pa; each further pass presses as hard as the tone is still too light, so
 * passes converge on the image's tone. intensity holds width*height values in [0,1] (row 0 at
 * the top). Set the paper's heights first (plbSetPaperHeights with the same image gives the
 * thesis's h = i).
 */
PLB_API PlbError plbDrawImageTone(PlbPaper paper, PlbPencil pencil, const float* intensity,
                                  size_t count, float extraPressure);
/* Options of plbDrawImage (the calibrated first stage). Set size to sizeof(PlbImageToneOptions)
   and start from plbDefaultImageToneOptions(), so that later versions can add fields. */
typedef struct PlbImageToneOptions {
  size_t size;          /* sizeof(PlbImageToneOptions) */
  float extraPressure;  /* pa of p = (now - t) pa, as plbDrawImageTone (default 4) */
  int passes;           /* passes of each pencil, 1 to 1000 (default 16) */
  float tooth;          /* share a of the paper's tooth in the heights the caller set,
                           h = (1 - a) i + a tooth; the swatches are made the same way (0.7) */
  int calibrate;        /* nonzero (default): targets calibrated on swatches; 0: t = i */
  /* filled by plbDrawImage: */
  float darkestPencil;  /* the darkest tone the pencil alone reaches on this paper */
  float darkest;        /* the darkest tone reached with the dark layer */
  int darkLayer;        /* 1 when the softer pencil was layered into the darks */
  int drawn;            /* nonzero: drawn as an artist copies a photograph, the main edges as
                           tapered lines (0.5 mm point) and the tone as layers of hatching along
                           the isophotes, each dab pressed for the tone still missing (passes,
                           extraPressure and calibrate unused; the default of plumbago image);
                           0 (default): the one-cell pencil per cell described below */
} PlbImageToneOptions;

/* Fills options with the defaults (and its size field). */
PLB_API void plbDefaultImageToneOptions(PlbImageToneOptions* options);
/*
 * The whole first stage, calibrated on the paper: a row of swatches of this paper (its
 * parameters and a tooth like its own, heights mixed by options->tooth) is drawn with the same
 * pencils and passes for targets 0, 1/16, ..., 1 and measured; each cell then presses for the
 * target t whose swatch reached the image's tone i (passes of p = (now - t) pa, as
 * plbDrawImageTone). Where the image is darker than the pencil alone reaches, darkPencil (a
 * softer grade; may be NULL) is layered first into those darks, and the calibration includes
 * it. Set the paper's heights first. options may be NULL for the defaults; its last three
 * fields report what was reached.
 */
PLB_API PlbError plbDrawImage(PlbPaper paper, PlbPencil pencil, PlbPencil darkPencil, const float* intensity,
                              size_t count, PlbImageToneOptions* options);
/*
 * Second stage: blender strokes along the isophotes of the image (pressure i * blendPressure),
 * then, if eraser is not NULL, eraser strokes where the image is lightest. blender must be a
 * tortillon or stump and eraser an eraser. options may be NULL for the defaults.
 */
PLB_API PlbError plbSmudgeImage(PlbPaper paper, PlbPencil blender, PlbPencil eraser,
                                const float* intensity, size_t count,
                                const PlbSmudgeOptions* options);
/* Rubs the pencil over the whole paper at one pressure (frottage, fig. 3.28). */
PLB_API PlbError plbRubPaper(PlbPaper paper, PlbPencil pencil, float pressure);

/* ---- 3D models in pencil (chapter 6, docs/scenes.md) ------------------------------------- */

/* Progress of a long operation: the stage ("visibility", "step 2 (mass shading)", ...) and the
   fraction of the whole work done, in [0, 1]. Return nonzero to go on, 0 to cancel (the call
   then fails with PLB_ERROR_CANCELLED). Called on the caller's thread. */
typedef int (*PlbProgressFunction)(void* userPtr, const char* stage, double fraction);

/* Receives the strokes of a render as they are drawn, one batch at a time, all of one step
   (stepName: its name, may be ""): each stroke's firstDab indexes this call's dabs. The arrays
   are valid during the call only. Return nonzero to go on, 0 to cancel. */
typedef int (*PlbStrokesFunction)(void* userPtr, const char* stepName, const PlbStroke* strokes,
                                  size_t strokeCount, const PlbDab* dabs, size_t dabCount);

/* Options of plbRenderScene. Set size to sizeof(PlbRenderOptions) and start from
   plbDefaultRenderOptions(), so that later versions can add fields: fields are added at the end
   only, and a size that stops before a field leaves it at its default (docs/versioning.md). */
typedef struct PlbRenderOptions {
  size_t size;                  /* sizeof(PlbRenderOptions) */
  int paperSize;                /* longest side of the output image in pixels (the report's
                                   outputWidth/outputHeight; the paper is resampled to it by
                                   plbScanIntensity); 0 = the scene's (whose default is the
                                   paper's cells) */
  float dpi;                    /* the paper's cells (grains) per inch; 0 = the scene's */
  int64_t seed;                 /* < 0 = the scene's seed */
  const char* framesDir;        /* NULL, or a folder that gets one PNG per step and repeat */
  PlbProgressFunction progress; /* NULL = no progress reports */
  void* progressUserPtr;
  const char* up;               /* the model's up axis, "x", "y", "z" or "auto" (docs/scenes.md);
                                   NULL = the scene's. Added after 0.1.0 */
  /* added after 0.1.0, like up: */
  PlbStrokesFunction strokes;   /* NULL = the strokes are not handed out */
  void* strokesUserPtr;
  /* added after 0.1.0, like up: */
  double paperMm;               /* longest side of the paper in mm, in [5, 2000]; 0 = the scene's
                                   (default 210, A5); its cells are paperMm * dpi / 25.4 */
  /* added after 0.1.0, like up: */
  int confineFiles;             /* nonzero for scene text from an untrusted source (a server's
                                   plbRenderSceneJSON): the model and the paper's height image
                                   must lie inside baseDir (the scene file's folder for
                                   plbRenderScene) once symbolic links are resolved, and errors
                                   about them say no more than "cannot read the model" (or the
                                   height image); 0 = files as given, as before */
} PlbRenderOptions;

/* One shaded area of a render (a region of the model as seen, or the part of one in cast
   shadow) and its tone: the target the lighting asks for on the scene's tonal range, and the
   mean tone the drawing reached after every step (0 black, 1 white). */
typedef struct PlbAreaTone {
  int region;       /* the region's index */
  int shadow;       /* 1: the region's part in cast shadow */
  uint64_t cells;   /* paper cells of the area */
  double target;    /* target mean tone */
  double achieved;  /* mean tone after every step */
} PlbAreaTone;

/* What a render found and did, and the time of each stage. */
typedef struct PlbRenderReport {
  size_t size;  /* sizeof(PlbRenderReport) */
  int width, height;
  uint64_t faces, triangles, edges;   /* the model: original polygons, triangles, edges */
  uint64_t visibleFaces, regions, visibleRegions, visibleEdges, segments, areas;
  uint64_t outlineDabs, shadingDabs;
  double visibilitySeconds, chartSeconds, outlineSeconds, shadingSeconds, totalSeconds;
  const char* notices;  /* what was ignored or repaired in the model, one per line; valid until
                           the next render on this thread */
  uint64_t grains;      /* grain updates of all dabs (the grains of their grown boxes) */
  uint64_t deviceBytes; /* memory the paper holds on its device at the end */
  const PlbAreaTone* areaTones; /* per shaded area, target and achieved tone (areaToneCount of
                                   them; none when no step shades); valid until the next render
                                   on this thread */
  uint64_t areaToneCount;
  /* added after 0.1.0 (a report of 0.1.0, with its smaller size, is filled up to its size): */
  uint64_t outlineStrokes;  /* outline strokes drawn (PlbStroke kind PLB_STROKE_OUTLINE) */
  uint64_t shadingStrokes;  /* strokes of the shading marks */
  /* added after 0.1.0, like outlineStrokes: the sizes (width and height above are the paper's
     cells, one per grain) */
  int outputWidth, outputHeight; /* the output image's pixels (the paper resampled, see
                                    PlbRenderOptions.paperSize and plbScanIntensity) */
  double paperWidthMm, paperHeightMm; /* the paper's size in mm */
  double cellsPerMm;        /* paper cells (grains) per mm: the paper's dpi / 25.4 */
  double outputPixelsPerMm; /* output pixels per mm of paper */
  /* added after 0.1.0, like outlineStrokes: where the tone value charts came from (a chart is
     simulated once, then kept in the device's memory and in the cache on disk, see
     plbGetCacheInfo); a step's chart from the device's memory counts in neither */
  uint64_t chartsBuilt;    /* charts simulated by this render */
  uint64_t chartsFromDisk; /* charts read from the disk cache */
  /* added after 0.1.0, like outlineStrokes: the OpenCL programs this render built (none once a
     device has built them; PoCL keeps them on disk, so a second process builds them from its
     cache in a fraction of the time). A render starts the programs it needs on threads of their
     own before it reads the model, so the builds run beside the stages: buildSeconds is their
     wall time summed, part of (not added to) the stages' times */
  uint64_t programsBuilt;
  double buildSeconds;
} PlbRenderReport;

/* Fills options with the defaults (and its size field). */
PLB_API void plbDefaultRenderOptions(PlbRenderOptions* options);
/*
 * Resamples a paper's intensity (width x height cells, e.g. from plbReadPaperIntensity) to
 * outWidth x outHeight pixels as a scanner reads it: where the output is smaller, each pixel is
 * the exact mean of the cells it covers (cells at its edges weighted by the part covered);
 * where it is larger, the cells are interpolated linearly. out holds outWidth * outHeight
 * values. A render's output is its paper scanned to the report's outputWidth x outputHeight.
 */
PLB_API PlbError plbScanIntensity(const float* intensity, int width, int height, float* out, int outWidth,
                                  int outHeight);
/*
 * Renders a scene into a new paper of the device: `path` is a scene file (JSON, docs/scenes.md)
 * or an OBJ model, drawn with the default scene (automatic camera and light, a sketchy
 * outline, mass shading and accents). On success *outPaper is a new paper (release it) and
 * report, if not NULL (with its size set), is filled. options may be NULL.
 */
PLB_API PlbError plbRenderScene(PlbDevice device, const char* path, const PlbRenderOptions* options,
                                PlbPaper* outPaper, PlbRenderReport* report);
/* As plbRenderScene, from scene JSON text; relative model paths are taken from baseDir. */
PLB_API PlbError plbRenderSceneJSON(PlbDevice device, const char* json, const char* baseDir,
                                    const PlbRenderOptions* options, PlbPaper* outPaper,
                                    PlbRenderReport* report);
/* Returns a filled report as JSON text (keys in snake_case, the stage times under "seconds",
   notices as an array), valid until the next call on this thread; NULL on error. */
PLB_API const char* plbGetRenderReportJSON(const PlbRenderReport* report);
/*
 * Builds the tone value chart of step `step` (0-based) of a scene (fig. 6.8) and writes its
 * swatches side by side to imagePath (NULL: no image). *outTable (if not NULL) receives the
 * chart as text, one entry per line (vmin vmax av grade pressure passes), valid until the next
 * call on this thread.
 */
PLB_API PlbError plbMakeToneChart(PlbDevice device, const char* scenePath, int step,
                                  const char* imagePath, const char** outTable);
/* Writes the demo models (cube, parallelepipeds, church, desk, chair, sphere) as OBJ files into dir. */
PLB_API PlbError plbWriteDemoModels(const char* dir);
/*
 * The cache on disk: tone value charts kept between processes (a chart is simulated once per
 * build of the library, device and everything the chart depends on; an entry is used only when
 * its whole key and checksum read back). Its folder is $PLUMBAGO_CACHE_DIR, else
 * $XDG_CACHE_HOME/plumbago, else ~/.cache/plumbago; PLUMBAGO_CACHE_DIR=off turns it off. Its
 * bound is $PLUMBAGO_CACHE_MB (default 256): the least recently used entries are removed first.
 * A folder that cannot be written leaves charts uncached, never an error.
 * plbGetCacheInfo gives the folder ("" when off; valid until the next call on this thread), its
 * entries, their bytes and the bound in bytes; each pointer may be NULL.
 * PLB_ERROR_INVALID_ARGUMENT when PLUMBAGO_CACHE_MB is not a positive integer.
 */
PLB_API PlbError plbGetCacheInfo(const char** folder, uint64_t* files, uint64_t* bytes, uint64_t* limitBytes);
/* Removes every entry of the cache on disk; *removed (if not NULL) gets how many. */
PLB_API PlbError plbClearCache(uint64_t* removed);

#ifdef __cplusplus
}
#endif

#endif /* PLUMBAGO_H */
