// The library work behind the C API's paper, batch and image entry points: checked read-outs,
// property look-ups and the image-based stages with their argument checks (messages are the
// C API's).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "device/paper.h"
#include "model/dab.h"
#include "plumbago/plumbago.h"

namespace plb {

// Throws PLB_ERROR_INVALID_ARGUMENT unless dst is not NULL and holds the paper's cells.
void check_cells(const Paper& p, const void* dst, size_t count);
// The paper's intensity, width*height values.
std::vector<float> read_intensity(Paper& p);
// The field as the caller passed it, as an int: a C enum argument may hold any int (a value
// outside the enumerators is UB to load as the C++ enum type), so it is checked as an int.
int field_code(const PlbField& field);
void read_field_checked(Paper& p, int field, float* dst, size_t count);
void read_intensity8(Paper& p, uint8_t* dst, size_t count);
void read_intensity16(Paper& p, uint16_t* dst, size_t count);
void set_heights_checked(Paper& p, const float* heights, size_t count);
// One component (graphite, clay or wax) of a tool's buffer; count must be side*side.
void read_tool_component(Paper& p, uint64_t tool, int field, float* dst, size_t count);
// The caller's save options (NULL: the defaults), their size checked.
PlbSaveOptions save_options_of(const PlbSaveOptions* options);
// Writes the committed paper's intensity to any format OpenImageIO writes (write_intensity).
void save_intensity(Paper& p, const char* path, const PlbSaveOptions* options = nullptr);
// Writes the committed paper's fields as named float channels of an OpenEXR file.
void save_fields(Paper& p, const char* path);
// A render frame callback writing dir/stepSS_RR.png.
std::function<void(int, int, const std::string&, Paper&)> frame_writer(const std::string& dir);

// Reads an image's size and, when dst is not NULL, its luminance (count must be width*height).
void read_luminance_into(const char* path, int* width, int* height, float* dst, size_t count);

// Properties: "width", "height", "memory_mb", "last_apply_*", else a committed parameter.
double paper_number(const Paper& p, const std::string& name);
// "effects" (committed papers only), else a committed string parameter.
std::string paper_string(const Paper& p, const std::string& name);

// Sets an array parameter of the pencil (pending); a tip polygon makes the tip "custom".
void set_pencil_floats(Pencil& pencil, const std::string& name, const float* values, size_t count);

// Parses a stroke or mark (JSON) and appends its dabs; on failure the batch's dabs are as before.
void add_stroke_json(DabBatch& batch, const char* json, const PencilState& pen, uint64_t version);

// The two stages of image-based rendering and frottage, applied to the paper.
void draw_image_tone(Paper& p, const PencilState& pen, uint64_t version, const float* intensity,
                     size_t count, float extra_pressure);
// The calibrated first stage (plbDrawImage); options may be null, and get what was reached.
void draw_image(Paper& p, const PencilState& pen, uint64_t version, const PencilState* dark, uint64_t dark_version,
                const float* intensity, size_t count, PlbImageToneOptions* options);
PlbImageToneOptions default_image_tone_options();
void smudge_image(Paper& p, const PencilState& blender, const PencilState* eraser, uint64_t version,
                  const float* intensity, size_t count, const PlbSmudgeOptions* options);
void rub_paper(Paper& p, const PencilState& pen, uint64_t version, float pressure);
// The defaults of the smudging stage in C form.
PlbSmudgeOptions default_smudge_options();

}  // namespace plb
