// Read-outs, properties and files of papers and pencils beyond their own members: the intensity
// as floats or quantised, one component of a tool's buffer, the named numbers and strings the C
// API's getters return, the paper written as an image or as OpenEXR fields, and a pencil's array
// parameters. Buffers are the paper's cells (width*height): check_cells checks a caller's.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "device/paper.h"
#include "plumbago/plumbago.h"

namespace plb {

// Throws PLB_ERROR_INVALID_OPERATION unless the paper is committed.
void require_committed(const Paper& p);
// Throws PLB_ERROR_INVALID_ARGUMENT unless buffer is not NULL and holds the paper's cells (a
// caller's buffer to read into or an image to draw).
void check_cells(const Paper& p, const void* buffer, size_t count);

// The paper's intensity, width*height values.
std::vector<float> read_intensity(Paper& p);
// The intensity quantised to 8 or 16 bits (round to nearest); dst holds width*height values.
void read_intensity8(Paper& p, uint8_t* dst);
void read_intensity16(Paper& p, uint16_t* dst);

// Component k (0 graphite, 1 clay, 2 wax) of a tool's buffer on the paper: side*side values,
// none (side 0) when the tool has not touched the paper.
std::vector<float> tool_component(Paper& p, uint64_t tool, int k, int* side);

// Properties: "width", "height", "memory_mb", "last_apply_*", else a committed parameter.
double paper_number(const Paper& p, const std::string& name);
// "effects" (committed papers only), else a committed string parameter.
std::string paper_string(const Paper& p, const std::string& name);

// Writes the committed paper's intensity to any format OpenImageIO writes (write_intensity).
void save_intensity(Paper& p, const std::string& path, const PlbSaveOptions& options);
// Writes the committed paper's fields as named float channels of an OpenEXR file.
void save_fields(Paper& p, const std::string& path);

// Sets an array parameter of the pencil (pending); a tip polygon makes the tip "custom".
void set_pencil_floats(Pencil& pencil, const std::string& name, const std::vector<float>& values);

}  // namespace plb
